"""Hull geometry: stations with half-section contours, and the wetted hull at an attitude.

A :class:`Hull` is a frozen list of :class:`Section` objects at strictly increasing x in the
vessel frame (x forward, y to port, z up, z = 0 the calm-water plane at zero attitude). Every
section is a *half-section* of a port–starboard symmetric hull: a polyline of points
(y ≥ 0, z) from the keel on the centreline (y = 0) up to the deck edge. The polygon closes along
the centreline, so an all-zero-y contour (a stem, a closed stern, a flat plate) has no area.

The wetted hull (:meth:`Hull.wetted`) clips every section at its local waterline: the calm
water plane for a given heave and pitch, or a given waterline elevation ζ(x) along the hull
(the steady wave profile of the high-speed theory). Sections stay in the hull's own frame; the
attitude is applied exactly (not linearised) by moving the clip level:

    z_clip(x) = (ζ(x) + x sin θ − η3) / cos θ,

with η3 the heave [m, up] and θ the pitch [rad, positive bow down] of the hull about its origin.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from seakeep.errors import HullGeometryError, InputError

__all__ = ["Section", "Hull", "WettedSection", "WettedHull"]

_REL_TOL = 1e-9


def _frozen(a) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.flags.writeable = False
    return a


def _where(i: int, x: float) -> str:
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
        v = (d[..., 0] - o[..., 0]) * (q[..., 1] - o[..., 1]) - (d[..., 1] - o[..., 1]) * (q[..., 0] - o[..., 0])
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


def _validate_contour(i: int, x: float, y: np.ndarray, z: np.ndarray, deck: float) -> None:
    """Raise HullGeometryError naming the station and the point for any invalid contour."""
    where = _where(i, x)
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
        raise HullGeometryError(f"{where}: points {j} and {j + 1} coincide at ({y[j]:.6g}, {z[j]:.6g}); remove the duplicate.")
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
        object.__setattr__(self, "y", _frozen(self.y))
        object.__setattr__(self, "z", _frozen(self.z))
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
        object.__setattr__(self, "y", _frozen(self.y))
        object.__setattr__(self, "z", _frozen(self.z))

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
class WettedHull:
    """The hull clipped at its waterline for an attitude (and optional waterline elevation).

    Attributes
    ----------
    sections
        One :class:`WettedSection` per hull station, in the hull's frame.
    heave
        Heave η3 of the hull origin [m, up].
    pitch
        Pitch θ [rad, positive bow down].
    waterline_elevation
        ζ(x) at each station [m] (zeros for the calm-water plane).
    """

    sections: tuple
    heave: float
    pitch: float
    waterline_elevation: np.ndarray

    def __post_init__(self):
        object.__setattr__(self, "waterline_elevation", _frozen(self.waterline_elevation))

    @property
    def x(self) -> np.ndarray:
        """Station positions, hull frame [m]."""
        return _frozen([s.x for s in self.sections])

    @property
    def area(self) -> np.ndarray:
        """Immersed section areas [m²]."""
        return _frozen([s.area for s in self.sections])

    @property
    def half_breadth(self) -> np.ndarray:
        """Waterline half-breadths b(x) [m]."""
        return _frozen([s.half_breadth for s in self.sections])

    @property
    def centroid_z(self) -> np.ndarray:
        """z of the section centroids, hull frame [m]."""
        return _frozen([s.centroid_z for s in self.sections])

    @property
    def waterline_z(self) -> np.ndarray:
        """Clip level z of each station, hull frame [m]."""
        return _frozen([s.waterline_z for s in self.sections])

    def to_vessel(self, x, z):
        """Map hull-frame (x, z) to the level vessel frame at this attitude (exact rotation)."""
        c, s = math.cos(self.pitch), math.sin(self.pitch)
        x = np.asarray(x, dtype=float)
        z = np.asarray(z, dtype=float)
        return x * c + z * s, -x * s + z * c + self.heave


@dataclass(frozen=True)
class Hull:
    """A port–starboard symmetric hull as stations of half-section contours (frozen).

    Build one with the constructors (:meth:`wigley`, :meth:`journee_wigley`, :meth:`prismatic`,
    :meth:`flat_plate`, :meth:`default`) or from an offsets file (:meth:`from_file`). The
    contours are validated at construction; errors name the station and the point.

    Parameters
    ----------
    sections
        :class:`Section` objects with strictly increasing x [m], vessel frame.
    name
        A label for tables and plots.
    """

    sections: tuple
    name: str = "hull"

    def __post_init__(self):
        secs = tuple(self.sections)
        object.__setattr__(self, "sections", secs)
        if len(secs) < 2:
            raise HullGeometryError(f"a hull needs at least 2 stations; got {len(secs)}.")
        for i, s in enumerate(secs):
            if not isinstance(s, Section):
                raise HullGeometryError(f"station {i} is a {type(s).__name__}, expected a seakeep.hydro.Section.")
            if not math.isfinite(s.x):
                raise HullGeometryError(f"station {i} has a non-finite x = {s.x}; give its position in metres.")
            if i and not s.x > secs[i - 1].x:
                raise HullGeometryError(
                    f"stations are not strictly increasing in x: {_where(i, s.x)} follows "
                    f"{_where(i - 1, secs[i - 1].x)}; order the stations from the stern (smallest x) "
                    "to the bow, each once."
                )
            _validate_contour(i, s.x, s.y, s.z, s.deck)

    # ----------------------------------------------------------------- basic views
    @property
    def x(self) -> np.ndarray:
        """Station positions [m], increasing (stern to bow)."""
        return _frozen([s.x for s in self.sections])

    @property
    def transom(self) -> bool:
        """True if the aftmost station has breadth (a transom stern) rather than closing."""
        return not self.sections[0].degenerate

    def mesh(self, *, n_points: int = 16) -> tuple:
        """A closed triangle mesh of the hull up to its deck, for drawing (vessel frame).

        Each half-section is resampled to ``n_points`` points evenly in arc length and mirrored
        to starboard; neighbouring stations are joined by quads (two triangles), the deck closes
        the top and the end sections (a transom, a blunt bow) are capped. Triangles wind
        counter-clockwise seen from outside (the normals point out of the hull).

        Returns
        -------
        vertices : numpy.ndarray
            (V, 3) [m].
        triangles : numpy.ndarray
            (F, 3) vertex indices.
        """
        m = int(n_points)
        if m < 2:
            raise InputError(f"n_points must be >= 2; got {n_points!r}.")
        rows = []
        for sec in self.sections:
            y, z = np.asarray(sec.y, float), np.asarray(sec.z, float)
            arc = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
            u = np.linspace(0.0, arc[-1], m) if arc[-1] > 0 else np.zeros(m)
            yy = np.interp(u, arc, y) if arc[-1] > 0 else np.full(m, y[0])
            zz = np.interp(u, arc, z) if arc[-1] > 0 else np.full(m, z[0])
            rows.append((sec.x, yy, zz))
        ns = len(rows)
        port = np.array([[(x, yj, zj) for yj, zj in zip(yy, zz)] for x, yy, zz in rows])  # (S, m, 3)
        stbd = port * np.array([1.0, -1.0, 1.0])
        verts = np.concatenate([port.reshape(-1, 3), stbd.reshape(-1, 3)])
        off = ns * m

        def p(i, j):
            return i * m + j

        tris = []
        for i in range(ns - 1):
            for j in range(m - 1):
                a, b, c, d = p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)
                tris += [(a, b, c), (a, c, d)]  # port side
                tris += [(off + a, off + c, off + b), (off + a, off + d, off + c)]  # starboard, mirrored
            top_p, top_p1 = p(i, m - 1), p(i + 1, m - 1)
            tris += [(top_p, top_p1, off + top_p1), (top_p, off + top_p1, off + top_p)]  # deck
            bot_p, bot_p1 = p(i, 0), p(i + 1, 0)
            tris += [(bot_p, off + bot_p1, bot_p1), (bot_p, off + bot_p, off + bot_p1)]  # keel line (zero width)
        for i, sign in ((0, 1), (ns - 1, -1)):  # end caps across the centreline
            for j in range(m - 1):
                a, b, c, d = p(i, j), p(i, j + 1), off + p(i, j + 1), off + p(i, j)
                tris += [(a, b, c), (a, c, d)] if sign > 0 else [(a, c, b), (a, d, c)]
        tri = np.array(tris, dtype=np.int64)
        v0, v1, v2 = verts[tri[:, 0]], verts[tri[:, 1]], verts[tri[:, 2]]
        if np.einsum("ij,ij->i", v0, np.cross(v1, v2)).sum() < 0:  # wind outwards
            tri = tri[:, ::-1].copy()
        return verts, tri

    @cached_property
    def calm(self) -> WettedHull:
        """The wetted hull at zero heave and pitch in calm water."""
        return self.wetted()

    def wetted(self, *, heave: float = 0.0, pitch: float = 0.0, waterline=None) -> WettedHull:
        """Clip every section at its waterline.

        Parameters
        ----------
        heave
            η3 [m], positive up (the hull rises out of the water).
        pitch
            θ [rad], positive bow down (vessel frame; see ``conventions.trim_bow_up``).
        waterline
            Optional ``(x, elevation)`` pair of arrays: the water surface elevation ζ [m, up,
            earth frame] along the hull at positions x [m] (vessel frame), e.g. the steady wave
            profile. Interpolated linearly to the stations; it must cover them all.

        Returns
        -------
        WettedHull
        """
        heave, pitch = float(heave), float(pitch)
        if not (math.isfinite(heave) and math.isfinite(pitch)):
            raise InputError(f"heave and pitch must be finite; got heave={heave}, pitch={pitch}.")
        if abs(pitch) >= math.pi / 4:
            raise InputError(
                f"pitch={pitch:.4g} rad ({math.degrees(pitch):.1f} deg) is not a trim a hull floats at; "
                "expected |pitch| < pi/4."
            )
        xs = self.x
        zeta = np.zeros_like(xs) if waterline is None else _waterline_at(waterline, xs)
        c, s = math.cos(pitch), math.sin(pitch)
        levels = (zeta + xs * s - heave) / c
        secs = tuple(sec.clipped(float(lv)) for sec, lv in zip(self.sections, levels))
        return WettedHull(sections=secs, heave=heave, pitch=pitch, waterline_elevation=zeta)

    # ----------------------------------------------------------------- particulars
    @cached_property
    def particulars(self) -> dict:
        """Main particulars at the calm waterline [SI]: length (waterline), beam, draft,
        displacement volume, block, midship, prismatic and waterplane coefficients."""
        from seakeep.hydro.hydrostatics import main_particulars

        return main_particulars(self)

    @property
    def length(self) -> float:
        """Waterline length at the calm waterline [m]."""
        return self.particulars["length"]

    @property
    def beam(self) -> float:
        """Largest waterline beam at the calm waterline [m]."""
        return self.particulars["beam"]

    @property
    def draft(self) -> float:
        """Largest draft below the calm waterline [m]."""
        return self.particulars["draft"]

    @property
    def block_coefficient(self) -> float:
        """C_B = ∇ / (L B T) at the calm waterline."""
        return self.particulars["block_coefficient"]

    # ----------------------------------------------------------------- transforms
    def shifted(self, *, dx: float = 0.0, dz: float = 0.0) -> "Hull":
        """A new hull translated by (dx, 0, dz) [m]; e.g. ``dx=-x_B`` puts the origin above the LCB."""
        return Hull(
            sections=tuple(Section(x=s.x + dx, y=s.y, z=s.z + dz, deck=s.deck + dz) for s in self.sections),
            name=self.name,
        )

    def scaled(self, factor: float) -> "Hull":
        """A new hull with every length multiplied by ``factor`` (geometric, Froude scaling)."""
        if not (math.isfinite(factor) and factor > 0):
            raise InputError(f"scale factor must be a finite number > 0; got {factor!r}.")
        return Hull(
            sections=tuple(
                Section(x=s.x * factor, y=s.y * factor, z=s.z * factor, deck=s.deck * factor) for s in self.sections
            ),
            name=self.name,
        )

    # ----------------------------------------------------------------- constructors
    @classmethod
    def wigley(cls, *, length: float, beam: float, draft: float, n_stations: int = 41, n_points: int = 41,
               freeboard: float | None = None) -> "Hull":
        """The parabolic Wigley hull y = (B/2)(1 − (2x/L)²)(1 − (z/T)²); see :mod:`seakeep.hydro.forms`."""
        from seakeep.hydro import forms

        return forms.wigley(length=length, beam=beam, draft=draft, n_stations=n_stations, n_points=n_points,
                            freeboard=freeboard)

    @classmethod
    def journee_wigley(cls, n: int, *, n_stations: int = 41, n_points: int = 41) -> "Hull":
        """Wigley hull I, II, III or IV of Journée (1992), model scale L = 3 m."""
        from seakeep.hydro import forms

        return forms.journee_wigley(n, n_stations=n_stations, n_points=n_points)

    @classmethod
    def prismatic(cls, *, section: str, beam: float, draft: float, length: float, sigma: float | None = None,
                  n_stations: int = 11, n_points: int = 65, freeboard: float | None = None) -> "Hull":
        """A constant section ("semicircle", "rectangle" or "lewis") extruded over ``length``."""
        from seakeep.hydro import forms

        return forms.prismatic(section=section, beam=beam, draft=draft, length=length, sigma=sigma,
                               n_stations=n_stations, n_points=n_points, freeboard=freeboard)

    @classmethod
    def flat_plate(cls, *, length: float, draft: float, n_stations: int = 21, freeboard: float | None = None) -> "Hull":
        """A vertical surface-piercing flat plate of zero thickness (Chapman's problem)."""
        from seakeep.hydro import forms

        return forms.flat_plate(length=length, draft=draft, n_stations=n_stations, freeboard=freeboard)

    @classmethod
    def default(cls, scale: float = 1.0, *, n_stations: int = 41, n_points: int = 41) -> "Hull":
        """The built-in fast vessel: the seed paper's Table 1 particulars at ``scale`` = 1."""
        from seakeep.hydro import forms

        return forms.default_hull(scale=scale, n_stations=n_stations, n_points=n_points)

    @classmethod
    def from_file(cls, path) -> "Hull":
        """Read a hull from a TOML offsets file (format in ``docs/hull_format.md``)."""
        from seakeep.hydro import hullfile

        return hullfile.read_hull(path)

    def to_file(self, path) -> None:
        """Write the hull as a TOML offsets file that :meth:`from_file` reads back."""
        from seakeep.hydro import hullfile

        hullfile.write_hull(self, path)


def _waterline_at(waterline, xs: np.ndarray) -> np.ndarray:
    try:
        wx, wz = waterline
    except (TypeError, ValueError):
        raise InputError(
            "waterline must be an (x, elevation) pair of 1-D arrays [m]; "
            f"got {type(waterline).__name__}."
        ) from None
    wx = np.asarray(wx, dtype=float)
    wz = np.asarray(wz, dtype=float)
    if wx.ndim != 1 or wx.shape != wz.shape or wx.size < 2:
        raise InputError(
            f"waterline x and elevation must be 1-D arrays of one length >= 2; got shapes {wx.shape} and {wz.shape}."
        )
    if not (np.all(np.isfinite(wx)) and np.all(np.isfinite(wz))):
        raise InputError("waterline contains NaN or inf; give finite positions and elevations [m].")
    order = np.argsort(wx)
    wx, wz = wx[order], wz[order]
    if np.any(np.diff(wx) <= 0):
        raise InputError("waterline x has duplicate positions; give each x once.")
    span = xs[-1] - xs[0]
    tol = _REL_TOL * max(span, 1.0)
    if wx[0] > xs[0] + tol or wx[-1] < xs[-1] - tol:
        raise InputError(
            f"waterline covers x = {wx[0]:.6g} .. {wx[-1]:.6g} m but the stations span "
            f"{xs[0]:.6g} .. {xs[-1]:.6g} m; give the elevation along the whole hull."
        )
    return np.interp(xs, wx, wz)
