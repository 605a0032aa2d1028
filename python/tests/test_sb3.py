"""Stable-Baselines3 on sinav (sinav.sb3), when SB3 is on the path: SB3's check_env on the env;
the SB3 VecEnv's observations, rewards, episode starts and episode infos against a replay on
sinav.VecEnv; the shared LSTM extractor's masking; a short PPO run on a fixed seed whose exported
model.pt acts as SB3's predict does (to 1e-5) in both C++ runners and in `sinav eval` and
`sinav render`; and what the export refuses. Skipped when SB3 cannot be imported."""

import csv
import json
import os
import subprocess
import warnings

import numpy as np
import pytest

import sinav
from peers import import_peer
from test_model_parity import sinav_cli

ENVS = 4
HUMANS = 3
MAX_HUMANS = 5  # padding rows in every observation: the masked LSTM acts
SEED = 0
TINY = ["scenario.humans=3", "observation.max_humans=5", "observation.history=1",
        "policy.lstm_hidden=8", "policy.policy_layers=[16, 16]", "policy.value_layers=[16]",
        "ppo.n_steps=128", "ppo.batch_size=32", "ppo.n_epochs=2"]
STEPS = 4 * 128  # four PPO updates


@pytest.fixture(scope="module")
def sb3():
    import_peer("stable_baselines3")
    import sinav.sb3
    return sinav.sb3


@pytest.fixture(scope="module")
def run(sb3):
    """A short PPO run on a fixed seed: the model, its env, and what SB3 stored of each rollout
    (the rollout buffers) and each ended episode's info."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback

    torch.set_num_threads(1)
    env = sb3.VecEnv("circle_crossing", num_envs=ENVS, seed=SEED, overrides=TINY)
    model = PPO(env=env, seed=SEED, **sb3.ppo_kwargs(env.config, ENVS))
    rollouts, episodes = [], []

    class Keep(BaseCallback):
        def _on_step(self):
            episodes.extend(i for i in self.locals["infos"] if "episode" in i)
            return True

        def _on_rollout_end(self):
            b = self.model.rollout_buffer
            rollouts.append({k: np.copy(v) for k, v in (
                ("obs", b.observations["obs"]), ("mask", b.observations["mask"]),
                ("actions", b.actions), ("rewards", b.rewards),
                ("starts", b.episode_starts))})

    model.learn(total_timesteps=STEPS, callback=Keep())
    stored = {k: np.concatenate([r[k] for r in rollouts]) for k in rollouts[0]}
    return {"model": model, "env": env, "stored": stored, "episodes": episodes}


def test_sb3_check_env(sb3):
    from stable_baselines3.common.env_checker import check_env
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(sinav.make("circle_crossing"), warn=True)
    print("SB3 check_env:", [str(w.message) for w in caught])
    assert not [w for w in caught if "spec" in str(w.message)]


def test_vec_env_is_sinav_vec_env_step_by_step(run):
    """SB3's stored observations, rewards and episode starts equal a replay of its clipped
    actions on a fresh sinav.VecEnv of the same seed; its episode infos equal sinav's episodes."""
    stored, config = run["stored"], run["env"].config
    actions = np.clip(stored["actions"], -1, 1).astype(np.float32)
    vec = sinav.VecEnv(config, num_envs=ENVS, seed=SEED)
    obs, _ = vec.reset()
    starts = np.ones(ENVS, dtype=bool)
    returns, lengths, replayed = np.zeros(ENVS), np.zeros(ENVS, int), []
    for t in range(len(actions)):
        np.testing.assert_array_equal(obs["obs"], stored["obs"][t])
        np.testing.assert_array_equal(obs["mask"], stored["mask"][t])
        np.testing.assert_array_equal(starts, stored["starts"][t].astype(bool))
        obs, rewards, terminated, truncated, info = vec.step(actions[t])
        np.testing.assert_array_equal(rewards, stored["rewards"][t])
        returns += rewards
        lengths += 1
        starts = terminated | truncated
        for i in sorted(info.get("final_info", {})):
            replayed.append((returns[i], lengths[i], info["final_info"][i]))
            returns[i], lengths[i] = 0.0, 0
    seen = run["episodes"]
    assert len(seen) == len(replayed) > 0
    for info, (ret, length, final) in zip(seen, replayed):
        assert info["episode"]["l"] == length == final["summary"]["steps"]
        assert info["episode"]["r"] == pytest.approx(ret, abs=1e-5)
        assert info["episode"]["r"] == pytest.approx(final["summary"]["return"], abs=1e-4)
        assert info["is_success"] == (final["end"] == "success") == (info["end"] == "success")
        assert info["TimeLimit.truncated"] is False
        assert info["terminal_observation"]["obs"].shape == (MAX_HUMANS, config.row_size)
    # SB3's own episode buffers are filled from these infos.
    model = run["model"]
    assert [(e["r"], e["l"]) for e in model.ep_info_buffer] == [
        (i["episode"]["r"], i["episode"]["l"]) for i in seen][-len(model.ep_info_buffer):]
    assert list(model.ep_success_buffer) == [i["is_success"] for i in seen][-100:]


