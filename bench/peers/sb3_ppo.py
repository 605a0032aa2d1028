#!/usr/bin/env python3
"""Stable-Baselines3 2.3.2 PPO on sinav's vectorised env: throughput and success rate.

The peer of `sinav train` / `sinav bench train` (bench/peers/README.md): the trainer the paper
used, with the paper's network and Table I, on sinav.VecEnv through the Python bindings.

  PYTHONPATH=/work/peers/sb3:/work/peers/gymnasium:build/python \
      /usr/bin/python3 bench/peers/sb3_ppo.py --steps 20480 --json

- Observation space: gymnasium Dict {"obs": (max_humans, row_size), "mask": (max_humans,)},
  the sinav layout unchanged (rows farthest first, padding rows in front with mask 0).
- Features: a single-layer LSTM (policy.lstm_hidden, 64) over the rows in order, masked rows
  leave (h, c) unchanged; its last hidden state + the first 6 values of the last row (o_0).
  torch.nn.LSTM on the whole batch when every row is real, the same gates by hand otherwise.
- Policy: SB3's MultiInputPolicy (ActorCriticPolicy) with that extractor, shared by actor and
  critic, net_arch pi=vf=[256, 256], ReLU, log_std_init from the config (-1), ortho init.
- PPO: Table I, read from the config's ppo section (n_steps = ppo.n_steps / num_envs).
- Episode infos ("episode" {"r", "l", "t"}, "is_success", "terminal_observation") are made by
  the wrapper, so SB3's ep_info_buffer / ep_success_buffer hold the last 100 episodes.
- No reward warm-up: the Python VecEnv has no hook for train.reward_warmup_steps, so the
  configured reward applies from the first step (sinav train's SI config fades R_prox in over
  its first 1 M steps).

If stable_baselines3 or gymnasium cannot be imported the script prints one line and exits 0
(a skip). It downloads and installs nothing.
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
SETUP_HINT = "see bench/peers/README.md (SB3 v2.3.2 + Gymnasium v0.29.1 from source on PYTHONPATH)"


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--config", default=str(DEFAULT_CONFIG),
                   help="sinav experiment YAML or scenario name (default: %(default)s)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="config override passed to sinav (repeatable), e.g. reward.model=socially_aware")
    p.add_argument("--steps", type=int, default=20480, help="env steps to train (default: %(default)s)")
    p.add_argument("--envs", type=int, default=16, help="number of envs (default: %(default)s)")
    p.add_argument("--seed", type=int, default=0, help="sinav and SB3 seed (default: %(default)s)")
    p.add_argument("--threads", type=int, default=1, help="sinav VecEnv worker threads (default: 1)")
    p.add_argument("--csv", metavar="FILE", help="per-rollout log: steps, fps, success rate, ...")
    p.add_argument("--json", action="store_true", help="print one JSON line with the results")
    p.add_argument("--eval", type=int, default=0, metavar="EPISODES",
                   help="after training, evaluate the deterministic policy with sinav.evaluate on "
                        "circle_crossing_ho and _he in the config's world, EPISODES each, the "
                        "scenes of `sinav eval --seed 1000` (default: no evaluation)")
    p.add_argument("--save", metavar="FILE", help="save the trained SB3 model (a .zip)")
    p.add_argument("--verbose", type=int, default=0, help="SB3 verbosity (1: its log table)")
    p.add_argument("--check", action="store_true",
                   help="check the wrapper and the masked LSTM instead of training (exit 1 on failure)")
    return p.parse_args(argv)


def import_peers():
    """(sb3, gymnasium) or None after printing why."""
    try:
        import gymnasium
        import stable_baselines3
    except ImportError as e:  # also when torch is missing: SB3 imports it
        print(f"sb3_ppo: skipped: cannot import {e.name or e} ({e}); {SETUP_HINT}")
        return None
    if stable_baselines3.__version__ != "2.3.2":
        print(f"sb3_ppo: warning: stable_baselines3 {stable_baselines3.__version__}, not the 2.3.2 "
              "this peer is written for", file=sys.stderr)
    return stable_baselines3, gymnasium


def config_sections(config) -> dict:
    """The resolved config as a dict (sinav.Config exposes few fields; to_yaml has all)."""
    text = config.to_yaml()
    try:
        import yaml
        return yaml.safe_load(text)
    except ImportError:  # a minimal reader for the two-level "section:\n  key: value" layout
        out, section = {}, None
        for line in text.splitlines():
            line = line.split("#", 1)[0].rstrip()
            if not line:
                continue
            if not line.startswith(" "):
                section = out.setdefault(line.rstrip(":"), {})
            elif line.startswith("  ") and not line.startswith("   ") and ":" in line:
                key, value = line.strip().split(":", 1)
                value = value.strip()
                try:
                    section[key] = json.loads(value) if value.startswith("[") else float(value)
                except ValueError:
                    section[key] = value
        return out


def build(args):
    """Everything but the imports of SB3 (done by the caller): env, model, helpers."""
    import numpy as np
    import torch
    from gymnasium import spaces
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
    from stable_baselines3.common.vec_env.base_vec_env import VecEnv as Sb3VecEnv

    import sinav

    torch.set_num_threads(1)
    try:
        torch.set_num_interop_threads(1)
    except RuntimeError:  # already set
        pass

    class SinavSb3VecEnv(Sb3VecEnv):
        """sinav.VecEnv as an SB3 VecEnv (auto-reset, episode infos like VecMonitor)."""

        def __init__(self, config, num_envs, seed, threads=1):
            self.vec = sinav.VecEnv(config, num_envs=num_envs, seed=seed, threads=threads)
            h, row = config.max_humans, config.row_size
            obs_space = spaces.Dict({
                "obs": spaces.Box(-np.inf, np.inf, (h, row), np.float32),
                "mask": spaces.Box(0.0, 1.0, (h,), np.float32),
            })
            act_space = spaces.Box(-1.0, 1.0, (2,), np.float32)
            super().__init__(num_envs, obs_space, act_space)
            self.default_seed = seed
            self._actions = None
            self.ep_returns = np.zeros(num_envs, dtype=np.float64)
            self.ep_lengths = np.zeros(num_envs, dtype=np.int64)
            self.ends = collections.deque(maxlen=100)  # "success" / "collision" / "timeout"
            self.episodes = 0
            self.env_seconds = 0.0   # inside sinav.VecEnv.step (C++ stepping + its Python wrapper)
            self.step_seconds = 0.0  # all of step_wait (env + copies + infos)
            self.t_start = time.time()

        def _obs(self):
            # Copies: SB3 keeps the returned obs as _last_obs and stores it after the next step,
            # when sinav's views hold newer data.
            return {"obs": self.vec.observations.copy(), "mask": self.vec.masks.copy()}

        def reset(self):
            seed = self._seeds[0]  # SB3's seed(s) sets seed + i for env i, as sinav does
            self.vec.reset(seed=self.default_seed if seed is None else seed)
            self._reset_seeds()
            self.ep_returns[:] = 0.0
            self.ep_lengths[:] = 0
            return self._obs()

        def step_async(self, actions):
            self._actions = np.ascontiguousarray(actions, dtype=np.float32)

        def step_wait(self):
            t0 = time.perf_counter()
            _, rewards, terminated, truncated, info = self.vec.step(self._actions)
            t1 = time.perf_counter()
            rewards = rewards.copy()
            dones = terminated | truncated
            self.ep_returns += rewards
            self.ep_lengths += 1
            infos = [{} for _ in range(self.num_envs)]
            if info:
                final = info["final_observation"]
                for i, fi in info["final_info"].items():
                    summary = fi["summary"]
                    infos[i] = {
                        "terminal_observation": {"obs": final["obs"][i].copy(),
                                                 "mask": final["mask"][i].copy()},
                        "episode": {"r": round(float(self.ep_returns[i]), 6),
                                    "l": int(self.ep_lengths[i]),
                                    "t": round(time.time() - self.t_start, 6)},
                        "is_success": bool(fi["is_success"]),
                        "end": fi["end"],
                        "sinav_summary": summary,  # for --check: sinav's own episode totals
                    }
                    if truncated[i] and not terminated[i]:
                        infos[i]["TimeLimit.truncated"] = True  # never: sinav does not truncate
                    self.ends.append(fi["end"])
                    self.episodes += 1
                    self.ep_returns[i] = 0.0
                    self.ep_lengths[i] = 0
            self.env_seconds += t1 - t0
            self.step_seconds += time.perf_counter() - t0
            return self._obs(), rewards, dones.copy(), infos

        def close(self):
            self.vec.close()

        def get_attr(self, attr_name, indices=None):
            n = len(list(self._get_indices(indices)))
            if attr_name == "render_mode":
                return [None] * n
            return [getattr(self.vec, attr_name)] * n

        def set_attr(self, attr_name, value, indices=None):
            raise AttributeError(f"sinav envs have no settable attribute {attr_name!r}")

        def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
            return [getattr(self.vec, method_name)(i, *method_args, **method_kwargs)
                    for i in self._get_indices(indices)]

        def env_is_wrapped(self, wrapper_class, indices=None):
            return [False] * len(list(self._get_indices(indices)))

    class MaskedLstmExtractor(BaseFeaturesExtractor):
        """The paper's features: masked LSTM over the human rows + o_0 of the last row."""

        def __init__(self, observation_space, lstm_hidden=64):
            super().__init__(observation_space, features_dim=lstm_hidden + 6)
            self.hidden = lstm_hidden
            self.lstm = torch.nn.LSTM(observation_space["obs"].shape[-1], lstm_hidden,
                                      batch_first=True)

        def lstm_masked(self, x, mask):
            # torch's gate order (i, f, g, o); a row with mask 0 keeps (h, c).
            w_ih, w_hh = self.lstm.weight_ih_l0, self.lstm.weight_hh_l0
            xw = torch.nn.functional.linear(x, w_ih, self.lstm.bias_ih_l0 + self.lstm.bias_hh_l0)
            keep = (mask > 0.5).unsqueeze(2)
            h = x.new_zeros(x.shape[0], self.hidden)
            c = x.new_zeros(x.shape[0], self.hidden)
            for t in range(x.shape[1]):
                gi, gf, gg, go = (xw[:, t] + h @ w_hh.t()).chunk(4, 1)
                c_new = torch.sigmoid(gf) * c + torch.sigmoid(gi) * torch.tanh(gg)
                h_new = torch.sigmoid(go) * torch.tanh(c_new)
                c = torch.where(keep[:, t], c_new, c)
                h = torch.where(keep[:, t], h_new, h)
            return h

        def forward(self, observations, force_masked=False):
            x, mask = observations["obs"], observations["mask"]
            if not force_masked and bool((mask > 0.5).all()):
                h = self.lstm(x)[1][0][0]
            else:
                h = self.lstm_masked(x, mask)
            return torch.cat([h, x[:, -1, :6]], 1)

    class RolloutLog(BaseCallback):
        """One row per rollout (at its end, before its update) to --csv."""

        def __init__(self, env, path):
            super().__init__()
            self.env, self.path, self.file = env, path, None

        def _on_training_start(self):
            self.t0 = time.perf_counter()
            if self.path:
                self.file = open(self.path, "w")
                self.file.write("steps,wall_s,fps,env_share,episodes,success_rate,collision_rate,"
                                "timeout_rate,ep_rew_mean,ep_len_mean\n")

        def _on_step(self):
            return True

        def _on_rollout_end(self):
            if not self.file:
                return
            wall = time.perf_counter() - self.t0
            r = rates(self.env, self.model)
            self.file.write(f"{self.num_timesteps},{wall:.3f},{self.num_timesteps / wall:.1f},"
                            f"{self.env.env_seconds / wall:.4f},{self.env.episodes},"
                            f"{r['success_rate']},{r['collision_rate']},{r['timeout_rate']},"
                            f"{r['ep_rew_mean']},{r['ep_len_mean']}\n")
            self.file.flush()

        def _on_training_end(self):
            if self.file:
                self.file.close()

    try:
        config = sinav.load_config(args.config, args.overrides)
    except ValueError as e:  # sinav's strict config reader names the bad key
        raise SystemExit(f"sb3_ppo: {e}")
    cfg = config_sections(config)
    pol, ppo = cfg["policy"], cfg["ppo"]
    if ppo["n_steps"] % args.envs:
        raise SystemExit(f"sb3_ppo: ppo.n_steps {ppo['n_steps']} is not a multiple of --envs {args.envs}")
    act = {"relu": torch.nn.ReLU, "tanh": torch.nn.Tanh}[pol["activation"]]
    env = SinavSb3VecEnv(config, args.envs, args.seed, args.threads)
    model = PPO(
        "MultiInputPolicy", env,
        learning_rate=float(ppo["learning_rate"]), n_steps=int(ppo["n_steps"]) // args.envs,
        batch_size=int(ppo["batch_size"]), n_epochs=int(ppo["n_epochs"]),
        gamma=float(ppo["gamma"]), gae_lambda=float(ppo["gae_lambda"]),
        clip_range=float(ppo["clip_range"]), clip_range_vf=None,
        normalize_advantage=bool(ppo["normalize_advantage"]),
        ent_coef=float(ppo["ent_coef"]), vf_coef=float(ppo["vf_coef"]),
        max_grad_norm=float(ppo["max_grad_norm"]),
        policy_kwargs=dict(
            features_extractor_class=MaskedLstmExtractor,
            features_extractor_kwargs=dict(lstm_hidden=int(pol["lstm_hidden"])),
            share_features_extractor=True,
            net_arch=dict(pi=[int(n) for n in pol["policy_layers"]],
                          vf=[int(n) for n in pol["value_layers"]]),
            activation_fn=act, log_std_init=float(pol["log_std_init"]), ortho_init=True),
        seed=args.seed, device="cpu", verbose=args.verbose)
    return config, env, model, RolloutLog


