"""The free surface next to the hull in the nonlinear water entry: the section contour, the
surface chain's grading and interpolation, the jet cut, the closing of thin air wedges and the spray
root (Zhao & Faltinsen 1993, JFM 246).

The thin jet a flared section throws up the hull is cut where its outer face meets the hull at a
small fluid angle (:func:`cut_index`): the nodes before the first one whose segment leaves the hull
at more than the cut angle are removed, and the surface then meets the hull where that segment,
extended, does — the rule that places the contact node at every step, so that the cut surface is
the one the next step continues from. (Until the follow-up of issue 17 the cut face ran from that
node to its foot on the hull; the next step's contact rule undid it at once, and the one sample in
between — its contact 0.1 s₀ lower on the 30° V-prism, its contact potential half — entered the
pressure's time fit.) A jet whose outer face touches the hull has pinched off there, and the water
before that node is cut as well (:func:`touch_index`). The mirror image of a thin jet, a surface
that leaves the contact node *up* the hull within the cut angle of it (a thin air wedge between the
hull and the water, which the panels resolve no better), is closed the same way
(:func:`close_index`): the water wets the hull up to the first node whose segment leaves it at
less than 180° − the cut angle. The chain's panels next to the hull are exactly the first panel's
size (:func:`graded_offsets`), and the march's step also limits how fast a node may close on the
hull (:func:`closing_rate`). The spray root, the "local solid waterline" of the spray disregarded,
is the foot of the first surface node, walking from the contact node, whose segment no longer runs
down the hull (:func:`spray_root_index`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.errors import ComputationError

__all__ = [
    "ChineWettedError",
    "Contour",
    "DeckWettedError",
    "SprayDiagnostics",
    "close_index",
    "closing_rate",
    "cut_index",
    "fluid_angles",
    "graded_offsets",
    "grading",
    "hermite",
    "hull_gap",
    "meet",
    "node_derivative",
    "smooth5",
    "spray_root_index",
    "touch_index",
]


class ChineWettedError(ComputationError):
    """The spray root of the nonlinear steady flow reached a hard chine (flow separation there is
    not modelled yet)."""


class DeckWettedError(ComputationError):
    """The spray root of the nonlinear steady flow reached the top of a section (the deck)."""


@dataclass(frozen=True)
class Contour:
    """A half-section contour at one instant, keel (on the centreline) to the deck edge.

    Attributes
    ----------
    y, z
        (N + 1,) nodes [m], cross-plane frame (z up, the calm surface z = 0).
    vy, vz
        (N + 1,) velocities of the nodes [m/s] (−U ∂P/∂x for the 2D+t steady flow); a node keeps
        its fractional arc length ("label") as the contour moves.
    chine
        Fractional arc length of the lowest hard chine (the flow separates there), or None.
    """

    y: np.ndarray
    z: np.ndarray
    vy: np.ndarray
    vz: np.ndarray
    chine: float | None = None

    @property
    def arc(self) -> np.ndarray:
        """(N + 1,) cumulative arc length from the keel [m]."""
        return np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(self.y), np.diff(self.z)))])

    def at(self, s):
        """(y, z, vy, vz) at arc lengths s [m] (linear along the polyline)."""
        a = self.arc
        return tuple(np.interp(s, a, f) for f in (self.y, self.z, self.vy, self.vz))

    def tangent(self, s):
        """Unit tangent (ty, tz) pointing up the contour at arc lengths s [m]."""
        a = self.arc
        i = np.clip(np.searchsorted(a, s, side="right") - 1, 0, a.size - 2)
        dy, dz = np.diff(self.y)[i], np.diff(self.z)[i]
        ln = np.hypot(dy, dz)
        return dy / ln, dz / ln

    def calm_arc(self) -> float:
        """Arc length [m] from the keel to where the contour first crosses the calm level z = 0
        (a measure of the section's immersion that depends on the geometry alone)."""
        k = int(np.argmax(self.z >= 0))
        if k == 0:
            return float(self.arc[-1]) if self.z[0] < 0 else 0.0
        a = self.arc
        f = -self.z[k - 1] / (self.z[k] - self.z[k - 1])
        return float(a[k - 1] + f * (a[k] - a[k - 1]))

    def locate(self, py, pz):
        """Arc length [m] of the contour point nearest to each (py, pz) (scalars or arrays)."""
        py, pz = np.asarray(py, float), np.asarray(pz, float)
        ay, az = self.y[:-1], self.z[:-1]
        dy, dz = np.diff(self.y), np.diff(self.z)
        l2 = dy * dy + dz * dz
        qy, qz = py[..., None], pz[..., None]
        t = np.clip(((qy - ay) * dy + (qz - az) * dz) / l2, 0.0, 1.0)
        d2 = (ay + t * dy - qy) ** 2 + (az + t * dz - qz) ** 2
        i = np.argmin(d2, axis=-1)
        ti = np.take_along_axis(t, i[..., None], axis=-1)[..., 0]
        s = self.arc[i] + ti * np.sqrt(l2[i])
        return float(s) if s.ndim == 0 else s


def grading(n: int, ratio: float) -> np.ndarray:
    """(n + 1,) fractions 0 … 1 of the wetted arc, panels shrinking towards the contact node to
    ``ratio`` of the mean: f(ξ) = ξ + (1 − ratio)(2/π) … chosen with f'(1) = ratio."""
    xi = np.linspace(0.0, 1.0, n + 1)
    gam = 1.0 - ratio
    return (1 - gam) * xi + gam * np.sin(0.5 * math.pi * xi)


def graded_offsets(start: float, end: float, first: float, *, growth: float, largest: float) -> np.ndarray:
    """Node offsets [m] along a chain from ``start`` to ``end``: panels ``first``, ``first`` ·
    ``growth``, … up to ``largest``, exactly so from ``start``; the remainder of the length is
    taken up by the three outermost panels alone, with the whole number of panels that needs the
    smaller change of them.

    (Scaling every panel to fit the length, as the march did before, changed the panels next to
    the hull by up to ±25 % each time the chain gained or lost a panel — every few steps, and at a
    length that rounding decides — and with them the resolution of the contact region.)
    """
    length = end - start
    if not (first > 0 and growth > 1 and largest >= first):
        raise ComputationError(
            f"the free surface cannot be graded from a first panel of {first!r} m growing by {growth!r} up "
            f"to {largest!r} m (the contact node at the keel?); expected a first panel > 0 and growth > 1."
        )
    h = [first]
    while sum(h) < length:
        h.append(min(h[-1] * growth, largest))
    h = np.array(h)
    if h.size > 1 and h.sum() - length > 0.5 * h[-1]:
        h = h[:-1]
    m = min(3, h.size)
    h[-m:] *= (length - h[:-m].sum()) / h[-m:].sum()
    d = start + np.concatenate([[0.0], np.cumsum(h)])
    d[-1] = end
    return d


def meet(c: Contour, oy: float, oz: float, dy: float, dz: float, *, reach: float):
    """λ of the point (oy, oz) + λ (dy, dz) nearest to (oy, oz) where the line meets the contour,
    among |λ| ≤ ``reach``; None if it meets none there (a surface that runs along the hull)."""
    ay, az = c.y[:-1], c.z[:-1]
    ey, ez = np.diff(c.y), np.diff(c.z)
    den = dy * ez - dz * ey
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = ((ay - oy) * ez - (az - oz) * ey) / den  # along the line
        mu = ((ay - oy) * dz - (az - oz) * dy) / den  # along the contour segment
    ok = np.isfinite(lam) & (mu >= -1e-9) & (mu <= 1 + 1e-9) & (np.abs(lam) <= reach)
    if not ok.any():
        return None
    return float(lam[np.flatnonzero(ok)[np.argmin(np.abs(lam[ok]))]])


def hermite(s, f, q):
    """Cubic Hermite interpolation of the rows of f (K, N) given at increasing s (N,) to q, with
    the second-order node derivatives of :func:`node_derivative` as slopes (C¹, local)."""
    h = np.diff(s)
    m = np.stack([node_derivative(row, h) for row in f])
    i = np.clip(np.searchsorted(s, q, side="right") - 1, 0, s.size - 2)
    hi = h[i]
    t = (q - s[i]) / hi
    t2, t3 = t * t, t * t * t
    h00, h10, h01, h11 = 2 * t3 - 3 * t2 + 1, t3 - 2 * t2 + t, -2 * t3 + 3 * t2, t3 - t2
    return f[:, i] * h00 + m[:, i] * hi * h10 + f[:, i + 1] * h01 + m[:, i + 1] * hi * h11


def node_derivative(f, h):
    """df/ds at the nodes of a chain with segment lengths h: second-order non-uniform central
    differences inside, one-sided second-order at the ends."""
    n = f.size
    d = np.empty(n)
    h1, h2 = h[:-1], h[1:]
    d[1:-1] = (h1 * h1 * f[2:] - h2 * h2 * f[:-2] - (h1 * h1 - h2 * h2) * f[1:-1]) / (h1 * h2 * (h1 + h2))
    a, b = h[0], h[0] + h[1]
    d[0] = -(a + b) / (a * b) * f[0] + b / (a * (b - a)) * f[1] - a / (b * (b - a)) * f[2]
    a, b = h[-1], h[-1] + h[-2]
    d[-1] = (a + b) / (a * b) * f[-1] - b / (a * (b - a)) * f[-2] + a / (b * (b - a)) * f[-3]
    return d


def fluid_angles(c: Contour, y, z, upto: int):
    """Fluid angle [rad] between the hull below each surface node's foot and the surface segment
    leaving the node, for the first ``upto`` nodes of the chain (y, z); and the segments' run
    along the hull (> 0: the segment climbs it)."""
    n = min(upto, y.size - 1)
    s = c.locate(y[:n], z[:n])
    ty, tz = c.tangent(s)
    dy, dz = np.diff(y[: n + 1]), np.diff(z[: n + 1])
    ln = np.hypot(dy, dz)
    along = (dy * ty + dz * tz) / ln
    return np.arccos(np.clip(-along, -1.0, 1.0)), along


def cut_index(c: Contour, y, z, *, cut_angle: float, upto: int) -> int:
    """0 if the surface leaves the hull at more than ``cut_angle`` [deg]; else the index of the
    first node whose segment does (the jet before it is cut)."""
    eps = math.radians(cut_angle)
    ang, _ = fluid_angles(c, y, z, upto)
    if ang[0] >= eps:
        return 0
    big = np.flatnonzero(ang >= eps)
    if big.size == 0:
        raise ComputationError(
            f"the jet could not be cut: the first {ang.size} surface segments all run along the hull "
            f"within {cut_angle} deg; refine the surface (EntrySettings.first_panel) or raise cut_angle."
        )
    return int(big[0])


def close_index(c: Contour, y, z, *, cut_angle: float, upto: int) -> int:
    """0 unless the surface leaves the contact node up the hull within ``cut_angle`` [deg] of it
    and turns away within three panels (a sliver of air thinner than the cut angle between the
    hull and the water); else the index of the first node whose segment leaves the hull at a fluid
    angle below 180° − ``cut_angle`` (the nodes before it lie along the hull: the water wets it up
    to there). A surface that stays so close to the hull for longer is the undisturbed surface
    under a face of small deadrise, an air wedge the water has yet to wet, and is left alone."""
    lim = math.pi - math.radians(cut_angle)
    ang, _ = fluid_angles(c, y, z, min(upto, 4))
    if ang[0] <= lim:
        return 0
    open_ = np.flatnonzero(ang <= lim)
    return int(open_[0]) if open_.size else 0


def hull_gap(c: Contour, y, z):
    """The distance [m] of the points (y, z) from the contour (> 0 in the fluid, < 0 inside the
    hull) and the arc lengths [m] of their feet on it."""
    s = c.locate(y, z)
    py, pz = c.at(s)[:2]
    ty, tz = c.tangent(s)
    return (y - py) * tz - (z - pz) * ty, s


def closing_rate(c: Contour, y, z, uy, uz, *, upto: int) -> float:
    """The largest rate [1/s] at which one of the first ``upto`` surface nodes beyond the contact
    node, moving at (uy, uz) [m/s], closes its distance to the moving hull (0 if none does).

    The march's step is a fraction of the time this takes as well as of the time in which the
    panels deform: with the deformation alone, node 1 on the default vessel's flared bow, started
    from rest, reached the hull within one step's Runge–Kutta stages (a panel of zero length), and
    the march stalled.
    """
    n = min(upto, y.size - 1)
    gap, s = hull_gap(c, y[1:n], z[1:n])
    vy, vz = c.at(s)[2:]
    ty, tz = c.tangent(s)
    closing = -((uy[1:n] - vy) * tz - (uz[1:n] - vz) * ty)
    ok = (gap > 0) & (closing > 0)
    return float(np.max(closing[ok] / gap[ok])) if ok.any() else 0.0


def touch_index(c: Contour, y, z, *, gap: float, upto: int) -> int:
    """0 unless a surface node beyond the contact node touches the hull — lies within ``gap``
    [m] of it, or inside it; else the last node of the first run of such nodes. There a thin jet
    has pinched off (the water before it is cut) or a thin air gap has closed (the water wets the
    hull up to it): in either case the surface leaves the hull from that node."""
    n = min(upto, y.size - 1)
    touch = hull_gap(c, y[1:n], z[1:n])[0] < gap
    if not touch.any():
        return 0
    k = int(np.argmax(touch))
    rest = np.flatnonzero(~touch[k:])
    return 1 + k + (int(rest[0]) - 1 if rest.size else touch.size - k - 1)


def spray_root_index(c: Contour, y, z, *, upto: int) -> int:
    """Index of the spray-root node of the chain (y, z): the first node, walking from the contact
    node, whose segment no longer runs down the hull — within 60° of the hull's downward tangent
    (0 when the surface leaves the hull at once)."""
    _, along = fluid_angles(c, y, z, upto)
    down = along < -0.5  # the segment runs down the hull within 60° of it (a wall's level surface: 0)
    first = np.flatnonzero(down[:4])  # the jet's outer face starts within the cut face and a few nodes
    if first.size == 0:
        return 0
    start = int(first[0])
    rest = np.flatnonzero(~down[start:])
    return min(start + (int(rest[0]) if rest.size else down.size), y.size - 1)


def smooth5(f: np.ndarray) -> np.ndarray:
    """The five-point smoothing of Longuet-Higgins & Cokelet (1976) along the last axis (the two
    nodes at either end kept): (−f₋₂ + 4f₋₁ + 10f₀ + 4f₁ − f₂)/16; it removes the sawtooth mode
    of a Lagrangian surface and leaves smooth data to fourth order."""
    out = np.array(f, dtype=float, copy=True)
    out[..., 2:-2] = (
        -f[..., :-4] + 4 * f[..., 1:-3] + 10 * f[..., 2:-2] + 4 * f[..., 3:-1] - f[..., 4:]
    ) / 16
    return out


@dataclass(frozen=True)
class SprayDiagnostics:
    """What the nonlinear steady march did at each station (arrays along ``x``, stern to bow).

    Attributes
    ----------
    x
        (X,) stations [m].
    spray_root_z, contact_z, pressure_max_z
        Heights [m] (cross-plane frame, z = 0 the calm level) of the spray root, of the contact
        node (the foot of the cut jet) and of the hull pressure's maximum.
    cuts
        (X,) jet cuts made since the bow.
    cut_angle
        The cut angle [deg] (:class:`~seakeep.hydro.twofive.entry.EntrySettings`).
    """

    x: np.ndarray
    spray_root_z: np.ndarray
    contact_z: np.ndarray
    pressure_max_z: np.ndarray
    cuts: np.ndarray
    cut_angle: float
