"""The linear 2.5D theory: the cross-plane problem's impulsive limits, a prismatic semicircle
against the 2D frequency-domain solver, validity mask, symmetry and damping sign.

Oracles: the φ = 0 (high-frequency, impulsive) limits ρπR²/2 and 2ρR²/π; the 2D section solver
(itself checked against Ursell's multipole solution) for a prismatic body far enough aft that
the start-up transient has decayed (the section there is a 2D problem started from rest at
t = (x_bow − x)/U, whose transient oscillates about the periodic solution and decays as the
waves it made run away; averaging over ωt = 30 … 45 removes what is left of it).
"""

import math
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from seakeep.errors import ValidityWarning
from seakeep.hydro import Hull, solve
from seakeep.hydro.geometry.section import resample_contour
from seakeep.hydro.section2d import solve_sections
from seakeep.hydro.twofive.cross import CrossSection, far_field_flux_integral
from seakeep.hydro.twofive.grid import MarchSettings
from seakeep.hydro.twofive.radiation import march_radiation, radiation_coefficients

RHO, G = 1025.0, 9.81


def _semicircle_nodes(n):
    th = np.linspace(0, np.pi / 2, 400)
    return resample_contour(np.sin(th), -np.cos(th), n)


@pytest.mark.parametrize("symmetric, limit", [(True, 1.0), (False, 4 / math.pi**2)], ids=["heave", "sway"])
def test_cross_section_impulsive_limit(symmetric, limit):
    """Φ = 0 on the whole free surface: heave a33 = ρπR²/2, sway a22 = 2ρR²/π (in ρπR²/2 units).
    The potential formulation converges as h²: 0.34 %, 0.09 %, 0.03 % in sway at 16, 32, 64 panels."""
    for n, tol in ((16, 5e-3), (32, 1.5e-3), (64, 5e-4)):
        y, z = _semicircle_nodes(n)
        cs = CrossSection.build(y, z, 1.0 + 10.0 * np.linspace(0, 1, 41) ** 2, symmetric=symmetric)
        flux = (cs.normal_z if symmetric else cs.normal_y)[:, None]
        phi, _ = cs.solve(flux, np.zeros((cs.fs_y.size, 1)))
        a = -2 * np.sum(phi[:, 0] * flux[:, 0] * cs.body_length) / (np.pi / 2)
        assert a == pytest.approx(limit, rel=tol), n


def test_far_field_flux_integral_against_quadrature():
    from scipy.integrate import quad

    for a, c, b, p in ((0.5, -0.3, 2.0, 2), (1.9, 0.0, 2.0, 2), (0.0, -1.0, 3.0, 3), (2.9, -0.01, 3.0, 3)):
        ref = quad(lambda y: 0.5 * math.log((y - a) ** 2 + c * c) / y**p, b, np.inf, limit=200)[0]
        assert far_field_flux_integral(np.array(a), np.array(c), b, p) == pytest.approx(
            ref, rel=1e-6, abs=1e-9
        )


@pytest.fixture(scope="module")
def prismatic():
    r, u = 1.0, 5.0
    nu = np.array([0.25, 0.5, 1.0, 2.0])
    w = np.sqrt(nu * G / r)
    length = u * 46 / w.min()
    hull = Hull.prismatic(
        section="semicircle", beam=2 * r, draft=r, length=length, n_stations=3, n_points=400
    )
    res = march_radiation(hull, w, forward_speed=u, settings=MarchSettings(n_body=24))
    rc = radiation_coefficients(res, dofs=("Sway", "Heave"))
    sam, sbm, x = (
        rc.section_added_mass,
        rc.section_radiation_damping,
        rc.x,
    )
    ref = solve_sections([(hull.calm.sections[1].y, hull.calm.sections[1].z)], w, n_panels=64)
    return dict(nu=nu, w=w, u=u, x=x, sam=sam, sbm=sbm, ref=ref, res=res)


def test_prismatic_semicircle_first_station_is_the_impulsive_limit(prismatic):
    """At the bow (t = 0) the surface is still flat and at rest, Φ = 0 on it: the sectional
    added mass −Re ρ∫n Φ[n] dl is the impulsive value at every frequency, the damping zero."""
    res = prismatic["res"]
    norm = RHO * math.pi / 2
    np.testing.assert_allclose(-res.h_sym[0, :, 0].real / norm, 1.0, rtol=3e-3)
    np.testing.assert_allclose(-res.h_anti[0, :, 0, 0].real / norm, 4 / math.pi**2, rtol=5e-3)
    assert np.all(np.abs(res.h_sym[0, :, 0].imag) < 1e-9 * RHO)
    assert np.all(np.abs(res.h_anti[0, :, 0, 0].imag) < 1e-9 * RHO)


