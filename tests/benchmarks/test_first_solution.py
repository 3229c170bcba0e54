#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""arcnav_first_solution on a tiny set: every planner and variant runs to its first solution, the table and the CSV
say so with plausible figures, and bad planner specifications are refused by name (run by ctest)."""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

SET = """name: first
time_limit: 2.0
runs: 2
planners: [RRTConnect]
problems:
  - {name: wall_r2, kind: wall_gap, dimension: 2, gap_width: 0.1}
"""
PLANNERS = ["BITstar2", "BITstar2:stuck_tree_draws_per_batch=0,solution_shortcuts=0", "RRTConnect"]
REFUSALS = {
    "NoSuchPlanner": "expected a planner this build has, got 'NoSuchPlanner'",
    "BITstar2:samples": "expected key=value, got 'samples'",
    "BITstar2:no_such_parameter=1": "no_such_parameter",
}


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--tool", required=True)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        config = os.path.join(work, "first.yaml")
        with open(config, "w") as f:
            f.write(SET)
        table = os.path.join(work, "runs.csv")
        command = [args.tool, config, "--csv", table]
        for planner in PLANNERS:
            command += ["--planner", planner]
        done = subprocess.run(command, capture_output=True, text=True, timeout=120)
        if done.returncode != 0:
            fail("exit %d: %s" % (done.returncode, done.stderr))
        for planner in PLANNERS:
            rows = [line for line in done.stdout.splitlines() if line.startswith("| " + planner + " |")]
            if len(rows) != 1:
                fail("no table row for %s in:\n%s" % (planner, done.stdout))
            if "| 2/2 |" not in rows[0]:
                fail("%s did not solve both runs: %s" % (planner, rows[0]))
        with open(table) as f:
            runs = list(csv.DictReader(f))
        if len(runs) != 2 * len(PLANNERS):
            fail("expected %d runs in the CSV, got %d" % (2 * len(PLANNERS), len(runs)))
        for run in runs:
            time, cost = float(run["time"]), float(run["cost"])
            # Start (0.1, 0.1) and goal (0.9, 0.9) of the R^2 wall gap: no path is shorter than their distance.
            if not (0.0 < time < 2.0 and math.isfinite(cost) and cost >= 0.8 * math.sqrt(2.0) - 1e-9):
                fail("implausible run %s" % run)
            if int(float(run["state_checks"])) <= 0 or int(float(run["motion_checks"])) <= 0:
                fail("no checks counted in run %s" % run)
        for spec, message in REFUSALS.items():
            done = subprocess.run([args.tool, config, "--planner", spec], capture_output=True, text=True,
                                  timeout=60)
            if done.returncode != 1 or message not in done.stderr:
                fail("%s: expected exit 1 and '%s', got %d: %s" % (spec, message, done.returncode, done.stderr))
    print("ok: %d planners, %d runs, %d refusals" % (len(PLANNERS), len(runs), len(REFUSALS)))


if __name__ == "__main__":
    main()
