#!/usr/bin/env python3
"""Stable-Baselines3 PPO on sinav's vectorised env: throughput and success rate.

The peer of `sinav train` / `sinav bench train` (bench/peers/README.md): the trainer the paper
used, with the paper's network and Table I, through sinav.sb3 (docs/python.md, "Training with
Stable-Baselines3"):

  PYTHONPATH=build/python:../shared/peers/python /usr/bin/python3 bench/peers/sb3_ppo.py --json

If stable_baselines3 cannot be imported the script prints one line and exits 0 (a skip).
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import sys
import time
from pathlib import Path

# One BLAS / OpenMP thread, before numpy and torch are imported (as sinav train does).
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

REPO = Path(__file__).resolve().parents[2]
DEFAULT_CONFIG = REPO / "configs" / "socially_integrated.yaml"


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--config", default=str(DEFAULT_CONFIG),
                   help="sinav experiment YAML or scenario name (default: %(default)s)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="config override (repeatable), e.g. reward.model=socially_aware")
    p.add_argument("--steps", type=int, default=20480, help="env steps (default: %(default)s)")
    p.add_argument("--envs", type=int, default=16, help="number of envs (default: %(default)s)")
    p.add_argument("--seed", type=int, default=0, help="sinav and SB3 seed (default: %(default)s)")
    p.add_argument("--threads", type=int, default=1, help="sinav VecEnv threads (default: 1)")
    p.add_argument("--csv", metavar="FILE", help="per-rollout log: steps, fps, success rate, ...")
    p.add_argument("--json", action="store_true", help="print one JSON line with the results")
    p.add_argument("--eval", type=int, default=0, metavar="EPISODES",
                   help="after training, evaluate the exported model with sinav.evaluate on "
                        "circle_crossing_ho and _he in the config's world, EPISODES each, the "
                        "scenes of `sinav eval --seed 1000` (default: no evaluation)")
    p.add_argument("--save", metavar="FILE", help="save the trained SB3 model (a .zip)")
    p.add_argument("--export", metavar="FILE",
                   help="write the trained policy as sinav's model.pt (sinav eval --policy FILE)")
    p.add_argument("--verbose", type=int, default=0, help="SB3 verbosity (1: its log table)")
    return p.parse_args(argv)


class EndsLog:
    """The SB3 callback of this benchmark: how the last 100 episodes ended (infos["end"]) and one
    row per rollout (at its end, before its update) to --csv."""

    def __init__(self, env, path):
        from stable_baselines3.common.callbacks import BaseCallback

        log = self

        class Callback(BaseCallback):
            def _on_step(self):
                for info in self.locals["infos"]:
                    if "end" in info:
                        log.ends.append(info["end"])
                        log.episodes += 1
                return True

            def _on_rollout_end(self):
                log.rollout_end(self.num_timesteps, self.model)

        self.env, self.ends, self.episodes = env, collections.deque(maxlen=100), 0
        self.callback = Callback()
        self.t0 = time.perf_counter()
        self.file = open(path, "w") if path else None
        if self.file:
            self.file.write("steps,wall_s,fps,env_share,episodes,success_rate,collision_rate,"
                            "timeout_rate,ep_rew_mean,ep_len_mean\n")

    def rollout_end(self, steps, model):
        if not self.file:
            return
        wall = time.perf_counter() - self.t0
        r = self.rates(model)
        self.file.write(f"{steps},{wall:.3f},{steps / wall:.1f},{self.env.env_seconds / wall:.4f},"
                        f"{self.episodes},{r['success_rate']},{r['collision_rate']},"
                        f"{r['timeout_rate']},{r['ep_rew_mean']},{r['ep_len_mean']}\n")
        self.file.flush()

    def rates(self, model) -> dict:
        import numpy as np
        ends, eps, succ = list(self.ends), list(model.ep_info_buffer), list(model.ep_success_buffer)
        n = max(len(ends), 1)
        return {
            "episodes": self.episodes,
            "success_rate": round(float(np.mean(succ)), 4) if succ else None,
            "collision_rate": round(ends.count("collision") / n, 4) if ends else None,
            "timeout_rate": round(ends.count("timeout") / n, 4) if ends else None,
            "ep_rew_mean": round(float(np.mean([e["r"] for e in eps])), 4) if eps else None,
            "ep_len_mean": round(float(np.mean([e["l"] for e in eps])), 2) if eps else None,
        }


def timed_env(sb3, args):
    """sinav.sb3.VecEnv with the time spent in sinav.VecEnv.step counted (env_seconds)."""
    env = sb3.VecEnv(args.config, num_envs=args.envs, seed=args.seed, threads=args.threads,
                     overrides=args.overrides)
    env.env_seconds = 0.0
    step = env.vec.step

    def counted(actions):
        t0 = time.perf_counter()
        out = step(actions)
        env.env_seconds += time.perf_counter() - t0
        return out

    env.vec.step = counted
    return env


def evaluate(args, path) -> dict:
    """sinav.evaluate (the C++ evaluator, Table II's metrics) of the exported model."""
    import sinav
    runner = sinav._sinav.PolicyRunner(path)
    out = {}
    for scenario in ("circle_crossing_ho", "circle_crossing_he"):
        config = sinav.load_config(args.config, args.overrides + [f"scenario.name={scenario}"])
        s = sinav.evaluate(config, runner, episodes=args.eval, seed=1000)["summary"]
        out[scenario] = {k: s[k] for k in ("success", "collisions", "timeouts", "proxemic_entries",
                                           "proxemic_violations")}
        out[scenario]["time_ratio_robot"] = round(s["time_ratio_robot"]["mean"], 4)
        out[scenario]["human_return"] = round(s["human_return"]["mean"], 4)
    return out


def main(argv=None) -> int:
    args = parse_args(argv)
    try:
        import sinav.sb3 as sb3
        import stable_baselines3
        import torch
        from stable_baselines3 import PPO
    except ImportError as e:
        if e.name == "sinav":
            print(f"sb3_ppo: cannot import sinav ({e}): put the build's python/ directory on "
                  "PYTHONPATH", file=sys.stderr)
            return 2
        print(f"sb3_ppo: skipped: {e}")
        return 0
    torch.set_num_threads(1)
    try:
        env = timed_env(sb3, args)
        kwargs = sb3.ppo_kwargs(env.config, args.envs)
    except ValueError as e:  # sinav's strict config reader names the bad key
        raise SystemExit(f"sb3_ppo: {e}")
    model = PPO(env=env, seed=args.seed, verbose=args.verbose, **kwargs)
    log = EndsLog(env, args.csv)
    t0 = time.perf_counter()
    model.learn(total_timesteps=args.steps, callback=log.callback)
    wall = time.perf_counter() - t0
    config, steps = env.config, model.num_timesteps
    out = {
        "peer": "sb3_ppo", "sb3": stable_baselines3.__version__, "torch": torch.__version__,
        "config": args.config, "overrides": args.overrides, "envs": args.envs, "seed": args.seed,
        "reward_model": config.reward_model, "humans": config.num_humans,
        "max_humans": config.max_humans, "row_size": config.row_size,
        "steps": steps, "wall_s": round(wall, 3), "env_steps_per_s": round(steps / wall, 1),
        "env_s": round(env.env_seconds, 3), "env_share": round(env.env_seconds / wall, 4),
        **log.rates(model),
    }
    if args.save:
        model.save(args.save)
    if args.export:
        sb3.export(model, args.export)
        out["model"] = args.export
    if args.eval > 0:
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            path = args.export or os.path.join(tmp, "model.pt")
            if not args.export:
                sb3.export(model, path)
            out["eval"] = evaluate(args, path)
    if args.json:
        print(json.dumps(out))
    else:
        print(f"sb3_ppo: {steps} steps in {wall:.1f} s = {out['env_steps_per_s']:.0f} env steps/s "
              f"(sinav step {100 * out['env_share']:.1f} %), {out['episodes']} episodes, "
              f"success rate {out['success_rate']} (last 100), collision {out['collision_rate']}, "
              f"timeout {out['timeout_rate']}, return {out['ep_rew_mean']}, "
              f"length {out['ep_len_mean']}")
        for scenario, m in out.get("eval", {}).items():
            print(f"  {scenario}: {m}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
