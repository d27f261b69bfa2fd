"""The open-loop recursion in blocks and the fused step: each against the step-by-step recursion.

Oracles: the exact first-order-hold recursion z_{k+1} = Φ z_k + Γ₀ F_k + Γ₁ F_{k+1} run step by
step (``openloop.stepwise``, the algorithm the runs used before), the wave force summed directly
(``forcing.force_at``: one exponential per component and sample), and the two time-domain paths
against each other (open loop in blocks, the step API with rotating phasors).
"""

import importlib
import math

import numpy as np
import pytest

from seakeep.errors import ComputationError
from seakeep.sim import Sea, Simulator, default_vessel, realize, simulate
from seakeep.sim.cummins import CumminsStep, discretise
from seakeep.sim.forcing import WaveForcing, force_at, force_series, wave_forcing

openloop = importlib.import_module("seakeep.sim.openloop")
batch = importlib.import_module("seakeep.sim.batch")

U = 0.57 * math.sqrt(9.81 * 40.0)
LATERAL = ("Sway", "Heave", "Roll", "Pitch", "Yaw")


@pytest.fixture(scope="module")
def vessels():
    return {
        "2.5d-linear": default_vessel(forward_speed=U),
        "stf": default_vessel(forward_speed=U, theory="stf"),
        "lateral": default_vessel(forward_speed=U, dofs=LATERAL, course_keeping=8.0),
    }


def _wave_force(vessel, dt, nt, seed=1):
    rz = realize(vessel, Sea.jonswap(hs=2.0, tp=10.0), seed=seed, n_components=200)
    return force_series(WaveForcing.stack([wave_forcing(vessel, rz)]), np.arange(nt) * dt).force


def _close(got, ref, tol, what):
    scale = np.abs(ref).max(axis=(0, 1))
    err = (np.abs(got - ref).max(axis=(0, 1)) / scale).max()
    assert err <= tol, f"{what}: {err:.3g} of the scale"


@pytest.mark.parametrize("theory", ["2.5d-linear", "stf"])
@pytest.mark.parametrize("dt, duration", [(0.05, 600.0), (0.01, 120.0)])
def test_blocks_are_the_step_by_step_recursion(vessels, theory, dt, duration):
    """The default heave–pitch models (20 and 136 states) in a JONSWAP head sea: the block
    recursion's position, velocity and acceleration equal the step-by-step recursion's to 1e-12
    of each one's scale, and the model took the block path."""
    v = vessels[theory]
    kernel = CumminsStep.from_discretised(discretise(v, dt))
    force = _wave_force(v, dt, int(round(duration / dt)) + 1)
    blocks = openloop.BlockRecursion.of(kernel, size=32)
    assert blocks.deviation <= openloop.PROBE_TOLERANCE
    run = openloop.run_forced(kernel, force)
    ref = openloop.stepwise(kernel, force)
    n = kernel.n
    _close(run.position, ref[..., :n], 1e-12, "position")
    _close(run.velocity, ref[..., n : 2 * n], 1e-12, "velocity")
    _close(run.acceleration, ref[..., 2 * n :] + force @ kernel.acc_force, 1e-12, "acceleration")


def test_a_non_normal_model_runs_step_by_step(vessels):
    """The five-DOF model with course keeping: ‖Φ^j‖ grows to ~1e4 before it decays, the blocks
    miss the probe's tolerance, and the run is the step-by-step recursion itself."""
    v = vessels["lateral"]
    kernel = CumminsStep.from_discretised(discretise(v, 0.05))
    growth = max(np.abs(np.linalg.matrix_power(kernel.phi_t.T, j)).sum(axis=1).max() for j in (4, 8, 16))
    assert growth > 1e3
    assert openloop.BlockRecursion.of(kernel, size=32).deviation > openloop.PROBE_TOLERANCE
    force = np.random.default_rng(2).standard_normal((1, 2001, kernel.n)) * 1e4
    run = openloop.run_forced(kernel, force)
    np.testing.assert_array_equal(run.position, openloop.stepwise(kernel, force)[..., : kernel.n])


