"""A trained model.pt run with torch.jit.load on the Python env gives the same actions and the same
episode metrics as the C++ side (PolicyRunner, the evaluator and `sinav eval`) with the same seed.

Where the model comes from, first that exists:
  1. $SINAV_TEST_MODEL (a model.pt written by `sinav train`);
  2. a tiny run of `sinav train` (a sinav binary in $SINAV_CLI or build*/ with a working `train`);
  3. a stand-in written here: a small LSTM policy scripted with torch.jit in the sinav-policy-1
     format (the attributes PolicyRunner reads), so the test still compares Python with C++.
Skipped only when torch cannot be imported (the reason is printed; run pytest with -rs).
"""

import glob
import json
import os
import subprocess

import numpy as np
import pytest

import sinav

try:
    import torch
except Exception as e:  # ImportError, or a broken install
    torch = None
    TORCH_ERROR = f"{type(e).__name__}: {e}"

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = "circle_crossing_he"
HUMANS = 3
EPISODES = 4
SEED = 12345

pytestmark = pytest.mark.skipif(
    torch is None, reason=f"torch cannot be imported ({globals().get('TORCH_ERROR')})")
if torch is None:
    print(f"test_model_parity: skipped, torch cannot be imported ({TORCH_ERROR})")


MARKERS = {"train": "--resume", "eval": "--policy"}  # an option only that subcommand has


def sinav_cli(subcommand):
    """A sinav binary that has `subcommand` (its --help shows the subcommand's options), or None."""
    # The binary of the build this module comes from first (build/python/sinav -> build/sinav):
    # another build directory may be configured without libtorch.
    own_build = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(sinav.__file__))))
    candidates = [os.environ.get("SINAV_CLI", ""), os.path.join(own_build, "sinav")] + sorted(
        glob.glob(os.path.join(REPO, "build*", "sinav")))
    for c in candidates:
        if not c or not os.access(c, os.X_OK):
            continue
        r = subprocess.run([c, subcommand, "--help"], capture_output=True, text=True)
        if r.returncode == 0 and MARKERS[subcommand] in r.stdout:
            return c
    return None


def train_tiny_model(cli, out_dir):
    cfg = os.path.join(out_dir, "tiny.yaml")
    with open(cfg, "w") as f:
        f.write(f"scenario: {{name: circle_crossing, humans: {HUMANS}}}\n"
                "observation: {history: 1}\n"
                "policy: {lstm_hidden: 8, policy_layers: [16], value_layers: [16]}\n"
                "ppo: {n_steps: 64, batch_size: 32, n_epochs: 1}\n"
                "train: {total_steps: 128, num_envs: 2, threads: 1, seed: 0, "
                "checkpoint_every: 128}\n")
    run = os.path.join(out_dir, "run")
    r = subprocess.run([cli, "train", cfg, "--out", run], capture_output=True, text=True,
                       timeout=600)
    model = os.path.join(run, "model.pt")
    if r.returncode != 0 or not os.path.exists(model):
        print(f"`sinav train` did not produce a model (exit {r.returncode}): {r.stderr[-2000:]}")
        return None
    return model


