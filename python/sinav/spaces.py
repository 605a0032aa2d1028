"""Observation and action spaces.

Real ``gymnasium.spaces`` when gymnasium is importable; otherwise small stand-ins with the same
attributes (``shape``, ``low``, ``high``, ``dtype``, ``sample()``, ``contains()``, ``seed()``)."""

from __future__ import annotations

import numpy as np

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym
    from gymnasium import spaces as _gym_spaces
except ImportError:  # pragma: no cover
    _gym = None
    _gym_spaces = None

HAVE_GYMNASIUM = _gym is not None


class _FallbackBox:
    """A box in R^shape with bounds, like gymnasium.spaces.Box."""

    def __init__(self, low, high, shape, dtype=np.float32, seed=None):
        self.shape = tuple(int(s) for s in shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        unbounded = ~(np.isfinite(self.low) & np.isfinite(self.high))
        out = self._rng.uniform(low, high).astype(self.dtype)
        if unbounded.any():
            out[unbounded] = self._rng.normal(size=int(unbounded.sum())).astype(self.dtype)
        return out

    def contains(self, x) -> bool:
        x = np.asarray(x)
        return (x.shape == self.shape and bool(np.all(x >= self.low))
                and bool(np.all(x <= self.high)))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class _FallbackDict:
    """A dict of spaces, like gymnasium.spaces.Dict."""

    def __init__(self, spaces: dict, seed=None):
        self.spaces = dict(spaces)
        if seed is not None:
            self.seed(seed)

    def seed(self, seed=None):
        for k, s in enumerate(self.spaces.values()):
            s.seed(None if seed is None else seed + k)
        return [seed]

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}

    def contains(self, x) -> bool:
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(self.spaces[k].contains(v) for k, v in x.items()))

    __contains__ = contains

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k!r}: {v!r}" for k, v in self.spaces.items()) + ")"


def Box(low, high, shape, dtype=np.float32):
    if HAVE_GYMNASIUM:
        return _gym_spaces.Box(low=low, high=high, shape=tuple(shape), dtype=dtype)
    return _FallbackBox(low, high, shape, dtype)


def Dict(spaces: dict):
    if HAVE_GYMNASIUM:
        return _gym_spaces.Dict(spaces)
    return _FallbackDict(spaces)


def observation_space(max_humans: int, row_size: int, batch: int | None = None):
    """{"obs": (max_humans, row_size) float32, "mask": (max_humans,) float32 in {0, 1}}."""
    lead = () if batch is None else (batch,)
    return Dict({
        "obs": Box(-np.inf, np.inf, lead + (max_humans, row_size), np.float32),
        "mask": Box(0.0, 1.0, lead + (max_humans,), np.float32),
    })


def action_space(batch: int | None = None):
    """The normalised action [-1, 1]^2: (v, dtheta) for the unicycle robot (SPEC §3)."""
    lead = () if batch is None else (batch,)
    return Box(-1.0, 1.0, lead + (2,), np.float32)
