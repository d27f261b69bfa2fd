"""Marching from the bow: the linear 2.5D (2D+t) radiation problem of Faltinsen & Zhao (1991).

The cross-planes x = const are passed by the fluid at speed U, bow to stern, so "time" is
t = (x_bow − x)/U. In each plane the unsteady potential Φ_j solves the 2D Laplace problem of
:mod:`seakeep.hydro.twofive.cross`; the linear free-surface conditions (2.11), (2.12) with φs = 0 are
the evolution equations, written here with ξ = x_bow − x (the paper's x, which points aft):

    ∂Φ/∂ξ = (−iω Φ − g ζ) / U,        ∂ζ/∂ξ = (−iω ζ + ∂Φ/∂z) / U        on z = 0,

started from Φ = ζ = 0 at the bow (2.6). The body condition (2.13) of the linear theory, turned
into the vessel frame (x forward, pitch bow down), is ∂Φ_j/∂N = iω n_j + U m_j with m5 = n3,
m6 = −n2; it is linear in the body data, so two basis solutions per symmetry class are marched
for every frequency — Φ[n] and Φ[x n] — and combined:

    Φ_heave = iω Φ[n3],  Φ_pitch = −iω Φ[x n3] + U Φ[n3],
    Φ_sway = iω Φ[n2],   Φ_roll = iω Φ[n4],   Φ_yaw = iω Φ[x n2] − U Φ[n2].

Time stepping: the paper uses second-order Runge–Kutta, which on the free surface's oscillatory
modes grows by (λΔt)⁴/8 per step and over a long hull amplifies the shortest waves into a
saw-tooth (seen here: 150× over 650 steps at Δt √(g k_max) = 0.5). seakeep instead writes the
state as (Φ, ζ) e^{iωt} — so the iω terms are integrated exactly — and advances the remaining
gravity-wave system Φ̃_t = −g ζ̃, ζ̃_t = ∂Φ̃/∂z with the Störmer–Verlet scheme, second order and
symplectic: no growth for Δt √(g k_max) < 2. One boundary-value solve per station, its LU
factorisation serving every frequency and basis solution. The free surface runs from the
body's waterline point to a width W beyond it; its panels are measured from the waterline
point, so when the beam changes the surface values are carried over by linear interpolation.

A hull of zero thickness (Chapman's plate, :meth:`Hull.flat_plate`) is marched with the
double-layer sections of :class:`~seakeep.hydro.twofive.cross.ThinSection` and, where its draft
shrinks aft, the trailing vortex sheet (:func:`seakeep.hydro.twofive.thin.march_thin`).

Forces: the sectional integrals H_kj(x) = ρ ∫ n_k' Φ_j dl are integrated along the hull with the
same operator as the strip theories (:func:`seakeep.hydro.strip.assemble`), which is the
pressure −ρ(iω − U∂x)Φ integrated by parts (the seed's eqs. 2.20–2.23 with φs = 0), with the
jump of H from 0 at the bow (the undisturbed flow ahead of it: a plate's leading-edge force)
and the transom term kept.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.arrays import readonly
from seakeep.errors import InputError
from seakeep.hydro.geometry import Hull
from seakeep.hydro.strip import DOFS, assemble, row_weights
from seakeep.hydro.twofive.cross import CrossSection
from seakeep.hydro.twofive.grid import (
    MarchGeometry,
    MarchSettings,
    SurfaceGrid,
    march_geometry,
    shift,
    surface_and_steps,
    thin_geometry,
    verlet,
)
from seakeep.hydro.twofive.thin import march_thin
from seakeep.hydro.twofive.validity import longest_valid_wave

__all__ = [
    "RadiationMarch",
    "RadiationCoefficients",
    "assembled_coefficients",
    "march_radiation",
    "radiation_coefficients",
]


@dataclass(frozen=True)
class RadiationMarch:
    """Result of a linear 2.5D radiation march: sectional integrals along the hull.

    ``x`` (X,) marching stations [m, vessel frame], decreasing from the bow; ``h_sym`` (X, W, 2)
    ρ∫n3 Φ dl of the basis solutions Φ[n3], Φ[x n3]; ``h_anti`` (X, W, 2, 3) ρ∫n_k Φ dl, k =
    sway, roll, of Φ[n2], Φ[n4], Φ[x n2] — all complex, per unit normal velocity.
    ``edge_anti`` (X, W, 2, 3), for a plate shedding a vortex sheet from its keel, the part of
    dH/dx that is not ∂Φ/∂x: 2ρ n_k Φ(keel) dT/dx (Leibniz's rule — the jump at the keel is
    not zero with a sheet below it), or None. ``forward_speed`` U [m/s], ``rho`` [kg/m³], ``g``
    [m/s²] and ``settings`` are those the march was run with.
    """

    x: np.ndarray
    omega: np.ndarray
    h_sym: np.ndarray
    h_anti: np.ndarray
    forward_speed: float
    rho: float
    g: float
    settings: MarchSettings
    edge_anti: np.ndarray | None = None


@dataclass(frozen=True)
class RadiationCoefficients:
    """Added mass and damping of a :class:`RadiationMarch` (vessel frame, SI, e^{+iωt}).

    Attributes
    ----------
    dofs
        DOF names of the rows and columns.
    omega
        (W,) encounter frequencies [rad/s].
    added_mass, radiation_damping
        (W, n, n) A and B.
    section_added_mass, section_radiation_damping
        (X, W, n, n) their sectional distributions [per metre].
    x
        (X,) stations [m], increasing (stern to bow) as the hydro dataset wants.
    forward_speed
        U [m/s].
    """

    dofs: tuple
    omega: np.ndarray
    added_mass: np.ndarray
    radiation_damping: np.ndarray
    section_added_mass: np.ndarray
    section_radiation_damping: np.ndarray
    x: np.ndarray
    forward_speed: float


def march_radiation(
    hull: Hull,
    omega,
    *,
    forward_speed: float,
    rho: float = 1025.0,
    g: float = 9.81,
    settings: MarchSettings = MarchSettings(),
    symmetric=True,
    antisymmetric=True,
) -> RadiationMarch:
    """March the linear 2.5D radiation problems from the bow to the stern.

    Parameters
    ----------
    hull
        The hull at its calm waterline.
    omega
        (W,) encounter frequencies [rad/s] > 0.
    forward_speed
        U [m/s] > 0.
    rho, g
        Density [kg/m³] and gravity [m/s²].
    settings
        :class:`~seakeep.hydro.twofive.grid.MarchSettings`.
    symmetric, antisymmetric
        Which problems to march (heave/pitch, sway/roll/yaw).

    Examples
    --------
    A semicircular prism at Fn = 1 in heave; the coefficients of :func:`radiation_coefficients`
    are per unit motion:

    >>> from seakeep.hydro import Hull
    >>> hull = Hull.prismatic(section="semicircle", beam=0.2, draft=0.1, length=1.0)
    >>> res = march_radiation(hull, [20.0], forward_speed=3.13, settings=MarchSettings(n_body=12),
    ...                       antisymmetric=False)
    >>> rc = radiation_coefficients(res, dofs=("Heave",))
    >>> rc.added_mass.shape, bool(rc.radiation_damping[0, 0, 0] > 0)
    ((1, 1, 1), True)
    """
    w = np.asarray(omega, dtype=float)
    u = float(forward_speed)
    if not (math.isfinite(u) and u > 0):
        raise InputError(
            f"the 2.5D theory needs forward_speed > 0 m/s; got {forward_speed!r} "
            "(use a strip theory at U = 0)."
        )
    thin = thin_geometry(hull.calm)
    if thin is not None:
        sheet = march_thin(thin, w, u, rho=rho, g=g, settings=settings, antisymmetric=antisymmetric)
        return RadiationMarch(
            x=sheet.x,
            omega=w,
            h_sym=sheet.h_sym,
            h_anti=sheet.h_anti,
            forward_speed=u,
            rho=rho,
            g=g,
            settings=settings,
            edge_anti=sheet.edge_anti,
        )
    geom = march_geometry(hull.calm, settings.n_body)
    grid = _radiation_grid(geom, w, u, g, settings)
    h_sym = np.zeros((grid.x.size, w.size, 2), dtype=complex)
    h_anti = np.zeros((grid.x.size, w.size, 2, 3), dtype=complex)
    if symmetric:
        h_sym = _march_class(geom, grid, w, u, rho=rho, g=g, symmetric=True)
    if antisymmetric:
        h_anti = _march_class(geom, grid, w, u, rho=rho, g=g, symmetric=False)
    return RadiationMarch(
        x=grid.x, omega=w, h_sym=h_sym, h_anti=h_anti, forward_speed=u, rho=rho, g=g, settings=settings
    )


def _radiation_grid(geom: MarchGeometry, w, u, g, settings) -> SurfaceGrid:
    """The radiation march's surface and steps: wide enough that the waves of the transient (the
    long ones travel fast: √(g B) for waves as long as the beam) do not come back from the edge
    during the march; steps: the body data e^{iωt} sampled at ω Δt <= 0.4, and the Verlet scheme's
    stability limit Δt √(g k_max) < 2 kept with a factor 2 (k_max = π / the smallest surface panel)."""
    lam_long = longest_valid_wave(w, u, g)
    lam_short = 2 * math.pi * g / w.max() ** 2
    t_max = geom.length / u
    return surface_and_steps(
        settings,
        geom.span,
        g=g,
        u=u,
        width=max(8 * geom.beam, 1.5 * lam_long, 4 * math.sqrt(g * geom.beam) * t_max),
        hmax=lam_short / 12,
        dx_limits=(geom.length / 60, 0.4 * u / w.max()),
    )


def _march_class(geom: MarchGeometry, grid: SurfaceGrid, w, u, *, rho, g, symmetric: bool) -> np.ndarray:
    """March the basis solutions of one symmetry class: Φ[n3], Φ[x n3] (symmetric: returns
    h_sym (X, W, 2)) or Φ[n2], Φ[n4], Φ[x n2] (antisymmetric: h_anti (X, W, 2, 3))."""
    xs, times, offs, fs_mid = grid.x, grid.times, grid.offsets, grid.mid
    nw = w.size
    nbasis = 2 if symmetric else 3
    shape = (fs_mid.size, nw, nbasis)
    h = np.zeros((xs.size, nw, 2) if symmetric else (xs.size, nw, 2, 3), dtype=complex)
    iw = 1j * w
    cache = {}

    def section(k):
        if k not in cache:
            y, z = geom.y(xs[k]), geom.z(xs[k])
            cs = CrossSection.build(y, z, y[-1] + offs, symmetric=symmetric)
            cache.clear()
            cache[k] = (cs, y[-1])
        return cache[k]

    def bvp(k, phi_t):
        """Body potential Φ̃ and ∂Φ̃/∂z on the surface at station k for the surface potential
        Φ̃ (all with the integrating factor e^{iωt}: the body data become n e^{iωt})."""
        cs, bw = section(k)
        nb = cs.body_y.size
        data = _basis_flux(cs, xs[k], nw, symmetric) * np.exp(iw * times[k])[None, :, None]
        body, dz = cs.solve(data.reshape(nb, -1), phi_t.reshape(fs_mid.size, -1))
        return (cs, bw, body.reshape(nb, nw, nbasis)), dz.reshape(shape)

    def record(k, st, zeta_):
        cs, _, body_t = st
        body = body_t * np.exp(-iw * times[k])[None, :, None]  # back to Φ
        wts = 2 * rho * cs.body_length
        if symmetric:
            h[k] = np.einsum("n,nwb->wb", wts * cs.normal_z, body)
        else:
            n4 = cs.body_y * cs.normal_z - cs.body_z * cs.normal_y
            h[k, :, 0] = np.einsum("n,nwb->wb", wts * cs.normal_y, body)
            h[k, :, 1] = np.einsum("n,nwb->wb", wts * n4, body)

    def carry(k, st, phi_, zeta_):
        """Carry values on the free-surface points from one waterline position to the next:
        a fixed point y = b + d sits at offset d − db when the waterline moves out by db."""
        move = shift(fs_mid, section(k + 1)[1] - st[1], 3)
        return move(phi_), move(zeta_)

    # Störmer–Verlet on (Φ̃, ζ̃) = (Φ, ζ) e^{iωt}: the ω terms of (2.11)-(2.12) are exact, the
    # gravity-wave part symplectic — no growth of short waves for Δt √(g k_max) < 2
    verlet(times, g, np.zeros(shape, dtype=complex), np.zeros(shape, dtype=complex), bvp, record, carry)
    return h


def _basis_flux(cs: CrossSection, xv: float, nw: int, symmetric: bool) -> np.ndarray:
    """Body data of the basis solutions at one section: (n3, x n3) or (n2, n4, x n2), (Nb, W, nbasis)."""
    if symmetric:
        f = np.stack([cs.normal_z, xv * cs.normal_z], axis=-1)
    else:
        n4 = cs.body_y * cs.normal_z - cs.body_z * cs.normal_y
        f = np.stack([cs.normal_y, n4, xv * cs.normal_y], axis=-1)
    return np.broadcast_to(f[:, None, :], (f.shape[0], nw, f.shape[1])).astype(complex)


def radiation_coefficients(res: RadiationMarch, *, dofs=DOFS) -> RadiationCoefficients:
    """Added mass, damping and sectional distributions from a :class:`RadiationMarch`.

    The forward speed is the march's. Returns a :class:`RadiationCoefficients`.
    """
    u = res.forward_speed
    w = res.omega
    iw = 1j * w
    x = res.x[::-1]
    hs = res.h_sym[::-1]  # (X, W, 2): basis n3, x n3
    ha = res.h_anti[::-1]  # (X, W, 2 [sway, roll rows], 3 [n2, n4, x n2])
    # physical potentials' sectional integrals H_k'j(x) (X, W): rows sway, heave, roll
    heave = iw * hs[..., 0]
    pitch = -iw * hs[..., 1] + u * hs[..., 0]
    iw2 = iw[:, None]
    sway = iw2 * ha[..., 0]  # (X, W, 2): rows sway, roll
    roll = iw2 * ha[..., 1]
    yaw = iw2 * ha[..., 2] - u * ha[..., 0]
    col = {
        "Heave": {"Heave": heave},
        "Pitch": {"Heave": pitch},
        "Sway": {"Sway": sway[..., 0], "Roll": sway[..., 1]},
        "Roll": {"Sway": roll[..., 0], "Roll": roll[..., 1]},
        "Yaw": {"Sway": yaw[..., 0], "Roll": yaw[..., 1]},
    }
    row2d = {"Sway": "Sway", "Heave": "Heave", "Roll": "Roll", "Pitch": "Heave", "Yaw": "Sway"}

    ecol = {}
    if res.edge_anti is not None:
        ea = res.edge_anti[::-1]
        e_sway, e_roll, e_yaw = iw2 * ea[..., 0], iw2 * ea[..., 1], iw2 * ea[..., 2] - u * ea[..., 0]
        ecol = {
            "Sway": {"Sway": e_sway[..., 0], "Roll": e_sway[..., 1]},
            "Roll": {"Sway": e_roll[..., 0], "Roll": e_roll[..., 1]},
            "Yaw": {"Sway": e_yaw[..., 0], "Roll": e_yaw[..., 1]},
        }

    def sectional(k, j):
        h = col[j].get(row2d[k])  # None: symmetric and antisymmetric problems do not couple
        if h is None:
            return None
        e = ecol.get(j, {}).get(row2d[k])
        # the sheet's Leibniz term: the local force is w (iωH − U (dH/dx − E)), so + U w E
        return h.T, (None if e is None else u * row_weights(k, x)[0] * e.T)

    return assembled_coefficients(sectional, dofs, x, w, u)


def assembled_coefficients(sectional, dofs, x, w, u: float) -> RadiationCoefficients:
    """The :class:`RadiationCoefficients` of sectional integrals ``sectional(k, j)`` (the
    :func:`seakeep.hydro.strip.assemble` callback) on stations x (X,) at frequencies w (W,)."""
    am, bm, sam, sbm = assemble(sectional, dofs, x, w, u, leading_edge=True)
    return RadiationCoefficients(
        dofs=tuple(dofs),
        omega=readonly(w),
        added_mass=readonly(am),
        radiation_damping=readonly(bm),
        section_added_mass=readonly(sam),
        section_radiation_damping=readonly(sbm),
        x=readonly(x),
        forward_speed=u,
    )
