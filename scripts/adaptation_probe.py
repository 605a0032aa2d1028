#!/usr/bin/env python3
"""What can be known of a human's hidden personal space from what the robot observes.

A supervised probe (docs/adaptation.md, "What can be known"): episodes of a scenario (the circle
crossing's training mix of HO and HE crowds by default) are driven by several robot behaviours in each world
(`sim.human_robot_space`); at every step, every human within r_SI = 3 m of the robot is a sample
whose target is its r_prox. Predictors read exactly what the robot observes — its own row with
k = 0 ... 15 steps of history, or all rows of the step — optionally with candidate cues the
paper's rows lack (the robot's own velocity, the human's distance to its nearest other human).
The held-out R^2 (split by episode) is the ceiling on what a policy can adapt to.

    PYTHONPATH=build/python /usr/bin/python3 scripts/adaptation_probe.py \\
        --behaviour si=runs/reproduce/train/si_seed0/model.pt --out probe.md

Needs numpy and torch (Debian's python3-torch).
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np
import torch

import sinav

ROBOT = 6          # o_0 values at the front of every row
CONSTANT = 2       # r_i, r_i + r_0
TEMPORAL = 5       # d, dp (2), dv (2) per history slot
HISTORY = 15       # the rows are recorded at k = 15; shorter histories are cut from them
R_SI = 3.0         # m: the humans that reward the robot, the probe's samples


def robot_action(behaviour, obs, mask, rng):
    """The normalised action of a scripted behaviour, or of a model (PolicyRunner)."""
    if behaviour == "straight":  # full speed, turn toward the goal (goal frame: theta = heading - goal)
        theta = float(obs[-1, 3])
        return np.array([1.0, np.clip(-theta / (math.pi / 3.0), -1.0, 1.0)], np.float32)
    if behaviour == "random":  # an untrained policy: mean 0, std e^-1
        return np.clip(rng.normal(0.0, math.exp(-1.0), 2), -1.0, 1.0).astype(np.float32)
    return behaviour.act(obs[None], mask[None])[0]


def collect(scenario, world_space, behaviour, episodes, seed, rng):
    """Samples of one world and behaviour: features per (step, human) and the step's rows."""
    env = sinav.make(scenario, history=HISTORY, overrides=[f"sim.human_robot_space={world_space}"])
    samples = {"row": [], "v0": [], "nn": [], "r_prox": [], "episode": [], "homogeneous": [],
               "step_index": [], "row_index": []}
    steps_obs, steps_mask = [], []
    for e in range(episodes):
        obs_d, _ = env.reset(seed=seed) if e == 0 else env.reset()
        scene = env.scene()
        n = len(scene["agents"])
        r_prox = np.array([a["r_prox"] for a in scene["agents"]])
        radius = np.array([a["radius"] for a in scene["agents"]])
        homogeneous = np.ptp(r_prox[1:]) < 1e-12
        # The candidate cues' histories (newest first), kept here as the observation keeps its own.
        v0_hist = None
        nn_hist = None
        done = False
        while not done:
            world = env.world()
            pos, vel = np.asarray(world["pos"]), np.asarray(world["vel"])
            goal = np.asarray(scene["agents"][0]["goal"])
            angle = math.atan2(goal[1] - pos[0, 1], goal[0] - pos[0, 0])
            c, s = math.cos(-angle), math.sin(-angle)
            v0 = np.array([c * vel[0, 0] - s * vel[0, 1], s * vel[0, 0] + c * vel[0, 1]])
            gaps = np.linalg.norm(pos[1:, None, :] - pos[None, 1:, :], axis=2)
            gaps = gaps - radius[1:, None] - radius[None, 1:]
            np.fill_diagonal(gaps, np.inf)
            nn = np.minimum(gaps.min(axis=1), 5.0)
            if v0_hist is None:
                v0_hist = np.repeat(v0[None], HISTORY + 1, axis=0)
                nn_hist = np.repeat(nn[None], HISTORY + 1, axis=0)
            else:
                v0_hist = np.concatenate([v0[None], v0_hist[:-1]])
                nn_hist = np.concatenate([nn[None], nn_hist[:-1]])
            obs, mask = obs_d["obs"], obs_d["mask"]
            # Rows are sorted farthest first (ties by index), the padding first: map them.
            d = np.linalg.norm(pos[1:] - pos[0], axis=1)
            order = sorted(range(n - 1), key=lambda h: (-d[h] ** 2, h))
            rows = len(mask)
            first = rows - len(order)
            step_index = len(steps_obs)
            steps_obs.append(obs.copy())
            steps_mask.append(mask.copy())
            for r, h in enumerate(order):
                if d[h] >= R_SI:
                    continue
                samples["row"].append(obs[first + r])
                samples["v0"].append(v0_hist.reshape(-1))
                samples["nn"].append(nn_hist[:, h])
                samples["r_prox"].append(r_prox[h + 1])
                samples["episode"].append(e)
                samples["homogeneous"].append(homogeneous)
                samples["step_index"].append(step_index)
                samples["row_index"].append(first + r)
            action = robot_action(behaviour, obs, mask, rng)
            obs_d, _, terminated, truncated, _ = env.step(action)
            done = terminated or truncated
    out = {k: np.asarray(v) for k, v in samples.items()}
    out["steps_obs"] = np.asarray(steps_obs, np.float32)
    out["steps_mask"] = np.asarray(steps_mask, np.float32)
    return out


