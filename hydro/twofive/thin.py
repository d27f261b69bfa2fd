"""The radiation march of a hull of zero thickness (Chapman's plate) with its trailing vortex sheet."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.conventions import RHO_SEA
from seakeep.hydro.twofive.cross import ThinSection
from seakeep.hydro.twofive.grid import (
    MarchSettings,
    MarchSpan,
    SurfaceGrid,
    ThinGeometry,
    surface_and_steps,
    verlet,
)
from seakeep.hydro.twofive.validity import longest_valid_wave

__all__ = ["ThinMarch", "march_thin", "impulsive_sway_mass"]


@dataclass(frozen=True)
class ThinMarch:
    """Sectional integrals of a thin-plate march, as in
    :class:`~seakeep.hydro.twofive.radiation.RadiationMarch` (h_sym is zero: a plate has no
    symmetric problem), with ``edge_anti`` the trailing sheet's Leibniz term."""

    x: np.ndarray
    h_sym: np.ndarray
    h_anti: np.ndarray
    edge_anti: np.ndarray | None


def impulsive_sway_mass(draft: float, *, rho: float = RHO_SEA) -> float:
    """m = 2ρT²/π [kg/m]: the impulsive (φ = 0 on the free surface) sway added mass per metre of a
    vertical plate of draft T [m] — the plate and its image moving oppositely. The plate's
    slender-wing limit (U → ∞ at fixed ω) is A22 = m L, B22 = U m (docs/validation.md §4)."""
    return 2.0 * rho * float(draft) ** 2 / math.pi


class _VortexSheet:
    """The vortex sheet below a plate's keel on the centreplane: nodes ``z`` (increasing, deepest
    first) and its frozen potential jump Φ̃ per panel ``phi`` (Nw, W, 3). Mutable working state of
    one march, never returned."""

    def __init__(self, nw: int):
        self.z = np.zeros(0)
        self.phi = np.zeros((0, nw, 3), dtype=complex)

    def nodes(self):
        """(z, Φ̃) of the sheet for the section solver, or (None, None) while it has no panel."""
        return (self.z, self.phi) if self.z.size >= 2 else (None, None)

    def follow_keel(self, cs: ThinSection, body_t: np.ndarray, lo: float, hi: float) -> None:
        """Keep the sheet ending at the next station's keel (from z = ``lo`` to ``hi``): where the
        keel rises, shed the plate's Φ̃ at the uncovered depths (frozen from then on); where it
        drops, the plate covers the sheet again and its top is cut off."""
        n, nw = body_t.shape[0], body_t.shape[1]
        z, ph = self.z, self.phi
        if hi > lo:  # the keel rises: shed [lo, hi]
            zn = np.linspace(lo, hi, max(2, int(math.ceil((hi - lo) / cs.body_length[0])) + 1))
            zm = 0.5 * (zn[:-1] + zn[1:])
            zp = np.concatenate([[lo], cs.body_z])
            vals = np.concatenate([body_t[:1], body_t], axis=0).reshape(n + 1, -1)
            new = np.stack(
                [np.interp(zm, zp, v.real) + 1j * np.interp(zm, zp, v.imag) for v in vals.T], axis=-1
            )
            self.z = np.concatenate([z[:-1], zn]) if z.size else zn
            self.phi = np.concatenate([ph, new.reshape(zm.size, nw, 3)], axis=0)
        elif hi < lo and z.size:  # the keel drops: the plate covers the sheet above hi
            m = int(np.searchsorted(z, hi))  # nodes z[:m] lie below the new keel
            self.z = np.append(z[:m], hi) if m >= 1 else np.zeros(0)
            self.phi = ph[: max(m, 1) - 1] if m >= 1 else ph[:0]


