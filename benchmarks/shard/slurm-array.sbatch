#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# One shard per Slurm array task. Make the shard list first, then submit with one task per line:
#   arcnav_benchmark CONFIG --list-shards 10 > shards.txt
#   sbatch --array=1-$(wc -l < shards.txt) --export=ALL,CONFIG=$PWD/CONFIG,SHARDS=$PWD/shards.txt,OUT=$PWD/out,RUNNER=$PWD/build/benchmarks/runner/arcnav_benchmark benchmarks/shard/slurm-array.sbatch
# (add %N to --array, e.g. 1-400%50, to cap concurrent tasks). When all tasks are done:
#   benchmarks/shard/merge.sh -o out/results.db out/logs
#SBATCH --job-name=arcnav-bench
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
: "${CONFIG:?set CONFIG to the problem-set YAML}"
: "${SHARDS:?set SHARDS to the output of --list-shards}"
: "${OUT:?set OUT to the output folder}"
: "${RUNNER:?set RUNNER to arcnav_benchmark}"
: "${SLURM_ARRAY_TASK_ID:?run this with sbatch --array}"
line="$(sed -n "${SLURM_ARRAY_TASK_ID}p" "$SHARDS")"
[ -n "$line" ] || { echo "no shard on line $SLURM_ARRAY_TASK_ID of $SHARDS" >&2; exit 2; }
IFS=$'\t' read -r problem planner runs <<< "$line"
mkdir -p "$OUT/logs"
exec "$RUNNER" "$CONFIG" --problem "$problem" --planner "$planner" --runs "$runs" ${TIME:+--time "$TIME"} \
    --out "$OUT/logs" --quiet
