"""Stable-Baselines3 on sinav (docs/python.md, "Training with Stable-Baselines3").

    import sinav.sb3
    from stable_baselines3 import PPO

    env = sinav.sb3.VecEnv("circle_crossing", num_envs=16, seed=0)
    model = PPO(env=env, seed=0, **sinav.sb3.ppo_kwargs(env.config, env.num_envs))
    model.learn(200_000)
    sinav.sb3.export(model, "runs/sb3/model.pt")  # sinav eval --policy runs/sb3/model.pt

- VecEnv: sinav.VecEnv as an SB3 VecEnv, with the episode infos SB3 reads.
- SharedLstmExtractor: the paper's features (SPEC §7) as a BaseFeaturesExtractor.
- ppo_kwargs: PPO's arguments for the paper's setup, read from a sinav config.
- export: a trained policy as model.pt, which `sinav eval`, `sinav render`, sinav.evaluate and
  PolicyRunner load like a model of `sinav train`.

Not imported by `import sinav`; needs Stable-Baselines3 >= 2.3 (with its torch and Gymnasium).
"""

from __future__ import annotations

import time

try:
    import torch
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
    from stable_baselines3.common.vec_env import VecEnvWrapper, VecNormalize
    from stable_baselines3.common.vec_env.base_vec_env import VecEnv as _Sb3VecEnv
except ImportError as e:  # pragma: no cover - depends on the machine
    raise ImportError(f"sinav.sb3 needs Stable-Baselines3 >= 2.3 and its torch and Gymnasium "
                      f"({e}); docs/python.md says how to put them on the path") from e

import numpy as np

from . import _sinav
from . import vector as _vector

__all__ = ["ROBOT_FEATURES", "SharedLstmExtractor", "VecEnv", "export", "network_of",
           "ppo_kwargs"]

# o_0, the robot's part at the front of every row (docs/observation.md): the features take it from
# the last (closest) row.
ROBOT_FEATURES = 6


