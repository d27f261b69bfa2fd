"""The cross-plane boundary-value problem of the 2.5D theory (Faltinsen & Zhao 1991, eqs. 2.7, 2.16).

In a cross-section x = const the potential φ(y, z) is harmonic in the fluid below the free surface.
On the wetted body contour its normal derivative is given, on the free surface |y| < b its value
(the marching supplies it), and beyond |y| = b it is closed by the far-field dipole of the paper's
eqs. (2.8), (2.19):

    symmetric (steady, heave, pitch):  φ ≈ A z / (y² + z²),       ∂φ/∂z = A / y²   on z = 0,
    antisymmetric (sway, roll, yaw):   φ ≈ A z y / (y² + z²)²,    ∂φ/∂z = A / y³   on z = 0,

both vanishing on z = 0, so the far free surface only carries a known-shape flux A/yᵖ.

Green's second identity with G = ln r and N into the fluid, at a boundary point x:

    −π φ(x) = PV ∫ [φ ∂ln r/∂N − ln r ∂φ/∂N] ds        (body, free surface, far free surface)

with constant-strength straight panels and collocation at midpoints. Unknowns: φ on the body
panels, q = ∂φ/∂N on the free-surface panels (q = −∂φ/∂z) and A; the extra equation makes the
last free-surface panel's flux equal to the dipole's there. Port–starboard symmetry halves the
problem (mirror panels at −y with the sign of the symmetry).

A section of zero thickness (a plate on the centreplane) is a double layer instead: see
:class:`ThinSection`, which also carries the trailing vortex sheet.

The matrix depends on the geometry only: one LU factorisation serves every mode and frequency
(multiple right-hand sides), as the marching of :mod:`seakeep.hydro.twofive.radiation` needs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError
from seakeep.hydro.section2d.panels import angle_gradient, ln_integral

linalg = lazy.module("scipy.linalg")

__all__ = ["CrossSection", "ThinSection", "far_field_flux_integral"]

_GL_S, _GL_W = np.polynomial.legendre.leggauss(32)
_GL_S = 0.5 * (_GL_S + 1.0)
_GL_W = 0.5 * _GL_W


def far_field_flux_integral(a, c, b, p):
    """∫_b^∞ ln√((y − a)² + c²) / y^p dy for p = 2 or 3 (field point (a, c), vectorised).

    ln r = ln y + ½ ln((1 − a/y)² + (c/y)²); the first part is integrated exactly, the second,
    after y = b/u and u = 1 − s² (which tames the logarithm when the field point is at y = b on
    z = 0), by 32-point Gauss–Legendre.
    """
    a = np.asarray(a, dtype=float)
    c = np.asarray(c, dtype=float)
    if p == 2:
        exact = (1.0 + np.log(b)) / b
    elif p == 3:
        exact = (1.0 + 2.0 * np.log(b)) / (4.0 * b * b)
    else:
        raise InputError(f"p must be 2 or 3; got {p}.")
    s = _GL_S[(None,) * a.ndim]
    u = 1.0 - s * s
    g = 0.5 * np.log((1.0 - u * a[..., None] / b) ** 2 + (u * c[..., None] / b) ** 2) * u ** (p - 2) * 2 * s
    rest = b ** (1 - p) * np.sum(g * _GL_W, axis=-1)
    return exact + rest


def ln_panel(px, pz, ax, az, bx, bz):
    """∫ ln r ds and ∫ ∂ln r/∂N_ξ ds over panels A→B (N_ξ right of A→B): ∂ln r/∂N_ξ =
    −(x − ξ)·N/r², whose integral is minus the signed subtended angle."""
    val, _, _, theta = ln_integral(px, pz, ax, az, bx, bz)
    return val, -theta


@dataclass(frozen=True)
class CrossSection:
    """A factorised cross-plane problem: body panels (port half) and free-surface panels.

    Build with :meth:`build`; solve with :meth:`solve`.
    """

    body_y: np.ndarray
    body_z: np.ndarray
    body_length: np.ndarray
    normal_y: np.ndarray
    normal_z: np.ndarray
    fs_y: np.ndarray  # free-surface panel midpoints, increasing from the waterline point
    fs_length: np.ndarray
    b: float
    sign: float
    _lu: tuple
    _s_known_body: np.ndarray  # (M, Nb): ∫ln r over body panels (for the Neumann data)
    _d_known_fs: np.ndarray  # (M, Nf): ∫∂ln r/∂N over free-surface panels (for φ on the surface)
    fs_z: np.ndarray | None = None  # free-surface panel midpoints' z (None: the surface is z = 0)
    fs_normal_y: np.ndarray | None = None  # unit normals of the surface panels, into the fluid
    fs_normal_z: np.ndarray | None = None
    _panels: tuple | None = None  # (ay, az, ey, ez) of all panels, body then surface

    @classmethod
    def build(cls, nodes_y, nodes_z, fs_nodes_y, *, symmetric: bool, fs_nodes_z=None):
        """Panels from body nodes (keel → waterline point) and free-surface nodes (from the
        waterline point outwards to y = b), and the factorised matrix.

        Parameters
        ----------
        nodes_y, nodes_z
            Body contour nodes [m], port half, first on the centreline, last at the waterline
            point (on z = 0, or on the steady surface ζs when ``fs_nodes_z`` is given).
        fs_nodes_y
            Free-surface nodes [m], increasing, first equal to the waterline point's y.
        symmetric
            True for symmetric problems (steady, heave, pitch), False for antisymmetric ones.
        fs_nodes_z
            z of the free-surface nodes [m] (the nonlinear steady surface z = ζs(y)); default 0.
            The first is the waterline point's z; beyond the last, the far field is on z = 0.
        """
        by, bz = np.asarray(nodes_y, float), np.asarray(nodes_z, float)
        fy = np.asarray(fs_nodes_y, float)
        fz = np.zeros_like(fy) if fs_nodes_z is None else np.asarray(fs_nodes_z, float)
        if fz.shape != fy.shape:
            raise InputError(f"fs_nodes_z must match fs_nodes_y in shape; got {fz.shape} and {fy.shape}.")
        sign = 1.0 if symmetric else -1.0
        # all panels: body A->B along the contour (normal into the fluid is right of A->B), then
        # free surface from the body outwards; on z = 0 the fluid is below: normal (0, -1) = right
        # of the direction +y
        ay = np.concatenate([by[:-1], fy[:-1]])
        az = np.concatenate([bz[:-1], fz[:-1]])
        ey = np.concatenate([by[1:], fy[1:]])
        ez = np.concatenate([bz[1:], fz[1:]])
        nb, nf = by.size - 1, fy.size - 1
        m = nb + nf
        my, mz = 0.5 * (ay + ey), 0.5 * (az + ez)
        ln = np.hypot(ey - ay, ez - az)
        if np.any(ln <= 0):
            raise InputError("cross-section panels of zero length; check the body and free-surface nodes.")
        px, pz = my[:, None], mz[:, None]
        s1, d1 = ln_panel(px, pz, ay[None], az[None], ey[None], ez[None])
        # mirror panels y -> -y run from (-e) to (-a) so their normals stay into the fluid
        s2, d2 = ln_panel(px, pz, -ey[None], ez[None], -ay[None], az[None])
        s = s1 + sign * s2
        d = d1 + sign * d2
        idx = np.arange(m)
        d[idx, idx] -= d1[idx, idx]  # principal value: the self panel's own angle (± pi) is the jump
        b = float(fy[-1])
        p = 2 if symmetric else 3
        far = far_field_flux_integral(my, mz, b, p) + sign * far_field_flux_integral(-my, mz, b, p)
        # residual: pi phi_i + sum phi_j D_ij - sum q_j S_ij + A * E_i = 0, with q_far = -A / y^p
        # (the far free surface contributes -∫ ln r q_far = +A ∫ ln r / y^p, mirrored with the sign)
        mat = np.zeros((m + 1, m + 1))
        mat[:m, :nb] = d[:, :nb] + np.pi * np.eye(m)[:, :nb]
        mat[:m, nb:m] = -s[:, nb:]
        mat[:m, m] = far
        # closure: flux of the last free-surface panel = the dipole's, q = -A / y^p
        mat[m, m - 1] = 1.0
        mat[m, m] = 1.0 / my[m - 1] ** p
        lu = linalg.lu_factor(mat)
        nyv = (ez - az) / ln
        nzv = -(ey - ay) / ln
        return cls(
            body_y=my[:nb],
            body_z=mz[:nb],
            body_length=ln[:nb],
            normal_y=nyv[:nb],
            normal_z=nzv[:nb],
            fs_y=my[nb:],
            fs_length=ln[nb:],
            b=b,
            sign=sign,
            _lu=lu,
            _s_known_body=s[:, :nb],
            _d_known_fs=d[:, nb:] + np.pi * np.eye(m)[:, nb:],
            fs_z=None if fs_nodes_z is None else mz[nb:],
            fs_normal_y=nyv[nb:],
            fs_normal_z=nzv[nb:],
            _panels=(ay, az, ey, ez),
        )

    def solve(self, body_flux, fs_potential, extra=None):
        """Body potential and free-surface ∂φ/∂n for given body flux ∂φ/∂N and surface potential.

        Parameters
        ----------
        body_flux
            (Nb, K) ∂φ/∂N on the body panels (N into the fluid), K right-hand sides.
        fs_potential
            (Nf, K) φ on the free-surface panels.
        extra
            Optional (Nb + Nf, K) known terms added to the identity's right-hand side at the
            collocation points (the control-surface integral of eq. 2.18).

        Returns
        -------
        body_potential, fs_dphidn : numpy.ndarray
            (Nb, K) φ on the body and (Nf, K) ∂φ/∂n on the free surface along its upward normal
            (out of the fluid: ∂φ/∂z where the surface is z = 0).
        """
        body, dphidn, _ = self.solve_with_dipole(body_flux, fs_potential, extra)
        return body, dphidn

    def solve_with_dipole(self, body_flux, fs_potential, extra=None):
        """:meth:`solve`, and the far-field dipole strength A (K,) of the solution as a third value."""
        nb = self.body_y.size
        rhs = self._s_known_body @ body_flux - self._d_known_fs @ fs_potential
        if extra is not None:
            rhs = rhs + extra
        rhs = np.concatenate([rhs, np.zeros((1,) + rhs.shape[1:], dtype=rhs.dtype)], axis=0)
        x = linalg.lu_solve(self._lu, rhs)
        return x[:nb], -x[nb:-1], x[-1]

    def influence(self, py, pz):
        """Panel integrals at field points (F,) in the fluid: S = ∫ln r ds and D = ∫∂ln r/∂N ds
        over every panel and its mirror image (with the problem's symmetry sign), shapes (F, P),
        and the far surface's E(P) = ∫_b^∞ ln r / y^p dy (mirrored), shape (F,). A potential with
        body values φ_B, surface values φ_F, fluxes q and dipole A is, at a field point,
        φ = −(D·φ − S·q + A E) / 2π (Green's identity with ln r, N into the fluid).

        Gradients (F, P, 2) and (F, 2) are returned as well: ``(S, D, E, dS, dD, dE)``.

        The field is that of constant-strength panels, exact for the discrete solution: within
        about a panel length of the boundary it departs from the true one, since every node
        where neighbouring strengths differ is a singular point of the velocity. This matters
        most at the waterline point, where the source strength jumps from the hull's flux to
        the surface's.
        """
        ay, az, ey, ez = self._panels
        px = np.asarray(py, float)[:, None]
        qz = np.asarray(pz, float)[:, None]
        v1, gy1, gz1, t1 = ln_integral(px, qz, ay[None], az[None], ey[None], ez[None])
        v2, gy2, gz2, t2 = ln_integral(px, qz, -ey[None], ez[None], -ay[None], az[None])
        a1 = angle_gradient(px, qz, ay[None], az[None], ey[None], ez[None])
        a2 = angle_gradient(px, qz, -ey[None], ez[None], -ay[None], az[None])
        sg = self.sign
        s = v1 + sg * v2
        d = -(t1 + sg * t2)
        ds = np.stack([gy1 + sg * gy2, gz1 + sg * gz2], axis=-1)
        dd = -np.stack([a1[0] + sg * a2[0], a1[1] + sg * a2[1]], axis=-1)
        p = 2 if sg > 0 else 3
        yy, zz = px[:, 0], qz[:, 0]

        def far(a, c):
            return far_field_flux_integral(a, c, self.b, p) + sg * far_field_flux_integral(-a, c, self.b, p)

        e = far(yy, zz)
        h = 1e-6 * max(self.b, 1e-9)
        de = np.stack(
            [(far(yy + h, zz) - far(yy - h, zz)) / (2 * h), (far(yy, zz + h) - far(yy, zz - h)) / (2 * h)],
            axis=-1,
        )
        return s, d, e, ds, dd, de


@dataclass(frozen=True)
class ThinSection:
    """A factorised cross-plane problem for a zero-thickness section on the centreplane (a
    vertical plate of draft T), in the antisymmetric problems (sway, roll, yaw), with the
    trailing vortex sheet below it when there is one.

    A plate has no volume: in the symmetric problems it does not disturb the flow, and in the
    antisymmetric ones the potential is odd in y, so on the plate it jumps by 2φ(0+, z) and
    ∂φ/∂y is continuous. On the port half-plane y > 0 with the image G = ln r − ln r′ (which
    vanishes on y = 0), Green's identity has no source term on y = 0 and the plate is a double
    layer of strength φ(0+, z); below the plate φ = 0 (oddness) — except on the vortex sheet a
    hull ending in a trailing edge leaves behind it (the seed's paragraph after eq. 2.19), where
    the pressure is continuous, (iω − U ∂x)[φ] = 0, so the jump is carried unchanged (with the
    e^{iωt} factor) from the station where the plate's edge left that depth: φ there is known.

    The plate's equations are the normal derivative of the identity at the panel midpoints,

        2π ∂φ/∂y = −Σ φ_j ∂D_j/∂y + Σ q_j ∂S_j/∂y − A ∂E/∂y − (known surface and sheet terms),

    where a constant-strength dipole panel's velocity is that of two point vortices at its ends
    (:func:`seakeep.hydro.section2d.panels.angle_gradient`), finite at its own midpoint; the free-surface
    equations and the far-field closure are those of :class:`CrossSection`. The keel edge's
    inverse-square-root singularity is resolved by cosine spacing of the nodes.
    """

    body_z: np.ndarray  # panel midpoints (the force integrals' nodes)
    collocation_z: np.ndarray  # where the plate's ∂φ/∂y is imposed (θ-midpoints)
    body_length: np.ndarray
    fs_y: np.ndarray
    fs_length: np.ndarray
    wake_z: np.ndarray
    b: float
    _lu: tuple
    _known_fs: np.ndarray  # (M + 1, Nf): coefficients of the known surface potential in the RHS
    _known_wake: np.ndarray  # (M + 1, Nw)
    _flux: np.ndarray  # (M + 1, Nb): coefficients of the plate's ∂φ/∂y in the RHS

    @classmethod
    def build(cls, draft, n_panels, fs_nodes_y, *, wake_nodes_z=None):
        """Panels of a plate of draft T, free-surface nodes (0 outwards) and optional sheet
        nodes (increasing z, the last at the keel −T).

        The plate's nodes are z_j = −T (1 + cos θ_j)/2 with θ_j = π j/n — clustered at the
        keel edge and at the corner — and its equations are collocated at the θ-midpoints, not
        the panels' midpoints: with midpoints the added mass of a plate converges like 0.9/n
        (the classic error of vortex lattices), with θ-midpoints it is within 1e-5 of 2ρT²/π
        from 16 panels on (`tests/hydro/test_march.py`).
        """
        draft = float(draft)
        n_panels = int(n_panels)
        if not (math.isfinite(draft) and draft > 0) or n_panels < 2:
            raise InputError(
                f"a thin section needs draft > 0 and n_panels >= 2; got {draft!r}, {n_panels!r}."
            )
        th = np.pi * np.arange(n_panels + 1) / n_panels
        pz_ = -0.5 * draft * (1 + np.cos(th))
        pz_[-1] = 0.0
        zc = -0.5 * draft * (1 + np.cos(0.5 * (th[:-1] + th[1:])))
        fy = np.asarray(fs_nodes_y, float)
        wz = np.zeros(0) if wake_nodes_z is None else np.asarray(wake_nodes_z, float)
        if fy.size < 2 or abs(fy[0]) > 0 or np.any(np.diff(fy) <= 0):
            raise InputError("free-surface nodes of a thin section must increase from y = 0.")
        if wz.size and (wz.size < 2 or np.any(np.diff(wz) <= 0) or not np.isclose(wz[-1], pz_[0])):
            raise InputError("vortex-sheet nodes must increase to the keel of the plate.")
        nb, nf, nw = pz_.size - 1, fy.size - 1, max(wz.size - 1, 0)
        # panels: plate (0, z) upwards, free surface outwards, sheet upwards to the keel
        ay = np.concatenate([np.zeros(nb), fy[:-1], np.zeros(nw)])
        ey = np.concatenate([np.zeros(nb), fy[1:], np.zeros(nw)])
        az = np.concatenate([pz_[:-1], np.zeros(nf), wz[:-1]])
        ez = np.concatenate([pz_[1:], np.zeros(nf), wz[1:]])
        my, mz = 0.5 * (ay + ey), 0.5 * (az + ez)
        pb, pf, pw = slice(0, nb), slice(nb, nb + nf), slice(nb + nf, nb + nf + nw)
        # influence at the surface midpoints (values) and at the plate midpoints (∂/∂y)
        fy_m, fz_m = my[pf][:, None], mz[pf][:, None]
        s1, d1 = ln_panel(fy_m, fz_m, ay[None], az[None], ey[None], ez[None])
        s2, d2 = ln_panel(fy_m, fz_m, -ey[None], ez[None], -ay[None], az[None])
        s, d = s1 - s2, d1 - d2
        idx = np.arange(nf)
        d[idx, nb + idx] -= d1[idx, nb + idx]
        d[idx, nb + idx] += np.pi
        by_m, bz_m = np.zeros((pz_.size - 1, 1)), zc[:, None]
        gs1 = ln_integral(by_m, bz_m, ay[None], az[None], ey[None], ez[None])[1]
        gs2 = ln_integral(by_m, bz_m, -ey[None], ez[None], -ay[None], az[None])[1]
        gd1 = -angle_gradient(by_m, bz_m, ay[None], az[None], ey[None], ez[None])[0]
        gd2 = -angle_gradient(by_m, bz_m, -ey[None], ez[None], -ay[None], az[None])[0]
        gs, gd = gs1 - gs2, gd1 - gd2
        b = float(fy[-1])
        far_f = far_field_flux_integral(my[pf], mz[pf], b, 3) - far_field_flux_integral(-my[pf], mz[pf], b, 3)
        h = 1e-6 * b
        far_b = (far_field_flux_integral(h, zc, b, 3) - far_field_flux_integral(-h, zc, b, 3)) / h
        m = nb + nf
        mat = np.zeros((m + 1, m + 1))
        # rows 0..nb-1: plate (normal derivative); nb..m-1: surface; m: far-field closure
        mat[:nb, :nb] = gd[:, pb]
        mat[:nb, nb:m] = -gs[:, pf]
        mat[:nb, m] = far_b
        mat[nb:m, :nb] = d[:, pb]
        mat[nb:m, nb:m] = -s[:, pf]
        mat[nb:m, m] = far_f
        mat[m, m - 1] = 1.0
        mat[m, m] = 1.0 / my[m - 1] ** 3
        known_fs = np.zeros((m + 1, nf))
        known_fs[:nb] = -gd[:, pf]
        known_fs[nb:m] = -d[:, pf]
        known_wake = np.zeros((m + 1, nw))
        known_wake[:nb] = -gd[:, pw]
        known_wake[nb:m] = -d[:, pw]
        flux = np.zeros((m + 1, nb))
        flux[:nb] = -2 * np.pi * np.eye(nb)
        return cls(
            body_z=mz[pb],
            collocation_z=zc,
            body_length=np.diff(pz_),
            fs_y=my[pf],
            fs_length=np.diff(fy),
            wake_z=mz[pw],
            b=b,
            _lu=linalg.lu_factor(mat),
            _known_fs=known_fs,
            _known_wake=known_wake,
            _flux=flux,
        )

    def solve(self, body_flux, fs_potential, wake_potential=None):
        """Plate potential φ(0+, z) and free-surface ∂φ/∂z for the plate's ∂φ/∂y, the surface
        potential and the sheet's potential φ(0+, z) (shapes (Nb, K), (Nf, K), (Nw, K))."""
        nb = self.body_z.size
        rhs = self._flux @ body_flux + self._known_fs @ fs_potential
        if self.wake_z.size:
            rhs = rhs + self._known_wake @ wake_potential
        x = linalg.lu_solve(self._lu, rhs)
        return x[:nb], -x[nb:-1]
