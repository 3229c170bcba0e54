#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""The tiny sweep end to end: two shards of the runner, merge.sh (ompl_benchmark_statistics), the database's runs
and properties, and the report (run by ctest)."""
import argparse
import math
import os
import shutil
import sqlite3
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "benchmarks", "report"))
import benchstats as bs  # noqa: E402

PROBLEMS = {"boxes_r2_s1", "start_enclosure_r2"}
PLANNERS = {"geometric_BITstar2-mixed", "geometric_RRTConnect", "geometric_kBITstar"}
RUNS = 3


def run(cmd):
    print("+ " + " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)


def check(condition, message):
    if not condition:
        raise SystemExit("FAIL: " + message)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runner", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--maps", action="store_true", help="also run the 3D-map part (runner built with them)")
    args = parser.parse_args()
    config = os.path.join(HERE, "configs", "tiny.yaml")
    shutil.rmtree(args.work, ignore_errors=True)
    logs = os.path.join(args.work, "logs")
    # Two shards of the run range, as two machines would run them.
    run([args.runner, config, "--runs", "0:2", "--out", logs, "--quiet"])
    run([args.runner, config, "--runs", "2:3", "--out", logs, "--quiet"])
    check(len([f for f in os.listdir(logs) if f.endswith(".log")]) == 4, "expected 4 shard logs in " + logs)

    db = os.path.join(args.work, "tiny.db")
    run([os.path.join(ROOT, "benchmarks", "shard", "merge.sh"), "-o", db, logs])
    conn = sqlite3.connect(db)
    cur = conn.cursor()
    experiments = cur.execute("SELECT name, runcount FROM experiments").fetchall()
    check(sorted(n for n, _ in experiments) == sorted(PROBLEMS), "experiments %s" % experiments)
    check(all(c == RUNS for _, c in experiments), "runcount per experiment %s" % experiments)
    columns = {row[1] for row in cur.execute("PRAGMA table_info(runs)")}
    for col in ("time_first_solution", "best_cost", "first_solution_cost", "first_solution_from_callback",
                "intermediate_solutions", "run_index", "time", "solved"):
        check(col in columns, "runs has no column " + col)
    rows = cur.execute("""SELECT e.name, p.name, r.run_index, r.time, r.time_first_solution, r.best_cost,
                                 r.first_solution_cost, r.first_solution_from_callback
                          FROM runs r JOIN experiments e ON e.id = r.experimentid
                                      JOIN plannerConfigs p ON p.id = r.plannerid""").fetchall()
    check(len(rows) == len(PROBLEMS) * len(PLANNERS) * RUNS, "expected %d runs, got %d"
          % (len(PROBLEMS) * len(PLANNERS) * RUNS, len(rows)))
    groups = {}
    for problem, planner, index, time, tfs, best, first, from_cb in rows:
        groups.setdefault((problem, planner), []).append(index)
        check((tfs is None) == (best is None), "%s %s run %d: time_first_solution and best_cost disagree on "
              "solved" % (problem, planner, index))
        if tfs is not None:
            check(0.0 <= tfs <= time + 1e-3, "%s %s run %d: first solution at %g after the run's %g s"
                  % (problem, planner, index, tfs, time))
            check(first >= best - 1e-9, "%s %s run %d: first cost %g below the final %g"
                  % (problem, planner, index, first, best))
            if planner == "geometric_RRTConnect":
                # Timed from the start of its solve() to its return, which the Benchmark's own clock encloses.
                check(from_cb == 0 and 0.0 < tfs <= time, "RRTConnect's first solution (%g s) should be the "
                      "duration of its solve(), within the run's %g s" % (tfs, time))
            if planner.startswith("geometric_BITstar2"):
                check(from_cb == 1, "2BIT* reports intermediate solutions; the callback was not called")
    check(set(groups) == {(a, b) for a in PROBLEMS for b in PLANNERS}, "problem x planner pairs %s" % sorted(groups))
    for key, indices in groups.items():
        check(sorted(indices) == list(range(RUNS)), "%s run indices %s" % (key, indices))
    progress_cols = {row[1] for row in cur.execute("PRAGMA table_info(progress)")}
    check("best_cost" in progress_cols, "progress has no best_cost column")
    n_progress = cur.execute("""SELECT count(*) FROM progress JOIN runs ON runs.id = progress.runid
                                JOIN plannerConfigs p ON p.id = runs.plannerid
                                WHERE p.name = 'geometric_BITstar2-mixed'""").fetchone()[0]
    check(n_progress > 0, "no progress samples of 2BIT*")
    conn.close()

    # The shards stay apart with --keep-shards.
    db2 = os.path.join(args.work, "shards.db")
    run([os.path.join(ROOT, "benchmarks", "shard", "merge.sh"), "-o", db2, "--keep-shards", logs])
    n = sqlite3.connect(db2).execute("SELECT count(*) FROM experiments").fetchone()[0]
    check(n == 4, "--keep-shards: expected 4 experiments, got %d" % n)

    # The report: its numbers are those of the database.
    out = os.path.join(args.work, "report")
    run(["/usr/bin/python3", os.path.join(ROOT, "benchmarks", "report", "report.py"), db, "-o", out])
    summary = open(os.path.join(out, "summary.md")).read()
    for problem in PROBLEMS:
        check("## " + problem in summary, "summary has no section " + problem)
        for kind in ("success", "cost", "first_solution"):
            png = os.path.join(out, "%s_%s.png" % (problem, kind))
            check(os.path.exists(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", "no PNG " + png)
    conn = sqlite3.connect(db)
    for problem in PROBLEMS:
        for planner in PLANNERS:
            tfs = [math.inf if t is None else t for (t,) in conn.execute(
                """SELECT r.time_first_solution FROM runs r JOIN experiments e ON e.id = r.experimentid
                   JOIN plannerConfigs p ON p.id = r.plannerid WHERE e.name = ? AND p.name = ?""",
                (problem, planner))]
            expected = "%.4g" % bs.median(tfs) if not math.isinf(bs.median(tfs)) else "inf"
            label = planner[len("geometric_"):]
            line = [l for l in summary.splitlines() if l.startswith("| %s | %d |" % (label, RUNS))
                    and summary.index(l) > summary.index("## " + problem)]
            check(line and line[0].split("|")[4].strip() == expected,
                  "%s %s: summary says %s, the database's median is %s" % (problem, label,
                                                                            line[0] if line else "nothing", expected))
    if args.maps:
        maps_sweep(args)
    print("tiny sweep: OK")


def maps_sweep(args):
    """A 3D-map problem (the voxelized lab) through the runner: its log loads, with the kind and the runs."""
    logs = os.path.join(args.work, "map_logs")
    run([args.runner, os.path.join(HERE, "configs", "tiny_maps.yaml"), "--out", logs, "--quiet"])
    db = os.path.join(args.work, "tiny_maps.db")
    run([os.path.join(ROOT, "benchmarks", "shard", "merge.sh"), "-o", db, logs])
    conn = sqlite3.connect(db)
    experiments = conn.execute("SELECT name, runcount FROM experiments").fetchall()
    check(experiments == [("lab_aerial_coarse", 2)], "map experiments %s" % experiments)
    kinds = [v for (v,) in conn.execute("SELECT kind FROM experiments")]
    check(kinds == ["sim_world"], "map experiment kind %s" % kinds)
    rows = conn.execute("""SELECT p.name, r.solved, r.time_first_solution, r.best_cost FROM runs r
                           JOIN plannerConfigs p ON p.id = r.plannerid""").fetchall()
    check(len(rows) == 4, "expected 4 map runs, got %d" % len(rows))
    for planner, solved, tfs, best in rows:
        if planner == "geometric_RRTConnect":
            check(solved == 1 and tfs is not None, "RRTConnect did not solve the lab problem: %s" % (rows,))
        if tfs is not None:
            # Start (9, 0.6, 1.5) to goal (2.5, 6, 0.4): no path is shorter than the straight segment.
            check(best >= math.dist((9.0, 0.6, 1.5), (2.5, 6.0, 0.4)) - 1e-9, "cost %g below the distance" % best)
    print("map sweep: OK")


if __name__ == "__main__":
    main()