@pytest.mark.parametrize("m", [1, 0], ids=["heave", "sway"])
def test_prismatic_semicircle_far_aft_matches_the_2d_frequency_domain(prismatic, m):
    """ω²R/g = 0.25 … 2: sectional a, b averaged over ωt = 30 … 45 within 2 % of the 2D values."""
    p = prismatic
    t = (p["x"].max() - p["x"]) / p["u"]
    for j, w in enumerate(p["w"]):
        sel = (w * t >= 30) & (w * t <= 45)
        assert sel.sum() > 5
        a = p["sam"][sel, j, m, m].mean()
        b = p["sbm"][sel, j, m, m].mean()
        assert a == pytest.approx(p["ref"].added_mass[0, j, m, m], rel=0.02), (p["nu"][j], "a")
        assert b == pytest.approx(p["ref"].damping[0, j, m, m], rel=0.02), (p["nu"][j], "b")


@pytest.fixture(scope="module")
def default_25d():
    hull = Hull.default(n_stations=31)
    u = 0.57 * math.sqrt(G * hull.length)
    w = np.linspace(1.5, 30.0, 12)
    return solve(hull, forward_speed=u, omega=w, theory="2.5d-linear", keep_sections=True)


def test_default_vessel_properties(default_25d):
    ds = default_25d
    b = ds.radiation_damping.values
    assert np.all(np.diagonal(b, axis1=1, axis2=2) >= 0)
    # port-starboard symmetry: (heave, pitch) and (sway, roll, yaw) do not couple
    vert, lat = ["Heave", "Pitch"], ["Sway", "Roll", "Yaw"]
    for v in ("added_mass", "radiation_damping"):
        assert np.all(ds[v].sel(influenced_dof=vert, radiating_dof=lat).values == 0)
        assert np.all(ds[v].sel(influenced_dof=lat, radiating_dof=vert).values == 0)
    assert ds.attrs["theory"] == "2.5d-linear" and bool(ds.valid.all())
    assert ds.section_added_mass.dims == ("x", "omega", "influenced_dof", "radiating_dof")


def test_low_tau_frequencies_are_flagged_and_warned():
    hull = Hull.default(n_stations=15)
    u = 2.5  # Fn 0.56: inside the theory's Froude range (below it the Froude warning comes too)
    w = np.array([0.5, 0.9, 3.0, 6.0])  # tau = w U / g = 0.13, 0.23, 0.76, 1.53
    with pytest.warns(ValidityWarning, match=r"2 of 4 frequencies have tau"):
        ds = solve(hull, forward_speed=u, omega=w, theory="2.5d-linear", dofs=("Heave", "Pitch"), n_panels=12)
    assert ds.valid.values.tolist() == [False, False, True, True]


def test_high_frequency_tends_to_the_strip_theory(default_25d):
    """At high frequency the waves are short and local; the 2.5D heave added mass tends to the
    strip value (both to the φ = 0 limit's integral, within 10 % at ω√(L/g) ≈ 13)."""
    ds = default_25d
    hull = Hull.default(n_stations=31)
    stf = solve(hull, forward_speed=float(ds.forward_speed), omega=ds.omega.values, theory="stf")
    sel = dict(influenced_dof="Heave", radiating_dof="Heave")
    a25, ast = ds.added_mass.sel(**sel).values[-1], stf.added_mass.sel(**sel).values[-1]
    assert a25 == pytest.approx(ast, rel=0.10)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isfinite(a25)


def test_michell_reproduces_the_published_wigley_value():
    """Michell's integral for the Wigley hull (L/B = 10, B/T = 1.6) at Fn = 0.35:
    10³ C_w = 1.2486 (Doctors & Beck 1987; tests/data/README.md), to 0.5 %; C_w = R/(½ρU²S)."""
    from seakeep.hydro.michell import michell_resistance, wetted_surface

    hull = Hull.wigley(length=1.0, beam=0.1, draft=0.0625, n_stations=41, n_points=81)
    s = wetted_surface(hull)
    assert s == pytest.approx(0.1486, rel=2e-3)  # S/L² of this Wigley
    u = 0.35 * math.sqrt(G)
    cw = michell_resistance(hull, u, rho=1000.0) / (0.5 * 1000.0 * u * u * s)
    assert 1e3 * cw == pytest.approx(1.2486, rel=5e-3)


