name: two_humans
sim: {dt: 0.2, human_robot_space: 0.5}
time_limit: 30
robot: {start: [0, -4], goal: [0, 4], radius: 0.3, v_pref: 1.0}
humans:
  - {start: [-8, 0], goal: [4, 0], r_prox: 0.5, c: 0.5, v_pref: 1.0}
  - {start: [4, 0.5], goal: [-4, 05.], [0, 0], radius: 0.4, policy: orca}
  - {start: [0, 0], goal: [0, 0], radius: 0.4, policy: static}
