"""The 2D section solver: limits, energy, symmetry, irregular frequencies, against an independent
multipole solution (tests/oracles/ursell_multipole.py) and the Green function's own properties."""

import math

import numpy as np
import pytest

from seakeep.hydro.section2d.greens import exp_e1, wave_part, wave_part_gradient
from seakeep.hydro.section2d.solver import solve_sections

RHO, G = 1025.0, 9.81


def semicircle(r=1.0, n=400):
    th = np.linspace(0, np.pi / 2, n)
    return r * np.sin(th), -r * np.cos(th)


def rectangle(b, t):
    return np.array([0.0, b / 2, b / 2]), np.array([-t, -t, 0.0])


# ----------------------------------------------------------------------------- the Green function
def test_exp_e1_against_scipy():
    from scipy.special import exp1

    rng = np.random.default_rng(3)
    w = -rng.random(20000) * 40 + 1j * rng.random(20000) * 40
    w = np.concatenate([w, -rng.random(200) * 30 + 0j])  # the negative real axis, limit from above
    ref = np.exp(w) * exp1(w)
    assert np.max(np.abs(exp_e1(w) - ref) / np.abs(ref)) < 5e-5


def test_green_function_is_harmonic_satisfies_the_free_surface_and_radiates():
    k, eta, zeta = 1.3, 0.3, -0.4

    def green(y, z):
        return (
            np.log(np.hypot(y - eta, z - zeta))
            + np.log(np.hypot(y - eta, z + zeta))
            + wave_part(k, y, z, eta, zeta)
        )

    y, z, h = 1.1, -0.7, 1e-3
    lap = (green(y + h, z) + green(y - h, z) + green(y, z + h) + green(y, z - h) - 4 * green(y, z)) / h**2
    assert abs(lap) < 1e-5 * abs(green(y, z)) / h**2 * h**2 * 10  # O(h^2) finite-difference residual
    d = 1e-6
    gz = (green(y, -d) - green(y, -3 * d)) / (2 * d)  # one-sided, at z ~ -2d
    assert abs(gz - k * green(y, -2 * d)) < 1e-4 * abs(green(y, 0.0))
    far = green(80.0, -0.2) / (2j * np.pi * np.exp(k * (-0.2 + zeta)) * np.exp(-1j * k * (80.0 - eta)))
    assert far == pytest.approx(1.0, abs=1e-3)  # an outgoing wave e^{i(wt - k|y|)}
    gy, gzz = wave_part_gradient(k, y, z, eta, zeta)
    e = 1e-6
    assert gy == pytest.approx(
        (wave_part(k, y + e, z, eta, zeta) - wave_part(k, y - e, z, eta, zeta)) / (2 * e), rel=1e-6
    )
    assert gzz == pytest.approx(
        (wave_part(k, y, z + e, eta, zeta) - wave_part(k, y, z - e, eta, zeta)) / (2 * e), rel=1e-6
    )


