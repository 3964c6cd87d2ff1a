#!/usr/bin/env bash
# Submits a sweep as an array of N shards and its merge after them; prints both job ids.
#
#   scripts/slurm/submit.sh SWEEP.toml N OUT_DIR
#
# QUADSIM_SWEEP: the sweep binary (default `sweep` on PATH; e.g. target/release/sweep).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
sweep_file=$(realpath "${1:?usage: submit.sh SWEEP.toml N OUT_DIR}")
n=${2:?usage: submit.sh SWEEP.toml N OUT_DIR}
out=$(realpath -m "${3:?usage: submit.sh SWEEP.toml N OUT_DIR}")
mkdir -p "$out"
array=$(sbatch --parsable --array=0-$((n - 1)) --chdir="$out" "$here/sweep.sbatch" "$sweep_file" "$out")
merge=$(sbatch --parsable --dependency=afterok:"$array" --chdir="$out" "$here/merge.sbatch" "$out")
echo "array job $array ($n shards), merge job $merge"
