"""The single Gymnasium-style env: shapes, seeding, C++ equality, errors, rendering."""

import numpy as np
import pytest

import sinav
from sinav import _sinav


def random_actions(n, seed=0):
    return np.random.default_rng(seed).uniform(-1, 1, size=(n, 2)).astype(np.float32)


@pytest.mark.parametrize("history,row", [(0, 13), (15, 88)])
def test_shapes_and_dtypes(history, row):
    env = sinav.make("circle_crossing", history=history)
    obs, info = env.reset(seed=3)
    assert set(obs) == {"obs", "mask"}
    assert obs["obs"].shape == (7, row) and obs["obs"].dtype == np.float32
    assert obs["mask"].shape == (7,) and obs["mask"].dtype == np.float32
    assert env.observation_space["obs"].shape == (7, row)
    assert env.observation_space["mask"].shape == (7,)
    assert env.action_space.shape == (2,) and env.action_space.dtype == np.float32
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    assert env.observation_space.contains(obs)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert isinstance(reward, float) and isinstance(terminated, bool)
    assert isinstance(truncated, bool)
    assert env.observation_space.contains(obs)


def test_padding_and_max_humans():
    env = sinav.make("circle_crossing", humans=3, max_humans=5, history=0)
    obs, _ = env.reset(seed=0)
    assert obs["obs"].shape == (5, 13)
    np.testing.assert_array_equal(obs["mask"], [0, 0, 1, 1, 1])
    # Padding rows carry the robot part o_0 (indices 0-5, as in every row); the rest is zero.
    np.testing.assert_array_equal(obs["obs"][:2, :6], np.broadcast_to(obs["obs"][4, :6], (2, 6)))
    np.testing.assert_array_equal(obs["obs"][:2, 6:], 0)
    assert obs["obs"][0, 0] > 0  # d_g


def test_info_mirrors_step_info():
    env = sinav.make("circle_crossing", history=0)
    env.reset(seed=1)
    total = 0.0
    for a in random_actions(400, seed=1):
        _, reward, terminated, truncated, info = env.step(a)
        terms = info["reward"]
        assert set(terms) == {"terminal", "progress", "time", "social", "velocity", "proxemic",
                              "humans_in_range", "total"}
        assert terms["total"] == pytest.approx(reward, abs=0)
        parts = (terms["terminal"] + terms["progress"] + terms["time"] + terms["social"]
                 + terms["velocity"] + terms["proxemic"])
        assert parts == pytest.approx(reward, abs=1e-12)
        assert set(info["events"]) >= {"robot_collisions", "robot_violations", "robot_at_goal",
                                       "human_collisions", "human_violations"}
        total += reward
        if terminated or truncated:
            break
    assert terminated
    assert info["end"] in ("success", "collision", "timeout")
    assert info["summary"]["end"] == info["end"]
    assert info["summary"]["return"] == pytest.approx(total, abs=1e-9)
    with pytest.raises(RuntimeError, match="reset"):
        env.step([0.0, 0.0])


def test_same_seed_same_trajectory_as_cpp_env():
    config = sinav.load_config("circle_crossing_he", history=3)
    env = sinav.make(config)
    actions = random_actions(300, seed=7)
    obs, _ = env.reset(seed=11)
    ref = _sinav._rollout_cpp(config, sinav.mix_seed(11, 0), actions)
    np.testing.assert_array_equal(obs["obs"], ref["obs"][0])
    assert env.world_hash() == ref["hashes"][0]
    for t in range(ref["steps"]):
        obs, reward, terminated, _, info = env.step(actions[t])
        np.testing.assert_array_equal(obs["obs"], ref["obs"][t + 1])
        np.testing.assert_array_equal(obs["mask"], ref["mask"][t + 1])
        assert reward == ref["rewards"][t]
        assert env.world_hash() == ref["hashes"][t + 1]
    assert terminated and info["end"] == ref["end"]
    assert info["summary"] == ref["summary"]


