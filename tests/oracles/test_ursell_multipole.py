"""Tests of the Ursell multipole oracle itself, against facts that do not depend on it.

The oracle (``ursell_multipole.py``, next to this file) is loaded by path so that it imports under
any pytest import mode without touching ``sys.path``.  Checks, in order: the closed form of the
wave source against its defining principal-value integral and its far field; Green's reciprocity
(symmetric Galerkin matrix), the free-surface condition and Laplace's equation by finite
differences, and the body condition; convergence in ``n_terms``; the energy balance with the wave
amplitude measured in the far field; the analytic high- and low-frequency limits; the
Kramers-Kronig relation between added mass and damping; a least-squares solve against the
Galerkin solve; digitised curves from Vugts (1968).
"""

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad

_spec = importlib.util.spec_from_file_location(
    "ursell_multipole", Path(__file__).with_name("ursell_multipole.py")
)
um = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(um)

MODES = ("heave", "sway")


# ---------------------------------------------------------------- the wave source


@pytest.mark.parametrize("K", [0.05, 0.5, 3.0])
@pytest.mark.parametrize("x, y", [(0.0, 1.0), (0.6, 0.8), (0.98, 0.2), (-2.5, 0.5), (4.0, 1.5)])
def test_source_closed_form_is_the_principal_value_integral(K, x, y):
    # psi_1 = PV int_0^inf e^{-ky} cos(kx) / (k - K) dk, computed directly by quadrature.
    def f(k):
        return math.exp(-k * y) * math.cos(k * x)

    tol = dict(epsabs=1e-13, epsrel=1e-12)
    pv = quad(f, 0.0, 2.0 * K, weight="cauchy", wvar=K, limit=200, **tol)[0]
    pv += quad(lambda k: f(k) / (k - K), 2.0 * K, np.inf, limit=400, **tol)[0]
    (F1, _, _), _ = um._source_parts(K, np.array([y - 1j * x]))
    assert F1.real[0] == pytest.approx(pv, abs=1e-9, rel=1e-9)


@pytest.mark.parametrize("K", [0.05, 0.5, 3.0])
def test_source_far_field_is_an_outgoing_wave(K):
    # phi_s = psi_2 + i psi_1 -> pi exp(-K y - i K |x|): e^{+i omega t} waves leaving the body.
    for x in (2.0e3 / K, -2.0e3 / K - 0.37):
        for y in (0.0, 0.4 / K):
            (F1, _, _), (F2, _, _) = um._source_parts(K, np.array([y - 1j * x]))
            phi_s = F2.real[0] + 1j * F1.real[0]
            assert abs(phi_s - np.pi * np.exp(-K * y - 1j * K * abs(x))) < 1e-5


