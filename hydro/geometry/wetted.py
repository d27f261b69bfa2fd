"""The hull clipped at its waterline, and the integrals over it that geometry alone gives.

Integrals along the hull use Simpson's rule over the stations (scipy ``simpson``, which takes
unequal spacing); integrals over a section use the exact polygon formulas of its contour
(:class:`~seakeep.hydro.geometry.section.WettedSection`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.arrays import readonly
from seakeep.errors import InputError

integrate = lazy.module("scipy.integrate")

__all__ = ["WettedHull", "volume_integrals", "waterplane_integrals", "main_particulars"]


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
        object.__setattr__(self, "waterline_elevation", readonly(self.waterline_elevation))

    @property
    def x(self) -> np.ndarray:
        """Station positions, hull frame [m]."""
        return readonly([s.x for s in self.sections])

    @property
    def area(self) -> np.ndarray:
        """Immersed section areas [m²]."""
        return readonly([s.area for s in self.sections])

    @property
    def half_breadth(self) -> np.ndarray:
        """Waterline half-breadths b(x) [m]."""
        return readonly([s.half_breadth for s in self.sections])

    @property
    def centroid_z(self) -> np.ndarray:
        """z of the section centroids, hull frame [m]."""
        return readonly([s.centroid_z for s in self.sections])

    @property
    def waterline_z(self) -> np.ndarray:
        """Clip level z of each station, hull frame [m]."""
        return readonly([s.waterline_z for s in self.sections])

    def to_vessel(self, x, z):
        """Map hull-frame (x, z) to the level vessel frame at this attitude (exact rotation)."""
        c, s = math.cos(self.pitch), math.sin(self.pitch)
        x = np.asarray(x, dtype=float)
        z = np.asarray(z, dtype=float)
        return x * c + z * s, -x * s + z * c + self.heave


def _integrate(f: np.ndarray, x: np.ndarray) -> float:
    return float(integrate.simpson(f, x=x))


def volume_integrals(w: WettedHull):
    """∇ and the centre of buoyancy, in the vessel frame (exact rotation of hull-frame moments)."""
    x, area, zc = w.x, w.area, w.centroid_z
    vol = _integrate(area, x)
    if vol <= 0.0:
        return 0.0, None
    xb_h = _integrate(x * area, x) / vol
    zb_h = _integrate(zc * area, x) / vol
    xb, zb = w.to_vessel(xb_h, zb_h)
    return vol, np.array([float(xb), 0.0, float(zb)])


def waterplane_integrals(w: WettedHull):
    """A_wp, ∫x dA, ∫x² dA, ∫y² dA and the mean elevation, over the horizontal projection."""
    b = w.half_breadth
    xe, ze = w.to_vessel(w.x, w.waterline_z)
    area = _integrate(2 * b, xe)
    sx = _integrate(2 * b * xe, xe)
    ixx = _integrate(2 * b * xe * xe, xe)
    iyy = _integrate(2.0 / 3.0 * b**3, xe)
    zf = _integrate(2 * b * ze, xe) / area if area > 0 else 0.0
    return area, sx, ixx, iyy, zf


def main_particulars(hull) -> dict:
    """Main particulars at the calm waterline (zero heave and pitch) [SI].

    ``length`` is the waterline length: from the aftmost to the foremost station with
    waterline breadth, extended to a neighbouring station of zero breadth where the waterline
    closes (stem or closed stern). ``beam`` is the largest waterline beam 2b, ``draft`` the
    largest depth of the keel below the waterline.

    Parameters
    ----------
    hull
        A :class:`~seakeep.hydro.Hull` (its ``calm`` wetted hull, ``name`` and ``transom`` are read).
    """
    w = hull.calm
    x, b, area = w.x, w.half_breadth, w.area
    wet = np.flatnonzero((b > 0) | (area > 0))
    if wet.size == 0:
        raise InputError(f"hull {hull.name!r} does not reach the calm waterline z = 0 at any station.")
    i0, i1 = int(wet[0]), int(wet[-1])
    if i0 > 0:
        i0 -= 1
    if i1 < len(x) - 1:
        i1 += 1
    length = float(x[i1] - x[i0])
    beam = float(2 * b.max())
    draft = float(max(s.draft for s in w.sections))
    vol, cb = volume_integrals(w)
    awp, sx, _, _, _ = waterplane_integrals(w)
    amax = float(area.max())
    lbt = length * beam * draft
    return {
        "length": length,
        "beam": beam,
        "draft": draft,
        "displacement_volume": vol,
        "block_coefficient": vol / lbt if lbt > 0 else 0.0,
        "midship_coefficient": amax / (beam * draft) if beam * draft > 0 else 0.0,
        "prismatic_coefficient": vol / (amax * length) if amax > 0 else 0.0,
        "waterplane_coefficient": awp / (length * beam) if beam > 0 else 0.0,
        "lcb": None if cb is None else float(cb[0]),
        "lcf": sx / awp if awp > 0 else None,
        "transom": hull.transom,
        "transom_area": float(area[0]) if hull.transom else 0.0,
        "stations": len(x),
    }
