#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Builds one SQLite database from many shard logs of arcnav_benchmark.
#   merge.sh -o results.db [--keep-shards] LOG_OR_FOLDER...
# Folders are searched (recursively) for *.log. The logs are loaded with Debian's ompl_benchmark_statistics
# (package ompl-demos; override with OMPL_BENCHMARK_STATISTICS=...), then the shard experiments of each
# problem are combined into one experiment (skip that with --keep-shards) so Planner Arena and the report
# see one experiment per problem.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
stats="${OMPL_BENCHMARK_STATISTICS:-ompl_benchmark_statistics}"
python="${ARCNAV_PYTHON:-/usr/bin/python3}"
db=""
combine=1
inputs=()
while [ $# -gt 0 ]; do
    case "$1" in
        -o|--output) db="$2"; shift 2 ;;
        --keep-shards) combine=0; shift ;;
        -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
        *) inputs+=("$1"); shift ;;
    esac
done
if [ -z "$db" ] || [ ${#inputs[@]} -eq 0 ]; then
    echo "merge.sh: usage: merge.sh -o DATABASE [--keep-shards] LOG_OR_FOLDER..." >&2
    exit 2
fi
if ! command -v "$stats" > /dev/null; then
    echo "merge.sh: '$stats' not found; install the Debian package ompl-demos" >&2
    exit 2
fi
logs=()
for input in "${inputs[@]}"; do
    if [ -d "$input" ]; then
        while IFS= read -r -d '' f; do logs+=("$f"); done < <(find "$input" -name '*.log' -type f -print0 | sort -z)
    elif [ -f "$input" ]; then
        logs+=("$input")
    else
        echo "merge.sh: '$input' is neither a log file nor a folder" >&2
        exit 2
    fi
done
if [ ${#logs[@]} -eq 0 ]; then
    echo "merge.sh: no .log files in: ${inputs[*]}" >&2
    exit 2
fi
rm -f "$db"
# ompl_benchmark_statistics takes many files at once; batches keep the command line short.
printf '%s\0' "${logs[@]}" | xargs -0 -n 200 "$stats" -a -d "$db" > /dev/null
if [ "$combine" -eq 1 ]; then
    "$python" "$here/combine_experiments.py" "$db"
fi
echo "merge.sh: ${#logs[@]} log(s) -> $db"
