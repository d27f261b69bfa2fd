"""Discrete pieces of the interaction march (:mod:`seakeep.hydro.twofive.interaction_march`): the
grid, the y-derivatives on the free-surface panels and the integrals over one station's hull contour.

Vessel frame (x forward, y port, z up); the contour runs from the keel to the waterline point,
its normals N point into the fluid (as in :class:`~seakeep.hydro.twofive.cross.CrossSection`).
"""

from __future__ import annotations

import math

import numpy as np

from seakeep.errors import InputError
from seakeep.hydro.twofive.grid import MarchGeometry, MarchSettings, SurfaceGrid, surface_and_steps
from seakeep.hydro.twofive.validity import longest_valid_wave

__all__ = [
    "interaction_grid",
    "surface_derivatives",
    "hull_integrals",
    "node_values",
    "steady_gradient",
    "vertical_velocity_flux",
]


def surface_derivatives(y):
    """First and second y-derivative matrices D, D2 (N, N) on points y (N,) ≥ 3, increasing:
    3-point Lagrange, central inside, one-sided at the ends (D second order, D2 first order on
    uneven points) [1/m, 1/m²]."""
    y = np.asarray(y, float)
    n = y.size
    if n < 3 or np.any(np.diff(y) <= 0):
        raise InputError(f"surface_derivatives needs at least 3 increasing points; got {n}.")
    d1, d2 = np.zeros((n, n)), np.zeros((n, n))
    for i in range(n):
        st = min(max(i - 1, 0), n - 3)
        nodes = y[st : st + 3]
        for a in range(3):
            others = [nodes[b] for b in range(3) if b != a]
            den = np.prod([nodes[a] - o for o in others])
            d1[i, st + a] = ((y[i] - others[0]) + (y[i] - others[1])) / den
            d2[i, st + a] = 2.0 / den
    return d1, d2


def hull_integrals(cs, px, psi, dpsi_n, body_s, flux_s) -> dict:
    """Per row k = n2, n3, n4, divided by ρ (both sides): ∮n_k ψ dl, ∮n_k ∇φs·∇ψ dl, the Leibniz
    term ∮[n_k ∇ψ·∂P/∂x + ψ ∂(n_k dl)/∂x / dl] dl — d/dx∮n_k ψ dl minus ∮n_k ∂ψ/∂x dl at fixed
    points, for node-following panels P(x, σ) — and ∮n_k (φs_y, φs_z) dl; "particular": a function
    (x, symmetric) → Φ_pj on the hull (Nb, M) from ∇φs = φs_s t + φs_N N (t keel → waterline).
    ``px`` (∂y/∂x, ∂z/∂x) at the N + 1 nodes; the tangential part of the Leibniz term is summed by
    parts, so that ψ, not its gradient, enters at the waterline point."""
    ln, ny, nz, by, bz = cs.body_length, cs.normal_y, cs.normal_z, cs.body_y, cs.body_z
    s = np.cumsum(ln) - 0.5 * ln
    ty, tz = -nz, ny
    dphis, gy, gz = steady_gradient(cs, body_s, flux_s)
    conv = dphis[:, None, None] * np.gradient(psi, s, axis=0) + flux_s[:, None, None] * dpsi_n
    pxm, pzm = 0.5 * (px[0][:-1] + px[0][1:]), 0.5 * (px[1][:-1] + px[1][1:])
    d3, d2 = -np.diff(px[0]), np.diff(px[1])  # ∂x(n3 dl), ∂x(n2 dl)
    d4 = pxm * nz * ln + by * d3 - pzm * ny * ln - bz * d2
    rows = (ny, nz, by * nz - bz * ny)
    out = {"rows": rows, "h_psi": [], "convective": [], "leibniz": [], "steady": []}
    normal_px = dpsi_n * (ny * pxm + nz * pzm)[:, None, None]
    for nk, dk in zip(rows, (d2, d3, d4)):
        wr = 2 * ln * nk
        f = node_values(nk * (ty * pxm + tz * pzm))
        tang = 2 * (f[-1] * psi[-1] - f[0] * psi[0] - np.einsum("n,nwm->wm", np.diff(f), psi))
        lz = tang + np.einsum("n,nwm->wm", wr, normal_px) + np.einsum("n,nwm->wm", 2 * dk, psi)
        out["h_psi"].append(np.einsum("n,nwm->wm", wr, psi))
        out["convective"].append(np.einsum("n,nwm->wm", wr, conv))
        out["leibniz"].append(lz)
        out["steady"].append((wr @ gy, wr @ gz))

    def particular(xk, symmetric):
        if symmetric:  # heave −φs_z, pitch x φs_z; sway −φs_y, roll −y φs_z + z φs_y, yaw −x φs_y
            return np.stack([-gz, xk * gz], -1)
        return np.stack([-gy, -by * gz + bz * gy, -xk * gy], -1)

    out["particular"] = particular
    return out


