"""The vector env: numpy views (zero copy), equality with single envs, threads, errors."""

import gc
import threading
import time

import numpy as np
import pytest

import sinav


def actions_for(steps, n, seed=0):
    return np.random.default_rng(seed).uniform(-1, 1, size=(steps, n, 2)).astype(np.float32)


def test_shapes_and_dtypes():
    vec = sinav.VecEnv("circle_crossing", num_envs=4, seed=0, threads=2, history=15)
    obs, info = vec.reset()
    assert obs["obs"].shape == (4, 7, 88) and obs["obs"].dtype == np.float32
    assert obs["mask"].shape == (4, 7) and obs["mask"].dtype == np.float32
    obs, rewards, terminated, truncated, info = vec.step(np.zeros((4, 2), np.float32))
    assert rewards.shape == (4,) and rewards.dtype == np.float32
    assert terminated.shape == (4,) and terminated.dtype == np.bool_
    assert truncated.shape == (4,) and truncated.dtype == np.bool_
    assert vec.single_observation_space["obs"].shape == (7, 88)
    assert vec.observation_space["obs"].shape == (4, 7, 88)
    assert vec.action_space.shape == (4, 2)


def test_zero_copy_views():
    vec = sinav.VecEnv("circle_crossing", num_envs=8, seed=1, threads=2, history=0)
    obs, _ = vec.reset()
    addr = vec._core._buffer_addresses()
    arrays = {"obs": vec.observations, "mask": vec.masks, "rewards": vec.rewards,
              "terminated": vec.terminated, "truncated": vec.truncated,
              "final_obs": vec.final_observations, "final_mask": vec.final_masks}
    for name, arr in arrays.items():
        assert arr.__array_interface__["data"][0] == addr[name], name
        assert not arr.flags.owndata
    ids = {k: id(v) for k, v in arrays.items()}
    for a in actions_for(100, 8):
        obs, rewards, terminated, truncated, _ = vec.step(a)
        assert obs["obs"] is vec.observations and rewards is vec.rewards
        assert terminated is vec.terminated and truncated is vec.truncated
    assert {k: id(v) for k, v in arrays.items()} == ids
    assert vec._core._buffer_addresses() == addr
    assert vec.observations.ctypes.data == addr["obs"]


def test_views_keep_the_vec_env_alive():
    vec = sinav.VecEnv("circle_crossing", num_envs=2, seed=0, history=0)
    vec.reset()
    obs, rewards = vec.observations, vec.rewards
    expected = obs.copy()
    del vec
    gc.collect()
    np.testing.assert_array_equal(obs, expected)  # the C++ buffers are still there
    assert rewards.shape == (2,)


def run_single_envs(config, n, seed, actions):
    """What VecEnv(seed) must produce, from n single envs seeded vec_env_seed(seed, i) (auto-reset
    by hand)."""
    envs = [sinav.make(config) for _ in range(n)]
    obs = [e.reset(seed=sinav.vec_env_seed(seed, i))[0] for i, e in enumerate(envs)]
    out = []
    for a in actions:
        step = []
        for i, e in enumerate(envs):
            o, r, term, trunc, info = e.step(a[i])
            final = o
            if term or trunc:
                o, _ = e.reset()
            step.append((o, r, term, final, info))
        out.append(step)
    return obs, out


@pytest.mark.parametrize("threads", [1, 2])
def test_rows_equal_single_envs_with_their_env_seeds(threads):
    n, seed, steps = 4, 100, 250
    config = sinav.load_config("circle_crossing", history=2)
    actions = actions_for(steps, n, seed=3)
    first, expected = run_single_envs(config, n, seed, actions)
    vec = sinav.VecEnv(config, num_envs=n, seed=seed, threads=threads)
    obs, _ = vec.reset()
    for i in range(n):
        np.testing.assert_array_equal(obs["obs"][i], first[i]["obs"])
    resets = 0
    for t in range(steps):
        obs, rewards, terminated, truncated, info = vec.step(actions[t])
        for i in range(n):
            o, r, term, final, single_info = expected[t][i]
            np.testing.assert_array_equal(obs["obs"][i], o["obs"])
            np.testing.assert_array_equal(obs["mask"][i], o["mask"])
            assert rewards[i] == np.float32(r)
            assert terminated[i] == term and not truncated[i]
            if term:
                resets += 1
                assert info["_final_observation"][i]
                np.testing.assert_array_equal(info["final_observation"]["obs"][i], final["obs"])
                np.testing.assert_array_equal(info["final_observation"]["mask"][i], final["mask"])
                assert info["final_info"][i]["summary"] == single_info["summary"]
                assert info["final_info"][i]["end"] == single_info["end"]
            elif info:
                assert not info["_final_observation"][i]
    assert resets > 0  # the auto-reset path was exercised


def test_thread_count_does_not_change_results():
    actions = actions_for(120, 6, seed=5)
    runs = []
    for threads in (1, 2, 3):
        vec = sinav.VecEnv("circle_crossing_he", num_envs=6, seed=9, threads=threads, history=1)
        vec.reset()
        trace = []
        for a in actions:
            obs, rewards, terminated, _, _ = vec.step(a)
            trace.append((obs["obs"].copy(), rewards.copy(), terminated.copy()))
        runs.append(trace)
    for other in runs[1:]:
        for (o1, r1, d1), (o2, r2, d2) in zip(runs[0], other):
            np.testing.assert_array_equal(o1, o2)
            np.testing.assert_array_equal(r1, r2)
            np.testing.assert_array_equal(d1, d2)


