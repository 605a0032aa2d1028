# The paper's ablation of the velocity reward (§V): the socially integrated robot with
# R_v = 0.052 (Table I) and with R_v = 0, 15 seeds each, up to 10 M env steps, stopping a run
# once its training success rate (last 100 episodes) has held >= 0.95 for 20 updates in a row
# (~41 k steps; the convergence criterion, docs/sweeps.md). 30 cells.
#   sinav sweep configs/sweeps/rv_ablation.yaml --list
#   sinav sweep configs/sweeps/rv_ablation.yaml --task $SLURM_ARRAY_TASK_ID   # --array=0-29
#   sinav sweep configs/sweeps/rv_ablation.yaml --report
name: rv_ablation
out: runs/sweeps/rv_ablation
configs: [../socially_integrated.yaml]
seeds: 15
set:
  - train.total_steps=10000000
  - train.converge_success_rate=0.95
  - train.converge_updates=20
  - train.threads=1
variants:
  - {name: rv_0.052}
  - {name: rv_0, set: [reward.R_v=0]}
