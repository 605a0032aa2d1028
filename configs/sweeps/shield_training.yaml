# The safety shield in the training loop (env.shield, docs/recorded.md): the socially integrated
# robot trained in the paper's circle crossing with the shield acting inside the env (a vetoed
# action is replaced by the shield's and the step's reward loses env.shield_penalty), at the
# paper's budget (2 M steps, no early stop, as `sinav reproduce --budget paper`), then evaluated
# without the shield here (HO, HE, the recorded scenes) and with it by `sinav eval --shield`.
# `sinav sweep configs/sweeps/shield_training.yaml`.
name: shield_training
out: runs/sweeps/shield_training
configs: [../socially_integrated.yaml]
seeds: 3
set:
  - train.threads=1
eval:
  scenarios: [circle_crossing_ho, circle_crossing_he, eth, hotel, univ, zara1, zara2]
  episodes: 100
  seed: 1000
variants:
  - {name: shield_penalty_0.2, set: [env.shield=true, env.shield_penalty=0.2]}
  - {name: shield_penalty_1, set: [env.shield=true, env.shield_penalty=1]}
  # 0.5 last, so that the cells of 0.2 and 1 keep their indices (--task I) from before it.
  - {name: shield_penalty_0.5, set: [env.shield=true, env.shield_penalty=0.5]}
