#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Turns the proposed fixes of scripts/upstream/reports (each report's fix.patch, a diff against OMPL's release) into
# one git branch per fix in an OMPL checkout, each made from the checked-out commit with one commit whose subject is
# the report's title, so that each fix can be built, tested with OMPL's own tests and offered on its own.
set -Eeuo pipefail

usage() {
    cat <<'EOF'
Usage: scripts/upstream/make-fix-branches.sh [--prefix PREFIX] [--reports DIR] OMPL_CHECKOUT [REPORT ...]

For each report of scripts/upstream/reports that has a fix.patch (or each REPORT named), creates the branch
PREFIX/REPORT (default prefix: fix) of OMPL_CHECKOUT from its checked-out commit, with the patch as one commit.
Checks every patch first (git apply --check) and stops, naming the report, before any branch is made if one does not
apply or if a branch exists already. OMPL_CHECKOUT must have no uncommitted changes to tracked files. Commit identity:
GIT_AUTHOR_NAME/EMAIL and GIT_COMMITTER_NAME/EMAIL from the environment, else the checkout's configuration, else
"ARC Nav authors <arcnav@users.noreply.github.com>". The checkout is left on the commit it was on.

Options:
  --prefix PREFIX   the branches' prefix (default: fix)
  --reports DIR     the reports' folder (default: this script's reports/)
  -h, --help        print this help
EOF
}

die() {
    echo "make-fix-branches.sh: $*" >&2
    exit 1
}

prefix=fix
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/reports"
ompl=""
reports=()
while [[ $# -gt 0 ]]; do
    case "$1" in
        -h | --help)
            usage
            exit 0
            ;;
        --prefix)
            [[ $# -ge 2 ]] || die "--prefix needs a name"
            prefix="$2"
            shift 2
            ;;
        --reports)
            [[ $# -ge 2 ]] || die "--reports needs a folder"
            here="$(cd "$2" && pwd)" || die "$2: no such folder"
            shift 2
            ;;
        -*) die "unknown option '$1' (see --help)" ;;
        *)
            if [[ -z "$ompl" ]]; then ompl="$1"; else reports+=("$1"); fi
            shift
            ;;
    esac
done
[[ -n "$ompl" ]] || {
    usage >&2
    exit 2
}
[[ -d "$ompl" ]] && git -C "$ompl" rev-parse --git-dir >/dev/null 2>&1 || die "$ompl: not a git work tree"
[[ -z "$(git -C "$ompl" status --porcelain --untracked-files=no)" ]] ||
    die "$ompl: uncommitted changes to tracked files; commit or stash them first"
if [[ ${#reports[@]} -eq 0 ]]; then
    for patch in "$here"/*/fix.patch; do reports+=("$(basename "$(dirname "$patch")")"); done
fi
[[ ${#reports[@]} -gt 0 ]] || die "no report has a fix.patch"

# shellcheck source=identity.sh
source "$(dirname "${BASH_SOURCE[0]}")/identity.sh"
export_commit_identity "$ompl"

for report in "${reports[@]}"; do
    patch="$here/$report/fix.patch"
    [[ -f "$patch" ]] || die "$report: no fix.patch in $here/$report"
    git -C "$ompl" show-ref --verify --quiet "refs/heads/$prefix/$report" && die "$report: branch $prefix/$report exists"
    git -C "$ompl" apply --check "$patch" || die "$report: fix.patch does not apply to $(git -C "$ompl" rev-parse --short HEAD)"
done

base="$(git -C "$ompl" rev-parse HEAD)"
start="$(git -C "$ompl" symbolic-ref -q --short HEAD || echo "$base")"
trap 'git -C "$ompl" checkout -q "$start"' EXIT
for report in "${reports[@]}"; do
    title="$(head -n 1 "$here/$report/README.md" | sed 's/^# *//; s/`//g')"
    git -C "$ompl" checkout -q -b "$prefix/$report" "$base"
    git -C "$ompl" apply --index "$here/$report/fix.patch"
    git -C "$ompl" commit -q -m "$title" -m "The fix proposed in ARC Nav's report $report (its README.md: steps, root cause, reproducer)."
    echo "$prefix/$report: $(git -C "$ompl" log --oneline -1)"
done