def cut_history(rows, k):
    """The rows as a robot with history k sees them (the newest k + 1 temporal parts)."""
    return rows[..., : ROBOT + CONSTANT + TEMPORAL * (k + 1)]


def features(data, k, cues):
    """The feature matrix of a probe: the own row at history k, plus the named cues."""
    parts = [cut_history(data["row"], k)[:, ROBOT:]]  # o_0 carries nothing about the human
    if "v0" in cues:
        parts.append(data["v0"][:, : 2 * (k + 1)])
    if "nn" in cues:
        parts.append(data["nn"][:, : k + 1])
    return np.concatenate(parts, axis=1).astype(np.float32)


def r2(y, p):
    return 1.0 - float(np.sum((y - p) ** 2)) / max(float(np.sum((y - y.mean()) ** 2)), 1e-12)


def split(episodes, seed):
    """Train / validation / test by episode (70 / 15 / 15)."""
    ids = np.unique(episodes)
    rng = np.random.default_rng(seed)
    rng.shuffle(ids)
    a, b = int(0.7 * len(ids)), int(0.85 * len(ids))
    sets = [set(ids[:a]), set(ids[a:b]), set(ids[b:])]
    return [np.array([e in s for e in episodes]) for s in sets]


def ridge(x, y, train, val, test):
    mu, sd = x[train].mean(0), x[train].std(0) + 1e-6
    z = (x - mu) / sd
    z = np.concatenate([z, np.ones((len(z), 1), np.float32)], axis=1)
    best = None
    for lam in (1e-2, 1e-1, 1.0, 10.0, 100.0):
        a = z[train].T @ z[train] + lam * np.eye(z.shape[1])
        w = np.linalg.solve(a, z[train].T @ y[train])
        score = r2(y[val], z[val] @ w)
        if best is None or score > best[0]:
            best = (score, w)
    return z[test] @ best[1]


class SetModel(torch.nn.Module):
    """All rows of the step: each row encoded, the mean of the real rows as context, and the
    target row's code with the context into a head (a deep-sets reading of the joint rows)."""

    def __init__(self, width):
        super().__init__()
        self.encode = torch.nn.Sequential(torch.nn.Linear(width, 128), torch.nn.ReLU(),
                                          torch.nn.Linear(128, 64), torch.nn.ReLU())
        self.head = torch.nn.Sequential(torch.nn.Linear(128, 128), torch.nn.ReLU(),
                                        torch.nn.Dropout(0.1), torch.nn.Linear(128, 1))

    def forward(self, rows, mask, target):
        code = self.encode(rows)                      # (B, H, 64)
        m = mask.unsqueeze(-1)
        context = (code * m).sum(1) / m.sum(1).clamp(min=1.0)
        own = code[torch.arange(len(target)), target]
        return self.head(torch.cat([own, context], dim=1)).squeeze(1)


