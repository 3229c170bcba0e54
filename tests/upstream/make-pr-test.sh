#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Runs scripts/upstream/make-pr.sh on a small fake OMPL tree (the anchor lines the script needs, and little else,
# made here as a git repository in a temporary folder) and checks the branch: four commits, their subjects and files,
# the planner folder identical to this repository's, every insertion next to its anchor; then the failures: a second
# run on the same tree, an uncommitted change, a missing anchor, an anchor found twice. Needs bash, git and python3.
#   tests/upstream/make-pr-test.sh [REPOSITORY_ROOT]
set -euo pipefail

repo="$(cd "${1:-$(dirname "${BASH_SOURCE[0]}")/../..}" && pwd)"
script="$repo/scripts/upstream/make-pr.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Keep the user's and the system's git configuration out: the fixed identity must be used.
export HOME="$work/home" GIT_CONFIG_NOSYSTEM=1 GIT_CONFIG_GLOBAL=/dev/null
unset GIT_AUTHOR_NAME GIT_AUTHOR_EMAIL GIT_COMMITTER_NAME GIT_COMMITTER_EMAIL GIT_DIR GIT_WORK_TREE
mkdir -p "$HOME"

failures=0
fail() {
    echo "FAIL: $*" >&2
    failures=$((failures + 1))
}
check() { # check DESCRIPTION COMMAND...
    local what="$1"
    shift
    if "$@"; then echo "ok: $what"; else fail "$what"; fi
}

# --- The fake OMPL tree: per file, the anchor lines (with OMPL's indentation) between neighbours -------------------
make_tree() { # make_tree DIR
    local t="$1"
    mkdir -p "$t"/src/ompl/geometric/planners/informedtrees "$t"/tests/geometric/2d "$t"/tests/pytests \
        "$t"/demos/multilevel "$t"/doc/markdown "$t"/py-bindings/geometric
    echo "fake" >"$t/src/ompl/geometric/planners/informedtrees/BITstar.h"
    cat >"$t/tests/geometric/2d/2dcircles_optimize.cpp" <<'EOF'
#include "ompl/geometric/planners/informedtrees/BITstar.h"
#include "ompl/geometric/planners/cforest/CForest.h"

class ABITstarTest : public TestPlanner
{
};

OMPL_PLANNER_TEST(BITstar)
OMPL_PLANNER_TEST(CForest)
EOF
    cat >"$t/demos/OptimalPlanning.cpp" <<'EOF'
#include <ompl/geometric/planners/informedtrees/BITstar.h>
enum optimalPlanner
{
    PLANNER_BITSTAR,
    PLANNER_BLITSTAR,
};
    switch (plannerType)
    {
        case PLANNER_BLITSTAR:
        {
        }
    }
        "AORRTC, BFMTstar, BITstar, BLITstar, CForest, "
    else if (boost::iequals("BLITstar", plannerStr))
    {
    }
EOF
    cat >"$t/demos/multilevel/MultiLevelPlanningCommon.h" <<'EOF'
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
EOF
    cat >"$t/demos/multilevel/MultiLevelPlanningHyperCubeBenchmark.cpp" <<'EOF'
{
    addPlanner(benchmark, std::make_shared<ABITstar>(si), range);
}
EOF
    cat >"$t/doc/markdown/planners.md" <<'EOF'
  - [Effort Informed Trees (EIT*)](\ref gEITstar)<br> An anytime planner.
  - [Lower Bound Tree RRT (LBTRRT)](\ref gLBTRRT)<br> An asymptotically near-optimal version of RRT.
EOF
    cat >"$t/doc/markdown/releaseNotes.md" <<'EOF'
# Release Notes {#releaseNotes}

## OMPL 2.0.2 (August 14, 2026)
EOF
    cat >"$t/py-bindings/geometric/init.h" <<'EOF'
namespace ompl::binding::geometric
{
    void initPlannersInformedtrees_BITstar(nanobind::module_ &m);
}
EOF
    mkdir -p "$t/py-bindings/base"
    cat >"$t/py-bindings/base/Planner.cpp" <<'EOF'
#include <nanobind/nanobind.h>
#include <nanobind/stl/function.h>
#include <nanobind/trampoline.h>
EOF
    cat >"$t/py-bindings/python.cpp" <<'EOF'
{
    ompl::binding::geometric::initPlannersInformedtrees_BITstar(geometric);
}
EOF
    cat >"$t/tests/pytests/test_optimal_planning.py" <<'EOF'
def test_bitstar():
    pass
EOF
    cat >"$t/demos/OptimalPlanning.py" <<'EOF'
def allocatePlanner(si, plannerType):
    if plannerType.lower() == "bitstar":
        return og.BITstar(si)
    elif plannerType.lower() == "fmtstar":
        return og.FMT(si)
        choices=[
            "BITstar",
            "FMTstar",
        ],
EOF
    git -C "$t" init -q -b main
    git -C "$t" add -A
    git -C "$t" -c user.name=Fake -c user.email=fake@example.org commit -q -m "fake OMPL 2.0.2"
    git -C "$t" tag 2.0.2
}

