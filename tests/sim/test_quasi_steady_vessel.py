"""A vessel built with the quasi-steady interaction (issue 18, downstream): the restoring carries
ΔC, the model is stable, and its RAOs are what the time domain does in regular waves."""

from __future__ import annotations

import math

import numpy as np
import pytest

from seakeep.hydro import Hull, MassProperties
from seakeep.sim import Sea, VesselModel, simulate
from seakeep.sim.builtin import DEFAULT_SCALE, default_mass_properties


@pytest.fixture(scope="module")
def vessels():
    hull = Hull.default(scale=DEFAULT_SCALE)
    mass = default_mass_properties(scale=DEFAULT_SCALE)
    u = 0.57 * math.sqrt(9.81 * hull.length)
    kw = dict(mass=mass, forward_speed=u, cache=False)
    return VesselModel.build(hull, **kw), VesselModel.build(hull, interaction="quasi-steady", **kw)


def _amplitudes(run, we):
    t = run["time"].values
    m = t > t[-1] - 200.0
    basis = np.column_stack([np.ones(m.sum()), np.cos(we * t[m]), -np.sin(we * t[m])])

    def amp(y):
        c = np.linalg.lstsq(basis, y[m], rcond=None)[0]
        return c[1] + 1j * c[2]

    eta = amp(run["wave_elevation"].values)
    return np.array([amp(run["position"].values[:, k]) for k in range(run.sizes["dof"])]) / eta


def test_a_cached_build_reads_back_the_same_vessel(tmp_path, monkeypatch):
    """The build cache writes the interaction's variables and reads them back: a second build is
    the first's restoring exactly (the Wigley model, small and quick)."""
    monkeypatch.setenv("SEAKEEP_CACHE", str(tmp_path))
    hull = Hull.wigley(length=40.0, beam=4.0, draft=2.5)
    mass = default_mass_properties(scale=DEFAULT_SCALE)
    kw = dict(mass=mass, forward_speed=0.6 * math.sqrt(9.81 * 40.0), interaction="quasi-steady")
    first, again = VesselModel.build(hull, **kw), VesselModel.build(hull, **kw)
    assert any(tmp_path.iterdir())
    np.testing.assert_array_equal(again.stiffness, first.stiffness)
    assert again.hydro.attrs["interaction"] == "quasi-steady"


def test_the_interaction_joins_the_restoring_and_nothing_else(vessels):
    """The two builds differ in the restoring by the dataset's ΔC exactly, and in nothing else
    of the radiation model."""
    lin, qs = vessels
    dc = qs.hydro["interaction_stiffness"].values
    assert np.abs(dc).max() > 0.01 * np.abs(lin.stiffness).max()
    np.testing.assert_allclose(qs.stiffness - lin.stiffness, dc, rtol=1e-12, atol=1e-9 * np.abs(dc).max())
    np.testing.assert_array_equal(qs.radiation.added_mass_inf, lin.radiation.added_mass_inf)


@pytest.mark.parametrize("omega", [0.6, 0.9])
def test_the_quasi_steady_vessel_follows_its_rao_in_the_time_domain(vessels, omega):
    """Head seas, regular waves of 0.2 m at Fn 0.57: heave and pitch of the time domain against
    the RAO of the same model, within 2 % and 3° (stable: the run stays bounded)."""
    _, qs = vessels
    rao = qs.rao([omega], [math.pi])
    we = float(rao["encounter_omega"].values[0, 0])
    run = simulate(qs, Sea.regular(amplitude=0.2, omega=omega, direction=math.pi), duration=400.0, dt=0.02)
    ratio = _amplitudes(run, we) / rao.values[0, 0]
    assert np.abs(np.abs(ratio) - 1).max() < 0.02
    assert np.degrees(np.abs(np.angle(ratio))).max() < 3.0


def test_a_vessel_built_on_the_interaction_march_is_stable_and_follows_its_rao():
    """A 40 m Wigley hull at Fn 0.6 built with ``interaction="march"`` (the radiation with the
    steady flow's interaction at every frequency): the fit is stable (growth −0.117 1/s, the
    linear build's −0.006) and heave and pitch in regular head waves follow its RAO within 2 % and
    3° (measured 0.01 % at ω = 0.8 rad/s, near the heave resonance, where the interaction raises
    the heave RAO from 1.70 to 2.14)."""
    hull = Hull.wigley(length=40.0, beam=4.0, draft=2.5)
    mass = MassProperties.from_displacement(hull, vcg=0.0)
    v = VesselModel.build(
        hull, mass=mass, forward_speed=0.6 * math.sqrt(9.81 * 40.0), interaction="march", cache=False
    )
    assert v.max_growth_rate() < 0
    rao = v.rao([0.8], [math.pi])
    we = float(rao["encounter_omega"].values[0, 0])
    run = simulate(v, Sea.regular(amplitude=0.2, omega=0.8, direction=math.pi), duration=400.0, dt=0.02)
    ratio = _amplitudes(run, we) / rao.values[0, 0]
    assert np.abs(np.abs(ratio) - 1).max() < 0.02
    assert np.degrees(np.abs(np.angle(ratio))).max() < 3.0
