"""The steady flow of the 2.5D theory, marched from the bow: the linear theory (the seed's §3) here,
the nonlinear one in :mod:`seakeep.hydro.twofive.nonlinear`.

The steady potential φs and elevation ζs solve the linearised free-surface conditions in each
cross-plane as the hull passes through it; the pressure on the hull is ∂φs/∂t at fixed points of
the plane from its own boundary-value problem (:mod:`seakeep.hydro.twofive.moving_body`).
Forces, the wave profile, the march's energy balance and the pressure along each marched contour
are gathered in :class:`~seakeep.hydro.twofive.steady_flow.SteadyFlow`.
"""

from __future__ import annotations

import math

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError, check_option
from seakeep.hydro.geometry import Hull
from seakeep.hydro.twofive.cross import CrossSection
from seakeep.hydro.twofive.entry import EntrySettings
from seakeep.hydro.twofive.grid import (
    STEADY_CORNER_GRADING,
    MarchGeometry,
    MarchSettings,
    SurfaceGrid,
    march_geometry,
    shift,
    surface_and_steps,
    verlet,
)
from seakeep.hydro.twofive.moving_body import ContourMotion, potential_rate
from seakeep.hydro.twofive.nonlinear import nonlinear_flow
from seakeep.hydro.twofive.steady_flow import SteadyFlow
from seakeep.hydro.twofive.validity import froude_validity

integrate = lazy.module("scipy.integrate")

__all__ = ["SteadyFlow", "solve_steady"]


