"""The exact started 2D radiation problem of a half-immersed circle (heave), from Ursell's multipoles.

A section at rest until t = 0 and then heaving with velocity v(t) = iω e^{iωt} feels, per metre,
F(t) = −a∞ v̇ − ∫₀ᵗ K(τ) v(t − τ) dτ (Cummins), K(τ) = (2/π) ∫₀^∞ B(ω') cos ω'τ dω'. Written as
F = e^{iωt} [ω² a(t) − iω b(t)], the started coefficients are

    a(t) = a∞ − S(t)/ω,   b(t) = C(t),   C − iS = ∫₀ᵗ K(τ) e^{−iωτ} dτ,

which tend to the frequency-domain a(ω), b(ω) as t → ∞ (Ogilvie's relation) and start from the
impulsive a∞, b = 0. C and S are integrated in closed form over τ, leaving one integral over ω'
of B(ω') (Ursell's multipole damping, ``ursell_multipole.semicircle_coefficients``, splined on
430 frequencies up to ω'²R/g = 60) against sin/cos kernels, on a grid fine enough for the
longest t. a∞ is taken as a(ω) + S(∞)/ω (it agrees with ρπR²/2 to 2e-5).

It is the oracle of the 2.5D march of a prismatic hull: there t = (x_bow − x)/U.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy.interpolate import CubicSpline
from ursell_multipole import semicircle_coefficients


@lru_cache(maxsize=4)
def _ursell(radius, g):
    nu_c = np.concatenate([np.linspace(1e-4, 0.05, 30)[:-1], np.geomspace(0.05, 60.0, 400)])
    a_c, b_c = semicircle_coefficients("heave", nu_c, n_terms=60)
    return np.sqrt(nu_c * g / radius), a_c, b_c


def started_heave(omega, t, *, radius=1.0, rho=1025.0, g=9.81, n_omega=40_000):
    """(a(t), b(t)) [kg/m, kg/(m s)] of a half-immersed circle of ``radius`` heaving from t = 0
    at frequency ``omega`` [rad/s], at times ``t`` [s] (``n_omega`` quadrature points over ω',
    at least a hundred per period 2π/t of the kernels for t ≤ 50/ω)."""
    w_c, a_c, b_c = _ursell(float(radius), float(g))
    norm = rho * math.pi * radius**2 / 2
    damping = CubicSpline(np.concatenate([[0.0], w_c]), np.concatenate([[0.0], b_c * w_c * norm]))
    wp = np.linspace(0.0, w_c[-1], n_omega + 1)[1:]
    bw, dw = damping(wp), wp[1] - wp[0]

    def cs(tt):
        dm, dp = wp - omega, wp + omega
        with np.errstate(divide="ignore", invalid="ignore"):
            c1 = np.where(np.abs(dm) > 1e-12, np.sin(dm * tt) / dm, tt)
            s1 = np.where(np.abs(dm) > 1e-12, (1 - np.cos(dm * tt)) / dm, 0.0)
        c = (2 / math.pi) * np.sum(bw * 0.5 * (c1 + np.sin(dp * tt) / dp)) * dw
        s = (2 / math.pi) * np.sum(bw * 0.5 * ((1 - np.cos(dp * tt)) / dp - s1)) * dw
        return c, s

    a_w = float(CubicSpline(w_c, a_c * norm)(omega))
    a_inf = a_w + cs(400.0 / omega)[1] / omega
    out = np.array([cs(float(tt)) for tt in np.atleast_1d(t)])
    return a_inf - out[:, 1] / omega, out[:, 0]
