#!/usr/bin/env python3
"""Python VecEnv steps/s against the same C++ VecEnv loop (no Python per step).

    PYTHONPATH=build/python /usr/bin/python3 python/bench_vec_env.py [--envs 16] [--steps 2000]

Both loops step the same config, seeds and (pre-drawn) actions; the reported ratio is
Python steps/s / C++ steps/s (env steps = vector steps x num_envs). Best of --repeats interleaved runs each.
"""

import argparse
import os
import sys
import time

import numpy as np

# This script sits next to the source package python/sinav (which has no compiled _sinav):
# import the built one from PYTHONPATH instead.
_here = os.path.dirname(os.path.abspath(__file__))
sys.path = [p for p in sys.path if os.path.abspath(p or os.curdir) != _here]

import sinav  # noqa: E402
from sinav import _sinav  # noqa: E402


def bench_python(config, envs, seed, threads, actions):
    """Seconds for the Python VecEnv.step loop (the public wrapper, info dicts included)."""
    vec = sinav.VecEnv(config, num_envs=envs, seed=seed, threads=threads)
    vec.reset()
    step = vec.step
    t0 = time.perf_counter()
    for a in actions:
        step(a)
    return time.perf_counter() - t0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", default="circle_crossing")
    p.add_argument("--envs", type=int, default=16)
    p.add_argument("--steps", type=int, default=2000, help="vector steps per run")
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    p.add_argument("--history", type=int, nargs="+", default=[15, 0])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()

    rng = np.random.default_rng(args.seed)
    actions = rng.uniform(-1.0, 1.0, size=(args.steps, args.envs, 2)).astype(np.float32)
    print(f"{'scenario':<16} {'k':>3} {'thr':>3} {'C++ steps/s':>12} {'Py steps/s':>12} {'ratio':>6}")
    worst = None
    for history in args.history:
        config = sinav.load_config(args.scenario, history=history)
        for threads in args.threads:
            cpp, py = float("inf"), float("inf")
            for _ in range(args.repeats):  # interleaved, so load from others hits both alike
                cpp = min(cpp, _sinav._bench_cpp_vec_env(config, args.envs, args.seed, threads,
                                                         actions))
                py = min(py, bench_python(config, args.envs, args.seed, threads, actions))
            n = args.steps * args.envs
            ratio = cpp / py
            worst = ratio if worst is None else min(worst, ratio)
            print(f"{args.scenario:<16} {history:>3} {threads:>3} {n / cpp:>12.0f} {n / py:>12.0f} "
                  f"{ratio:>6.2f}")
    print(f"worst ratio {worst:.2f} (target >= 0.8)")


if __name__ == "__main__":
    main()
