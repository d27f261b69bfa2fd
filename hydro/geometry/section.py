"""Half-section contours of a hull station, and their wetted part below a waterline.

Every section is a *half-section* of a port–starboard symmetric hull: a polyline of points
(y ≥ 0, z) from the keel on the centreline (y = 0) up to the deck edge, in the vessel frame (x
forward, y to port, z up). The polygon closes along the centreline, so an all-zero-y contour (a
stem, a closed stern, a flat plate) has no area. :class:`HullOffsets` is a hull's stations
before they are checked as a whole by :class:`~seakeep.hydro.Hull`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from seakeep.arrays import readonly
from seakeep.errors import HullGeometryError, InputError

__all__ = ["Section", "WettedSection", "HullOffsets", "validate_contour", "station_label", "resample_contour"]


def station_label(i: int, x: float) -> str:
    """How errors name a station: its index and position."""
    return f"station {i} (x = {x:.6g} m)"


def _first_crossing(py: np.ndarray, pz: np.ndarray):
    """First pair (a, b), b >= a + 2, of polyline segments that intersect or touch, else None.

    Vectorised orientation test over all segment pairs; collinear overlap counts as crossing.
    """
    p = np.column_stack([py, pz])
    a0, a1 = p[:-1], p[1:]
    n = len(a0)
    if n < 3:
        return None
    scale = max(float(np.ptp(py)), float(np.ptp(pz)), 1e-300)
    eps = 1e-12 * scale * scale

    def orient(o, d, q):  # sign of cross(d - o, q - o) for o, d of shape (n, 1, 2), q of (1, n, 2)
        v = (d[..., 0] - o[..., 0]) * (q[..., 1] - o[..., 1]) - (d[..., 1] - o[..., 1]) * (
            q[..., 0] - o[..., 0]
        )
        return np.where(np.abs(v) <= eps, 0, np.sign(v))

    def within(o, d, q):  # q inside the bounding box of segment od
        lo, hi = np.minimum(o, d), np.maximum(o, d)
        tol = 1e-12 * scale
        return np.all((q >= lo - tol) & (q <= hi + tol), axis=-1)

    A0, A1 = a0[:, None, :], a1[:, None, :]
    B0, B1 = a0[None, :, :], a1[None, :, :]
    o1, o2 = orient(A0, A1, B0), orient(A0, A1, B1)
    o3, o4 = orient(B0, B1, A0), orient(B0, B1, A1)
    proper = (o1 * o2 < 0) & (o3 * o4 < 0)
    touch = (
        ((o1 == 0) & within(A0, A1, B0))
        | ((o2 == 0) & within(A0, A1, B1))
        | ((o3 == 0) & within(B0, B1, A0))
        | ((o4 == 0) & within(B0, B1, A1))
    )
    ia, ib = np.triu_indices(n, k=2)
    hit = (proper | touch)[ia, ib]
    if not hit.any():
        return None
    k = int(np.flatnonzero(hit)[0])
    return int(ia[k]), int(ib[k])


def validate_contour(i: int, x: float, y: np.ndarray, z: np.ndarray, deck: float) -> None:
    """Check one half-section contour; raise HullGeometryError naming the station and the point.

    Parameters
    ----------
    i, x
        Station index (for the message) and position [m].
    y, z
        Contour points [m] from the keel to the deck edge.
    deck
        Deck height at the station [m].
    """
    where = station_label(i, x)
    if y.ndim != 1 or y.shape != z.shape or y.size < 2:
        raise HullGeometryError(
            f"{where}: a half-section needs matching 1-D y and z with at least 2 points; "
            f"got y of shape {y.shape} and z of shape {z.shape}."
        )
    bad = np.flatnonzero(~(np.isfinite(y) & np.isfinite(z)))
    if bad.size:
        j = int(bad[0])
        raise HullGeometryError(
            f"{where} point {j} has a non-finite coordinate (y = {y[j]}, z = {z[j]}); "
            "every offset must be a finite number in metres."
        )
    if not math.isfinite(deck):
        raise HullGeometryError(f"{where}: the deck height must be finite; got {deck}.")
    neg = np.flatnonzero(y < 0)
    if neg.size:
        j = int(neg[0])
        raise HullGeometryError(
            f"{where} point {j} has y = {y[j]:.6g} m < 0; half-sections describe the port side "
            "(y >= 0) of a symmetric hull: give half-breadths."
        )
    if y[0] != 0.0:
        raise HullGeometryError(
            f"{where}: the section is open: its first point (y = {y[0]:.6g} m, z = {z[0]:.6g} m) "
            "is not on the centreline; start every half-section at the keel, y = 0."
        )
    size = max(float(np.ptp(y)), float(np.ptp(z)), 1e-12)
    above = np.flatnonzero(z > deck + 1e-9 * size)
    if above.size:
        j = int(above[0])
        raise HullGeometryError(
            f"{where} point {j} (z = {z[j]:.6g} m) is above the deck line z = {deck:.6g} m; "
            "lower the point or raise the station's deck."
        )
    seg = np.hypot(np.diff(y), np.diff(z))
    if np.any(seg == 0.0):
        j = int(np.flatnonzero(seg == 0.0)[0])
        raise HullGeometryError(
            f"{where}: points {j} and {j + 1} coincide at ({y[j]:.6g}, {z[j]:.6g}); remove the duplicate."
        )
    hit = _first_crossing(y, z)
    if hit is not None:
        a, b = hit
        raise HullGeometryError(
            f"{where}: the section is self-intersecting: segment {a}-{a + 1} "
            f"(({y[a]:.6g}, {z[a]:.6g}) to ({y[a + 1]:.6g}, {z[a + 1]:.6g})) meets segment {b}-{b + 1} "
            f"(({y[b]:.6g}, {z[b]:.6g}) to ({y[b + 1]:.6g}, {z[b + 1]:.6g})); fix the point order."
        )
    dz = np.diff(z)
    down = np.flatnonzero(dz < -1e-12 * size)
    if down.size:
        j = int(down[0])
        raise HullGeometryError(
            f"{where}: z decreases from point {j} (z = {z[j]:.6g} m) to point {j + 1} "
            f"(z = {z[j + 1]:.6g} m); a half-section runs upwards from the keel to the deck."
        )


@dataclass(frozen=True)
class Section:
    """One station: a half-section contour at x in the vessel frame.

    Parameters
    ----------
    x
        Station position [m], vessel frame (positive forward).
    y, z
        Contour points [m] from the keel (y = 0) to the deck edge; y ≥ 0 (port side), z
        non-decreasing, the polygon closed along the centreline.
    deck
        z of the deck line at this station [m]; defaults to the highest contour point.
    """

    x: float
    y: np.ndarray
    z: np.ndarray
    deck: float = math.nan

    def __post_init__(self):
        object.__setattr__(self, "x", float(self.x))
        object.__setattr__(self, "y", readonly(self.y))
        object.__setattr__(self, "z", readonly(self.z))
        if math.isnan(self.deck) and self.z.size:
            object.__setattr__(self, "deck", float(np.nanmax(self.z)))
        else:
            object.__setattr__(self, "deck", float(self.deck))

    @property
    def keel_z(self) -> float:
        """z of the keel point [m]."""
        return float(self.z[0])

    @property
    def degenerate(self) -> bool:
        """True for a contour on the centreline (no breadth: stem, closed stern, plate)."""
        return bool(np.all(self.y == 0.0))

    def shifted(self, *, dx: float = 0.0, dz: float = 0.0) -> "Section":
        """A new section translated by (dx, 0, dz) [m]."""
        return Section(x=self.x + dx, y=self.y, z=self.z + dz, deck=self.deck + dz)

    def scaled(self, factor: float) -> "Section":
        """A new section with every length multiplied by ``factor``."""
        return Section(x=self.x * factor, y=self.y * factor, z=self.z * factor, deck=self.deck * factor)

    def clipped(self, level: float) -> "WettedSection":
        """The part of the section below z = ``level`` (hull frame) as a :class:`WettedSection`."""
        y, z = self.y, self.z
        if level <= z[0]:
            return WettedSection(x=self.x, y=np.zeros(0), z=np.zeros(0), waterline_z=level)
        if level > self.deck + 1e-12 * max(1.0, abs(self.deck)):
            raise HullGeometryError(
                f"station at x = {self.x:.6g} m: the waterline z = {level:.6g} m (hull frame) is "
                f"above the deck z = {self.deck:.6g} m, so the deck would be submerged; reduce the "
                "sinkage, trim or waterline elevation, or give the sections more freeboard."
            )
        k = int(np.searchsorted(z, level, side="left"))  # first point with z >= level
        if k >= z.size:  # level above the last point but at or below the deck: wall-sided to deck
            yw = np.append(y, y[-1])
            zw = np.append(z, level)
        else:
            t = (level - z[k - 1]) / (z[k] - z[k - 1])
            yk = y[k - 1] + t * (y[k] - y[k - 1])
            yw = np.append(y[:k], yk)
            zw = np.append(z[:k], level)
        return WettedSection(x=self.x, y=yw, z=zw, waterline_z=level)


@dataclass(frozen=True)
class WettedSection:
    """The wetted part of a half-section, below its local waterline (hull frame).

    ``y, z`` run from the keel to the waterline point ``(half_breadth, waterline_z)``; both are
    empty for a dry station. ``area`` and the centroid are those of the *full* (two-sided)
    section.
    """

    x: float
    y: np.ndarray
    z: np.ndarray
    waterline_z: float

    def __post_init__(self):
        object.__setattr__(self, "y", readonly(self.y))
        object.__setattr__(self, "z", readonly(self.z))

    @cached_property
    def _moments(self) -> tuple[float, float]:
        if self.y.size < 2:
            return 0.0, 0.0
        # Polygon: contour keel -> waterline point, then (0, waterline_z), closed to the keel.
        py = np.append(self.y, 0.0)
        pz = np.append(self.z, self.waterline_z)
        qy, qz = np.roll(py, -1), np.roll(pz, -1)
        cross = py * qz - qy * pz
        a = 0.5 * cross.sum()  # signed shoelace area, positive for this counter-clockwise (y, z) loop
        sz = (pz + qz) * cross / 6.0
        return abs(a), (sz.sum() / a if a != 0 else 0.0)

    @property
    def dry(self) -> bool:
        """True when no part of the section is below the waterline."""
        return self.y.size == 0

    @property
    def half_breadth(self) -> float:
        """Half-breadth b of the section at its waterline [m] (0 when dry)."""
        return float(self.y[-1]) if self.y.size else 0.0

    @property
    def area(self) -> float:
        """Immersed area of the full section (both sides) [m²]."""
        return 2.0 * self._moments[0]

    @property
    def centroid_z(self) -> float:
        """z of the centroid of the immersed area [m], hull frame (0 when dry)."""
        return self._moments[1]

    @property
    def draft(self) -> float:
        """Local draft: waterline z minus keel z [m] (0 when dry)."""
        return float(self.waterline_z - self.z[0]) if self.y.size else 0.0


@dataclass(frozen=True)
class HullOffsets:
    """A hull's stations and name as the form constructors and the offsets reader make them.

    :class:`~seakeep.hydro.Hull` checks them as a whole (``Hull(sections=o.sections, name=o.name)``).
    """

    sections: tuple
    name: str


def resample_contour(y, z, n: int, *, corner_deg: float = 20.0):
    """Panel nodes (n + 1) along a half-section contour from keel to waterline.

    The contour is split at its corners (vertices turning by more than ``corner_deg``: chines,
    the bilge of a box), the panels are shared among the pieces in proportion to their length
    (at least two each), and within each piece the nodes are cosine-spaced, so they cluster at
    the keel, the waterline and every corner, where the flow varies fastest (and, at a corner,
    is singular). Corners are kept exactly.
    """
    y = np.asarray(y, dtype=float)
    z = np.asarray(z, dtype=float)
    seg = np.hypot(np.diff(y), np.diff(z))
    keep = seg > 0
    y = np.append(y[:-1][keep], y[-1])
    z = np.append(z[:-1][keep], z[-1])
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    corners = [0]
    if len(y) > 2:
        d1 = np.arctan2(np.diff(z)[:-1], np.diff(y)[:-1])
        d2 = np.arctan2(np.diff(z)[1:], np.diff(y)[1:])
        turn = np.abs(np.angle(np.exp(1j * (d2 - d1))))
        corners += [int(c) + 1 for c in np.flatnonzero(turn > math.radians(corner_deg))]
    corners.append(len(y) - 1)
    lengths = np.diff(s[corners])
    npiece = len(lengths)
    if n < 2 * npiece:
        raise InputError(
            f"n_panels = {n} is too few for a contour with {npiece - 1} corners; give at least {2 * npiece}."
        )
    share = np.maximum(2, np.round(n * lengths / lengths.sum()).astype(int))
    while share.sum() > n:
        share[np.argmax(share)] -= 1
    while share.sum() < n:
        share[np.argmax(lengths / share)] += 1
    t = [np.array([0.0])]
    for (a, b), m in zip(zip(s[corners][:-1], s[corners][1:]), share):
        t.append(a + 0.5 * (b - a) * (1 - np.cos(np.pi * np.arange(1, m + 1) / m)))
    t = np.concatenate(t)
    return np.interp(t, s, y), np.interp(t, s, z)