def rates(env, model) -> dict:
    import numpy as np
    ends = list(env.ends)
    n = max(len(ends), 1)
    eps = list(model.ep_info_buffer)
    succ = list(model.ep_success_buffer)
    return {
        "episodes": env.episodes,
        "success_rate": round(float(np.mean(succ)), 4) if succ else None,
        "collision_rate": round(ends.count("collision") / n, 4) if ends else None,
        "timeout_rate": round(ends.count("timeout") / n, 4) if ends else None,
        "ep_rew_mean": round(float(np.mean([e["r"] for e in eps])), 4) if eps else None,
        "ep_len_mean": round(float(np.mean([e["l"] for e in eps])), 2) if eps else None,
    }


def evaluate(args, model) -> dict:
    """sinav.evaluate (the C++ evaluator, Table II's metrics) of the deterministic SB3 policy."""
    import numpy as np

    import sinav

    def act(obs, mask):
        action, _ = model.predict({"obs": obs[None], "mask": mask[None]}, deterministic=True)
        return np.asarray(action[0], dtype=np.float32)

    out = {}
    for scenario in ("circle_crossing_ho", "circle_crossing_he"):
        config = sinav.load_config(args.config, list(args.overrides) + [f"scenario.name={scenario}"])
        s = sinav.evaluate(config, act, episodes=args.eval, seed=1000)["summary"]
        out[scenario] = {k: s[k] for k in ("success", "collisions", "timeouts", "proxemic_entries",
                                           "proxemic_violations")}
        out[scenario]["time_ratio_robot"] = round(s["time_ratio_robot"]["mean"], 4)
        out[scenario]["human_return"] = round(s["human_return"]["mean"], 4)
    return out


