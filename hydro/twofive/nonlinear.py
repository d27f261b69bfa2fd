"""The nonlinear steady flow of the 2.5D theory: the hull's cross-planes as nonlinear water entries
(the seed's §2 with the exact surface conditions), marched from the bow.

With t = (x_bow − x)/U each cross-plane sees the hull's whole section — below and above the calm
waterline, up to the deck — move through it with V = −U ∂P/∂x (P the contour node at a fixed
fractional arc length); :class:`~seakeep.hydro.twofive.entry.WaterEntry` solves the plane. The
march starts where the section's calm half-breadth first reaches ``start_fraction`` of the
largest, from rest (2.6): the surface flat and φ = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.errors import ComputationError, InputError
from seakeep.hydro.geometry import Hull
from seakeep.hydro.twofive.entry import EntrySettings, WaterEntry
from seakeep.hydro.twofive.spray import Contour, DeckWettedError, SprayDiagnostics
from seakeep.hydro.twofive.steady_flow import SteadyFlow

integrate = lazy.module("scipy.integrate")
interpolate = lazy.module("scipy.interpolate")

__all__ = ["HullContours", "NonlinearMarch", "hull_contours", "march_nonlinear", "nonlinear_flow"]

#: Stations of the nonlinear march from the bow to the stern (:func:`march_nonlinear`).
N_STATIONS = 81


@dataclass(frozen=True)
class HullContours:
    """The hull's whole half-sections along x in the cross-plane frame (z = 0 the calm level).

    Attributes
    ----------
    y, z
        PCHIP interpolators along x of the (N + 1,) contour nodes [m], keel → deck edge, equally
        spaced in arc length; ``y(x, 1)`` is ∂y/∂x.
    chine
        PCHIP interpolator of the lowest hard chine's fractional arc length (NaN where none).
    x_bow, x_start, x_end
        Where the section is born (keel or stem), where the march starts and ends [m].
    half_breadth
        Largest calm-waterline half-breadth [m].
    """

    y: object
    z: object
    chine: object
    x_bow: float
    x_start: float
    x_end: float
    half_breadth: float

    def contour(self, x: float, u: float) -> Contour:
        """The :class:`Contour` at station x for a forward speed u [m/s]."""
        c = float(self.chine(x))
        return Contour(
            y=self.y(x),
            z=self.z(x),
            vy=-u * self.y(x, 1),
            vz=-u * self.z(x, 1),
            chine=None if math.isnan(c) else c,
        )


def _full(sec, level: float, n: int, chine_deg: float):
    """A section's whole contour (keel → deck edge) relative to the level, resampled to n + 1
    nodes equally spaced in arc length, and its lowest hard chine's fractional arc length."""
    y, z = np.asarray(sec.y, float), np.asarray(sec.z, float) - level
    if z[-1] < sec.deck - level:
        y, z = np.append(y, y[-1]), np.append(z, sec.deck - level)
    seg = np.hypot(np.diff(y), np.diff(z))
    keep = np.append(seg > 0, True)
    y, z = y[keep], z[keep]
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    chine = math.nan
    if y.size > 2:
        a = np.arctan2(np.diff(z), np.diff(y))
        turn = np.degrees(np.abs(np.angle(np.exp(1j * np.diff(a)))))
        hard = np.flatnonzero(turn > chine_deg)
        if hard.size:
            chine = float(s[hard[0] + 1] / s[-1])
    q = np.linspace(0.0, s[-1], n + 1)
    return np.interp(q, s, y), np.interp(q, s, z), chine


