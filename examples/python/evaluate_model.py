#!/usr/bin/env python3
"""Evaluates a trained model.pt (written by `sinav train`) on the Python env with torch.jit.load.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/evaluate_model.py RUN/model.pt \
        [--scenario circle_crossing_ho] [--episodes 100] [--seed 0]

Episode e is the scene of mix_seed(seed, e), as in `sinav eval --seed`, so the results match
`sinav eval --policy RUN/model.pt --scenario ... --seed ...`. The deterministic action is the
policy mean clipped to [-1, 1]. Also prints the full Table II metrics from the C++ evaluator
driving the same Python model (with the humans' walk after the robot's success).
"""

import argparse

import numpy as np
import torch

import sinav


def main():
    p = argparse.ArgumentParser()
    p.add_argument("model")
    p.add_argument("--scenario", default="circle_crossing_ho")
    p.add_argument("--humans", type=int, default=None)
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()

    torch.set_num_threads(1)
    model = torch.jit.load(args.model)
    model.eval()
    overrides = {"history": int(model.history), "frame": sinav.model_frame(model)}
    if args.humans is not None:
        overrides["humans"] = args.humans
    env = sinav.make(args.scenario, **overrides)

    def act(obs, mask):
        with torch.no_grad():
            a = model(torch.from_numpy(obs)[None], torch.from_numpy(mask)[None])
        return a.clamp(-1.0, 1.0)[0].numpy()

    ends, violations, human_returns = {}, 0, []
    obs, _ = env.reset(seed=args.seed)
    for e in range(args.episodes):
        if e > 0:
            obs, _ = env.reset()
        terminated = truncated = False
        while not (terminated or truncated):
            obs, _, terminated, truncated, info = env.step(act(obs["obs"], obs["mask"]))
        s = info["summary"]
        ends[s["end"]] = ends.get(s["end"], 0) + 1
        violations += s["proxemic_violations"]
        human_returns.append(s["human_return"])
    print(f"{args.scenario}, {args.episodes} episodes (Python loop): {ends}, "
          f"{violations} violations, human return {np.mean(human_returns):.2f}"
          f"±{np.std(human_returns):.2f}")

    if sinav.features()["evaluate"]:
        r = sinav.evaluate(env.config, act, episodes=args.episodes, seed=args.seed)["summary"]
        ms = lambda m: f"{m['mean']:.2f}±{m['std']:.2f}"  # noqa: E731
        print(f"C++ evaluator: success {r['success']}, collisions {r['collisions']}, timeouts "
              f"{r['timeouts']}, violations {r['proxemic_violations']}, distance ratio robot "
              f"{ms(r['distance_ratio_robot'])} human {ms(r['distance_ratio_human'])}, time ratio "
              f"robot {ms(r['time_ratio_robot'])} human {ms(r['time_ratio_human'])}, human return "
              f"{ms(r['human_return'])}")


if __name__ == "__main__":
    main()