# expect FILE: the file equals standard input
expect() {
    local file="$1"
    if diff -u - "$file" >"$work/diff"; then
        echo "ok: $file"
    else
        fail "$file differs from what is expected:"
        cat "$work/diff" >&2
    fi
}

# --- 1. A successful run ------------------------------------------------------------------------------------------
t="$work/ompl"
make_tree "$t"
base="$(git -C "$t" rev-parse HEAD)"

check "--help prints the usage" bash -c '"$1" --help | grep -q "^Usage: scripts/upstream/make-pr.sh"' _ "$script"

if ! "$script" "$t" >"$work/out" 2>&1; then
    cat "$work/out" >&2
    fail "make-pr.sh on the fake tree"
    exit 1
fi
cat "$work/out"

check "the branch bitstar2 is checked out" test "$(git -C "$t" rev-parse --abbrev-ref HEAD)" = bitstar2
check "the work tree is clean" test -z "$(git -C "$t" status --porcelain)"
check "four commits" test "$(git -C "$t" rev-list --count "$base..bitstar2")" = 4

git -C "$t" log --reverse --format=%s "$base..bitstar2" >"$work/subjects"
expect "$work/subjects" <<'EOF'
Add 2BIT* (BITstar2), bidirectional Batch Informed Trees
Test BITstar2 with the other optimizing planners (2dcircles_optimize)
Add BITstar2 to the demos, the planner list and the release notes
Python bindings for BITstar2
EOF
check "every commit has a body" test "$(git -C "$t" log --format=%b "$base..bitstar2" | grep -c .)" -ge 16
check "the fixed identity (author and committer)" test \
    "$(git -C "$t" log --format='%an <%ae>|%cn <%ce>' "$base..bitstar2" | sort -u)" = \
    "ARC Nav authors <arcnav@users.noreply.github.com>|ARC Nav authors <arcnav@users.noreply.github.com>"

# The files of each commit.
mapfile -t commits < <(git -C "$t" rev-list --reverse "$base..bitstar2")
files_of() { git -C "$t" diff-tree --no-commit-id --name-only -r "$1" | sort; }
git -C "$repo" ls-files src/ompl/geometric/planners/bitstar2 | sort >"$work/planner-files"
files_of "${commits[0]}" >"$work/c1"
check "commit 1 holds exactly the planner folder's files" diff -u "$work/planner-files" "$work/c1"
check "the planner folder has its header" grep -qx "src/ompl/geometric/planners/bitstar2/BITstar2.h" "$work/c1"
same=1
while read -r f; do cmp -s "$repo/$f" "$t/$f" || {
    echo "differs: $f" >&2
    same=0
}; done <"$work/planner-files"
check "the planner files are this repository's, unchanged" test "$same" = 1
files_of "${commits[1]}" >"$work/c2"
expect "$work/c2" <<'EOF'
tests/geometric/2d/2dcircles_optimize.cpp
EOF
files_of "${commits[2]}" >"$work/c3"
expect "$work/c3" <<'EOF'
demos/OptimalPlanning.cpp
demos/multilevel/MultiLevelPlanningCommon.h
demos/multilevel/MultiLevelPlanningHyperCubeBenchmark.cpp
doc/markdown/planners.md
doc/markdown/releaseNotes.md
EOF
files_of "${commits[3]}" >"$work/c4"
expect "$work/c4" <<'EOF'
demos/OptimalPlanning.py
py-bindings/base/Planner.cpp
py-bindings/geometric/init.h
py-bindings/geometric/planners/bitstar2/BITstar2.cpp
py-bindings/python.cpp
tests/pytests/test_bitstar2.py
tests/pytests/test_optimal_planning.py
EOF
check "the binding is this repository's file" cmp -s "$repo/scripts/upstream/py-bindings/BITstar2.cpp" \
    "$t/py-bindings/geometric/planners/bitstar2/BITstar2.cpp"
check "the binding's pytest is this repository's file" cmp -s "$repo/scripts/upstream/py-bindings/test_bitstar2.py" \
    "$t/tests/pytests/test_bitstar2.py"