def test_extractor_masks_padding_rows(run, sb3):
    """The features of an observation with padding are the LSTM's over its real rows alone;
    garbage in padding rows changes nothing; the fused and the masked path agree."""
    import torch
    ext = run["model"].policy.features_extractor
    assert isinstance(ext, sb3.SharedLstmExtractor)
    stored = run["stored"]
    x = torch.from_numpy(stored["obs"].reshape(-1, MAX_HUMANS, stored["obs"].shape[-1]))
    m = torch.from_numpy(stored["mask"].reshape(-1, MAX_HUMANS))
    with torch.no_grad():
        f = ext({"obs": x, "mask": m})
        real = int(m[0].sum())
        assert bool((m.sum(1) == real).all()) and 0 < real < MAX_HUMANS
        h = ext.lstm(x[:, MAX_HUMANS - real:])[1][0][0]
        unpadded = torch.cat([h, x[:, -1, :sb3.ROBOT_FEATURES]], 1)
        assert float((f - unpadded).abs().max()) < 1e-6
        garbage = x.clone()
        garbage[:, :MAX_HUMANS - real] = torch.randn(x.shape[0], MAX_HUMANS - real, x.shape[2])
        assert torch.equal(ext({"obs": garbage, "mask": m}), f)
        full = torch.ones_like(m)
        fused = ext({"obs": x, "mask": full})
        masked = torch.cat([ext.lstm_masked(x, full > 0.5), x[:, -1, :sb3.ROBOT_FEATURES]], 1)
        assert float((fused - masked).abs().max()) < 1e-6


def probe_observations(stored, row_size, n=64):
    """The run's observations and random ones with every number of padding rows (none too)."""
    rng = np.random.default_rng(1)
    obs = [stored["obs"].reshape(-1, MAX_HUMANS, row_size)]
    mask = [stored["mask"].reshape(-1, MAX_HUMANS)]
    random_obs = rng.normal(size=(n, MAX_HUMANS, row_size)).astype(np.float32)
    random_mask = np.ones((n, MAX_HUMANS), np.float32)
    for b in range(n):
        random_mask[b, :b % MAX_HUMANS] = 0.0
    return np.concatenate(obs + [random_obs]), np.concatenate(mask + [random_mask])


@pytest.fixture(scope="module")
def exported(run, sb3, tmp_path_factory):
    if not sinav.features().get("policy_runner"):
        pytest.skip("this build of the sinav module has no libtorch: no model.pt export")
    path = str(tmp_path_factory.mktemp("sb3") / "model.pt")
    sb3.export(run["model"], path)
    return path


def test_exported_model_acts_as_sb3(run, exported):
    model, config = run["model"], run["env"].config
    obs, mask = probe_observations(run["stored"], config.row_size)
    want, _ = model.predict({"obs": obs, "mask": mask}, deterministic=True)
    assert np.abs(want).max() > 1e-3  # the actions say something
    for inference in ("fused", "torchscript"):
        runner = sinav._sinav.PolicyRunner(exported, inference=inference)
        assert runner.inference == inference
        got = np.concatenate([runner.act(obs[i:i + 1], mask[i:i + 1]) for i in range(len(obs))])
        worst = float(np.abs(got - want).max())
        print(f"sb3 export: {inference} runner vs SB3 predict, {len(obs)} observations: "
              f"max |action difference| {worst:.2e}")
        assert worst <= 1e-5
    info = runner.info
    assert (info["history"], info["max_humans"], info["row_size"]) == (1, MAX_HUMANS,
                                                                       config.row_size)
    assert (info["lstm_hidden"], info["reward_model"]) == (8, config.reward_model)


