#!/bin/bash
# Render a strider batch as a Slurm job array: one shard per array task, all
# writing into one shared output root (docs/shots.md, "Batch").
#   sbatch --array=0-3 tools/batch_slurm.sh scenes/batches/shipped.toml /shared/renders/paper [BATCH OPTIONS]
# Options after OUT_DIR go to `strider batch` (--quality, --size, --models ...).
# The array size is the shard count; after each task the index covers every
# shot finished so far, so the last task leaves the complete index.
#SBATCH --job-name=strider-batch
#SBATCH --cpus-per-task=8
#SBATCH --mem=8G
#SBATCH --time=02:00:00
#SBATCH --output=strider-batch-%A_%a.log
set -euo pipefail
manifest=${1:?usage: sbatch --array=0-(N-1) tools/batch_slurm.sh MANIFEST.toml OUT_DIR}
out=${2:?usage: sbatch --array=0-(N-1) tools/batch_slurm.sh MANIFEST.toml OUT_DIR}
count=${SLURM_ARRAY_TASK_COUNT:?run this through sbatch --array}
index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} + 1))
cd "${SLURM_SUBMIT_DIR:-.}"
shift 2
exec tools/strider batch "$manifest" --out "$out" --shard "$index/$count" "$@"