def train(args) -> int:
    import stable_baselines3
    import torch

    config, env, model, RolloutLog = build(args)
    t0 = time.perf_counter()
    model.learn(total_timesteps=args.steps, callback=RolloutLog(env, args.csv))
    wall = time.perf_counter() - t0
    steps = model.num_timesteps
    out = {
        "peer": "sb3_ppo", "sb3": stable_baselines3.__version__, "torch": torch.__version__,
        "config": args.config, "overrides": args.overrides, "envs": args.envs, "seed": args.seed,
        "reward_model": config.reward_model, "humans": config.num_humans,
        "max_humans": config.max_humans, "row_size": config.row_size,
        "steps": steps, "wall_s": round(wall, 3), "env_steps_per_s": round(steps / wall, 1),
        "env_s": round(env.env_seconds, 3), "env_share": round(env.env_seconds / wall, 4),
        "wrapper_s": round(env.step_seconds - env.env_seconds, 3),
        **rates(env, model),
    }
    if args.save:
        model.save(args.save)
    if args.eval > 0:
        out["eval"] = evaluate(args, model)
    if args.json:
        print(json.dumps(out))
    else:
        print(f"sb3_ppo: {steps} steps in {wall:.1f} s = {out['env_steps_per_s']:.0f} env steps/s "
              f"(sinav step {100 * out['env_share']:.1f} %), {out['episodes']} episodes, "
              f"success rate {out['success_rate']} (last 100), collision {out['collision_rate']}, "
              f"timeout {out['timeout_rate']}, return {out['ep_rew_mean']}, length {out['ep_len_mean']}")
        for scenario, m in out.get("eval", {}).items():
            print(f"  {scenario}: {m}")
    return 0


