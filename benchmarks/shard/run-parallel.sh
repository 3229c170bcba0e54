#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Runs a problem set as independent shards with GNU parallel, then merges the logs into one database.
#   run-parallel.sh CONFIG OUT_DIR [-j JOBS] [--runs-per-shard N] [--time SECONDS] [--runner PATH] [-- PARALLEL_ARGS...]
# Shards are "problem<TAB>planner<TAB>A:B" lines from `arcnav_benchmark CONFIG --list-shards N`; each writes its own log
# into OUT_DIR/logs. Anything after "--" goes to GNU parallel, e.g. "-- --sshloginfile hosts.txt" to spread the
# shards over machines (each needs the runner at the same path and a shared or synced OUT_DIR).
# The result is OUT_DIR/results.db (benchmarks/shard/merge.sh).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
runner="${ARCNAV_BENCHMARK:-$here/../../build/benchmarks/runner/arcnav_benchmark}"
jobs=2
per_shard=10
time_args=()
parallel_args=()
if [ $# -lt 2 ]; then
    sed -n '2,9p' "$0" >&2
    exit 2
fi
config="$1"
out="$2"
shift 2
while [ $# -gt 0 ]; do
    case "$1" in
        -j|--jobs) jobs="$2"; shift 2 ;;
        --runs-per-shard) per_shard="$2"; shift 2 ;;
        --time) time_args=(--time "$2"); shift 2 ;;
        --runner) runner="$2"; shift 2 ;;
        --) shift; parallel_args=("$@"); break ;;
        *) echo "run-parallel.sh: unknown option '$1'" >&2; exit 2 ;;
    esac
done
command -v parallel > /dev/null || { echo "run-parallel.sh: GNU parallel not found (apt-get install parallel)" >&2; exit 2; }
[ -x "$runner" ] || { echo "run-parallel.sh: no runner at '$runner' (build arcnav_benchmark or set ARCNAV_BENCHMARK)" >&2; exit 2; }
mkdir -p "$out/logs"
"$runner" "$config" --list-shards "$per_shard" > "$out/shards.txt"
echo "run-parallel.sh: $(wc -l < "$out/shards.txt") shards, $jobs at a time" >&2
# GNU parallel's progress bar over the shards on a terminal (each shard's own bar is off).
bar=()
if [ -t 2 ]; then bar=(--bar); fi
parallel "${bar[@]}" -j "$jobs" --colsep '\t' --joblog "$out/joblog.txt" "${parallel_args[@]}" \
    "$runner" "$config" --problem {1} --planner {2} --runs {3} "${time_args[@]}" --out "$out/logs" --quiet \
    :::: "$out/shards.txt" > /dev/null
"$here/merge.sh" -o "$out/results.db" "$out/logs"
