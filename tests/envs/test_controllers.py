"""Reference controllers: the linear model is the simulator's step; the controllers run in the
env and in simulate, keep to the tabs' limits, and do better than passive tabs."""

import math

import numpy as np
import pytest

from seakeep.envs import TrimTabEnv
from seakeep.envs.controllers import LQR, MPC, Passive, PitchRatePID, linear_model
from seakeep.sim.batch import BatchSimulator


@pytest.fixture(scope="module")
def env():
    return TrimTabEnv()


def test_linear_model_is_the_simulators_step(env):
    """In calm water with commands inside the rate limit, the model's state and passenger
    acceleration equal the batched simulator's to round-off (the tab force held over the step,
    the servo lag, the memory states)."""
    v = env.core.vessel
    md = linear_model(v, 0.05)
    sim = BatchSimulator(v, 0.05, 1, n_components=0)
    sim.reset([0])
    s = np.zeros(md.a.shape[0])
    for k in range(400):
        u = np.radians(np.full(2, 7.5 + 2 * math.sin(0.065 * k))) * min(1.0, k / 300)
        a_sim = sim.acceleration[0, 0] - 10.0 * sim.acceleration[0, 1]
        assert md.c_acc @ s == pytest.approx(a_sim, abs=1e-12)
        s = md.a @ s + md.b @ u
        sim.step(u[None])
    np.testing.assert_allclose(s, np.concatenate([sim.z[0], sim.act[0]]), rtol=0, atol=1e-12)


def _msi(env, ctl, seeds):
    out = []
    for seed in seeds:
        obs, _ = env.reset(seed=seed, options={"hs": 2.5, "tp": 11.0, "heading": 180.0})
        ctl.reset()
        for _ in range(1600):
            a = ctl(obs)
            assert a in env.action_space
            obs, _, term, _, info = env.step(a)
            assert not term
        out.append(info["msi"])
    return np.array(out)


def test_feedback_controllers_do_better_than_passive_tabs(env):
    """Hs 2.5 m, Tp 11 s, head seas, 80 s, three seeds: the pitch-rate PID and the LQR lower the
    passenger's MSI below the passive tabs' in every episode (by 5 % at least on the mean)."""
    v = env.core.vessel
    seeds = (1, 2, 3)
    passive = _msi(env, Passive(v), seeds)
    for ctl in (PitchRatePID(v, kp=40.0), LQR(v, rho=1.0)):
        got = _msi(env, ctl, seeds)
        assert np.all(got < passive), (ctl.name, got, passive)
        assert got.mean() < 0.95 * passive.mean(), (ctl.name, got.mean(), passive.mean())


def test_mpc_keeps_the_limits_and_solves_within_the_control_step(env):
    """The MPC's plan respects 0 … 15° and 20°/s, so the tabs follow it; each QP (horizon 50,
    DAQP) solves well within the 0.05 s control step."""
    v = env.core.vessel
    ctl = MPC(v, horizon=50)
    obs, _ = env.reset(seed=4)
    tabs = v.actuators[0]
    prev = obs[6:8].astype(float)
    for _ in range(300):
        obs, _, term, _, _ = env.step(ctl(obs))
        d = obs[6:8].astype(float)
        assert np.all(d >= -1e-7) and np.all(d <= tabs.max_deflection + 1e-6)
        assert np.all(np.abs(d - prev) <= tabs.rate_limit * 0.05 + 1e-6)
        prev = d
    assert np.median(ctl.solve_times) < 0.05
    assert len(ctl.solve_times) == 300


def test_controllers_drive_simulate_too(env):
    """for_simulate(): the LQR in seakeep.sim.simulate at the control step holds the tabs within
    their range and moves them (not passive)."""
    from seakeep.sim import Sea, simulate

    v = env.core.vessel
    run = simulate(
        v,
        Sea.jonswap(hs=2.0, tp=11.0),
        duration=30.0,
        dt=0.05,
        seed=2,
        controller=LQR(v, rho=1.0).for_simulate(),
    )
    act = run["actuator"].values
    assert act.min() >= 0.0 and act.max() <= v.actuators[0].max_deflection + 1e-9
    assert act[200:].std() > math.radians(0.5)


def test_lqr_lowers_the_passengers_msi_by_more_than_ten_percent_over_twenty_episodes():
    """The issue's criterion: default vessel, Fn 0.57, head seas (Hs 1.5–3 m, Tp 10–12 s,
    heading 165–195° drawn per seed), 20 seeded 120 s episodes: the LQR's mean MSI at the
    passenger point is at least 10 % below passive tabs' (measured: −16.5 %, paired −18.0 ± 6.1 %),
    and lower in every episode."""
    from seakeep.envs.evaluate import evaluate

    res = evaluate(("passive", "lqr"), episodes=20, seed=0)
    p, q = res["passive"]["msi"], res["lqr"]["msi"]
    assert q.mean() <= 0.9 * p.mean(), (q.mean(), p.mean())
    assert np.all(q < p)