def test_seed_streams():
    env = sinav.make("circle_crossing", history=0)
    a = [env.reset(seed=5)[0]["obs"] for _ in range(1)] + [env.reset()[0]["obs"]]
    b = [env.reset(seed=5)[0]["obs"], env.reset()[0]["obs"]]
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert not np.array_equal(a[0], a[1])
    # The raw scene seed of episode e of stream s is mix_seed(s, e), as `sinav eval` uses.
    env.reset(seed=5)
    assert env.scene_seed == sinav.mix_seed(5, 0)
    env.reset(options={"scene_seed": 42})
    assert env.scene_seed == 42
    with pytest.raises(ValueError):
        env.reset(seed=-1)


def test_bad_config_raises_value_error_with_cpp_message(tmp_path):
    with pytest.raises(ValueError, match=r"scenario\.name.*unknown scenario 'no_such_scenario' "
                                         r"\(valid: circle_crossing"):
        sinav.make("no_such_scenario")
    with pytest.raises(ValueError, match=r"observation\.history.*-1 is out of range"):
        sinav.make("circle_crossing", history=-1)
    with pytest.raises(ValueError, match=r"reward\.model"):
        sinav.make("circle_crossing", reward_model="selfish")
    with pytest.raises(ValueError, match="no such file"):
        sinav.make(str(tmp_path / "missing.yaml"))
    bad = tmp_path / "bad.yaml"
    bad.write_text("observation:\n  history: 2\n  max_hmans: 3\n")
    with pytest.raises(ValueError, match=r"bad\.yaml:3.*max_hmans"):
        sinav.make(str(bad))


def test_experiment_config_file_and_overrides(tmp_path):
    cfg = tmp_path / "exp.yaml"
    cfg.write_text("scenario:\n  name: circle_crossing_ho\n  humans: 4\n"
                   "observation:\n  history: 2\n"
                   "reward:\n  model: socially_aware\n")
    env = sinav.make(str(cfg))
    assert (env.config.scenario, env.config.num_humans, env.config.history) == (
        "circle_crossing_ho", 4, 2)
    assert env.config.reward_model == "socially_aware"
    obs, _ = env.reset(seed=0)
    assert obs["obs"].shape == (4, 6 + 2 + 5 * 3)
    env = sinav.make(cfg, history=0, overrides=["reward.r_si=2.0"], reward__R_v=0.0)
    assert env.config.history == 0
    assert "r_si: 2" in env.config.to_yaml()


def test_scene_file():
    import os
    path = os.path.join(os.path.dirname(__file__), "data", "two_humans.yaml")
    env = sinav.make(path, history=0)
    obs, _ = env.reset(seed=0)
    assert obs["obs"].shape == (2, 13)
    scene = env.scene()
    assert scene["agents"][0]["start"] == (-4.0, 0.0)


