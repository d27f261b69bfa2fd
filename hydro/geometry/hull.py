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

from seakeep.arrays import readonly
from seakeep.errors import HullGeometryError, InputError
from seakeep.hydro.geometry import forms, hullio, meshfile
from seakeep.hydro.geometry.section import HullOffsets, Section, station_label, validate_contour
from seakeep.hydro.geometry.wetted import WettedHull, main_particulars

__all__ = ["Hull", "MIN_HULL_SIZE"]

_REL_TOL = 1e-9
#: The smallest length (stern to bow) and height (keel to deck) of a hull [m]: smaller ones are
#: mistakes of units, and their integrals underflow (a 1e-300 m hull has no volume).
MIN_HULL_SIZE = 1e-3


@dataclass(frozen=True)
class Hull:
    """A port–starboard symmetric hull as stations of half-section contours (frozen).

    Build one with the constructors (:meth:`wigley`, :meth:`journee_wigley`, :meth:`prismatic`,
    :meth:`flat_plate`, :meth:`default`), from a file (:meth:`from_file`) or a mesh (:meth:`from_mesh`). The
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
                raise HullGeometryError(
                    f"station {i} is a {type(s).__name__}, expected a seakeep.hydro.Section."
                )
            if not math.isfinite(s.x):
                raise HullGeometryError(
                    f"station {i} has a non-finite x = {s.x}; give its position in metres."
                )
            if i and not s.x > secs[i - 1].x:
                raise HullGeometryError(
                    f"stations are not strictly increasing in x: {station_label(i, s.x)} follows "
                    f"{station_label(i - 1, secs[i - 1].x)}; order the stations from the stern (smallest x) "
                    "to the bow, each once."
                )
            validate_contour(i, s.x, s.y, s.z, s.deck)
        _check_size(secs)

    # ----------------------------------------------------------------- basic views
    @property
    def x(self) -> np.ndarray:
        """Station positions [m], increasing (stern to bow)."""
        return readonly([s.x for s in self.sections])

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
            tris += [
                (bot_p, off + bot_p1, bot_p1),
                (bot_p, off + bot_p, off + bot_p1),
            ]  # keel line (zero width)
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
        try:
            p = main_particulars(self)
            bad = ", ".join(
                f"{k} = {v}" for k, v in p.items() if isinstance(v, float) and not math.isfinite(v)
            )
        except ZeroDivisionError:
            bad = "a coefficient divides by zero"
        if bad:
            raise HullGeometryError(
                f"hull {self.name!r}: the main particulars are not finite numbers ({bad}): the offsets "
                "are too large or too small for floating point; give them in metres."
            )
        return p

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
        return Hull(sections=tuple(s.shifted(dx=dx, dz=dz) for s in self.sections), name=self.name)

    def scaled(self, factor: float) -> "Hull":
        """A new hull with every length multiplied by ``factor`` (geometric, Froude scaling)."""
        if not (math.isfinite(factor) and factor > 0):
            raise InputError(f"scale factor must be a finite number > 0; got {factor!r}.")
        return Hull(sections=tuple(s.scaled(factor) for s in self.sections), name=self.name)

    # ----------------------------------------------------------------- constructors
    @classmethod
    def from_offsets(cls, offsets: HullOffsets) -> "Hull":
        """The hull of a :class:`~seakeep.hydro.geometry.section.HullOffsets` (checked as a whole)."""
        return cls(sections=offsets.sections, name=offsets.name)

    @classmethod
    def wigley(
        cls,
        *,
        length: float,
        beam: float,
        draft: float,
        n_stations: int = 41,
        n_points: int = 41,
        freeboard: float | None = None,
    ) -> "Hull":
        """The parabolic Wigley hull y = (B/2)(1 − (2x/L)²)(1 − (z/T)²); see
        :mod:`seakeep.hydro.geometry.forms`."""
        return cls.from_offsets(
            forms.wigley(
                length=length,
                beam=beam,
                draft=draft,
                n_stations=n_stations,
                n_points=n_points,
                freeboard=freeboard,
            )
        )

    @classmethod
    def journee_wigley(cls, n: int, *, n_stations: int = 41, n_points: int = 41) -> "Hull":
        """Wigley hull I, II, III or IV of Journée (1992), model scale L = 3 m."""
        return cls.from_offsets(forms.journee_wigley(n, n_stations=n_stations, n_points=n_points))

    @classmethod
    def prismatic(
        cls,
        *,
        section: str,
        beam: float,
        draft: float,
        length: float,
        sigma: float | None = None,
        n_stations: int = 11,
        n_points: int = 65,
        freeboard: float | None = None,
    ) -> "Hull":
        """A constant section ("semicircle", "rectangle" or "lewis") extruded over ``length``."""
        return cls.from_offsets(
            forms.prismatic(
                section=section,
                beam=beam,
                draft=draft,
                length=length,
                sigma=sigma,
                n_stations=n_stations,
                n_points=n_points,
                freeboard=freeboard,
            )
        )

    @classmethod
    def flat_plate(
        cls, *, length: float, draft: float, n_stations: int = 21, freeboard: float | None = None
    ) -> "Hull":
        """A vertical surface-piercing flat plate of zero thickness (Chapman's problem)."""
        return cls.from_offsets(
            forms.flat_plate(length=length, draft=draft, n_stations=n_stations, freeboard=freeboard)
        )

    @classmethod
    def default(cls, scale: float = 1.0, *, n_stations: int = 41, n_points: int = 41) -> "Hull":
        """The built-in fast vessel: the seed paper's Table 1 particulars at ``scale`` = 1."""
        return cls.from_offsets(forms.default_hull(scale=scale, n_stations=n_stations, n_points=n_points))

    @classmethod
    def from_file(cls, path) -> "Hull":
        """Read a hull from a file in the format its name says (``docs/hull_format.md``): ``.toml``
        offsets, a ``.stl``/``.obj``/``.gdf`` mesh (:meth:`from_mesh` with its defaults), a ``.csv``
        offsets table or a PDSTRIP geometry file (``*geomet.out``, ``*.pdstrip``)."""
        return cls.from_offsets(hullio.read_hull_file(path))

    @classmethod
    def from_mesh(
        cls, path, *, n_stations: int = 41, units: str | None = None, waterline: float = 0.0
    ) -> "Hull":
        """Slice a surface mesh (STL, OBJ or WAMIT GDF) in the vessel frame into ``n_stations``
        stations; ``units`` ("m", "cm", "mm", "ft") and ``waterline`` (z of the design waterline in
        the file) place it. See :func:`seakeep.hydro.geometry.meshfile.read_mesh` for the checks."""
        return cls.from_offsets(
            meshfile.read_mesh(path, n_stations=n_stations, units=units, waterline=waterline)
        )

    def to_file(self, path) -> None:
        """Write the hull in the format its name says (``.toml``, ``.csv`` or PDSTRIP), which
        :meth:`from_file` reads back."""
        hullio.write_hull_file(self, path)


def _check_size(secs: tuple) -> None:
    """Refuse a hull shorter or lower than :data:`MIN_HULL_SIZE` (its integrals would underflow)."""
    z = np.concatenate([s.z for s in secs] + [[s.deck for s in secs]])
    for what, size in (("long (stern to bow)", secs[-1].x - secs[0].x), ("high (keel to deck)", np.ptp(z))):
        if not size >= MIN_HULL_SIZE:
            raise HullGeometryError(
                f"the hull is {size:.3g} m {what}; a hull must be at least {MIN_HULL_SIZE:g} m (1 mm) "
                "long and high: give the offsets in metres (a hull file names its units, e.g. "
                'units = "mm" in [hull]), or scale the hull up with Hull.scaled.'
            )


def _waterline_at(waterline, xs: np.ndarray) -> np.ndarray:
    try:
        wx, wz = waterline
    except (TypeError, ValueError):
        raise InputError(
            f"waterline must be an (x, elevation) pair of 1-D arrays [m]; got {type(waterline).__name__}."
        ) from None
    wx = np.asarray(wx, dtype=float)
    wz = np.asarray(wz, dtype=float)
    if wx.ndim != 1 or wx.shape != wz.shape or wx.size < 2:
        raise InputError(
            "waterline x and elevation must be 1-D arrays of one length >= 2; "
            f"got shapes {wx.shape} and {wz.shape}."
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
