"""`seakeep.sim.linearize`: the discrete system is the simulator's step (to round-off), the
continuous one is the frequency-domain model (impedance, RAO, static gain), and both carry names."""

import math

import numpy as np
import pytest
from scipy import signal

from seakeep.conventions import vertical_arms
from seakeep.errors import InputError
from seakeep.sim import Sea, Simulator, default_vessel, discretise, linearize, realize
from seakeep.sim.actuators import ActuatorSet
from seakeep.sim.linearize import signal_names, to_scipy

DT = 0.05


@pytest.fixture(scope="module")
def vessel():
    return default_vessel(forward_speed=0.57 * math.sqrt(9.81 * 40.0))


def _outputs_of(sim_state, vessel, names, points):
    """The named outputs computed from a Simulator state (the oracle)."""
    dofs = [d.lower() for d in vessel.dofs]
    out = []
    for nm in names:
        if nm in dofs:
            out.append(sim_state["position"][dofs.index(nm)])
        elif nm.endswith("_velocity"):
            out.append(sim_state["velocity"][dofs.index(nm[: -len("_velocity")])])
        elif nm.endswith("_acceleration"):
            out.append(sim_state["acceleration"][dofs.index(nm[: -len("_acceleration")])])
        elif nm.endswith("_deflection"):
            acts = np.concatenate(sim_state["actuators"])
            out.append(acts[ActuatorSet.of(vessel).names.index(nm[: -len("_deflection")])])
        else:
            p = points[nm[len("accel_") :]]
            out.append(vertical_arms(p, vessel.dofs) @ sim_state["acceleration"])
    return np.array(out)


def test_the_discrete_system_is_the_simulators_step_under_tab_commands(vessel):
    """Calm water, tab commands inside the range and the rate limit: every output of the
    discrete system (motions, velocities, accelerations, deflections, point accelerations)
    equals the Simulator's at every step to 1e-12 of its scale."""
    points = {"bow": (16.0, 0.0), "passenger": (10.0, 0.0), "origin": (0.0, 0.0)}
    sys = linearize(vessel, dt=DT, points=points)
    assert sys.dt == DT and sys.input_labels == ["tab_port", "tab_starboard"]
    k = np.arange(600)
    u = np.radians(7.5 + 2.0 * np.sin(0.065 * k))[None] * np.minimum(1.0, k / 300) + np.array(
        [[0.0], [0.004]]
    )
    sim = Simulator(vessel, None, dt=DT)
    got = [_outputs_of(sim.state, vessel, sys.output_labels, points)]
    for j in k[:-1]:
        got.append(_outputs_of(sim.step(u[:, j]), vessel, sys.output_labels, points))
    got = np.array(got).T
    s, want = np.zeros(sys.nstates), []
    for j in k:
        want.append(sys.C @ s + sys.D @ u[:, j])
        s = sys.A @ s + sys.B @ u[:, j]
    want = np.array(want).T
    scale = np.abs(got).max(axis=1, keepdims=True)
    assert np.all(np.abs(want - got) <= 1e-12 * scale), np.abs(want - got).max(axis=1) / scale[:, 0]


