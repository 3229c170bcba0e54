#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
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

# The 3D-map kinds (octomap, sim_world): errors found when reading, and ones found when building (--check).
LAB = GOOD.replace("    kind: wall_gap\n    dimension: 2\n",
                   "    kind: sim_world\n    world: lab\n    resolution: 0.1\n    robot: \"sphere:0.2\"\n"
                   "    space: r3\n    start: [1.5, 1.5, 1.0]\n    goal: [8.5, 6.5, 1.0]\n")
MAP_CASES = {
    "map_missing_goal.yaml": (LAB.replace("    goal: [8.5, 6.5, 1.0]\n", ""),
                              ["map_missing_goal.yaml:6: problems[0].goal: missing field; expected a list [x, y, z] "
                               "(space r3)"]),
    "map_bad_start.yaml": (LAB.replace("start: [1.5, 1.5, 1.0]", "start: [1.5, 1.5]"),
                           ["map_bad_start.yaml:12: problems[0].start: expected a list of 3 numbers [x, y, z] for "
                            "space r3, got a list"]),
    "map_bad_space.yaml": (LAB.replace("space: r3", "space: se4"),
                           ["map_bad_space.yaml:11: problems[0].space: expected one of: r3, se2, se3, got 'se4'"]),
    "map_bad_file.yaml": (LAB.replace("kind: sim_world\n    world: lab\n    resolution: 0.1",
                                      "kind: octomap\n    map: maps/missing.bt"),
                          ["map_bad_file.yaml:8: problems[0].map: cannot read '", "maps/missing.bt'; expected an "
                           "existing, readable .bt or .ot file"]),
    "map_bad_world.yaml": (LAB.replace("world: lab", "world: kitchen"),
                           ["map_bad_world.yaml:8: problems[0].world: cannot read '", "kitchen'; expected 'lab', "
                            "'corridor' or an existing world YAML file"]),
}
# Found when the problem is built (needs a runner with the 3D-world layer, --maps): a body the 3D-world layer
# rejects, a start inside a table.
MAP_BUILD_CASES = {
    "map_bad_robot.yaml": (LAB.replace("sphere:0.2", "sphere:-1"),
                           ["map_bad_robot.yaml:6: problem 'wall' (kind sim_world): robot:"]),
    "map_start_in_table.yaml": (LAB.replace("start: [1.5, 1.5, 1.0]", "start: [2.5, 6.0, 0.7]"),
                                ["map_start_in_table.yaml:6: problem 'wall' (kind sim_world): start: expected a "
                                 "collision-free pose; the sphere"]),
}
CASES.update(MAP_CASES)

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = os.path.normpath(os.path.join(HERE, "..", "..", "benchmarks", "problems", "meshes"))

GOOD_CFG = """[problem]
name=cli_cfg
robot=%(m)s/robot_box.stl
world=%(m)s/wall_window.obj
start.x=-2
start.y=-1.5
start.z=0
start.theta=0
start.axis.x=0
start.axis.y=0
start.axis.z=1
goal.x=2
goal.y=1.5
goal.z=0
goal.theta=0
goal.axis.x=0
goal.axis.y=0
goal.axis.z=1
volume.min.x=-3
volume.min.y=-3
volume.min.z=-3
volume.max.x=3
volume.max.y=3
volume.max.z=3
[benchmark]
time_limit=0.1
mem_limit=1000
run_count=1
[planner]
rrtconnect=
bitstar2=
""" % {"m": MESHES}

