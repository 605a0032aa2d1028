# Candidate worlds for the choices the paper leaves open (SPEC §2, §4; docs/calibration.md).
# `sinav calibrate configs/calibration.yaml` measures each with the crowd alone and with the
# robots that ignore personal space (straight, orca). `set` applies to every scenario,
# `circle_set` to the circle crossing only. Keys: docs/configs.md.
episodes: 100
seed: 1000
worlds:
  - name: spec_first_defaults
    about: antipodal goals, humans keep their whole space from the robot, stand at their goals
    set: [sim.human_robot_space=1, sim.human_at_goal=stop]
    circle_set: [scenario.goals=antipodal]
  - name: uniform_goals
    about: goals uniform on the circle (at least 4 m away), otherwise as above
    set: [sim.human_robot_space=1, sim.human_at_goal=stop]
    circle_set: [scenario.goals=uniform]
  - name: uniform_walking
    about: uniform goals; humans walk back to their start and on (the crowd keeps moving)
    set: [sim.human_robot_space=1, sim.human_at_goal=return]
    circle_set: [scenario.goals=uniform]
  - name: late_reaction
    about: uniform, walking; humans keep their space from the robot but plan 1 s ahead against it
    set: [sim.human_robot_space=1, sim.human_robot_horizon=1, sim.human_at_goal=return]
    circle_set: [scenario.goals=uniform]
  - name: three_quarter_space
    about: uniform, walking; humans keep 3/4 of their space from the robot
    set: [sim.human_robot_space=0.75, sim.human_at_goal=return]
    circle_set: [scenario.goals=uniform]
  - name: half_space
    about: uniform, walking; humans keep half their space from the robot
    set: [sim.human_robot_space=0.5, sim.human_at_goal=return]
    circle_set: [scenario.goals=uniform]
  - name: half_space_own
    about: as half_space, between humans each keeps only its own space
    set: [sim.human_robot_space=0.5, sim.human_at_goal=return, sim.human_human_space=own]
    circle_set: [scenario.goals=uniform]
  - name: half_space_sum
    about: as half_space, between humans both spaces side by side
    set: [sim.human_robot_space=0.5, sim.human_at_goal=return, sim.human_human_space=sum]
    circle_set: [scenario.goals=uniform]
  - name: collision_only
    about: uniform, walking; humans only avoid collisions with the robot (d_i0 >= 0)
    set: [sim.human_robot_space=0, sim.human_at_goal=return]
    circle_set: [scenario.goals=uniform]
  - name: antipodal_half_space
    about: antipodal goals, humans keep half their space from the robot, stand at their goals
    set: [sim.human_robot_space=0.5, sim.human_at_goal=stop]
    circle_set: [scenario.goals=antipodal]
