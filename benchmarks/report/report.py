#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""Report of an arcnav_benchmark database (built by ompl_benchmark_statistics / benchmarks/shard/merge.sh).

For every problem (experiment): success rate over time, median cost over time with a 99 % nonparametric
confidence interval (unsolved runs count as infinite cost), time to first solution (median and interval),
and 2BIT*'s ratios against every peer. Writes PNG plots and summary.md into the output folder.

    report.py results.db -o report/ [--confidence 0.99] [--points 100]
"""
import argparse
import math
import os
import sqlite3
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchstats as bs  # noqa: E402

OURS_PREFIX = "BITstar2"
# Peers the headline compares against (their names in the database, without "geometric_"); a peer the database does
# not hold is left out. The median cost at every mark is compared with every peer's.
HEADLINE_TIME_PEERS = {"RRTConnect": 1.0, "AORRTC": 1.0, "EITstar": 1.0, "BLITstar": 1.0}  # at most 1.0 x
HEADLINE_STRICT_TIME_PEERS = ["kBITstar", "kABITstar", "AITstar", "BFMT"]  # strictly below
COST_MARKS = [0.1, 0.25, 0.5, 1.0]  # fractions of the time limit


def planner_label(name):
    return name[len("geometric_"):] if name.startswith("geometric_") else name


def columns(cur, table):
    return [row[1] for row in cur.execute("PRAGMA table_info(%s)" % table)]


def load(db_path):
    """{problem: {"timelimit": s, "planners": {name: [run dict]}}}"""
    if not os.path.exists(db_path):
        raise SystemExit("report.py: no database '%s'" % db_path)
    conn = sqlite3.connect(db_path)
    cur = conn.cursor()
    run_cols = columns(cur, "runs")
    for needed in ("time_first_solution", "best_cost", "first_solution_cost"):
        if needed not in run_cols:
            raise SystemExit("report.py: '%s' has no runs.%s column; expected a database of arcnav_benchmark logs"
                             % (db_path, needed))
    problems = {}
    # Logs of older runners have no re-validation column.
    valid = "runs.valid_at_4x_resolution" if "valid_at_4x_resolution" in run_cols else "NULL"
    rows = cur.execute(
        """SELECT experiments.name, experiments.timelimit, plannerConfigs.name, runs.id, runs.time,
                  runs.time_first_solution, runs.first_solution_cost, runs.best_cost, %s
           FROM runs JOIN experiments ON experiments.id = runs.experimentid
                     JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid
           ORDER BY experiments.name, plannerConfigs.name, runs.id""" % valid).fetchall()
    by_id = {}
    for exp, limit, planner, rid, time, tfs, fcost, best, valid4x in rows:
        p = problems.setdefault(exp, {"timelimit": limit, "planners": {}})
        p["timelimit"] = max(p["timelimit"], limit)
        run = {"time": time, "tfs": tfs, "first_cost": fcost, "best": best, "valid4x": valid4x, "progress": []}
        p["planners"].setdefault(planner_label(planner), []).append(run)
        by_id[rid] = run
    if "best_cost" in columns(cur, "progress"):
        for rid, t, c in cur.execute(
                "SELECT runid, time, best_cost FROM progress WHERE best_cost IS NOT NULL ORDER BY runid, time"):
            if rid in by_id:
                by_id[rid]["progress"].append((t, c))
    # A planner that neither reports intermediate solutions nor stops at its first one (OMPL 2.0.2's AORRTC) has its
    # solve time as time_first_solution; the runner samples whether its problem has an exact solution instead, and
    # the first sample that says so bounds the first solution's time (to the sampling period). Its cost then is
    # unknown until the end of the run.
    if "exact_solution" in columns(cur, "progress"):
        for rid, t in cur.execute("SELECT runid, min(time) FROM progress WHERE exact_solution = 1 GROUP BY runid"):
            run = by_id.get(rid)
            if run is not None and t is not None and (run["tfs"] is None or t < run["tfs"]):
                run["tfs"] = t
                run["first_cost"] = None
    conn.close()
    return problems


def time_grid(limit, points):
    low = limit * 1e-3
    return [low * (limit / low) ** (i / (points - 1.0)) for i in range(points)]


def analyse(problem, confidence, points):
    limit = problem["timelimit"]
    grid = time_grid(limit, points)
    out = {}
    for name, runs in problem["planners"].items():
        tfs = [r["tfs"] for r in runs]
        costs = [[bs.cost_at(t, r["progress"], r["tfs"], r["first_cost"], r["time"], r["best"]) for r in runs]
                 for t in grid]
        med = [bs.median_ci(c, confidence) for c in costs]
        marks = {}
        for f in COST_MARKS:
            t = f * limit
            marks[f] = bs.median_ci(
                [bs.cost_at(t, r["progress"], r["tfs"], r["first_cost"], r["time"], r["best"]) for r in runs],
                confidence)
        out[name] = {
            "runs": len(runs),
            "success": [bs.success_rate_at(t, tfs) for t in grid],
            "final_success": bs.success_rate_at(limit * (1 + 1e-9), tfs) if runs else float("nan"),
            "cost": med,
            "marks": marks,
            "tfs": bs.median_ci([bs.INF if x is None else x for x in tfs], confidence),
            # Solved runs re-validated at 4x the resolution, and how many of them passed.
            "checked4x": sum(1 for r in runs if r["valid4x"] is not None),
            "valid4x": sum(1 for r in runs if r["valid4x"] == 1),
        }
    return grid, out


def fmt(x, digits=4):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    if math.isinf(x):
        return "inf"
    return "%.*g" % (digits, x)


def plots(name, grid, stats, out_dir, confidence):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    names = sorted(stats)
    colours = {n: plt.cm.tab10(i % 10) for i, n in enumerate(names)}

    fig, ax = plt.subplots(figsize=(7, 4))
    for n in names:
        ax.step(grid, [100.0 * s for s in stats[n]["success"]], where="post", label=n, color=colours[n])
    ax.set_xscale("log")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("success [%]")
    ax.set_ylim(-2, 102)
    ax.set_title("%s: success rate" % name)
    ax.legend(fontsize="small")
    ax.grid(True, which="both", alpha=0.3)
    files.append("%s_success.png" % name)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, files[-1]), dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    finite = lambda v: v if not (math.isinf(v) or math.isnan(v)) else float("nan")  # noqa: E731
    for n in names:
        med = [finite(m) for m, _, _ in stats[n]["cost"]]
        lo = [finite(l) for _, l, _ in stats[n]["cost"]]
        hi = [finite(h) for _, _, h in stats[n]["cost"]]
        ax.plot(grid, med, label=n, color=colours[n], drawstyle="steps-post")
        ax.fill_between(grid, lo, hi, color=colours[n], alpha=0.15, step="post")
    ax.set_xscale("log")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("cost")
    ax.set_title("%s: median cost, %g %% CI (unsolved = inf)" % (name, 100 * confidence))
    ax.legend(fontsize="small")
    ax.grid(True, which="both", alpha=0.3)
    files.append("%s_cost.png" % name)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, files[-1]), dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    for i, n in enumerate(names):
        m, lo, hi = stats[n]["tfs"]
        if math.isinf(m) or math.isnan(m):
            ax.plot([i], [grid[-1]], marker="x", color=colours[n])
            continue
        lo = m if math.isnan(lo) else min(lo, m)
        # An unbounded interval is drawn up to the time limit, or to the median of a planner that overran it.
        hi = max(grid[-1] if (math.isnan(hi) or math.isinf(hi)) else hi, m)
        ax.errorbar([i], [m], yerr=[[m - lo], [hi - m]], fmt="o", color=colours[n], capsize=4)
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels(names, rotation=30, ha="right", fontsize="small")
    ax.set_yscale("log")
    ax.set_ylabel("time to first solution [s]")
    ax.set_title("%s: median time to first solution, %g %% CI (x: median unsolved)" % (name, 100 * confidence))
    ax.grid(True, which="both", alpha=0.3)
    files.append("%s_first_solution.png" % name)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, files[-1]), dpi=100)
    plt.close(fig)
    return files


def verdicts(stats, variant):
    """The headline criteria for one 2BIT* variant on one problem: (key, text, value, met) tuples. key names the
    criterion in the overview table; value is a ratio (success: our rate) or NaN when undefined."""
    out = []
    s = stats[variant]
    peers = [n for n in stats if not n.startswith(OURS_PREFIX)]
    if peers:
        best_peer = max(stats[p]["final_success"] for p in peers)
        out.append(("success", "success %s %% vs best peer %s %%" % (
            fmt(100 * s["final_success"], 3), fmt(100 * best_peer, 3)), s["final_success"],
            s["final_success"] >= best_peer))
    for p, factor in HEADLINE_TIME_PEERS.items():
        if p in stats:
            r = bs.ratio(s["tfs"][0], stats[p]["tfs"][0])
            out.append(("t1/" + p, "median time to first solution %s x %s's (target <= %g x)" % (fmt(r, 3), p, factor),
                        r, not math.isnan(r) and r <= factor))
    for p in HEADLINE_STRICT_TIME_PEERS:
        if p in stats:
            r = bs.ratio(s["tfs"][0], stats[p]["tfs"][0])
            out.append(("t1/" + p, "median time to first solution %s x %s's (target < 1 x)" % (fmt(r, 3), p), r,
                        not math.isnan(r) and r < 1.0))
    worst, worst_peer = float("nan"), None
    for p in peers:
        r = max(cost_ratios(s, stats[p]), default=float("nan"))
        if not math.isnan(r) and (math.isnan(worst) or r > worst):
            worst, worst_peer = r, p
    if worst_peer is not None:
        out.append(("cost/every peer", "worst median-cost ratio to any peer over the marks %s of the time limit: %s "
                    "(%s)" % (", ".join("%g" % f for f in COST_MARKS), fmt(worst, 3), worst_peer), worst,
                    worst <= 1.0))
    if s["checked4x"]:
        share = s["valid4x"] / s["checked4x"]
        out.append(("valid at 4x", "%d of %d solved runs' paths valid at 4x the planner's resolution" % (
            s["valid4x"], s["checked4x"]), share, share >= 1.0))
    return out


def headline(name, stats):
    """Plain verdicts of the product's headline for each 2BIT* variant on one problem."""
    lines = []
    for v in sorted(n for n in stats if n.startswith(OURS_PREFIX)):
        for _, text, _, ok in verdicts(stats, v):
            lines.append("- %s: %s: %s" % (v, text, "met" if ok else "**SHORT**"))
    return lines