class PairModel(torch.nn.Module):
    """All rows of the step read in pairs: the target row with each other real row, and the
    difference of their relative positions (the two humans' offset, in the rows' frame) with its
    length, history included — how two humans space themselves, from the robot's rows alone."""

    def __init__(self, width, k):
        super().__init__()
        self.k = k
        pair = 2 * width + 3 * (k + 1)
        self.encode = torch.nn.Sequential(torch.nn.Linear(pair, 128), torch.nn.ReLU(),
                                          torch.nn.Linear(128, 64), torch.nn.ReLU())
        self.head = torch.nn.Sequential(torch.nn.Linear(64 + width, 128), torch.nn.ReLU(),
                                        torch.nn.Dropout(0.1), torch.nn.Linear(128, 1))

    def forward(self, rows, mask, target):
        b, h, w = rows.shape
        own = rows[torch.arange(b), target]                          # (B, W)
        # dp of every history slot: after the constant part, 5 values a slot, dp at 1..2.
        slots = rows[:, :, CONSTANT:].reshape(b, h, self.k + 1, TEMPORAL)[..., 1:3]
        offset = slots - slots[torch.arange(b), target].unsqueeze(1)  # (B, H, k + 1, 2)
        gap = offset.norm(dim=-1)                                     # (B, H, k + 1)
        pairs = torch.cat([own.unsqueeze(1).expand(b, h, w), rows,
                           offset.reshape(b, h, -1), gap], dim=2)
        code = self.encode(pairs)                                     # (B, H, 64)
        others = mask.clone()
        others[torch.arange(b), target] = 0.0
        m = others.unsqueeze(-1)
        pooled = (code * m).sum(1) / m.sum(1).clamp(min=1.0)
        return self.head(torch.cat([pooled, own], dim=1)).squeeze(1)


def mlp(width):
    return torch.nn.Sequential(torch.nn.Linear(width, 128), torch.nn.ReLU(), torch.nn.Dropout(0.1),
                               torch.nn.Linear(128, 128), torch.nn.ReLU(), torch.nn.Dropout(0.1),
                               torch.nn.Linear(128, 1), torch.nn.Flatten(0))


