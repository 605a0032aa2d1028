# The adaptation study of docs/adaptation.md: what makes the socially integrated robot's own
# clearance follow each person's hidden personal space. Every cell is the shipped SI config
# (2 M steps, the paper's budget, no early stop) with one arm's keys; its model is evaluated on
# Table II's scenes and the standing pair in its own world, and on the adaptation benchmark
# (eval.adaptation). The arms:
#   world     default: humans keep their whole space from the robot (sim.human_robot_space 1);
#             half / zero: half of it / none (only d_i0 >= 0), so the robot must keep the rest
#   informed  the upper bound: the robot observes each human's r_prox (observation.reveal_r_prox)
#   time      a cost of time, R_step = 0.03 per step (reward.R_step; Table I has none)
#   zone      training also on pedestrian_zone (the benchmark's walking and standing pairs at
#             random), half the episodes, with the speed term in R_nav (R_vpref = R_v, R_v = 0:
#             the paper's other placement, so that standing people are not kept outside r_SI
#             for their speed)
#   quiet     exploration noise started lower (policy.log_std_init -2 instead of -1)
#   step_pay  R_prox paid on every step inside a space (reward.proxemic_payment: every_step)
#   aux / gap beyond the paper: the auxiliary r_prox head (ppo.aux_r_prox 1) / the nearest-human
#             gap in every row (observation.neighbour_gap)
# Run in parts: `sinav sweep configs/sweeps/adaptation.yaml --task I` for the cells wanted (e.g.
# with GNU parallel, two at a time), `--report` for the page (docs/sweeps/adaptation.md).
name: adaptation
out: runs/sweeps/adaptation
configs: [../socially_integrated.yaml]
seeds: 5
set:
  - train.threads=1
eval:
  scenarios: [circle_crossing_ho, circle_crossing_he, standing_prox, standing_noprox]
  episodes: 100
  seed: 1000
  adaptation: true
variants:
  - {name: paper, set: []}
  - {name: informed, set: [observation.reveal_r_prox=true]}
  - {name: informed_half_time, set: [observation.reveal_r_prox=true, sim.human_robot_space=0.5, reward.R_step=0.03]}
  - {name: informed_zero_time, set: [observation.reveal_r_prox=true, sim.human_robot_space=0, reward.R_step=0.03]}
  - {name: informed_zero_zone, set: [observation.reveal_r_prox=true, sim.human_robot_space=0, reward.R_step=0.03, "scenario.name=circle_crossing*1+pedestrian_zone*1", reward.R_v=0, reward.R_vpref=0.052]}
  - {name: informed_zero_zone_quiet, set: [observation.reveal_r_prox=true, sim.human_robot_space=0, reward.R_step=0.03, "scenario.name=circle_crossing*1+pedestrian_zone*1", reward.R_v=0, reward.R_vpref=0.052, policy.log_std_init=-2]}
  - {name: informed_zero_zone_step_pay, set: [observation.reveal_r_prox=true, sim.human_robot_space=0, reward.R_step=0.03, "scenario.name=circle_crossing*1+pedestrian_zone*1", reward.R_v=0, reward.R_vpref=0.052, reward.proxemic_payment=every_step]}
  - {name: zero_zone, set: [sim.human_robot_space=0, reward.R_step=0.03, "scenario.name=circle_crossing*1+pedestrian_zone*1", reward.R_v=0, reward.R_vpref=0.052]}
  - {name: zero_zone_aux, set: [sim.human_robot_space=0, reward.R_step=0.03, "scenario.name=circle_crossing*1+pedestrian_zone*1", reward.R_v=0, reward.R_vpref=0.052, ppo.aux_r_prox=1]}
  - {name: zero_zone_gap, set: [sim.human_robot_space=0, reward.R_step=0.03, "scenario.name=circle_crossing*1+pedestrian_zone*1", reward.R_v=0, reward.R_vpref=0.052, observation.neighbour_gap=true]}
  - {name: zero_zone_aux_gap, set: [sim.human_robot_space=0, reward.R_step=0.03, "scenario.name=circle_crossing*1+pedestrian_zone*1", reward.R_v=0, reward.R_vpref=0.052, ppo.aux_r_prox=1, observation.neighbour_gap=true]}
  # Dense crowds: 14 humans in the circle crossing (its circle grows to 4.8 m), where one bubble
  # for everybody does not fit.
  - {name: informed_zero_dense, set: [observation.reveal_r_prox=true, sim.human_robot_space=0, reward.R_step=0.03, scenario.humans=14]}
  - {name: zero_dense, set: [sim.human_robot_space=0, reward.R_step=0.03, scenario.humans=14]}
  # The step_pay arm without the privileged r_prox: what the paper's rows give where the informed
  # robot adapts.
  - {name: zero_zone_step_pay, set: [sim.human_robot_space=0, reward.R_step=0.03, "scenario.name=circle_crossing*1+pedestrian_zone*1", reward.R_v=0, reward.R_vpref=0.052, reward.proxemic_payment=every_step]}
