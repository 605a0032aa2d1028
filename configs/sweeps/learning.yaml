# The learning study of docs/learning.md: which readings of the paper let Table I's reward learn
# from the first step (no warm-up or curriculum). Three robots x thirteen arms x five seeds:
#   world    half: humans keep half their personal space from the robot (sim.human_robot_space
#                  0.5); full: their whole space (1.0); zero: none, only d_i0 >= 0 (0, the
#                  calibration's collision_only; one arm, on the chosen readings)
#   payment  step: R_prox on every step inside a space; entry: once per entry
#                  (reward.proxemic_payment)
#   frame    world, heading or goal (observation.frame)
# Every cell trains up to 2 M steps with the early stop at training success 0.95 held for 20
# updates, then its model is evaluated on HO and HE (100 episodes each, in its own world).
# Run in parts (docs/learning.md): `sinav sweep configs/sweeps/learning.yaml --task I` for the
# cells wanted, e.g. with GNU parallel; `--report` aggregates what is there.
name: learning
out: runs/sweeps/learning
configs: [../socially_integrated.yaml, ../socially_aware_k0.yaml, ../socially_aware_k15.yaml]
seeds: 5
set:
  - train.total_steps=2000000
  - train.reward_warmup_steps=0
  - train.converge_success_rate=0.95
  - train.converge_updates=20
  - train.threads=1
eval:
  scenarios: [circle_crossing_ho, circle_crossing_he]
  episodes: 100
  seed: 1000
variants:
  - {name: half_step_world, set: [sim.human_robot_space=0.5, reward.proxemic_payment=every_step, observation.frame=world]}
  - {name: half_step_heading, set: [sim.human_robot_space=0.5, reward.proxemic_payment=every_step, observation.frame=heading]}
  - {name: half_step_goal, set: [sim.human_robot_space=0.5, reward.proxemic_payment=every_step, observation.frame=goal]}
  - {name: half_entry_world, set: [sim.human_robot_space=0.5, reward.proxemic_payment=per_entry, observation.frame=world]}
  - {name: half_entry_heading, set: [sim.human_robot_space=0.5, reward.proxemic_payment=per_entry, observation.frame=heading]}
  - {name: half_entry_goal, set: [sim.human_robot_space=0.5, reward.proxemic_payment=per_entry, observation.frame=goal]}
  - {name: full_step_world, set: [sim.human_robot_space=1, reward.proxemic_payment=every_step, observation.frame=world]}
  - {name: full_step_heading, set: [sim.human_robot_space=1, reward.proxemic_payment=every_step, observation.frame=heading]}
  - {name: full_step_goal, set: [sim.human_robot_space=1, reward.proxemic_payment=every_step, observation.frame=goal]}
  - {name: full_entry_world, set: [sim.human_robot_space=1, reward.proxemic_payment=per_entry, observation.frame=world]}
  - {name: full_entry_heading, set: [sim.human_robot_space=1, reward.proxemic_payment=per_entry, observation.frame=heading]}
  - {name: full_entry_goal, set: [sim.human_robot_space=1, reward.proxemic_payment=per_entry, observation.frame=goal]}
  - {name: zero_entry_goal, set: [sim.human_robot_space=0, reward.proxemic_payment=per_entry, observation.frame=goal]}
