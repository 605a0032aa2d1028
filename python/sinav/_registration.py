"""sinav's scenarios as Gymnasium ids (docs/python.md, "Gymnasium ids"), registered on `import
sinav` when Gymnasium is importable:

    gymnasium.make("sinav/circle_crossing-v0", history=15, max_episode_steps=200)
    gymnasium.make("sinav/config-v0", name_or_config="circle_crossing*4+hotel+univ")

Every keyword of gymnasium.make other than its own (max_episode_steps, disable_env_checker, ...)
goes to sinav.make. No id sets max_episode_steps: the env ends each episode itself (success,
collision or the scene's timeout, all `terminated`, docs/env.md); max_episode_steps cuts episodes
shorter, with `truncated`.
"""

from __future__ import annotations

from . import _sinav

ENTRY_POINT = "sinav.env:make"
CONFIG_ID = "sinav/config-v0"  # any name, mixture, scene file or experiment config: name_or_config=


def env_id(scenario: str) -> str:
    """The Gymnasium id of a scenario of sinav.scenario_names()."""
    return f"sinav/{scenario}-v0"


def register_envs(gymnasium) -> list[str]:
    """Registers every scenario's id and CONFIG_ID (once; already registered ids are kept)."""
    ids = {env_id(name): {"name_or_config": name} for name in _sinav.scenario_names()}
    ids[CONFIG_ID] = {}
    for env, kwargs in ids.items():
        if env not in gymnasium.envs.registry:
            gymnasium.register(env, entry_point=ENTRY_POINT, kwargs=kwargs)
    return list(ids)
