"""The steady–unsteady interaction march of the 2.5D theory (Faltinsen & Zhao 1991, §2, eqs.
2.13–2.23), with the linear steady flow and the free surface itself as the control surface.

The unsteady potential Φ_j e^{iωt} is written as ψ_j + Φ_pj, with the particular solutions (2.15)
Φ_pj = −α_j·∇φs turned into the vessel frame (x forward, y port, z up, pitch bow down):

    sway −φs_y,  heave −φs_z,  roll −y φs_z + z φs_y,  pitch x φs_z,  yaw −x φs_y.

Their normal derivative on the hull is the φs part of m_j in (2.14), so ψ_j carries on the hull
the body data of the linear theory, ∂ψ_j/∂N = iω n_j + U-part (pitch −iω x n3 + U n3, yaw
iω x n2 − U n2) — no second derivatives of φs on the hull. The control surface S_c of (2.17)
is taken to be the free surface itself, so ψ_j = Φ_j − Φ_pj in the whole fluid and each
cross-plane is the ordinary problem of :class:`~seakeep.hydro.twofive.cross.CrossSection` for
ψ: Neumann data on the hull, Dirichlet data ψ = Φ − Φ_p on the surface. The surface conditions
are the linear ones on z = 0 (ξ = x_bow − x),

    U ∂Φ/∂ξ = −iωΦ − gζ,    U ∂ζ/∂ξ = −iωζ + ∂Φ/∂z,    ∂Φ/∂z = ∂ψ/∂z + ∂Φ_p/∂z,

the linear steady flow (solve_steady's, ∂φs/∂N = −U ∂P/∂x·N) marched alongside on the same
stations, panels, Verlet steps and carry. Φ_p on the surface comes from the steady surface
data: sway Φ_p = −Dφs, ∂Φ_p/∂z = −D(φs_z), D one y-derivative
(:func:`~seakeep.hydro.twofive.interaction_terms.surface_derivatives`); heave Φ_p = −φs_z (pitch
x φs_z), the steady surface flux itself; on the hull ∇φs from the steady panel solution.

Heave and pitch: ∂Φ_p/∂z from Φ_p's own cross-plane problem. Near the waterline point φs_z is
singular, so ψ = Φ − Φ_p is too, and in ∂Φ/∂z = ∂ψ/∂z + ∂Φ_p/∂z two ~1/r parts must cancel. With
∂Φ_p/∂z = −φs_zz = D²φs they did not: ∂Φ/∂z reached ~100 m/s per unit heave on the first panels
aft (physical scale |φs_z|/T ~ 4), and the aft stiffness oscillated by thousands of N/m². Φ_p is
harmonic, so ∂Φ_p/∂z comes from the same factorised problem as ψ's: Dirichlet Φ_p on the
surface, Neumann ∂Φ_p/∂N = ∓c ∂(φs_z)/∂N on the hull (c = 1, −x; from the tangential
derivatives of ∇φs, :func:`~seakeep.hydro.twofive.interaction_terms.vertical_velocity_flux`).
∂Φ/∂z is then the flux of one panel problem for Φ. That costs one more solve per station.

The identity this is built to keep: the linear steady flow satisfies its surface conditions on
z = 0; their y-derivative shows that Φ = −φs_y, ζ = −ζs_y solves sway at ω = 0 with ψ2 = 0 —
the hull moved sideways with its own steady flow feels no force. Carrying Φ over the moving
waterline (as the linear march does, ``carry="phi"``) breaks it by the commutator of D with the
interpolation, which is O(1) at the waterline point's singular flow: where the hull narrows
ψ2 reaches 36–75 % of Φ_p2 and ω² ΔA22 17–19 % of C33 (a wall-sided hull and the Wigley at Fn 1).
The sway and yaw problems therefore carry ψ = Φ − Φ_p (``carry="psi"``, the default), which
keeps the identity exactly at ω = 0 (tests/hydro/test_interaction_march.py). Heave, pitch and
roll carry Φ: for them Φ is the regular part and ψ the singular one. (A ψ-carry with Φ_p from a
pre-solve of station k + 1 adds Φ_p's change over each step: Wigley K33 −254 … −1626 N/m.) Roll's
∂Φ_p4/∂z still comes from D and D² (not checked at ω → 0).

Force (2.20)–(2.23), redone in the vessel frame (p = −ρ(iω − U∂x)Φ at zero φs):

    T_kj = ∫ w_k [iω H[Φ_j] − U (dH[ψ_j]/dx − Λ_kj) + ρ∮ n_k ∇φs·∇ψ_j dl] dx + G_kj,
    G_k,pitch = −ρU ∫∮ n_k φs_z dl dx,   G_k,yaw = +ρU ∫∮ n_k φs_y dl dx,

H[f] = ρ∮ n_k f dl and w_k is the row weight (−x pitch, x yaw). The dH/dx term is integrated by
parts as in :func:`seakeep.hydro.strip.assemble`. F_k = T_kj η_j, A = Re T/ω², B = −Im T/ω.

Λ (``fixed_points``) makes ρ∮ n_k ∂ψ/∂x dl the derivative at fixed points of the plane, as the
steady solver's pressure, which also leaves out the seed's ½ρ|∇φs|² (``convective``): that form
is the default with φs on. Wigley, L 2 m, Fn 1, ω√(L/g) = 0.02, n_body 24 (rows F3, M5): −ω²A =
[[−266.6, 367.8], [−2.5, −285.3]], solve_steady [[−268.5, 361.9], [−13.2, −285.4]]; without Λ
K33 ≈ −0.5 N/m. With φs = 0, Λ still changes the linear theory (Wigley pitch −506 → −106 N m/rad),
so with the interaction off the default is the strip form, and the march is
:mod:`~seakeep.hydro.twofive.radiation`'s to ~3e-15. Not converged: the flared default vessel.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.arrays import readonly
from seakeep.errors import InputError, check_option
from seakeep.hydro.geometry import Hull
from seakeep.hydro.strip import DOFS, row_weights
from seakeep.hydro.twofive.cross import CrossSection
from seakeep.hydro.twofive.grid import MarchSettings, march_geometry, shift, thin_geometry, verlet
from seakeep.hydro.twofive.interaction_terms import (
    hull_integrals,
    interaction_grid,
    surface_derivatives,
    vertical_velocity_flux,
)
from seakeep.hydro.twofive.radiation import RadiationCoefficients, assembled_coefficients

__all__ = ["InteractionMarch", "march_interaction", "interaction_coefficients"]

#: Rows of the sectional integrals: n2 (sway), n3 (heave), n4 (roll); the DOF each row serves.
ROWS = {"Sway": 0, "Heave": 1, "Roll": 2, "Pitch": 1, "Yaw": 0}
#: The modes of each symmetry class, as indices into :data:`seakeep.hydro.strip.DOFS`.
SYMMETRIC, ANTISYMMETRIC = (1, 3), (0, 2, 4)


@dataclass(frozen=True)
class InteractionMarch:
    """Result of :func:`march_interaction`: sectional integrals along the hull.

    Attributes
    ----------
    x
        (X,) stations [m], decreasing from the bow.
    omega
        (W,) encounter frequencies [rad/s].
    h_phi, h_psi, convective, leibniz
        (X, W, 3, 5) complex, per unit motion η_j: 2ρ∫n_k Φ_j dl, 2ρ∫n_k ψ_j dl,
        2ρ∫n_k ∇φs·∇ψ_j dl and ρΛ (:func:`~seakeep.hydro.twofive.interaction_terms.hull_integrals`),
        rows k = n2, n3, n4, columns j in DOFS order (sway, heave, roll, pitch, yaw); rows and
        columns of different symmetry are zero.
    steady_integrals
        (X, 3, 2) 2ρ∫n_k φs_y dl and 2ρ∫n_k φs_z dl [kg/s] (the G terms).
    psi_hull, particular_hull
        (X, W, 5) and (X, 5): the rms over the hull contour of ψ_j and of Φ_pj [m²/s per unit
        motion] — the translation identity's diagnostic (sway at ω → 0: ψ2 → 0).
    surface_y
        (Nf,) the surface panels' offsets from the waterline point [m].
    forward_speed, rho, g, settings, interaction
        U [m/s], ρ [kg/m³], g [m/s²], the :class:`MarchSettings`, and whether φs was on.
    """

    x: np.ndarray
    omega: np.ndarray
    h_phi: np.ndarray
    h_psi: np.ndarray
    convective: np.ndarray
    leibniz: np.ndarray
    steady_integrals: np.ndarray
    psi_hull: np.ndarray
    particular_hull: np.ndarray
    surface_y: np.ndarray
    forward_speed: float
    rho: float
    g: float
    settings: MarchSettings
    interaction: bool


def march_interaction(
    hull: Hull,
    omega,
    *,
    forward_speed: float,
    rho: float = 1025.0,
    g: float = 9.81,
    settings: MarchSettings = MarchSettings(),
    symmetric: bool = True,
    antisymmetric: bool = True,
    interaction: bool = True,
    carry: str = "psi",
) -> InteractionMarch:
    """March the 2.5D radiation problems with the linear steady flow's interaction, bow to stern.

    Parameters
    ----------
    hull
        The hull at its calm waterline (a hull of zero thickness has φs = 0: use
        :func:`~seakeep.hydro.twofive.radiation.march_radiation`).
    omega
        (W,) encounter frequencies [rad/s] > 0.
    forward_speed
        U [m/s] > 0.
    rho, g
        Density [kg/m³] and gravity [m/s²].
    settings
        :class:`MarchSettings`. The grid by default is the radiation march's and the steady
        march's limits together (widest surface, smallest panels and steps); giving
        ``fs_width``, ``fs_panel_max`` and ``dx`` makes it the radiation march's exactly.
    symmetric, antisymmetric
        Which classes to march (heave/pitch; sway/roll/yaw).
    interaction
        False: φs := 0 (the linear march, through this code path).
    carry
        "psi" (default): where the waterline moves, the sway and yaw problems carry ψ = Φ − Φ_p
        over to the new surface points, "phi": Φ itself, as the linear march does (the
        translation identity then fails by the interpolation's commutator with D; see
        :meth:`_ClassMarch.carry` and docs/validation.md).

    Raises
    ------
    InputError
        For U ≤ 0, ω ≤ 0 or a hull of zero thickness.
    """
    check_option("carry", carry, ("psi", "phi"))
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    u = float(forward_speed)
    if not (math.isfinite(u) and u > 0):
        raise InputError(f"the interaction march needs forward_speed > 0 m/s; got {forward_speed!r}.")
    if w.size == 0 or not np.all(np.isfinite(w) & (w > 0)):
        raise InputError(f"omega must be finite and > 0 rad/s; got {omega!r}.")
    if thin_geometry(hull.calm) is not None:
        raise InputError(
            "a hull of zero thickness has no linear steady flow (φs = 0); got a flat plate — use "
            "march_radiation, which is the interaction march for it."
        )
    geom = march_geometry(hull.calm, settings.n_body)
    grid = interaction_grid(geom, w, u, g, settings)
    nx, nf = grid.x.size, grid.mid.size
    out = {
        "h_phi": np.zeros((nx, w.size, 3, 5), dtype=complex),
        "h_psi": np.zeros((nx, w.size, 3, 5), dtype=complex),
        "convective": np.zeros((nx, w.size, 3, 5), dtype=complex),
        "leibniz": np.zeros((nx, w.size, 3, 5), dtype=complex),
        "steady_integrals": np.zeros((nx, 3, 2)),
        "psi_hull": np.zeros((nx, w.size, 5)),
        "particular_hull": np.zeros((nx, 5)),
    }
    for on, sym in ((symmetric, True), (antisymmetric, False)):
        if on:
            march = _ClassMarch(
                geom, grid, w, u=u, rho=rho, symmetric=sym, interaction=interaction, out=out, carry=carry
            )
            state = np.zeros((nf, 1 + w.size * len(march.modes)), dtype=complex)
            verlet(grid.times, g, state, np.zeros_like(state), march.bvp, march.record, march.carry)
    return InteractionMarch(
        x=grid.x,
        omega=readonly(w),
        **{k: readonly(v, v.dtype) for k, v in out.items()},
        surface_y=grid.mid,
        forward_speed=u,
        rho=rho,
        g=g,
        settings=settings,
        interaction=bool(interaction),
    )


class _ClassMarch:
    """One symmetry class of :func:`march_interaction`: the steady column (index 0 of the state)
    and the unsteady modes × frequencies, in the integrating-factor variables Φ̃ = Φ e^{iωt}."""

    def __init__(self, geom, grid, w, *, u, rho, symmetric, interaction, out, carry):
        self.geom, self.grid, self.w, self.u, self.rho = geom, grid, w, u, rho
        self.symmetric, self.interaction, self.out = symmetric, interaction, out
        self.modes = SYMMETRIC if symmetric else ANTISYMMETRIC
        self.rows = (1,) if symmetric else (0, 2)
        self.d1, self.d2 = surface_derivatives(grid.mid)
        self.carry_psi = carry == "psi" and interaction and not symmetric
        self.cache = {}

    def section(self, k):
        """(unsteady section, steady section, waterline y) at station k; one kept at a time."""
        if k not in self.cache:
            y, z = self.geom.y(self.grid.x[k]), self.geom.z(self.grid.x[k])
            cs = CrossSection.build(y, z, y[-1] + self.grid.offsets, symmetric=self.symmetric)
            css = cs
            if self.interaction and not self.symmetric:
                css = CrossSection.build(y, z, y[-1] + self.grid.offsets, symmetric=True)
            self.cache.clear()
            self.cache[k] = (cs, css, float(y[-1]))
        return self.cache[k]

    def steady_flux(self, k, cs):
        """∂φs/∂N = −U ∂P/∂x · N at the panel midpoints (as the steady march has it) [m/s]."""
        xk, u = self.grid.x[k], self.u
        dy, dz = self.geom.y(xk, 1), self.geom.z(xk, 1)
        vy, vz = -u * 0.5 * (dy[:-1] + dy[1:]), -u * 0.5 * (dz[:-1] + dz[1:])
        return vy * cs.normal_y + vz * cs.normal_z

    def body_data(self, cs, xk):
        """∂ψ_j/∂N on the hull (Nb, W, M): the linear theory's body data per unit motion."""
        iw, u = 1j * self.w[None, :], self.u
        n2, n3 = cs.normal_y[:, None], cs.normal_z[:, None]
        if self.symmetric:
            cols = [iw * n3, -iw * xk * n3 + u * n3]
        else:
            n4 = (cs.body_y * cs.normal_z - cs.body_z * cs.normal_y)[:, None]
            cols = [iw * n2, iw * n4, iw * xk * n2 - u * n2]
        return np.stack(cols, axis=-1)

    def surface_particular(self, xk, bw, phis, fzs):
        """Φ_pj and ∂Φ_pj/∂z (Nf, M) on z = 0 from the steady surface potential and flux; for
        heave and pitch (Φ_p = −φs_z, x φs_z) ∂Φ_p/∂z is None: :meth:`bvp` solves for it."""
        dphi, dflux, d2phi = self.d1 @ phis, self.d1 @ fzs, self.d2 @ phis
        if self.symmetric:
            return np.stack([-fzs, xk * fzs], -1), None
        y = bw + self.grid.mid  # sway −φs_y, roll −y φs_z (+ z φs_y = 0 on z = 0), yaw −x φs_y
        pp = np.stack([-dphi, -y * fzs, -xk * dphi], -1)
        return pp, np.stack([-dflux, y * d2phi + dphi, -xk * dflux], -1)

    def bvp(self, k, state):
        """Station k: the steady solve, then ψ's (Neumann: body data, Dirichlet: Φ̃ − Φ_p e^{iωt});
        returns the state for :meth:`record` and ∂/∂z on the surface (φs_z; ∂ψ̃/∂z + ∂Φ_p/∂z e^{iωt})."""
        cs, css, bw = self.section(k)
        nb, nf, nw, nm = cs.body_y.size, self.grid.mid.size, self.w.size, len(self.modes)
        phis = state[:, 0].real
        if self.interaction:
            flux_s = self.steady_flux(k, css)
            body_s, fz_s = css.solve(flux_s[:, None], phis[:, None])
            body_s, fzs = body_s[:, 0], fz_s[:, 0]
            pp, ppz = self.surface_particular(self.grid.x[k], bw, phis, fzs)
            if self.symmetric:  # ∂Φ_p/∂z from Φ_p's own cross-plane problem (see the docstring)
                c = np.array([-1.0, self.grid.x[k]])
                dn = vertical_velocity_flux(css, body_s, flux_s)[:, None] * c[None, :]
                ppz = css.solve(dn, pp)[1]
        else:
            flux_s = body_s = np.zeros(nb)
            fzs, pp, ppz = np.zeros(nf), np.zeros((nf, nm)), np.zeros((nf, nm))
        ph = np.exp(1j * self.w * self.grid.times[k])[None, :, None]
        data = self.body_data(cs, self.grid.x[k]) * ph
        psi_fs = state[:, 1:].reshape(nf, nw, nm) - ph * pp[:, None, :]
        body_t, dz_t = cs.solve(data.reshape(nb, -1), psi_fs.reshape(nf, -1))
        dz_phi = dz_t.reshape(nf, nw, nm) + ph * ppz[:, None, :]
        dz = np.concatenate([fzs[:, None].astype(complex), dz_phi.reshape(nf, -1)], axis=1)
        return (cs, bw, body_s, flux_s, body_t.reshape(nb, nw, nm), data), dz

    def record(self, k, st, zeta):
        """Sectional integrals of Φ, ψ, ∇φs·∇ψ and the Leibniz term, the G integrals, diagnostics."""
        cs, _, body_s, flux_s, body_t, data = st
        ph = np.exp(-1j * self.w * self.grid.times[k])[None, :, None]
        xk = self.grid.x[k]
        got = hull_integrals(
            cs, (self.geom.y(xk, 1), self.geom.z(xk, 1)), body_t * ph, data * ph, body_s, flux_s
        )
        psi, php, ln = body_t * ph, got.pop("particular")(xk, self.symmetric), cs.body_length
        o, m = self.out, list(self.modes)
        for r in self.rows:
            for key in ("h_psi", "convective", "leibniz"):
                o[key][k][:, r][:, m] = self.rho * got[key][r]
            o["h_phi"][k][:, r][:, m] = self.rho * (got["h_psi"][r] + (2 * ln * got["rows"][r]) @ php)
            o["steady_integrals"][k, r] = self.rho * np.array(got["steady"][r])
        o["psi_hull"][k][:, m] = np.sqrt(np.einsum("n,nwm->wm", ln, np.abs(psi) ** 2) / ln.sum())
        o["particular_hull"][k, m] = np.sqrt(ln @ php**2 / ln.sum())

    def carry(self, k, st, phi, zeta):
        """The radiation march's carry, for the steady column and the modes alike; with
        ``carry="psi"`` the sway and yaw columns carry ψ = Φ − Φ_p instead of Φ (Φ_p = −c Dφs,
        ζ_p = −c Dζs, c = 1 or x): the carried Φ is corrected by −c (D S − S D) of the steady
        column, S the carry — the commutator, which vanishes with the grid but not at the
        waterline point's singular flow, and keeps the translation identity exact."""
        move = shift(self.grid.mid, self.section(k + 1)[2] - st[1], 2)
        new_phi, new_zeta = move(phi), move(zeta)
        if self.carry_psi:
            nf, nw = self.grid.mid.size, self.w.size
            c = np.array([1.0, 0.0, self.grid.x[k + 1]])
            ph = np.exp(1j * self.w * self.grid.times[k + 1])[None, :, None]
            for old, new in ((phi, new_phi), (zeta, new_zeta)):
                comm = self.d1 @ new[:, 0].real - move(self.d1 @ old[:, :1].real)[:, 0]
                fix = -comm[:, None, None] * ph * c[None, None, :]
                new[:, 1:] += fix.reshape(nf, nw * c.size)
        return new_phi, new_zeta