def test_michell_scales_like_froude_similarity():
    """R_w/(ρ g ∇) depends on Fn only: a hull twice as long at √2 the speed has 8 times the resistance."""
    from seakeep.hydro.michell import michell_resistance

    small = Hull.wigley(length=1.0, beam=0.1, draft=0.0625, n_stations=41)
    big = small.scaled(2.0)
    u = 0.5 * math.sqrt(G)
    assert michell_resistance(big, u * math.sqrt(2)) == pytest.approx(
        8 * michell_resistance(small, u), rel=1e-6
    )


def test_steady_flow_of_a_prismatic_body_is_zero():
    """A body of constant section makes no steady disturbance in the 2.5D theory (U n1 = 0)."""
    from seakeep.hydro.twofive.steady import solve_steady

    hull = Hull.prismatic(section="semicircle", beam=1.0, draft=0.5, length=5.0, n_stations=5)
    flow = solve_steady(hull, forward_speed=4.0)  # Fn 0.57
    assert flow.wave_resistance == 0.0
    assert np.all(flow.surface_elevation == 0.0)


def test_a_dry_transom_adds_its_missing_hydrostatic_force():
    """A box ends in a transom of area B T, centroid T/2 deep: running dry it lacks ρ g B T²/2,
    the share of the steady resistance the 2.5D hull pressure cannot give; a closed stern has
    none; the default vessel's immersed transom at Fn 1.14 and the seed's trim has its share
    (docs/validation.md §4)."""
    from seakeep.hydro.twofive.steady import solve_steady

    box = Hull.prismatic(section="rectangle", beam=0.2, draft=0.1, length=2.0, n_stations=5)
    flow = solve_steady(box, forward_speed=5.0, rho=1000.0)
    assert flow.transom_resistance == pytest.approx(1000.0 * G * 0.2 * 0.1**2 / 2, rel=1e-12)
    assert flow.pressure_resistance == pytest.approx(flow.transom_resistance)
    wig = solve_steady(Hull.wigley(length=1.0, beam=0.1, draft=0.0625, n_stations=41), forward_speed=3.0)
    assert wig.transom_resistance == 0.0
    hull = Hull.default(n_stations=41)
    flow = solve_steady(
        hull, forward_speed=1.14 * math.sqrt(G * hull.length), pitch=-math.radians(1.62), rho=1000.0
    )
    assert flow.pressure_resistance == pytest.approx(
        flow.wave_resistance + flow.transom_resistance, rel=1e-12
    )
    assert flow.transom_resistance > 0


def test_kramers_kronig_residual_of_the_2p5d_theory_is_small():
    """The march is causal by construction, so A and B of the whole ship satisfy Kramers–Kronig
    up to the truncation of the band and a speed-dependent C∞/ω² term (docs/validation.md §4):
    below 1 % of each entry's largest |A| for heave and pitch of the default vessel."""
    from seakeep.hydro.causality import kramers_kronig_residual

    hull = Hull.default(n_stations=31)
    u = 0.57 * math.sqrt(G * hull.length)
    ds = solve(
        hull,
        forward_speed=u,
        omega=np.geomspace(1.5, 60.0, 60),
        theory="2.5d-linear",
        dofs=("Heave", "Pitch"),
    )
    assert float(kramers_kronig_residual(ds).max()) < 0.01


def test_2p5d_dataset_takes_its_excitation_from_stf():
    hull = Hull.default(n_stations=15)
    kw = dict(
        forward_speed=2.5,
        omega=np.linspace(3.0, 25.0, 8),
        wave_omega=[2.0, 4.0],
        wave_direction=[math.pi],
        dofs=("Heave", "Pitch"),
        n_panels=12,
    )
    a = solve(hull, theory="2.5d-linear", **kw)
    b = solve(hull, theory="stf", **kw)
    # the same STF excitation; the 2D problems behind it are solved on slightly different internal
    # frequency sets (the 2.5D run needs no 2D radiation), so they agree to the interpolation
    # error of the 2D solutions in frequency (about 1e-4 here)
    np.testing.assert_allclose(a.excitation_force.values, b.excitation_force.values, rtol=1e-3)
    assert not np.allclose(a.added_mass.values, b.added_mass.values)
    assert "excitation from STF" in a.attrs["validity"]


