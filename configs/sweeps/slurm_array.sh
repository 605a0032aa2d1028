#!/bin/bash
# A Slurm array job running one sweep cell per task (docs/sweeps.md):
#   sbatch --array=0-$(( $(sinav sweep PLAN --list | tail -n +2 | wc -l) - 1 )) \
#     --export=ALL,PLAN=configs/sweeps/rv_ablation.yaml configs/sweeps/slurm_array.sh
# Two minutes before the time limit Slurm sends USR1 to this script (--signal): the cell
# checkpoints, exits 143 and the task requeues itself; its next run resumes the cell, appending to
# the same log. `scancel` and `scontrol requeue` send TERM to the cell, which checkpoints too (a
# cancelled task stays cancelled). A finished cell is skipped, so resubmitting the array is safe.
# Tested on a one-node cluster by tests/cli/slurm_test.sh.
#SBATCH --job-name=sinav-sweep
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=02:00:00
#SBATCH --signal=B:USR1@120
#SBATCH --requeue
#SBATCH --output=slurm-%A_%a.out
#SBATCH --open-mode=append
set -uo pipefail
PLAN="${PLAN:-configs/sweeps/rv_ablation.yaml}"
SINAV="${SINAV:-sinav}"
"$SINAV" sweep "$PLAN" --task "$SLURM_ARRAY_TASK_ID" &
cell=$!
at_limit=0
trap 'at_limit=1; kill -TERM "$cell"' USR1
code=0
wait "$cell" || code=$?
while [ "$code" -gt 128 ] && kill -0 "$cell" 2>/dev/null; do  # a trap ended the wait
  code=0
  wait "$cell" || code=$?
done
if [ "$at_limit" = 1 ] && [ "$code" -eq 143 ] && [ -n "${SLURM_ARRAY_JOB_ID:-}" ]; then
  echo "slurm_array.sh: time limit near; requeueing task $SLURM_ARRAY_TASK_ID" >&2
  scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
fi
exit "$code"
