#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Runs scripts/upstream/make-fix-branches.sh on a small git repository and two fake reports (a patch that applies and,
# in a second run, one that does not): one branch per fix with the report's title as its subject, the checkout back on
# its commit, and nothing made when a patch does not apply or a branch exists.
#   tests/upstream/make-fix-branches-test.sh [REPOSITORY_ROOT]
set -uo pipefail
repo="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
script="$repo/scripts/upstream/make-fix-branches.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
check() { # check DESCRIPTION COMMAND...
    local what="$1"
    shift
    if "$@"; then echo "ok: $what"; else fail "$what"; fi
}
export GIT_AUTHOR_NAME=test GIT_AUTHOR_EMAIL=test@example.com GIT_COMMITTER_NAME=test GIT_COMMITTER_EMAIL=test@example.com

t="$work/ompl"
mkdir -p "$t/src" "$work/reports/good-fix" "$work/reports/bad-fix"
printf 'line one\nline two\nline three\n' >"$t/src/file.cpp"
git -C "$t" init -q && git -C "$t" add -A && git -C "$t" commit -q -m base
base="$(git -C "$t" rev-parse HEAD)"
printf '# The good fault: `x` breaks\n\nText.\n' >"$work/reports/good-fix/README.md"
cat >"$work/reports/good-fix/fix.patch" <<'PATCH'
--- a/src/file.cpp
+++ b/src/file.cpp
@@ -1,3 +1,3 @@
 line one
-line two
+line 2
 line three
PATCH
printf '# The bad fault\n' >"$work/reports/bad-fix/README.md"
sed 's/^-line two/-line absent/; s/^+line 2/+line none/' "$work/reports/good-fix/fix.patch" >"$work/reports/bad-fix/fix.patch"

# A patch that does not apply: nothing is made.
check "a patch that does not apply stops the script" bash -c '! "$1" --reports "$2" "$3" >/dev/null 2>&1' _ \
    "$script" "$work/reports" "$t"
check "... and no branch is made" bash -c '[[ -z "$(git -C "$1" branch --list "fix/*")" ]]' _ "$t"

# The good one alone: one branch, one commit on the base, the title as subject.
check "the good fix makes its branch" "$script" --reports "$work/reports" "$t" good-fix
check "the branch is one commit on the base" bash -c \
    '[[ "$(git -C "$1" rev-parse fix/good-fix~1)" == "$2" ]]' _ "$t" "$base"
check "its subject is the report's title" bash -c \
    '[[ "$(git -C "$1" log -1 --format=%s fix/good-fix)" == "The good fault: x breaks" ]]' _ "$t"
check "its tree has the patched file" bash -c \
    '[[ "$(git -C "$1" show fix/good-fix:src/file.cpp | sed -n 2p)" == "line 2" ]]' _ "$t"
check "the checkout is back on its commit" bash -c '[[ "$(git -C "$1" rev-parse HEAD)" == "$2" ]]' _ "$t" "$base"
check "a branch that exists stops the script" bash -c '! "$1" --reports "$2" "$3" good-fix >/dev/null 2>&1' _ \
    "$script" "$work/reports" "$t"
check "--prefix names the branch" "$script" --reports "$work/reports" --prefix other "$t" good-fix
check "... other/good-fix exists" git -C "$t" show-ref --verify --quiet refs/heads/other/good-fix

if [[ $failures -gt 0 ]]; then
    echo "$failures check(s) failed"
    exit 1
fi
echo "all checks passed"