def test_action_errors():
    env = sinav.make("circle_crossing", history=0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action has shape \(3,\), expected \(2,\)"):
        env.step([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match=r"action has shape \(1, 2\), expected \(2,\)"):
        env.step(np.zeros((1, 2)))
    with pytest.raises(ValueError, match="not finite"):
        env.step([float("nan"), 0.0])
    # Nothing moved: the episode continues normally.
    obs, reward, terminated, truncated, info = env.step(np.array([0.5, 0.0], dtype=np.float64))
    assert info["summary"]["steps"] == 1


def test_render():
    env = sinav.make("circle_crossing", history=0, render_mode="rgb_array",
                     render_width=160, render_height=120)
    env.reset(seed=0)
    if not sinav.features()["render"]:
        with pytest.raises(NotImplementedError):
            env.render()
        return
    first = env.render()
    assert first.shape == (120, 160, 3) and first.dtype == np.uint8
    for a in random_actions(10):
        env.step(a)
    assert not np.array_equal(env.render(), first)
    with pytest.raises(ValueError, match="render_mode"):
        sinav.make("circle_crossing").render()


def test_recorded_scenes_are_scenarios():
    # The ETH/UCY scenes by name (docs/recorded.md): the closest max_humans recorded people as
    # rows, the same episode for the same seed, and an unknown scene named in the error.
    names = sinav.scenario_names()
    assert "zara1" in names and "univ_reactive" in names
    env = sinav.make("zara1", max_humans=10)
    obs, _ = env.reset(seed=4)
    assert obs["obs"].shape[0] == 10
    first = obs["obs"].copy()
    for _ in range(5):
        obs, _, terminated, truncated, _ = env.step(np.zeros(2, dtype=np.float32))
        if terminated or truncated:
            break
    again, _ = env.reset(seed=4)
    assert np.array_equal(again["obs"], first)
    with pytest.raises(ValueError, match="zara3"):
        sinav.make("zara3")
    # The walks beyond the camera's view are a key of the recorded scenes only.
    bare = sinav.load_config("zara1", overrides=["scenario.walks_beyond_view=0"])
    assert "walks_beyond_view: 0 " in bare.to_yaml()
    assert "walks_beyond_view: 3 " in sinav.load_config("zara1").to_yaml()
    sinav.make("zara1", overrides=["scenario.walks_beyond_view=0"]).reset(seed=4)
    with pytest.raises(ValueError, match="applies only to the recorded scenes"):
        sinav.make("circle_crossing", overrides=["scenario.walks_beyond_view=0"])


def test_mixtures_are_scenarios():
    # A mixture draws one part per episode (docs/scenarios.md): here the circle crossing (7
    # humans, never more) or zara1 (up to 20 people at once: more than 7 rows in some episode).
    env = sinav.make("circle_crossing*2+zara1", max_humans=20)
    most = [int(env.reset(seed=s)[0]["mask"].sum()) for s in range(12)]
    assert max(most) <= 20 and any(m == 7 for m in most)
    assert any(m != 7 for m in most)
    with pytest.raises(ValueError, match="part 'zara9'"):
        sinav.make("circle_crossing+zara9")


def test_planning_robots_by_name():
    # The planning robots (docs/recorded.md) through the C++ evaluator: the oracle crosses zara1
    # without a collision, it and the seen-oracle refuse the unicycle with the key to set; the
    # predictive robot drives the unicycle too.
    if not sinav.features().get("evaluate"):
        pytest.skip("this module has no evaluator")
    holonomic = sinav.load_config("zara1", overrides=["sim.kinematics=holonomic"])
    result = sinav.evaluate(holonomic, "oracle", episodes=5, seed=1000)
    assert result["summary"]["collisions"] == 0
    assert result["summary"]["success"] == 5
    with pytest.raises(ValueError, match="sim.kinematics=holonomic"):
        sinav.evaluate(sinav.load_config("zara1"), "oracle", episodes=1)
    seen = sinav.evaluate(holonomic, "oracle_seen", episodes=5, seed=1000)
    assert seen["summary"]["policy"] == "oracle_seen"
    assert seen["summary"]["timeouts"] == 0
    with pytest.raises(ValueError, match="sim.kinematics=holonomic"):
        sinav.evaluate(sinav.load_config("zara1"), "oracle_seen", episodes=1)
    predictive = sinav.evaluate("zara1", "predictive", episodes=5, seed=1000)
    assert predictive["summary"]["success"] >= 4
    # The shield: the straight robot with it on zara2 (73 collisions in 100 episodes without).
    bare = sinav.evaluate("zara2", "straight", episodes=20, seed=1000)
    safe = sinav.evaluate("zara2", "straight", episodes=20, seed=1000, shield=True)
    assert safe["summary"]["policy"] == "straight+shield"
    assert safe["summary"]["collisions"] * 3 <= bare["summary"]["collisions"]