def solve_steady(
    hull: Hull,
    *,
    forward_speed: float,
    theory: str = "linear",
    heave: float = 0.0,
    pitch: float = 0.0,
    rho: float = 1025.0,
    g: float = 9.81,
    settings: MarchSettings = MarchSettings(),
    progress: bool = False,
) -> SteadyFlow:
    """The steady flow of the 2.5D theory: wave resistance, wave profile, vertical force.

    .. warning:: Validated against the self-similar wedge entry (V-prisms at trim, within 2 % where
       the immersion is at least half the transom's), ∂φ/∂t at fixed points, the march's exact
       energy balance (≤ 1 %) and the thin-hull limit (a strut of B/L = 0.01 within 1 % of
       :func:`seakeep.hydro.michell.slender_body_resistance` at Fn 0.7–2). The constant-panel
       error at the waterline point grows towards the bow (4–7 % at a quarter of the transom's
       immersion), and finite-beam hulls at Fn ≥ 1.5 move by 2–3 % with the panels
       (docs/validation.md §4). Warns (ValidityWarning) below Fn 0.5.

    The linear theory (the seed's §3): (2.3), (2.4) linearised at z = 0,

        ∂φs/∂ξ = −(g/U) ζs,    ∂ζs/∂ξ = (1/U) ∂φs/∂z,

    (the kinematic condition's sign as the physics gives it — ζ_t = φ_z in the 2D+t picture; the
    seed's printed (2.4) carries a minus that its own (2.12) does not), marched from the bow with
    φs = ζs = 0 (2.6) and the body condition (2.5), ∂φs/∂N = U n1/|n_2D| in the vessel frame: the
    normal velocity −U ∂P/∂x · N of the section contour as the hull passes through the plane.

    The pressure is p = ρ U ∂φs/∂x = −ρ ∂φs/∂t at fixed points of the cross-plane. It is found from
    a boundary-value problem, not by differencing φs in time (which amplified the step-to-step
    jitter of the surface values): ∂φs/∂t's own hull condition on a moving, deforming contour has
    besides the rate of the panels' flux the terms of the boundary moving through the field and of
    the turning normal, and is singular at the waterline point; :mod:`seakeep.hydro.twofive.moving_body`
    derives it and solves instead for the harmonic χ = ∂φs/∂t + W·∇φs, W a conformal velocity
    field that moves the keel and the waterline point as the contour does. (Before issue 16 the
    flux rate alone was used: exact for a thin strut, but on a V-prism at trim it gave a pressure
    that vanished with g.) The contours are resampled by arc length without corner splitting, so
    that their nodes move smoothly from station to station when the waterline crosses a knuckle
    (with corners kept, the panel shares jumped there and the sectional force spiked by ±2000 N/m).

    Parameters
    ----------
    hull
        The hull.
    forward_speed
        U [m/s] > 0.
    theory
        "linear", or "nonlinear": each cross-plane the nonlinear water entry of the whole section
        (exact surface conditions on the moving surface, the thin jet cut, the spray root as the
        ``wave_profile``; :mod:`seakeep.hydro.twofive.nonlinear`). On the self-similar wedge
        entry (V-prisms at trim) its force is within 3–4 %, its peak pressure within 5 % and the
        peak's height within 0.02 h; but the answer moves with the jet cut (on the default vessel
        at Fn 1.14 the spray root by 20 %), it does not tend to the linear theory on thin hulls
        (R_w 13–18 % lower), and a spray root that reaches a hard chine or the deck stops it with
        an error (docs/validation.md §4: issue 17 is not finished).
    heave, pitch
        Attitude [m, up] and [rad, positive bow down]: the paper's 1.62° trim (stern down) is
        ``pitch=-radians(1.62)``.
    rho, g
        Density [kg/m³] and gravity [m/s²].
    settings
        :class:`~seakeep.hydro.twofive.grid.MarchSettings` (``n_body``, free-surface panels, step)
        for the linear theory; :class:`~seakeep.hydro.twofive.entry.EntrySettings` for the
        nonlinear one (default ``EntrySettings()``).
    progress
        Show a progress bar (tqdm) over the stations of the nonlinear march (the linear theory
        takes a second or two and shows none).

    Examples
    --------
    A Wigley hull at Fn = 1 with the default settings: the wave resistance [N] and the march's
    energy balance ``wave_resistance + quadratic_resistance + waterline_energy = wake_energy``,
    which the linear 2D+t problem satisfies exactly (here to 0.7 %):

    >>> import math
    >>> from seakeep.hydro import Hull
    >>> hull = Hull.wigley(length=2.0, beam=0.2, draft=0.125)
    >>> flow = solve_steady(hull, forward_speed=math.sqrt(9.81 * 2.0))
    >>> round(flow.wave_resistance, 1)
    11.9
    >>> balance = flow.wave_resistance + flow.quadratic_resistance + flow.waterline_energy
    >>> bool(abs(balance - flow.wake_energy) < 0.01 * flow.wake_energy)
    True
    """
    check_option("theory", theory, ("linear", "nonlinear"))
    u = float(forward_speed)
    if not (math.isfinite(u) and u > 0):
        raise InputError(f"forward_speed must be > 0 m/s; got {forward_speed!r}.")
    froude_validity(hull, u, g)
    wet = hull.wetted(heave=heave, pitch=pitch)
    if theory == "nonlinear":
        if settings == MarchSettings():
            settings = EntrySettings()
        if not isinstance(settings, EntrySettings):
            raise InputError(
                f"the nonlinear steady theory takes EntrySettings; got {type(settings).__name__} "
                "(MarchSettings is for theory='linear')."
            )
        return nonlinear_flow(
            hull,
            forward_speed=u,
            heave=heave,
            pitch=pitch,
            rho=rho,
            g=g,
            settings=settings,
            transom_resistance=_transom_resistance(wet, rho=rho, g=g),
            progress=progress,
        )
    geom = march_geometry(wet, settings.n_body, corner_deg=180.0)
    grid = _steady_grid(geom, u, g, settings)
    march = _SteadyMarch(
        geom, grid, u=u, rho=rho, g=g, spacing=float(np.mean(np.diff(wet.x))), n_body=settings.n_body
    )
    phi = np.zeros((grid.mid.size, 1))
    verlet(grid.times, g, phi, np.zeros_like(phi), march.bvp, march.record, march.carry)
    return march.result(
        theory=theory,
        transom_resistance=_transom_resistance(wet, rho=rho, g=g),
        heave=heave,
        pitch=pitch,
        settings=settings,
    )


