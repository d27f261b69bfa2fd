"""Michell's (1898) thin-ship wave resistance integral.

For a hull of half-breadth y = f(x, z) on its centreplane, speed U, k0 = g/U²:

    R_w = (4 ρ g² / (π U²)) ∫_1^∞ |I(λ)|² λ² / √(λ² − 1) dλ,
    I(λ) = ∫∫ ∂f/∂x  e^{k0 λ² z}  e^{i k0 λ x} dx dz,

(the hull's centreplane source density ∝ U ∂f/∂x; the integral over λ sums the waves
travelling at angles θ = arccos(1/λ)). The λ-integral is taken with λ = cosh u (which removes
the inverse-square-root singularity) on a grid fine enough for the oscillation of I, up to
where e^{2 k0 λ² z_mean} has killed the integrand. f(x, z) comes from the hull's stations
(cubic splines along x, so ∂f/∂x is smooth); a transom (f ≠ 0 at the stern) enters through ∂f/∂x
like any other end, as Michell's integral assumes the flow is attached there.
"""

from __future__ import annotations

import math

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError
from seakeep.hydro.geometry.hull import Hull

interpolate = lazy.module("scipy.interpolate")

__all__ = ["michell_resistance", "slender_body_resistance", "wetted_surface"]


def _half_breadth_grid(hull: Hull, nz: int):
    wet = hull.calm
    xs = wet.x
    depth = max(s.draft for s in wet.sections)
    if depth <= 0:
        raise InputError(f"hull {hull.name!r} has no draft at the calm waterline.")
    z = -depth * (1 - np.cos(0.5 * np.pi * np.linspace(0, 1, nz))[::-1])  # dense near the surface
    z = np.unique(np.concatenate([z, [0.0, -depth]]))
    f = np.zeros((xs.size, z.size))
    for i, s in enumerate(wet.sections):
        if s.y.size >= 2:
            f[i] = np.where(z >= s.z[0], np.interp(z, s.z, s.y), 0.0)
    return xs, z, f


def wetted_surface(hull: Hull, *, nz: int = 60, nx: int = 400) -> float:
    """Wetted surface area S [m²] at the calm waterline, ∫∫ 2 √(1 + f_x² + f_z²) dx dz over the
    centreplane (the hull as a surface y = ±f(x, z); a transom's flat face is not included)."""
    xs, z, f = _half_breadth_grid(hull, nz)
    xf = np.linspace(xs[0], xs[-1], nx)
    spl = interpolate.CubicSpline(xs, f, axis=0)
    ff = spl(xf)
    fx = spl(xf, 1)
    fz = np.gradient(ff, z, axis=1)
    dens = 2 * np.sqrt(1 + fx**2 + fz**2) * (ff > 0)
    return float(np.trapezoid(np.trapezoid(dens, z, axis=1), xf))


def _wave_integral(hull, forward_speed, *, g, nx, nz, n_lambda, kernel):
    u = float(forward_speed)
    if not (math.isfinite(u) and u > 0):
        raise InputError(f"forward_speed must be > 0 m/s; got {forward_speed!r}.")
    xs, z, f = _half_breadth_grid(hull, nz)
    k0 = g / u**2
    xf = np.linspace(xs[0], xs[-1], nx)
    fx = interpolate.CubicSpline(xs, f, axis=0)(xf, 1)  # (nx, nz)
    depth = -z[0]
    # lambda up to where exp(2 k0 lambda^2 z) at a tenth of the draft is e^-40
    lam_max = math.sqrt(40.0 / (2 * k0 * 0.1 * depth)) + 1.0
    if kernel == "michell":
        t = np.linspace(0.0, math.acosh(lam_max), n_lambda)
        lam, weight = np.cosh(t), np.cosh(t) ** 2  # λ = cosh t: dλ λ²/√(λ² − 1) = λ² dt
    else:
        t = np.linspace(0.0, lam_max, n_lambda)
        lam, weight = t, t  # the slender-body kernel λ dλ
    total = np.zeros(lam.size)
    chunk = 200
    for i in range(0, lam.size, chunk):
        lc = lam[i : i + chunk]
        ez = np.exp(k0 * lc[:, None] ** 2 * z[None, :])  # (L, nz)
        ex = np.exp(1j * k0 * lc[:, None] * xf[None, :])  # (L, nx)
        inner = np.trapezoid(fx[None, :, :] * ez[:, None, :], z, axis=2)  # (L, nx)
        total[i : i + chunk] = np.abs(np.trapezoid(inner * ex, xf, axis=1)) ** 2
    return 4 * g**2 / (math.pi * u**2) * np.trapezoid(total * weight, t)


def michell_resistance(
    hull: Hull,
    forward_speed: float,
    *,
    rho: float = 1025.0,
    g: float = 9.81,
    nx: int = 800,
    nz: int = 60,
    n_lambda: int = 4000,
) -> float:
    """Michell's wave resistance R_w [N] of ``hull`` at speed U [m/s] (deep water).

    Parameters
    ----------
    hull
        The hull (thin: the theory linearises about the centreplane).
    forward_speed
        U [m/s] > 0.
    rho, g
        Density [kg/m³] and gravity [m/s²].
    nx, nz, n_lambda
        Quadrature points along the hull, over the draft and in λ.
    """
    return rho * _wave_integral(hull, forward_speed, g=g, nx=nx, nz=nz, n_lambda=n_lambda, kernel="michell")


def slender_body_resistance(
    hull: Hull,
    forward_speed: float,
    *,
    rho: float = 1025.0,
    g: float = 9.81,
    nx: int = 800,
    nz: int = 60,
    n_lambda: int = 4000,
) -> float:
    """The thin-ship resistance of the linear 2.5D (2D+t) theory, in closed form [N].

    In each cross-plane the thin hull is a line of sources of strength σ = −2U ∂f/∂x (its normal
    velocity, both sides) switched on as the plane passes, t = (x_bow − x)/U. The 2D linear
    free-surface Green function radiates, per frequency ω of σ(t), the elevation
    (ω/g)|∫ σ̃ e^{Kζ} dζ| to each side (K = ω²/g); the energy flux ρ g c_g ζ², summed over
    frequencies by Parseval, is the work per unit length: with ω = (g/U)λ it is

        R = (4 ρ g² / (π U²)) ∫_0^∞ |I(λ)|² λ dλ,

    Michell's integral with its kernel λ²/√(λ² − 1) replaced by λ from λ = 0 — the diverging waves
    only (the transverse ones, λ ≈ 1, are what the 2.5D theory neglects). It tends to Michell's
    value at high Froude number and is the oracle for the marched steady flow of a thin hull.
    """
    return rho * _wave_integral(hull, forward_speed, g=g, nx=nx, nz=nz, n_lambda=n_lambda, kernel="slender")
