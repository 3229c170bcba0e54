#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""The OMPL.app-style .cfg problem end to end (run by ctest): a short run of two planners of the shipped
wall_window.cfg, its log loaded by Debian's ompl_benchmark_statistics, the database's experiment, planners, runs
and properties; save_paths; the `output` key; renamed and repeated planners in the log."""
import argparse
import os
import shutil
import sqlite3
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
CFG = os.path.join(ROOT, "benchmarks", "problems", "sets", "cfg", "wall_window.cfg")
MESHES = os.path.join(ROOT, "benchmarks", "problems", "meshes")
STATISTICS = "/usr/bin/ompl_benchmark_statistics"


def run(cmd, **kwargs):
    print("+ " + " ".join(cmd), flush=True)
    return subprocess.run(cmd, check=True, capture_output=True, text=True, **kwargs)


def check(condition, message):
    if not condition:
        raise SystemExit("FAIL: " + message)


def runs_by_planner(db):
    conn = sqlite3.connect(db)
    rows = conn.execute("""SELECT e.name, e.timelimit, p.name, r.run_index, r.solved, r.time, r.time_first_solution,
                                  r.best_cost
                           FROM runs r JOIN experiments e ON e.id = r.experimentid
                                       JOIN plannerConfigs p ON p.id = r.plannerid""").fetchall()
    conn.close()
    out = {}
    for row in rows:
        out.setdefault(row[2], []).append(row)
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runner", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)

    # 1. The shipped configuration, two of its planners, two runs each, a short time limit.
    logs = os.path.join(args.work, "logs")
    r = run([args.runner, CFG, "--planner", "RRTConnect", "--planner", "BITstar2-mixed", "--runs", "0:2", "--time",
             "1", "--out", logs, "--quiet"])
    log = os.path.join(logs, "wall_window_box.all.runs0-2.log")
    check(r.stdout.strip() == log, "runner printed %r, expected %r" % (r.stdout.strip(), log))
    db = os.path.join(args.work, "cfg.db")
    run([STATISTICS, log, "-d", db])
    runs = runs_by_planner(db)
    check(sorted(runs) == ["geometric_BITstar2-mixed", "geometric_RRTConnect"], "planners %s" % sorted(runs))
    for planner, rows in runs.items():
        check(len(rows) == 2, "%s: %d runs, expected 2" % (planner, len(rows)))
        check(sorted(row[3] for row in rows) == [0, 1], "%s: run indices %s" % (planner, [row[3] for row in rows]))
        for name, timelimit, _, index, solved, time, tfs, best in rows:
            check(name == "wall_window_box", "experiment name %r" % name)
            check(abs(timelimit - 1.0) < 1e-9, "time limit %r, expected the --time override 1" % timelimit)
            check((tfs is None) == (best is None), "%s run %d: first-solution time and cost disagree" % (planner, index))
            if tfs is not None:
                check(0.0 <= tfs <= time + 1e-3, "%s run %d: first solution at %g after %g" % (planner, index, tfs, time))
                check(best > 4.0, "%s run %d: cost %g below the straight-line distance" % (planner, index, best))
            # save_paths=shortest: one file per planner that solved a run, one SE(3) state (7 numbers) per line.
            path = os.path.join(logs, "wall_window_box.%s.shortest.path" % planner[len("geometric_"):])
            if any(row[7] is not None for row in rows):
                check(os.path.exists(path), "no shortest path file " + path)
                lines = [l.split() for l in open(path) if l.strip()]
                check(len(lines) >= 2 and all(len(l) == 7 for l in lines), "path file %s: %r" % (path, lines[:3]))
                first = [float(v) for v in lines[0]]
                check(abs(first[0] + 2.0) < 1e-9 and abs(first[1] + 1.5) < 1e-9, "path starts at %r" % first[:3])
    conn = sqlite3.connect(db)
    kind = conn.execute("SELECT kind, dimension FROM experiments").fetchone()
    check(kind == ("se3_mesh", 6), "experiment properties %r" % (kind,))
    conn.close()

    # 2. A .cfg of its own: `output` relative to it, repeated and renamed planners, save_paths=all.
    tmp = os.path.join(args.work, "own")
    os.makedirs(tmp)
    text = open(CFG).read()
    text = text.replace("../../meshes/", MESHES + "/").replace("save_paths=shortest", "save_paths=all\noutput=out")
    text = text[:text.index("[planner]")] + "[planner]\nrrtconnect=\nrrtconnect=\nrrtconnect.range=0.5\n" \
                                            "bitstar2=\nbitstar2.name=twobit\n"
    cfg = os.path.join(tmp, "own.cfg")
    open(cfg, "w").write(text)
    r = run([args.runner, cfg, "--runs", "0:1", "--time", "0.5", "--quiet"])
    log = os.path.join(tmp, "out", "wall_window_box.all.runs0-1.log")
    check(r.stdout.strip() == log and os.path.exists(log), "expected the log in the cfg's output folder: %r" % r.stdout)
    db = os.path.join(args.work, "own.db")
    run([STATISTICS, log, "-d", db])
    runs = runs_by_planner(db)
    check(sorted(runs) == ["geometric_RRTConnect", "geometric_RRTConnect-2", "geometric_twobit"],
          "planners %s" % sorted(runs))
    for planner, rows in runs.items():
        path = os.path.join(tmp, "out", "wall_window_box.%s.0.path" % planner[len("geometric_"):])
        # save_paths=all writes every run's path, approximate ones included (as ompl_benchmark): at least the
        # exact ones; none for a run without any path.
        if rows[0][7] is not None:
            check(os.path.exists(path), "%s: exact solution but no path file %s" % (planner, path))
        if os.path.exists(path):
            lines = [l.split() for l in open(path) if l.strip()]
            check(len(lines) >= 2 and all(len(l) == 7 for l in lines), "path file %s: %r" % (path, lines[:3]))
    conn = sqlite3.connect(db)
    ranges = [s for (s,) in conn.execute("SELECT settings FROM plannerConfigs WHERE name = 'geometric_RRTConnect-2'")]
    check(ranges and "range = 0.5\n" in ranges[0], "RRTConnect-2 settings %r" % ranges)
    other = [s for (s,) in conn.execute("SELECT settings FROM plannerConfigs WHERE name = 'geometric_RRTConnect'")]
    check(other and "range = 0.5\n" not in other[0], "the first RRTConnect got the second's range: %r" % other)
    conn.close()
    print("cfg sweep: OK")


if __name__ == "__main__":
    main()
