#!/usr/bin/env python3
"""Random actions in one env and in a vector env; prints what the episodes did.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_policy.py
"""

import numpy as np

import sinav

# One env, the Gymnasium way.
env = sinav.make("circle_crossing", history=0)
obs, info = env.reset(seed=0)
print("observation", {k: v.shape for k, v in obs.items()}, "action space", env.action_space)
for episode in range(3):
    ret, terminated, truncated = 0.0, False, False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        ret += reward
    s = info["summary"]
    print(f"episode {episode}: {s['end']} after {s['steps']} steps, return {ret:.2f}, "
          f"{s['proxemic_violations']} personal-space violations, "
          f"human return {s['human_return']:.2f}")
    obs, info = env.reset()  # the next episode of the same seed stream

# 16 envs stepped together in C++ (2 threads); the arrays are views onto the C++ buffers.
vec = sinav.VecEnv("circle_crossing", num_envs=16, seed=0, threads=2, history=0)
obs, _ = vec.reset()
rng = np.random.default_rng(0)
ends = {}
for _ in range(500):
    obs, rewards, terminated, truncated, info = vec.step(rng.uniform(-1, 1, size=(16, 2)))
    for i, final in info.get("final_info", {}).items():
        ends[final["end"]] = ends.get(final["end"], 0) + 1
print("vector env, 500 steps x 16 envs, episode ends:", ends)