class VecEnv(_Sb3VecEnv):
    """sinav.VecEnv (same arguments) as a Stable-Baselines3 VecEnv.

    Observations are dicts {"obs": (num_envs, max_humans, row_size), "mask": (num_envs,
    max_humans)} of copies (SB3 keeps the previous observation while sinav's views are
    overwritten). When env i ends, infos[i] holds what SB3's Monitor and DummyVecEnv put there:
    "episode" {"r": return, "l": length, "t": seconds since the env was made},
    "is_success", "terminal_observation" and "TimeLimit.truncated" (False: sinav's timeouts
    are terminal, docs/env.md); and sinav's own "end" and "summary" (the episode's ledger).

    Seeding: PPO(seed=s) seeds the env with s, so the next reset draws sinav's streams of seed s
    (env i: vec_env_seed(s, i), the scenes of VecEnv(seed=s)); without it, the `seed` given here.
    `config` is the sinav.Config and `vec` the sinav.VecEnv underneath.
    """

    def __init__(self, name_or_config, num_envs=16, seed=0, threads=1, *, overrides=(),
                 **kwargs):
        self.vec = _vector.VecEnv(name_or_config, num_envs, seed, threads, overrides=overrides,
                                  **kwargs)
        self.config = self.vec.config
        super().__init__(self.vec.num_envs, self.vec.single_observation_space,
                         self.vec.single_action_space)
        self._actions = None
        self._returns = np.zeros(self.num_envs, dtype=np.float64)
        self._lengths = np.zeros(self.num_envs, dtype=np.int64)
        self._t_start = time.time()

    def _observations(self):
        return {"obs": self.vec.observations.copy(), "mask": self.vec.masks.copy()}

    def reset(self):
        if any(self._options):
            raise ValueError("sinav.sb3.VecEnv takes no reset options")
        seed = self._seeds[0]  # SB3's seed(s) sets s + i for env i; sinav derives env i's itself
        self.vec.reset(seed=seed)
        self._reset_seeds()
        self._reset_options()
        self._returns[:] = 0.0
        self._lengths[:] = 0
        self.reset_infos = [{} for _ in range(self.num_envs)]
        return self._observations()

    def step_async(self, actions):
        self._actions = np.ascontiguousarray(actions, dtype=np.float32)

    def step_wait(self):
        _, rewards, terminated, truncated, info = self.vec.step(self._actions)
        rewards = rewards.copy()
        dones = terminated | truncated
        self._returns += rewards
        self._lengths += 1
        infos = [{} for _ in range(self.num_envs)]
        for i, final in info.get("final_info", {}).items():
            infos[i] = {
                "episode": {"r": round(float(self._returns[i]), 6), "l": int(self._lengths[i]),
                            "t": round(time.time() - self._t_start, 6)},
                "is_success": bool(final["is_success"]),
                "terminal_observation": {"obs": info["final_observation"]["obs"][i].copy(),
                                         "mask": info["final_observation"]["mask"][i].copy()},
                "TimeLimit.truncated": bool(truncated[i] and not terminated[i]),
                "end": final["end"],
                "summary": final["summary"],
            }
            self._returns[i], self._lengths[i] = 0.0, 0
        return self._observations(), rewards, dones, infos

    def close(self):
        self.vec.close()

    def get_attr(self, attr_name, indices=None):
        n = len(list(self._get_indices(indices)))
        if attr_name == "render_mode":  # sinav.VecEnv does not render (sinav.make does)
            return [None] * n
        return [getattr(self.vec, attr_name)] * n

    def set_attr(self, attr_name, value, indices=None):
        raise AttributeError(f"sinav.sb3.VecEnv has no settable attribute {attr_name!r}")

    def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
        """sinav.VecEnv's per-env methods: env_method("world", indices=[0]) is [vec.world(0)]."""
        return [getattr(self.vec, method_name)(i, *method_args, **method_kwargs)
                for i in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class, indices=None):
        # The episode infos are Monitor's, so SB3's evaluate_policy reads them as it reads
        # Monitor's; no other wrapper is there.
        return [wrapper_class is Monitor] * len(list(self._get_indices(indices)))


class SharedLstmExtractor(BaseFeaturesExtractor):
    """The paper's features, shared by actor and critic (SPEC §7), as `sinav train` computes
    them (src/rl/policy.cc): one LSTM layer over the rows of "obs" in order (farthest first,
    closest last) where a padding row (mask 0) leaves the state unchanged, its last hidden state
    joined with o_0 of the last row: lstm_hidden + 6 features.

    torch.nn.LSTM runs the batch when every row is real; otherwise the same gates step by step."""

    def __init__(self, observation_space, lstm_hidden=64):
        super().__init__(observation_space, features_dim=lstm_hidden + ROBOT_FEATURES)
        self.hidden = lstm_hidden
        self.lstm = torch.nn.LSTM(observation_space["obs"].shape[-1], lstm_hidden,
                                  batch_first=True)

    def lstm_masked(self, x, keep):
        """(B, hidden): torch's LSTM equations (gates i, f, g, o), a row with keep False
        skipped."""
        w_hh = self.lstm.weight_hh_l0
        xw = torch.nn.functional.linear(x, self.lstm.weight_ih_l0,
                                        self.lstm.bias_ih_l0 + self.lstm.bias_hh_l0)
        h = x.new_zeros(x.shape[0], self.hidden)
        c = x.new_zeros(x.shape[0], self.hidden)
        for t in range(x.shape[1]):
            gi, gf, gg, go = (xw[:, t] + h @ w_hh.t()).chunk(4, 1)
            c_new = torch.sigmoid(gf) * c + torch.sigmoid(gi) * torch.tanh(gg)
            h_new = torch.sigmoid(go) * torch.tanh(c_new)
            k = keep[:, t].unsqueeze(1)
            c = torch.where(k, c_new, c)
            h = torch.where(k, h_new, h)
        return h

    def forward(self, observations):
        x, keep = observations["obs"], observations["mask"] > 0.5
        h = self.lstm(x)[1][0][0] if bool(keep.all()) else self.lstm_masked(x, keep)
        return torch.cat([h, x[:, -1, :ROBOT_FEATURES]], 1)