OVERVIEW_KEYS = ["success"] + ["t1/" + p for p in HEADLINE_TIME_PEERS] + ["t1/" + p for p in HEADLINE_STRICT_TIME_PEERS] + \
    ["cost/every peer", "valid at 4x"]


def overview(analysed):
    """One row per problem and 2BIT* variant: each headline criterion's value, bold when it falls short."""
    met = total = 0
    keys = [k for k in OVERVIEW_KEYS if any(k == key for _, stats in analysed for v in stats
                                                if v.startswith(OURS_PREFIX) for key, _, _, _ in verdicts(stats, v))]
    rows = ["| problem | 2BIT* | " + " | ".join(keys) + " | met |",
            "| --- | --- | " + " | ".join("---:" for _ in keys) + " | ---: |"]
    for name, stats in analysed:
        for v in sorted(n for n in stats if n.startswith(OURS_PREFIX)):
            got = {key: (value, ok) for key, _, value, ok in verdicts(stats, v)}
            cells = []
            for key in keys:
                if key not in got:
                    cells.append("")
                    continue
                value, ok = got[key]
                text = (fmt(100 * value, 3) + " %") if key in ("success", "valid at 4x") else fmt(value, 3)
                cells.append(text if ok else "**%s**" % text)
                met += ok
                total += 1
            n_ok = sum(1 for key in keys if key in got and got[key][1])
            n_all = sum(1 for key in keys if key in got)
            rows.append("| %s | %s | %s | %d/%d |" % (name, v, " | ".join(cells), n_ok, n_all))
    return rows, met, total