def test_with_wave_force_inputs_the_discrete_system_is_the_simulators_run_in_waves(vessel):
    """Irregular head seas (Hs 2.5 m), tabs held: the discrete system driven by the realization's
    force samples F_k (the first-order hold's realisation, state z − Γ₁F) gives the Simulator's
    motions and accelerations at every step."""
    names = signal_names(vessel)["inputs"][2:]
    outs = ["heave", "pitch", "heave_acceleration", "pitch_acceleration", "accel_bow"]
    sys = linearize(vessel, inputs=names, outputs=outs, dt=DT)
    wave = realize(vessel, Sea.jonswap(hs=2.5, tp=10.0), seed=3, n_components=60)
    sim = Simulator(vessel, wave, dt=DT)
    n = 800
    f = sim.wave_force(np.arange(n) * DT).T  # (2, n)
    got = [_outputs_of(sim.state, vessel, outs, {"bow": (16.0, 0.0)})]
    for _ in range(n - 1):
        got.append(_outputs_of(sim.step(), vessel, outs, {"bow": (16.0, 0.0)}))
    got = np.array(got).T
    # the run starts at rest, z_0 = 0, so the realisation's state starts at w_0 = −Γ₁ F_0
    s, want = np.zeros(sys.nstates), []
    s[: 2 * len(vessel.dofs) + vessel.radiation.memory.order] = -discretise(vessel, DT).gamma1 @ f[:, 0]
    for j in range(n):
        want.append(sys.C @ s + sys.D @ f[:, j])
        s = sys.A @ s + sys.B @ f[:, j]
    want = np.array(want).T
    scale = np.abs(got).max(axis=1, keepdims=True)
    assert np.all(np.abs(want - got) <= 1e-11 * scale), np.abs(want - got).max(axis=1) / scale[:, 0]
    # scipy.signal's simulation of the same system (to_scipy) gives the same outputs
    _, y, _ = signal.dlsim(to_scipy(sys), f.T, x0=-np.pad(discretise(vessel, DT).gamma1 @ f[:, 0], (0, 2)))
    np.testing.assert_allclose(y.T, want, rtol=0, atol=1e-10 * scale.max())


def test_the_continuous_system_is_the_frequency_domain_model(vessel):
    """Force → motion of the continuous system at s = iω is the fitted model's impedance
    [−ω²(M + A(ω)) + iω B(ω) + C]⁻¹ (VesselModel.impedance), and with the excitation it is the
    model's RAO (VesselModel.rao) — at encounter frequencies through the resonances."""
    sys = linearize(vessel, inputs=signal_names(vessel)["inputs"][2:], outputs=["heave", "pitch"])
    for we in (0.3, 1.0, 1.7, 2.6, 4.0):
        h = sys(1j * we)
        want = np.linalg.inv(vessel.impedance(we))
        np.testing.assert_allclose(h, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())
    w = np.linspace(0.3, 1.8, 7)
    rao = vessel.rao(w, math.pi)
    we = rao["encounter_omega"].values[:, 0]
    x = vessel.excitation(w, math.pi)
    got = np.array([sys(1j * e) @ xi for e, xi in zip(we, x)])
    np.testing.assert_allclose(got, rao.values[:, 0], rtol=1e-9, atol=1e-12)


def test_the_static_gain_is_the_restoring_and_the_tab_force_and_both_systems_share_it(vessel):
    """DC gain of tab commands → (heave, pitch): (C + C∞)⁻¹ Gᵀ, the static heave and pitch under
    the tabs' force — the continuous system's and the discrete system's (the step keeps statics
    exactly) alike; a tab down lifts the stern, so heave > 0 and the bow goes down (pitch > 0)."""
    gain = ActuatorSet.of(vessel).gain
    want = np.linalg.solve(vessel.stiffness + vessel.radiation.stiffness_inf, gain.T)
    cont = linearize(vessel, outputs=["heave", "pitch"]).dcgain()
    disc = linearize(vessel, outputs=["heave", "pitch"], dt=DT).dcgain()
    np.testing.assert_allclose(cont, want, rtol=1e-9)
    np.testing.assert_allclose(disc, want, rtol=1e-8)
    assert np.all(want > 0)


def test_names_select_rows_and_columns_and_bad_names_are_refused(vessel):
    full = linearize(vessel, dt=DT, inputs=signal_names(vessel)["inputs"])
    part = linearize(vessel, dt=DT, inputs=["wave_force_pitch", "tab_port"], outputs=["accel_bow", "pitch"])
    i = [full.input_labels.index(k) for k in part.input_labels]
    o = [full.output_labels.index(k) for k in part.output_labels]
    np.testing.assert_array_equal(part.B, full.B[:, i])
    np.testing.assert_array_equal(part.D, full.D[np.ix_(o, i)])
    assert part.state_labels == full.state_labels and "memory_0" in part.state_labels
    with pytest.raises(InputError, match="unknown outputs.*'roll'"):
        linearize(vessel, outputs=["roll"])
    with pytest.raises(InputError, match="elevation"):
        linearize(vessel, inputs=["wave_elevation"])
    with pytest.raises(InputError, match="dt must be"):
        linearize(vessel, dt=-0.1)