def test_block_sinusoids_are_the_direct_sum(vessels):
    """force_series in blocks against one exponential per component and sample: two runs with
    their own frequencies, and two sharing them; the elevation against the realization's own."""
    v = vessels["2.5d-linear"]
    sea = Sea.jonswap(hs=2.0, tp=10.0)
    rzs = [realize(v, sea, seed=s, n_components=150) for s in (1, 2)]
    t = np.arange(7001) * 0.05
    forcings = [wave_forcing(v, rz) for rz in rzs]
    amps = np.stack([rz.complex_amplitudes() for rz in rzs])
    series = force_series(WaveForcing.stack(forcings), t, elevation=amps)
    for r, (f, rz) in enumerate(zip(forcings, rzs)):
        ref = force_at(f.amplitudes, f.omega, t)
        assert np.abs(series.force[r] - ref).max() <= 1e-12 * np.abs(ref).max()
        eta = rz.elevation(t)
        assert np.abs(series.elevation[r] - eta).max() <= 1e-12 * np.abs(eta).max()
    shared = WaveForcing.stack([forcings[0], forcings[0]])
    both = force_series(shared, t).force
    np.testing.assert_allclose(both[1], both[0], rtol=0, atol=1e-13 * np.abs(both[0]).max())
    np.testing.assert_allclose(both[0], series.force[0], rtol=0, atol=1e-12 * np.abs(both[0]).max())


def test_open_loop_in_blocks_equals_the_fused_step_api(vessels):
    """The two time-domain paths, 3000 steps (the phasors refreshed three times): simulate's open
    loop (forcing and recursion in blocks) and the step API (rotating phasors, the fused matrix)
    give the same motions to 1e-10 of their scale."""
    v = vessels["2.5d-linear"]
    assert 3000 > 2 * batch.REFRESH_STEPS
    rz = realize(v, Sea.jonswap(hs=2.0, tp=10.0), seed=4, n_components=200)
    run = simulate(v, None, realization=rz, duration=150.0, dt=0.05)
    sim = Simulator(v, rz, 0.05)
    states = [sim.state] + [sim.step() for _ in range(3000)]
    for name in ("position", "velocity", "acceleration", "force"):
        got = np.array([s[name] for s in states])
        ref = run[name].values
        assert np.abs(got - ref).max() <= 1e-10 * np.abs(ref).max(), name


def test_a_diverging_step_raises_and_leaves_the_state_as_it_was(vessels):
    """A non-finite state stops the fused step with the DOF named; time, state and tabs stay."""
    v = vessels["2.5d-linear"]
    sim = Simulator(v, realize(v, Sea.jonswap(hs=2.0, tp=10.0), seed=1, n_components=50), 0.05)
    for _ in range(10):
        sim.step([np.radians([5.0, 5.0])])
    sim.z[1] = np.nan  # pitch
    before = (sim.time, sim.z.copy(), sim.act_states[0].copy())
    with pytest.raises(ComputationError, match="Heave|Pitch"):
        sim.step([np.radians([10.0, 10.0])])
    assert sim.time == before[0]
    np.testing.assert_array_equal(sim.z, before[1])
    np.testing.assert_array_equal(sim.act_states[0], before[2])


def test_comfort_summary_is_msi_and_msdv_column_by_column():
    """The run's comfort measures from one shared spectrum equal msi() and msdv() of each column
    (after the same start-up cut) to 1e-12, for odd and even record lengths."""
    from seakeep.sim.comfort import comfort_summary, msdv, msi

    rng = np.random.default_rng(0)
    dt = 0.05
    for nt in (12001, 12000):
        t = np.arange(nt) * dt
        a = np.sin(np.outer(t, [1.0, 0.7])) + 0.1 * rng.standard_normal((nt, 2))
        got = comfort_summary(a, dt)
        skip = int(round(min(0.1 * (nt - 1) * dt, 60.0) / dt))
        for j in range(2):
            assert got.msi[j] == pytest.approx(msi(a[skip:, j], dt), rel=1e-12)
            assert got.msdv[j] == pytest.approx(msdv(a[skip:, j], dt), rel=1e-12)


class _QuadraticFlap:
    """A test actuator whose force is not linear in its input, without a servo: the fused step's
    general path (its force in the u slots, its own ``advance``)."""

    n_inputs = 1
    names = ("flap",)

    def initial_state(self):
        return np.zeros(1)

    def advance(self, state, command, dt):
        return np.array(state, float) if command is None else self.next(state, command)

    @staticmethod
    def next(state, command):
        return np.clip(np.asarray(command, float), -0.2, 0.2)

    def force(self, state, *, forward_speed, dofs, rho):
        lift = 2e5 * state[..., 0] * np.abs(state[..., 0])
        return np.stack([lift, -12.0 * lift], axis=-1)


