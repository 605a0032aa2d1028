"""The batched vector env: numpy views onto the C++ VecEnv buffers (EnvPool style)."""

from __future__ import annotations

import numpy as np

from . import _sinav, spaces
from ._config import check_seed as _check_seed, resolve


def _count(name, value, lo, hi):
    """An integer argument in [lo, hi] (the ranges of train.num_envs / train.threads); 2.5, -1
    or "4" are errors naming the argument, not silently truncated."""
    import numbers
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {value!r}")
    if not lo <= value <= hi:
        raise ValueError(f"{name} = {value} is out of range (allowed: {lo} to {hi})")
    return int(value)


class VecEnv:
    """num_envs environments stepped together in C++ (GIL released, `threads` workers).

    Env i draws its e-th episode from mix_seed(vec_env_seed(seed, i), e), exactly the scenes a
    single env reset with seed=vec_env_seed(seed, i) draws (env 0: seed itself). Arrays are
    views onto the C++ buffers, made once and overwritten in place by every step (copy what you
    keep):

      observations (num_envs, max_humans, row_size) float32   masks (num_envs, max_humans) float32
      rewards (num_envs,) float32   terminated, truncated (num_envs,) bool

    An env whose episode ends is reset within the same step: the live buffers hold the new
    episode's first observation; info["final_observation"] (views) holds the final one, valid
    where info["_final_observation"], and info["final_info"][i] the final step's info.
    """

    def __init__(self, name_or_config, num_envs=16, seed=0, threads=1, *, overrides=(), **kwargs):
        self.config = resolve(name_or_config, overrides, kwargs)
        self.num_envs = _count("num_envs", num_envs, 1, 4096)
        self.threads = _count("threads", threads, 1, 1024)
        self.single_observation_space = spaces.observation_space(
            self.config.max_humans, self.config.row_size)
        self.single_action_space = spaces.action_space()
        self.observation_space = spaces.observation_space(
            self.config.max_humans, self.config.row_size, batch=self.num_envs)
        self.action_space = spaces.action_space(batch=self.num_envs)
        self._build(seed)

    def _build(self, seed):
        self.seed = _check_seed(seed)
        self._core = _sinav.VecEnv(self.config, self.num_envs, self.seed, self.threads)
        v = self._core._views()
        self.observations, self.masks = v["obs"], v["mask"]
        self.rewards, self.terminated, self.truncated = v["rewards"], v["terminated"], v["truncated"]
        self.final_observations, self.final_masks = v["final_obs"], v["final_mask"]
        self._final = {"obs": self.final_observations, "mask": self.final_masks}
        self._started = False

    def reset(self, *, seed=None, options=None):
        """Restarts every env at its first episode. A new seed rebuilds the C++ VecEnv (the
        arrays are then new views: fetch them again)."""
        if options:
            raise ValueError("VecEnv.reset takes no options")
        if seed is not None and _check_seed(seed) != self.seed:
            self._build(seed)
        self._core.reset()
        self._started = True
        return {"obs": self.observations, "mask": self.masks}, {}

    def step(self, actions):
        """actions: (num_envs, 2) in [-1, 1] -> (obs, rewards, terminated, truncated, info)."""
        done = self._core.step(actions)
        info = {}
        if done:
            ended = np.zeros(self.num_envs, dtype=bool)
            ended[done] = True
            info["final_observation"] = self._final
            info["_final_observation"] = ended
            info["final_info"] = {i: self._core.info(i) for i in done}
        return ({"obs": self.observations, "mask": self.masks}, self.rewards, self.terminated,
                self.truncated, info)

    def _env_index(self, env) -> int:
        if isinstance(env, bool) or not isinstance(env, (int, np.integer)):
            raise TypeError(f"env must be an integer index, got {env!r}")
        if not 0 <= int(env) < self.num_envs:
            raise IndexError(f"env {env} is out of range (0 to {self.num_envs - 1})")
        return int(env)

    def info(self, env: int) -> dict:
        """The full info of env's last step (for an env that just ended: of its final step)."""
        return self._core.info(self._env_index(env))

    def world(self, env: int) -> dict:
        return self._core.world(self._env_index(env))

    def scene(self, env: int) -> dict:
        return self._core.scene(self._env_index(env))

    def close(self):
        pass

    def __len__(self):
        return self.num_envs

    def __repr__(self):
        return f"<sinav.VecEnv num_envs={self.num_envs} seed={self.seed} {self.config!r}>"