# ---------------------------------------------------------------- the boundary-value problem


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("nu", [0.1, 1.0, 3.0])
def test_galerkin_matrix_is_symmetric(mode, nu):
    # Green's theorem: int_S (phi_i dphi_j/dn - phi_j dphi_i/dn) = 0 exactly when every basis
    # function satisfies Laplace, the free-surface and the radiation conditions.
    A, _ = um._galerkin_system(mode, nu, 40)
    assert np.max(np.abs(A - A.T)) < 1e-11 * np.max(np.abs(A))


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("nu", [0.1, 1.0, 3.0])
def test_free_surface_condition_and_laplace_by_finite_differences(mode, nu):
    h = 1e-3
    x = np.array([1.05, 1.5, 3.0, 8.0, -1.2, -4.0])
    ys = np.arange(5) * h
    phi = np.array([um.radiation_potential(mode, nu, x, np.full_like(x, yy)) for yy in ys])
    dphi_dy = (-25 * phi[0] + 48 * phi[1] - 36 * phi[2] + 16 * phi[3] - 3 * phi[4]) / (12 * h)
    # K phi + dphi/dy = 0 on y = 0 (y downward), K = nu with R = 1
    assert np.max(np.abs(nu * phi[0] + dphi_dy)) < 1e-7 * max(1.0, np.max(np.abs(dphi_dy)))
    # Laplace at interior points
    px, py = np.array([0.3, 1.2, -2.0]), np.array([1.2, 0.6, 0.9])

    def p(dx, dy):
        return um.radiation_potential(mode, nu, px + dx, py + dy)

    h = 1e-3  # 5-point stencil: truncation ~ h^2 |phi_xxxx| / 12, rounding ~ 1e-16 |phi| / h^2
    lap = (p(h, 0) + p(-h, 0) + p(0, h) + p(0, -h) - 4 * p(0, 0)) / h**2
    assert np.max(np.abs(lap)) < 1e-4 * np.max(np.abs(p(0, 0)))


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("nu", [0.5, 2.0])
def test_body_condition_is_met_and_improves_with_n_terms(mode, nu):
    # dphi/dr = n on r = 1, by one-sided differences off the body.  The waterline singularity
    # limits the pointwise convergence (about n_terms^-1.6 in L2), not that of the forces.
    th = np.linspace(-np.pi / 2, np.pi / 2, 801)[1:-1]
    n = np.cos(th) if mode == "heave" else np.sin(th)
    h = 1e-4
    residual = []
    for n_terms in (10, 40):
        ph = [
            um.radiation_potential(
                mode, nu, (1 + k * h) * np.sin(th), (1 + k * h) * np.cos(th), n_terms=n_terms
            )
            for k in range(5)
        ]
        d = (-25 * ph[0] + 48 * ph[1] - 36 * ph[2] + 16 * ph[3] - 3 * ph[4]) / (12 * h)
        residual.append(np.sqrt(np.trapezoid(np.abs(d - n) ** 2, th) / np.trapezoid(n**2, th)))
    assert residual[1] < 2e-3
    assert residual[1] < residual[0] / 5


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("nu", [0.05, 0.5, 2.0, 3.0])
def test_converged_in_n_terms(mode, nu):
    a30, b30 = um.semicircle_coefficients(mode, nu, n_terms=30)
    a60, b60 = um.semicircle_coefficients(mode, nu, n_terms=60)
    assert abs(a60 - a30) < 1e-6 and abs(b60 - b30) < 1e-6
    # and the default (40) against many more terms, relative to the value
    a, b = um.semicircle_coefficients(mode, nu)
    a_ref, b_ref = um.semicircle_coefficients(mode, nu, n_terms=240)
    assert abs(a - a_ref) < 1e-5 * abs(a_ref) and abs(b - b_ref) < 1e-5 * abs(b_ref)


@pytest.mark.parametrize("mode", MODES)
def test_quadrature_is_converged(mode):
    for nu in (0.05, 3.0):
        I1 = um._solve(mode, nu, 40)[1]
        I2 = um._solve(mode, nu, 40, n_quad=600)[1]
        assert abs(I1 - I2) < 1e-12


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("nu", [0.05, 0.3, 1.0, 2.0, 3.0])
def test_energy_balance_with_far_field_wave(mode, nu):
    # Mean power in (1/2) b_dim |U|^2 = flux of both radiated waves rho g^2 |zeta|^2 / (2 omega);
    # in the oracle's units b = 2 |zeta/xi|^2 / (pi nu^2).  The wave is measured in the far field
    # of the potential: |zeta/xi| = nu |phi/(U R)| on y = 0 (zeta = -(i omega/g) phi, U = i omega xi).
    _, b = um.semicircle_coefficients(mode, nu)
    X = 1e4 / nu
    phi = um.radiation_potential(mode, nu, np.array([X, -X]), np.zeros(2))
    amp = nu * np.abs(phi)
    assert amp[0] == pytest.approx(amp[1], rel=1e-7)
    assert amp[0] == pytest.approx(um.wave_amplitude_ratio(mode, nu), rel=1e-7)
    assert b == pytest.approx(2 * amp[0] ** 2 / (np.pi * nu**2), rel=1e-6)
    # the phase advances outward: phi(X + dx) = phi(X) e^{-i K dx}
    dx = 0.3
    phi2 = um.radiation_potential(mode, nu, np.array([X + dx]), np.zeros(1))[0]
    assert phi2 == pytest.approx(phi[0] * np.exp(-1j * nu * dx), abs=1e-7 * abs(phi[0]))


# ---------------------------------------------------------------- limits


def _richardson(nus, values):
    """Extrapolate v(nu) = v_inf + c1/nu + c2/nu^2 from three frequencies."""
    M = np.column_stack([np.ones(3), 1 / np.asarray(nus), 1 / np.asarray(nus) ** 2])
    return np.linalg.solve(M, values)[0]


