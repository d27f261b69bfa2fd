r"""Ursell's multipole solution for a heaving or swaying half-immersed circular cylinder.

An independent test oracle (numpy/scipy only): the linear 2-D radiation problem for a circular
cylinder of radius R whose centre lies in the mean free surface of deep water.

References
----------
* F. Ursell (1949), "On the heaving motion of a circular cylinder on the surface of a fluid",
  Q. J. Mech. Appl. Math. 2, 218-231 -- the wave source plus the symmetric wave-free
  multipoles used here for heave.
* F. Ursell (1949), "On the rolling motion of cylinders in the surface of a fluid",
  Q. J. Mech. Appl. Math. 2, 335-353 -- the antisymmetric expansion (wave dipole plus
  antisymmetric wave-free multipoles) used here for sway.
* J. H. Vugts (1968), "The hydrodynamic coefficients for swaying, heaving and rolling cylinders
  in a free surface", Int. Shipbuilding Progress 15, 251-276 -- the normalisation of (a, b).

Nothing here is copied from another program; the formulas below were derived for this file.

Set-up and conventions
----------------------
Lengths are scaled by R (so R = 1 below).  Ursell's axes: x horizontal, y vertically *down*,
the fluid in y > 0, the body r < 1, polar angle theta measured from the downward vertical
(x = r sin(theta), y = r cos(theta)); the wetted surface is r = 1, |theta| < pi/2.  Time
dependence Re[phi e^{+i omega t}], K = omega^2/g, nu = K R.  phi satisfies

    Laplace in y > 0,    K phi + d(phi)/dy = 0 on y = 0 (|x| > 1),
    d(phi)/dr = U n(theta) on r = 1,   n = cos(theta) (heave, U along +y), sin(theta) (sway),
    phi ~ A_{+-} exp(-K y - i K |x|) as |x| -> infinity (outgoing waves),

with U the complex velocity amplitude (U = i omega xi for a displacement amplitude xi).

Every function used is the real part of an analytic function of w = y - i x = r e^{-i theta}
(for F analytic, d/dr Re F = Re[F'(w) e^{-i theta}]).

*Wave source* (heave).  psi_2 = pi e^{-Ky} cos(Kx) = Re[pi e^{-Kw}] and
psi_1 = PV int_0^inf e^{-ky} cos(kx)/(k - K) dk both satisfy the free-surface condition
(psi_1 with a logarithmic source at the origin, psi_1 ~ -log r).  For real w > 0 the integral is
-e^{-Kw} Ei(Kw); its continuation into Re w > 0 is psi_1 = Re F_1, F_1 = -e^{-Kw} Ei(Kw)
(principal branch of Ei, scipy.special.expi), with F_1' = -K F_1 - 1/w.  Since
Ei(Kw) -> -i pi sgn(x) as |x| -> inf, psi_1 -> -pi e^{-Ky} sin(K|x|), so the outgoing source is

    phi_s = psi_2 + i psi_1  ->  pi exp(-K y - i K |x|).

*Wave dipole* (sway): phi_d = d(phi_s)/dx, i.e. Re[-i F'] of each part, -> -i K sgn(x) pi exp(...).

*Wave-free multipoles* (real, no far field).  Substituting into the free-surface condition,
written on theta = +-pi/2 as K phi - (1/r) d(phi)/d(theta) = 0, gives for m = 1, 2, ...

    heave (even in x):  cos(2m theta)/r^{2m}     + K/(2m-1) cos((2m-1) theta)/r^{2m-1}
                        = Re[w^{-2m} + K/(2m-1) w^{-(2m-1)}],
    sway  (odd in x):   sin((2m+1) theta)/r^{2m+1} + K/(2m) sin(2m theta)/r^{2m}
                        = Im[w^{-(2m+1)} + K/(2m) w^{-2m}].

The potential is phi = U [c_0 phi_{s or d} + sum_{m=1}^{n_terms} c_m phi_m].  Each term satisfies
Laplace, the free-surface and the radiation conditions exactly; the body condition fixes the
complex c_j.  It is imposed in the Galerkin (weighted-residual) sense on the wetted surface:

    sum_j c_j int_S phi_i d(phi_j)/dn dS = int_S phi_i n dS,      i = 0..n_terms,

no complex conjugate.  By Green's theorem the matrix is symmetric for functions that all satisfy
the free-surface and radiation conditions (a check used by the tests), and the resulting force
is stationary, so its error is quadratic in the error of phi.  Ursell himself collocated (least
squares) the stream function; both converge to the same values, but the Galerkin force converges
faster: the flow has a weak r^2 log r singularity at the waterline, so the multipole
coefficients decay only algebraically, and the forces here converge like n_terms^-4 (from
n_terms = 40 to 320, a and b change by < 1e-7 absolute, < 3e-7 relative, for 0.05 <= nu <= 3).
Larger nu needs more terms (the multipoles must resolve a free-surface layer of thickness ~ 1/nu).

*Forces.*  The pressure is -rho i omega phi, so the force along the motion is
F = i omega rho R^2 I U with I = int_{-pi/2}^{pi/2} phi-hat n dtheta (phi = U R phi-hat).
Writing F = -(i omega m_a + b) U,

    a = m_a / (rho pi R^2/2) = -(2/pi) Re I,     b = b_dim / (rho omega pi R^2/2) = (2/pi) Im I.

*Radiated wave.*  The elevation is zeta = -(i omega/g) phi on y = 0, so per unit motion
amplitude, on either side,

    |zeta_a/xi_a| = pi nu |c_0| (heave),      |zeta_a/xi_a| = pi nu^2 |c_0| (sway),

and the energy balance b_dim = rho g^2 |zeta_a/xi_a|^2/omega^3 reads b = 2 |zeta_a/xi_a|^2/(pi nu^2).

Limits (used by the tests): nu -> inf (phi = 0 on y = 0): heave a -> 1, sway a -> 4/pi^2
(m_a -> 2 rho R^2/pi).  nu -> 0: heave |zeta/xi| ~ 2 nu, b -> 8/pi, a ~ -(8/pi^2) ln nu;
sway a -> 1 (the double-body circle), |zeta/xi| ~ pi nu^2, b ~ 2 pi nu^2.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.special import expi

__all__ = ["semicircle_coefficients", "wave_amplitude_ratio", "radiation_potential"]

_MODES = ("heave", "sway")
_NU_MAX = 300.0  # exp(K) in e^{-Kw} Ei(Kw) stays far from overflow


def _check(mode: str, nu: float, n_terms: int) -> None:
    if mode not in _MODES:
        raise ValueError(f"mode must be 'heave' or 'sway', got {mode!r}")
    if not (np.isfinite(nu) and 0.0 < nu <= _NU_MAX):
        raise ValueError(f"nu_R must be in (0, {_NU_MAX:g}], got {nu!r}")
    if int(n_terms) != n_terms or n_terms < 1:
        raise ValueError(f"n_terms must be a positive integer, got {n_terms!r}")


def _source_parts(K: float, w: np.ndarray):
    """F_2 = pi e^{-Kw} and F_1 = -e^{-Kw} Ei(Kw) with their first two w-derivatives."""
    e = np.exp(-K * w)
    F1 = -e * expi(K * w)
    F1p = -K * F1 - 1.0 / w
    F1pp = -K * F1p + 1.0 / w**2
    F2 = np.pi * e
    return (F1, F1p, F1pp), (F2, -K * F2, K * K * F2)


def _basis(mode: str, K: float, w: np.ndarray, n_terms: int):
    """Values (complex, shape w.shape + (n_terms+1,)) of the basis functions at w = y - i x, and
    their radial derivatives d/dr (same shape)."""
    w = np.asarray(w, dtype=complex)
    er = w / np.abs(w)  # e^{-i theta} = dw/dr
    (F1, F1p, F1pp), (F2, F2p, F2pp) = _source_parts(K, w)
    vals = np.empty(w.shape + (n_terms + 1,), dtype=complex)
    ders = np.empty_like(vals)
    m = np.arange(1, n_terms + 1)
    if mode == "heave":
        vals[..., 0] = F2.real + 1j * F1.real
        ders[..., 0] = (F2p * er).real + 1j * (F1p * er).real
        n = 2 * m  # Re[w^-n + K/(n-1) w^-(n-1)]
        part = np.real
    else:
        # dipole d/dx: d/dx Re F(w) = Re[-i F'(w)]
        vals[..., 0] = (-1j * F2p).real + 1j * (-1j * F1p).real
        ders[..., 0] = (-1j * F2pp * er).real + 1j * (-1j * F1pp * er).real
        n = 2 * m + 1  # Im[w^-n + K/(n-1) w^-(n-1)]
        part = np.imag
    # inverse powers w^-k, k = 0..n_max+1, by repeated multiplication (cheaper than complex pow)
    inv = np.broadcast_to((1.0 / w)[..., None], w.shape + (int(n[-1]) + 1,))
    pw = np.concatenate([np.ones(w.shape + (1,), dtype=complex), np.cumprod(inv, axis=-1)], axis=-1)
    f = pw[..., n] + (K / (n - 1)) * pw[..., n - 1]
    fp = -n * pw[..., n + 1] - K * pw[..., n]
    vals[..., 1:] = part(f)
    ders[..., 1:] = part(fp * er[..., None])
    return vals, ders


@lru_cache(maxsize=32)
def _gauss_quarter(n_quad: int):
    """Gauss-Legendre nodes and weights on theta in (0, pi/2); the other half by symmetry."""
    x, wq = np.polynomial.legendre.leggauss(n_quad)
    return (x + 1.0) * (np.pi / 4.0), wq * (np.pi / 4.0)


def _galerkin_system(mode: str, K: float, n_terms: int, n_quad: int | None = None):
    """Galerkin matrix A_ij = int_S phi_i dphi_j/dn dS, right side f_i = int_S phi_i n dS."""
    if n_quad is None:
        n_quad = 2 * n_terms + int(np.ceil(K)) + 64
    theta, wq = _gauss_quarter(int(n_quad))
    vals, ders = _basis(mode, K, np.exp(-1j * theta), n_terms)
    normal = np.cos(theta) if mode == "heave" else np.sin(theta)
    vw = vals * (2.0 * wq)[:, None]  # factor 2: both halves of the semicircle
    return vw.T @ ders, vw.T @ normal


def _solve(mode: str, nu: float, n_terms: int, n_quad: int | None = None):
    """Coefficients c_j and the force integral I = int phi-hat n dtheta."""
    _check(mode, nu, n_terms)
    A, f = _galerkin_system(mode, nu, int(n_terms), n_quad)
    c = np.linalg.solve(A, f)
    return c, f @ c


def _map(fun, nu_R):
    nu = np.asarray(nu_R, dtype=float)
    out = [fun(float(v)) for v in nu.ravel()]
    return out, nu.shape


def semicircle_coefficients(mode, nu_R, *, n_terms: int = 40):
    """Added mass and damping of a half-immersed circular cylinder (Ursell's multipoles).

    Parameters
    ----------
    mode : "heave" or "sway"
    nu_R : array-like, nu = omega^2 R / g (deep water), 0 < nu <= 300
    n_terms : number of wave-free multipoles (besides the wave source or dipole)

    Returns
    -------
    (a, b) : arrays shaped like ``nu_R`` (numpy scalars for a scalar), Vugts' normalisation
        a = added mass / (rho pi R^2 / 2),   b = damping / (rho omega pi R^2 / 2),
        per unit length, for the force along the motion.

    With the default n_terms = 40 the results are converged to ~1e-7 for nu <= 3; for
    nu >> 1 raise n_terms (heave needs few; sway about 2-4 nu for 1e-6).
    """
    out, shape = _map(lambda v: _solve(mode, v, n_terms)[1], nu_R)
    integral = np.array(out, dtype=complex).reshape(shape)
    return (-2.0 / np.pi) * integral.real, (2.0 / np.pi) * integral.imag


def wave_amplitude_ratio(mode, nu_R, *, n_terms: int = 40):
    """Far-field radiated wave amplitude per unit motion amplitude, |zeta_a / xi_a| (each side).

    Same parameters as :func:`semicircle_coefficients`; from the wave source (heave) or wave
    dipole (sway) coefficient: pi nu |c_0| and pi nu^2 |c_0| respectively.
    """

    def one(v):
        c, _ = _solve(mode, v, n_terms)
        return np.pi * v * abs(c[0]) * (1.0 if mode == "heave" else v)

    out, shape = _map(one, nu_R)
    return np.array(out, dtype=float).reshape(shape)[()]


def radiation_potential(mode, nu_R: float, x, y, *, n_terms: int = 40):
    """Complex radiation potential phi / (U R) at field points (x, y) in units of R.

    Ursell's axes: y is measured *downward* from the mean free surface, the fluid is y >= 0
    outside r = 1; U is the complex velocity amplitude of the body (along +y, i.e. downward,
    for heave; along +x for sway); time factor e^{+i omega t}.  For testing the oracle.
    """
    c, _ = _solve(mode, float(nu_R), n_terms)
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    w = y - 1j * x
    if np.any(np.abs(w) < 1.0 - 1e-12) or np.any(y < 0):
        raise ValueError("field points must lie in the fluid: y >= 0 and x^2 + y^2 >= 1")
    vals, _ = _basis(mode, float(nu_R), w, n_terms)
    return vals @ c
