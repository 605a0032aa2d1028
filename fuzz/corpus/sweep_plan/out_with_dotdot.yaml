# The R_v ablation reduced to whatation.yaml). Its table is in docs/results.md.
name: rv_ablation_reduced
out: runs/../eps/rv_ablation_reduced
configs: [../socially_integrated.yaml]
seeds: 2
set:
  - train.total_steps=2000000
  - train.converge_success_rate=0.95
  - train.converge_updates=20
  - train.threads=1
variants:
  - {name: rv_0.052}
  - {name: rv_0, set: [reward.R_v=0]}