def test_high_frequency_limits():
    # phi = 0 on the free surface as nu -> inf: heave a -> 1 (the full circle's rho pi R^2, halved),
    # sway a -> (2 rho R^2 / pi) / (rho pi R^2 / 2) = 4 / pi^2.  Damping -> 0.
    nus = np.array([50.0, 100.0, 200.0])
    for mode, a_inf, n_terms in (("heave", 1.0, 80), ("sway", 4 / np.pi**2, 320)):
        a, b = um.semicircle_coefficients(mode, nus, n_terms=n_terms)
        assert _richardson(nus, a) == pytest.approx(a_inf, abs=2e-4)
        assert abs(a[-1] - a_inf) < 0.01
        _, b_all = um.semicircle_coefficients(mode, [3.0, 10.0, 25.0, *nus], n_terms=n_terms)
        assert np.all(np.diff(b_all) < 0) and b_all[-1] < 1e-4


def test_low_frequency_heave():
    # A source of flux 2 R U: |zeta/xi| ~ 2 nu, b -> 8/pi; the added mass diverges like
    # -(8/pi^2) ln nu (2-D heave has no finite zero-frequency added mass).
    nus = np.array([1e-5, 1e-4, 1e-3])
    a, b = um.semicircle_coefficients("heave", nus)
    amp = um.wave_amplitude_ratio("heave", nus)
    assert b[0] == pytest.approx(8 / np.pi, rel=1e-3)
    assert amp[0] / nus[0] == pytest.approx(2.0, rel=1e-3)
    # the approach is O(nu ln nu): (8/pi - b) / (nu ln(1/nu)) is nearly the same each decade
    ratio = (8 / np.pi - b) / (nus * np.log(1 / nus))
    assert np.all(ratio > 0) and np.ptp(ratio) < 0.1 * ratio.mean()
    g = a + 8 / np.pi**2 * np.log(nus)
    assert abs(g[0] - g[1]) < 0.01 and abs(g[1] - g[2]) < 0.05  # while a changes by 1.87 per decade
    # the trend over the working range: a falls from the log divergence to its minimum near
    # nu ~ 0.8 and rises toward 1; b falls monotonically from 8/pi
    nu = np.array([1e-4, 1e-3, 0.01, 0.05, 0.1, 0.3, 0.5, 1.0, 2.0, 3.0])
    a, b = um.semicircle_coefficients("heave", nu)
    assert np.all(np.diff(b) < 0) and np.all(b < 8 / np.pi)
    i = int(np.argmin(a))
    assert 0.5 <= nu[i] <= 1.0 and np.all(np.diff(a[: i + 1]) < 0) and np.all(np.diff(a[i:]) > 0)


def test_low_frequency_sway():
    # nu -> 0: rigid lid, the double-body circle: a -> 1; the dipole of moment U R^2 radiates
    # |zeta/xi| ~ pi nu^2, so b ~ 2 pi nu^2.
    nus = np.array([1e-4, 1e-3])
    a, b = um.semicircle_coefficients("sway", nus)
    amp = um.wave_amplitude_ratio("sway", nus)
    assert a[0] == pytest.approx(1.0, abs=5e-4)
    assert b[0] / nus[0] ** 2 == pytest.approx(2 * np.pi, rel=1e-4)
    assert amp[0] / nus[0] ** 2 == pytest.approx(np.pi, rel=1e-4)
    assert abs(a[0] - 1) < abs(a[1] - 1)