def cost_ratios(a, b):
    """Ratios of a's to b's median cost at the marks where at least one of them has a finite median."""
    out = []
    for f in COST_MARKS:
        r = bs.ratio(a["marks"][f][0], b["marks"][f][0])
        if not math.isnan(r):
            out.append(r)
    return out


def ratio_table(stats):
    ours = sorted(n for n in stats if n.startswith(OURS_PREFIX))
    peers = sorted(n for n in stats if n not in ours)
    rows = []
    for v in ours:
        for p in peers + [o for o in ours if o != v]:
            a, b = stats[v], stats[p]
            rows.append("| %s | %s | %s | %s | %s | %s |" % (
                v, p, fmt(bs.ratio(a["final_success"], b["final_success"]), 3),
                fmt(bs.ratio(a["tfs"][0], b["tfs"][0]), 3),
                fmt(bs.ratio(a["marks"][1.0][0], b["marks"][1.0][0]), 3),
                fmt(max(cost_ratios(a, b), default=float("nan")), 3)))
    if not rows:
        return []
    return ["| 2BIT* | peer | success ratio | median first-solution time ratio | median final cost ratio | "
            "worst median cost ratio at %s x limit |" % "/".join("%g" % f for f in COST_MARKS),
            "| --- | --- | ---: | ---: | ---: | ---: |"] + rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("database")
    parser.add_argument("-o", "--out", default="report")
    parser.add_argument("--confidence", type=float, default=0.99)
    parser.add_argument("--points", type=int, default=100, help="time marks per plot (log-spaced)")
    parser.add_argument("--no-plots", action="store_true")
    args = parser.parse_args(argv)
    problems = load(args.database)
    if not problems:
        raise SystemExit("report.py: '%s' has no runs" % args.database)
    os.makedirs(args.out, exist_ok=True)
    md = ["# Benchmark report", "",
          "Database `%s`. Medians with %g %% nonparametric (order-statistic) confidence intervals; "
          "a run without an exact solution counts as infinite cost and as not solved; n/a: undefined "
          "(too few runs for the interval, or both medians infinite)." % (args.database, 100 * args.confidence), ""]
    analysed = [(name,) + analyse(problems[name], args.confidence, args.points) for name in sorted(problems)]
    rows, met, total = overview([(name, stats) for name, _, stats in analysed])
    if total:
        md += ["## Headline overview", "",
               "Per problem and 2BIT* variant: its success rate (target: at least the best peer's), its median time to "
               "first solution as a ratio to RRTConnect's, AORRTC's, EIT*'s and BLIT*'s (target <= 1) and to BIT*'s, "
               "ABIT*'s, AIT*'s and BFMT*'s (target < 1), the worst ratio of its median cost to any peer's over the "
               "marks %s of the time limit (target <= 1), and the share of its solved runs whose path is valid at 4x "
               "the planner's resolution (target 100 %%; logs of older runners lack it). Peers the database lacks are "
               "left out. Bold: short of the target. %d of %d checks met." % (
                   ", ".join("%g" % f for f in COST_MARKS), met, total),
               ""] + rows + [""]
    for name, grid, stats in analysed:
        md += ["## %s" % name, "", "Time limit %s s." % fmt(problems[name]["timelimit"]), "",
               "| planner | runs | success | median time to first solution [s] | CI | median final cost | CI |",
               "| --- | ---: | ---: | ---: | --- | ---: | --- |"]
        for n in sorted(stats):
            s = stats[n]
            m, lo, hi = s["tfs"]
            c, clo, chi = s["marks"][1.0]
            md.append("| %s | %d | %s %% | %s | [%s, %s] | %s | [%s, %s] |" % (
                n, s["runs"], fmt(100 * s["final_success"], 3), fmt(m), fmt(lo), fmt(hi), fmt(c), fmt(clo),
                fmt(chi)))
        md.append("")
        table = ratio_table(stats)
        if table:
            md += ["Ratios of 2BIT* to each peer (below 1 is better for time and cost, above 1 for success):", ""]
            md += table + [""]
            md += ["Headline checks:", ""] + headline(name, stats) + [""]
        if not args.no_plots:
            for f in plots(name, grid, stats, args.out, args.confidence):
                md.append("![%s](%s)" % (f, f))
            md.append("")
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("report.py: %d problem(s) -> %s" % (len(problems), os.path.join(args.out, "summary.md")))


if __name__ == "__main__":
    main()
