"""seakeep/TrimTab-v0: Gymnasium's checker, determinism, spaces, and the vector env against
single envs step for step (autoreset included)."""

import math
import warnings

import gymnasium as gym
import numpy as np
import pytest

import seakeep.envs  # noqa: F401  (registers the env)
from seakeep.envs import TrimTabEnv, TrimTabVectorEnv


def test_gymnasium_env_checker_passes_without_warnings():
    from gymnasium.utils.env_checker import check_env

    env = gym.make("seakeep/TrimTab-v0")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    assert gym.make("seakeep.envs:seakeep/TrimTab-v0").spec.max_episode_steps == 2400


def _rollout(env, seed, n=300):
    obs, info = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    out = [obs]
    rewards = []
    for _ in range(n):
        obs, r, term, trunc, info = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        assert obs in env.observation_space and obs.dtype == np.float32
        out.append(obs)
        rewards.append(r)
        assert not term
    return np.array(out), np.array(rewards), info


def test_same_seed_same_rollout_and_observations_in_the_space():
    env = TrimTabEnv()
    a, ra, info_a = _rollout(env, 11)
    b, rb, info_b = _rollout(env, 11)
    c, rc, _ = _rollout(env, 12)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(ra, rb)
    assert np.abs(a - c).max() > 1e-3
    assert info_a["hs"] == info_b["hs"] and 1.5 <= info_a["hs"] <= 3.0 and 165 <= info_a["heading"] <= 195
    for k in ("accel_term", "rate_term", "a_w", "msi"):
        assert k in info_a
    assert ra[-1] == pytest.approx(info_a["accel_term"] + info_a["rate_term"])


def test_options_fix_the_sea_and_render_draws_the_side_view():
    env = TrimTabEnv(render_mode="rgb_array")
    _, info = env.reset(seed=1, options={"hs": 2.0, "tp": 11.0, "heading": 180.0})
    assert (info["hs"], info["tp"], info["heading"]) == (2.0, 11.0, 180.0)
    first = env.render()
    for _ in range(40):
        env.step(np.zeros(2, np.float32))
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert np.abs(frame.astype(int) - first.astype(int)).max() > 0  # the scene moved


def test_vector_env_is_the_single_envs_step_for_step_with_autoreset():
    """make_vec(vector_entry_point) with 3 copies and 60-step episodes against three single envs
    seeded seed + i under a 60-step TimeLimit: observations, rewards, flags equal (1e-12) over
    150 steps — two truncations and the NEXT_STEP autoresets after them."""
    n, seed, horizon = 3, 40, 60
    venv = gym.make_vec(
        "seakeep/TrimTab-v0", num_envs=n, vectorization_mode="vector_entry_point", max_episode_steps=horizon
    )
    assert isinstance(venv.unwrapped if hasattr(venv, "unwrapped") else venv, TrimTabVectorEnv)
    singles = [gym.wrappers.TimeLimit(TrimTabEnv(), max_episode_steps=horizon) for _ in range(n)]
    vobs, _ = venv.reset(seed=seed)
    sobs = [s.reset(seed=seed + i)[0] for i, s in enumerate(singles)]
    np.testing.assert_allclose(vobs, np.array(sobs), rtol=0, atol=1e-6)
    rng = np.random.default_rng(0)
    pending = [False] * n
    resets = 0
    for k in range(150):
        act = rng.uniform(-1, 1, (n, 2)).astype(np.float32)
        vobs, vrew, vterm, vtrunc, _ = venv.step(act)
        for i, s in enumerate(singles):
            if pending[i]:  # NEXT_STEP: this step resets the copy
                o, _ = s.reset()
                r, term, trunc = 0.0, False, False
                pending[i] = False
                resets += 1
            else:
                o, r, term, trunc, _ = s.step(act[i])
                pending[i] = term or trunc
            np.testing.assert_allclose(vobs[i], o, rtol=0, atol=1e-5, err_msg=f"obs {i} step {k}")
            assert vrew[i] == pytest.approx(r, rel=1e-9, abs=1e-12)
            assert (bool(vterm[i]), bool(vtrunc[i])) == (term, trunc)
    assert resets == 2 * n


