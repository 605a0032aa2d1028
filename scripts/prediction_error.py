#!/usr/bin/env python3
"""How well simple predictors foresee the recorded ETH/UCY people, 1 s and 2 s ahead.

The safety shield and the `predictive` robot (docs/recorded.md) predict every person at constant
velocity, the velocity of the last 0.2 s simulation step. This script asks whether a better
predictor is at hand, in the simulator's own terms: every track linearly interpolated to the 0.2 s
step (ETH's annotations 2/3 s apart, the others' 0.4 s), a prediction made at every step of a
person walking (faster than 0.3 m/s) with 2.4 s of past and 2 s of future in the track, and its
error at 1 s and 2 s. Predictors:

  cv        constant velocity of the last step (the shield's)
  cv_0.8s   constant velocity averaged over the last 0.8 s (likewise 0.4 s, 1.2 s)
  turn      constant speed and turn rate of the last two 0.4 s
  ridge     a linear model of the last 2.4 s of positions in the person's heading frame, fitted
            by ridge regression on the four other scenes (leave one scene out)

and the shield's clearance growth (0.02 m + 0.25 m/s x the time ahead) beside one that gives each
person more in proportion to how far its own constant-velocity prediction made 1 s ago missed
(`adaptive`, the same mean clearance): the share of predictions the clearance does not cover.
The recordings (each track contiguous, the reader refuses gaps), their time base and the
shield's constants come from the sinav module. Needs numpy.

    PYTHONPATH=build/python python3 scripts/prediction_error.py
"""
import argparse

import numpy as np

import sinav
from recorded_contacts import replayed_scenes

CONSTANTS = sinav.planner_constants()
DT = CONSTANTS["dt"]  # s, the simulation step
PAST, AHEAD = 12, (5, 10)  # steps: 2.4 s of past, predictions 1 s and 2 s ahead
# The shield's clearance: FIXED + GROWTH * seconds ahead (plan/prediction.h).
GROWTH, FIXED = CONSTANTS["predict_clearance_growth"], CONSTANTS["plan_clearance"]


def tracks(recording):
    """Each person's annotated track, interpolated to the simulation step: arrays (steps, 2)."""
    out = []
    for p in recording["people"]:
        points = p["points"]
        if len(points) < 2:
            continue
        t = np.arange(len(points)) * recording["annotation_seconds"]
        ts = np.arange(0.0, t[-1] + 1e-9, DT)
        out.append(np.stack([np.interp(ts, t, points[:, 0]), np.interp(ts, t, points[:, 1])], 1))
    return out


def samples(runs):
    """Past (n, PAST + 1, 2) and future (n, len(AHEAD), 2) relative to the position now."""
    past, future = [], []
    for r in runs:
        for i in range(PAST, len(r) - max(AHEAD)):
            past.append(r[i - PAST:i + 1] - r[i])
            future.append(np.stack([r[i + k] - r[i] for k in AHEAD]))
    return np.array(past), np.array(future)


def velocity(past, steps, ago=0):
    end = past.shape[1] - 1 - ago
    return (past[:, end] - past[:, end - steps]) / (steps * DT)


def constant_velocity(past, steps):
    v = velocity(past, steps)
    return np.stack([v * k * DT for k in AHEAD], 1)


def constant_turn(past):
    v1, v0 = velocity(past, 2), velocity(past, 2, ago=2)
    heading = np.arctan2(v1[:, 1], v1[:, 0])
    turn = np.angle(np.exp(1j * (heading - np.arctan2(v0[:, 1], v0[:, 0])))) / 2.0  # per step
    speed = np.linalg.norm(v1, axis=1) * DT
    turn = np.where(np.linalg.norm(v0, axis=1) < 0.3, 0.0, turn)
    pos, out = np.zeros_like(v1), []
    for k in range(1, max(AHEAD) + 1):
        a = heading + turn * k
        pos = pos + np.stack([np.cos(a), np.sin(a)], 1) * speed[:, None]
        if k in AHEAD:
            out.append(pos.copy())
    return np.stack(out, 1)


def heading_frame(past):
    v = velocity(past, 1)
    a = -np.arctan2(v[:, 1], v[:, 0])
    c, s = np.cos(a), np.sin(a)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)  # (n, 2, 2)


def ridge_features(past):
    rot = heading_frame(past)
    local = np.einsum("nij,nkj->nki", rot, past[:, :-1]).reshape(len(past), -1)
    return np.hstack([local, np.ones((len(past), 1))]), rot


def ridge_fit(past, future, lam=1.0):
    x, rot = ridge_features(past)
    y = np.einsum("nij,nkj->nki", rot, future).reshape(len(future), -1)
    return np.linalg.solve(x.T @ x + lam * np.eye(x.shape[1]), x.T @ y)


def ridge_predict(w, past):
    x, rot = ridge_features(past)
    local = (x @ w).reshape(len(past), len(AHEAD), 2)
    return np.einsum("nji,nkj->nki", rot, local)


def main():
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    data = {}
    for scene in replayed_scenes():
        runs = sum((tracks(r) for r in sinav.recordings(scene)), [])
        data[scene] = samples(runs)
    print("error (m) at 1 s / 2 s, median and p90, of people walking; share the clearance misses")
    print(f"{'scene':6s} {'predictor':9s} {'1 s med':>8s} {'p90':>6s} {'2 s med':>8s} {'p90':>6s}")
    for scene, (past, future) in data.items():
        walking = np.linalg.norm(velocity(past, 1), axis=1) > 0.3
        others = [s for s in data if s != scene]
        w = ridge_fit(np.concatenate([data[s][0] for s in others]),
                      np.concatenate([data[s][1] for s in others]))
        predictors = {"cv": constant_velocity(past, 1)}
        for steps in (2, 4, 6):
            predictors[f"cv_{steps * DT:.1f}s"] = constant_velocity(past, steps)
        predictors["turn"] = constant_turn(past)
        predictors["ridge"] = ridge_predict(w, past)
        for name, pred in predictors.items():
            err = np.linalg.norm(pred - future, axis=2)[walking]
            cols = " ".join(f"{np.median(err[:, j]):8.3f} {np.percentile(err[:, j], 90):6.3f}"
                            for j in range(len(AHEAD)))
            print(f"{scene:6s} {name:9s} {cols}")
        # The clearance: the shield's, and one scaled by each person's own miss 1 s ago.
        err = np.linalg.norm(predictors["cv"] - future, axis=2)[walking]
        v_then = velocity(past, 1, ago=AHEAD[0])
        missed = np.linalg.norm(past[:, -1 - AHEAD[0]] + v_then * AHEAD[0] * DT, axis=1)[walking]
        shares = []
        for j, k in enumerate(AHEAD):
            fixed = FIXED + GROWTH * k * DT
            extra = missed * k / AHEAD[0]
            adaptive = fixed - extra.mean() + extra
            shares.append(f"{k * DT:.0f} s: shield {100 * (err[:, j] > fixed).mean():.1f} %, "
                          f"adaptive {100 * (err[:, j] > adaptive).mean():.1f} %")
        print(f"{scene:6s} clearance misses  " + "; ".join(shares))


if __name__ == "__main__":
    main()
