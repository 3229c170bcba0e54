#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Runs one reproducer of scripts/upstream/reports and checks that its report still holds against the OMPL it was
# built with: the reproducer either shows the fault (exit 1 and a line "FAULT: ...") or says that the fault is gone
# (exit 0 and a line "FIXED: ..."); a reproducer of a planner this OMPL lacks says so (exit 77 and a line "SKIP: ...",
# ctest's skip). Anything else (another exit code, a crash of the reproducer itself, no verdict)
# fails: the report no longer describes what happens.
#   tests/upstream/report-test.sh REPRODUCER
set -uo pipefail
[[ $# -eq 1 ]] || {
    echo "usage: report-test.sh REPRODUCER" >&2
    exit 2
}
out="$("$1" 2>&1)"
code=$?
printf '%s\n' "$out"
if [[ $code -eq 1 ]] && grep -q '^FAULT: ' <<<"$out"; then
    echo "report-test: the fault shows with this OMPL"
    exit 0
fi
if [[ $code -eq 0 ]] && grep -q '^FIXED: ' <<<"$out"; then
    echo "report-test: the fault does not show with this OMPL"
    exit 0
fi
if [[ $code -eq 77 ]] && grep -q '^SKIP: ' <<<"$out"; then
    exit 77
fi
echo "report-test: $1 exited with $code without its verdict line (FAULT: with exit 1, FIXED: with exit 0)" >&2
exit 1