def test_the_cem_examples_batched_returns_are_the_single_envs(env):
    """examples/cem_policy.py scores a population in one vector env: each candidate's return
    there equals its return in a single env on the same seed; a zero policy is passive tabs."""
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "examples" / "cem_policy.py"
    spec = importlib.util.spec_from_file_location("cem_policy", path)
    cem = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cem)
    thetas = np.random.default_rng(1).normal(0, 0.5, (2, 18))
    batched = cem.batched_returns(thetas, np.array([1000]), 40)
    for theta, want in zip(thetas, batched):
        pol = cem.LinearPolicy(theta)
        obs, _ = env.reset(seed=1000)
        total = 0.0
        for _ in range(40):
            obs, r, *_ = env.step(pol(obs))
            total += r
        assert total == pytest.approx(want, rel=1e-6)
    obs, _ = env.reset(seed=3)
    np.testing.assert_array_equal(cem.LinearPolicy(np.zeros(18))(obs), Passive(env.core.vessel)(obs))


def test_the_design_plant_predicts_the_simulators_outputs_from_the_wave_force(env):
    """The LQR/MPC plant is built from `seakeep.sim.linearize`: with its resonator states set to
    the realization's wave force at each step, its measurements (the observation's motions,
    velocities, passenger acceleration and deflections) are the simulator's, to round-off, in
    irregular waves and under tab commands — the first-order hold of the force included."""
    from seakeep.envs.design import TRIMTAB_MEASURED, design_plant
    from seakeep.sim import Sea, Simulator, discretise, realize

    v = env.core.vessel
    plant = design_plant(v, 0.05, (10.0, 0.0), tab_input="command", tp=11.0, zeta=0.3)
    wave = realize(v, Sea.jonswap(hs=2.0, tp=11.0), seed=5, n_components=40)
    sim = Simulator(v, wave, dt=0.05)
    n, ns = 2, plant.model.a.shape[0]
    f = sim.wave_force(np.arange(400) * 0.05)
    s = np.zeros(plant.a.shape[0])
    s[: ns - 2] = -discretise(v, 0.05).gamma1 @ f[0]  # at rest: w_0 = −Γ₁ F_0
    arms = np.array([1.0, -10.0])
    assert TRIMTAB_MEASURED == (
        "heave",
        "pitch",
        "heave_velocity",
        "pitch_velocity",
        "accel_passenger",
        "tab_port_deflection",
        "tab_starboard_deflection",
    )
    for k in range(400):
        s[ns : ns + 2 * n : 2] = f[k]  # d_k = F_k
        st = sim.state
        want = np.concatenate(
            [st["position"], st["velocity"], [st["acceleration"] @ arms], np.concatenate(st["actuators"])]
        )
        err = np.abs(plant.meas @ s - want)
        assert np.all(err <= 1e-10 * (1 + np.abs(want))), (k, err)
        u = np.radians(np.full(2, 7.5 + 2 * math.sin(0.05 * k))) * min(1.0, k / 200)
        s = plant.a @ s + plant.b @ u
        sim.step(u)


def test_the_linear_mpc_without_active_limits_is_the_lqr_and_keeps_its_limits_when_they_bind():
    """LinearMPC on any model (here a double integrator): with the Riccati cost-to-go at the
    horizon's end and no constraint active, its first move is exactly the infinite-horizon LQR's
    −K s₀ (for every horizon: the principle of optimality); with tight bounds the plan keeps
    them, and its QP matrices are public."""
    from scipy import linalg as sla

    from seakeep.envs.mpc import LinearMPC

    dt = 0.1
    a = np.array([[1.0, dt], [0.0, 1.0]])
    b = np.array([[0.5 * dt**2], [dt]])
    c = np.array([[1.0, 0.0]])
    p = sla.solve_discrete_are(a, b, c.T @ c + 1e-12 * np.eye(2), 0.01 * np.eye(1))
    k_lqr = np.linalg.solve(0.01 + b.T @ p @ b, b.T @ p @ a)
    s0 = np.array([0.3, -0.1])
    for h in (1, 5, 20):
        mpc = LinearMPC(
            a,
            b,
            costs=[(c, 1.0)],
            horizon=h,
            rate_weight=0.01,
            constrained=c,
            lower=[-10.0],
            upper=[10.0],
            input_bound=[100.0],
        )
        assert mpc.qp.hessian.shape == (h, h) and mpc.qp.gradient.shape == (h, 2)
        np.testing.assert_allclose(mpc.plan(s0)[0], -k_lqr @ s0, rtol=1e-6)
    tight = LinearMPC(
        a,
        b,
        costs=[(c, 1.0)],
        horizon=20,
        rate_weight=0.01,
        constrained=c,
        lower=[0.05],
        upper=[10.0],
        input_bound=[0.5],
    )
    v = tight.plan(s0)
    assert np.all(np.abs(v) <= 0.5 + 1e-9)
    pos = (
        np.einsum("i,kij->kj", c[0], tight.qp.phi) @ s0
        + np.einsum("i,kij->kj", c[0], tight.qp.gamma) @ v.ravel()
    )
    assert np.all(pos >= 0.05 - 1e-7) and pos.min() < 0.06  # the bound binds and holds