# ----------------------------------------------------------------------------- limits and energy
def _ursell():
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "oracles" / "ursell_multipole.py"
    spec = importlib.util.spec_from_file_location("ursell_multipole", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("mode, m", [("heave", 1), ("sway", 0)])
def test_semicircle_against_the_multipole_solution(mode, m):
    """Within 1 % of Ursell's multipole solution (our own, tests/oracles) over ω²R/g = 0.05 … 3."""
    u = _ursell()
    r = 1.0
    nu = np.geomspace(0.05, 3.0, 25)
    w = np.sqrt(nu * G / r)
    s = solve_sections([semicircle(r)], w, n_panels=48)
    a, b = u.semicircle_coefficients(mode, nu)
    norm = RHO * math.pi * r * r / 2
    np.testing.assert_allclose(s.added_mass[0, :, m, m] / norm, a, rtol=0.01)
    np.testing.assert_allclose(s.damping[0, :, m, m] / (norm * w), b, rtol=0.01)
    amp = u.wave_amplitude_ratio(mode, nu)
    np.testing.assert_allclose(s.wave_amplitude_ratio[0, :, m], amp, rtol=0.01)


def test_high_frequency_limits_semicircle():
    """Towards ω → ∞ the coefficients follow the multipole solution up to ω²R/g = 10, whose limits
    (tested in tests/oracles) are a33 → ρπR²/2, a22 → 2ρR²/π, b → 0; both rise towards them."""
    u = _ursell()
    nu = np.array([3.0, 5.0, 10.0])
    s = solve_sections([semicircle()], np.sqrt(nu * G), n_panels=48)
    norm = RHO * math.pi / 2
    for mode, m, limit in (("heave", 1, 1.0), ("sway", 0, 4 / math.pi**2)):
        a, _ = u.semicircle_coefficients(mode, nu)
        got = s.added_mass[0, :, m, m] / norm
        np.testing.assert_allclose(got, a, rtol=0.01)
        assert np.all(np.diff(got) > 0) and np.all(got < limit * 1.01)
    assert s.damping[0, -1, 1, 1] / (norm * math.sqrt(10 * G)) < 2e-3


@pytest.mark.parametrize(
    "contour",
    [semicircle(), rectangle(2.0, 1.0), rectangle(1.0, 1.0)],
    ids=["semicircle", "box B/T=2", "box B/T=1"],
)
def test_damping_equals_radiated_energy(contour):
    """b_jj = ρ g² |A|² / ω³ (power radiated to both sides), heave and sway."""
    b = 2 * contour[0].max()
    nu = np.array([0.1, 0.3, 0.6, 1.0, 1.5, 2.0])  # omega^2 (B/2) / g
    w = np.sqrt(nu * G / (b / 2))
    s = solve_sections([contour], w, n_panels=48)
    amp = s.wave_amplitude_ratio[0]
    for m in (0, 1):
        energy = RHO * G**2 * amp[:, m] ** 2 / w**3
        # 1 % of the value, or 0.1 % of the band's largest damping where the damping has died out
        np.testing.assert_allclose(s.damping[0, :, m, m], energy, rtol=0.01, atol=1e-3 * energy.max())


def test_symmetric_and_antisymmetric_modes_decouple_and_damping_is_positive():
    s = solve_sections([semicircle(), rectangle(3.0, 1.0)], np.linspace(0.5, 4.0, 12), n_panels=48)
    for c in (s.added_mass, s.damping):
        assert np.all(c[..., 1, 0] == 0) and np.all(c[..., 1, 2] == 0)
    diag = np.diagonal(s.damping, axis1=2, axis2=3)  # (S, W, 3)
    assert np.all(diag >= -1e-6 * np.abs(diag).max(axis=1, keepdims=True))
    # sway-roll added mass of the box is symmetric (reciprocity), to 2 % of the coupling's
    # natural scale sqrt(a22 a44); the discretisation error is O(1/n), largest at the corners.
    # (The damping coupling converges more slowly at the box's corners: docs/validation.md.
    # A semicircle about its centre has no roll coupling at all: n_roll = 0 on it.)
    c = s.added_mass[1]
    scale = np.sqrt(np.abs(c[..., 0, 0] * c[..., 2, 2]))
    assert np.all(np.abs(c[..., 0, 2] - c[..., 2, 0]) <= 0.02 * scale)
    assert np.all(np.abs(s.added_mass[0, :, 2, 2]) < 1e-6 * s.added_mass[0, :, 0, 0])


def test_no_spikes_at_irregular_frequencies_rectangle():
    """B/T = 2 up to ω²B/(2g) = 5: the lid removes the spike the plain source method has near
    ω²B/(2g) = (π/2) coth(π T/B) ≈ 1.71 (the first eigenvalue of the interior problem)."""
    b, t = 2.0, 1.0
    nu = np.linspace(0.5, 5.0, 91)
    w = np.sqrt(nu * 2 * G / b)

    def roughness(lid):
        s = solve_sections([rectangle(b, t)], w, n_panels=32, lid=lid)
        out = []
        for m in (0, 1):
            a = s.added_mass[0, :, m, m] / (RHO * b * t)
            # deviation from the cubic through the four neighbours: O(dnu^4) for a smooth curve
            out.append(np.abs(a[2:-2] - (-a[:-4] + 4 * a[1:-3] + 4 * a[3:-1] - a[4:]) / 6).max())
        return max(out), s

    smooth, s = roughness(True)
    spiky, _ = roughness(False)
    assert smooth < 1e-3
    assert spiky > 20 * smooth  # the check can see a spike
    assert np.all(s.damping[0, :, 1, 1] >= 0)


def test_convergence_with_panels():
    """The error against the multipole solution falls at least as 1/n: by >= 1.6x from 12 to 24
    and from 24 to 48 panels (a first-order method with the curvature-corrected self term)."""
    u = _ursell()
    nu = np.array([0.1, 0.5, 1.0, 2.0])
    w = np.sqrt(nu * G)
    norm = RHO * math.pi / 2
    for mode, m in (("heave", 1), ("sway", 0)):
        a, _ = u.semicircle_coefficients(mode, nu)
        err = [
            np.abs(solve_sections([semicircle()], w, n_panels=n).added_mass[0, :, m, m] / norm / a - 1).max()
            for n in (12, 24, 48)
        ]
        assert err[1] < err[0] / 1.6 and err[2] < err[1] / 1.6, err


def test_many_sections_and_frequencies_in_one_call_match_single_calls():
    cs = [semicircle(0.5), rectangle(1.0, 0.4), semicircle(0.8)]
    w = np.array([0.8, 2.0, 3.5])
    both = solve_sections(cs, w, n_panels=16)
    for i, c in enumerate(cs):
        one = solve_sections([c], w[1:2], n_panels=16)
        np.testing.assert_allclose(both.added_mass[i, 1], one.added_mass[0, 0], rtol=1e-10)


def test_zero_breadth_sections_are_marked_invalid():
    s = solve_sections([semicircle(), (np.zeros(3), np.array([-1.0, -0.5, 0.0]))], [1.0], n_panels=8)
    assert s.valid.tolist() == [True, False]
    assert np.all(s.added_mass[1] == 0) and np.all(s.length[1] == 0)
