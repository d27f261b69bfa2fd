"""The nonlinear water entry of a moving, deforming section: one cross-plane of the nonlinear 2D+t
steady flow (the seed's §2, eqs. 2.2–2.6 with the exact surface conditions).

With t = (x_bow − x)/U each cross-plane sees the hull's section move through it with V = −U ∂P/∂x.
The potential is harmonic below the free surface; on the wetted contour ∂φ/∂N = V·N (2.5); on the
free surface the pressure is atmospheric and the surface moves with the fluid (2.3), (2.4), which
for surface nodes that move with the fluid read

    dX/dt = ∇φ,        dφ/dt = ½|∇φ|² − g z.

The march (Zhao & Faltinsen 1993, JFM 246, "Water entry of two-dimensional bodies"):

* the free surface is a chain of nodes moving with the fluid, the first of them — the contact
  node — on the hull, where it carries both conditions and slides along the contour (its
  velocity is the least-squares fit of the body condition V·N and the tangential derivatives of
  φ along the surface and along the hull);
* each stage of the classical fourth-order Runge–Kutta scheme solves the cross-plane problem of
  :class:`~seakeep.hydro.twofive.cross.CrossSection` (constant panels, far-field dipole);
* after each step the chain is redistributed by arc length (cubic Hermite in y, z, φ), its
  panels exactly ``first_panel`` next to the hull and growing geometrically outwards;
* **the spray**: the thin jet a flared section throws up the hull is cut where its outer face
  meets the hull at less than ``cut_angle`` or has pinched off against it, and a thin air wedge
  between the hull and the water is closed; the surface then meets the hull by the same rule
  that places the contact node at every step (:mod:`~seakeep.hydro.twofive.spray`). The jet's
  mass and momentum are lost with it;
* **the spray root** (the "local solid waterline", the spray disregarded) is the first surface
  node, walking from the contact node, whose segment no longer runs down the hull;
* **chines**: when the contact node reaches a hard chine the flow separates there: the node is
  held at the chine and moves with it;
* **the deck**: a contact node that reaches the top of the contour raises :class:`DeckWettedError`.

The pressure on the hull is p = −ρ(∂φ/∂t + ½|∇φ|² + g z), ∂φ/∂t at fixed points from the time
history of the body potential at the contour's material points (:meth:`WaterEntry.march`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seakeep.errors import ComputationError, InputError
from seakeep.hydro.twofive.cross import CrossSection
from seakeep.hydro.twofive.entry_pressure import BodySample, hull_pressure
from seakeep.hydro.twofive.spray import (
    ChineWettedError,
    Contour,
    DeckWettedError,
    close_index,
    closing_rate,
    cut_index,
    graded_offsets,
    grading,
    hermite,
    hull_gap,
    meet,
    node_derivative,
    smooth5,
    spray_root_index,
    touch_index,
)

#: How far [panels] the contact rule extends the surface to meet the hull (:meth:`WaterEntry._contact`).
REACH = 6.0
#: A surface node within this fraction of the first panel of the hull touches it (:func:`touch_index`).
TOUCH = 0.02

__all__ = ["EntrySettings", "EntryState", "WaterEntry"]


@dataclass(frozen=True)
class EntrySettings:
    """Numerical settings of the nonlinear water entry (lengths in metres).

    n_body
        Panels on the wetted half-contour.
    cut_angle
        Fluid angle [deg] below which the jet's outer face counts as jet and is cut.
    growth
        Ratio of neighbouring free-surface panels outwards.
    first_panel
        Size of the free-surface panels next to the hull as a fraction of the mean wetted panel.
    smooth
        The surface is smoothed (five-point, Longuet-Higgins & Cokelet 1976) whenever t has grown
        by this fraction since the last smoothing — by time, not by step, so that the smoothing's
        cumulative effect does not depend on the step; 0 for none.
    cfl
        Step as a fraction of the time in which the surface panels deform by their own length
        (the relative velocity of neighbouring nodes over the panel's length).
    """

    n_body: int = 24
    cut_angle: float = 20.0
    growth: float = 1.15
    first_panel: float = 0.3
    cfl: float = 0.2
    smooth: float = 0.01


@dataclass(frozen=True)
class EntryState:
    """The free surface of one cross-plane: nodes (y, z) [m] and potential φ [m²/s], the contact
    node first, the far node (on z = 0) last."""

    t: float
    y: np.ndarray
    z: np.ndarray
    phi: np.ndarray


class WaterEntry:
    """The nonlinear water entry of a section moving as ``body(t)`` gives it (a :class:`Contour`).

    Parameters
    ----------
    body
        Callable t [s] → :class:`Contour`.
    width
        Extent of the free surface beyond the keel [m] (its far node stays on z = 0).
    g
        Gravity [m/s²].
    panel_max
        Largest free-surface panel [m] (a fraction of the shortest wave that matters).
    settings
        :class:`EntrySettings`.
    """

    def __init__(
        self,
        body,
        *,
        width: float,
        g: float,
        panel_max: float,
        settings=EntrySettings(),
    ):
        self.body, self.width, self.g = body, float(width), float(g)
        self.panel_max, self.settings = float(panel_max), settings
        self.cuts = 0
        self.closures = 0  # thin air wedges closed onto the hull
        self._smoothed = 0.0
        self.samples = ()  # the BodySample of every sub-step of the last march

    # ----------------------------------------------------------------- the start
    def start(self, t0: float) -> EntryState:
        """The surface at rest (2.6) at t0: z = 0 from the contour's calm intersection outwards."""
        c = self.body(t0)
        if c.z[0] >= 0:
            raise InputError(f"the section is not immersed at t0 = {t0:g} s (keel z = {c.z[0]:g} m).")
        k = int(np.argmax(c.z >= 0))
        if k == 0:
            raise DeckWettedError(f"the section is submerged to its deck at t = {t0:g} s.")
        f = -c.z[k - 1] / (c.z[k] - c.z[k - 1])
        b = c.y[k - 1] + f * (c.y[k] - c.y[k - 1])
        y = self._chain(b, self._first(c.arc[k - 1] + f * (c.arc[k] - c.arc[k - 1])))
        return EntryState(t=t0, y=y, z=np.zeros_like(y), phi=np.zeros_like(y))

    def _first(self, s_wet: float) -> float:
        st = self.settings
        return st.first_panel * s_wet / st.n_body

    def _chain(self, b: float, h0: float) -> np.ndarray:
        """Offsets along the surface from the contact node out to the far node (geometric)."""
        return graded_offsets(b, self.width, h0, growth=self.settings.growth, largest=self.panel_max)

    # ----------------------------------------------------------------- one solve
    def _wetted(self, c: Contour, s_c: float):
        """Wetted nodes (keel → contact) and their velocities."""
        s = s_c * grading(self.settings.n_body, self.settings.first_panel)
        return c.at(s), s

    def solve(self, st: EntryState):
        """The cross-plane problem at the state's instant: the section, the body and surface
        solutions and the velocity of every surface node."""
        c = self.body(st.t)
        s_c = c.locate(st.y[0], st.z[0])
        (by, bz, bvy, bvz), s_nodes = self._wetted(c, s_c)
        fy, fz = st.y.copy(), st.z.copy()
        fy[0], fz[0] = by[-1], bz[-1]
        cs = CrossSection.build(by, bz, fy, symmetric=True, fs_nodes_z=fz)
        flux = 0.5 * (bvy[:-1] + bvy[1:]) * cs.normal_y + 0.5 * (bvz[:-1] + bvz[1:]) * cs.normal_z
        fphi = 0.5 * (st.phi[:-1] + st.phi[1:])
        body_phi, dphidn = cs.solve(flux[:, None], fphi[:, None])
        body_phi, q = body_phi[:, 0], -dphidn[:, 0]  # q = ∂φ/∂N, N into the fluid
        uy, uz = self._velocities(cs, st, fy, fz, q)
        return (c, cs, s_c, s_nodes, flux, body_phi, q, fy, fz), (uy, uz)

    def _velocities(self, cs, st, fy, fz, q):
        """∇φ at the surface nodes: φ_s along the chain and ∂φ/∂N interpolated to the nodes (at
        the contact node extrapolated from the first two panels); the far node is held."""
        ln = np.hypot(np.diff(fy), np.diff(fz))
        ny, nz = cs.fs_normal_y, cs.fs_normal_z
        phs = node_derivative(st.phi, ln)
        nn_y = np.concatenate([[ny[0]], ny[:-1] * ln[1:] + ny[1:] * ln[:-1], [ny[-1]]])
        nn_z = np.concatenate([[nz[0]], nz[:-1] * ln[1:] + nz[1:] * ln[:-1], [nz[-1]]])
        nrm = np.hypot(nn_y, nn_z)
        nn_y, nn_z = nn_y / nrm, nn_z / nrm
        inner = (q[:-1] * ln[1:] + q[1:] * ln[:-1]) / (ln[:-1] + ln[1:])
        qn = np.concatenate([[1.5 * q[0] - 0.5 * q[1]], inner, [q[-1]]])
        ty, tz = -nn_z, nn_y
        uy, uz = phs * ty + qn * nn_y, phs * tz + qn * nn_z
        uy[-1] = uz[-1] = 0.0
        return uy, uz

    # ----------------------------------------------------------------- the march
    def _rate(self, st: EntryState, uy, uz, node_v):
        """d(y, z, φ)/dt of the surface nodes (node velocity ``node_v``, fluid velocity u)."""
        vy, vz = node_v
        dphi = vy * uy + vz * uz - 0.5 * (uy * uy + uz * uz) - self.g * st.z
        return vy, vz, dphi

    def _derivative(self, st: EntryState):
        sol, (uy, uz) = self.solve(st)
        vy, vz = uy.copy(), uz.copy()
        vy[-1] = vz[-1] = 0.0
        return sol, (uy, uz), self._rate(st, uy, uz, (vy, vz))

    def _advance(self, st: EntryState, dt: float, k) -> EntryState:
        new = EntryState(t=st.t + dt, y=st.y + dt * k[0], z=st.z + dt * k[1], phi=st.phi + dt * k[2])
        return self._contact(new)

    def _contact(self, st: EntryState) -> EntryState:
        """The contact node where the surface through nodes 2 and 1, extended, meets the hull
        (Zhao & Faltinsen 1993), with φ extrapolated along it; beyond :data:`REACH` panels (a
        surface along the hull: on the default vessel's afterbody the line met the hull 0.1 m off,
        at the keel, and the chain folded onto it) node 1's foot."""
        c = self.body(st.t)
        oy, oz = st.y[1], st.z[1]
        dy, dz = st.y[1] - st.y[2], st.z[1] - st.z[2]
        lam = meet(c, oy, oz, dy, dz, reach=REACH)
        y, z, phi = st.y.copy(), st.z.copy(), st.phi.copy()
        if lam is None:
            y[0], z[0] = (float(v) for v in c.at(c.locate(oy, oz))[:2])
            phi[0] = phi[1]
        else:
            y[0], z[0] = oy + lam * dy, oz + lam * dz
            phi[0] = phi[1] + lam * (phi[1] - phi[2])
        return EntryState(t=st.t, y=y, z=z, phi=phi)

    def step(self, st: EntryState, t_next: float, record=None) -> EntryState:
        """March to t_next with RK4 sub-steps (CFL-limited: panels deforming, nodes closing on the
        hull), tidying after each; ``record(state, solution)`` sees every sub-step's start."""
        while st.t < t_next - 1e-12 * max(1.0, abs(t_next)):
            sol, (uy, uz), k1 = self._derivative(st)
            if record is not None:
                record(st, sol)
            ln = np.hypot(np.diff(st.y), np.diff(st.z))
            strain = np.hypot(np.diff(uy), np.diff(uz)) / ln  # the rate at which a panel deforms
            closing = closing_rate(sol[0], st.y, st.z, uy, uz, upto=self._upto(st.y))
            rate = max(float(strain.max()), closing, 1e-12)
            dt = min(t_next - st.t, self.settings.cfl / rate)
            if dt < 1e-7 * max(st.t, 1e-12) and t_next - st.t > dt:
                raise ComputationError(
                    f"the water entry stalled at t = {st.t:.6g} s: the surface deforms at "
                    f"{rate:.3g} /s, a step of {dt:.3g} s (a surface panel has collapsed); "
                    "a larger EntrySettings.cut_angle or another attitude may avoid it"
                )
            k2 = self._derivative(self._advance(st, 0.5 * dt, k1))[2]
            k3 = self._derivative(self._advance(st, 0.5 * dt, k2))[2]
            k4 = self._derivative(self._advance(st, dt, k3))[2]
            kk = tuple((a + 2 * b + 2 * c_ + d) / 6 for a, b, c_, d in zip(k1, k2, k3, k4))
            st = self._tidy(self._advance(st, dt, kk))
        return st

    def _tidy(self, st: EntryState) -> EntryState:
        """Put the contact node on the hull, trim the surface next to it, redistribute: a jet that
        has pinched off against the hull (:func:`~seakeep.hydro.twofive.spray.touch_index`) or
        runs along it within the cut angle is cut, a thin air wedge is closed. A jet whose foot
        passes a hard chine or the deck edge is cut back to the spray root (the spray leaves the
        hull there); a spray root that reaches either stops the march with an error."""
        c = self.body(st.t)
        arc = c.arc
        st = self._contact(st)
        s_c = c.locate(st.y[0], st.z[0])
        top = arc[-1] * (1 - 1e-9) if c.chine is None else c.chine * arc[-1]
        if s_c >= top:
            j = spray_root_index(c, st.y, st.z, upto=self._upto(st.y))
            if j == 0 or c.locate(st.y[j], st.z[j]) >= top * (1 - 1e-6):
                if c.chine is not None:
                    raise ChineWettedError(
                        f"the spray root reached a hard chine at t = {st.t:.6g} s: the flow separates there, "
                        "which the nonlinear march does not model yet (docs/validation.md §4)"
                    )
                raise DeckWettedError(f"the spray root reached the deck edge at t = {st.t:.6g} s")
            self.cuts += 1
            return self._redistribute(*self._trim(c, st, j, s_c))
        eps, upto = self.settings.cut_angle, self._upto(st.y)
        j = touch_index(c, st.y, st.z, gap=TOUCH * self._first(s_c), upto=upto)
        if j > 0:
            self.cuts += 1
            st, s_c = self._trim(c, st, j, s_c)
        j = cut_index(c, st.y, st.z, cut_angle=eps, upto=upto)
        if j > 0:
            self.cuts += 1
            st, s_c = self._trim(c, st, j, s_c)
        else:
            j = close_index(c, st.y, st.z, cut_angle=eps, upto=upto)
            if j > 0:
                self.closures += 1
                st, s_c = self._trim(c, st, j, s_c)
        return self._redistribute(st, s_c)

    def _trim(self, c: Contour, st: EntryState, j: int, s_c: float):
        """The surface from node j on, and the contact node's arc length [m]: node j's foot if it
        lies on the hull, else where the surface from node j meets it (the contact rule)."""
        y, z = st.y, st.z
        gap, s_j = hull_gap(c, y[j], z[j])
        if gap < TOUCH * self._first(s_c):
            fy, fz = (float(v) for v in c.at(s_j)[:2])
            st = EntryState(t=st.t, y=np.r_[fy, y[j + 1 :]], z=np.r_[fz, z[j + 1 :]], phi=st.phi[j:])
        else:  # node 0 holds the place of the contact node that _contact puts
            y, z = np.r_[0.0, y[j:]], np.r_[0.0, z[j:]]
            st = self._contact(EntryState(t=st.t, y=y, z=z, phi=np.r_[st.phi[j], st.phi[j:]]))
        return st, c.locate(st.y[0], st.z[0])

    def _redistribute(self, st: EntryState, s_c: float) -> EntryState:
        """Nodes by arc length, the panels ``first_panel`` next to the hull and growing outwards
        (:func:`~seakeep.hydro.twofive.spray.graded_offsets`), the contact and far nodes kept."""
        ln = np.hypot(np.diff(st.y), np.diff(st.z))
        s = np.concatenate([[0.0], np.cumsum(ln)])
        d = graded_offsets(0.0, s[-1], self._first(s_c), growth=self.settings.growth, largest=self.panel_max)
        f = np.stack([st.y, st.z, st.phi])
        if self.settings.smooth and st.t >= self._smoothed * (1 + self.settings.smooth):
            self._smoothed = st.t
            f = smooth5(f)
        new = hermite(s, f, d)
        new[:, 0], new[:, -1] = f[:, 0], (st.y[-1], 0.0, st.phi[-1])
        return EntryState(t=st.t, y=new[0], z=new[1], phi=new[2])

    # ----------------------------------------------------------------- the pressure
    def sample(self, st: EntryState, sol) -> BodySample:
        """What the pressure needs of one solved instant (see :class:`BodySample`)."""
        c, cs, s_c, s_nodes, flux, body_phi = sol[:6]
        lab = s_nodes / c.arc[-1]
        mid = 0.5 * (lab[:-1] + lab[1:])
        _, _, vy, vz = c.at(mid * c.arc[-1])
        j = spray_root_index(c, st.y, st.z, upto=self._upto(st.y))
        s_root = min(c.locate(st.y[j], st.z[j]), s_nodes[-1])
        root = tuple(float(v) for v in c.at(s_root)[:2])
        below = np.clip((s_root - s_nodes[:-1]) / np.diff(s_nodes), 0.0, 1.0)
        dt = 1e-4 * max(st.t, 1e-9)
        ca, cb = self.body(st.t + dt), self.body(max(st.t - dt, 0.0))
        span = st.t + dt - max(st.t - dt, 0.0)
        arc, calm = float(c.arc[-1]), c.calm_arc()
        stretch = (ca.arc[-1] - cb.arc[-1]) / span / arc - (ca.calm_arc() - cb.calm_arc()) / span / calm
        return BodySample(
            t=st.t,
            label=mid,
            phi=body_phi,
            contact_phi=float(st.phi[0]),
            y=cs.body_y,
            z=cs.body_z,
            normal_y=cs.normal_y,
            normal_z=cs.normal_z,
            length=cs.body_length,
            flux=flux,
            vy=vy,
            vz=vz,
            spray_root=root,
            contact=(float(st.y[0]), float(st.z[0])),
            cuts=self.cuts,
            below=below,
            arc=arc,
            calm=calm,
            stretch=stretch,
        )

    def march(self, times, *, rho: float, window: float = 0.08, progress=None) -> list:
        """March from rest through ``times`` (increasing, the first the start) and the hull
        pressure at each (:class:`EntrySolution`).

        ∂φ/∂t at fixed points is Dφ/Dt at the contour's material points (the labels) less V·∇φ;
        Dφ/Dt is the slope of a least-squares quadratic in time through the body potentials of
        every sub-step within ± ``window`` × t (at least the two sub-steps either side). A
        boundary-value problem for φ_t, whose surface data −½|∇φ|² are taken where the cut
        jet's velocities are least accurate, gave a wedge-entry force 28 % high
        (docs/validation.md §4); the body potential is what the march computes best.
        """
        times = np.asarray(times, float)
        st = self.start(float(times[0]))
        hist = []

        def keep(state, sol):
            hist.append(self.sample(state, sol))

        for i, tk in enumerate(times[1:]):
            st = self.step(st, float(tk), record=keep)
            if progress is not None:
                progress(i + 1)
        sol, _ = self.solve(st)
        keep(st, sol)
        self.samples = tuple(hist)
        ts = np.array([h.t for h in hist])
        near = [int(np.argmin(np.abs(ts - tk))) for tk in times]
        return [hull_pressure(hist, k, window=window, rho=rho, g=self.g) for k in near]

    def _upto(self, y) -> int:
        """How far along the surface the jet and the spray root are looked for."""
        return min(y.size - 1, 4 * self.settings.n_body)