def fit_torch(model, inputs, y, train, val, test, epochs, seed):
    """Adam on the squared error, the epoch with the best validation R^2 kept."""
    torch.manual_seed(seed)
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    yt = torch.from_numpy(y.astype(np.float32))
    idx_train = np.flatnonzero(train)
    rng = np.random.default_rng(seed)

    def predict(mask):
        model.eval()
        with torch.no_grad():
            out = [model(*[t[torch.from_numpy(chunk)] for t in inputs])
                   for chunk in np.array_split(np.flatnonzero(mask), max(1, mask.sum() // 4096))]
        model.train()
        return torch.cat(out).numpy()

    best = (-np.inf, None)
    for _ in range(epochs):
        rng.shuffle(idx_train)
        for chunk in np.array_split(idx_train, max(1, len(idx_train) // 256)):
            b = torch.from_numpy(chunk)
            loss = torch.mean((model(*[t[b] for t in inputs]) - yt[b]) ** 2)
            opt.zero_grad()
            loss.backward()
            opt.step()
        score = r2(y[val], predict(val))
        if score > best[0]:
            best = (score, predict(test))
    return best[1]


def probe(data, name, k, cues, model, seed, epochs):
    y = data["r_prox"].astype(np.float64)
    train, val, test = split(data["episode"], seed)
    if model in ("set", "pairs"):
        obs = torch.from_numpy(cut_history(data["steps_obs"], k)[:, :, ROBOT:].copy())
        rows = obs[torch.from_numpy(data["step_index"])]
        mask = torch.from_numpy(data["steps_mask"])[torch.from_numpy(data["step_index"])]
        extra = []
        if cues:
            own = torch.from_numpy(features(data, k, cues)[:, -(2 * (k + 1) * ("v0" in cues) +
                                                                (k + 1) * ("nn" in cues)):])
            extra = [own]
        target = torch.from_numpy(data["row_index"])
        if extra:  # the cues of the target human join its row (the others' cues are not kept)
            rows = rows.clone()
            pad = torch.zeros(rows.shape[0], rows.shape[1], extra[0].shape[1])
            pad[torch.arange(len(target)), target] = extra[0]
            rows = torch.cat([rows, pad], dim=2)
        net = SetModel(rows.shape[2]) if model == "set" else PairModel(rows.shape[2], k)
        pred = fit_torch(net, [rows, mask, target], y, train, val, test, epochs, seed)
    else:
        x = features(data, k, cues)
        if model == "ridge":
            pred = ridge(x, y, train, val, test)
        else:
            x = (x - x[train].mean(0)) / (x[train].std(0) + 1e-6)
            pred = fit_torch(mlp(x.shape[1]), [torch.from_numpy(x)], y, train, val, test,
                             epochs, seed)
    he = ~data["homogeneous"][test]
    # Where the robot must decide: the human within 1.5 m (surface) of it.
    near = data["row"][test][:, ROBOT + CONSTANT] - data["row"][test][:, ROBOT + 1] < 1.5
    return {"probe": name, "r2": r2(y[test], pred), "r2_he": r2(y[test][he], pred[he]),
            "r2_near": r2(y[test][near], pred[near]), "samples": int(len(y))}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--worlds", default="1,0.5,0", help="sim.human_robot_space values")
    ap.add_argument("--scenario", default="circle_crossing",
                    help="where the samples come from (any scenario name sinav.make takes)")
    ap.add_argument("--behaviour", action="append", default=[],
                    help="NAME=MODEL.pt (a trained robot), besides straight and random")
    ap.add_argument("--episodes", type=int, default=150, help="per world and behaviour")
    ap.add_argument("--epochs", type=int, default=25)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--out", help="write the table here (Markdown) too")
    ap.add_argument("--probes", help="only the probes whose names contain one of these "
                    "comma-separated words (default: all)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    behaviours = [("straight", "straight"), ("random", "random")]
    for spec in args.behaviour:
        name, path = spec.split("=", 1)
        behaviours.append((name, sinav._sinav.PolicyRunner(path)))
    probes = [("own row, k=0", 0, (), "mlp"), ("own row, k=3", 3, (), "mlp"),
              ("own row, k=7", 7, (), "mlp"), ("own row, k=15", 15, (), "mlp"),
              ("own row, k=15 (ridge)", 15, (), "ridge"),
              ("own row + robot velocity, k=15", 15, ("v0",), "mlp"),
              ("own row + nearest-human gap, k=15", 15, ("nn",), "mlp"),
              ("all rows, k=0", 0, (), "set"), ("all rows, k=15", 15, (), "set"),
              ("all rows + both cues, k=15", 15, ("v0", "nn"), "set"),
              ("pairs of rows, k=3", 3, (), "pairs"), ("pairs of rows, k=15", 15, (), "pairs")]
    if args.probes:
        words = args.probes.split(",")
        probes = [p for p in probes if any(w in p[0] for w in words)]
    lines = ["| world (`sim.human_robot_space`) | robots driving | samples | " +
             " | ".join(p[0] for p in probes) + " |",
             "|---|---|---|" + "---|" * len(probes)]
    rng = np.random.default_rng(args.seed)
    for space in [float(w) for w in args.worlds.split(",")]:
        parts = []
        t0 = time.time()
        for b, (bname, behaviour) in enumerate(behaviours):
            d = collect(args.scenario, space, behaviour, args.episodes, args.seed + 1000 * b, rng)
            d["episode"] = d["episode"] + 100000 * b  # distinct episodes across behaviours
            d["step_index"] = d["step_index"] + sum(len(p["steps_obs"]) for p in parts)
            parts.append(d)
        data = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
        print(f"world {space}: {len(data['r_prox'])} samples in {time.time() - t0:.0f} s",
              file=sys.stderr, flush=True)
        cells = []
        for name, k, cues, model in probes:
            t1 = time.time()
            res = probe(data, name, k, cues, model, args.seed, args.epochs)
            cells.append(f"{res['r2']:.2f} / {res['r2_he']:.2f} / {res['r2_near']:.2f}")
            print(f"  {name}: R2 {res['r2']:.3f}, HE {res['r2_he']:.3f}, near "
                  f"{res['r2_near']:.3f} ({time.time() - t1:.0f} s)", file=sys.stderr, flush=True)
        lines.append(f"| {space:g} | {', '.join(b for b, _ in behaviours)} | "
                     f"{len(data['r_prox'])} | " + " | ".join(cells) + " |")
    table = "\n".join(lines)
    print(table)
    if args.out:
        with open(args.out, "w") as f:
            f.write(table + "\n")


if __name__ == "__main__":
    main()
