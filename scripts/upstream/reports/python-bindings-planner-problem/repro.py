#!/usr/bin/env python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""Three faults of OMPL 2.0.2's Python bindings (nanobind), each run in a child interpreter:
ProblemDefinition.getStartState() hands the problem's own state to Python to own (a crash when Python frees it), and
Planner.getPlannerProgressProperties() and Planner.params() cannot convert what they return.
Run with OMPL's Python module on the path:  python3 repro.py
Prints "FAULT: ..." and exits 1 while a fault shows, "FIXED: ..." and exits 0 once none does."""

import subprocess
import sys

SETUP = """
from ompl import base as ob, geometric as og
space = ob.RealVectorStateSpace(2)
space.setBounds(0.0, 1.0)
si = ob.SpaceInformation(space)
si.setStateValidityChecker(lambda state: True)
si.setup()
ss = og.SimpleSetup(si)
start, goal = si.allocState(), si.allocState()
start[0], start[1], goal[0], goal[1] = 0.1, 0.1, 0.9, 0.9
ss.setStartAndGoalStates(start, goal)
planner = og.RRTConnect(si)
ss.setPlanner(planner)
"""

CASES = [
    ("ProblemDefinition.getStartState(0), the result dropped",
     "state = ss.getProblemDefinition().getStartState(0)\nx = state[0]\ndel state\ndel ss, planner\n"
     "import gc\ngc.collect()\nprint('x', x)"),
    ("Planner.getPlannerProgressProperties()",
     "print(sorted(planner.getPlannerProgressProperties()))"),
    ("Planner.params()",
     "print(planner.params())"),
]


def main():
    faults = 0
    for name, code in CASES:
        run = subprocess.run([sys.executable, "-c", SETUP + code], capture_output=True, text=True, timeout=60)
        if run.returncode == 0:
            print(f"{name}: ok")
            continue
        faults += 1
        lines = (run.stderr or run.stdout).strip().splitlines()
        errors = [line for line in lines if "Error" in line]
        last = errors[-1] if errors else (lines[-1] if lines else "")
        how = f"killed by signal {-run.returncode}" if run.returncode < 0 else f"exit {run.returncode}: {last}"
        print(f"{name}: {how}")
    if faults:
        print(f"FAULT: {faults} of {len(CASES)} calls fail")
        return 1
    print("FIXED: every call works")
    return 0


if __name__ == "__main__":
    sys.exit(main())