def test_exported_model_in_sinav_eval_and_render(run, exported, tmp_path):
    cli = sinav_cli("eval")
    if cli is None:
        pytest.skip("no `sinav eval` binary found")
    model, config = run["model"], run["env"].config
    episodes, seed = 6, 7
    r = subprocess.run([cli, "eval", "--policy", exported, "--scenario", "circle_crossing",
                        "--humans", str(HUMANS), "--set", f"observation.max_humans={MAX_HUMANS}",
                        "--episodes", str(episodes), "--seed", str(seed), "--json",
                        "--out", str(tmp_path / "eval")],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    (cli_summary,) = json.loads(r.stdout)

    def sb3_policy(obs, mask):
        action, _ = model.predict({"obs": obs[None], "mask": mask[None]}, deterministic=True)
        return action[0].astype(np.float32)

    result = sinav.evaluate(config, sb3_policy, episodes=episodes, seed=seed)
    ours = result["summary"]
    print(f"sb3 export: sinav eval {cli_summary['success']} successes, "
          f"{cli_summary['collisions']} collisions, {cli_summary['timeouts']} timeouts; SB3's "
          f"predict {ours['success']} / {ours['collisions']} / {ours['timeouts']}")
    for key in ("episodes", "success", "collisions", "timeouts", "proxemic_violations"):
        assert cli_summary[key] == ours[key], key
    # Episode by episode (the CSV of `sinav eval --out`): where the robot went decides how close
    # it came to the humans and what they paid.
    with open(tmp_path / "eval" / "episodes_circle_crossing.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(result["episodes"]) == episodes
    for row, e in zip(rows, result["episodes"]):
        assert (row["end"], int(row["steps"]), int(row["seed"])) == (e["end"], e["steps"],
                                                                     e["seed"])
        for key in ("closest_approach", "human_return", "robot_time"):
            assert float(row[key]) == pytest.approx(e[key], abs=2e-3), key
    figure = tmp_path / "passing.png"
    r = subprocess.run([cli, "render", "--policy", exported, "--scenario", "passing_prox",
                        "--seed", "0", "--out", str(figure)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_export_refuses_what_model_pt_cannot_hold(run, sb3, tmp_path):
    from stable_baselines3 import PPO
    env = run["env"]
    path = str(tmp_path / "model.pt")
    plain = PPO("MultiInputPolicy", env, n_steps=32, batch_size=32, device="cpu")
    with pytest.raises(ValueError, match="CombinedExtractor.*SharedLstmExtractor"):
        sb3.export(plain, path)
    other = sinav.load_config("circle_crossing", overrides=TINY + ["observation.history=2"])
    with pytest.raises(ValueError, match="the model observes"):
        sb3.export(run["model"], path, config=other)
    from stable_baselines3.common.vec_env import VecNormalize
    normalised = PPO(env=VecNormalize(env), **sb3.ppo_kwargs(env.config, ENVS))
    with pytest.raises(ValueError, match=r"normalises observations \(VecNormalize\)"):
        sb3.export(normalised, path)
    assert not os.path.exists(path)
    if sinav.features().get("policy_runner"):  # rewards alone normalised: model.pt holds it all
        rewards_only = PPO(env=VecNormalize(env, norm_obs=False),
                           **sb3.ppo_kwargs(env.config, ENVS))
        sb3.export(rewards_only, str(tmp_path / "rewards_only.pt"))
        sinav._sinav.PolicyRunner(str(tmp_path / "rewards_only.pt"))
    if not sinav.features().get("policy_runner"):
        return
    net = sb3.network_of(run["model"].policy)
    shape = {k: net[k] for k in ("lstm_hidden", "policy_layers", "value_layers", "activation")}
    bad = dict(net["tensors"], **{"pi0.weight": np.zeros((16, 3), np.float32)})
    with pytest.raises(ValueError, match=r"'pi0.weight' has shape \(16, 3\), the network's is "
                                         r"\(16, 14\)"):
        sinav._sinav.export_policy(env.config, bad, path, **shape)
    missing = {k: v for k, v in net["tensors"].items() if k != "log_std"}
    with pytest.raises(ValueError, match=r"'log_std' \(2,\) is missing"):
        sinav._sinav.export_policy(env.config, missing, path, **shape)
    nan = dict(net["tensors"], log_std=np.array([np.nan, 0.0], np.float32))
    with pytest.raises(ValueError, match="'log_std' holds a non-finite value"):
        sinav._sinav.export_policy(env.config, nan, path, **shape)
    assert not os.path.exists(path)


def test_export_leaves_torch_random_state_alone(run, exported, sb3, tmp_path):
    import torch
    torch.manual_seed(3)
    before = torch.rand(4)
    torch.manual_seed(3)
    sb3.export(run["model"], str(tmp_path / "again.pt"))
    assert torch.equal(torch.rand(4), before)
    # The same policy gives the same file.
    assert (tmp_path / "again.pt").read_bytes() == open(exported, "rb").read()


def test_example_trains_exports_and_evaluates(sb3, tmp_path):
    """examples/python/train_sb3.py as docs/python.md runs it, on a tiny budget."""
    if not sinav.features().get("policy_runner"):
        pytest.skip("this build of the sinav module has no libtorch: no model.pt export")
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    out = tmp_path / "sb3"
    overrides = [a for o in TINY for a in ("--set", o)]
    r = subprocess.run(["/usr/bin/python3", os.path.join(repo, "examples", "python",
                                                         "train_sb3.py"),
                        "--steps", "256", "--envs", "4", "--episodes", "2", "--out", str(out),
                        *overrides], capture_output=True, text=True, timeout=600,
                       env=dict(os.environ))
    assert r.returncode == 0, r.stderr[-3000:]
    assert (out / "sb3_ppo.zip").stat().st_size > 0
    runner = sinav._sinav.PolicyRunner(str(out / "model.pt"))
    assert runner.info["lstm_hidden"] == 8
    assert "circle_crossing_he: " in r.stdout and " in 2 episodes" in r.stdout
