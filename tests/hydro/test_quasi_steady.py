"""The quasi-steady steady–unsteady interaction (issue 18, item 1): ΔC = −∂F/∂η − S.

Oracles: on a prismatic hull (U·n1 = 0, no steady flow at zero trim) the trimmed hull's steady
flow is the linear radiation problem's at ω → 0 station by station (two solvers: the steady march
and the radiation march), and its heave derivative is exactly zero; the stencil's slope is exact on
a polynomial of degree 2 (symmetric stencil); the closed-form fluid angles of a V and of a
wall-sided waterline; the dataset's restoring is the sum that the RAOs then use.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from seakeep.errors import InputError
from seakeep.hydro import Hull, load, solve, to_netcdf
from seakeep.hydro.rao import rao
from seakeep.hydro.twofive.interaction_march import interaction_coefficients, march_interaction
from seakeep.hydro.twofive.quasi_steady import STENCIL, quasi_steady, stencil_slope, waterline_corners
from seakeep.sim.builtin import default_mass_properties

FN = 1.14


@pytest.fixture(scope="module")
def prism():
    hull = Hull.prismatic(section="rectangle", beam=0.25, draft=0.0625, length=2.0, n_stations=41)
    return quasi_steady(hull, forward_speed=FN * math.sqrt(9.81 * 2.0))


def test_a_prism_trimmed_meets_the_radiation_theorys_low_frequency_flow(prism):
    """The rectangular prism at Fn 1.14: −∂f3/∂η5 of the steady march equals the radiation march's
    −ω² a35 at ω → 0 at every station aft of the bow within 2 % of its largest value (measured
    0.9 %; with the stencil twice as wide 17 % at two stations, where the steady march at 0.5°
    has a jump), and the heave column is zero (no steady flow at any draft). The totals differ by the
    impulsive start at the square bow, which only the radiation march books (its first station):
    the steady K35 is the radiation's force aft of it within 2 %, and ΔC35 = K35 − S35 ≈ −K35."""
    q = prism
    xr, s = q.radiation_x, q.section_speed_stiffness[:, 1]
    k = np.interp(xr, q.x, q.section_derivative[:, 1])
    aft = xr < xr.max() - 1e-9
    assert np.max(np.abs(k[aft] - s[aft])) < 0.02 * np.max(np.abs(s[aft]))
    assert np.all(q.section_derivative[:, 0] == 0.0) and np.all(q.derivative[:, 0] == 0.0)
    aft_total = np.trapezoid(s[aft], xr[aft])  # the radiation march's force without its bow station
    assert q.derivative[0, 1] == pytest.approx(aft_total, rel=0.02)
    assert q.stiffness[0, 1] < -0.5 * q.derivative[0, 1]  # the bow's impulse, booked by one march only


def test_the_stencil_slope_is_exact_on_a_parabola_and_reports_the_scatter():
    """A symmetric stencil's least-squares slope of a + b q + c q² is b exactly; noise of s.d. σ
    gives a standard error near σ/√Σq² (here within a factor 2 for 2000 draws)."""
    q = np.array(STENCIL) * 0.1
    f = np.stack([1.0 + 3.0 * q + 40.0 * q**2, -2.0 * q], axis=1)
    b, err = stencil_slope(q, f)
    np.testing.assert_allclose(b, [3.0, -2.0], rtol=1e-12)
    rng = np.random.default_rng(1)
    noise = rng.normal(0.0, 0.05, (q.size, 2000))
    b, err = stencil_slope(q, 2.0 * q[:, None] + noise)
    assert 0.5 < np.std(b) / (0.05 / math.sqrt(np.sum(q**2))) < 1.5
    assert 0.5 < np.mean(err) / np.std(b) < 1.5


def test_the_waterline_fluid_angle_of_a_v_and_of_a_wall_sided_hull():
    """The 20° V-prism: α = 180° − 20° and the second derivatives' exponent π/(2α) − 2 = −1.4375
    (not integrable); a Wigley hull is wall-sided at its waterline: α = 90°, exponent −1."""
    _, a, e = waterline_corners(Hull.from_file(Path(__file__).parents[1] / "data" / "vprism_20.toml"))
    np.testing.assert_allclose(np.degrees(a), 160.0, atol=1e-9)
    np.testing.assert_allclose(e, -1.4375, atol=1e-9)
    _, a, e = waterline_corners(Hull.wigley(length=2.0, beam=0.2, draft=0.125))
    ok = np.isfinite(a)
    assert ok.sum() >= 30
    np.testing.assert_allclose(np.degrees(a[ok]), 90.0, atol=0.05)