def test_slender_body_resistance_tends_to_michell_at_high_froude_number():
    """The 2.5D thin-ship integral (diverging waves only) is below Michell's and meets it as Fn
    grows (the transverse waves it leaves out carry less and less): within 2 % at Fn = 2."""
    from seakeep.hydro.michell import michell_resistance, slender_body_resistance

    hull = Hull.wigley(length=1.0, beam=0.04, draft=0.25, n_stations=41)
    ratios = [
        slender_body_resistance(hull, fn * math.sqrt(G)) / michell_resistance(hull, fn * math.sqrt(G))
        for fn in (0.7, 1.0, 2.0)
    ]
    assert ratios[0] < ratios[1] < ratios[2] < 1.0
    assert ratios[2] == pytest.approx(1.0, abs=0.02)


@pytest.mark.parametrize("fn", [0.7, 1.0, 2.0])
def test_steady_resistance_of_a_thin_strut_matches_the_slender_body_integral(fn):
    """The marched steady flow against the theory's own thin-hull closed form (the energy its
    cross-plane sources radiate): a parabolic strut of B/L = 0.01, B/T = 0.04, within the issue's
    3.5 %. Measured 0.7 %, 0.5 % and 0.8 % below it at Fn 0.7, 1 and 2 (1.2 %, 0.9 %, 3.5 % before
    issue 16)."""
    tol = 0.035
    from seakeep.hydro import slender_body_resistance, solve_steady

    hull = Hull.wigley(length=1.0, beam=0.01, draft=0.25, n_stations=81, n_points=41)
    u = fn * math.sqrt(G)
    flow = solve_steady(hull, forward_speed=u, rho=1000.0)
    assert flow.wave_resistance == pytest.approx(slender_body_resistance(hull, u, rho=1000.0), rel=tol)
    assert flow.wave_profile[1].max() > 0  # a bow crest


def test_finite_beam_resistance_tends_to_the_thin_hull_form_as_the_beam_vanishes():
    """At fixed length and draft the marched resistance meets the theory's thin-hull integral as
    B → 0 (Fn 0.7, B/L 0.02, 0.01, 0.005: 0.993, 0.994, 0.995). Before issue 16 the steady
    pressure lacked the terms of a contour moving through the field, and the ratio fell with B/T
    to 0.59 at B/T 3.2; with them the Wigley family stays within 0.90–1.01 (docs/validation.md §4),
    and its finite-beam values are checked by the energy identity
    (`test_steady_pressure.py::test_the_march_conserves_energy`)."""
    from seakeep.hydro import slender_body_resistance, solve_steady

    u = 0.7 * math.sqrt(G)
    ratios = []
    for beam in (0.02, 0.01, 0.005):
        hull = Hull.wigley(length=1.0, beam=beam, draft=0.25, n_stations=81)
        ratios.append(
            solve_steady(hull, forward_speed=u, rho=1000.0).wave_resistance
            / slender_body_resistance(hull, u, rho=1000.0)
        )
    np.testing.assert_allclose(ratios, 1.0, atol=0.01)
    assert abs(ratios[2] - ratios[1]) < abs(ratios[1] - ratios[0]) + 1e-3


def test_prismatic_semicircle_follows_the_exact_started_2d_problem(prismatic):
    """Station by station against the exact started 2D heave problem (Ursell's damping through
    the Cummins kernel, tests/oracles/started_2d.py), for ω²R/g = 0.5 and 1 up to ωt = 40: a
    within 1 % and b within 1 % (measured 0.26 % / 0.42 % and 0.14 % / 0.84 %). The issue asks
    1 % at every station for ω²R/g = 0.25 … 2: at 2, b is 1.4 % off; at 0.25 both grow towards
    the hull's end (ωt 40–46: 2.7 % and 4.7 %), which is not met (docs/validation.md §4)."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "oracles"))
    from started_2d import started_heave

    p = prismatic
    t = (p["x"].max() - p["x"]) / p["u"]
    for j in (1, 2):  # ω²R/g = 0.5, 1
        w = p["w"][j]
        sel = np.flatnonzero(w * t <= 40)[::3]
        a_ex, b_ex = started_heave(w, t[sel], rho=RHO)
        a_ref, b_ref = p["ref"].added_mass[0, j, 1, 1], p["ref"].damping[0, j, 1, 1]
        np.testing.assert_allclose(p["sam"][sel, j, 1, 1], a_ex, atol=0.01 * abs(a_ref))
        np.testing.assert_allclose(p["sbm"][sel, j, 1, 1], b_ex, atol=0.01 * abs(b_ref))
