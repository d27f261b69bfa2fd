"""Steady–unsteady interaction in one cross-plane: particular solutions and the control surface
(Faltinsen & Zhao 1991, eqs. 2.13–2.18).

The body condition of the unsteady potential, ∂Φ_j/∂N = iω n_j + m_j (2.13), carries second
derivatives of the steady potential φs in m_j (2.14), which are unreliable on the hull (at
corners, and where the free surface meets a hull that is not wall-sided). The paper removes
them from the hull with particular solutions Φ_pj (2.15), harmonic in the cross-plane, whose
normal derivative on the hull is the φs part of m_j — in the vessel frame (x forward, y port,
z up, pitch bow down), for the in-plane displacement α_j of mode j,

    Φ_pj = −α_j · ∇φs:   sway −φs_y,  heave −φs_z,  roll −y φs_z + z φs_y,
                         pitch x φs_z, yaw −x φs_y,

so that ψ_j = Φ_j − Φ_pj satisfies ∂ψ_j/∂N = iω n_j + M_j on the hull (M the uniform stream's
part, U m_j of the linear theory). Green's identity for Φ_pj over the region Ω_c enclosed by the
hull S_B and a control surface S_c in the fluid (2.17), subtracted from that for Φ_j (2.16),
gives (2.18): the unknowns on the hull are ψ_j, those on the free surface ∂Φ_j/∂N as before, and
S_c contributes the known term

    ∫_{S_c} [Φ_p ∂ln r/∂N − ln r ∂Φ_p/∂N] ds        (N into Ω_c),

added to the right-hand side of the cross-plane problem (``CrossSection.solve(extra=...)``). The
second derivatives of φs are needed on S_c only, away from the hull.

The control surface here is an arc of a circle centred on the centreline, from the waterline
point (b, z_c) to the centreline a depth ``depth`` below the keel — no corners, and with its
mirror image a smooth closed curve round the section (the seed: "it is important that S_c does
not contain parts with a high curvature"). The circle through both points has its centre at
height z_c − h, h = (H² − b²)/(2H), H = z_c − z_keel + depth, which needs H > b.
"""

from __future__ import annotations

import math

import numpy as np

from seakeep.errors import InputError
from seakeep.hydro.twofive.cross import ln_panel

__all__ = ["control_surface", "control_surface_term", "particular_solutions"]


def control_surface(contact, keel_z: float, *, depth: float, n_panels: int = 32, body=None):
    """Nodes (y, z) of the control surface S_c: a circular arc from the waterline point to the
    centreline ``depth`` below the keel, ordered so that Ω_c (the side of the hull) is on the
    right of each panel (its normal into Ω_c, as Green's identity over Ω_c wants).

    Parameters
    ----------
    contact
        (b, z_c): the waterline point [m].
    keel_z
        z of the keel [m].
    depth
        How far below the keel S_c crosses the centreline [m] > 0.
    n_panels
        Panels on the arc (equal angles).
    body
        Optional (y, z) body nodes, checked to lie inside the circle.

    Raises
    ------
    InputError
        When the circle cannot pass through both points (H ≤ b: a section much wider than deep
        needs a larger ``depth``) or does not enclose the body.
    """
    b, zc = float(contact[0]), float(contact[1])
    if not (math.isfinite(depth) and depth > 0):
        raise InputError(f"depth of the control surface must be > 0 m; got {depth!r}.")
    big_h = zc - keel_z + depth
    if big_h <= b:
        raise InputError(
            f"a control surface from the waterline point (b = {b:.4g} m) to {depth:.4g} m below the keel "
            f"cannot be a circle centred on the centreline: need depth > {b - (zc - keel_z):.4g} m."
        )
    h = (big_h**2 - b**2) / (2 * big_h)
    zo = zc - h
    r = big_h - h
    a0 = math.atan2(h, b)  # angle of the waterline point seen from the centre, above the horizontal
    ang = np.linspace(a0, -0.5 * math.pi, n_panels + 1)
    y = r * np.cos(ang)
    z = zo + r * np.sin(ang)
    y[-1] = 0.0
    if body is not None:
        by, bz = np.asarray(body[0], float), np.asarray(body[1], float)
        if np.any(np.hypot(by, bz - zo) > r * (1 + 1e-9)):
            raise InputError(
                f"the control surface of depth {depth:.4g} m cuts the hull; give a larger depth."
            )
    # from the waterline point down to the centreline, the centre (and the hull) is on the right
    return y, z


def control_surface_term(py, pz, sc_y, sc_z, phi_p, dphi_p, *, sign: float):
    """The known term ∫_{S_c}[Φ_p ∂ln r/∂N − ln r ∂Φ_p/∂N] ds at collocation points (F,), with the
    mirror image of S_c (symmetry ``sign``: +1 symmetric, −1 antisymmetric problems).

    ``phi_p``, ``dphi_p`` (Nc, K): Φ_p and ∂Φ_p/∂N (N into Ω_c) at the S_c panels' midpoints.
    Returns (F, K) — the ``extra`` of :meth:`seakeep.hydro.twofive.cross.CrossSection.solve`.
    """
    ay, az, ey, ez = sc_y[:-1], sc_z[:-1], sc_y[1:], sc_z[1:]
    px, qz = np.asarray(py, float)[:, None], np.asarray(pz, float)[:, None]
    s1, d1 = ln_panel(px, qz, ay[None], az[None], ey[None], ez[None])
    s2, d2 = ln_panel(px, qz, -ey[None], ez[None], -ay[None], az[None])  # the mirror image, normals kept
    return (d1 + sign * d2) @ phi_p - (s1 + sign * s2) @ dphi_p


def particular_solutions(grad, hess, y, z, x: float, normal=None):
    """Φ_pj and, with unit normals, ∂Φ_pj/∂N at points, from ∇φs (P, 2) and ∇∇φs (P, 2, 2).

    Returns arrays (P, 5) over (sway, heave, roll, pitch, yaw); the normal derivative is
    −N·∇(α_j·∇φs) = −N·[(∇∇φs) α_j + (∇α_j)ᵀ ∇φs].
    """
    gy, gz = grad[:, 0], grad[:, 1]
    y = np.asarray(y, float)
    z = np.asarray(z, float)
    phi = np.stack([-gy, -gz, -y * gz + z * gy, x * gz, -x * gy], axis=-1)
    if normal is None:
        return phi, None
    ny, nz = normal
    hyy, hyz, hzz = hess[:, 0, 0], hess[:, 0, 1], hess[:, 1, 1]
    dny = -(ny * hyy + nz * hyz)  # −∂_N φs_y
    dnz = -(ny * hyz + nz * hzz)  # −∂_N φs_z
    roll = (gy * nz - gz * ny) + y * dnz - z * dny
    dphi = np.stack([dny, dnz, roll, -x * dnz, x * dny], axis=-1)
    return phi, dphi