def interaction_coefficients(
    res: InteractionMarch, *, dofs=DOFS, convective: bool = False, fixed_points: bool | None = None
) -> RadiationCoefficients:
    """Added mass and damping (vessel frame, SI, e^{+iωt}) of an :class:`InteractionMarch`.

    The local force per metre of column j on row k is w_k [iω H[Φ] − U (dH[ψ]/dx − Λ) + C] + G
    (module docstring), the dH[ψ]/dx part integrated by parts by
    :func:`seakeep.hydro.strip.assemble` with the bow's leading-edge term, as the linear march.

    Parameters
    ----------
    res
        The march.
    dofs
        DOF names (rows and columns), a subset of DOFS.
    convective
        Keep ρ∮n_k ∇φs·∇ψ dl (the seed's pressure). Default False: the linear steady solver has
        no ½ρ|∇φs|², and with it the Wigley's ω → 0 limit is off by 20–50 N/m.
    fixed_points
        Add the Leibniz term Λ: the −U∂ψ/∂x of the pressure at fixed points of the plane (the
        steady solver's), not the strip theories' d/dx of the sectional integral. Default
        (None): ``res.interaction``. That is the steady solver's pressure when φs is on, and the
        linear march's force exactly when φs := 0. Λ changes the linear theory too (the Wigley's
        linear pitch stiffness −506 → −106 N m/rad at ω → 0).

    Returns
    -------
    RadiationCoefficients
    """
    u, w = res.forward_speed, res.omega
    x = res.x[::-1]
    hp, hs, cv = res.h_phi[::-1], res.h_psi[::-1], res.convective[::-1] * float(convective)
    gi = res.steady_integrals[::-1]
    lz = res.leibniz[::-1] * float(res.interaction if fixed_points is None else fixed_points)
    iw = 1j * w[None, :]

    def sectional(k, j):
        jm = DOFS.index(j)
        if (DOFS.index(k) in SYMMETRIC) != (jm in SYMMETRIC):
            return None
        r = ROWS[k]
        wk = row_weights(k, x)[0][:, None]
        extra = wk * (iw * (hp[:, :, r, jm] - hs[:, :, r, jm]) + cv[:, :, r, jm] + u * lz[:, :, r, jm])
        if j == "Pitch":
            extra = extra - u * wk * gi[:, r, 1][:, None]
        elif j == "Yaw":
            extra = extra + u * wk * gi[:, r, 0][:, None]
        return hs[:, :, r, jm].T, extra.T

    return assembled_coefficients(sectional, dofs, x, w, u)
