"""Kramers–Kronig consistency of added mass and damping (a causality check on hydro data).

For a causal linear radiation force the added mass follows from the damping (Kotik & Mangulis
1962; Ogilvie 1964):

    A(ω) − A∞ = (2/π) PV ∫₀^∞ [B(ω') − B∞] / (ω'² − ω²) dω',

with B∞ the high-frequency damping (not zero with forward speed). On data known only over a band
[ω₁, ω_N] the damping is held at B(ω₁) below the band and at B∞ = B(ω_N) above it, and A∞ is
the mean difference, so the residual is a diagnostic, not a pass/fail test: it grows with what
the band leaves out.
"""

from __future__ import annotations

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError

xr = lazy.module("xarray")
integrate = lazy.module("scipy.integrate")

__all__ = ["kramers_kronig_added_mass", "kramers_kronig_residual"]


def kramers_kronig_added_mass(omega, damping, *, damping_inf=None):
    """A(ω) − A∞ from B over the band, by the principal-value integral above.

    Parameters
    ----------
    omega
        (W,) frequencies, increasing, > 0 [rad/s].
    damping
        (W, ...) damping on them.
    damping_inf
        B∞ (default: the damping at the highest frequency).

    Returns
    -------
    numpy.ndarray
        (W, ...) A(ω) − A∞.
    """
    w = np.asarray(omega, dtype=float)
    b = np.asarray(damping, dtype=float)
    if w.ndim != 1 or w.size < 4 or np.any(np.diff(w) <= 0) or w[0] <= 0:
        raise InputError("omega must be increasing, positive and have at least 4 frequencies.")
    binf = b[-1] if damping_inf is None else np.asarray(damping_inf, dtype=float)
    db = b - binf
    slope = np.gradient(db, w, axis=0)
    lo, hi = w[0], w[-1]
    shape = (-1,) + (1,) * (db.ndim - 1)
    out = np.empty_like(db)
    for i, wi in enumerate(w):
        den = (w**2 - wi**2).reshape(shape)
        safe = np.where(den == 0, 1.0, den)
        f = np.where(den == 0, slope[i] / (2 * wi), (db - db[i]) / safe)  # smooth part, limit at w' = w
        smooth = integrate.trapezoid(f, w, axis=0)
        # below the band the damping is held at its first value: ∫_0^lo (ΔB(lo) − ΔB_i)/(x² − w²) dx
        below = 0.0 if i == 0 else (db[0] - db[i]) * np.log(abs(lo - wi) / (lo + wi)) / (2 * wi)
        # singular part over [0, hi]: PV ∫ dx/(x² − w²) = (1/2w) ln|(hi − w)/(hi + w)|
        # (infinite at w = hi: the last point is meaningless, the integral being truncated there)
        sing = np.log(max(abs(hi - wi), 1e-12 * wi) / (hi + wi)) / (2 * wi)
        out[i] = 2 / np.pi * (smooth + below + db[i] * sing)
    return out


def kramers_kronig_residual(ds: xr.Dataset) -> xr.DataArray:
    """Relative Kramers–Kronig residual of every entry of a hydro dataset.

    A − A_KK is fitted, over the interior frequencies, by A∞ − C∞/ω²: with forward speed the added
    mass carries a speed-dependent stiffness C∞ that grows like 1/ω² at low frequency (STF's
    (U/ω²) B⁰ terms; the 2.5D pitch potential's U Φ[n3]) and is not part of the causal memory.
    The residual is the rms misfit divided by the entry's largest |A|. Dims (influenced_dof,
    radiating_dof); the fitted A∞ and C∞ are attached as coordinates ``added_mass_inf`` and
    ``stiffness_inf``.
    """
    w = ds["omega"].values
    a = ds["added_mass"].values
    akk = kramers_kronig_added_mass(w, ds["radiation_damping"].values)
    diff = (a - akk)[1:-1]
    wi = w[1:-1]
    basis = np.stack([np.ones_like(wi), -1.0 / wi**2], axis=1)  # A∞, C∞
    n = a.shape[1]
    flat = diff.reshape(wi.size, -1)
    coef, *_ = np.linalg.lstsq(basis, flat, rcond=None)
    fit = basis @ coef
    scale = np.maximum(np.abs(a).max(axis=0), 1e-300).reshape(-1)
    res = np.sqrt(((flat - fit) ** 2).mean(axis=0)) / scale
    dims = ("influenced_dof", "radiating_dof")
    out = xr.DataArray(
        res.reshape(n, n),
        dims=dims,
        coords={"influenced_dof": ds["influenced_dof"].values, "radiating_dof": ds["radiating_dof"].values},
        name="kramers_kronig_residual",
    )
    out = out.assign_coords(
        added_mass_inf=(dims, coef[0].reshape(n, n)), stiffness_inf=(dims, coef[1].reshape(n, n))
    )
    return out
