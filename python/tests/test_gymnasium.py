"""The env under the real Gymnasium, when it is on the path: Gymnasium's check_env on every kind
of scenario (built-in, scene file, recorded, mixture, experiment config, a Config) with its
rgb_array rendering, the ids `import sinav` registers, gymnasium.make's keywords and
max_episode_steps, and a Gymnasium wrapper. Skipped when Gymnasium cannot be imported (then
test_env.py runs on the stand-in spaces)."""

import os
import warnings

import numpy as np
import pytest

import sinav
from peers import import_peer

DATA = os.path.join(os.path.dirname(__file__), "data")
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# What check_env may still say of sinav's env: the rows hold distances and velocities without
# bounds (docs/observation.md), so the observation Box is unbounded.
UNBOUNDED = ("A Box observation space minimum value is -infinity",
             "A Box observation space maximum value is -infinity")


@pytest.fixture(scope="module")
def gym():
    return import_peer("gymnasium")


def check_env_warnings(gym, env_id, **kwargs):
    """Runs Gymnasium's check_env on gymnasium.make(env_id, **kwargs) (which makes the env again
    for each render mode from its spec); returns its warnings but the unbounded Box's."""
    from gymnasium.utils.env_checker import check_env
    env = gym.make(env_id, **kwargs)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    env.close()
    return [str(w.message) for w in caught
            if not any(u in str(w.message) for u in UNBOUNDED)]


KINDS = {
    "built-in": ("sinav/circle_crossing-v0", {}),
    "built-in, history 15": ("sinav/circle_crossing_he-v0", {"history": 15}),
    "scene file": ("sinav/config-v0", {"name_or_config": os.path.join(DATA, "two_humans.yaml")}),
    "recorded": ("sinav/zara1-v0", {"max_humans": 12}),
    "recorded, reactive": ("sinav/hotel_reactive-v0", {}),
    "mixture": ("sinav/config-v0", {"name_or_config": "circle_crossing*2+zara1",
                                    "max_humans": 20}),
    "experiment config": ("sinav/config-v0",
                          {"name_or_config": os.path.join(REPO, "configs",
                                                          "socially_integrated.yaml")}),
}


@pytest.mark.parametrize("kind", list(KINDS))
def test_check_env_passes_on_every_kind_of_scenario(gym, kind):
    env_id, kwargs = KINDS[kind]
    assert check_env_warnings(gym, env_id, **kwargs) == []


def test_check_env_passes_with_rgb_array_rendering(gym):
    if not sinav.features()["render"]:
        assert sinav.make("circle_crossing").metadata["render_modes"] == []
        pytest.skip("this build of the sinav module has no renderer")
    assert check_env_warnings(gym, "sinav/passing_prox-v0", render_mode="rgb_array",
                              render_width=96, render_height=64) == []
    env = gym.make("sinav/passing_prox-v0", render_mode="rgb_array", render_width=96,
                   render_height=64)
    env.reset(seed=0)
    assert env.render().shape == (64, 96, 3)


def test_check_env_passes_on_a_config_object(gym):
    # Gymnasium deep-copies gymnasium.make's keywords each time it makes the env again.
    config = sinav.load_config("circle_crossing_ho", history=2)
    assert check_env_warnings(gym, "sinav/config-v0", name_or_config=config) == []


def test_without_a_spec_check_env_says_so(gym):
    # The warning the ids remove (it is what check_env said of sinav.make before they existed).
    from gymnasium.utils.env_checker import check_env
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(sinav.make("circle_crossing"))
    assert any("not having a spec" in str(w.message) for w in caught)


def test_every_scenario_has_an_id(gym):
    ids = {i for i in gym.envs.registry if i.startswith("sinav/")}
    assert ids == {f"sinav/{n}-v0" for n in sinav.scenario_names()} | {"sinav/config-v0"}
    assert {"sinav/circle_crossing-v0", "sinav/univ_reactive-v0"} <= ids
    assert sinav.features()["gymnasium"]


def test_make_takes_sinav_keywords_and_max_episode_steps(gym):
    env = gym.make("sinav/circle_crossing_ho-v0", history=3, humans=4, max_episode_steps=5,
                   overrides=["reward.r_si=2.0"])
    assert env.spec.id == "sinav/circle_crossing_ho-v0" and env.spec.max_episode_steps == 5
    config = env.unwrapped.config
    assert (config.scenario, config.history, config.num_humans) == ("circle_crossing_ho", 3, 4)
    assert "r_si: 2" in config.to_yaml()
    obs, _ = env.reset(seed=0)
    assert obs["obs"].shape == (4, 6 + 2 + 5 * 4)
    # The same scene as sinav.make for the same seed.
    same, _ = sinav.make("circle_crossing_ho", history=3, humans=4).reset(seed=0)
    np.testing.assert_array_equal(obs["obs"], same["obs"])
    for t in range(5):
        obs, reward, terminated, truncated, info = env.step(np.zeros(2, np.float32))
        assert not terminated
    assert truncated and info["summary"]["steps"] == 5
    with pytest.raises(ValueError, match=r"observation\.history.*-1 is out of range"):
        gym.make("sinav/circle_crossing-v0", history=-1)


def test_without_max_episode_steps_the_env_ends_its_episodes_itself(gym):
    # No id sets max_episode_steps: success, collision and timeout are `terminated` (docs/env.md).
    env = gym.make("sinav/circle_crossing-v0", history=0)
    assert env.spec.max_episode_steps is None
    env.reset(seed=1)
    for _ in range(10_000):
        _, _, terminated, truncated, info = env.step(np.array([1.0, 0.0], np.float32))
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["end"] in ("success", "collision", "timeout")


def test_record_episode_statistics_wrapper(gym):
    env = gym.wrappers.RecordEpisodeStatistics(gym.make("sinav/circle_crossing-v0", history=0))
    env.reset(seed=2)
    rng = np.random.default_rng(0)
    while True:
        _, _, terminated, truncated, info = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        if terminated or truncated:
            break
    assert info["episode"]["l"][()] == info["summary"]["steps"]
    assert info["episode"]["r"][()] == pytest.approx(info["summary"]["return"], abs=1e-4)
