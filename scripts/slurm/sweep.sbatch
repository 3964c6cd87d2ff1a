#!/usr/bin/env bash
# One shard of a quadsim sweep per array task: task K of N runs the runs with i mod N = K.
#
#   sbatch --array=0-$((N-1)) scripts/slurm/sweep.sbatch SWEEP.toml OUT_DIR
#
# Each task writes OUT_DIR/shard-K/NAME.shard-K-of-N.parquet (and the sweep file beside it);
# `sweep merge OUT_DIR/shard-*` (merge.sbatch) combines them into the files of one run.
#SBATCH --job-name=quadsim-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
sweep_file=${1:?usage: sweep.sbatch SWEEP.toml OUT_DIR}
out=${2:?usage: sweep.sbatch SWEEP.toml OUT_DIR}
k=${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=0-N)}
n=${SLURM_ARRAY_TASK_COUNT:?run as an array job (sbatch --array=0-N)}
bin=${QUADSIM_SWEEP:-sweep}
"$bin" "$sweep_file" --quiet --shard "$k/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard-$k"
