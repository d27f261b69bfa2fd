"""Forced heave and pitch in the nonlinear 2D+t march (issue 18, hydro/twofive/forced.py).

Oracles: the discrete Fourier identity of the plane-harmonic extraction (exact) and its phasor
sign; the displaced body against the hull's contours at the displaced attitude, and its velocity
against the time derivative of its position; the exact started 2D heave problem of a
half-immersed circle (Ursell's damping through the Cummins kernel, tests/oracles/started_2d.py)
for a prismatic semicircle, where U·n1 = 0 and the steady flow vanishes; the linear 2.5D theory's
sections for that prism in pitch (the convention of δz = η3 − x η5 and its U η5 rate); the first
harmonic's independence of the amplitude on a Wigley hull with a steady flow.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from seakeep.errors import InputError
from seakeep.hydro import Hull, solve
from seakeep.hydro.twofive.forced import (
    ForcedMotion,
    first_harmonic,
    forced_body,
    forced_coefficients,
    march_forced,
)
from seakeep.hydro.twofive.nonlinear import hull_contours

RHO, G = 1025.0, 9.81


@pytest.mark.parametrize("n", [4, 5, 8])
def test_first_harmonic_of_a_synthetic_force_is_exact(n):
    """f(x, τ) = F0(x) + Re[f̂1(x) e^{iωτ}] + Re[f̂2(x) e^{2iωτ}] sampled by n planes at
    τ_k(x) = 2πk/(nω) + (x_bow − x)/U: the extraction returns f̂1 to 1e-12 (the mean and the second
    harmonic cancel for n ≥ 4); and its sign is the phasor convention: cos ωτ → 1, −sin ωτ → i."""
    rng = np.random.default_rng(1)
    w, u, x_bow = 7.3, 4.1, 0.9
    x = np.linspace(-1.0, 0.8, 23)
    f0, f1, f2 = rng.normal(size=x.size), rng.normal(size=(2, x.size)), rng.normal(size=(2, x.size))
    f1, f2 = f1[0] + 1j * f1[1], f2[0] + 1j * f2[1]
    tau = 2 * math.pi * np.arange(n)[:, None] / (n * w) + (x_bow - x)[None, :] / u
    f = f0 + np.real(f1 * np.exp(1j * w * tau)) + np.real(f2 * np.exp(2j * w * tau))
    np.testing.assert_allclose(first_harmonic(f, tau, w), f1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(first_harmonic(np.cos(w * tau), tau, w), 1.0, atol=1e-12)
    np.testing.assert_allclose(first_harmonic(-np.sin(w * tau), tau, w), 1j, atol=1e-12)


def test_forced_body_is_the_hull_at_the_displaced_attitude():
    """At an instant of zero rate (η = a, η̇ = 0) the forced section is hull_contours' section at
    heave +a or pitch +a (bow down: the level rises by x tan(θ + a) − x tan θ) within the
    O(a θ², a²) of the small rotation (1e-3 of the shift); the velocity's extra U η5 of pitch is
    the swept slope (hull_contours' vz at pitch θ + a, within 3e-3); and at any instant vz is the time
    derivative of the node heights (central differences, 1e-6 of |vz|)."""
    hull = Hull.default(n_stations=21)
    p0, u, w, a3, a5 = -math.radians(1.62), 5.0, 11.0, 0.003, math.radians(0.5)
    hc = hull_contours(hull, pitch=p0)
    t, tau0 = 0.08, 0.05  # station x = 0.57 m
    x = hc.x_bow - u * t
    base = hc.contour(x, u)
    for mode, a, kw in (("Heave", a3, {"heave": a3, "pitch": p0}), ("Pitch", a5, {"pitch": p0 + a5})):
        motion = ForcedMotion(mode, a, w, phase=-w * (tau0 + t))  # η = a, η̇ = 0 at τ0 + t
        c = forced_body(hc, forward_speed=u, motion=motion, tau0=tau0)(t)
        ref = hull_contours(hull, **kw).contour(x, u)
        shift = ref.z - base.z
        assert abs(shift[0]) > 1e-3
        np.testing.assert_allclose(c.z - base.z, shift, rtol=1e-3)
        np.testing.assert_allclose(c.y, base.y, rtol=0, atol=0)
        # 3e-3: hull_contours' PCHIP slopes are not additive in a linear change of the level (1.1e-3)
        np.testing.assert_allclose(c.vz - base.vz, ref.vz - base.vz, rtol=3e-3, atol=1e-12)
    for mode, a in (("Heave", a3), ("Pitch", a5)):
        body = forced_body(hc, forward_speed=u, motion=ForcedMotion(mode, a, w, phase=0.4), tau0=tau0)
        h = 1e-6
        dzdt = (body(t + h).z - body(t - h).z) / (2 * h)
        vz = body(t).vz
        np.testing.assert_allclose(dzdt, vz, rtol=0, atol=1e-6 * np.abs(vz).max())


def test_zero_amplitude_and_too_few_planes_are_refused():
    """No impedance −F̂/η̂ for η̂ = 0: an InputError that names the amplitude, before any march;
    fewer than four planes alias the second harmonic onto the first (n = 3: e^{−3iωτ_k} = 1)."""
    with pytest.raises(InputError, match=r"amplitude must be a finite nonzero number.*got 0"):
        ForcedMotion("Heave", 0.0, 5.0)
    with pytest.raises(InputError, match=r"omega must be a finite number > 0"):
        ForcedMotion("Pitch", 0.01, 0.0)
    with pytest.raises(InputError, match=r"one of \('Heave', 'Pitch'\); got 'Roll'"):
        ForcedMotion("Roll", 0.01, 5.0)
    hull = Hull.wigley(length=2.0, beam=0.1, draft=0.125)
    with pytest.raises(InputError, match=r"amplitude must be a finite nonzero"):
        forced_coefficients(hull, forward_speed=4.4, omega=6.6, amplitudes=(0.0, 0.01))
    with pytest.raises(InputError, match=r"n_planes must be an integer ≥ 4.*got 3"):
        march_forced(hull, ForcedMotion("Heave", 0.001, 6.6), forward_speed=4.4, n_planes=3)


# the prismatic semicircle: R 0.1 m, ω²R/g = 0.5, U 3.5 m/s (Fn 0.56, τ 2.5), ωt up to 8
R, NU, U_PRISM, WT_MAX = 0.1, 0.5, 3.5, 8.0


@pytest.fixture(scope="module")
def prism():
    w = math.sqrt(NU * G / R)
    hull = Hull.prismatic(
        section="semicircle", beam=2 * R, draft=R, length=U_PRISM * WT_MAX / w, n_stations=3, n_points=200
    )
    fc = forced_coefficients(
        hull, forward_speed=U_PRISM, omega=w, amplitudes=(0.02 * R, 0.002), rho=RHO, g=G, n_stations=9
    )
    return hull, w, fc


def test_prismatic_semicircle_heave_is_the_exact_started_2d_problem(prism):
    """A prism has no steady flow (U·n1 = 0): each plane is the 2D heave of a half-immersed circle
    started from rest as the bow passes, t = (x_bow − x)/U. Station by station, ωt = 1 … 8, a33
    and b33 from the forced nonlinear march against the exact started problem: within 2.5 % of the
    frequency-domain values (measured 1.2 % and 0.63 %; at ω²R/g = 1 up to ωt = 12, 0.41 % and
    0.60 %). Measured before the defaults were chosen (ω²R/g = 1, U = 1 m/s): with the pressure's
    time fit over the default ± 8 % of t instead of ± 0.2 rad of the motion, a33 was 13 % low and
    b33 11 % at ωt 13; with the free surface 4 m wide instead of 8 m (the rule of march_nonlinear)
    the long waves of the start came back (4.6 % at ωt 13, ± 15 % at 2 m)."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "oracles"))
    from started_2d import started_heave

    _, w, fc = prism
    t = (fc.x.max() - fc.x) / U_PRISM
    late = t > 0
    a_ex, b_ex = started_heave(w, np.append(t[late], 200.0 / w), radius=R, rho=RHO, g=G)
    a_w, b_w = a_ex[-1], b_ex[-1]  # the frequency-domain values (the started problem at ωt = 200)
    np.testing.assert_allclose(fc.section_added_mass[0][late], a_ex[:-1], rtol=0, atol=0.025 * a_w)
    np.testing.assert_allclose(fc.section_damping[0][late], b_ex[:-1], rtol=0, atol=0.025 * b_w)


def test_prismatic_semicircle_pitch_is_the_linear_theory(prism):
    """Forced pitch of the prism: the heave force per metre of δz = −x η5 moving at
    −x η̇5 + U η5 against the linear 2.5D theory's sections of the same prism, whose pitch body
    condition is −iω x n3 + U n3 (radiation.py) — the sign of the pitch and of its U η5 term.
    Stations past ωt = 1 (at the bow the linear theory puts its leading-edge force on the first
    station): within 3 % of the largest |f̂| (measured 1.7 %; heave against the linear theory 1.3 %)."""
    hull, w, fc = prism
    ds = solve(
        hull,
        forward_speed=U_PRISM,
        omega=[w],
        theory="2.5d-linear",
        dofs=("Heave", "Pitch"),
        keep_sections=True,
    )
    sec = ds.sel(influenced_dof="Heave", radiating_dof="Pitch").isel(omega=0)
    xl = sec.x.values
    lin = -(w**2) * sec.section_added_mass.values + 1j * w * sec.section_radiation_damping.values  # −f̂/η̂5
    t = (fc.x.max() - fc.x) / U_PRISM
    sel = w * t > 1.0
    ours = -fc.section_force[1]
    ref = np.interp(fc.x, xl, lin.real) + 1j * np.interp(fc.x, xl, lin.imag)
    scale = np.abs(ref[sel]).max()
    assert np.abs(ours[sel] - ref[sel]).max() < 0.03 * scale


def test_first_harmonic_is_independent_of_the_amplitude_with_a_steady_flow():
    """A Wigley hull (L 2 m, B/L 0.05, T 0.125 m) at Fn 1 and level trim, ω√(L/g) = 3 (τ 4.3):
    its nonlinear steady flow has a bow wave (the interaction is present). Heave 0.05 T and 0.1 T,
    pitch 0.5° and 1°: each column of Z within 2 % (heave) and 5 % (pitch) of its largest entry
    (measured 0.45 % and 3.6 %: A35 −1.27 / −1.20 kg m, the rest within 1.6 %). The first harmonic's
    own error is O(a²) — the mean and the second harmonic cancel exactly — but the march's jet cuts
    and regridding fall at other instants in each plane, a noise ∝ 1/a: at 0.02 T A33 was 7 % off
    (4.39 against 4.10 kg), at 0.01 T on the default vessel 20 %."""
    hull = Hull.wigley(length=2.0, beam=0.1, draft=0.125)
    u, w = math.sqrt(G * 2.0), 3.0 * math.sqrt(G / 2.0)
    runs = [
        forced_coefficients(
            hull,
            forward_speed=u,
            omega=w,
            amplitudes=(k * 0.05 * 0.125, k * math.radians(0.5)),
            rho=RHO,
            g=G,
            n_stations=21,
        )
        for k in (1, 2)
    ]
    z1, z2 = runs[0].impedance, runs[1].impedance
    rel = np.abs(z1 - z2).max(axis=0) / np.abs(z2).max(axis=0)
    assert rel[0] < 0.02 and rel[1] < 0.05, rel