def test_two_python_threads_step_two_vec_envs_at_once():
    """Each thread steps its own VecEnv; the GIL is released inside step, so both run in C++ at
    once. Results equal a sequential run; the wall times are printed (the machine is shared, so
    the speed-up is reported, not asserted)."""
    steps, n = 300, 8
    actions = [actions_for(steps, n, seed=s) for s in (1, 2)]

    def run(seed, acts, out):
        vec = sinav.VecEnv("circle_crossing", num_envs=n, seed=seed, threads=1, history=0)
        vec.reset()
        total = np.zeros(n, np.float64)
        for a in acts:
            _, rewards, _, _, _ = vec.step(a)
            total += rewards
        out.append((seed, total, vec.observations.copy()))

    sequential = []
    t0 = time.perf_counter()
    for s in (1, 2):
        run(s, actions[s - 1], sequential)
    t_seq = time.perf_counter() - t0

    parallel = []
    threads = [threading.Thread(target=run, args=(s, actions[s - 1], parallel)) for s in (1, 2)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    t_par = time.perf_counter() - t0
    print(f"two VecEnvs, {steps} steps each: sequential {t_seq:.3f} s, two threads {t_par:.3f} s")
    parallel.sort(key=lambda x: x[0])
    for (s1, r1, o1), (s2, r2, o2) in zip(sequential, parallel):
        assert s1 == s2
        np.testing.assert_array_equal(r1, r2)
        np.testing.assert_array_equal(o1, o2)


def test_two_python_threads_share_one_vec_env_safely():
    vec = sinav.VecEnv("circle_crossing", num_envs=4, seed=0, history=0)
    vec.reset()
    errors = []

    def hammer():
        try:
            for _ in range(200):
                vec.step(np.zeros((4, 2), np.float32))
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=hammer) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert all(vec.info(i)["summary"]["steps"] >= 0 for i in range(4))


def test_action_errors():
    vec = sinav.VecEnv("circle_crossing", num_envs=3, seed=0, history=0)
    with pytest.raises(RuntimeError, match="before reset"):
        vec.step(np.zeros((3, 2), np.float32))
    vec.reset()
    with pytest.raises(ValueError, match=r"actions has shape \(2, 2\), expected \(3, 2\)"):
        vec.step(np.zeros((2, 2), np.float32))
    with pytest.raises(ValueError, match=r"actions has shape \(6,\), expected \(3, 2\)"):
        vec.step(np.zeros(6, np.float32))
    bad = np.zeros((3, 2), np.float32)
    bad[1, 0] = np.nan
    before = vec.observations.copy()
    with pytest.raises(ValueError, match="env 1 component 0 is not finite"):
        vec.step(bad)
    np.testing.assert_array_equal(vec.observations, before)  # no env moved
    vec.step(np.zeros((3, 2), np.float64))  # float64 is converted
    # A huge finite float64 is clipped like any finite value (not turned into inf by the cast).
    huge = np.zeros((3, 2))
    huge[0, 0] = 1e300
    vec.step(huge)
    ones = np.zeros((3, 2))
    ones[0, 0] = 1.0
    twin = sinav.VecEnv("circle_crossing", num_envs=3, seed=0, history=0)
    twin.reset()
    twin.step(np.zeros((3, 2)))
    twin.step(ones)
    np.testing.assert_array_equal(vec.observations, twin.observations)
    with pytest.raises(ValueError, match="not finite"):
        vec.step(np.full((3, 2), np.inf))


def test_bad_config():
    with pytest.raises(ValueError, match=r"unknown scenario 'nowhere' \(valid: "):
        sinav.VecEnv("nowhere", num_envs=2)
    with pytest.raises(ValueError, match="num_envs"):
        sinav.VecEnv("circle_crossing", num_envs=0)
    with pytest.raises(ValueError, match=r"num_envs = -1 is out of range \(allowed: 1 to 4096\)"):
        sinav.VecEnv("circle_crossing", num_envs=-1)
    with pytest.raises(TypeError, match="num_envs must be an integer, got 2.5"):
        sinav.VecEnv("circle_crossing", num_envs=2.5)
    with pytest.raises(TypeError, match="threads must be an integer"):
        sinav.VecEnv("circle_crossing", num_envs=2, threads="2")
    assert sinav.VecEnv("circle_crossing", num_envs=np.int64(2)).num_envs == 2


def test_reset_with_new_seed_rebuilds():
    vec = sinav.VecEnv("circle_crossing", num_envs=2, seed=0, history=0)
    a = vec.reset()[0]["obs"].copy()
    b = vec.reset(seed=1)[0]["obs"].copy()
    c = vec.reset(seed=0)[0]["obs"].copy()
    assert not np.array_equal(a, b)
    np.testing.assert_array_equal(a, c)


def test_bad_seeds_indices_and_overrides_say_what_is_wrong():
    """VecEnv(seed=-1), reset(seed=2**64) and world(2**40) raised pybind's "incompatible
    constructor arguments"; overrides="sim.dt=0.1" (a bare string) was read letter by letter."""
    with pytest.raises(ValueError, match=r"seed must be an integer in \[0, 2\*\*64\), got -1"):
        sinav.VecEnv("circle_crossing", num_envs=2, seed=-1)
    vec = sinav.VecEnv("circle_crossing", num_envs=2, seed=0)
    with pytest.raises(ValueError, match="got 18446744073709551616"):
        vec.reset(seed=2**64)
    with pytest.raises(IndexError, match="out of range"):
        vec.world(2**40)
    env = sinav.make("circle_crossing", overrides="sim.dt=0.1")
    assert env.unwrapped.config.dt == pytest.approx(0.1)
