# Socially integrated navigation, the paper's method (Floegel et al., IROS 2024; SPEC §6-7).
# The humans reward the robot: R = R_nav + R_SA, with R_SA the mean over the humans within r_si
# of -R_v * | |v_i| - |v_0| | - R_prox * [robot inside human i's (hidden) personal space].
# Every value below is Table I of the paper; every key, default and range: docs/configs.md.

scenario:
  name: circle_crossing   # HO or HE crowd with probability 1/2 each (SPEC §4)
  humans: 7

observation:
  history: 15             # k: 15 past steps per human, 82 values per human row

reward:
  model: socially_integrated
  weighting: uniform      # lambda_i = 1
  R_g: 4                  # success
  R_c: 4                  # collision
  R_time: 4               # timeout
  R_gd1: 0.1              # per m of progress toward the goal
  R_gd2: 0.2              # per m away from the goal
  R_v: 0.052              # velocity term
  R_prox: 1.1             # personal-space term
  r_si: 3.0               # m, humans closer than this (centre distance) take part
  r_0prox: 0.2            # m, used by socially_aware only

policy:                   # LSTM over the human rows, then separate actor and critic MLPs
  lstm_hidden: 64
  policy_layers: [256, 256]
  value_layers: [256, 256]
  activation: relu
  log_std_init: -1.0       # not Table I (SB3 default 0): with 0 no baseline learns here, docs/results.md

ppo:
  learning_rate: 3.0e-4   # Adam
  n_steps: 2048           # env steps per update, over all 16 envs (128 each)
  batch_size: 64
  n_epochs: 2
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  vf_coef: 0.5
  ent_coef: 0.0
  max_grad_norm: 0.5
  normalize_advantage: true

train:
  total_steps: 2000000    # the paper converges after about 1.8 M steps
  num_envs: 16
  seed: 0                 # the paper trains 15 seeds: --set train.seed=N
                          # Table I's reward from step 0: no warm-up (train.reward_warmup_steps,
                          # an option, default 0); docs/learning.md
