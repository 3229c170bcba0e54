#!/usr/bin/env python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""Checks the one header style of the project: every C++ header and source carries the BSD licence block, and
every header has the include guard its path gives (upper case, a trailing underscore; in the planner folder
OMPL's own names, elsewhere words split at their capitals), its #endif comment (if any) naming it:

    src/ompl/geometric/planners/bitstar2/datastructures/SearchQueue.h -> OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_SEARCHQUEUE_
    src/arcnav/world/DistanceFieldEngine.h                            -> ARCNAV_WORLD_DISTANCE_FIELD_ENGINE_
    demos/sim/include/arcnav/sim/World.h                              -> ARCNAV_SIM_WORLD_
    demos/nav/src/Internal.h, demos/cli/Commands.h                    -> ARCNAV_NAV_INTERNAL_, ARCNAV_CLI_COMMANDS_
    tests/stack/StackTestSupport.h                                    -> ARCNAV_TESTS_STACK_STACK_TEST_SUPPORT_

Usage: check-headers.py [--fix] [ROOT]. Exits 1 listing every file that breaks a rule (--fix rewrites the guards).
"""
import pathlib
import re
import subprocess
import sys

LICENCE = "Software License Agreement (BSD License)"


def words(name):
    """CamelCase -> CAMEL_CASE; runs of capitals stay together (FclEngine -> FCL_ENGINE, MapIO -> MAP_IO)."""
    s = re.sub(r"([a-z])([A-Z])", r"\1_\2", name)
    s = re.sub(r"([A-Z]+)([A-Z][a-z])", r"\1_\2", s)
    return s.upper()


def guard(path):
    parts = list(path.with_suffix("").parts)
    if parts[:2] == ["src", "ompl"]:  # OMPL's own rule: each folder and file name in upper case
        return "_".join(p.upper() for p in parts[1:]) + "_"
    if "arcnav" in parts:  # an include root: what follows arcnav/ names it
        parts = parts[parts.index("arcnav") + 1:]
    elif parts[0] == "tests":
        parts = ["tests"] + parts[1:]
    else:  # demos/nav/src/Internal.h -> nav, Internal
        parts = [parts[1]] + [p for p in parts[2:] if p not in ("src", "include", "apps")]
    return "ARCNAV_" + "_".join(words(p) for p in parts) + "_"


def main(argv):
    fix = "--fix" in argv
    args = [a for a in argv if a != "--fix"]
    root = pathlib.Path(args[0] if args else ".").resolve()
    files = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard", "*.h", "*.cpp"],
                           cwd=root, capture_output=True, text=True, check=True).stdout.split()
    bad = []
    for name in files:
        rel = pathlib.Path(name)
        text = (root / rel).read_text()
        if LICENCE not in text[:2000]:
            bad.append(f"{rel}: no BSD licence block at the top")
        if rel.suffix != ".h":
            continue
        m = re.search(r"^#ifndef (\w+)\n#define \1\n", text, re.M)
        want = guard(rel)
        if not m:
            bad.append(f"{rel}: no include guard (#ifndef/#define); expected {want}")
        else:
            end = re.search(r"^#endif // (\w+)\s*\Z", text, re.M)
            if m.group(1) == want and (not end or end.group(1) == want):
                continue
            if fix:
                if end:
                    text = text[:end.start()] + f"#endif // {want}\n"
                text = text.replace(m.group(0), f"#ifndef {want}\n#define {want}\n", 1)
                (root / rel).write_text(text)
            else:
                bad.append(f"{rel}: include guard {m.group(1)}; expected {want}")
    for line in bad:
        print(line)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
