"""The grid and the integrator shared by every march of the 2.5D theory.

The cross-planes x = const are passed by the fluid at speed U, bow to stern, so "time" is
t = (x_start − x)/U. Each march (radiation: :mod:`~seakeep.hydro.twofive.radiation`, the thin plate:
:mod:`~seakeep.hydro.twofive.thin`, the steady flow: :mod:`~seakeep.hydro.twofive.steady`) builds its
hull geometry (:func:`march_geometry` or :func:`thin_geometry`), its free-surface panels and stations
(:func:`surface_and_steps`), and advances the free surface with the Störmer–Verlet scheme
(:func:`verlet`); the surface values are carried from one waterline position to the next by
:func:`shift`. The validity limits of the theory (τ > 1/4, Fn ≥ 0.5) are in
:mod:`~seakeep.hydro.twofive.validity`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.arrays import readonly
from seakeep.errors import InputError
from seakeep.hydro.geometry import WettedHull
from seakeep.hydro.geometry.section import resample_contour

interpolate = lazy.module("scipy.interpolate")

__all__ = [
    "STEADY_CORNER_GRADING",
    "MarchSettings",
    "MarchGeometry",
    "ThinGeometry",
    "SurfaceGrid",
    "MarchSpan",
    "station_nodes",
    "march_geometry",
    "thin_geometry",
    "surface_and_steps",
    "fs_offsets",
    "shift",
    "verlet",
]

#: Grading of the steady march's first free-surface panels towards the waterline point (a fraction
#: of the nominal first panel B/(2 n_body); 1 = none). Tried and measured (docs/validation.md §4):
#: a quarter brings the V-prisms' sectional force within 0.6 % of the self-similar solution up to
#: the bow (1–4 % near the bow without), but with the receding stern's surface values
#: extrapolated over several small panels a step the march diverges at 48–96 body panels (the
#: default vessel at zero trim: ζ_max from 0.39 T to 1.1 T and 8.4 T). Off until the surface is
#: a grid the hull cuts through.
STEADY_CORNER_GRADING = 1.0
#: Limits of a march's free-surface panels (a cross-plane is a dense system, ~100 bytes an entry
#: while built: 6000 panels take ~3.6 GB), steps and matrix entries built (steps × panels², some
#: µs each), checked as the grid is laid out.
MAX_SURFACE_PANELS, MAX_MARCH_STEPS, MAX_MARCH_ENTRIES = 6000, 100_000, 10**9


@dataclass(frozen=True)
class MarchSettings:
    """Numerical settings of the marching (all lengths in metres).

    n_body
        Panels on each half-section contour.
    fs_width
        Free-surface width W beyond the waterline point; default
        max(8 B, 1.5 λ(ω_min valid), 4 √(g B) L/U) so that no wave of the transient that matters
        returns from the edge during the march (checked by widening it: docs/validation.md).
    fs_panel_min, fs_panel_max
        Size of the first free-surface panel (default: the body's waterline panel, at least
        B/(2 n_body)) and the largest near the body (default λ(ω_max)/12); sizes grow
        geometrically by ``fs_growth``, and far out with the length of the waves that can have
        arrived there.
    dx
        Marching step; default the smallest of L/60, 0.4 U/ω_max, half the stability limit
        2 U √(h_min/(π g)) of the Verlet scheme on the shortest free-surface wave, and the step in
        which the waterline moves by half the first surface panel (so the surface values carried
        from one waterline position to the next are interpolated, not extrapolated far).
    """

    n_body: int = 24
    fs_width: float | None = None
    fs_panel_min: float | None = None
    fs_panel_max: float | None = None
    fs_growth: float = 1.08
    dx: float | None = None


def station_nodes(wet: WettedHull, n_body: int, *, corner_deg: float = 20.0):
    """Wetted contours resampled to n_body + 1 nodes per station; x and the breadth flags."""
    x = wet.x
    ys = np.zeros((x.size, n_body + 1))
    zs = np.zeros_like(ys)
    ok = np.zeros(x.size, dtype=bool)
    for i, s in enumerate(wet.sections):
        if s.y.size >= 2 and s.half_breadth > 1e-9 * max(s.draft, 1e-12):
            ys[i], zs[i] = resample_contour(s.y, s.z - s.waterline_z, n_body, corner_deg=corner_deg)
            ok[i] = True
    return x, ys, zs, ok


@dataclass(frozen=True)
class MarchGeometry:
    """The hull as the march sees it: contour nodes along x and the marching span.

    Attributes
    ----------
    y, z
        PCHIP interpolators of the n_body + 1 contour nodes [m] (keel to waterline point, the
        waterline at z = 0) along x; ``y(x, 1)`` is ∂y/∂x.
    x_start, x_end
        Where the march starts (near the bow) and ends [m], x_start > x_end.
    beam
        Largest waterline beam 2b [m].
    slope
        Largest |∂b/∂x| of the waterline point.
    y_ref, z_ref
        (n_body + 1,) nodes of the foremost section with breadth (they size the first surface panel).
    """

    y: interpolate.PchipInterpolator
    z: interpolate.PchipInterpolator
    x_start: float
    x_end: float
    beam: float
    slope: float
    y_ref: np.ndarray
    z_ref: np.ndarray

    @property
    def length(self) -> float:
        """Marched length x_start − x_end [m]."""
        return self.x_start - self.x_end

    @property
    def span(self) -> "MarchSpan":
        """The :class:`MarchSpan` that sizes the grid."""
        return MarchSpan(
            beam=self.beam,
            y_ref=self.y_ref,
            z_ref=self.z_ref,
            x_start=self.x_start,
            x_end=self.x_end,
            slope=self.slope,
        )


def march_geometry(
    wet: WettedHull, n_body: int, *, end_fraction: float = 0.02, corner_deg: float = 20.0
) -> MarchGeometry:
    """The :class:`MarchGeometry` of a wetted hull (nodes resampled to ``n_body`` panels).

    Stations with breadth take part, and so do closed ends — a stem or a closed stern, stations
    on the centreline with draft — whose nodes are the centreline line resampled like the others.
    The march starts (ends) a fraction ``end_fraction`` of the end segment inside a closed end,
    where the section is small but finite: the bow segment, where a thin hull's sources are
    strongest, is not skipped (skipping it lost 10 % of the wave resistance at 81 stations), and
    a closed stern really closes.
    """
    x_st, ys, zs, ok = station_nodes(wet, n_body, corner_deg=corner_deg)
    idx = list(np.flatnonzero(ok))
    if len(idx) < 2:
        raise InputError(
            "the 2.5D theory needs at least two stations with breadth; a hull of zero thickness "
            "(a flat plate) has no steady disturbance in the linear theory (its wave resistance is 0) "
            "and its radiation problems are marched by march_radiation with thin sections."
        )
    secs = wet.sections
    ends = {"fwd": None, "aft": None}
    for key, j in (("fwd", idx[-1] + 1), ("aft", idx[0] - 1)):
        if 0 <= j < x_st.size and secs[j].y.size >= 2 and secs[j].draft > 0:
            t = 0.5 * (1 - np.cos(np.pi * np.arange(n_body + 1) / n_body))
            ys[j] = 0.0
            zs[j] = -secs[j].draft * (1 - t)
            ends[key] = j
    use = sorted(idx + [j for j in ends.values() if j is not None])
    xv = x_st[use]
    py = interpolate.PchipInterpolator(xv, ys[use], axis=0)
    pz = interpolate.PchipInterpolator(xv, zs[use], axis=0)
    x_start, x_end = xv[-1], xv[0]
    if ends["fwd"] is not None:
        x_start = xv[-1] - end_fraction * (xv[-1] - xv[-2])
    if ends["aft"] is not None:
        x_end = xv[0] + end_fraction * (xv[1] - xv[0])
    beam = 2 * ys[idx, -1].max()
    slope = float(np.abs(np.diff(ys[use, -1]) / np.diff(xv)).max())
    return MarchGeometry(
        y=py,
        z=pz,
        x_start=float(x_start),
        x_end=float(x_end),
        beam=float(beam),
        slope=slope,
        y_ref=readonly(ys[idx[-1]]),
        z_ref=readonly(zs[idx[-1]]),
    )


@dataclass(frozen=True)
class ThinGeometry:
    """A zero-thickness hull as the march sees it: the draft T(x) [m] as a PCHIP interpolator,
    the marching span x_start > x_end [m] and the largest draft [m]."""

    draft: interpolate.PchipInterpolator
    x_start: float
    x_end: float
    max_draft: float


def thin_geometry(wet: WettedHull) -> ThinGeometry | None:
    """A zero-thickness hull (every wetted station on the centreline, e.g. Chapman's plate):
    its :class:`ThinGeometry`, or None for a hull with breadth. A hull mixing thin and thick
    stations (a hull with a skeg) is not handled."""
    x, secs = wet.x, wet.sections
    has = np.array([s.y.size >= 2 and s.draft > 0 for s in secs])
    thin = np.array([s.y.size >= 2 and s.half_breadth <= 1e-9 * max(s.draft, 1e-12) for s in secs])
    if not has.any() or not np.all(thin[has]):
        return None
    idx = np.flatnonzero(has)
    if idx.size < 2 or np.any(np.diff(idx) != 1):
        raise InputError("a zero-thickness hull needs at least two neighbouring stations with draft.")
    draft = np.array([secs[i].draft for i in idx])
    return ThinGeometry(
        draft=interpolate.PchipInterpolator(x[idx], draft),
        x_start=float(x[idx[-1]]),
        x_end=float(x[idx[0]]),
        max_draft=float(draft.max()),
    )


@dataclass(frozen=True)
class SurfaceGrid:
    """The free-surface panels and the marching stations of one march.

    Attributes
    ----------
    offsets
        (Nf + 1,) free-surface nodes as offsets from the waterline point [m].
    mid
        (Nf,) panel midpoints [m] (where the surface values live).
    x, times
        (K + 1,) marching stations [m], decreasing from ``x_start``, and t = (x_start − x)/U [s].
    """

    offsets: np.ndarray
    mid: np.ndarray
    x: np.ndarray
    times: np.ndarray


@dataclass(frozen=True)
class MarchSpan:
    """What sizes a march's grid: the largest beam [m], the nodes (y_ref, z_ref) [m] of the
    foremost section (its waterline panel sizes the first surface panel), the span x_start >
    x_end [m] and the largest |∂b/∂x| of the waterline point."""

    beam: float
    y_ref: np.ndarray
    z_ref: np.ndarray
    x_start: float
    x_end: float
    slope: float


def surface_and_steps(
    settings: MarchSettings, span: MarchSpan, *, g, u, width, hmax, dx_limits, corner=1.0
) -> SurfaceGrid:
    """Free-surface offsets (from the waterline point) and marching stations, shared by the
    radiation, thin-plate and steady marches. ``width``, ``hmax`` are the defaults unless
    ``settings`` overrides them; ``dx_limits`` are the march's own step limits besides the Verlet
    stability limit and the waterline's motion (half the first surface panel per step)."""
    beam, y_ref, z_ref, slope = span.beam, span.y_ref, span.z_ref, span.slope
    x_start, x_end = span.x_start, span.x_end
    length = x_start - x_end
    t_max = length / u
    seg = np.hypot(np.diff(y_ref), np.diff(z_ref))
    h0 = settings.fs_panel_min or max(float(seg[-1]), beam / (2 * settings.n_body))
    offs = fs_offsets(
        settings.fs_width or width,
        h0,
        settings.fs_panel_max or max(h0, hmax),
        settings.fs_growth,
        g,
        t_max,
        corner,
    )
    # the waterline may move by half the first ungraded panel a step (the graded ones next to it
    # are interpolated between, as the hull widens, or extrapolated over, as it narrows)
    dx = settings.dx or min(*dx_limits, u * math.sqrt(offs[1] / (math.pi * g)), 0.5 * h0 / max(slope, 1e-12))
    nsteps = max(2, math.ceil(length / dx)) if dx > 0 else math.inf
    entries = (nsteps + 1) * (settings.n_body + offs.size - 1) ** 2
    if nsteps > MAX_MARCH_STEPS or entries > MAX_MARCH_ENTRIES:
        raise InputError(
            f"the 2.5D march would take {nsteps:.4g} steps of dx = {dx:.3g} m over {length:.4g} m at U = "
            f"{u:.4g} m/s with {offs.size - 1} surface panels, {entries:.3g} matrix entries; the limits are "
            f"{MAX_MARCH_STEPS} steps and {MAX_MARCH_ENTRIES:.3g} entries: raise forward_speed, lower the "
            "highest frequency or give MarchSettings(dx=..., fs_width=...)."
        )
    xs = np.linspace(x_start, x_end, nsteps + 1)
    return SurfaceGrid(
        offsets=readonly(offs),
        mid=readonly(0.5 * (offs[:-1] + offs[1:])),
        x=readonly(xs),
        times=readonly((x_start - xs) / u),
    )


def fs_offsets(width, h0, hmax, growth, g, t_max, corner=1.0):
    """Free-surface nodes, as offsets from the waterline point, out to ``width``.

    With ``corner`` < 1 the first panels are graded towards the waterline point, from
    ``corner`` × h0 up to h0 by a ratio of 1.25 (the flow is singular there).

    Sizes grow geometrically from h0 up to hmax (a twelfth of the shortest wave) — and, far out,
    beyond that: by the end of the march only waves whose group velocity g/(2ω) carried them that
    far have arrived, and they are long, λ = 8π d²/(g t_max²) at distance d; a tenth of that is
    the largest panel allowed there.
    """
    d = [0.0]
    h = h0 * corner
    while h < h0:
        d.append(d[-1] + h)
        h *= 1.25
    h = h0
    while d[-1] < width:
        if len(d) > MAX_SURFACE_PANELS:
            raise InputError(
                f"the 2.5D march's free surface would need over {MAX_SURFACE_PANELS} panels (the limit) to "
                f"reach {width:.4g} m, from {h0:.3g} m growing to {hmax:.3g} m (march time L/U = {t_max:.3g} "
                "s): raise forward_speed, lower the highest frequency or set MarchSettings(fs_width=...)."
            )
        d.append(d[-1] + h)
        reach = 8 * math.pi * d[-1] ** 2 / (g * t_max**2) / 10
        grow = growth if reach <= hmax else max(growth, 1.15)  # far out only long waves: grow faster
        h = min(h * grow, max(hmax, reach))
    d = np.array(d)
    return d * (width / d[-1])


def shift(fs_mid, db, ndim, span=0.0):
    """Carry free-surface values from one waterline position to the next (the waterline moves
    out by db): a fixed point y = b + d sits at offset d − db.

    Inside the surface, cubic Lagrange interpolation on the four nodes around the point: the
    values are carried at every step, and linear interpolation smeared them by about
    ½ t (1 − t) h² f'' a step (t = db/h) — an error that does not fall with the step and made
    the steady force of a V-prism at trim and the default vessel's F3 drift by 3–6 % as the
    step was refined. Where a receding hull uncovers surface (offsets below the first point),
    linear extrapolation along the line through the first point and the first point at least
    ``span`` beyond it (the panels graded towards the waterline point are smaller than the step's
    motion, and a slope taken across the first two of them amplified their jitter until the
    march diverged: a strut of B/L 0.04 at Fn 2); beyond the outer edge the last value."""
    if db == 0.0:
        return lambda a: a
    n = fs_mid.size
    q = np.minimum(fs_mid + db, fs_mid[-1])
    i = np.clip(np.searchsorted(fs_mid, q) - 1, 0, n - 2)
    inside = q >= fs_mid[0]
    if n >= 4:
        st = np.clip(i - 1, 0, n - 4)
        idx = st[:, None] + np.arange(4)[None, :]
        xn = fs_mid[idx]
        w = np.ones((q.size, 4))
        for a_ in range(4):
            for b_ in range(4):
                if a_ != b_:
                    w[:, a_] *= (q - xn[:, b_]) / (xn[:, a_] - xn[:, b_])
    else:
        idx = np.stack([i, i + 1], axis=1)
        t = (q - fs_mid[i]) / (fs_mid[i + 1] - fs_mid[i])
        w = np.stack([1 - t, t], axis=1)
    if not inside.all():
        j = int(np.clip(np.searchsorted(fs_mid, fs_mid[0] + span), 1, n - 1))
        out = ~inside
        t = (q[out] - fs_mid[0]) / (fs_mid[j] - fs_mid[0])
        idx[out] = 0  # the line through the first point (index 0, weight 1 − t) and point j
        idx[out, 1] = j
        w[out] = 0.0
        w[out, 0], w[out, 1] = 1 - t, t
    w = w.reshape(w.shape + (1,) * (ndim - 1))
    return lambda a: np.sum(w * a[idx], axis=1)


def verlet(times, g, phi, zeta, bvp, record, carry):
    """March the free surface with the Störmer–Verlet scheme (shared by every march).

    ``bvp(k, phi)`` solves station k's boundary-value problem for the surface potential and
    returns ``(state, dphidz)``; ``record(k, state, zeta)`` keeps what the march wants of it;
    ``carry(k, state, phi, zeta)`` carries the surface values to station k + 1's points (the
    waterline moves). The scheme: ζ½ = ζ + ½Δt ∂φ/∂z, φ ← φ − Δt g ζ½, solve, ζ ← ζ½ + ½Δt ∂φ/∂z.
    """
    state, dz = bvp(0, phi)
    record(0, state, zeta)
    for k in range(len(times) - 1):
        dt = times[k + 1] - times[k]
        zeta_h = zeta + 0.5 * dt * dz
        phi = phi - dt * g * zeta_h
        phi, zeta_h = carry(k, state, phi, zeta_h)
        state, dz = bvp(k + 1, phi)
        zeta = zeta_h + 0.5 * dt * dz
        record(k + 1, state, zeta)
