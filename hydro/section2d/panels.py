"""Closed-form integrals of the 2D Rankine kernel ln r over straight panels (shared by the 2D
section solver and the 2.5D cross-plane problem)."""

from __future__ import annotations

import numpy as np

__all__ = ["ln_integral", "angle_gradient"]


def ln_integral(px, pz, ax, az, bx, bz):
    """∫ ln|x − ξ| ds over segments A→B for field points x = (px, pz), and its gradient in x.

    Returns ``(value, grad_y, grad_z, theta)``; theta is the angle the panel subtends at x,
    signed like the field point's offset v along the panel normal (t_z, −t_y) (right of A→B),
    so that the normal component of the gradient is theta and, at a panel's own midpoint, ±π
    (the jump: principal values drop it). Shapes broadcast (field (..., F, 1) against panels
    (..., 1, P)).

    In panel coordinates (u along the panel from A, v along its normal, length ℓ):
    ∫₀^ℓ ln√((s − u)² + v²) ds = (ℓ − u) ln r_B + u ln r_A − ℓ + v θ, and the gradient
    ∫ (x − ξ)/r² ds has components ln(r_A/r_B) along the panel and θ along its normal.
    """
    tx, tz = bx - ax, bz - az
    ell = np.hypot(tx, tz)
    tx, tz = tx / ell, tz / ell
    nx, nz = tz, -tx
    dx, dz = px - ax, pz - az
    u = dx * tx + dz * tz
    v = dx * nx + dz * nz
    ra2 = u * u + v * v
    rb2 = (u - ell) ** 2 + v * v
    with np.errstate(divide="ignore", invalid="ignore"):
        la = np.where(ra2 > 0, 0.5 * np.log(ra2), 0.0)
        lb = np.where(rb2 > 0, 0.5 * np.log(rb2), 0.0)
    theta = np.arctan2(v * ell, v * v - u * (ell - u))
    val = (ell - u) * lb + u * la - ell + v * theta
    gu = la - lb
    return val, gu * tx + theta * nx, gu * tz + theta * nz, theta


def angle_gradient(px, pz, ax, az, bx, bz):
    """Gradient in x of the angle ``theta`` of :func:`ln_integral` — the velocity of a
    constant-strength dipole panel, that of two point vortices at its ends.

    ∇θ = ((A − x)_z / r_A² − (B − x)_z / r_B²,  (B − x)_y / r_B² − (A − x)_y / r_A²); finite on the
    panel's own line except at its ends, so it serves collocation at midpoints of zero-thickness
    (double-layer) panels. Broadcasts like :func:`ln_integral`.
    """
    ay_, az_ = ax - px, az - pz
    by_, bz_ = bx - px, bz - pz
    ra2 = ay_ * ay_ + az_ * az_
    rb2 = by_ * by_ + bz_ * bz_
    return az_ / ra2 - bz_ / rb2, by_ / rb2 - ay_ / ra2