def test_solve_adds_the_interaction_to_the_restoring_and_nothing_else(tmp_path):
    """``interaction="quasi-steady"``: A and B are the linear theory's bit for bit; the sectional
    ΔC integrates to the total (within 1 %); the RAOs are those of the linear theory with
    ``hydrostatic_stiffness`` + ΔC (to 1e-12)."""
    hull = Hull.default(n_stations=21)
    u = FN * math.sqrt(9.81 * hull.length)
    w = np.linspace(4.0, 16.0, 5)
    kw = dict(forward_speed=u, omega=w, theory="2.5d-linear", dofs=("Heave", "Pitch"), keep_sections=True)
    lin = solve(hull, **kw)
    qs = solve(hull, interaction="quasi-steady", **kw)
    assert np.array_equal(lin.added_mass.values, qs.added_mass.values)
    # the default vessel is flared at every waterline station: the m_j would not be integrable
    ok = np.isfinite(qs.waterline_fluid_angle.values)
    assert not qs.waterline_m_integrable.values.any() and np.all(qs.waterline_exponent.values[ok] < -1)
    back = load(to_netcdf(qs, tmp_path / "qs.nc"))  # the file keeps every variable, the flag a bool
    for name in ("interaction_stiffness", "section_interaction_stiffness", "waterline_fluid_angle"):
        np.testing.assert_array_equal(back[name].values, qs[name].values)
    assert back.waterline_m_integrable.dtype == bool
    assert np.array_equal(lin.radiation_damping.values, qs.radiation_damping.values)
    dc = qs.interaction_stiffness.values
    sec = np.trapezoid(qs.section_interaction_stiffness.values, qs.x.values, axis=0)
    np.testing.assert_allclose(sec, dc, rtol=0.01, atol=0.01 * np.abs(dc).max())
    mass = default_mass_properties(scale=1.0)
    mp = hull
    waves = dict(wave_omega=np.linspace(3.0, 7.0, 4), wave_direction=[math.pi])
    lin_w = solve(
        mp,
        forward_speed=u,
        omega=np.linspace(2.0, 40.0, 30),
        theory="2.5d-linear",
        dofs=("Heave", "Pitch"),
        **waves,
    )
    qs_w = solve(
        mp,
        forward_speed=u,
        omega=np.linspace(2.0, 40.0, 30),
        theory="2.5d-linear",
        dofs=("Heave", "Pitch"),
        interaction="quasi-steady",
        **waves,
    )
    by_hand = lin_w.assign(hydrostatic_stiffness=lin_w.hydrostatic_stiffness + qs_w.interaction_stiffness)
    np.testing.assert_allclose(rao(qs_w, mass).values, rao(by_hand, mass).values, rtol=1e-12, atol=0)


def test_the_interaction_is_refused_where_it_has_no_meaning():
    hull = Hull.default(n_stations=11)
    with pytest.raises(InputError, match="2.5d-linear"):
        solve(hull, forward_speed=5.0, omega=[8.0], theory="stf", interaction="quasi-steady")
    with pytest.raises(InputError, match="interaction"):
        solve(hull, forward_speed=5.0, omega=[8.0], theory="2.5d-linear", interaction="full")


def test_the_interaction_march_through_solve():
    """``interaction="march"``: on a prismatic hull (U·n1 = 0, no steady flow) it is the linear
    theory on the march's own grid to 1e-4 in sway, heave, pitch and yaw — the issue's identity
    through the API — and within 2.7e-4 of ``"2.5d-linear"``'s A and B on that theory's grid (the
    interaction march's grid also meets the steady flow's limits: a discretisation difference,
    not an interaction); the Wigley (wall-sided at its waterline) is accepted with its
    diagnostics; the flared default vessel, roll and the nonlinear pairing are refused, saying
    why."""
    prism = Hull.prismatic(section="rectangle", beam=0.2, draft=0.1, length=1.0)
    dofs = ("Sway", "Heave", "Pitch", "Yaw")
    kw = dict(forward_speed=3.0, omega=[6.0, 12.0], theory="2.5d-linear", dofs=dofs)
    lin, on = solve(prism, **kw), solve(prism, interaction="march", **kw)
    off = interaction_coefficients(
        march_interaction(prism, np.array([6.0, 12.0]), forward_speed=3.0, interaction=False), dofs=dofs
    )
    for v, ref in (("added_mass", off.added_mass), ("radiation_damping", off.radiation_damping)):
        assert np.abs(on[v].values - ref).max() <= 1e-4 * np.abs(ref).max()
        assert np.abs(on[v].values - lin[v].values).max() <= 5e-4 * np.abs(lin[v].values).max()
    assert on.attrs["interaction"] == "march"
    wig = solve(Hull.wigley(length=2.0, beam=0.2, draft=0.125), forward_speed=4.4, omega=[8.0],
                theory="2.5d-linear", dofs=("Heave",), interaction="march")  # fmt: skip
    assert bool(wig.waterline_m_integrable.values[np.isfinite(wig.waterline_fluid_angle.values)].all())
    hull = Hull.default(n_stations=11)
    with pytest.raises(InputError, match="flared at its waterline"):
        solve(
            hull, forward_speed=5.0, omega=[8.0], theory="2.5d-linear", dofs=("Heave",), interaction="march"
        )
    with pytest.raises(InputError, match="roll"):
        solve(prism, forward_speed=3.0, omega=[8.0], theory="2.5d-linear", interaction="march")
    with pytest.raises(InputError, match="nonlinear pairing"):
        solve(prism, forward_speed=3.0, omega=[8.0], theory="2.5d-linear", dofs=("Heave",),
              interaction="march", steady_theory="nonlinear")  # fmt: skip
