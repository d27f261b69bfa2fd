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

__all__ = [
    "Section",
    "WettedSection",
    "HullOffsets",
    "validate_contour",
    "first_crossing",
    "MAX_COORDINATE",
    "station_label",
    "resample_contour",
]


#: The largest |coordinate| [m] of a hull point, station or deck (10 km: beyond any ship, and the
#: integrals of larger numbers overflow, 1e300 m gives a volume of NaN).
MAX_COORDINATE = 1e4


def station_label(i: int, x: float) -> str:
    """How errors name a station: its index and position."""
    return f"station {i} (x = {x:.6g} m)"


#: Pairs of segments :func:`first_crossing` tests at a time (bounds its memory, ~100 MB).
_PAIR_CHUNK = 1 << 20


def first_crossing(py, pz, *, pairwise_below: int = 64):
    """First pair (a, b), b >= a + 2, of polyline segments that intersect or touch, else None.

    The verdict and pair (the lexicographically first; segment a joins points a and a + 1) of an
    orientation test of every pair (collinear overlap counts; tolerances 1e-12 of the contour's
    size), testing only the pairs that pass within a cell of a grid of each other: cells of about
    the median segment length (at least a quarter of the mean) make it O(n log n); segments of
    very different lengths cost more, never more than the n²/2 pairs (in chunks of bounded memory).

    Parameters
    ----------
    py, pz
        (n,) finite polyline points [m] (a half-section contour from the keel).
    pairwise_below
        Below this many segments every pair is tested (cheaper for a few dozen).

    Returns
    -------
    tuple of int or None
    """
    p = np.column_stack([py, pz]).astype(float)
    n = len(p) - 1
    if n < 3:
        return None
    scale = max(float(np.ptp(py)), float(np.ptp(pz)), 1e-300)
    best = None
    for a, b in [np.triu_indices(n, k=2)] if n < pairwise_below else _near_pairs(p, scale):
        hit = _meets(p, a, b, scale)
        if hit.any():
            code = int(np.min(a[hit] * n + b[hit]))
            best = code if best is None else min(best, code)
    return None if best is None else divmod(best, n)


def _meets(p: np.ndarray, a: np.ndarray, b: np.ndarray, scale: float) -> np.ndarray:
    """Whether segments a and b (index arrays) intersect or touch: orientation tests."""
    eps, tol = 1e-12 * scale * scale, 1e-12 * scale
    a0, a1, b0, b1 = p[a], p[a + 1], p[b], p[b + 1]

    def orient(o, d, q):  # sign of cross(d - o, q - o), 0 within eps
        v = (d[:, 0] - o[:, 0]) * (q[:, 1] - o[:, 1]) - (d[:, 1] - o[:, 1]) * (q[:, 0] - o[:, 0])
        return np.where(np.abs(v) <= eps, 0, np.sign(v))

    def touches(o, d, q):  # q on segment od: collinear and inside its bounding box
        inside = np.all((q >= np.minimum(o, d) - tol) & (q <= np.maximum(o, d) + tol), axis=-1)
        return (orient(o, d, q) == 0) & inside

    proper = (orient(a0, a1, b0) * orient(a0, a1, b1) < 0) & (orient(b0, b1, a0) * orient(b0, b1, a1) < 0)
    return proper | touches(a0, a1, b0) | touches(a0, a1, b1) | touches(b0, b1, a0) | touches(b0, b1, a1)


def _near_pairs(p: np.ndarray, scale: float):
    """(a, b) index arrays, b >= a + 2, in chunks: every pair of segments :func:`_meets` can find
    meeting (they pass within ``reach``, ~2e-6 of the size, of each other), and few others.

    Each segment is sampled at a spacing of at most h/2, h the cell size (> 2 reach): two segments
    that meet have samples less than h apart, in the same or neighbouring cells."""
    n = len(p) - 1
    d = np.diff(p, axis=0)
    length = np.hypot(d[:, 0], d[:, 1])
    reach = 1e-5 * scale + 1e-14 * float(np.abs(p).max())
    mean = float(length.mean())
    h = max(min(float(np.median(length)), mean), 0.25 * mean, 4.0 * reach)  # <= 9 n samples
    count = np.ceil(2.0 * length / h).astype(np.int64) + 1  # samples per segment, spacing <= h/2
    seg = np.repeat(np.arange(n), count)
    k = np.arange(seg.size) - np.repeat(np.cumsum(count) - count, count)
    q = p[seg] + (k / np.repeat(np.maximum(count - 1, 1), count))[:, None] * d[seg]
    cell = np.floor((q - p.min(axis=0)) / h).astype(np.int64) + 1
    m = int(cell[:, 1].max()) + 2
    key = cell[:, 0] * m + cell[:, 1]
    order = np.lexsort((seg, key))
    key, seg = key[order], seg[order]
    keep = np.concatenate([[True], (np.diff(key) != 0) | (np.diff(seg) != 0)])
    key, seg = key[keep], seg[keep]  # (cell, segment) entries, sorted by cell
    for di, dj in ((0, 0), (0, 1), (1, -1), (1, 0), (1, 1)):  # each pair of neighbouring cells once
        lo = np.searchsorted(key, key + di * m + dj, side="left")
        cnt = np.searchsorted(key, key + di * m + dj, side="right") - lo
        ends = np.cumsum(cnt)
        cuts = np.searchsorted(ends, np.arange(_PAIR_CHUNK, int(ends[-1]), _PAIR_CHUNK), side="right")
        for s, e in zip(np.concatenate([[0], cuts]), np.concatenate([cuts, [key.size]])):
            c = cnt[s:e]
            first = np.repeat(seg[s:e], c)
            other = seg[np.repeat(lo[s:e], c) + np.arange(first.size) - np.repeat(np.cumsum(c) - c, c)]
            a, b = np.minimum(first, other), np.maximum(first, other)
            code = np.sort((a * n + b)[b - a >= 2])
            code = code[np.diff(code, prepend=-1) != 0]  # each pair once
            if code.size:
                yield code // n, code % n


def _check_magnitude(where: str, x: float, y: np.ndarray, z: np.ndarray, deck: float) -> None:
    """Refuse coordinates beyond :data:`MAX_COORDINATE` (a mistake of units, or overflow later)."""
    big = np.flatnonzero(np.maximum(np.abs(y), np.abs(z)) > MAX_COORDINATE)
    if big.size:
        what = f"{where} point {big[0]} has y = {y[big[0]]:.6g} m, z = {z[big[0]]:.6g} m"
    elif max(abs(x), abs(deck)) > MAX_COORDINATE:
        what = f"{where} has x = {x:.6g} m, deck = {deck:.6g} m"
    else:
        return
    raise HullGeometryError(
        f"{what}, beyond the {MAX_COORDINATE:g} m any hull coordinate may reach; give the offsets in "
        'metres or say the file\'s units (a file in millimetres needs units = "mm" in [hull]).'
    )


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
    _check_magnitude(where, x, y, z, deck)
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
    hit = first_crossing(y, z)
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