# The edits, whole files.
expect "$t/tests/geometric/2d/2dcircles_optimize.cpp" <<'EOF'
#include "ompl/geometric/planners/informedtrees/BITstar.h"
#include "ompl/geometric/planners/bitstar2/BITstar2.h"
#include "ompl/geometric/planners/cforest/CForest.h"

class BITstar2Test : public TestPlanner
{
protected:
    base::PlannerPtr newPlanner(const base::SpaceInformationPtr &si) const override
    {
        return std::make_shared<geometric::BITstar2>(si);
    }
};

class ABITstarTest : public TestPlanner
{
};

OMPL_PLANNER_TEST(BITstar)
OMPL_PLANNER_TEST(BITstar2)
OMPL_PLANNER_TEST(CForest)
EOF
expect "$t/demos/OptimalPlanning.cpp" <<'EOF'
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/bitstar2/BITstar2.h>
enum optimalPlanner
{
    PLANNER_BITSTAR,
    PLANNER_BITSTAR2,
    PLANNER_BLITSTAR,
};
    switch (plannerType)
    {
        case PLANNER_BITSTAR2:
        {
            return std::make_shared<og::BITstar2>(si);
            break;
        }
        case PLANNER_BLITSTAR:
        {
        }
    }
        "AORRTC, BFMTstar, BITstar, BITstar2, "
        "BLITstar, CForest, "
    else if (boost::iequals("BITstar2", plannerStr))
    {
        *plannerPtr = PLANNER_BITSTAR2;
    }
    else if (boost::iequals("BLITstar", plannerStr))
    {
    }
EOF
expect "$t/demos/multilevel/MultiLevelPlanningCommon.h" <<'EOF'
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/bitstar2/BITstar2.h>
EOF
expect "$t/demos/multilevel/MultiLevelPlanningHyperCubeBenchmark.cpp" <<'EOF'
{
    addPlanner(benchmark, std::make_shared<ABITstar>(si), range);
    addPlanner(benchmark, std::make_shared<BITstar2>(si), range);
}
EOF
expect "$t/py-bindings/geometric/init.h" <<'EOF'
namespace ompl::binding::geometric
{
    void initPlannersInformedtrees_BITstar(nanobind::module_ &m);
    void initPlannersBitstar2_BITstar2(nanobind::module_ &m);
}
EOF
expect "$t/py-bindings/base/Planner.cpp" <<'EOF'
#include <nanobind/nanobind.h>
#include <nanobind/stl/function.h>
#include <nanobind/stl/map.h>
#include <nanobind/trampoline.h>
EOF
expect "$t/py-bindings/python.cpp" <<'EOF'
{
    ompl::binding::geometric::initPlannersInformedtrees_BITstar(geometric);
    ompl::binding::geometric::initPlannersBitstar2_BITstar2(geometric);
}
EOF
expect "$t/tests/pytests/test_optimal_planning.py" <<'EOF'
def test_bitstar2():
    ss, si = create_simple_setup()

    planner = og.BITstar2(si)
    planner.setSamplesPerBatch(100)
    ss.setPlanner(planner)

    solved = ss.solve(1.0)
    assert solved, "BITstar2 should find a solution"


def test_bitstar():
    pass
EOF
expect "$t/demos/OptimalPlanning.py" <<'EOF'
def allocatePlanner(si, plannerType):
    if plannerType.lower() == "bitstar":
        return og.BITstar(si)
    elif plannerType.lower() == "bitstar2":
        return og.BITstar2(si)
    elif plannerType.lower() == "fmtstar":
        return og.FMT(si)
        choices=[
            "BITstar",
            "BITstar2",
            "FMTstar",
        ],
EOF
check "python files still compile" python3 -c 'import sys; [compile(open(f).read(), f, "exec") for f in sys.argv[1:]]' \
    "$t/tests/pytests/test_optimal_planning.py" "$t/demos/OptimalPlanning.py"
check "planners.md: the 2BIT* bullet right after EIT*'s, with the citation" python3 - "$t/doc/markdown/planners.md" <<'EOF'
import sys
lines = open(sys.argv[1]).read().splitlines()
assert len(lines) == 3 and lines[0].lstrip().startswith("- [Effort Informed Trees (EIT*)]"), lines
assert lines[1].startswith("  - [Bidirectional BIT* (2BIT*)](\\ref gBITstar2)<br> "), lines[1]
assert "arXiv:2111.06923" in lines[1] and lines[1].endswith("_It uses the general cost framework._"), lines[1]
EOF
check "releaseNotes.md: a section above the newest release, with the citation" python3 - \
    "$t/doc/markdown/releaseNotes.md" <<'EOF'