# OMPL.app configurations: file, line, [section] key, what was expected. "unreadable" needs --check (the mesh is
# read when the problem is built).
CFG_CASES = {
    "missing_key.cfg": (GOOD_CFG.replace("start.z=0\n", ""),
                        ["missing_key.cfg: [problem] start.z: missing key; expected a number"]),
    "bad_planner_sampler.cfg": (GOOD_CFG.replace("bitstar2=\n", "bitstar2=\nproblem.sampler=random\n"),
                                ["bad_planner_sampler.cfg:32: [planner] problem.sampler: unknown sampler 'random'; "
                                 "expected uniform, gaussian"]),
    "bad_checking.cfg": (GOOD_CFG.replace("[benchmark]", "collision_checking=exact\n[benchmark]"),
                         ["bad_checking.cfg:25: [problem] collision_checking: unknown collision checking 'exact'"]),
    "bad_mesh.cfg": (GOOD_CFG.replace("/wall_window.obj", "/no_such_world.obj"),
                     ["bad_mesh.cfg:4: [problem] world: cannot read '", "no_such_world.obj'; expected the path of "
                      "a mesh file"]),
    "unreadable_mesh.cfg": (None, ["unreadable_mesh.cfg:3: [problem] robot: cannot use the robot mesh '",
                                   "junk.stl': assimp cannot read it", "expected a readable mesh file"]),
    "bad_parameter.cfg": (GOOD_CFG.replace("rrtconnect=\n", "rrtconnect=\nrrtconnect.rang=1\n"),
                          ["bad_parameter.cfg:31: [planner] rrtconnect.rang: planner 'RRTConnect' has no parameter "
                           "'rang'; expected one of:"]),
    "bad_number.cfg": (GOOD_CFG.replace("time_limit=0.1", "time_limit=soon"),
                       ["bad_number.cfg:26: [benchmark] time_limit: expected a positive number of seconds, got "
                        "'soon'"]),
}


def expect_config_error(runner, tmp, name, text, expected, failures):
    """Writes `text` to tmp/name; `runner name --check` must exit with 2 and a message containing every piece of
    `expected`."""
    path = os.path.join(tmp, name)
    open(path, "w").write(text)
    r = subprocess.run([runner, path, "--check"], capture_output=True, text=True)
    if r.returncode != 2:
        failures.append("%s: expected exit status 2, got %d" % (name, r.returncode))
    for piece in expected:
        if piece not in r.stderr:
            failures.append("%s: message lacks %r; stderr was: %s" % (name, piece, r.stderr.strip()))
    print("%s -> %s" % (name, r.stderr.strip()))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runner", required=True)
    parser.add_argument("--maps", action="store_true", help="the runner has the 3D-map problems")
    args = parser.parse_args()
    if args.maps:
        CASES.update(MAP_BUILD_CASES)
    else:
        CASES.update({name: (text, ["this runner was built without the 3D-world layer"])
                      for name, (text, _) in MAP_BUILD_CASES.items()})
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        good = os.path.join(tmp, "good.yaml")
        open(good, "w").write(GOOD)
        r = subprocess.run([args.runner, good, "--check"], capture_output=True, text=True)
        if r.returncode != 0:
            failures.append("good.yaml: expected success, got %d: %s" % (r.returncode, r.stderr))
        for name, (text, expected) in CASES.items():
            expect_config_error(args.runner, tmp, name, text, expected, failures)
        good_cfg = os.path.join(tmp, "good.cfg")
        open(good_cfg, "w").write(GOOD_CFG)
        r = subprocess.run([args.runner, good_cfg, "--check"], capture_output=True, text=True)
        if r.returncode != 0 or "good.cfg: ok (1 problems, 2 planners)" not in r.stdout:
            failures.append("good.cfg: expected success, got %d: %s %s" % (r.returncode, r.stdout, r.stderr))
        # A planner key that no planner has is skipped with a warning naming its line, as ompl_benchmark skips it.
        unknown_cfg = os.path.join(tmp, "unknown_planner.cfg")
        open(unknown_cfg, "w").write(GOOD_CFG.replace("bitstar2=\n", "bitstar2=\nfastplanner=\n"))
        r = subprocess.run([args.runner, unknown_cfg, "--check"], capture_output=True, text=True)
        if (r.returncode != 0 or "unknown_planner.cfg: ok (1 problems, 2 planners)" not in r.stdout
                or "warning: " + unknown_cfg + ":32: [planner] fastplanner: not a planner key" not in r.stderr):
            failures.append("unknown_planner.cfg: expected success with a warning, got %d: %s %s"
                            % (r.returncode, r.stdout, r.stderr))
        junk = os.path.join(tmp, "junk.stl")
        open(junk, "w").write("solid? no, this is not a mesh\n")
        for name, (text, expected) in CFG_CASES.items():
            if text is None:
                text = GOOD_CFG.replace(MESHES + "/robot_box.stl", junk)
            expect_config_error(args.runner, tmp, name, text, expected, failures)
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