def hull_contours(
    hull: Hull,
    *,
    heave: float = 0.0,
    pitch: float = 0.0,
    n_nodes: int = 160,
    chine_deg: float = 30.0,
    start_fraction: float = 0.2,
) -> HullContours:
    """The :class:`HullContours` of a hull at an attitude (heave [m, up], pitch [rad, bow down]).

    Sections are in the hull frame, clipped at the level (x sin θ − η3)/cos θ as
    :meth:`~seakeep.hydro.geometry.Hull.wetted` does. A station counts as wetted when its keel is
    below the level and it has breadth; a hard chine is a vertex turning by more than ``chine_deg``.
    """
    xs = hull.x
    c, s = math.cos(pitch), math.sin(pitch)
    levels = (xs * s - heave) / c
    rows, bow = [], None
    for sec, lv in zip(hull.sections, levels):
        if sec.y.size >= 2 and not sec.degenerate and sec.z[0] < lv:
            rows.append((sec.x, *_full(sec, float(lv), n_nodes, chine_deg)))
        elif rows and bow is None:
            bow = (sec, float(lv))  # the first dry (or degenerate) station forward of the wetted ones
    if len(rows) < 3:
        raise InputError(
            f"the nonlinear steady flow needs at least three wetted stations with breadth; {hull.name!r} "
            f"has {len(rows)} at heave {heave} m, pitch {pitch} rad."
        )
    x = np.array([r[0] for r in rows])
    if np.any(np.diff(x) <= 0):
        raise InputError(f"the wetted stations must increase in x; got x = {x.tolist()}.")
    ys, zs = np.array([r[1] for r in rows]), np.array([r[2] for r in rows])
    ch = np.array([r[3] for r in rows])
    py, pz = interpolate.PchipInterpolator(x, ys, axis=0), interpolate.PchipInterpolator(x, zs, axis=0)
    chine = interpolate.interp1d(x, ch, bounds_error=False, fill_value=math.nan)

    def breadth(xv):
        yy, zz = py(xv), pz(xv)
        k = int(np.argmax(zz >= 0))
        if k == 0:
            return 0.0 if zz[0] >= 0 else float(yy[-1])
        f = -zz[k - 1] / (zz[k] - zz[k - 1])
        return float(yy[k - 1] + f * (yy[k] - yy[k - 1]))

    grid = np.linspace(x[0], x[-1], 400)
    b = np.array([breadth(v) for v in grid])
    bmax = float(b.max())
    fwd = np.flatnonzero(b >= start_fraction * bmax)[-1]
    x_start = float(grid[fwd])
    x_bow = float(x[-1])
    if bow is not None and bow[0].z[0] >= bow[1]:
        # a keel rising out of the water: the section is born where the keel depth vanishes
        d0, d1 = float(zs[-1][0]), float(bow[0].z[0] - bow[1])
        x_bow = float(x[-1] + (bow[0].x - x[-1]) * (-d0) / (d1 - d0))
    return HullContours(
        y=py, z=pz, chine=chine, x_bow=x_bow, x_start=x_start, x_end=float(x[0]), half_breadth=bmax
    )


@dataclass(frozen=True)
class NonlinearMarch:
    """The nonlinear march's records at its stations (x decreasing from the start).

    Attributes
    ----------
    x
        (K,) stations [m].
    solutions
        K :class:`~seakeep.hydro.twofive.entry_pressure.EntrySolution`.
    forward_speed
        U [m/s].
    """

    x: np.ndarray
    solutions: tuple
    forward_speed: float


def march_nonlinear(
    hull: Hull,
    *,
    forward_speed: float,
    heave: float = 0.0,
    pitch: float = 0.0,
    rho: float = 1025.0,
    g: float = 9.81,
    n_stations: int = N_STATIONS,
    settings: EntrySettings = EntrySettings(),
    start_fraction: float = 0.2,
    width: float | None = None,
    progress=None,
) -> NonlinearMarch:
    """March the nonlinear steady flow from the bow to the stern.

    The free surface reaches ``width`` beyond the centreline (default max(8 B, 2 λ) with
    λ = 2πU²/g the transverse wavelength, and 4 √(g B) L/U, so no wave returns from its edge), with
    panels up to λ/24 (B/2 for g → 0).
    """
    u = float(forward_speed)
    hc = hull_contours(hull, heave=heave, pitch=pitch, start_fraction=start_fraction)
    beam = 2 * hc.half_breadth
    length = hc.x_bow - hc.x_end
    lam = 2 * math.pi * u * u / g if g > 0 else math.inf
    if width is None:
        width = max(8 * beam, min(2 * lam, 40 * beam), min(4 * math.sqrt(g * beam) * length / u, 40 * beam))
    panel_max = min(lam / 24, 4 * beam)

    def body(t):
        return hc.contour(hc.x_bow - u * t, u)

    we = WaterEntry(body, width=width, g=g, panel_max=panel_max, settings=settings)
    xs = np.linspace(hc.x_start, hc.x_end, n_stations)
    try:
        sols = we.march((hc.x_bow - xs) / u, rho=rho, progress=progress)
    except ComputationError as err:  # say where along the hull (t = (x_bow − x)/U)
        t = float(str(err).split("t = ", 1)[1].split()[0]) if "t = " in str(err) else math.nan
        raise type(err)(
            f"{err} — at station x = {hc.x_bow - u * t:.4g} m (forward speed {u:.4g} m/s, heave {heave} m, "
            f"pitch {pitch} rad)"
            + (
                "; the nonlinear steady flow wets the deck there: give the sections more freeboard or "
                "reduce the speed or trim"
                if isinstance(err, DeckWettedError)
                else ""
            )
        ) from err
    return NonlinearMarch(x=xs, solutions=tuple(sols), forward_speed=u)


