#!/usr/bin/env bash
# The merge after the array: submit with --dependency=afterok:ARRAY_JOB_ID.
#
#   sbatch --dependency=afterok:$array_id scripts/slurm/merge.sbatch OUT_DIR
#SBATCH --job-name=quadsim-merge
#SBATCH --ntasks=1
#SBATCH --output=slurm-%j.out
set -euo pipefail
out=${1:?usage: merge.sbatch OUT_DIR}
bin=${QUADSIM_SWEEP:-sweep}
"$bin" merge "$out"/shard-* --out "$out"
