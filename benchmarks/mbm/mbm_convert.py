#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""MotionBenchMaker problems (MoveIt scene and request YAML, as VAMP ships them in resources/ROBOT/problems.tar.bz2)
into the JSON that OMPL's MotionBenchMaker demo and arcnav_mbm read.

    mbm_convert.py problems.tar.bz2 -o problems.json [--robot panda] [--joints j1,j2,...]

The archive holds problems/FAMILY_ROBOT/sceneNNNN.yaml and requestNNNN.yaml. Each scene's collision objects
(spheres, cylinders, boxes; every primitive of an object, at the object's pose times the primitive's pose) and each
request's start state and first joint-space goal become one problem:

    {"robot": "panda", "joints": [...], "problems": {"box": [{"index": 1, "problem": "box", "valid": true,
      "sphere": [{"name", "position", "radius"}], "cylinder": [{"name", "position", "orientation_euler_xyz",
      "orientation_quat_xyzw", "radius", "length"}], "box": [{"name", "position", "orientation_euler_xyz",
      "orientation_quat_xyzw", "half_extents"}], "start": [...], "goals": [[...]]}, ...], ...}}

Orientations are static-frame x-y-z Euler angles (R = Rz(c) Ry(b) Rx(a)), VAMP's convention. "valid" is true: this
converter has no collision checker; arcnav_mbm checks every start and goal with VAMP before it plans.
Needs only Debian's python3-yaml.
"""
import argparse
import json
import math
import re
import sys
import tarfile

import yaml

try:
    from yaml import CSafeLoader as Loader
except ImportError:  # the pure-Python loader reads the same files, more slowly
    from yaml import SafeLoader as Loader

JOINTS = {
    "panda": ["panda_joint%d" % i for i in range(1, 8)],
}

MEMBER = re.compile(r"^(?:.*/)?([^/]+)/(scene|request)(\d+)\.yaml$")


class ConvertError(Exception):
    """A problem the archive has, with the member and field it is in."""


def field(data, path, where):
    """data[path[0]][path[1]]..., or ConvertError naming the member and the missing field."""
    node = data
    for i, key in enumerate(path):
        try:
            node = node[key]
        except (KeyError, IndexError, TypeError):
            raise ConvertError("%s: missing field '%s'" % (where, ".".join(str(k) for k in path[: i + 1])))
    return node


def numbers(values, count, where, name):
    """A list of `count` finite floats, or ConvertError."""
    if not isinstance(values, list) or len(values) != count:
        raise ConvertError("%s: %s: expected a list of %d numbers, got %r" % (where, name, count, values))
    try:
        out = [float(v) for v in values]
    except (TypeError, ValueError):
        raise ConvertError("%s: %s: expected numbers, got %r" % (where, name, values))
    if not all(math.isfinite(v) for v in out):
        raise ConvertError("%s: %s: expected finite numbers, got %r" % (where, name, values))
    return out


def quaternion_matrix(q):
    """The rotation matrix of a unit quaternion (x, y, z, w); the quaternion is normalised first."""
    x, y, z, w = q
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if n < 1e-12:
        raise ValueError("zero quaternion")
    x, y, z, w = x / n, y / n, z / n, w / n
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]


def matrix_quaternion(r):
    """A unit quaternion (x, y, z, w) of a rotation matrix, w >= 0."""
    trace = r[0][0] + r[1][1] + r[2][2]
    if trace > 0:
        s = 2 * math.sqrt(trace + 1)
        q = [(r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s, s / 4]
    else:
        i = max(range(3), key=lambda k: r[k][k])
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2 * math.sqrt(1 + r[i][i] - r[j][j] - r[k][k])
        q = [0.0, 0.0, 0.0, (r[k][j] - r[j][k]) / s]
        q[i] = s / 4
        q[j] = (r[j][i] + r[i][j]) / s
        q[k] = (r[k][i] + r[i][k]) / s
    if q[3] < 0:
        q = [-v for v in q]
    return q


def euler_xyz(r):
    """Static-frame x-y-z Euler angles (a, b, c) with r = Rz(c) Ry(b) Rx(a); b in [-pi/2, pi/2]."""
    cb = math.hypot(r[0][0], r[1][0])
    b = math.atan2(-r[2][0], cb)
    if cb > 1e-9:
        return [math.atan2(r[2][1], r[2][2]), b, math.atan2(r[1][0], r[0][0])]
    return [math.atan2(-r[1][2], r[1][1]), b, 0.0]  # gimbal lock: the whole yaw goes into a


def pose(node, where, name):
    """(R, t) of a MoveIt pose {position: [x, y, z], orientation: [x, y, z, w]}."""
    position = numbers(field(node, ["position"], where), 3, where, name + ".position")
    quaternion = numbers(field(node, ["orientation"], where), 4, where, name + ".orientation")
    try:
        return quaternion_matrix(quaternion), position
    except ValueError:
        raise ConvertError("%s: %s.orientation: a zero quaternion" % (where, name))


def compose(a, b):
    """a * b for poses (R, t)."""
    ra, ta = a
    rb, tb = b
    r = [[sum(ra[i][k] * rb[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    t = [ta[i] + sum(ra[i][k] * tb[k] for k in range(3)) for i in range(3)]
    return r, t


IDENTITY = ([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], [0.0, 0.0, 0.0])


def scene_objects(data, where):
    """The scene's primitives as {"sphere": [...], "cylinder": [...], "box": [...]}."""
    objects = {"sphere": [], "cylinder": [], "box": []}
    for n, co in enumerate(field(data, ["world", "collision_objects"], where) or []):
        name = str(co.get("id", "object%d" % n))
        base = pose(co["pose"], where, name + ".pose") if "pose" in co else IDENTITY
        primitives = field(co, ["primitives"], where + ": " + name)
        poses = field(co, ["primitive_poses"], where + ": " + name)
        if len(primitives) != len(poses):
            raise ConvertError("%s: %s: %d primitives but %d primitive_poses" % (where, name, len(primitives),
                                                                                 len(poses)))
        for k, (primitive, primitive_pose) in enumerate(zip(primitives, poses)):
            label = name if len(primitives) == 1 else "%s_%d" % (name, k)
            rotation, position = compose(base, pose(primitive_pose, where, label + ".primitive_poses"))
            kind = field(primitive, ["type"], where + ": " + label)
            dims = field(primitive, ["dimensions"], where + ": " + label)
            obj = {"name": label, "position": position}
            if kind == "sphere":
                obj["radius"] = numbers(dims, 1, where, label + ".dimensions")[0]
            elif kind == "cylinder":
                length, radius = numbers(dims, 2, where, label + ".dimensions")
                obj.update({"length": length, "radius": radius})
            elif kind == "box":
                obj["half_extents"] = [d / 2 for d in numbers(dims, 3, where, label + ".dimensions")]
            else:
                raise ConvertError("%s: %s: primitive type '%s' (expected sphere, cylinder or box)" % (where, label,
                                                                                                      kind))
            if kind != "sphere":
                obj["orientation_euler_xyz"] = euler_xyz(rotation)
                obj["orientation_quat_xyzw"] = matrix_quaternion(rotation)
            if any(v <= 0 for v in dims):
                raise ConvertError("%s: %s.dimensions: expected positive sizes, got %r" % (where, label, dims))
            objects[kind].append(obj)
    return objects


