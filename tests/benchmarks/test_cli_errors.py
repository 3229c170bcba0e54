#!/usr/bin/python3
"""Malformed configurations make arcnav_benchmark exit with status 2 and a message naming the file, the field and
what was expected (run by ctest)."""
import argparse
import os
import subprocess
import tempfile

GOOD = """name: cli
time_limit: 0.1
runs: 1
planners: [RRTConnect]
problems:
  - name: wall
    kind: wall_gap
    dimension: 2
"""

CASES = {
    "missing_field.yaml": (GOOD.replace("    kind: wall_gap\n", ""),
                           ["missing_field.yaml:6: problems[0].kind: missing field; expected one of:"]),
    "unknown_planner.yaml": (GOOD.replace("[RRTConnect]", "[RRTConnect, FastestPlanner]"),
                             ["unknown_planner.yaml:4: planners[1]: unknown planner 'FastestPlanner'; expected "
                              "one of:", "BITstar2-adaptive"]),
    "unknown_kind.yaml": (GOOD.replace("kind: wall_gap", "kind: mesh_world"),
                          ["unknown_kind.yaml:7: problems[0].kind: unknown problem kind 'mesh_world'; expected "
                           "one of:"]),
    "bad_map.yaml": (GOOD.replace("    kind: wall_gap\n    dimension: 2\n",
                                  "    kind: grid_map\n    map_file: maps/missing.txt\n"),
                     ["bad_map.yaml:8: problems[0].map_file: cannot read '", "maps/missing.txt'; expected an "
                      "existing, readable ASCII map file"]),
    "no_problems.yaml": (GOOD[:GOOD.index("problems:")], ["no_problems.yaml", "problems: missing field; expected "
                                                          "a list of problems"]),
}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runner", required=True)
    args = parser.parse_args()
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        good = os.path.join(tmp, "good.yaml")
        open(good, "w").write(GOOD)
        r = subprocess.run([args.runner, good, "--check"], capture_output=True, text=True)
        if r.returncode != 0:
            failures.append("good.yaml: expected success, got %d: %s" % (r.returncode, r.stderr))
        for name, (text, expected) in CASES.items():
            path = os.path.join(tmp, name)
            open(path, "w").write(text)
            r = subprocess.run([args.runner, path, "--check"], capture_output=True, text=True)
            if r.returncode != 2:
                failures.append("%s: expected exit status 2, got %d" % (name, r.returncode))
            for piece in expected:
                if piece not in r.stderr:
                    failures.append("%s: message lacks %r; stderr was: %s" % (name, piece, r.stderr.strip()))
            print("%s -> %s" % (name, r.stderr.strip()))
        for extra, piece in ((["--runs", "4:2"], "expected A < B"), (["--planner", "BITstar"], "--planner 'BITstar' "
                                                                     "is not among the set's planners")):
            r = subprocess.run([args.runner, good, "--check"] + extra, capture_output=True, text=True)
            if r.returncode == 0 or piece not in r.stderr:
                failures.append("%s: expected failure with %r, got %d: %s" % (extra, piece, r.returncode, r.stderr))
        r = subprocess.run([args.runner, os.path.join(tmp, "absent.yaml")], capture_output=True, text=True)
        if r.returncode != 2 or "absent.yaml: cannot open the configuration file" not in r.stderr:
            failures.append("absent.yaml: %d %s" % (r.returncode, r.stderr))
    if failures:
        raise SystemExit("FAIL:\n" + "\n".join(failures))
    print("cli errors: OK")


if __name__ == "__main__":
    main()
