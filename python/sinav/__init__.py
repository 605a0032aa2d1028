"""sinav: socially integrated crowd navigation, from Python.

    import sinav
    env = sinav.make("circle_crossing", history=0)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

    vec = sinav.VecEnv("circle_crossing", num_envs=16, seed=0, threads=2)

With Gymnasium: gymnasium.make("sinav/circle_crossing-v0", history=15); with Stable-Baselines3:
import sinav.sb3 (docs/python.md).
"""

from . import _sinav, spaces
from ._config import load_config
from ._sinav import (Config, mix_seed, planner_constants, recorded_scene_names, recordings,
                     reward_model_names, scenario_names, vec_env_seed)
from .env import SinavEnv, make
from .vector import VecEnv

__all__ = ["Config", "SinavEnv", "VecEnv", "evaluate", "features", "load_config", "make",
           "mix_seed", "model_frame", "planner_constants", "recorded_scene_names", "recordings",
           "reward_model_names", "scenario_names", "spaces", "vec_env_seed"]

__version__ = "0.1.0"

if spaces.HAVE_GYMNASIUM:  # gymnasium.make("sinav/circle_crossing-v0", ...) (_registration.py)
    import gymnasium as _gymnasium

    from ._registration import register_envs as _register_envs
    _register_envs(_gymnasium)


def features() -> dict:
    """What this build and this Python have: {"render", "evaluate", "policy_runner" (the C++
    parts built), "gymnasium" (real gymnasium.spaces and ids), "stable_baselines3" (sinav.sb3
    can be imported)}, each a bool."""
    import importlib.util
    return dict(_sinav._features, gymnasium=spaces.HAVE_GYMNASIUM,
                stable_baselines3=importlib.util.find_spec("stable_baselines3") is not None)


def model_frame(module) -> str:
    """The observation frame ("world", "heading" or "goal") a model.pt loaded with
    torch.jit.load was trained in: its `frame` attribute, or `ego_frame` for older models."""
    if hasattr(module, "frame"):
        return str(module.frame)
    return "heading" if bool(module.ego_frame) else "world"


def evaluate(config, policy, episodes=100, seed=0, name="", shield=False):
    """Table II metrics of a policy, with the C++ evaluator (as `sinav eval`).

    config: a name, path or Config (as sinav.make); policy: "orca", "straight", "still",
    "oracle", "oracle_seen" (holonomic only), "predictive", a PolicyRunner or a callable
    (obs (max_humans, row_size), mask (max_humans,)) -> action (2,). shield: wrap the policy in
    the safety shield (`sinav eval --shield`, docs/recorded.md). Episode e uses the scene of
    mix_seed(seed, e). Returns {"summary": {...}, "episodes": [...]}.
    """
    if not _sinav._features["evaluate"]:
        raise NotImplementedError("this build of the sinav module has no evaluator (src/eval)")
    from ._config import resolve
    return _sinav.evaluate(resolve(config), policy, episodes, seed, name, shield)