def check(args) -> int:
    """(1) one SB3 rollout replayed on a fresh sinav.VecEnv: the same observations, rewards and
    episode starts; SB3's episode infos equal sinav's summaries. (2) the masked LSTM ignores
    padding rows whatever they hold, and agrees with torch.nn.LSTM when every row is real."""
    import numpy as np
    import torch
    from stable_baselines3.common.callbacks import BaseCallback

    import sinav

    config, env, model, _ = build(args)
    seen = []

    class Collect(BaseCallback):
        def _on_step(self):
            for info in self.locals["infos"]:
                if "episode" in info:
                    seen.append(info)
            return True

    n_steps = model.n_steps
    rollouts = max(1, -(-args.steps // (n_steps * args.envs)))
    ok = True
    buf_obs, buf_mask, buf_act, buf_rew, buf_start = [], [], [], [], []

    class Keep(BaseCallback):
        def _on_step(self):
            return True

        def _on_rollout_end(self):
            b = self.model.rollout_buffer
            buf_obs.append(b.observations["obs"].copy())
            buf_mask.append(b.observations["mask"].copy())
            buf_act.append(b.actions.copy())
            buf_rew.append(b.rewards.copy())
            buf_start.append(b.episode_starts.copy())

    model.learn(total_timesteps=rollouts * n_steps * args.envs, callback=[Collect(), Keep()])
    obs = np.concatenate(buf_obs)
    mask = np.concatenate(buf_mask)
    acts = np.clip(np.concatenate(buf_act), -1, 1).astype(np.float32)
    rew = np.concatenate(buf_rew)
    start = np.concatenate(buf_start)

    # (1) replay the clipped actions on a fresh VecEnv with the same seed.
    vec = sinav.VecEnv(config, num_envs=args.envs, seed=args.seed)
    o, _ = vec.reset()
    starts = np.ones(args.envs, dtype=bool)
    ret = np.zeros(args.envs)
    length = np.zeros(args.envs, dtype=int)
    replay_eps = []
    worst_obs = worst_rew = 0.0
    start_mismatch = 0
    for t in range(obs.shape[0]):
        worst_obs = max(worst_obs, float(np.abs(o["obs"] - obs[t]).max()),
                        float(np.abs(o["mask"] - mask[t]).max()))
        start_mismatch += int((starts != start[t].astype(bool)).sum())
        o, r, term, trunc, info = vec.step(acts[t])
        worst_rew = max(worst_rew, float(np.abs(r - rew[t]).max()))
        ret += r
        length += 1
        starts = term | trunc
        for i in info.get("final_info", {}):
            replay_eps.append((t, i, ret[i], int(length[i]), info["final_info"][i]["summary"]))
            ret[i], length[i] = 0.0, 0
    print(f"check: {obs.shape[0]} vector steps replayed: max |obs diff| {worst_obs:.3g}, "
          f"max |reward diff| {worst_rew:.3g}, episode-start mismatches {start_mismatch}")
    ok &= worst_obs == 0.0 and worst_rew == 0.0 and start_mismatch == 0

    n = min(len(seen), len(replay_eps))
    d_r = max([abs(seen[k]["episode"]["r"] - seen[k]["sinav_summary"]["return"]) for k in range(len(seen))]
              + [0.0])
    d_l = sum(seen[k]["episode"]["l"] != seen[k]["sinav_summary"]["steps"] for k in range(len(seen)))
    d_replay = sum(abs(seen[k]["episode"]["r"] - replay_eps[k][2]) > 1e-5
                   or seen[k]["episode"]["l"] != replay_eps[k][3] for k in range(n))
    succ_ok = all(s["is_success"] == (s["sinav_summary"]["end"] == "success") for s in seen)
    print(f"check: {len(seen)} episodes: SB3 'episode' vs sinav summary: max |r diff| {d_r:.3g}, "
          f"l mismatches {d_l}; vs the replay: {d_replay} mismatches of {n}; is_success ok: {succ_ok}")
    for k in range(min(5, n)):
        e, s = seen[k]["episode"], seen[k]["sinav_summary"]
        print(f"  episode {k}: SB3 r={e['r']:.6f} l={e['l']}  sinav return={s['return']:.6f} "
              f"steps={s['steps']} end={s['end']}  replay r={replay_eps[k][2]:.6f} l={replay_eps[k][3]}")
    ok &= d_r < 1e-4 and d_l == 0 and d_replay == 0 and succ_ok and len(seen) == len(replay_eps)
    in_buffer = list(model.ep_info_buffer)[-3:]
    print(f"check: last ep_info_buffer entries {[(e['r'], e['l']) for e in in_buffer]}, "
          f"last wrapper episodes {[(s['episode']['r'], s['episode']['l']) for s in seen[-3:]]}")
    ok &= [(e["r"], e["l"]) for e in in_buffer] == [(s["episode"]["r"], s["episode"]["l"]) for s in seen[-3:]]

    # (2) masking, on the trained extractor and the rollout's observations.
    ext = model.policy.features_extractor
    with torch.no_grad():
        x = torch.from_numpy(obs.reshape(-1, *obs.shape[2:]))
        m = torch.from_numpy(mask.reshape(-1, mask.shape[2]))
        real = m.sum(1).long()
        padded = int((real < m.shape[1]).sum())
        f = ext({"obs": x, "mask": m})
        worst = 0.0
        for n_real in real.unique().tolist():
            rows = real == n_real
            xs = x[rows][:, x.shape[1] - n_real:]
            assert bool((m[rows][:, x.shape[1] - n_real:] > 0.5).all()), "padding is not in front"
            h = ext.lstm(xs)[1][0][0] if n_real > 0 else torch.zeros(int(rows.sum()), ext.hidden)
            ref = torch.cat([h, x[rows][:, -1, :6]], 1)
            worst = max(worst, float((f[rows] - ref).abs().max()))
        garbage = x.clone()
        pad = (m < 0.5).unsqueeze(2).expand_as(x)
        garbage[pad] = torch.randn(int(pad.sum())) * 100.0
        # o_0 of the last row is a feature; keep it when the last row is padding (no humans)
        garbage[:, -1, :6] = x[:, -1, :6]
        g = ext({"obs": garbage, "mask": m})
        d_garbage = float((g - f).abs().max())
        full = m.new_ones(m.shape)
        d_fused = float((ext({"obs": x, "mask": full}) - ext({"obs": x, "mask": full},
                                                              force_masked=True)).abs().max())
    print(f"check: {x.shape[0]} observations, {padded} with padding rows: masked LSTM vs LSTM on "
          f"the real rows only {worst:.3g}; garbage in padding rows changes features by "
          f"{d_garbage:.3g}; fused vs masked path (all rows real) {d_fused:.3g}")
    ok &= worst < 1e-5 and d_garbage == 0.0 and d_fused < 1e-5
    print("check: " + ("OK" if ok else "FAILED"))
    return 0 if ok else 1


def main(argv=None) -> int:
    args = parse_args(argv)
    if import_peers() is None:
        return 0
    try:
        import sinav  # noqa: F401
    except ImportError as e:
        print(f"sb3_ppo: cannot import sinav ({e}): put the build's python/ directory on PYTHONPATH",
              file=sys.stderr)
        return 2
    return check(args) if args.check else train(args)


if __name__ == "__main__":
    sys.exit(main())