def _nodes(s):
    """The contour's nodes (keel → contact) from its panels' midpoints, normals and lengths."""
    ty, tz = -s.normal_z, s.normal_y
    y = np.concatenate([[s.body_y[0] - 0.5 * s.length[0] * ty[0]], s.body_y + 0.5 * s.length * ty])
    z = np.concatenate([[s.body_z[0] - 0.5 * s.length[0] * tz[0]], s.body_z + 0.5 * s.length * tz])
    return y, z


def nonlinear_flow(
    hull: Hull, *, forward_speed, heave, pitch, rho, g, settings, transom_resistance, progress=False
) -> SteadyFlow:
    """The :class:`~seakeep.hydro.twofive.steady_flow.SteadyFlow` of the nonlinear march
    (``wave_profile`` the spray-root line; ``spray`` the per-station
    :class:`~seakeep.hydro.twofive.spray.SprayDiagnostics`); ``progress``: a tqdm bar over the
    stations."""
    from tqdm.auto import tqdm  # here: the tqdm package alone takes ~60 ms to import

    with tqdm(
        total=N_STATIONS - 1, desc="nonlinear steady flow", unit="station", disable=not progress
    ) as bar:
        m = march_nonlinear(
            hull,
            forward_speed=forward_speed,
            heave=heave,
            pitch=pitch,
            rho=rho,
            g=g,
            settings=settings,
            progress=lambda done: bar.update(done - bar.n),
        )
    u = m.forward_speed
    order = np.argsort(m.x)
    xo = m.x[order]
    sols = [m.solutions[i] for i in order]
    f3 = np.array([s.vertical_force for s in sols])
    rx = np.array([2 * np.sum(s.load * s.flux / u * s.length) for s in sols])
    root = np.array([s.spray_root[1] for s in sols])
    nodes = [_nodes(s) for s in sols]
    spray = SprayDiagnostics(
        x=xo,
        spray_root_z=root,
        contact_z=np.array([s.contact[1] for s in sols]),
        pressure_max_z=np.array([s.pressure_max_z for s in sols]),
        cuts=np.array([s.cuts for s in sols]),
        cut_angle=settings.cut_angle,
    )
    return SteadyFlow(
        theory="nonlinear",
        forward_speed=u,
        wave_resistance=float(integrate.simpson(rx, x=xo)),
        wave_profile=(xo, root),
        vertical_force_per_length=(xo, f3),
        vertical_force=float(integrate.simpson(f3, x=xo)),
        pitch_moment=float(integrate.simpson(-xo * f3, x=xo)),
        surface_y=np.zeros(0),
        surface_elevation=np.zeros((xo.size, 0)),
        x=xo,
        transom_resistance=transom_resistance,
        quadratic_resistance=math.nan,
        waterline_energy=math.nan,
        wake_energy=math.nan,
        heave=heave,
        pitch=pitch,
        rho=rho,
        g=g,
        settings=settings,
        contour_y=tuple(n[0] for n in nodes),
        contour_z=tuple(n[1] for n in nodes),
        contour_pressure=tuple(s.pressure for s in sols),
        spray=spray,
    )