def _steady_grid(geom: MarchGeometry, u, g, settings) -> SurfaceGrid:
    """Surface and steps of the steady march; its waves are the diverging ones, shorter than the
    transverse wavelength 2πU²/g."""
    lam = 2 * math.pi * u * u / g
    t_max = geom.length / u
    return surface_and_steps(
        settings,
        geom.span,
        g=g,
        u=u,
        width=max(8 * geom.beam, 2 * lam, 4 * math.sqrt(g * geom.beam) * t_max),
        hmax=lam / 24,
        dx_limits=(geom.length / 80,),
        corner=STEADY_CORNER_GRADING,
    )


class _SteadyMarch:
    """The steady march's boundary-value problem, what it records at each station and the
    carrying of the surface values; working state of one :func:`solve_steady` call."""

    def __init__(self, geom: MarchGeometry, grid: SurfaceGrid, *, u, rho, g, spacing, n_body):
        self.geom, self.grid = geom, grid
        self.u, self.rho, self.g, self.spacing = u, rho, g, spacing
        nx = grid.x.size
        self.flux = np.zeros((nx, n_body))
        self.normal_z = np.zeros_like(self.flux)
        self.panel_length = np.zeros_like(self.flux)
        self.pressure = np.zeros_like(self.flux)
        self.nodes_y = np.zeros((nx, n_body + 1))  # the contour nodes of each station (section_pressure)
        self.nodes_z = np.zeros_like(self.nodes_y)
        self.quadratic = np.zeros_like(
            self.flux
        )  # ½ρ|∇φ|² on the hull: the pressure the linear theory leaves out
        self.zeta = np.zeros((nx, grid.mid.size))
        self.wake = 0.0

    def contour_flux(self, xv):
        """Normal velocity −U ∂P/∂x · N of the contour at x, at its panel midpoints."""
        py, pz, u = self.geom.y, self.geom.z, self.u
        y, z = py(xv), pz(xv)
        dy, dz = py(xv, 1), pz(xv, 1)
        ly, lz = np.diff(y), np.diff(z)
        ln = np.hypot(ly, lz)
        ny_, nz_ = lz / ln, -ly / ln
        vy_, vz_ = -u * 0.5 * (dy[:-1] + dy[1:]), -u * 0.5 * (dz[:-1] + dz[1:])
        return vy_ * ny_ + vz_ * nz_

    def flux_rate(self, k):
        """The rate of the contour's flux at fixed nodes, for the boundary-value problem of
        :func:`seakeep.hydro.twofive.moving_body.potential_rate` (the full condition on a moving,
        deforming contour), by a central difference in x over ± one station spacing: it holds
        ∂²P/∂x², which the C¹ interpolation of the stations makes jump at every station (with a
        difference step of 10⁻⁴ L the sectional force jittered from station to station and F3 moved
        by 12 % between 81 and 161 stations; over a spacing, within 2 %)."""
        xs = self.grid.x
        xa, xb = min(xs[k] + self.spacing, self.geom.x_start), max(xs[k] - self.spacing, self.geom.x_end)
        return -self.u * (self.contour_flux(xa) - self.contour_flux(xb)) / (xa - xb)

    def bvp(self, k, phi_):
        py, pz, u = self.geom.y, self.geom.z, self.u
        xk = self.grid.x[k]
        y, z = py(xk), pz(xk)
        dy, dz_ = py(xk, 1), pz(xk, 1)
        cs = CrossSection.build(y, z, y[-1] + self.grid.offsets, symmetric=True)
        # velocity of the contour at the panel midpoints, V = -U dP/dx; its normal part is the flux
        vy, vz = -u * 0.5 * (dy[:-1] + dy[1:]), -u * 0.5 * (dz_[:-1] + dz_[1:])
        flux = vy * cs.normal_y + vz * cs.normal_z
        body, dphidz = cs.solve(flux[:, None], phi_)
        motion = ContourMotion(y=y, z=z, vy=-u * dy, vz=-u * dz_, dvn_dt=self.flux_rate(k))
        return (cs, y[-1], flux, body[:, 0], phi_, dphidz, motion), dphidz

    def record(self, k, st, zeta_):
        """p = −ρ ∂φ/∂t on the hull at fixed points of the plane, and ½ρ|∇φ|² there."""
        cs, _, flux, body, phi_, dz, motion = st
        rho, g = self.rho, self.g
        self.flux[k] = flux
        rate = potential_rate(cs, motion, body, phi_[:, 0], -g * zeta_[:, 0])
        self.pressure[k] = -rho * rate.hull
        self.quadratic[k] = 0.5 * rho * (rate.tangential_velocity**2 + flux**2)
        if k in (
            0,
            self.grid.x.size - 1,
        ):  # the energy per metre in the plane (both sides), first and last section
            kinetic = (
                0.5
                * rho
                * (np.sum(phi_[:, 0] * dz[:, 0] * cs.fs_length) - np.sum(body * flux * cs.body_length))
            )
            energy = 2 * (kinetic + 0.5 * rho * g * np.sum(zeta_[:, 0] ** 2 * cs.fs_length))
            self.wake += energy if k else -energy
        self.normal_z[k], self.panel_length[k] = cs.normal_z, cs.body_length
        self.nodes_y[k], self.nodes_z[k] = motion.y, motion.z
        self.zeta[k] = zeta_[:, 0]

    def carry(self, k, st, phi_, zeta_):
        db = float(self.geom.y(self.grid.x[k + 1])[-1]) - st[1]
        move = shift(self.grid.mid, db, 2, span=2 * abs(db))
        return move(phi_), move(zeta_)

    def result(self, *, theory, transom_resistance, heave, pitch, settings) -> SteadyFlow:
        """Forces, the wave profile and the energy balance of the recorded march."""
        u, rho, g = self.u, self.rho, self.g
        xs, p, ln = self.grid.x, self.pressure, self.panel_length
        f3 = -2 * np.sum(p * self.normal_z * ln, axis=1)
        rx = 2 * np.sum(p * self.flux / u * ln, axis=1)
        rq = -2 * np.sum(self.quadratic * self.flux / u * ln, axis=1)
        # the potential energy the linear surface z = 0 gives up or takes on where the waterline point
        # moves over it: −ρ g ζ_wl² ḃ per unit time, both sides (ḃ = −U ∂b/∂x)
        zeta_wl_all = 1.5 * self.zeta[:, 0] - 0.5 * self.zeta[:, 1]  # extrapolated to the waterline point
        rwl = -rho * g * zeta_wl_all**2 * (-u * self.geom.y(xs, 1)[:, -1]) / u
        order = np.argsort(xs)
        xo = xs[order]
        f3o = f3[order]
        return SteadyFlow(
            theory=theory,
            forward_speed=u,
            wave_resistance=float(integrate.simpson(rx[order], x=xo)),
            wave_profile=(xo, zeta_wl_all[order]),
            vertical_force_per_length=(xo, f3o),
            vertical_force=float(integrate.simpson(f3o, x=xo)),
            pitch_moment=float(integrate.simpson(-xo * f3o, x=xo)),
            surface_y=self.grid.mid,
            surface_elevation=self.zeta[order],
            x=xo,
            transom_resistance=transom_resistance,
            quadratic_resistance=float(integrate.simpson(rq[order], x=xo)),
            waterline_energy=float(integrate.simpson(rwl[order], x=xo)),
            wake_energy=float(self.wake),
            heave=heave,
            pitch=pitch,
            rho=rho,
            g=g,
            settings=settings,
            contour_y=tuple(self.nodes_y[order]),
            contour_z=tuple(self.nodes_z[order]),
            contour_pressure=tuple(p[order]),
        )


def _transom_resistance(wet, *, rho, g):
    """ρ g A z̄ of the aftmost wetted section when it has breadth (an immersed transom), else 0."""
    aft = wet.sections[0]
    if aft.y.size < 2 or aft.half_breadth <= 0.0 or aft.area <= 0.0:
        return 0.0
    return float(rho * g * aft.area * (aft.waterline_z - aft.centroid_z))