import sys
lines = open(sys.argv[1]).read().splitlines()
assert lines[:4] == ["# Release Notes {#releaseNotes}", "", "## Since OMPL 2.0.2", ""], lines[:4]
assert lines[4].startswith("- New geometric planner: [2BIT*](\\ref gBITstar2)") and "arXiv:2111.06923" in lines[4]
assert lines[5:] == ["", "## OMPL 2.0.2 (August 14, 2026)"], lines[5:]
EOF

# --- 2. A second run on the same tree fails and changes nothing ----------------------------------------------------
head_before="$(git -C "$t" rev-parse bitstar2)"
if "$script" "$t" >"$work/out" 2>&1; then fail "a second run succeeded"; fi
check "a second run names the existing branch" grep -q "branch 'bitstar2' exists already" "$work/out"
check "a second run leaves the branch as it was" test "$(git -C "$t" rev-parse bitstar2)" = "$head_before"
if "$script" --branch again "$t" >"$work/out" 2>&1; then fail "a second run with another branch name succeeded"; fi
check "a second run with another branch name finds the planner folder" \
    grep -q "src/ompl/geometric/planners/bitstar2 exists already" "$work/out"
check "... and makes no branch" test -z "$(git -C "$t" branch --list again)"

# --- 3. Uncommitted changes ---------------------------------------------------------------------------------------
t="$work/dirty"
make_tree "$t"
echo "// local change" >>"$t/demos/OptimalPlanning.cpp"
if "$script" "$t" >"$work/out" 2>&1; then fail "a run on a dirty tree succeeded"; fi
check "a dirty tree is refused" grep -q "uncommitted changes" "$work/out"
check "... without a branch" test -z "$(git -C "$t" branch --list bitstar2)"

# --- 4. A missing anchor (OMPL moved on): a clear message, nothing changed ----------------------------------------
t="$work/moved"
make_tree "$t"
sed -i '/OMPL_PLANNER_TEST(BITstar)/d' "$t/tests/geometric/2d/2dcircles_optimize.cpp"
git -C "$t" -c user.name=Fake -c user.email=fake@example.org commit -q -am "OMPL moved on"
moved_head="$(git -C "$t" rev-parse HEAD)"
if "$script" "$t" >"$work/out" 2>&1; then fail "a run with a missing anchor succeeded"; fi
cat "$work/out"
check "the message names the file and the anchor" grep -qF \
    "tests/geometric/2d/2dcircles_optimize.cpp: anchor line not found, expected once: 'OMPL_PLANNER_TEST(BITstar)'" \
    "$work/out"
check "... and makes no branch" test -z "$(git -C "$t" branch --list bitstar2)"
check "... and changes no file" test -z "$(git -C "$t" status --porcelain)"
check "... and no commit" test "$(git -C "$t" rev-parse HEAD)" = "$moved_head"

# A missing file is a missing anchor too.
t="$work/nofile"
make_tree "$t"
git -C "$t" rm -q demos/multilevel/MultiLevelPlanningCommon.h
git -C "$t" -c user.name=Fake -c user.email=fake@example.org commit -q -m "multilevel demos moved"
if "$script" "$t" >"$work/out" 2>&1; then fail "a run with a missing file succeeded"; fi
check "a missing file names the file and its anchor" grep -qF \
    "demos/multilevel/MultiLevelPlanningCommon.h: file not found, so neither is its anchor line" "$work/out"

# --- 5. An anchor found twice is ambiguous ------------------------------------------------------------------------
t="$work/twice"
make_tree "$t"
echo "    addPlanner(benchmark, std::make_shared<ABITstar>(si), range);" \
    >>"$t/demos/multilevel/MultiLevelPlanningHyperCubeBenchmark.cpp"
git -C "$t" -c user.name=Fake -c user.email=fake@example.org commit -q -am "two ABIT* entries"
if "$script" "$t" >"$work/out" 2>&1; then fail "a run with an ambiguous anchor succeeded"; fi
check "an anchor found twice is named with its lines" grep -qF \
    "MultiLevelPlanningHyperCubeBenchmark.cpp: anchor line found 2 times (lines 2, 4)" "$work/out"

# --- 6. The identity from the environment -------------------------------------------------------------------------
t="$work/identity"
make_tree "$t"
GIT_AUTHOR_NAME="A Maintainer" GIT_AUTHOR_EMAIL=maintainer@example.org "$script" "$t" >/dev/null
check "the environment's identity, for author and committer" test \
    "$(git -C "$t" log --format='%an <%ae>|%cn <%ce>' 2.0.2..bitstar2 | sort -u)" = \
    "A Maintainer <maintainer@example.org>|A Maintainer <maintainer@example.org>"

if [[ $failures -gt 0 ]]; then
    echo "$failures check(s) failed" >&2
    exit 1
fi
echo "all checks passed"