def _thin_grid(geom: ThinGeometry, w, u, g, settings: MarchSettings) -> SurfaceGrid:
    """Surface and steps of the plate's march, sized as the radiation march's with the draft as the beam."""
    n = settings.n_body
    t_max_draft = geom.max_draft
    length = geom.x_start - geom.x_end
    probe = ThinSection.build(t_max_draft, n, [0.0, t_max_draft])
    z_ref = np.concatenate([[-t_max_draft], np.cumsum(probe.body_length) - t_max_draft])
    span = MarchSpan(
        beam=t_max_draft,
        y_ref=np.zeros(n + 1),
        z_ref=z_ref,
        x_start=geom.x_start,
        x_end=geom.x_end,
        slope=0.0,
    )
    return surface_and_steps(
        settings,
        span,
        g=g,
        u=u,
        width=max(
            8 * t_max_draft,
            1.5 * longest_valid_wave(w, u, g),
            4 * math.sqrt(g * t_max_draft) * length / u,
        ),
        hmax=2 * math.pi * g / w.max() ** 2 / 12,
        dx_limits=(length / 60, 0.4 * u / w.max()),
    )


def march_thin(
    geom: ThinGeometry, w, u, *, rho, g, settings: MarchSettings, antisymmetric: bool
) -> ThinMarch:
    """The march of :func:`~seakeep.hydro.twofive.radiation.march_radiation` for a zero-thickness hull
    (Chapman's plate).

    Only the antisymmetric problems exist (a plate does not disturb a flow symmetric about
    it: heave and pitch are zero). Each station is a :class:`~seakeep.hydro.twofive.cross.ThinSection`
    of the local draft T(x). Where the draft shrinks aft — the plate's edge is then a trailing
    edge — the vortex sheet stays behind on the centreplane below the keel: its potential jump
    is the plate's at that depth when the edge left it (Kutta: the pressure is continuous at
    the trailing edge and across the sheet), carried unchanged with the e^{iωt} factor —
    (iω − U∂x)[φ] = 0 — so that with the integrating factor it is simply frozen. A plate of
    constant draft sheds its sheet only at its last station, where it has no upstream effect;
    the force keeps the last station's end term (:func:`seakeep.hydro.strip.assemble`).
    """
    n = settings.n_body
    nw = w.size
    grid = _thin_grid(geom, w, u, g, settings)
    xs, times, offs, fs_mid = grid.x, grid.times, grid.offsets, grid.mid
    h_sym = np.zeros((xs.size, nw, 2), dtype=complex)
    h_anti = np.zeros((xs.size, nw, 2, 3), dtype=complex)
    if not antisymmetric:
        return ThinMarch(x=xs, h_sym=h_sym, h_anti=h_anti, edge_anti=None)
    edge = np.zeros_like(h_anti)
    iw = 1j * w
    shape = (fs_mid.size, nw, 3)
    drafts = np.maximum(geom.draft(xs), 1e-9 * geom.max_draft)
    sheet = _VortexSheet(nw)

    def bvp(k, phi_t):
        wz, wph = sheet.nodes()
        cs = ThinSection.build(drafts[k], n, offs, wake_nodes_z=wz)
        zc = cs.collocation_z
        data = np.stack([np.ones_like(zc), -zc, np.full_like(zc, xs[k])], axis=-1)
        data = data[:, None, :] * np.exp(iw * times[k])[None, :, None]
        body, dz = cs.solve(
            data.reshape(n, -1),
            phi_t.reshape(fs_mid.size, -1),
            None if wz is None else wph.reshape(wph.shape[0], -1),
        )
        return (cs, body.reshape(n, nw, 3)), dz.reshape(shape)

    slope = geom.draft(xs, 1)

    def record(k, st, zeta_):
        cs, body_t = st
        body = body_t * np.exp(-iw * times[k])[None, :, None]
        wts = 2 * rho * cs.body_length
        h_anti[k, :, 0] = np.einsum("n,nwb->wb", wts, body)  # n2 = 1 on the port face
        h_anti[k, :, 1] = np.einsum("n,nwb->wb", -wts * cs.body_z, body)  # n4 = y n3 − z n2 = −z
        if cs.wake_z.size and slope[k] > 0:  # a sheet below: the jump at the keel is its (continuous) value
            edge[k, :, 0] = 2 * rho * slope[k] * body[0]
            edge[k, :, 1] = 2 * rho * slope[k] * drafts[k] * body[0]

    def carry(k, st, phi_, zeta_):
        sheet.follow_keel(st[0], st[1], -drafts[k], -drafts[k + 1])
        return phi_, zeta_

    verlet(times, g, np.zeros(shape, dtype=complex), np.zeros(shape, dtype=complex), bvp, record, carry)
    return ThinMarch(x=xs, h_sym=h_sym, h_anti=h_anti, edge_anti=edge)
