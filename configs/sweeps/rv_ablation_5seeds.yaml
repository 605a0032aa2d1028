# The paper's R_v ablation on today's defaults (docs/results.md): the socially integrated robot
# with and without the humans' velocity term (the paper: with R_v all 15 seeds learn, without it
# 1 does). Every cell trains up to 2 M steps with the early stop at training success 0.95 held for
# 20 updates, then is evaluated on HO and HE (the full plan, 15 seeds to 10 M steps:
# rv_ablation.yaml). `sinav sweep configs/sweeps/rv_ablation_5seeds.yaml --jobs 2`.
name: rv_ablation_5seeds
out: runs/sweeps/rv_ablation_5seeds
configs: [../socially_integrated.yaml]
seeds: 5
set:
  - train.converge_success_rate=0.95
  - train.converge_updates=20
  - train.threads=1
eval:
  scenarios: [circle_crossing_ho, circle_crossing_he]
  episodes: 100
  seed: 1000
variants:
  - {name: with_R_v, set: []}
  - {name: without_R_v, set: [reward.R_v=0]}