def _along(v, s, parity):
    """d v/ds at the panel midpoints s (N,): np.gradient, with the mirror image of the keel panel
    (at −s0, value ``parity`` · v0) as the left neighbour — the steady flow is even in y, so its
    potential and φs_z are even along the contour through the keel, φs_y is odd."""
    if s.size < 2:
        return np.zeros_like(v)
    return np.gradient(np.concatenate([[parity * v[0]], v]), np.concatenate([[-s[0]], s]))[1:]


def steady_gradient(cs, body_s, flux_s):
    """The steady flow's tangential derivative φs_s and its gradient (φs_y, φs_z) on the hull
    panels (N,) from the panel potentials φs and fluxes ∂φs/∂N [m/s]: ∇φs = φs_s t + φs_N N,
    t = (−N_z, N_y) from the keel (on the centreline) to the waterline point."""
    ln, ny, nz = cs.body_length, cs.normal_y, cs.normal_z
    dphis = _along(body_s, np.cumsum(ln) - 0.5 * ln, 1.0)
    return dphis, dphis * -nz + flux_s * ny, dphis * ny + flux_s * nz


def vertical_velocity_flux(cs, body_s, flux_s):
    """∂(φs_z)/∂N on the hull panels (N,) [1/s]: the normal derivative of the steady flow's
    vertical velocity — the hull data of the harmonic Φ_p3 = −φs_z (heave; pitch x φs_z), from
    the tangential derivatives of ∇φs along the contour. With t = (t_y, t_z) and the 2D Hessian
    traceless (φs_zz = −φs_yy), ∂s φs_y = t_y φs_yy + t_z φs_yz and ∂s φs_z = t_y φs_yz − t_z φs_yy,
    so φs_yy = t_y ∂sφs_y − t_z ∂sφs_z, φs_yz = t_z ∂sφs_y + t_y ∂sφs_z and
    ∂N φs_z = N_y φs_yz − N_z φs_yy."""
    ln, ny, nz = cs.body_length, cs.normal_y, cs.normal_z
    s = np.cumsum(ln) - 0.5 * ln
    _, gy, gz = steady_gradient(cs, body_s, flux_s)
    ty, tz = -nz, ny
    sgy, sgz = _along(gy, s, -1.0), _along(gz, s, 1.0)
    pyy, pyz = ty * sgy - tz * sgz, tz * sgy + ty * sgz
    return ny * pyz - nz * pyy


def node_values(v):
    """Values at the N + 1 nodes from N panel values: neighbours averaged, the ends extrapolated."""
    if v.size < 2:
        return np.concatenate([v, v])
    mid = 0.5 * (v[:-1] + v[1:])
    return np.concatenate([[1.5 * v[0] - 0.5 * v[1]], mid, [1.5 * v[-1] - 0.5 * v[-2]]])


def interaction_grid(geom: MarchGeometry, w, u, g, settings: MarchSettings) -> SurfaceGrid:
    """Surface and steps for both marches: the wider of the radiation and steady widths, the smaller
    of their panel limits (λ(ω_max)/12, λs/24, λs = 2πU²/g) and steps (L/80, 0.4 U/ω_max)."""
    lam_s = 2 * math.pi * u * u / g
    t_max = geom.length / u
    width = max(
        8 * geom.beam, 1.5 * longest_valid_wave(w, u, g), 2 * lam_s, 4 * math.sqrt(g * geom.beam) * t_max
    )
    return surface_and_steps(
        settings,
        geom.span,
        g=g,
        u=u,
        width=width,
        hmax=min(2 * math.pi * g / w.max() ** 2 / 12, lam_s / 24),
        dx_limits=(geom.length / 80, 0.4 * u / w.max()),
    )
