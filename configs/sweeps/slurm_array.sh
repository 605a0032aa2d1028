#!/bin/bash
# A Slurm array job running one sweep cell per task (docs/sweeps.md):
#   sbatch --array=0-$(( $(sinav sweep PLAN --list | tail -n +2 | wc -l) - 1 )) \
#     --export=ALL,PLAN=configs/sweeps/rv_ablation.yaml configs/sweeps/slurm_array.sh
# A task killed at its time limit gets SIGTERM first (--signal), checkpoints and exits 143;
# the requeued task resumes it. A finished cell is skipped, so resubmitting the array is safe.
#SBATCH --job-name=sinav-sweep
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=02:00:00
#SBATCH --signal=B:TERM@120
#SBATCH --requeue
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
PLAN="${PLAN:-configs/sweeps/rv_ablation.yaml}"
SINAV="${SINAV:-sinav}"
exec "$SINAV" sweep "$PLAN" --task "$SLURM_ARRAY_TASK_ID"