def request_states(data, joints, where):
    """{"start": [...], "goals": [[...]]} in the order of `joints`."""
    js = field(data, ["start_state", "joint_state"], where)
    names, positions = field(js, ["name"], where), field(js, ["position"], where)
    start = []
    for j in joints:
        if j not in names:
            raise ConvertError("%s: start_state.joint_state: no joint '%s'" % (where, j))
        start.append(float(positions[names.index(j)]))
    constraints = field(data, ["goal_constraints", 0, "joint_constraints"], where)
    goal_of = {c.get("joint_name"): c.get("position") for c in constraints}
    goal = []
    for j in joints:
        if goal_of.get(j) is None:
            raise ConvertError("%s: goal_constraints[0]: no joint constraint on '%s'" % (where, j))
        goal.append(float(goal_of[j]))
    for name, state in (("start", start), ("goal", goal)):
        if not all(math.isfinite(v) for v in state):
            raise ConvertError("%s: %s: non-finite joint value %r" % (where, name, state))
    return {"start": start, "goals": [goal]}


def convert(archive_path, robot, joints, progress=sys.stderr):
    """The JSON document of an archive (a dict)."""
    scenes, requests = {}, {}
    with tarfile.open(archive_path, "r:*") as tar:
        members = [m for m in tar.getmembers() if m.isfile()]
        for i, member in enumerate(members):
            match = MEMBER.match(member.name)
            if not match:
                raise ConvertError("%s: %s: expected FAMILY_%s/sceneNNNN.yaml or requestNNNN.yaml" % (
                    archive_path, member.name, robot))
            folder, kind, index = match.group(1), match.group(2), int(match.group(3))
            suffix = "_" + robot
            family = folder[: -len(suffix)] if folder.endswith(suffix) else folder
            where = "%s: %s" % (archive_path, member.name)
            try:
                data = yaml.load(tar.extractfile(member).read(), Loader=Loader)
            except yaml.YAMLError as e:
                raise ConvertError("%s: not YAML: %s" % (where, e))
            if not isinstance(data, dict):
                raise ConvertError("%s: expected a mapping at the top" % where)
            table = scenes if kind == "scene" else requests
            if index in table.setdefault(family, {}):
                raise ConvertError("%s: a second %s %d of family %s" % (where, kind, index, family))
            table[family][index] = scene_objects(data, where) if kind == "scene" else request_states(data, joints,
                                                                                                       where)
            if progress and progress.isatty() and (i + 1) % 100 == 0:
                progress.write("\rread %d of %d files" % (i + 1, len(members)))
        if progress and members:
            progress.write("\rread %d of %d files\n" % (len(members), len(members)))

    document = {"robot": robot, "joints": joints, "problems": {}}
    for family in sorted(set(scenes) | set(requests)):
        have_scene, have_request = set(scenes.get(family, {})), set(requests.get(family, {}))
        if have_scene != have_request:
            lonely = sorted(have_scene ^ have_request)
            raise ConvertError("%s: family %s: problems %s have a scene or a request but not both" % (
                archive_path, family, lonely[:10]))
        document["problems"][family] = [
            dict(scenes[family][i], **requests[family][i], index=i, problem=family, valid=True)
            for i in sorted(have_scene)
        ]
    return document


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("archive", help="problems.tar.bz2 (VAMP's resources/ROBOT/problems.tar.bz2)")
    parser.add_argument("-o", "--output", required=True, help="the JSON file to write")
    parser.add_argument("--robot", default="panda", help="the robot the problems are for (default panda)")
    parser.add_argument("--joints", help="comma-separated joint names in configuration order (default: the "
                        "robot's: %s)" % ", ".join("%s: %s" % (r, ",".join(j)) for r, j in JOINTS.items()))
    parser.add_argument("--quiet", action="store_true", help="no progress")
    args = parser.parse_args(argv)
    joints = args.joints.split(",") if args.joints else JOINTS.get(args.robot)
    if not joints:
        parser.error("no joint list for robot '%s': give --joints" % args.robot)
    try:
        document = convert(args.archive, args.robot, joints, None if args.quiet else sys.stderr)
    except (ConvertError, OSError, tarfile.TarError) as e:
        sys.stderr.write("mbm_convert.py: %s\n" % e)
        return 1
    if not document["problems"]:
        sys.stderr.write("mbm_convert.py: %s: no problems in the archive\n" % args.archive)
        return 1
    with open(args.output, "w") as out:
        json.dump(document, out)
    if not args.quiet:
        for family, problems in document["problems"].items():
            sys.stderr.write("%-20s %d problems\n" % (family, len(problems)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