def test_vector_env_one_diverging_copy_ends_alone_and_reset_infos_carry_the_new_sea():
    """A copy whose state is made non-finite terminates alone (the others step on, their state
    and time advance); at its autoreset step the infos hold its new sea and msi 0, as the
    reset's info would."""
    venv = TrimTabVectorEnv(3, max_episode_steps=1000)
    venv.reset(seed=7)
    for _ in range(5):
        venv.step(np.zeros((3, 2), np.float32))
    t_before = venv.core.sim.time.copy()
    venv.core.sim.z[1, :] = np.inf
    obs, _, term, trunc, _ = venv.step(np.zeros((3, 2), np.float32))
    assert term.tolist() == [False, True, False] and not trunc.any()
    assert obs in venv.observation_space  # the diverged copy's last observation is bounded and finite
    assert np.all(venv.core.sim.time[[0, 2]] > t_before[[0, 2]])
    obs, rew, term, trunc, info = venv.step(np.zeros((3, 2), np.float32))  # copy 1 resets now
    assert rew[1] == 0.0 and not term[1] and np.all(np.isfinite(obs))
    assert info["_hs"][1] and info["hs"][1] == venv.core.seas[1]["hs"] and info["msi"][1] == 0.0
    assert not info["_accel_term"][1] and info["_accel_term"][0]


def test_rerun_logging_wrapper_records_each_episode(tmp_path):
    """RerunLogging: one .rrd (and .mcap) per episode with every step — the starting state and
    the 80 steps — and the reward terms the env returned, read back from the MCAP exactly."""
    import os

    from seakeep.envs.wrappers import RerunLogging
    from seakeep.sim import read_log

    os.environ.setdefault("CI", "true")
    env = RerunLogging(TrimTabEnv(), tmp_path, mcap=True)
    rewards = []
    for ep in range(2):
        env.reset(seed=ep)
        got = []
        for _ in range(80):
            _, r, _, _, info = env.step(np.array([0.3, -0.2], np.float32))
            got.append((r, info["accel_term"], info["rate_term"]))
        rewards.append(np.array(got))
    env.close()
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "episode_0000.mcap",
        "episode_0000.rrd",
        "episode_0001.mcap",
        "episode_0001.rrd",
    ]
    bias = math.radians(7.5)
    for ep in range(2):
        log = read_log(tmp_path / f"episode_{ep:04d}.mcap")
        assert log.sizes["time"] == 81
        np.testing.assert_array_equal(log["reward"].values[1:], rewards[ep])
        assert np.all(np.isnan(log["reward"].values[0]))
        # the command on the row of the state it was applied from; none after the last state
        np.testing.assert_allclose(
            log["command"].values[:-1], np.tile(bias + bias * np.array([0.3, -0.2]), (80, 1)), rtol=1e-6
        )
        assert np.all(log["command"].values[-1] == 0.0)


def test_wave_preview_observes_the_elevation_ahead():
    """preview=(20, 30): two more observations, the realization's elevation at x = 20 and 30 m
    at the step's time (what a bow wave sensor would give)."""
    env = TrimTabEnv(preview=(20.0, 30.0))
    obs, _ = env.reset(seed=5)
    assert obs.shape == (10,) and env.observation_space.shape == (10,)
    for _ in range(30):
        obs, *_ = env.step(np.zeros(2, np.float32))
    core = env.core
    want = core.realizations[0].elevation(core.sim.time[0], np.array([20.0, 30.0]), 0.0)
    np.testing.assert_allclose(obs[8:], want, rtol=1e-6, atol=1e-6)
    assert np.abs(obs[8:]).max() > 0.01


def test_lateral_variant_observes_roll_and_the_tabs_heel_the_craft_statically():
    """lateral=True: five DOFs with the 8 s course keeping; the checker passes, roll and roll
    rate are observed, and in near-calm water (Hs 1 cm) the port tab down, starboard up settles
    the craft at the static heel (C + C∞)⁻¹ F_tabs within 3 % (port up: positive roll)."""
    from gymnasium.utils.env_checker import check_env

    env = gym.make("seakeep/TrimTab-v0", lateral=True)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    core = env.unwrapped.core
    obs, _ = env.reset(seed=0, options={"hs": 0.01, "tp": 11.0, "heading": 180.0})
    assert obs.shape == (10,)
    for _ in range(1600):
        obs, _, term, _, _ = env.step(np.array([1.0, -1.0], np.float32))
        assert not term
    v = core.vessel
    tabs = v.actuators[0]
    f = tabs.force(
        np.array([tabs.max_deflection, 0.0]),
        forward_speed=v.forward_speed,
        dofs=v.dofs,
        rho=float(v.hydro["rho"]),
    )
    static = np.linalg.solve(v.stiffness + v.radiation.stiffness_inf, f)
    roll = static[v.dofs.index("Roll")]
    assert roll > 0
    assert obs[8] == pytest.approx(roll, rel=0.03)
