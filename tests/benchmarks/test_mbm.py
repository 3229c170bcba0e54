#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""The MotionBenchMaker tools without VAMP (run by ctest): benchmarks/mbm/mbm_convert.py on a small archive of MoveIt
scene and request YAML written here, its refusals, and the benchmark driver (arcnav_mbm's options, problem file, runs
and logs, with a point robot as collision checker: mbm_point_driver) end to end through ompl_benchmark_statistics."""
import argparse
import io
import json
import math
import os
import shutil
import sqlite3
import subprocess
import sys
import tarfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
CONVERT = os.path.join(ROOT, "benchmarks", "mbm", "mbm_convert.py")
MERGE = os.path.join(ROOT, "benchmarks", "shard", "merge.sh")
JOINTS = ["x", "y", "z"]


def check(condition, message):
    if not condition:
        raise SystemExit("FAIL: " + message)


def yaw(angle):
    """A MoveIt orientation [x, y, z, w] for a rotation about z."""
    return [0.0, 0.0, math.sin(angle / 2), math.cos(angle / 2)]


def scene(objects):
    lines = ["world:", "  collision_objects:"]
    for o in objects:
        lines.append("    - id: %s" % o["id"])
        if "pose" in o:
            lines.append("      pose: {position: %s, orientation: %s}" % o["pose"])
        lines.append("      primitive_poses:")
        for position, orientation in o["poses"]:
            lines.append("        - {position: %s, orientation: %s}" % (position, orientation))
        lines.append("      primitives:")
        for kind, dims in o["primitives"]:
            lines.append("        - {type: %s, dimensions: %s}" % (kind, dims))
    return "\n".join(lines) + "\n"


def request(start, goal):
    # The start state lists the joints out of order, with an extra one; the goal constraints too.
    names = ["extra", "z", "x", "y"]
    positions = [9.0, start[2], start[0], start[1]]
    constraints = "\n".join("      - {joint_name: %s, position: %r}" % (j, goal[JOINTS.index(j)])
                            for j in ("y", "z", "x"))
    return ("start_state:\n  joint_state:\n    name: %s\n    position: %s\n"
            "goal_constraints:\n  - joint_constraints:\n%s\n" % (names, positions, constraints))


WALL = {"id": "wall", "pose": ([0.0, 0.0, 0.0], yaw(0.0)),
        "poses": [([0.0, 0.0, 0.0], yaw(math.pi / 6))], "primitives": [("box", [0.2, 2.0, 2.0])]}
BALL = {"id": "ball", "poses": [([0.0, 1.5, 1.5], [0, 0, 0, 1])], "primitives": [("sphere", [0.2])]}
POSTS = {"id": "posts", "pose": ([0.5, 0.0, 0.0], yaw(math.pi / 2)),
         "poses": [([0.0, 1.0, 0.0], [0, 0, 0, 1]), ([0.0, -1.0, 0.0], [0, 0, 0, 1])],
         "primitives": [("cylinder", [0.5, 0.1]), ("cylinder", [0.5, 0.1])]}


def archive(path, members):
    with tarfile.open(path, "w:bz2") as tar:
        for name, text in members.items():
            data = text.encode()
            info = tarfile.TarInfo("problems/" + name)
            info.size = len(data)
            tar.addfile(info, io.BytesIO(data))


def fixture(path):
    archive(path, {
        "shelf_point/scene0001.yaml": scene([WALL, BALL, POSTS]),
        "shelf_point/request0001.yaml": request([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
        "shelf_point/scene0002.yaml": scene([WALL]),
        "shelf_point/request0002.yaml": request([-1.0, 0.5, 0.5], [1.0, -0.5, 0.2]),
        # The start lies inside the wall: the driver reports the problem and does not run it.
        "shelf_point/scene0003.yaml": scene([WALL]),
        "shelf_point/request0003.yaml": request([0.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
        "box_point/scene0007.yaml": scene([BALL]),
        "box_point/request0007.yaml": request([0.0, 1.5, 0.9], [0.0, 1.5, 2.0 - 1e-3]),
    })


def convert(tar, out, *extra):
    return subprocess.run([sys.executable, CONVERT, tar, "-o", out, "--robot", "point", "--joints", ",".join(JOINTS),
                           "--quiet"] + list(extra), capture_output=True, text=True)


def close(a, b, tol=1e-9):
    return len(a) == len(b) and all(abs(x - y) <= tol for x, y in zip(a, b))


def test_converter(work):
    tar, out = os.path.join(work, "problems.tar.bz2"), os.path.join(work, "problems.json")
    fixture(tar)
    result = convert(tar, out)
    check(result.returncode == 0, "converter failed: " + result.stderr)
    doc = json.load(open(out))
    check(doc["robot"] == "point" and doc["joints"] == JOINTS, "robot/joints %r" % doc)
    check(list(doc["problems"]) == ["box", "shelf"], "families %r" % list(doc["problems"]))
    shelf = doc["problems"]["shelf"]
    check([p["index"] for p in shelf] == [1, 2, 3], "indices %r" % [p["index"] for p in shelf])
    p = shelf[0]
    check(close(p["start"], [-1.0, 0.0, 0.0]) and close(p["goals"][0], [1.0, 0.0, 0.0]),
          "start/goal in joint order: %r %r" % (p["start"], p["goals"]))
    wall = p["box"][0]
    check(close(wall["half_extents"], [0.1, 1.0, 1.0]), "half extents %r" % wall["half_extents"])
    check(close(wall["orientation_euler_xyz"], [0.0, 0.0, math.pi / 6]), "wall euler %r" % wall)
    check(p["sphere"][0]["radius"] == 0.2 and close(p["sphere"][0]["position"], [0.0, 1.5, 1.5]), "ball %r" % p)
    posts = p["cylinder"]
    check([c["name"] for c in posts] == ["posts_0", "posts_1"], "primitive names %r" % posts)
    # The object's pose (0.5, 0, 0) rotated by 90 degrees about z, times the primitive's (0, 1, 0): (-0.5, 0, 0).
    check(close(posts[0]["position"], [-0.5, 0.0, 0.0]) and close(posts[1]["position"], [1.5, 0.0, 0.0]),
          "composed positions %r" % [c["position"] for c in posts])
    check(posts[0]["length"] == 0.5 and posts[0]["radius"] == 0.1, "cylinder dims %r" % posts[0])
    check(close(posts[0]["orientation_euler_xyz"], [0.0, 0.0, math.pi / 2]), "posts euler %r" % posts[0])
    check(close(posts[0]["orientation_quat_xyzw"], yaw(math.pi / 2)), "posts quaternion %r" % posts[0])
    check(all(q["valid"] is True for q in shelf), "valid flags")

    # Refusals: each names the member and what is wrong, with exit code 1.
    cases = {
        "a scene without its request": ({"f_point/scene0001.yaml": scene([BALL])}, "not both"),
        "an unknown primitive": ({"f_point/scene0001.yaml": scene([{"id": "c", "poses": [([0, 0, 0], [0, 0, 0, 1])],
                                                                     "primitives": [("cone", [1, 1])]}]),
                                  "f_point/request0001.yaml": request([0, 0, 0], [1, 1, 1])}, "cone"),
        "a missing joint": ({"f_point/scene0001.yaml": scene([BALL]),
                             "f_point/request0001.yaml": request([0, 0, 0], [1, 1, 1]).replace("joint_name: y",
                                                                                               "joint_name: q")},
                            "no joint constraint on 'y'"),
        "a stray file": ({"f_point/notes.txt": "hello"}, "notes.txt"),
    }
    for what, (members, needle) in cases.items():
        bad = os.path.join(work, "bad.tar.bz2")
        archive(bad, members)
        result = convert(bad, os.path.join(work, "bad.json"))
        check(result.returncode == 1 and needle in result.stderr,
              "%s: expected exit 1 naming '%s', got %d: %s" % (what, needle, result.returncode, result.stderr))
    return out


def driver(exe, *args):
    return subprocess.run([exe] + list(args), capture_output=True, text=True)


def test_driver_arguments(exe, problems):
    result = driver(exe, "--help")
    check(result.returncode == 0 and "--problems-file" in result.stdout, "--help: %r" % result.stdout)
    refusals = [
        ([], "--problems-file"),
        (["--problems-file", problems, "--time", "0"], "--time"),
        (["--problems-file", problems, "--runs", "0"], "--runs"),
        (["--problems-file", problems, "--planners", "NoSuchPlanner"], "NoSuchPlanner"),
        (["--problems-file", problems, "--planners", "BITstar2:no_such_parameter=1"], "no_such_parameter"),
        (["--problems-file", problems, "--planners", "BITstar2:samples_per_batch=-3"], "samples_per_batch"),
        (["--problems-file", problems, "--planners", "BITstar2:samples_per_batch"], "NAME:key=value"),
        (["--problems-file", problems, "--families", "nope"], "box, shelf"),
        (["--problems-file", problems, "--problems", "3:1"], "--problems"),
        (["--problems-file", problems, "--families", "box", "--problems", "1:2"], "leaves problems of family box"),
        (["--problems-file", problems, "--marks", "0.1,0.01"], "--marks"),
        (["--problems-file", problems, "--mode", "fast"], "--mode"),
        (["--problems-file", problems, "--bogus"], "--bogus"),
        (["--problems-file", os.path.join(os.path.dirname(problems), "missing.json")], "missing.json"),
    ]
    for args, needle in refusals:
        result = driver(exe, *args, "--quiet")
        check(result.returncode == 2 and needle in result.stderr,
              "%s: expected exit 2 naming '%s', got %d: %s" % (args, needle, result.returncode, result.stderr))
    # A problem file for another robot (the converter's default joints are the Panda's: 7 per configuration).
    result = driver(exe, "--problems-file", problems.replace("problems.json", "panda.json"), "--quiet")
    check(result.returncode == 2, "a Panda file for the point robot: %d %s" % (result.returncode, result.stderr))


def load(db):
    conn = sqlite3.connect(db)
    return conn, conn.cursor()


def test_driver_runs(exe, problems, work):
    out = os.path.join(work, "first")
    result = driver(exe, "--problems-file", problems, "--planners", "RRTConnect,2BIT*", "--time", "2",
                    "--out", out, "--quiet")
    check(result.returncode == 0, "first-solution run failed: %s %s" % (result.stdout, result.stderr))
    check("shelf: 1 problems with an invalid start or goal are not run" in result.stdout, result.stdout)
    check("invalid paths: 0" in result.stdout, "every path valid: " + result.stdout)
    check(sorted(os.listdir(out)) == ["mbm_box.log", "mbm_shelf.log", "summary.md"], "outputs %r" % os.listdir(out))
    summary = open(os.path.join(out, "summary.md")).read()
    check("| shelf | BITstar2 | 100 % |" in summary and "| box | RRTConnect | 100 % |" in summary, summary)

    db = os.path.join(work, "first.db")
    subprocess.run([MERGE, "-o", db, out], check=True, capture_output=True)
    conn, cur = load(db)
    experiments = dict(cur.execute("SELECT name, runcount FROM experiments").fetchall())
    check(experiments == {"box": 1, "shelf": 2}, "experiments %r" % experiments)
    columns = {row[1] for row in cur.execute("PRAGMA table_info(runs)")}
    for col in ("time_first_solution", "first_solution_cost", "best_cost", "valid", "first_solution_valid",
                "problem", "solved", "cost_at_1ms", "cost_at_10ms", "cost_at_100ms", "cost_at_1s"):
        check(col in columns, "runs has no column %s (%s)" % (col, sorted(columns)))
    rows = cur.execute("""SELECT e.name, p.name, r.problem, r.solved, r.valid, r.time_first_solution, r.time,
                                 r.first_solution_cost, r.best_cost
                          FROM runs r JOIN experiments e ON e.id = r.experimentid
                          JOIN plannerConfigs p ON p.id = r.plannerid""").fetchall()
    check(len(rows) == 6, "runs %r" % rows)
    for family, planner, problem, solved, valid, tfs, time, first, best in rows:
        check(solved == 1 and valid == 1, "%s %s %d solved %r valid %r" % (family, planner, problem, solved, valid))
        check(0 <= tfs <= time + 1e-3 and best <= first + 1e-12, "times/costs %r" % [tfs, time, first, best])
        check(problem in ({7} if family == "box" else {1, 2}), "problem index %r" % problem)
    # Around the wall: longer than the straight line from (-1, 0, 0) to (1, 0, 0).
    wall = [r for r in rows if r[0] == "shelf" and r[2] == 1]
    check(all(r[7] > 2.0 + 1e-6 for r in wall), "paths around the wall %r" % wall)
    progress = cur.execute("SELECT count(*) FROM progress WHERE best_cost IS NOT NULL").fetchone()[0]
    check(progress >= 6, "progress rows %d" % progress)
    conn.close()

    out = os.path.join(work, "anytime")
    result = driver(exe, "--problems-file", problems, "--families", "shelf", "--problems", "0:1", "--planners",
                    "BITstar2", "--mode", "anytime", "--time", "0.3", "--marks", "0.05,0.3", "--out", out, "--quiet")
    check(result.returncode == 0, "anytime run failed: " + result.stderr)
    text = open(os.path.join(out, "mbm_shelf.log")).read()
    check("cost_at_50ms REAL" in text and "cost_at_300ms REAL" in text and "mode STRING = anytime" in text, text[:600])
    db = os.path.join(work, "anytime.db")
    subprocess.run([MERGE, "-o", db, out], check=True, capture_output=True)
    conn, cur = load(db)
    (c50, c300, best, time), = cur.execute("SELECT cost_at_50ms, cost_at_300ms, best_cost, time FROM runs").fetchall()
    check(c300 is not None and (c50 is None or c300 <= c50) and abs(c300 - best) < 1e-9 and time >= 0.29,
          "anytime costs %r" % [c50, c300, best, time])
    conn.close()


def test_driver_counts(exe, problems, work):
    out = os.path.join(work, "counted")
    variant = "BITstar2:samples_per_batch=20"
    result = driver(exe, "--problems-file", problems, "--families", "shelf", "--planners", "RRTConnect," + variant,
                    "--count-checks", "--out", out, "--quiet")
    check(result.returncode == 0 and "| shelf | %s |" % variant in result.stdout.split("Collision checks")[-1],
          "--count-checks summary: " + result.stdout + result.stderr)
    db = os.path.join(work, "counted.db")
    subprocess.run([MERGE, "-o", db, out], check=True, capture_output=True)
    conn, cur = load(db)
    names = {n for (n,) in cur.execute("SELECT name FROM plannerConfigs")}
    check(names == {"geometric_RRTConnect", "geometric_" + variant}, "planner names %r" % names)
    rows = cur.execute("SELECT state_checks, motion_checks, check_time, time FROM runs").fetchall()
    check(len(rows) == 4, "counted runs %r" % rows)
    # Start and goal are checked at setup; every solve checks at least one motion (the wall blocks the straight line).
    for states, motions, check_time, time in rows:
        check(motions >= 1 and states >= 0 and 0 < check_time <= time, "counts %r" % [states, motions, check_time,
                                                                                     time])
    conn.close()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--driver", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    problems = test_converter(args.work)
    # The same archive converted with the Panda's joints fails to convert (no joint 'panda_joint1'), so write a
    # Panda-robot file by hand for the robot check.
    doc = json.load(open(problems))
    doc["robot"] = "panda"
    json.dump(doc, open(os.path.join(args.work, "panda.json"), "w"))
    test_driver_arguments(args.driver, problems)
    test_driver_runs(args.driver, problems, args.work)
    test_driver_counts(args.driver, problems, args.work)
    print("mbm tools: OK")


if __name__ == "__main__":
    main()
