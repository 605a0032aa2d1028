#!/usr/bin/env python3
"""Trains Stable-Baselines3's PPO on sinav with the paper's network and Table I, writes the policy
as sinav's model.pt and evaluates it with the C++ evaluator (docs/python.md, "Training with
Stable-Baselines3").

    PYTHONPATH=build/python:../shared/peers/python /usr/bin/python3 \
        examples/python/train_sb3.py --steps 200000 --out runs/sb3
    build/sinav eval --policy runs/sb3/model.pt --scenario circle_crossing_ho,circle_crossing_he
    build/sinav render --policy runs/sb3/model.pt --scenario passing_prox --out passing.png
"""

import argparse
import os

import torch
from stable_baselines3 import PPO

import sinav
import sinav.sb3


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--config", default=os.path.join(os.path.dirname(__file__), "..", "..",
                                                    "configs", "socially_integrated.yaml"))
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--steps", type=int, default=200_000)
    p.add_argument("--envs", type=int, default=16)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--episodes", type=int, default=100, help="evaluation episodes per scenario")
    p.add_argument("--out", default="runs/sb3")
    args = p.parse_args()

    torch.set_num_threads(1)
    env = sinav.sb3.VecEnv(args.config, num_envs=args.envs, seed=args.seed,
                           overrides=args.overrides)
    model = PPO(env=env, seed=args.seed, verbose=1,
                **sinav.sb3.ppo_kwargs(env.config, args.envs))
    model.learn(total_timesteps=args.steps)

    os.makedirs(args.out, exist_ok=True)
    model.save(os.path.join(args.out, "sb3_ppo.zip"))  # SB3's own file, for PPO.load
    path = os.path.join(args.out, "model.pt")
    sinav.sb3.export(model, path)  # sinav's: sinav eval / render --policy, PolicyRunner
    print(f"wrote {path}")

    runner = sinav._sinav.PolicyRunner(path)
    for scenario in ("circle_crossing_ho", "circle_crossing_he"):
        config = sinav.load_config(args.config, args.overrides + [f"scenario.name={scenario}"])
        s = sinav.evaluate(config, runner, episodes=args.episodes, seed=1000)["summary"]
        print(f"{scenario}: {s['success']} successes, {s['collisions']} collisions, "
              f"{s['timeouts']} timeouts, {s['proxemic_violations']} violations in "
              f"{s['episodes']} episodes")


if __name__ == "__main__":
    main()
