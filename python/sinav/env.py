"""The Gymnasium-style single environment (sinav.make)."""

from __future__ import annotations

import os

import numpy as np

from . import _sinav, spaces
from ._config import check_seed as _check_seed, resolve

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym
    _Base = _gym.Env
except ImportError:  # pragma: no cover
    _Base = object



class SinavEnv(_Base):
    """One crowd-navigation episode at a time, with the Gymnasium API.

    Observation: {"obs": (max_humans, row_size) float32, "mask": (max_humans,) float32}, rows
    farthest first, closest last, padding rows first with mask 0 (docs/observation.md).
    Action: (2,) float32 in [-1, 1] (clipped), the normalised (v, dtheta) of SPEC §3.

    Seeding: reset(seed=s) starts seed stream s; its e-th episode (counting from that reset) is
    the scene of mix_seed(s, e), the same scene `sinav eval --seed s` and env 0 of VecEnv(seed=s)
    draw (env i of VecEnv(seed=s) draws the stream vec_env_seed(s, i)). reset() without a seed continues the stream.
    """

    # rgb_array in builds with the renderer (sinav.features()["render"]).
    metadata = {"render_modes": ["rgb_array"] if _sinav._features["render"] else [],
                "render_fps": 5}

    def __init__(self, config, render_mode=None, render_width=640, render_height=480):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.config = config
        self.render_mode = render_mode
        self.render_width, self.render_height = int(render_width), int(render_height)
        self._core = _sinav.Env(config, render_mode == "rgb_array")
        self.max_humans = self._core.max_humans
        self.row_size = self._core.row_size
        self.observation_space = spaces.observation_space(self.max_humans, self.row_size)
        self.action_space = spaces.action_space()
        self._stream = None
        self._episode = 0
        self.scene_seed = None  # the raw seed of the current episode's scene

    def reset(self, *, seed=None, options=None):
        if seed is not None:  # ValueError for a bad seed, before Gymnasium sees it
            seed = _check_seed(seed)
        if _Base is not object:
            super().reset(seed=seed)
        options = options or {}
        unknown = set(options) - {"scene_seed"}
        if unknown:
            raise ValueError(f"unknown reset options {sorted(unknown)} (allowed: scene_seed)")
        if "scene_seed" in options:  # a raw scene seed, outside any stream
            scene_seed = _check_seed(options["scene_seed"])
        else:
            if seed is not None:
                self._stream, self._episode = _check_seed(seed), 0
            elif self._stream is None:  # like Gymnasium: unseeded means fresh entropy
                self._stream, self._episode = int.from_bytes(os.urandom(8), "little"), 0
            scene_seed = _sinav.mix_seed(self._stream, self._episode)
            self._episode += 1
        self.scene_seed = scene_seed
        return self._core.reset(scene_seed)

    def step(self, action):
        return self._core.step(action)

    def render(self):
        if not _sinav._features["render"]:
            raise NotImplementedError(
                "render() needs the figure renderer (src/viz, sinav_viz), which this build of "
                "the sinav module does not include")
        if self.render_mode != "rgb_array":
            raise ValueError("render() needs sinav.make(..., render_mode='rgb_array')")
        return self._core.render(self.render_width, self.render_height)

    def close(self):
        pass

    # Introspection (copies): the scene of the episode and the world now.
    def scene(self) -> dict:
        return self._core.scene()

    def world(self) -> dict:
        return self._core.world()

    def world_hash(self) -> int:
        return self._core.world_hash()

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"<SinavEnv {self.config!r}>"


def make(name_or_config, *, render_mode=None, overrides=(), render_width=640, render_height=480,
         **kwargs) -> SinavEnv:
    """An environment from a built-in scenario name, a YAML file or a sinav.Config.

    name_or_config: "circle_crossing", "circle_crossing_ho", "circle_crossing_he",
        "passing_prox", "passing_noprox", "standing_prox", "standing_noprox", "square_crossing";
        a recorded ETH/UCY scene "eth", "hotel", "univ", "zara1", "zara2" (or with "_reactive";
        sinav.scenario_names() lists them all); a mixture of those, "circle_crossing*4+hotel+
        univ" (one part per episode, docs/scenarios.md); a scene file (.yaml with robot and
        humans); an experiment config (.yaml with scenario/observation/reward/... sections, as
        `sinav train` reads); or a Config from sinav.load_config.
    overrides: ["key.path=value", ...] in YAML syntax, as `--set` on the command line.
    kwargs: config keys: history, max_humans, frame, humans, reward_model, weighting,
        invalid_action, dt, or any section__key (reward__r_si=2.0).
    A bad name, key or value raises ValueError with the config reader's message.
    """
    config = resolve(name_or_config, overrides, kwargs)
    return SinavEnv(config, render_mode=render_mode, render_width=render_width,
                    render_height=render_height)
