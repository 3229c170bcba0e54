#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# A fuzzing campaign: builds the libFuzzer targets of tests/fuzz with clang 14, AddressSanitizer and UBSan (in
# build-fuzz, or ARCNAV_FUZZ_BUILD), writes the seed corpus, and runs each target for SECONDS (default 60).
#   scripts/fuzz.sh [SECONDS] [TARGET...]     (default: every target in build-fuzz/tests/fuzz/targets.txt)
# ARCNAV_FUZZ_OUT sets the campaign folder (default build-fuzz/campaign), so two campaigns can run side by side.
# Limits per input: 2 s (a slower one is a hang), 2 GiB of memory (more is an out-of-memory), a maximum length per
# format (below). The growing corpus and every finding go to the campaign's {corpus,findings}/TARGET; a
# finding's input belongs in tests/fuzz/regression/TARGET/ once it is fixed, where ctest replays it on every build.
# The table at the end (also campaign/summary.md) gives executions, executions per second, coverage (edges) and
# features reached, the corpus size and the findings. Exit status 1 when anything was found.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PER_TARGET="${1:-60}"
[ $# -gt 0 ] && shift
case "$PER_TARGET" in
    ''|*[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number of seconds, got '$PER_TARGET'" >&2; exit 2 ;;
esac
BUILD="${ARCNAV_FUZZ_BUILD:-$ROOT/build-fuzz}"
OUT="${ARCNAV_FUZZ_OUT:-$BUILD/campaign}"
for tool in clang-14 clang++-14; do
    command -v "$tool" > /dev/null || { echo "fuzz.sh: $tool not found (Debian: apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 2; }
done

echo "== Building the fuzz targets in $BUILD (clang 14, ASan + UBSan + libFuzzer)"
mkdir -p "$BUILD"
CC=clang-14 CXX=clang++-14 cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DARCNAV_FUZZ=ON "-DARCNAV_SANITIZE=address;undefined" > "$BUILD/configure.log" 2>&1 \
    || { cat "$BUILD/configure.log" >&2; exit 1; }
cmake --build "$BUILD" --target fuzz_all -j "${ARCNAV_JOBS:-$(nproc)}"
"$BUILD/tests/fuzz/fuzz_make_seeds" "$OUT/seeds" "$ROOT" > /dev/null

TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && mapfile -t TARGETS < <(grep -v '^$' "$BUILD/tests/fuzz/targets.txt")

# Largest input per format [bytes]: room for every construct of the format, small enough to stay fast.
max_len() {
    case "$1" in
        octomap|point_cloud|depth_image|scan_graph|mesh) echo 65536 ;;
        cli_values) echo 256 ;;
        *) echo 8192 ;;
    esac
}
# The YAML formats share the YAML dictionary.
dictionary() {
    local d="$ROOT/tests/fuzz/dict/$1.dict"
    [ -f "$d" ] || return 0
    case "$1" in
        sim_world|ekf_config|controller_config|problem_set)
            cat "$d" "$ROOT/tests/fuzz/dict/yaml.dict" > "$OUT/$1.dict"; echo "-dict=$OUT/$1.dict" ;;
        *) echo "-dict=$d" ;;
    esac
}

export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# Leaks inside Debian's libraries that upstream knows of (each with its report in the file).
export LSAN_OPTIONS="suppressions=$ROOT/tests/fuzz/lsan.supp:print_suppressions=0"
SUMMARY="$OUT/summary.md"
{
    echo "| target | seconds run | executions | exec/s | edges (cov) | features (ft) | corpus | findings |"
    echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
} > "$SUMMARY"
FOUND=0
for t in "${TARGETS[@]}"; do
    bin="$BUILD/tests/fuzz/fuzz_$t"
    [ -x "$bin" ] || { echo "fuzz.sh: no target '$t' (known: $(tr '\n' ' ' < "$BUILD/tests/fuzz/targets.txt"))" >&2; exit 2; }
    mkdir -p "$OUT/corpus/$t" "$OUT/findings/$t" "$OUT/logs"
    corpora=("$OUT/corpus/$t" "$OUT/seeds/$t")
    [ -d "$ROOT/tests/fuzz/regression/$t" ] && corpora+=("$ROOT/tests/fuzz/regression/$t")
    echo "== $t: ${PER_TARGET} s"
    log="$OUT/logs/$t.log"
    started=$SECONDS
    set +e
    # shellcheck disable=SC2046
    "$bin" -max_total_time="$PER_TARGET" -timeout=2 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
        -max_len="$(max_len "$t")" $(dictionary "$t") -artifact_prefix="$OUT/findings/$t/" -print_final_stats=1 \
        "${corpora[@]}" > "$log" 2>&1
    status=$?
    set -e
    ran=$((SECONDS - started))
    stat_of() { sed -n "s/^stat::$1: *\([0-9]*\).*/\1/p" "$log" | tail -1; }
    last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
    cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
    ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
    findings=$(find "$OUT/findings/$t" -type f | wc -l)
    corpus=$(find "$OUT/corpus/$t" -type f | wc -l)
    echo "| $t | $ran | $(stat_of number_of_executed_units) | $(stat_of average_exec_per_sec) | ${cov:-?} | ${ft:-?} | $corpus | $findings |" >> "$SUMMARY"
    if [ "$status" -ne 0 ] || [ "$findings" -gt 0 ]; then
        FOUND=1
        echo "   finding (exit $status): $OUT/findings/$t/ and $log" >&2
        grep -m3 -E 'ERROR|SUMMARY|fuzz property|terminate' "$log" >&2 || true
    fi
done
echo
cat "$SUMMARY"
exit "$FOUND"