def scripted_stand_in(path, history, max_humans):
    """A small LSTM policy in the sinav-policy-1 format (forward(obs[B,H,row], mask[B,H]) -> mean)."""
    row = 6 + 2 + 5 * (history + 1)

    class TinyPolicy(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.format = "sinav-policy-1"
            self.history = history
            self.max_humans = max_humans
            self.row_size = row
            self.ego_frame = False
            self.lstm_hidden = 8
            self.kinematics = "unicycle"
            self.reward_model = "socially_integrated"
            self.sinav_version = "python-test-stand-in"
            self.lstm = torch.nn.LSTM(row - 6, 8, batch_first=True)
            self.head = torch.nn.Linear(8 + 6, 2)

        def forward(self, obs: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
            x = obs[:, :, 6:] * mask.unsqueeze(-1)
            _, (h, _) = self.lstm(x)
            return 2.0 * torch.tanh(self.head(torch.cat([h[-1], obs[:, -1, :6]], dim=1)))

    torch.manual_seed(0)
    module = torch.jit.script(TinyPolicy())
    module.save(path)
    return path


@pytest.fixture(scope="module")
def model_path(tmp_path_factory):
    if os.environ.get("SINAV_TEST_MODEL"):
        print(f"model parity: using $SINAV_TEST_MODEL={os.environ['SINAV_TEST_MODEL']}")
        return os.environ["SINAV_TEST_MODEL"], "SINAV_TEST_MODEL"
    out = str(tmp_path_factory.mktemp("model"))
    cli = sinav_cli("train")
    if cli is not None:
        model = train_tiny_model(cli, out)
        if model is not None:
            print(f"model parity: trained a tiny model with {cli} train")
            return model, "sinav train"
    print("model parity: no `sinav train` available; using a scripted stand-in model")
    return scripted_stand_in(os.path.join(out, "model.pt"), 1, HUMANS), "stand-in"


def torch_policy(module):
    def act(obs, mask):
        with torch.no_grad():
            a = module(torch.from_numpy(obs)[None], torch.from_numpy(mask)[None])
        return a.clamp(-1.0, 1.0)[0].numpy().astype(np.float32)
    return act


def python_episodes(env, act):
    """Episodes e = 0.. of seed stream SEED (the scenes of mix_seed(SEED, e), as `sinav eval`)."""
    episodes = []
    for e in range(EPISODES):
        obs, _ = env.reset(seed=SEED) if e == 0 else env.reset()
        assert env.scene_seed == sinav.mix_seed(SEED, e)
        trace = []
        while True:
            a = act(obs["obs"], obs["mask"])
            trace.append((obs["obs"].copy(), obs["mask"].copy(), a))
            obs, _, terminated, truncated, info = env.step(a)
            if terminated or truncated:
                break
        episodes.append((trace, info["summary"]))
    return episodes


def test_model_parity(model_path):
    path, source = model_path
    torch.set_num_threads(1)
    module = torch.jit.load(path)
    module.eval()
    history = int(module.history)
    frame = sinav.model_frame(module)
    # The env `sinav eval` builds for a model: the scenario, the model's history, all humans.
    env = sinav.make(SCENARIO, humans=HUMANS, history=history, frame=frame)
    act = torch_policy(module)
    episodes = python_episodes(env, act)

    # 1. Actions: the C++ TorchScript runner on the same observations, bit for bit; the fused
    #    runner (the default) to float rounding.
    if sinav.features().get("policy_runner"):
        runner = sinav._sinav.PolicyRunner(path, inference="torchscript")
        fused = sinav._sinav.PolicyRunner(path)
        assert runner.info["history"] == history
        assert runner.inference == "torchscript"
        if source == "sinav train":
            assert fused.inference == "fused"
        for trace, _ in episodes:
            obs = np.stack([t[0] for t in trace])
            mask = np.stack([t[1] for t in trace])
            py_actions = np.stack([t[2] for t in trace])
            cpp_actions = np.concatenate([runner.act(obs[i:i + 1], mask[i:i + 1])
                                          for i in range(len(obs))])
            np.testing.assert_array_equal(cpp_actions, py_actions)
            fused_actions = np.concatenate([fused.act(obs[i:i + 1], mask[i:i + 1])
                                            for i in range(len(obs))])
            np.testing.assert_allclose(fused_actions, py_actions, rtol=0, atol=1e-4)
    else:
        print("model parity: this module has no PolicyRunner (built without libtorch); "
              "actions compared through the evaluator only")

    # 2. Episode metrics: the C++ evaluator driving the same torch model.
    config = env.config
    result = sinav.evaluate(config, act, episodes=EPISODES, seed=SEED)
    for e, ((trace, summary), m) in enumerate(zip(episodes, result["episodes"])):
        assert m["seed"] == sinav.mix_seed(SEED, e)
        assert m["end"] == summary["end"]
        assert m["steps"] == summary["steps"] == len(trace)
        assert m["proxemic_violations"] == summary["proxemic_violations"]
        assert m["human_return"] == summary["human_return"]
        assert m["robot_time"] == summary["robot_time"]

    # 3. `sinav eval` with the model file (C++ inference end to end), when the CLI has it.
    cli = sinav_cli("eval")
    if cli is None:
        print("model parity: no `sinav eval` binary found; skipped the CLI comparison")
        return
    r = subprocess.run([cli, "eval", "--policy", path, "--inference", "torchscript",
                        "--scenario", SCENARIO, "--humans", str(HUMANS),
                        "--episodes", str(EPISODES), "--seed", str(SEED), "--json"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    (cli_summary,) = json.loads(r.stdout)
    ours = result["summary"]
    print(f"model parity ({source}): sinav eval {cli_summary['success']} successes, "
          f"{cli_summary['collisions']} collisions, {cli_summary['timeouts']} timeouts")
    for key in ("episodes", "success", "collisions", "timeouts", "proxemic_violations",
                "human_human_collisions", "human_human_violations"):
        assert cli_summary[key] == ours[key], key
    for key in ("distance_ratio_robot", "distance_ratio_human", "time_ratio_robot",
                "time_ratio_human", "human_return"):
        assert cli_summary[key]["count"] == ours[key]["count"], key
        assert cli_summary[key]["mean"] == pytest.approx(ours[key]["mean"], rel=1e-12, abs=1e-12)
        assert cli_summary[key]["std"] == pytest.approx(ours[key]["std"], rel=1e-9, abs=1e-12)


def test_model_of_another_layout_is_refused(model_path):
    """The evaluator checks a model against the config it is given (history, row size, frame,
    kinematics) before any step, in C++, for Python as for the CLI."""
    if not sinav.features().get("policy_runner"):
        pytest.skip("this module has no PolicyRunner (built without libtorch)")
    path, _ = model_path
    runner = sinav._sinav.PolicyRunner(path)
    history = runner.info["history"]
    other = sinav.load_config(SCENARIO, humans=HUMANS, history=history + 1)
    with pytest.raises(RuntimeError, match=rf"history k: expected {history}, got {history + 1}"):
        sinav.evaluate(other, runner, episodes=1)
    holonomic = sinav.load_config(SCENARIO, humans=HUMANS, history=history,
                                  overrides=["sim.kinematics=holonomic"])
    with pytest.raises(RuntimeError, match="kinematics: expected unicycle, got holonomic"):
        sinav.evaluate(holonomic, runner, episodes=1)


@pytest.mark.parametrize("mode", [0, 1, 2])
def test_model_with_wrong_output_shape_is_refused_at_load(tmp_path, mode):
    """A TorchScript file with sinav's attributes whose forward returns an empty tensor, (1, 7)
    or (2, 2) for one observation: refused when loaded, naming the shape (it used to crash)."""
    if not sinav.features().get("policy_runner"):
        pytest.skip("this module has no PolicyRunner (built without libtorch)")
    good = torch.jit.load(scripted_stand_in(str(tmp_path / "good.pt"), 1, HUMANS))

    class WrongShape(torch.nn.Module):
        def __init__(self):
            super().__init__()
            for name in ("format", "history", "max_humans", "row_size", "ego_frame",
                         "lstm_hidden", "kinematics", "reward_model", "sinav_version"):
                setattr(self, name, getattr(good, name))
            self.mode = mode

        def forward(self, obs: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
            if self.mode == 0:
                return torch.empty(0)
            if self.mode == 1:
                return torch.zeros(obs.shape[0], 7)
            return torch.zeros(obs.shape[0] + 1, 2)

    bad_path = str(tmp_path / "bad.pt")
    torch.jit.script(WrongShape()).save(bad_path)
    with pytest.raises(RuntimeError, match="forward returned shape"):
        sinav._sinav.PolicyRunner(bad_path)


def test_damaged_model_is_refused(model_path, tmp_path):
    """Flipped bytes inside a tensor of model.pt: libtorch loads the file (the zip entries are
    stored, their CRCs unchecked), sinav's content hash refuses it."""
    if not sinav.features().get("policy_runner"):
        pytest.skip("this module has no PolicyRunner (built without libtorch)")
    path, source = model_path
    if source != "sinav train":
        pytest.skip("the content hash is written by sinav's exporter")
    import zipfile
    data = bytearray(open(path, "rb").read())
    with zipfile.ZipFile(path) as z:
        entry = max((i for i in z.infolist() if "/data/" in i.filename), key=lambda i: i.file_size)
    # The local header: 30 bytes, then the name and the extra field, then the stored data.
    start = entry.header_offset
    name_len = int.from_bytes(data[start + 26:start + 28], "little")
    extra_len = int.from_bytes(data[start + 28:start + 30], "little")
    begin = start + 30 + name_len + extra_len + entry.file_size // 2
    for i in range(begin, begin + min(64, entry.file_size // 2)):
        data[i] ^= 0x5A
    damaged = tmp_path / "damaged.pt"
    damaged.write_bytes(bytes(data))
    torch.jit.load(str(damaged))  # libtorch alone does not notice
    with pytest.raises(RuntimeError, match="is damaged"):
        sinav._sinav.PolicyRunner(str(damaged))
    sinav._sinav.PolicyRunner(path)  # the intact file loads


def test_damaged_code_is_refused_before_libtorch_parses_it(model_path, tmp_path):
    """One flipped bit in the compressed TorchScript code of model.pt used to load (the content
    hash covered tensors and attributes, not code) or crash libtorch's parser; the seal over the
    whole file refuses every such file by name, and torch.jit.load still reads intact ones."""
    if not sinav.features().get("policy_runner"):
        pytest.skip("this module has no PolicyRunner (built without libtorch)")
    path, source = model_path
    if source != "sinav train":
        pytest.skip("the seal is written by sinav's exporter")
    import zipfile
    data = open(path, "rb").read()
    with zipfile.ZipFile(path) as z:
        assert z.comment.startswith(b"sinav-seal-1")
        code = z.getinfo("archive/code/__torch__.py")
    start = code.header_offset
    name_len = int.from_bytes(data[start + 26:start + 28], "little")
    extra_len = int.from_bytes(data[start + 28:start + 30], "little")
    body = start + 30 + name_len + extra_len
    for k in range(0, code.compress_size, max(1, code.compress_size // 16)):
        damaged = bytearray(data)
        damaged[body + k] ^= 0x04
        p = tmp_path / f"code_{k}.pt"
        p.write_bytes(bytes(damaged))
        with pytest.raises(RuntimeError, match="is damaged"):
            sinav._sinav.PolicyRunner(str(p))
    torch.jit.load(path)


def stand_in_with(tmp_path, name, **attributes):
    """The scripted stand-in with some attributes replaced, saved as NAME.pt."""
    good = torch.jit.load(scripted_stand_in(str(tmp_path / "good.pt"), 1, HUMANS))

    class Variant(torch.nn.Module):
        def __init__(self):
            super().__init__()
            for key in ("format", "history", "max_humans", "row_size", "ego_frame",
                        "lstm_hidden", "kinematics", "reward_model", "sinav_version"):
                setattr(self, key, attributes.get(key, getattr(good, key)))
            self.raise_on_batch = attributes.get("raise_on_batch", -1)

        def forward(self, obs: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
            if obs.shape[0] == self.raise_on_batch:
                raise RuntimeError("stand-in refuses this batch")
            return torch.zeros(obs.shape[0], 2)

    path = str(tmp_path / f"{name}.pt")
    torch.jit.script(Variant()).save(path)
    return path


def test_out_of_range_attribute_is_refused(tmp_path):
    """history 2**32 + 15 used to load as history 15 (an int cast)."""
    if not sinav.features().get("policy_runner"):
        pytest.skip("this module has no PolicyRunner (built without libtorch)")
    with pytest.raises(RuntimeError, match="history = 4294967311 is out of range"):
        sinav._sinav.PolicyRunner(stand_in_with(tmp_path, "huge", history=2**32 + 15))


def test_forward_errors_and_nan_observations_name_the_problem(tmp_path):
    """An exception inside a model's forward is one line naming the file (it was a 20-line
    TorchScript traceback), and NaN observations are refused (they gave NaN actions)."""
    if not sinav.features().get("policy_runner"):
        pytest.skip("this module has no PolicyRunner (built without libtorch)")
    path = stand_in_with(tmp_path, "picky", raise_on_batch=3)
    runner = sinav._sinav.PolicyRunner(path)
    row = runner.info["row_size"]
    with pytest.raises(RuntimeError, match="picky.pt failed in forward"):
        runner.act(np.zeros((3, HUMANS, row), np.float32), np.ones((3, HUMANS), np.float32))
    obs = np.zeros((1, HUMANS, row), np.float32)
    obs[0, 2, 5] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        runner.act(obs, np.ones((1, HUMANS), np.float32))
