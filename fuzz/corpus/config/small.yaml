scenario: {name: passing_prox}
sim: {dt: 0.25, kinematics: holonomic}
ppo: {n_steps: 64, batch_size: 32}
train: {num_envs: 2, total_steps: 128}