class _QuadraticServoFlap(_QuadraticFlap):
    """The same flap moved by a servo (``servo(dt)``, as the trim tabs are): still the general
    path, since the u slots hold its force."""

    def servo(self, dt):
        from seakeep.sim.actuators import Servo

        return Servo(top=0.2, most=0.01, lag=0.5)

    def advance(self, state, command, dt):
        return np.array(state, float) if command is None else self.servo(dt).advance(state, command)

    def next(self, state, command):
        return self.servo(0.05).advance(state, command)


@pytest.mark.parametrize("flap", [_QuadraticFlap(), _QuadraticServoFlap()], ids=["no servo", "servo"])
def test_the_fused_step_is_the_unfused_recursion_for_a_nonlinear_actuator(vessels, flap):
    """A flap with lift ∝ δ|δ|, with and without a servo, in a JONSWAP sea, three copies and one
    single simulator: the fused step (force slots, the actuator's own advance) against the recursion
    written out — z_{k+1} = Φz_k + Γ₀F_k + Γ₁(F_w(t_{k+1}) + f(δ_k)), F_{k+1} = F_w(t_{k+1}) +
    f(δ_{k+1}) — with the force summed directly: positions, accelerations and forces to 1e-10."""
    import dataclasses

    v = dataclasses.replace(vessels["2.5d-linear"], actuators=(flap,))
    rzs = [realize(v, Sea.jonswap(hs=2.0, tp=10.0), seed=s, n_components=60) for s in (1, 2, 3)]
    many = batch.BatchSimulator(v, 0.05, 3, n_components=60)
    assert many.actuators.gain is None  # the nonlinear path
    for i, rz in enumerate(rzs):
        many.set_waves(i, rz)
    many.reset(np.arange(3))
    one = Simulator(v, rzs[0], 0.05)
    kernel = many.kernel
    forcings = [wave_forcing(v, rz) for rz in rzs]

    def f_act(d):
        return flap.force(np.atleast_1d(d), forward_speed=v.forward_speed, dofs=v.dofs, rho=1025.0)

    z = np.zeros((3, kernel.ns))
    d = np.zeros(3)
    f = np.array([force_at(w.amplitudes, w.omega, 0.0) + f_act(0.0) for w in forcings])
    rng = np.random.default_rng(5)
    for k in range(1, 400):
        cmd = rng.uniform(-0.3, 0.3, size=3)
        fw = np.array([force_at(w.amplitudes, w.omega, k * 0.05) for w in forcings])
        d_new = np.array([flap.next(np.array([d[i]]), np.array([cmd[i]]))[0] for i in range(3)])
        z = np.array([kernel.step(z[i], f[i], fw[i] + f_act(d[i])) for i in range(3)])
        f = fw + np.array([f_act(x) for x in d_new])
        d = d_new
        many.step(cmd[:, None])
        st = one.step([np.array([cmd[0]])])
        acc = kernel.acceleration(z, f)
        for name, got, ref in (
            ("position", many.position, z[:, : kernel.n]),
            ("acceleration", many.acceleration, acc),
            ("force", many.force, f),
        ):
            assert np.abs(got - ref).max() <= 1e-10 * np.abs(ref).max(), (name, k)
        assert np.abs(st["position"] - z[0, : kernel.n]).max() <= 1e-10 * np.abs(z[0, : kernel.n]).max()
        np.testing.assert_allclose(many.act[:, 0], d, rtol=0, atol=0)


def test_rotated_phasors_stay_exact_through_their_refreshes(vessels):
    """Two copies in their own seas, 2500 steps (two exact refreshes of the rotated phasors), one
    copy reset at step 700: each copy's wave force in the step's slots equals the direct sum at its
    own time to 1e-12 of its scale, at every step."""
    v = vessels["2.5d-linear"]
    rzs = [realize(v, Sea.jonswap(hs=2.0, tp=10.0), seed=s, n_components=80) for s in (7, 8)]
    many = batch.BatchSimulator(v, 0.05, 2, n_components=80)
    for i, rz in enumerate(rzs):
        many.set_waves(i, rz)
    many.reset(np.arange(2))
    forcings = [wave_forcing(v, rz) for rz in rzs]
    scale = max(np.abs(force_at(w.amplitudes, w.omega, np.arange(0, 200, 0.5))).max() for w in forcings)
    assert 2500 > 2 * batch.REFRESH_STEPS
    for k in range(2500):
        if k == 700:
            many.reset([1])
        many.step()
        t = many.time
        for i, w in enumerate(forcings):
            wave = many.wave_force([i])[0]
            assert np.abs(wave - force_at(w.amplitudes, w.omega, t[i])).max() <= 1e-12 * scale, (i, k)