def _sections(config) -> dict:
    import yaml  # Debian's python3-yaml (scripts/install-deps.sh)
    return yaml.safe_load(config.to_yaml())


_ACTIVATIONS = {"relu": torch.nn.ReLU, "tanh": torch.nn.Tanh}


def ppo_kwargs(config, num_envs) -> dict:
    """Keyword arguments of stable_baselines3.PPO for the paper's setup as `sinav train` has it
    in `config` (a sinav.Config): Table I from its ppo section (ppo.n_steps is the rollout over
    all envs, so SB3's n_steps = ppo.n_steps / num_envs), the network from its policy section
    (SharedLstmExtractor shared by actor and critic, net_arch pi/vf, activation, log_std_init;
    SB3's orthogonal initialisation), MultiInputPolicy, CPU. Pass env, seed and the rest
    yourself."""
    cfg = _sections(config)
    pol, ppo = cfg["policy"], cfg["ppo"]
    if int(ppo["n_steps"]) % num_envs:
        raise ValueError(f"ppo.n_steps {ppo['n_steps']} is not a multiple of num_envs {num_envs}")
    return dict(
        policy="MultiInputPolicy",
        learning_rate=float(ppo["learning_rate"]), n_steps=int(ppo["n_steps"]) // num_envs,
        batch_size=int(ppo["batch_size"]), n_epochs=int(ppo["n_epochs"]),
        gamma=float(ppo["gamma"]), gae_lambda=float(ppo["gae_lambda"]),
        clip_range=float(ppo["clip_range"]), clip_range_vf=None,
        normalize_advantage=bool(ppo["normalize_advantage"]),
        ent_coef=float(ppo["ent_coef"]), vf_coef=float(ppo["vf_coef"]),
        max_grad_norm=float(ppo["max_grad_norm"]),
        policy_kwargs=dict(
            features_extractor_class=SharedLstmExtractor,
            features_extractor_kwargs=dict(lstm_hidden=int(pol["lstm_hidden"])),
            share_features_extractor=True,
            net_arch=dict(pi=[int(n) for n in pol["policy_layers"]],
                          vf=[int(n) for n in pol["value_layers"]]),
            activation_fn=_ACTIVATIONS[pol["activation"]],
            log_std_init=float(pol["log_std_init"]), ortho_init=True),
        device="cpu")


def _linear_layers(sequential, what):
    """The Linear layers of an MLP of SB3's MlpExtractor and its one activation class."""
    layers = list(sequential)
    linears, activations = layers[0::2], {type(m) for m in layers[1::2]}
    if not all(isinstance(m, torch.nn.Linear) for m in linears) or len(activations) > 1:
        raise ValueError(f"the {what} network is not Linear layers with one activation: "
                         f"{sequential}")
    return linears, activations


