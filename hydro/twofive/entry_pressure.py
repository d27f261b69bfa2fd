"""The hull pressure of the nonlinear water entry from the march's history of the body potential.

p = −ρ(∂φ/∂t + ½|∇φ|²) (the calm-water −ρ g z excluded) with ∂φ/∂t at fixed points of the plane
= Dφ/Dt at the contour's material points (its labels: fractional arc length of the whole contour)
less V·∇φ, V the contour's velocity there. Dφ/Dt is the slope of a least-squares quadratic in time
through the body potentials of the march's sub-steps around the instant. (A boundary-value problem
for ∂φ/∂t, whose surface data −½|∇φ|² are needed where the cut jet's velocities are least
accurate, gave the wedge-entry force 28 % high: docs/validation.md §4.)

The hull above the spray root is under the jet, which is at the atmospheric pressure (a thin
jet's pressure is of the order of its thickness times its curvature): there the dynamic pressure is
ρ g z, the hydrostatic part cancelled. The computed pressure there is a small difference of φ_t and
½|∇φ|², each some twenty times ½ρV² on a 30° wedge (the fluid runs up the cut jet's stub at about
6 V), and it follows the cut: on the 30° V-prism it fell to −9 ½ρV² before some cuts, and the
force of the sub-steps scattered by ± 1.6 % (−7.3 … +3.0 %) about the similarity solution's; with
the hull above the spray root atmospheric (:attr:`BodySample.below`), by ± 0.45 % (−0.5 … +1.6 %).
Where the sheet above the spray root is resolved, the computed pressure is already ρ g z: on the
Wigley hulls at Fn 1 the rule changes the wave resistance by 0.6 % (B/L 0.05: 1.896 → 1.885 N).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["BodySample", "EntrySolution", "hull_pressure", "tangential_derivative"]


@dataclass(frozen=True)
class BodySample:
    """The wetted contour's solution at one sub-step of the march: the time [s], the panels'
    material labels (fractional arc length of the whole contour), φ on them [m²/s], φ at the
    contact node, their midpoints, unit normals (into the fluid) and lengths [m], the body flux
    V·N and contour velocity [m/s], and the spray root, contact node and cut count; the fraction of
    each panel below the spray root (``below``, None: all of it); the contour's whole arc length S
    and its arc s₀ below the calm level [m], and Ṡ/S − ṡ₀/s₀ [1/s]."""

    t: float
    label: np.ndarray
    phi: np.ndarray
    contact_phi: float
    y: np.ndarray
    z: np.ndarray
    normal_y: np.ndarray
    normal_z: np.ndarray
    length: np.ndarray
    flux: np.ndarray
    vy: np.ndarray
    vz: np.ndarray
    spray_root: tuple
    contact: tuple
    cuts: int
    below: np.ndarray | None = None
    arc: float = 1.0
    calm: float = 1.0
    stretch: float = 0.0


@dataclass(frozen=True)
class EntrySolution:
    """The hull pressure at one recorded instant of the march, with the sample it belongs to.

    Attributes
    ----------
    sample
        The :class:`BodySample` (time, panels, potential, spray root, contact node, cuts); its
        fields are also readable here: ``t``, ``body_y``/``body_z`` (the panel midpoints [m]),
        ``normal_y``, ``normal_z``, ``length``, ``flux``, ``spray_root``, ``contact``, ``cuts``.
    pressure
        (n_body,) dynamic pressure −ρ(φ_t + ½|∇φ|²) [Pa] (the calm-water −ρ g z excluded), each
        panel's mean with the hull above the spray root at the atmospheric pressure (ρ g z).
    load
        (n_body,) the pressure in excess of the calm water's [Pa]: the dynamic pressure below the
        calm level, p − ρ g z above it (each panel's mean), where there was no calm water whose
        hydrostatic pressure the dynamic one leaves out — the total pressure there, zero above
        the spray root.
    vertical_force
        f3 = −2 ∫ load N_z ds [N/m], both sides, upwards: with ρ g ∇ of the hull below the calm
        level, the whole vertical force.
    pressure_max_z
        z [m] of the pressure maximum (parabola through the largest panel value and its neighbours).
    """

    sample: BodySample
    pressure: np.ndarray
    load: np.ndarray
    vertical_force: float
    pressure_max_z: float

    def __getattr__(self, name):
        alias = {"body_y": "y", "body_z": "z"}.get(name, name)
        if alias in BodySample.__dataclass_fields__:
            return getattr(self.sample, alias)
        raise AttributeError(name)


def tangential_derivative(sm: BodySample) -> np.ndarray:
    """φ_s on each panel as its mean, (φ(end) − φ(start))/ℓ: interior nodes interpolated between
    the midpoints, the keel node extrapolated, the contact node the surface's own value."""
    phi, ln = sm.phi, sm.length
    nodes = np.empty(phi.size + 1)
    gap = 0.5 * (ln[:-1] + ln[1:])
    nodes[1:-1] = phi[:-1] + (phi[1:] - phi[:-1]) * (0.5 * ln[:-1]) / gap
    nodes[0] = phi[0] - (phi[1] - phi[0]) * (0.5 * ln[0]) / gap[0]
    nodes[-1] = sm.contact_phi
    return np.diff(nodes) / ln


def hull_pressure(hist, k: int, *, window: float, rho: float, g: float = 0.0) -> EntrySolution:
    """The hull pressure at sample k of the march's samples ``hist`` (:class:`BodySample`, in
    time order), from the samples within ± ``window`` × t of it (at least two either side);
    ``g`` [m/s²] gives the dynamic pressure ρ g z that makes the hull above the spray root
    atmospheric."""
    ts = np.array([h.t for h in hist])
    sm = hist[k]
    near = np.flatnonzero(np.abs(ts - sm.t) <= window * sm.t)
    lo, hi = max(0, min(int(near.min()), k - 2)), min(len(hist) - 1, max(int(near.max()), k + 2))
    # the potential at fixed σ = s/s₀ (arc from the keel over the arc below the calm level: no
    # extrapolation where the contact node has moved, and φ ∝ t at fixed σ in a self-similar flow)
    sig = sm.label * sm.arc / sm.calm
    rows, vals = [], []
    for j in range(lo, hi + 1):
        h = hist[j]
        sj, ph = h.label * h.arc / h.calm, h.phi
        v = np.interp(sig, sj, ph)
        out = sig > sj[-1]
        if out.any():
            v[out] = ph[-1] + (ph[-1] - ph[-2]) / (sj[-1] - sj[-2]) * (sig[out] - sj[-1])
        dt = h.t - sm.t
        rows.append((1.0, dt, dt * dt))
        vals.append(v)
    coef = np.linalg.lstsq(np.array(rows), np.array(vals), rcond=None)[0]
    phi_s = tangential_derivative(sm)
    # Dφ/Dt at the material points λ: ∂φ/∂t at fixed σ + s (Ṡ/S − ṡ₀/s₀) φ_s
    dphi_dt = coef[1] + sm.label * sm.arc * sm.stretch * phi_s
    ty, tz = -sm.normal_z, sm.normal_y
    gy, gz = phi_s * ty + sm.flux * sm.normal_y, phi_s * tz + sm.flux * sm.normal_z
    phi_t = dphi_dt - (sm.vy * gy + sm.vz * gz)
    p = -rho * (phi_t + 0.5 * (gy * gy + gz * gz))
    if sm.below is not None:  # atmospheric above the spray root: −ρ g z cancelled
        p = p * sm.below + rho * g * sm.z * (1.0 - sm.below)
    load = p - rho * g * _mean_above(sm.z, 0.5 * sm.length * sm.normal_y)
    f3 = -2.0 * float(np.sum(load * sm.normal_z * sm.length))
    i = int(np.argmax(p))
    zmax = float(sm.z[i])
    if 0 < i < p.size - 1:
        a, b_, c_ = p[i - 1], p[i], p[i + 1]
        den = a - 2 * b_ + c_
        off = 0.5 * (a - c_) / den if den != 0 else 0.0
        zmax = float(np.interp(i + off, np.arange(p.size), sm.z))
    return EntrySolution(sample=sm, pressure=p, load=load, vertical_force=f3, pressure_max_z=zmax)


def _mean_above(z_mid, half_rise):
    """The mean of max(z, 0) [m] along straight panels with midpoints at height ``z_mid`` whose
    ends are ``half_rise`` above and below it."""
    lo, hi = z_mid - np.abs(half_rise), z_mid + np.abs(half_rise)
    out = np.where(lo >= 0, z_mid, 0.0)
    cross = (lo < 0) & (hi > 0)
    out[cross] = hi[cross] ** 2 / (2 * (hi[cross] - lo[cross]))
    return out
