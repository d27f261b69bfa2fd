"""∂φ/∂t at fixed points for a cross-plane contour that moves and deforms (the 2D+t steady flow).

In the 2D+t picture of the steady flow each cross-plane x = const sees the hull's section move
through it: with t = (x_bow − x)/U the contour point P(σ, x) (σ a label along the contour) moves
with V = dP/dt = −U ∂P/∂x and the potential satisfies ∂φ/∂n = V·n =: V_n on it. The pressure of
the linear theory is p = −ρ ∂φ/∂t, the derivative at a *fixed* point of the plane. Its boundary
condition on the moving contour follows from differentiating ∂φ/∂n = V_n along the moving point:

    ∂φ_t/∂n = dV_n/dt − (V·∇)∇φ·n − ∇φ·dn/dt,        dn/dt = −(n·∂V/∂s) t,

(s the arc length, t = ∂P/∂s the unit tangent, n = (t_z, −t_y) into the fluid). Differentiating
the panel fluxes in time — dV_n/dt alone — misses the two other terms (the boundary moving
through the field's gradient, and the turning normal); they vanish for a thin strut, which is
why that formulation passed the thin-hull tests, but not for a section of finite beam: on a
V-prism at trim V_n is constant on the faces, so dV_n/dt = 0 and that pressure vanished with g.

The second derivatives are not computed. With Laplace's equation H_nn = −∂²φ/∂s² + κ V_n and
H_sn = ∂V_n/∂s + κ φ_s (κ the curvature, ∂t/∂s = κ n) the condition becomes

    ∂φ_t/∂n = Ḋ + ∂(V_n φ_s)/∂s − κ V_n²,        Ḋ = dV_n/dt − V_s ∂V_n/∂s,

where Ḋ is the rate of V_n following a point that moves normal to the contour (invariant to how
the contour is labelled). At the waterline point, though, φ_s grows like r^(π/(2α) − 1) (α the
fluid angle there; 0.44 for a 20° V) and at a V keel like r^(π/(π+2β) − 1), so ∂(V_n φ_s)/∂s is not
integrable and the boundary-value problem for φ_t cannot be solved as it stands: φ_t itself is
singular there like ∇φ (the corner moves through the field).

This module removes the singular part exactly. For any *conformal* velocity field W (W_y + iW_z an
analytic function of y + iz), W·∇φ is harmonic, so χ = φ_t + W·∇φ is harmonic too. seakeep takes
a vertical translation plus a dilation about the keel,

    W(y, z) = (0, w₀) + a (y − y_k, z − z_k),

(symmetric in y, so χ has the symmetry of φ; far away W·∇φ keeps the dipole form that the
cross-plane closure assumes) with w₀ and a chosen so that W moves the keel and the waterline
point as the contour does: V_n − W·n = 0 there. The condition for χ is (V' = V − W, labelled
so that it has no tangential part)

    ∂χ/∂n = Ḋ_W + ∂(V'_n φ_s)/∂s − κ V'_n V_n + a V_n,      Ḋ_W = dV_n/dt + (W_s − V_s) ∂V_n/∂s,

where V'_n vanishes at both singular points, so every term is integrable; the surface value is
χ = −g ζ + W·∇φ (linear dynamic condition φ_t = −g ζ on z = 0); and on the hull

    φ_t = χ − W·∇φ = χ − W_n V_n − W_s φ_s.

The singular part of the pressure at the waterline point, −W·∇φ, is carried in closed form
(up to the constant-panel φ_s); nothing singular is differenced. For a prism at trim (a contour
in pure translation) W = V, V' = 0 and the body data are Ḋ = 0. The contour's own curvature
enters only through κ V'_n V_n.

``∂(V'_n φ_s)/∂s`` is taken in the form that integrates exactly over each panel: the difference of
V'_n φ_s between the panel's end nodes over its length, with V'_n φ_s = 0 at the two ends.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["ContourMotion", "PotentialRate", "potential_rate"]


@dataclass(frozen=True)
class ContourMotion:
    """A half-section contour (keel on the centreline → waterline point) and its motion.

    Attributes
    ----------
    y, z
        (N + 1,) node coordinates [m], the first on the centreline (the keel), the last the
        waterline point.
    vy, vz
        (N + 1,) node velocities [m/s] (−U ∂P/∂x for the 2D+t steady flow).
    dvn_dt
        (N,) the rate of the panels' normal velocity V_n following the nodes [m/s²], turning
        normals included.
    """

    y: np.ndarray
    z: np.ndarray
    vy: np.ndarray
    vz: np.ndarray
    dvn_dt: np.ndarray


@dataclass(frozen=True)
class PotentialRate:
    """∂φ/∂t on the hull and the harmonic χ = φ_t + W·∇φ behind it.

    Attributes
    ----------
    hull
        (N,) φ_t at the hull panels' midpoints [m²/s²].
    chi_body, chi_fs, chi_fs_dphidz, chi_dipole
        χ on the hull panels, on the surface panels, its ∂/∂z there and its far-field dipole:
        with its body flux ``chi_flux``, what Green's representation needs to evaluate χ in the
        field (:meth:`~seakeep.hydro.twofive.cross.CrossSection.influence`).
    chi_flux
        (N,) ∂χ/∂N on the hull panels.
    field
        (a, c, d) of the conformal field W = a (y, z) + c G, G = ζ/(ζ² + d²).
    tangential_velocity
        (N,) φ_s on the hull panels (their means), the part of ∇φ there besides V_n.
    """

    hull: np.ndarray
    chi_body: np.ndarray
    chi_flux: np.ndarray
    chi_fs: np.ndarray
    chi_fs_dphidz: np.ndarray
    chi_dipole: float
    field: tuple
    tangential_velocity: np.ndarray

    def velocity(self, y, z):
        """W at points (y, z) [m/s]: ``(W_y, W_z)``."""
        wy, wz, _ = _field(np.asarray(y, float) + 1j * np.asarray(z, float), *self.field)
        return wy, wz


def _field(zeta, a, c, d):
    """W = a (y, z) + c (Re G, Im G), G = ζ/(ζ² + d²), at complex points ζ = y + iz; and Re ∂F/∂ζ."""
    g = zeta / (zeta * zeta + d * d)
    dg = (d * d - zeta * zeta) / (zeta * zeta + d * d) ** 2
    return a * zeta.real + c * g.real, a * zeta.imag + c * g.imag, a + c * dg.real


def _conformal_field(m: ContourMotion, ny_wl: float, nz_wl: float):
    """(a, c, d) of W = a (y, z) + c G that moves the keel and the waterline point normally as the
    contour does, V_n = W·n there. Both parts are tangent to z = 0 (F real on the real axis) and
    symmetric in y; the dilation about the waterline's centre is the self-similar growth of a
    wedge (c = 0 for a V-prism at trim), and G, whose pole (0, −d) lies inside the section
    (d = min(T/2, b)), adds the outward waterline motion of a section that is not a wedge."""
    depth = -float(m.z[0])
    b = float(m.y[-1])
    if depth <= 0 or b <= 0:
        return 0.0, 0.0, 1.0
    d = min(0.5 * depth, b)
    keel = complex(0.0, -depth)
    wl = complex(b, 0.0)
    wy_k, wz_k, _ = _field(np.array([keel]), 0.0, 1.0, d)
    wy_w, wz_w, _ = _field(np.array([wl]), 0.0, 1.0, d)
    # rows: W_z at the keel; W·n at the waterline point; columns: a, c
    mat = np.array([[-depth, wz_k[0]], [b * ny_wl, wy_w[0] * ny_wl + wz_w[0] * nz_wl]])
    rhs = np.array([m.vz[0], m.vy[-1] * ny_wl + m.vz[-1] * nz_wl])
    if abs(np.linalg.det(mat)) <= 1e-12 * np.abs(mat).max() ** 2:
        return float(-m.vz[0] / depth), 0.0, d
    a, c = np.linalg.solve(mat, rhs)
    return float(a), float(c), d


def _panel_tangential_derivative(phi, ln, fs_phi, fs_offset):
    """φ_s on each hull panel as its mean over the panel, (φ(end) − φ(start)) / ℓ, from nodal values:
    interior nodes interpolated linearly between the panels' midpoints, the keel node extrapolated,
    and the waterline node given the free-surface potential there (φ is continuous at the
    waterline point; the surface values are the march's Dirichlet data, smooth there). Where φ_s
    is singular — at the waterline point, like r^(π/(2α) − 1) — the panel mean stays exact while a
    difference of midpoint values does not: on a 20° wedge ∫ W_s φ_s ds came out 3.4 % low with
    np.gradient and within 0.3 % this way (24 panels)."""
    n = phi.size
    if n < 2:
        return np.zeros_like(phi)
    nodes = np.empty(n + 1)
    gap = 0.5 * (ln[:-1] + ln[1:])
    nodes[1:-1] = phi[:-1] + (phi[1:] - phi[:-1]) * (0.5 * ln[:-1]) / gap
    nodes[0] = phi[0] - (phi[1] - phi[0]) * (0.5 * ln[0]) / gap[0]
    if fs_phi.size >= 2:
        d0, d1 = float(fs_offset[0]), float(fs_offset[1])
        nodes[-1] = fs_phi[0] - (fs_phi[1] - fs_phi[0]) * d0 / (d1 - d0)
    else:
        nodes[-1] = phi[-1]
    return np.diff(nodes) / ln


def potential_rate(section, motion: ContourMotion, body_potential, fs_potential, fs_rate) -> PotentialRate:
    """φ_t on the hull panels of a moving contour, from the harmonic χ = φ_t + W·∇φ.

    Parameters
    ----------
    section
        The factorised :class:`~seakeep.hydro.twofive.cross.CrossSection` of the contour (symmetric).
    motion
        :class:`ContourMotion` of its nodes.
    body_potential
        (N,) φ on the hull panels.
    fs_potential
        (Nf,) φ on the free-surface panels (z = 0).
    fs_rate
        (Nf,) φ_t on the free-surface panels: −g ζ by the linear dynamic condition.

    Returns
    -------
    PotentialRate
        ``.hull``: (N,) ∂φ/∂t at the hull panels' midpoints [m²/s²]; the linear pressure is −ρ
        times it.
    """
    cs = section
    y, z = np.asarray(motion.y, float), np.asarray(motion.z, float)
    ln = cs.body_length
    ty, tz = np.diff(y) / ln, np.diff(z) / ln
    ny, nz = cs.normal_y, cs.normal_z
    vy = 0.5 * (motion.vy[:-1] + motion.vy[1:])
    vz = 0.5 * (motion.vz[:-1] + motion.vz[1:])
    vn = vy * ny + vz * nz
    vs = vy * ty + vz * tz
    s_mid = np.cumsum(ln) - 0.5 * ln
    n = ln.size
    grad = (lambda f: np.gradient(f, s_mid)) if n >= 2 else (lambda f: np.zeros_like(f))
    dvn_ds = grad(vn)
    kappa = -grad(np.unwrap(np.arctan2(tz, ty)))  # ∂t/∂s = κ n with n right of t

    a, c, d = _conformal_field(motion, ny[-1], nz[-1])
    wy, wz, dw = _field(cs.body_y + 1j * cs.body_z, a, c, d)
    wn, ws = wy * ny + wz * nz, wy * ty + wz * tz
    vpn = vn - wn  # V'_n at the panel midpoints

    phi = np.asarray(body_potential, float)
    fy = cs.fs_y
    fphi = np.asarray(fs_potential, float)
    phi_s = _panel_tangential_derivative(phi, ln, fphi, fy - y[-1])
    # V'_n φ_s at the nodes: interior nodes from the two panels beside them; 0 at both ends,
    # where W moves the contour as it moves (V'_n = 0)
    g_nodes = np.zeros(n + 1)
    if n >= 2:
        nny, nnz = ny[:-1] + ny[1:], nz[:-1] + nz[1:]
        nn = np.hypot(nny, nnz)
        nny, nnz = nny / nn, nnz / nn
        wy_n, wz_n, _ = _field(y[1:-1] + 1j * z[1:-1], a, c, d)
        vpn_nodes = (motion.vy[1:-1] - wy_n) * nny + (motion.vz[1:-1] - wz_n) * nnz
        phi_s_nodes = np.diff(phi) / np.diff(s_mid)
        g_nodes[1:-1] = vpn_nodes * phi_s_nodes
    d_g = np.diff(g_nodes) / ln

    d_w = np.asarray(motion.dvn_dt, float) + (ws - vs) * dvn_ds
    chi_flux = d_w + d_g - kappa * vpn * vn + dw * vn

    fphi_y = np.gradient(fphi, fy) if fy.size >= 2 else np.zeros_like(fphi)
    w_fy, _, _ = _field(fy + 0j, a, c, d)  # W is tangent to z = 0: W·∇φ = W_y ∂φ/∂y there
    chi_fs = np.asarray(fs_rate, float) + w_fy * fphi_y

    chi, chi_dz, amp = cs.solve_with_dipole(chi_flux[:, None], chi_fs[:, None])
    return PotentialRate(
        hull=chi[:, 0] - wn * vn - ws * phi_s,
        chi_body=chi[:, 0],
        chi_flux=chi_flux,
        chi_fs=chi_fs,
        chi_fs_dphidz=chi_dz[:, 0],
        chi_dipole=float(amp[0]),
        field=(a, c, d),
        tangential_velocity=phi_s,
    )