def network_of(policy) -> dict:
    """The network of an SB3 ActorCriticPolicy as sinav's exporter takes it: {"tensors": {name:
    float32 array} (the names of include/sinav/rl/policy_export.h), "lstm_hidden",
    "policy_layers", "value_layers", "activation"}. ValueError for a policy sinav's network
    cannot represent (another extractor, separate extractors for actor and critic, gSDE)."""
    ext = policy.features_extractor
    if not isinstance(ext, SharedLstmExtractor):
        raise ValueError(f"the policy's features extractor is {type(ext).__name__}; sinav's "
                         "model.pt holds sinav.sb3.SharedLstmExtractor's features only "
                         "(policy_kwargs of sinav.sb3.ppo_kwargs)")
    if not policy.share_features_extractor:
        raise ValueError("the policy has separate extractors for actor and critic; sinav's "
                         "network shares one (share_features_extractor=True)")
    if policy.use_sde or policy.squash_output:
        raise ValueError("the policy uses gSDE or squashed outputs; sinav's network has a "
                         "Gaussian with a state-independent log std")
    pi, pi_act = _linear_layers(policy.mlp_extractor.policy_net, "policy")
    vf, vf_act = _linear_layers(policy.mlp_extractor.value_net, "value")
    activation = pi_act | vf_act
    names = {cls: name for name, cls in _ACTIVATIONS.items()}
    if len(activation) > 1 or not activation <= set(names):
        raise ValueError(f"the MLPs' activation is {sorted(a.__name__ for a in activation)}; "
                         "sinav's network has one of ReLU, Tanh")
    tensors = {
        "lstm.weight_ih_l0": ext.lstm.weight_ih_l0, "lstm.weight_hh_l0": ext.lstm.weight_hh_l0,
        "lstm.bias_ih_l0": ext.lstm.bias_ih_l0, "lstm.bias_hh_l0": ext.lstm.bias_hh_l0,
        "pi_out.weight": policy.action_net.weight, "pi_out.bias": policy.action_net.bias,
        "v_out.weight": policy.value_net.weight, "v_out.bias": policy.value_net.bias,
        "log_std": policy.log_std,
    }
    for prefix, layers in (("pi", pi), ("v", vf)):
        for i, layer in enumerate(layers):
            tensors[f"{prefix}{i}.weight"], tensors[f"{prefix}{i}.bias"] = layer.weight, layer.bias
    return {
        "tensors": {k: v.detach().cpu().float().numpy() for k, v in tensors.items()},
        "lstm_hidden": ext.hidden,
        "policy_layers": [layer.out_features for layer in pi],
        "value_layers": [layer.out_features for layer in vf],
        "activation": names[activation.pop()] if activation else "relu",
    }


def export(model, path, config=None):
    """Writes the policy of a trained SB3 PPO `model` as sinav's model.pt at `path`.

    config: the sinav.Config of the env it was trained on (its observation layout, kinematics and
    reward model go into the file); by default the config of the model's sinav.sb3.VecEnv. The
    file is what `sinav train` writes (the same script, attributes, content hash and seal):
    `sinav eval --policy PATH`, `sinav render`, sinav.evaluate(..., PolicyRunner(PATH)) and
    torch.jit.load take it, and its deterministic actions are SB3's predict(...,
    deterministic=True). ValueError when the policy or the env cannot be written so (see
    network_of; observations normalised by VecNormalize, whose statistics model.pt cannot
    hold)."""
    env = model.get_env()
    wrapper = env
    while isinstance(wrapper, VecEnvWrapper):
        if isinstance(wrapper, VecNormalize) and wrapper.norm_obs:
            raise ValueError("the model's env normalises observations (VecNormalize), whose "
                             "statistics model.pt cannot hold; train without norm_obs "
                             "(sinav's observation.normalize is in the env)")
        wrapper = wrapper.venv
    if config is None:
        config = getattr(env.unwrapped if env is not None else None, "config", None)
        if not isinstance(config, _sinav.Config):
            raise ValueError("the model's env is not a sinav.sb3.VecEnv: pass config=, the "
                             "sinav.Config it was trained on")
    want = {"obs": (config.max_humans, config.row_size), "mask": (config.max_humans,)}
    got = {k: tuple(s.shape) for k, s in model.observation_space.spaces.items()}
    if got != want:
        raise ValueError(f"the model observes {got}, the config's env {want}")
    if not hasattr(_sinav, "export_policy"):
        raise NotImplementedError("this build of the sinav module has no libtorch "
                                  "(sinav.features()['policy_runner'] is False)")
    net = network_of(model.policy)
    # The C++ exporter builds the network with libtorch, whose initialisers draw from the
    # generator Python's torch shares: put it back, so exporting does not change what follows.
    rng = torch.random.get_rng_state()
    try:
        _sinav.export_policy(config, net["tensors"], str(path), lstm_hidden=net["lstm_hidden"],
                             policy_layers=net["policy_layers"],
                             value_layers=net["value_layers"], activation=net["activation"])
    finally:
        torch.random.set_rng_state(rng)
