episodes: 2
seed: 1
worlds:
  - {name: a, about: x, set: [sim.human_robot_space=0], circle_set: [scenario.goals=uniform]}
