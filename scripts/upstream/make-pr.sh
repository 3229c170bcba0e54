#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Applies the 2BIT* contribution to a checkout of OMPL's newest release as a new git branch with four commits:
#   1. the planner folder src/ompl/geometric/planners/bitstar2/ (this repository's files, unchanged);
#   2. BITstar2 in OMPL's optimizing-planner tests (tests/geometric/2d/2dcircles_optimize.cpp);
#   3. BITstar2 in the optimal-planning demo, the multilevel hypercube benchmark demo, doc/markdown/planners.md and
#      doc/markdown/releaseNotes.md;
#   4. the Python binding (py-bindings), its pytests and the choice in demos/OptimalPlanning.py.
# Every edit of an OMPL file is a small insertion next to an anchor line that names BIT*, ABIT*, BLIT* or EIT* (the
# table EDITS below); the script checks every anchor before it creates the branch and stops, naming the file and the
# anchor, when one is missing or not unique (OMPL moved on). See DEVELOPERS.md.
set -Eeuo pipefail

usage() {
    cat <<'EOF'
Usage: scripts/upstream/make-pr.sh [--branch NAME] OMPL_CHECKOUT

Applies 2BIT* (ompl::geometric::BITstar2) to OMPL_CHECKOUT, a git work tree of OMPL (2.x, its newest release tag
checked out, no uncommitted changes to tracked files), as the new branch NAME (default: bitstar2) made from the
checked-out commit, in four commits: the planner folder; the tests; demos and docs; Python bindings.

Commit identity: GIT_AUTHOR_NAME/EMAIL and GIT_COMMITTER_NAME/EMAIL from the environment, else the checkout's
user.name/user.email, else "ARC Nav authors <arcnav@users.noreply.github.com>". No git configuration is changed.

Fails without changing anything when NAME exists already, when the checkout has uncommitted changes, when it already
has src/ompl/geometric/planners/bitstar2, or when an anchor line is not found exactly once.

Options:
  --branch NAME   the branch to create (default: bitstar2)
  -h, --help      print this help
EOF
}

die() {
    echo "make-pr.sh: $*" >&2
    exit 1
}

branch=bitstar2
ompl=""
while [[ $# -gt 0 ]]; do
    case "$1" in
        -h | --help)
            usage
            exit 0
            ;;
        --branch)
            [[ $# -ge 2 ]] || die "--branch needs a name"
            branch="$2"
            shift 2
            ;;
        -*) die "unknown option '$1' (see --help)" ;;
        *)
            [[ -z "$ompl" ]] || die "one OMPL_CHECKOUT only (see --help)"
            ompl="$1"
            shift
            ;;
    esac
done
[[ -n "$ompl" ]] || {
    usage >&2
    exit 2
}

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
planner_dir=src/ompl/geometric/planners/bitstar2
binding_src="$repo/scripts/upstream/py-bindings/BITstar2.cpp"
binding_dst=py-bindings/geometric/planners/bitstar2/BITstar2.cpp
pytest_src="$repo/scripts/upstream/py-bindings/test_bitstar2.py"
pytest_dst=tests/pytests/test_bitstar2.py

# --- The checkout -------------------------------------------------------------------------------------------------
[[ -d "$ompl" ]] || die "$ompl: no such directory"
ompl="$(cd "$ompl" && pwd)"
top="$(git -C "$ompl" rev-parse --show-toplevel 2>/dev/null)" || die "$ompl: not a git work tree"
[[ "$top" == "$ompl" ]] || die "$ompl: not the top of its git work tree ($top is)"
[[ -d "$ompl/src/ompl/geometric/planners" ]] || die "$ompl: no src/ompl/geometric/planners: not an OMPL checkout"
if git -C "$ompl" show-ref --verify --quiet "refs/heads/$branch"; then
    die "$ompl: branch '$branch' exists already (the contribution is applied there?); delete it" \
        "(git -C $ompl branch -D $branch) or choose another with --branch"
fi
[[ -z "$(git -C "$ompl" status --porcelain --untracked-files=no)" ]] ||
    die "$ompl: uncommitted changes to tracked files; commit or stash them first"
[[ ! -e "$ompl/$planner_dir" ]] || die "$ompl: $planner_dir exists already"
[[ ! -e "$ompl/$binding_dst" ]] || die "$ompl: $binding_dst exists already"
[[ ! -e "$ompl/$pytest_dst" ]] || die "$ompl: $pytest_dst exists already"