@pytest.mark.parametrize("mode, a_inf", [("heave", 1.0), ("sway", 4 / np.pi**2)])
def test_kramers_kronig(mode, a_inf):
    # Causality of the radiation force: with W = omega sqrt(R/g) (nu = W^2),
    # a(W) - a(inf) = (2/pi) PV int_0^inf b(W') W' / (W'^2 - W^2) dW'.
    # Quadrature to W' = 12 (nu = 144), a power-law tail beyond; the pole by subtraction.
    x, w = np.polynomial.legendre.leggauss(8)
    edges = np.concatenate([np.linspace(0, 3, 13), np.linspace(3, 12, 10)[1:]])
    Wq = np.concatenate([0.5 * (e1 - e0) * x + 0.5 * (e1 + e0) for e0, e1 in zip(edges, edges[1:])])
    wq = np.concatenate([0.5 * (e1 - e0) * w for e0, e1 in zip(edges, edges[1:])])
    bq = um.semicircle_coefficients(mode, Wq**2, n_terms=60)[1]
    Wm = edges[-1]
    b_end = um.semicircle_coefficients(mode, np.array([0.9 * Wm, Wm]) ** 2, n_terms=60)[1]
    p = math.log(b_end[0] / b_end[1]) / math.log(1 / 0.9)  # b ~ W^-p beyond Wm
    for W0 in (0.4, 1.0, 1.5):
        a0, b0 = um.semicircle_coefficients(mode, W0 * W0)
        pv = np.sum(wq * (bq * Wq - b0 * W0) / (Wq**2 - W0**2))
        pv += b0 * W0 * math.log((Wm - W0) / (Wm + W0)) / (2 * W0)
        pv += b_end[1] * (1 / p + W0**2 / (Wm**2 * (p + 2)))
        assert a0 - a_inf == pytest.approx(2 / np.pi * pv, abs=1e-6)


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("nu", [0.1, 1.0, 3.0])
def test_least_squares_collocation_agrees(mode, nu):
    # Ursell's own way: satisfy the body condition in the least-squares sense (here the normal
    # velocity at Gauss points) and integrate the pressure; converges to the same values.
    xg, wg = np.polynomial.legendre.leggauss(600)
    th, wg = (xg + 1) * np.pi / 4, wg * np.pi / 4
    vals, ders = um._basis(mode, nu, np.exp(-1j * th), 160)
    n = np.cos(th) if mode == "heave" else np.sin(th)
    s = np.sqrt(wg)[:, None]
    c = np.linalg.lstsq(ders * s, n * s[:, 0], rcond=None)[0]
    integral = 2 * np.sum(wg * (vals @ c) * n)
    a, b = um.semicircle_coefficients(mode, nu)
    assert -2 / np.pi * integral.real == pytest.approx(a, abs=3e-6)
    assert 2 / np.pi * integral.imag == pytest.approx(b, abs=3e-6)


# ---------------------------------------------------------------- published curves

# Vugts (1968), "The hydrodynamic coefficients for swaying, heaving and rolling cylinders in a free
# surface", Int. Shipbuilding Progress 15, 251-276: the theoretical curves for the semicircle, as
# digitised from his figures by R. Castro (public repository rodpcastro/rodpcastro.github.io,
# content/posts/0011_bem_irregular_frequency/files/references/{a,b}{xx,zz}_analytical.csv).
# Columns: W = omega sqrt(R/g), then a (Vugts' normalisation) or b * W.  These are digitised
# plots, not tables: the points below are taken where the curves are not steep, and compared to
# 0.015 (about 1 % of the plotted range), the reading precision of such curves.
VUGTS_DIGITISED = [
    ("sway", "a", 0.4722735674676525, 1.2962451172167089),
    ("sway", "a", 0.883086876155268, 0.5599004600135191),
    ("sway", "a", 1.0674676524953788, 0.3146277120758034),
    ("sway", "bW", 0.821758223884845, 0.7331296361914829),
    ("sway", "bW", 1.0094539096490873, 0.7430569674297562),
    ("heave", "a", 0.7056440807732798, 0.6459948320413438),
    ("heave", "a", 1.0103239544454017, 0.6072351421188631),
    ("heave", "a", 1.4055435926882953, 0.7235142118863052),
    ("heave", "bW", 0.512835853366692, 0.6172631349940172),
    ("heave", "bW", 1.022952246274339, 0.3755419496200525),
]


@pytest.mark.parametrize("mode, what, W, value", VUGTS_DIGITISED)
def test_vugts_1968_curves(mode, what, W, value):
    a, b = um.semicircle_coefficients(mode, W * W)
    assert (a if what == "a" else b * W) == pytest.approx(value, abs=0.015)


# ---------------------------------------------------------------- interface


def test_shapes_and_errors():
    a, b = um.semicircle_coefficients("heave", [[0.5, 1.0], [2.0, 3.0]])
    assert a.shape == b.shape == (2, 2)
    a1, b1 = um.semicircle_coefficients("heave", 2.0)
    assert np.ndim(a1) == 0 and a1 == a[1, 0] and b1 == b[1, 0]
    assert um.wave_amplitude_ratio("sway", np.array([0.5, 1.0])).shape == (2,)
    assert np.ndim(um.wave_amplitude_ratio("sway", 0.5)) == 0
    for bad in (
        dict(mode="roll", nu_R=1.0),
        dict(mode="heave", nu_R=0.0),
        dict(mode="heave", nu_R=-1.0),
        dict(mode="heave", nu_R=np.nan),
        dict(mode="sway", nu_R=1.0, n_terms=0),
    ):
        with pytest.raises(ValueError):
            um.semicircle_coefficients(**bad)
    with pytest.raises(ValueError):
        um.radiation_potential("heave", 1.0, 0.5, 0.5)  # inside the body
