#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The whole test suite: installs what is missing, builds, runs every ctest suite, then the planner
# suite under AddressSanitizer + UBSan and the threaded tests under ThreadSanitizer.
#   scripts/test.sh            everything
#   scripts/test.sh --quick    the Release suites only
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
QUICK=0
for arg in "$@"; do
    case "$arg" in
        --quick) QUICK=1 ;;
        *) echo "test.sh: unknown option '$arg' (use --quick or nothing)" >&2; exit 2 ;;
    esac
done
"$ROOT/scripts/install-deps.sh"
JOBS="${ARCNAV_JOBS:-$(nproc)}"

echo "== Release build and all suites"
"$ROOT/scripts/build.sh" "$ROOT/build" -DCMAKE_BUILD_TYPE=Release
(cd "$ROOT/build" && ctest --output-on-failure -j "$JOBS")
[ "$QUICK" -eq 1 ] && exit 0

# Sanitizer trees build only the planner and its tests.
SAN_ARGS=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DARCNAV_BUILD_WORLD=OFF -DARCNAV_BUILD_DEMOS=OFF
          -DARCNAV_BUILD_BENCHMARKS=OFF "-DARCNAV_COMPONENTS=^planner$")
echo "== AddressSanitizer + UBSan: planner suite"
"$ROOT/scripts/build.sh" "$ROOT/build-asan" "${SAN_ARGS[@]}" "-DARCNAV_SANITIZE=address;undefined"
(cd "$ROOT/build-asan" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --output-on-failure -j "$JOBS" -L planner)

echo "== ThreadSanitizer: threaded tests"
"$ROOT/scripts/build.sh" "$ROOT/build-tsan" "${SAN_ARGS[@]}" -DARCNAV_SANITIZE=thread
(cd "$ROOT/build-tsan" && TSAN_OPTIONS=halt_on_error=1 ctest --output-on-failure -L tsan)