mapfile -t planner_files < <(git -C "$repo" ls-files "$planner_dir")
[[ ${#planner_files[@]} -gt 0 ]] || die "$repo: no files under $planner_dir"
[[ -f "$binding_src" ]] || die "$binding_src: missing"
[[ -f "$pytest_src" ]] || die "$pytest_src: missing"

# --- Identity: the environment, else the checkout's configuration, else the project's ------------------------------
# shellcheck source=identity.sh
source "$(dirname "${BASH_SOURCE[0]}")/identity.sh"
export_commit_identity "$ompl"

# --- The edits ----------------------------------------------------------------------------------------------------
# edit.py GROUP check|apply: the insertions of one commit group (or of "all"). An anchor is the start of a line, leading
# white space ignored, that must occur exactly once in its file. Inserted lines take the anchor line's indentation
# (indent None), a fixed indentation (a string) or the anchor's less N characters (an integer); "inline" inserts text
# into the anchor line itself, after a given substring ({indent} in it: the anchor line's indentation).
edit() {
    python3 - "$ompl" "$@" <<'PY'
import pathlib
import sys

root, group, mode = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3]

CITATION = ("M. Schlosser et al., ARC Nav - A 3D Navigation Stack for Autonomous Robots, "
            "[arXiv:2111.06923](https://arxiv.org/abs/2111.06923), 2021")

# (group, file, anchor, where, text, indent); where: before | after | inline (text = (after this substring, insert))
EDITS = [
    ("tests", "tests/geometric/2d/2dcircles_optimize.cpp",
     '#include "ompl/geometric/planners/informedtrees/BITstar.h"', "after",
     ['#include "ompl/geometric/planners/bitstar2/BITstar2.h"'], None),
    ("tests", "tests/geometric/2d/2dcircles_optimize.cpp",
     "class ABITstarTest : public TestPlanner", "before",
     ["class BITstar2Test : public TestPlanner",
      "{",
      "protected:",
      "    base::PlannerPtr newPlanner(const base::SpaceInformationPtr &si) const override",
      "    {",
      "        return std::make_shared<geometric::BITstar2>(si);",
      "    }",
      "};",
      ""], None),
    ("tests", "tests/geometric/2d/2dcircles_optimize.cpp",
     "OMPL_PLANNER_TEST(BITstar)", "after",
     ["OMPL_PLANNER_TEST(BITstar2)"], None),

    ("demos-docs", "demos/OptimalPlanning.cpp",
     "#include <ompl/geometric/planners/informedtrees/BITstar.h>", "after",
     ["#include <ompl/geometric/planners/bitstar2/BITstar2.h>"], None),
    ("demos-docs", "demos/OptimalPlanning.cpp",
     "PLANNER_BITSTAR,", "after",
     ["PLANNER_BITSTAR2,"], None),
    ("demos-docs", "demos/OptimalPlanning.cpp",
     "case PLANNER_BLITSTAR:", "before",
     ["case PLANNER_BITSTAR2:",
      "{",
      "    return std::make_shared<og::BITstar2>(si);",
      "    break;",
      "}"], None),
    ("demos-docs", "demos/OptimalPlanning.cpp",
     '"AORRTC, BFMTstar, BITstar, BLITstar,', "inline",
     ("BITstar, ", 'BITstar2, "\n{indent}"'), None),  # the line is split so that it stays within 120 columns
    ("demos-docs", "demos/OptimalPlanning.cpp",
     'else if (boost::iequals("BLITstar", plannerStr))', "before",
     ['else if (boost::iequals("BITstar2", plannerStr))',
      "{",
      "    *plannerPtr = PLANNER_BITSTAR2;",
      "}"], None),
    ("demos-docs", "demos/multilevel/MultiLevelPlanningCommon.h",
     "#include <ompl/geometric/planners/informedtrees/ABITstar.h>", "after",
     ["#include <ompl/geometric/planners/bitstar2/BITstar2.h>"], None),
    ("demos-docs", "demos/multilevel/MultiLevelPlanningHyperCubeBenchmark.cpp",
     "addPlanner(benchmark, std::make_shared<ABITstar>(si), range);", "after",
     ["addPlanner(benchmark, std::make_shared<BITstar2>(si), range);"], None),
    ("demos-docs", "doc/markdown/planners.md",
     "- [Effort Informed Trees (EIT*)](\\ref gEITstar)<br>", "after",
     ["- [Bidirectional BIT* (2BIT*)](\\ref gBITstar2)<br> A bidirectional, almost-surely asymptotically optimal "
      "version of BIT*: a forward and a reverse tree share one batch of informed samples and one ordered, lazy edge "
      "queue, and RRT-Connect-style connection attempts between the trees find first solutions fast "
      f"({CITATION}). _It uses the general cost framework._"], None),
    ("demos-docs", "doc/markdown/releaseNotes.md",
     "# Release Notes {#releaseNotes}", "after",
     ["",
      "## Since OMPL 2.0.2",
      "",
      "- New geometric planner: [2BIT*](\\ref gBITstar2) (ompl::geometric::BITstar2), bidirectional Batch Informed "
      "Trees, an almost-surely asymptotically optimal planner that searches a forward and a reverse tree over one set "
      f"of informed samples ({CITATION})."], ""),

    ("python", "py-bindings/geometric/init.h",
     "void initPlannersInformedtrees_BITstar(nanobind::module_ &m);", "after",
     ["void initPlannersBitstar2_BITstar2(nanobind::module_ &m);"], None),
    # OMPL 2.0.2's binding of Planner::getPlannerProgressProperties() returns a std::map, whose nanobind type caster
    # this file does not include: every planner's progress properties fail to convert in Python without it.
    ("python", "py-bindings/base/Planner.cpp",
     "#include <nanobind/stl/function.h>", "after",
     ["#include <nanobind/stl/map.h>"], None),
    ("python", "py-bindings/python.cpp",
     "ompl::binding::geometric::initPlannersInformedtrees_BITstar(geometric);", "after",
     ["ompl::binding::geometric::initPlannersBitstar2_BITstar2(geometric);"], None),
    ("python", "tests/pytests/test_optimal_planning.py",
     "def test_bitstar():", "before",
     ["def test_bitstar2():",
      "    ss, si = create_simple_setup()",
      "",
      "    planner = og.BITstar2(si)",
      "    planner.setSamplesPerBatch(100)",
      "    ss.setPlanner(planner)",
      "",
      "    solved = ss.solve(1.0)",
      '    assert solved, "BITstar2 should find a solution"',
      "",
      ""], ""),
    ("python", "demos/OptimalPlanning.py",
     "return og.BITstar(si)", "after",
     ['elif plannerType.lower() == "bitstar2":',
      "    return og.BITstar2(si)"], 4),
    ("python", "demos/OptimalPlanning.py",
     '"BITstar",', "after",
     ['"BITstar2",'], None),
]


def locate(lines, path, anchor):
    hits = [i for i, line in enumerate(lines) if line.lstrip().startswith(anchor)]
    if len(hits) != 1:
        what = "not found" if not hits else f"found {len(hits)} times (lines {', '.join(str(i + 1) for i in hits)})"
        sys.exit(f"make-pr.sh: {path}: anchor line {what}, expected once: '{anchor}' "
                 "(OMPL moved on: update the EDITS table of scripts/upstream/make-pr.sh)")
    return hits[0]


selected = [e for e in EDITS if group in ("all", e[0])]
if not selected:
    sys.exit(f"make-pr.sh: no edits in group '{group}'")
by_file = {}
for e in selected:
    by_file.setdefault(e[1], []).append(e)
for path, edits in by_file.items():
    file = root / path
    if not file.is_file():
        sys.exit(f"make-pr.sh: {path}: file not found, so neither is its anchor line '{edits[0][2]}' "
                 "(OMPL moved on: update the EDITS table of scripts/upstream/make-pr.sh)")
    text = file.read_text()
    lines = text.split("\n")
    for _, _, anchor, where, new, indent in edits:
        i = locate(lines, path, anchor)
        if where == "inline":
            after, insert = new
            pos = lines[i].find(after)
            if pos < 0:
                sys.exit(f"make-pr.sh: {path}: anchor line '{anchor}' has no '{after}'")
            own = lines[i][:len(lines[i]) - len(lines[i].lstrip())]
            insert = insert.replace("{indent}", own)
            lines[i] = lines[i][:pos + len(after)] + insert + lines[i][pos + len(after):]
            continue
        if not isinstance(indent, str):
            own = lines[i][:len(lines[i]) - len(lines[i].lstrip())]
            indent = own[:max(0, len(own) - (indent or 0))]
        block = [indent + line if line else "" for line in new]
        at = i + 1 if where == "after" else i
        lines[at:at] = block
    if mode == "apply":
        file.write_text("\n".join(lines))
    print(path)
PY
}

# Check every anchor before anything changes.
edit all check >/dev/null

base="$(git -C "$ompl" rev-parse --short HEAD)"
described="$(git -C "$ompl" describe --tags --always HEAD)"
trap 'echo "make-pr.sh: stopped part-way; the branch $branch of $ompl is incomplete (remove it with:" \
    "git -C $ompl checkout - && git -C $ompl branch -D $branch)" >&2' ERR
git -C "$ompl" checkout -q -b "$branch"

commit() { # commit SUBJECT BODY FILE...
    local subject="$1" body="$2"
    shift 2
    git -C "$ompl" add -- "$@"
    git -C "$ompl" commit -q -m "$subject" -m "$body" -- "$@"
}

# 1. The planner folder, exactly this repository's files.
for f in "${planner_files[@]}"; do
    mkdir -p "$ompl/$(dirname "$f")"
    cp "$repo/$f" "$ompl/$f"
done
commit "Add 2BIT* (BITstar2), bidirectional Batch Informed Trees" \
"2BIT* is a bidirectional, almost-surely asymptotically optimal version of BIT*.
A forward tree rooted at the start states and a reverse tree rooted at goal
states share one batch of informed samples and one ordered, lazy edge queue;
edges between the trees are part of that search, so the planner keeps BIT*'s
guarantees. After every expansion it also tries to connect the two trees from
the new vertex (to its nearest vertex in the other tree or to a random one),
which finds first solutions about as fast as RRT-Connect.

The sources live in geometric/planners/bitstar2/ (BIT*'s old layout: the
planner, datastructures/ and src/) and are picked up by the existing globs;
there is no CMake change. Reference: M. Schlosser et al., ARC Nav - A 3D
Navigation Stack for Autonomous Robots, arXiv:2111.06923, 2021." \
    "$planner_dir"

# 2. OMPL's tests.
list="$(edit tests apply)"
mapfile -t files <<<"$list"
commit "Test BITstar2 with the other optimizing planners (2dcircles_optimize)" \
"Adds a BITstar2Test case to tests/geometric/2d/2dcircles_optimize.cpp, next
to BIT*, ABIT*, AIT* and EIT*: repeated short solves on the 2D circles
problems, the cost never increasing and every solution marked optimized
correctly." \
    "${files[@]}"

# 3. Demos, benchmark demo and documentation.
list="$(edit demos-docs apply)"
mapfile -t files <<<"$list"
commit "Add BITstar2 to the demos, the planner list and the release notes" \
"- demos/OptimalPlanning.cpp: BITstar2 as a planner choice (-p BITstar2);
- demos/multilevel/MultiLevelPlanningHyperCubeBenchmark.cpp: BITstar2 in
  the benchmark's planner list, next to BIT* and ABIT*;
- doc/markdown/planners.md: a bullet among the optimizing planners, after
  EIT*, linking to the planner's documentation (gBITstar2);
- doc/markdown/releaseNotes.md: the new planner, with its citation
  (M. Schlosser et al., arXiv:2111.06923, 2021)." \
    "${files[@]}"

# 4. Python bindings.
mkdir -p "$ompl/$(dirname "$binding_dst")"
cp "$binding_src" "$ompl/$binding_dst"
cp "$pytest_src" "$ompl/$pytest_dst"
list="$(edit python apply)"
mapfile -t files <<<"$list"
commit "Python bindings for BITstar2" \
"Binds ompl::geometric::BITstar2 (solve, getPlannerData, setup/clear, its
progress and parameters) as ompl.geometric.BITstar2, registered after BITstar
as the py-bindings README describes; adds test_bitstar2 to
tests/pytests/test_optimal_planning.py, tests/pytests/test_bitstar2.py
(planning in R^2 and SE(2), every parameter set from Python, the progress
properties read during solve(), the planner data and a second query after
clear()) and BITstar2 to the choices of demos/OptimalPlanning.py.

py-bindings/base/Planner.cpp includes nanobind's std::map caster, without
which Planner.getPlannerProgressProperties() fails to convert its result for
every planner (Unable to convert function return value to a Python type)." \
    "$binding_dst" "$pytest_dst" "${files[@]}"

trap - ERR
echo "make-pr.sh: branch $branch of $ompl, on $described ($base):"
git -C "$ompl" log --oneline "$base..$branch"
