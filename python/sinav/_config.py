"""From Python arguments to the strict C++ config reader (python/src/config_py.cc)."""

from __future__ import annotations

import json
import os

from . import _sinav

# Short keyword names for the most used config keys; any other key is given with its section,
# either as "section.key" (via overrides=[...] or **{"reward.r_si": 2.0}) or as section__key.
ALIASES = {
    "history": "observation.history",
    "max_humans": "observation.max_humans",
    "frame": "observation.frame",
    "normalize": "observation.normalize",
    "humans": "scenario.humans",
    "reward_model": "reward.model",
    "weighting": "reward.weighting",
    "invalid_action": "env.invalid_action",
    "dt": "sim.dt",
}


MAX_SEED = 2**64 - 1


def check_seed(seed) -> int:
    """A seed as an int in [0, 2**64), or ValueError saying what was given."""
    if isinstance(seed, (bool, float)) or not hasattr(seed, "__index__"):
        raise ValueError(f"seed must be an integer in [0, 2**64), got {seed!r}")
    seed = int(seed)
    if not 0 <= seed <= MAX_SEED:
        raise ValueError(f"seed must be an integer in [0, 2**64), got {seed}")
    return seed


def _yaml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)  # a double-quoted YAML scalar
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    if hasattr(value, "item"):  # numpy scalars
        return _yaml_value(value.item())
    raise ValueError(f"cannot use {value!r} ({type(value).__name__}) as a config value")


def override_strings(overrides=(), kwargs=None) -> list[str]:
    """["key.path=value", ...] from explicit overrides and keyword arguments."""
    out = []
    if isinstance(overrides, str):  # one override given bare: overrides="sim.dt=0.1"
        overrides = [overrides]
    for o in overrides or ():
        if not isinstance(o, str) or "=" not in o:
            raise ValueError(f"an override must be a 'key.path=value' string, got {o!r}")
        out.append(o)
    for key, value in (kwargs or {}).items():
        path = ALIASES.get(key, key.replace("__", "."))
        out.append(f"{path}={_yaml_value(value)}")
    return out


def resolve(name_or_config, overrides=(), kwargs=None):
    """A _sinav.Config from a built-in scenario name, a YAML path or an existing Config."""
    if isinstance(name_or_config, _sinav.Config):
        if overrides or kwargs:
            raise ValueError("overrides apply to a name or a path, not to an already loaded Config")
        return name_or_config
    if isinstance(name_or_config, os.PathLike):
        name_or_config = os.fspath(name_or_config)
    if not isinstance(name_or_config, str):
        raise TypeError("expected a scenario name, a YAML config path or a sinav.Config, got "
                        f"{type(name_or_config).__name__}")
    return _sinav.load_config(name_or_config, override_strings(overrides, kwargs))


def load_config(name_or_path, overrides=(), **kwargs):
    """Reads a config (see sinav.make for the arguments); ValueError on a bad one."""
    return resolve(name_or_path, overrides, kwargs)
