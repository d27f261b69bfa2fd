"""Marching from the bow: the linear 2.5D (2D+t) radiation problem of Faltinsen & Zhao (1991).

The cross-planes x = const are passed by the fluid at speed U, bow to stern, so "time" is
t = (x_bow − x)/U. In each plane the unsteady potential Φ_j solves the 2D Laplace problem of
:mod:`seakeep.hydro.cross2d`; the linear free-surface conditions (2.11), (2.12) with φs = 0 are
the evolution equations, written here with ξ = x_bow − x (the paper's x, which points aft):

    ∂Φ/∂ξ = (−iω Φ − g ζ) / U,        ∂ζ/∂ξ = (−iω ζ + ∂Φ/∂z) / U        on z = 0,

started from Φ = ζ = 0 at the bow (2.6). The body condition (2.13) of the linear theory, turned
into the vessel frame (x forward, pitch bow down), is ∂Φ_j/∂N = iω n_j + U m_j with m5 = n3,
m6 = −n2; it is linear in the body data, so two basis solutions per symmetry class are marched
for every frequency — Φ[n] and Φ[x n] — and combined:

    Φ_heave = iω Φ[n3],  Φ_pitch = −iω Φ[x n3] + U Φ[n3],
    Φ_sway = iω Φ[n2],   Φ_roll = iω Φ[n4],   Φ_yaw = iω Φ[x n2] − U Φ[n2].

Time stepping: the paper uses second-order Runge–Kutta, which on the free surface's oscillatory
modes grows by (λΔt)⁴/8 per step and over a long hull amplifies the shortest waves into a
saw-tooth (seen here: 150× over 650 steps at Δt √(g k_max) = 0.5). seakeep instead writes the
state as (Φ, ζ) e^{iωt} — so the iω terms are integrated exactly — and advances the remaining
gravity-wave system Φ̃_t = −g ζ̃, ζ̃_t = ∂Φ̃/∂z with the Störmer–Verlet scheme, second order and
symplectic: no growth for Δt √(g k_max) < 2. One boundary-value solve per station, its LU
factorisation serving every frequency and basis solution. The free surface runs from the
body's waterline point to a width W beyond it; its panels are measured from the waterline
point, so when the beam changes the surface values are carried over by linear interpolation.

A hull of zero thickness (Chapman's plate, :meth:`Hull.flat_plate`) is marched with the
double-layer sections of :class:`~seakeep.hydro.cross2d.ThinSection` and, where its draft
shrinks aft, the trailing vortex sheet (:func:`_march_thin`).

Forces: the sectional integrals H_kj(x) = ρ ∫ n_k' Φ_j dl are integrated along the hull with the
same operator as the strip theories (:func:`seakeep.hydro.strip._stf_operator`), which is the
pressure −ρ(iω − U∂x)Φ integrated by parts (the seed's eqs. 2.20–2.23 with φs = 0), with the
jump of H from 0 at the bow (the undisturbed flow ahead of it: a plate's leading-edge force)
and the transom term kept.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from seakeep.errors import InputError, ValidityWarning
from seakeep.hydro.cross2d import CrossSection, ThinSection
from seakeep.hydro.hull import Hull
from seakeep.hydro.moving_body import ContourMotion, potential_rate
from seakeep.hydro.section2d import resample_contour
from seakeep.hydro.strip import DOFS, _row_weights, assemble

__all__ = ["MarchSettings", "RadiationMarch", "march_radiation", "radiation_coefficients", "SteadyFlow",
           "solve_steady", "TAU_MIN", "FN_MIN", "froude_validity"]

#: The theory has no upstream influence: it needs τ = ωU/g > 1/4.
TAU_MIN = 0.25
#: The theory neglects the transverse waves: the seed (§3) finds its steady flow in good agreement
#: with Michell's integral "at high Froude number (greater than ca. 0.5)" and in large
#: disagreement below; Fn = U/√(gL) below this is flagged.
FN_MIN = 0.5
#: Grading of the steady march's first free-surface panels towards the waterline point (a fraction
#: of the nominal first panel B/(2 n_body); 1 = none). Tried and measured (docs/validation.md §4):
#: a quarter brings the V-prisms' sectional force within 0.6 % of the self-similar solution up to
#: the bow (1–4 % near the bow without), but with the receding stern's surface values
#: extrapolated over several small panels a step the march diverges at 48–96 body panels (the
#: default vessel at zero trim: ζ_max from 0.39 T to 1.1 T and 8.4 T). Off until the surface is
#: a grid the hull cuts through.
STEADY_CORNER_GRADING = 1.0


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


def _station_nodes(hull: Hull, n_body: int, wet=None, corner_deg: float = 20.0):
    """Wetted contours resampled to n_body + 1 nodes per station; x and the breadth flags."""
    wet = hull.calm if wet is None else wet
    x = wet.x
    ys = np.zeros((x.size, n_body + 1))
    zs = np.zeros_like(ys)
    ok = np.zeros(x.size, dtype=bool)
    for i, s in enumerate(wet.sections):
        if s.y.size >= 2 and s.half_breadth > 1e-9 * max(s.draft, 1e-12):
            ys[i], zs[i] = resample_contour(s.y, s.z - s.waterline_z, n_body, corner_deg=corner_deg)
            ok[i] = True
    return x, ys, zs, ok


def _march_geometry(hull: Hull, n_body: int, wet=None, end_fraction: float = 0.02, corner_deg: float = 20.0):
    """Contour nodes along x as PCHIP interpolators, and the marching span (x_start > x_end).

    Stations with breadth take part, and so do closed ends — a stem or a closed stern, stations
    on the centreline with draft — whose nodes are the centreline line resampled like the others.
    The march starts (ends) a fraction ``end_fraction`` of the end segment inside a closed end,
    where the section is small but finite: the bow segment, where a thin hull's sources are
    strongest, is not skipped (skipping it lost 10 % of the wave resistance at 81 stations), and
    a closed stern really closes.
    """
    from scipy.interpolate import PchipInterpolator

    wet = hull.calm if wet is None else wet
    x_st, ys, zs, ok = _station_nodes(hull, n_body, wet=wet, corner_deg=corner_deg)
    idx = list(np.flatnonzero(ok))
    if len(idx) < 2:
        raise InputError("the 2.5D theory needs at least two stations with breadth; a hull of zero thickness "
                         "(a flat plate) has no steady disturbance in the linear theory (its wave resistance is 0) "
                         "and its radiation problems are marched by march_radiation with thin sections.")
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
    py = PchipInterpolator(xv, ys[use], axis=0)
    pz = PchipInterpolator(xv, zs[use], axis=0)
    x_start, x_end = xv[-1], xv[0]
    if ends["fwd"] is not None:
        x_start = xv[-1] - end_fraction * (xv[-1] - xv[-2])
    if ends["aft"] is not None:
        x_end = xv[0] + end_fraction * (xv[1] - xv[0])
    beam = 2 * ys[idx, -1].max()
    slope = float(np.abs(np.diff(ys[use, -1]) / np.diff(xv)).max())
    return py, pz, x_start, x_end, beam, slope, ys[idx[-1]], zs[idx[-1]]


def _thin_geometry(hull: Hull, wet=None):
    """A zero-thickness hull (every wetted station on the centreline, e.g. Chapman's plate):
    its draft T(x) as a PCHIP interpolator and the marching span, or None for a hull with
    breadth. A hull mixing thin and thick stations (a hull with a skeg) is not handled."""
    from scipy.interpolate import PchipInterpolator

    wet = hull.calm if wet is None else wet
    x, secs = wet.x, wet.sections
    has = np.array([s.y.size >= 2 and s.draft > 0 for s in secs])
    thin = np.array([s.y.size >= 2 and s.half_breadth <= 1e-9 * max(s.draft, 1e-12) for s in secs])
    if not has.any() or not np.all(thin[has]):
        return None
    idx = np.flatnonzero(has)
    if idx.size < 2 or np.any(np.diff(idx) != 1):
        raise InputError("a zero-thickness hull needs at least two neighbouring stations with draft.")
    draft = np.array([secs[i].draft for i in idx])
    return PchipInterpolator(x[idx], draft), float(x[idx[-1]]), float(x[idx[0]]), float(draft.max())


def _surface_and_steps(settings, *, beam, y_ref, z_ref, g, u, length, slope, width, hmax, dx_limits, corner=1.0):
    """Free-surface offsets (from the waterline point) and marching stations, shared by the
    radiation and the steady marches. ``width``, ``hmax`` are the defaults unless ``settings``
    overrides them; ``dx_limits`` are the march's own step limits besides the Verlet stability
    limit and the waterline's motion (half the first surface panel per step)."""
    t_max = length / u
    seg = np.hypot(np.diff(y_ref), np.diff(z_ref))
    h0 = settings.fs_panel_min or max(float(seg[-1]), beam / (2 * settings.n_body))
    offs = _fs_offsets(settings.fs_width or width, h0, settings.fs_panel_max or max(h0, hmax), settings.fs_growth,
                       g, t_max, corner)
    # the waterline may move by half the first ungraded panel a step (the graded ones next to it
    # are interpolated between, as the hull widens, or extrapolated over, as it narrows)
    dx = settings.dx or min(*dx_limits, u * math.sqrt(offs[1] / (math.pi * g)), 0.5 * h0 / max(slope, 1e-12))
    nsteps = max(2, int(math.ceil(length / dx)))
    return offs, 0.5 * (offs[:-1] + offs[1:]), nsteps


def _fs_offsets(width, h0, hmax, growth, g, t_max, corner=1.0):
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
        d.append(d[-1] + h)
        reach = 8 * math.pi * d[-1] ** 2 / (g * t_max**2) / 10
        grow = growth if reach <= hmax else max(growth, 1.15)  # far out only long waves: grow faster
        h = min(h * grow, max(hmax, reach))
    d = np.array(d)
    return d * (width / d[-1])


def _shift(fs_mid, db, ndim, span=0.0):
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


def _verlet(times, g, phi, zeta, bvp, record, carry):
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


@dataclass(frozen=True)
class RadiationMarch:
    """Result of a linear 2.5D radiation march: sectional integrals along the hull.

    ``x`` (X,) marching stations [m, vessel frame], decreasing from the bow; ``h_sym`` (X, W, 2)
    ρ∫n3 Φ dl of the basis solutions Φ[n3], Φ[x n3]; ``h_anti`` (X, W, 2, 3) ρ∫n_k Φ dl, k =
    sway, roll, of Φ[n2], Φ[n4], Φ[x n2] — all complex, per unit normal velocity.
    ``edge_anti`` (X, W, 2, 3), for a plate shedding a vortex sheet from its keel, the part of
    dH/dx that is not ∂Φ/∂x: 2ρ n_k Φ(keel) dT/dx (Leibniz's rule — the jump at the keel is
    not zero with a sheet below it), or None.
    """

    x: np.ndarray
    omega: np.ndarray
    h_sym: np.ndarray
    h_anti: np.ndarray
    edge_anti: np.ndarray | None = None


def march_radiation(hull: Hull, omega, *, forward_speed: float, rho: float = 1025.0, g: float = 9.81,
                    settings: MarchSettings = MarchSettings(), symmetric=True, antisymmetric=True) -> RadiationMarch:
    """March the linear 2.5D radiation problems from the bow to the stern.

    Parameters
    ----------
    hull
        The hull at its calm waterline.
    omega
        (W,) encounter frequencies [rad/s] > 0.
    forward_speed
        U [m/s] > 0.
    settings
        :class:`MarchSettings`.
    symmetric, antisymmetric
        Which problems to march (heave/pitch, sway/roll/yaw).
    """
    w = np.asarray(omega, dtype=float)
    u = float(forward_speed)
    if not (math.isfinite(u) and u > 0):
        raise InputError(f"the 2.5D theory needs forward_speed > 0 m/s; got {forward_speed!r} (use a strip theory at U = 0).")
    thin = _thin_geometry(hull)
    if thin is not None:
        return _march_thin(thin, w, u, rho=rho, g=g, settings=settings, antisymmetric=antisymmetric)
    py, pz, x_bow, x_end, beam, slope, y_ref, z_ref = _march_geometry(hull, settings.n_body)
    tau = w * u / g
    valid = tau > TAU_MIN
    wl = w[valid] if valid.any() else w
    lam_long = 2 * math.pi * g / wl.min() ** 2
    lam_short = 2 * math.pi * g / w.max() ** 2
    length = x_bow - x_end
    t_max = length / u
    # wide enough that the waves of the transient (the long ones travel fast: √(g B) for waves
    # as long as the beam) do not come back from the edge during the march; steps: the body data
    # e^{iωt} sampled at ω Δt <= 0.4, and the Verlet scheme's stability limit Δt √(g k_max) < 2
    # kept with a factor 2 (k_max = π / the smallest surface panel)
    offs, fs_mid, nsteps = _surface_and_steps(
        settings, beam=beam, y_ref=y_ref, z_ref=z_ref, g=g, u=u, length=length, slope=slope,
        width=max(8 * beam, 1.5 * lam_long, 4 * math.sqrt(g * beam) * t_max), hmax=lam_short / 12,
        dx_limits=(length / 60, 0.4 * u / w.max()))
    xs = np.linspace(x_bow, x_end, nsteps + 1)
    times = (x_bow - xs) / u

    def geometry(xv):
        return py(xv), pz(xv)

    nw = w.size
    problems = []
    if symmetric:
        problems.append(True)
    if antisymmetric:
        problems.append(False)
    h_sym = np.zeros((xs.size, nw, 2), dtype=complex)
    h_anti = np.zeros((xs.size, nw, 2, 3), dtype=complex)
    iw = 1j * w
    for sym in problems:
        nbasis = 2 if sym else 3
        shape = (fs_mid.size, nw, nbasis)
        phi = np.zeros(shape, dtype=complex)
        zeta = np.zeros(shape, dtype=complex)
        cache = {}

        def section(k):
            if k not in cache:
                y, z = geometry(xs[k])
                cs = CrossSection.build(y, z, y[-1] + offs, symmetric=sym)
                cache.clear()
                cache[k] = (cs, y[-1])
            return cache[k]

        def flux(cs, xv):
            if sym:
                f = np.stack([cs.normal_z, xv * cs.normal_z], axis=-1)
            else:
                n4 = cs.body_y * cs.normal_z - cs.body_z * cs.normal_y
                f = np.stack([cs.normal_y, n4, xv * cs.normal_y], axis=-1)
            return np.broadcast_to(f[:, None, :], (f.shape[0], nw, nbasis)).astype(complex)

        def shifter(db):
            """Carry values on the free-surface points from one waterline position to the next:
            a fixed point y = b + d sits at offset d − db when the waterline moves out by db."""
            return _shift(fs_mid, db, 3)

        def bvp(k, phi_t):
            """Body potential Φ̃ and ∂Φ̃/∂z on the surface at station k for the surface potential
            Φ̃ (all with the integrating factor e^{iωt}: the body data become n e^{iωt})."""
            cs, bw = section(k)
            nb = cs.body_y.size
            data = flux(cs, xs[k]) * np.exp(iw * times[k])[None, :, None]
            body, dz = cs.solve(data.reshape(nb, -1), phi_t.reshape(fs_mid.size, -1))
            return (cs, bw, body.reshape(nb, nw, nbasis)), dz.reshape(shape)

        def record(k, st, zeta_):
            cs, _, body_t = st
            body = body_t * np.exp(-iw * times[k])[None, :, None]  # back to Φ
            wts = 2 * rho * cs.body_length
            if sym:
                h_sym[k] = np.einsum("n,nwb->wb", wts * cs.normal_z, body)
            else:
                n4 = cs.body_y * cs.normal_z - cs.body_z * cs.normal_y
                h_anti[k, :, 0] = np.einsum("n,nwb->wb", wts * cs.normal_y, body)
                h_anti[k, :, 1] = np.einsum("n,nwb->wb", wts * n4, body)

        def carry(k, st, phi_, zeta_):
            move = shifter(section(k + 1)[1] - st[1])
            return move(phi_), move(zeta_)

        # Störmer–Verlet on (Φ̃, ζ̃) = (Φ, ζ) e^{iωt}: the ω terms of (2.11)-(2.12) are exact, the
        # gravity-wave part symplectic — no growth of short waves for Δt √(g k_max) < 2
        _verlet(times, g, phi, zeta, bvp, record, carry)
    return RadiationMarch(x=xs, omega=w, h_sym=h_sym, h_anti=h_anti)


def _march_thin(geom, w, u, *, rho, g, settings, antisymmetric):
    """The march of :func:`march_radiation` for a zero-thickness hull (Chapman's plate).

    Only the antisymmetric problems exist (a plate does not disturb a flow symmetric about
    it: heave and pitch are zero). Each station is a :class:`~seakeep.hydro.cross2d.ThinSection`
    of the local draft T(x). Where the draft shrinks aft — the plate's edge is then a trailing
    edge — the vortex sheet stays behind on the centreplane below the keel: its potential jump
    is the plate's at that depth when the edge left it (Kutta: the pressure is continuous at
    the trailing edge and across the sheet), carried unchanged with the e^{iωt} factor —
    (iω − U∂x)[φ] = 0 — so that with the integrating factor it is simply frozen. A plate of
    constant draft sheds its sheet only at its last station, where it has no upstream effect;
    the force keeps the last station's end term (:func:`seakeep.hydro.strip.assemble`).
    """
    draft_of, x_bow, x_end, t_max_draft = geom
    n = settings.n_body
    nw = w.size
    tau = w * u / g
    valid = tau > TAU_MIN
    wl = w[valid] if valid.any() else w
    length = x_bow - x_end
    probe = ThinSection.build(t_max_draft, n, [0.0, t_max_draft])
    z_ref = np.concatenate([[-t_max_draft], np.cumsum(probe.body_length) - t_max_draft])
    offs, fs_mid, nsteps = _surface_and_steps(
        settings, beam=t_max_draft, y_ref=np.zeros(n + 1), z_ref=z_ref, g=g, u=u, length=length, slope=0.0,
        width=max(8 * t_max_draft, 1.5 * 2 * math.pi * g / wl.min() ** 2, 4 * math.sqrt(g * t_max_draft) * length / u),
        hmax=2 * math.pi * g / w.max() ** 2 / 12, dx_limits=(length / 60, 0.4 * u / w.max()))
    xs = np.linspace(x_bow, x_end, nsteps + 1)
    times = (x_bow - xs) / u
    h_sym = np.zeros((xs.size, nw, 2), dtype=complex)
    h_anti = np.zeros((xs.size, nw, 2, 3), dtype=complex)
    if not antisymmetric:
        return RadiationMarch(x=xs, omega=w, h_sym=h_sym, h_anti=h_anti)
    iw = 1j * w
    shape = (fs_mid.size, nw, 3)
    drafts = np.maximum(draft_of(xs), 1e-9 * t_max_draft)
    # the vortex sheet: nodes (increasing z, deepest first) and frozen Φ̃ per panel (Nw, W, 3)
    sheet = {"z": np.zeros(0), "phi": np.zeros((0, nw, 3), dtype=complex)}

    def bvp(k, phi_t):
        wz, wph = (sheet["z"], sheet["phi"]) if sheet["z"].size >= 2 else (None, None)
        cs = ThinSection.build(drafts[k], n, offs, wake_nodes_z=wz)
        zc = cs.collocation_z
        data = np.stack([np.ones_like(zc), -zc, np.full_like(zc, xs[k])], axis=-1)
        data = data[:, None, :] * np.exp(iw * times[k])[None, :, None]
        body, dz = cs.solve(data.reshape(n, -1), phi_t.reshape(fs_mid.size, -1),
                            None if wz is None else wph.reshape(wph.shape[0], -1))
        return (cs, body.reshape(n, nw, 3)), dz.reshape(shape)

    edge = np.zeros_like(h_anti)
    slope = draft_of(xs, 1)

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
        """Keep the sheet ending at station k + 1's keel: where the keel rises, shed the plate's
        Φ̃ of station k at the uncovered depths (frozen from then on); where it drops, the plate
        covers the sheet again and its top is cut off."""
        cs, body_t = st
        lo, hi = -drafts[k], -drafts[k + 1]
        z, ph = sheet["z"], sheet["phi"]
        if hi > lo:  # the keel rises: shed [lo, hi]
            zn = np.linspace(lo, hi, max(2, int(math.ceil((hi - lo) / cs.body_length[0])) + 1))
            zm = 0.5 * (zn[:-1] + zn[1:])
            zp = np.concatenate([[lo], cs.body_z])
            vals = np.concatenate([body_t[:1], body_t], axis=0).reshape(n + 1, -1)
            new = np.stack([np.interp(zm, zp, v.real) + 1j * np.interp(zm, zp, v.imag) for v in vals.T], axis=-1)
            sheet["z"] = np.concatenate([z[:-1], zn]) if z.size else zn
            sheet["phi"] = np.concatenate([ph, new.reshape(zm.size, nw, 3)], axis=0)
        elif hi < lo and z.size:  # the keel drops: the plate covers the sheet above hi
            m = int(np.searchsorted(z, hi))  # nodes z[:m] lie below the new keel
            sheet["z"] = np.append(z[:m], hi) if m >= 1 else np.zeros(0)
            sheet["phi"] = ph[: max(m, 1) - 1] if m >= 1 else ph[:0]
        return phi_, zeta_

    _verlet(times, g, np.zeros(shape, dtype=complex), np.zeros(shape, dtype=complex), bvp, record, carry)
    return RadiationMarch(x=xs, omega=w, h_sym=h_sym, h_anti=h_anti, edge_anti=edge)


def radiation_coefficients(res: RadiationMarch, *, forward_speed: float, dofs=DOFS):
    """Added mass, damping and sectional distributions from a :class:`RadiationMarch`.

    Returns (A, B, section_A, section_B, x) with A, B of shape (W, n, n) and the sectional ones
    (X, W, n, n), x increasing (stern to bow) as the hydro dataset wants.
    """
    u = float(forward_speed)
    w = res.omega
    iw = 1j * w
    x = res.x[::-1]
    hs = res.h_sym[::-1]  # (X, W, 2): basis n3, x n3
    ha = res.h_anti[::-1]  # (X, W, 2 [sway, roll rows], 3 [n2, n4, x n2])
    # physical potentials' sectional integrals H_k'j(x) (X, W): rows sway, heave, roll
    heave = iw * hs[..., 0]
    pitch = -iw * hs[..., 1] + u * hs[..., 0]
    iw2 = iw[:, None]
    sway = iw2 * ha[..., 0]  # (X, W, 2): rows sway, roll
    roll = iw2 * ha[..., 1]
    yaw = iw2 * ha[..., 2] - u * ha[..., 0]
    col = {"Heave": {"Heave": heave}, "Pitch": {"Heave": pitch},
           "Sway": {"Sway": sway[..., 0], "Roll": sway[..., 1]},
           "Roll": {"Sway": roll[..., 0], "Roll": roll[..., 1]},
           "Yaw": {"Sway": yaw[..., 0], "Roll": yaw[..., 1]}}
    row2d = {"Sway": "Sway", "Heave": "Heave", "Roll": "Roll", "Pitch": "Heave", "Yaw": "Sway"}

    ecol = {}
    if res.edge_anti is not None:
        ea = res.edge_anti[::-1]
        e_sway, e_roll, e_yaw = iw2 * ea[..., 0], iw2 * ea[..., 1], iw2 * ea[..., 2] - u * ea[..., 0]
        ecol = {"Sway": {"Sway": e_sway[..., 0], "Roll": e_sway[..., 1]},
                "Roll": {"Sway": e_roll[..., 0], "Roll": e_roll[..., 1]},
                "Yaw": {"Sway": e_yaw[..., 0], "Roll": e_yaw[..., 1]}}

    def sectional(k, j):
        h = col[j].get(row2d[k])  # None: symmetric and antisymmetric problems do not couple
        if h is None:
            return None
        e = ecol.get(j, {}).get(row2d[k])
        # the sheet's Leibniz term: the local force is w (iωH − U (dH/dx − E)), so + U w E
        return h.T, (None if e is None else u * _row_weights(k, x)[0] * e.T)

    am, bm, sam, sbm = assemble(sectional, dofs, x, w, u, leading_edge=True)
    return am, bm, sam, sbm, x


def froude_validity(hull: Hull, forward_speed: float, g: float) -> tuple[float, bool]:
    """The Froude number U/√(g L) (L the waterline length) and whether it is in the 2.5D theory's
    range, Fn ≥ :data:`FN_MIN`; warns with :class:`~seakeep.errors.ValidityWarning` when not."""
    length = float(hull.length)
    fn = float(forward_speed) / math.sqrt(g * length) if length > 0 else math.inf
    ok = fn >= FN_MIN
    if not ok:
        warnings.warn(
            f"Froude number {fn:.3g} (U = {forward_speed:.4g} m/s, L = {length:.4g} m) is below {FN_MIN}: the 2.5D "
            "theory neglects the transverse waves and disagrees with Michell's integral there (Faltinsen & Zhao "
            "1991, §3); use a strip theory ('stf') at this speed. The dataset records it in attrs "
            "'froude_number' and 'froude_number_valid'.", ValidityWarning, stacklevel=3)
    return fn, ok


def validity(omega, forward_speed, g):
    """Mask τ = ωU/g > 1/4 and warn about the frequencies outside it."""
    tau = np.asarray(omega) * forward_speed / g
    mask = tau > TAU_MIN
    if not mask.all():
        warnings.warn(
            f"{int((~mask).sum())} of {mask.size} frequencies have tau = omega U / g <= {TAU_MIN} (lowest tau "
            f"{tau.min():.3g}): the 2.5D theory has no upstream influence and does not apply there; they are "
            "flagged invalid in the dataset's 'valid' mask.",
            ValidityWarning, stacklevel=3,
        )
    return mask



@dataclass(frozen=True)
class SteadyFlow:
    """The steady flow past the hull (linear 2.5D theory), vessel frame, SI.

    Attributes
    ----------
    theory
        "linear".
    forward_speed
        U [m/s].
    wave_resistance
        R_w [N], positive when the force on the hull points aft: ∫∫ p n_x ds.
    wave_profile
        (x, elevation) arrays [m]: the steady wave elevation at the hull's waterline, stern to bow.
    vertical_force_per_length
        (x, f3) arrays: the steady vertical force per metre [N/m] from the dynamic pressure
        (the hydrostatic −ρgz of calm water excluded, as in the paper's Fig. 5).
    vertical_force
        F3 [N], upwards, and ``pitch_moment`` M5 [N m] about the origin (positive bow down).
    surface_y, surface_elevation
        (Nf,) offsets from the waterline point and (X, Nf) elevations ζs of the free surface
        at each marching station [m].
    x
        (X,) marching stations [m], increasing (stern to bow).
    transom_resistance
        ρ g A_T z̄_T [N]: the hydrostatic force the immersed transom (area A_T, centroid z̄_T below
        the waterline) would carry and, running dry, does not — the part of the steady
        resistance the 2.5D pressure on the hull cannot give (the seed: "at the last section
        there will be atmospheric pressure ... This will not be predicted by our analysis").
        It assumes the transom dry, which it is above a transom-draft Froude number U/√(g T_T) of a
        few (docs/validation.md §4 cites the sources); 0 for a closed stern.
    quadratic_resistance
        −∫∫ ½ρ|∇φs|² n_x ds [N]: the resistance of the quadratic Bernoulli term that the linear
        theory's pressure leaves out (of the same order as the linear pressure's on a hull of
        finite beam; zero in the thin-hull limit).
    waterline_energy
        −∫ ρ g ζ_wl² ḃ dt [N] (both sides, ḃ = −U ∂b/∂x the waterline point's outward speed): the
        potential energy of the linear surface z = 0 that the moving waterline point uncovers or
        covers — a term of the linear theory's own energy balance that the exact problem, whose
        contact line moves with the fluid, does not have.
    wake_energy
        The change of the energy per metre [J/m = N] in the cross-plane (both sides) between the
        first and the last marched section, ½ρ∮φ ∂φ/∂n + ½ρg∫ζ². The linear 2D+t problem conserves
        energy exactly: ``wave_resistance + quadratic_resistance + waterline_energy ==
        wake_energy`` (the work of the Bernoulli pressure on the moving contour, plus the
        surface energy crossing the waterline point, is the energy given to the plane) — a
        check of the steady pressure and the march at any beam
        (`tests/hydro/test_steady_pressure.py::test_the_march_conserves_energy`). On a hull of
        finite beam at high Fn the three terms are of the same size (docs/validation.md §4).
    """

    theory: str
    forward_speed: float
    wave_resistance: float
    wave_profile: tuple
    vertical_force_per_length: tuple
    vertical_force: float
    pitch_moment: float
    surface_y: np.ndarray
    surface_elevation: np.ndarray
    x: np.ndarray
    transom_resistance: float = 0.0
    quadratic_resistance: float = 0.0
    waterline_energy: float = 0.0
    wake_energy: float = 0.0

    @property
    def pressure_resistance(self) -> float:
        """``wave_resistance + transom_resistance`` [N]: the steady pressure resistance with a dry transom."""
        return self.wave_resistance + self.transom_resistance


def solve_steady(hull: Hull, *, forward_speed: float, theory: str = "linear", heave: float = 0.0, pitch: float = 0.0,
                 rho: float = 1025.0, g: float = 9.81, settings: MarchSettings = MarchSettings()) -> SteadyFlow:
    """The steady flow of the 2.5D theory: wave resistance, wave profile, vertical force.

    .. warning:: Validated against the self-similar wedge entry (V-prisms at trim, within 2 % where
       the immersion is at least half the transom's), ∂φ/∂t at fixed points, the march's exact
       energy balance (≤ 1 %) and the thin-hull limit (a strut of B/L = 0.01 within 1 % of
       :func:`seakeep.hydro.michell.slender_body_resistance` at Fn 0.7–2). The constant-panel
       error at the waterline point grows towards the bow (4–7 % at a quarter of the transom's
       immersion), and finite-beam hulls at Fn ≥ 1.5 move by 2–3 % with the panels
       (docs/validation.md §4). Warns (ValidityWarning) below Fn 0.5.

    The linear theory (the seed's §3): (2.3), (2.4) linearised at z = 0,

        ∂φs/∂ξ = −(g/U) ζs,    ∂ζs/∂ξ = (1/U) ∂φs/∂z,

    (the kinematic condition's sign as the physics gives it — ζ_t = φ_z in the 2D+t picture; the
    seed's printed (2.4) carries a minus that its own (2.12) does not), marched from the bow with
    φs = ζs = 0 (2.6) and the body condition (2.5), ∂φs/∂N = U n1/|n_2D| in the vessel frame: the
    normal velocity −U ∂P/∂x · N of the section contour as the hull passes through the plane.

    The pressure is p = ρ U ∂φs/∂x = −ρ ∂φs/∂t at fixed points of the cross-plane. It is found from
    a boundary-value problem, not by differencing φs in time (which amplified the step-to-step
    jitter of the surface values): ∂φs/∂t's own hull condition on a moving, deforming contour has
    besides the rate of the panels' flux the terms of the boundary moving through the field and of
    the turning normal, and is singular at the waterline point; :mod:`seakeep.hydro.moving_body`
    derives it and solves instead for the harmonic χ = ∂φs/∂t + W·∇φs, W a conformal velocity
    field that moves the keel and the waterline point as the contour does. (Before issue 16 the
    flux rate alone was used: exact for a thin strut, but on a V-prism at trim it gave a pressure
    that vanished with g.) The contours are resampled by arc length without corner splitting, so
    that their nodes move smoothly from station to station when the waterline crosses a knuckle
    (with corners kept, the panel shares jumped there and the sectional force spiked by ±2000 N/m).

    Parameters
    ----------
    hull
        The hull.
    forward_speed
        U [m/s] > 0.
    theory
        "linear" (the nonlinear steady theory is a later issue).
    heave, pitch
        Attitude [m, up] and [rad, positive bow down]: the paper's 1.62° trim (stern down) is
        ``pitch=-radians(1.62)``.
    rho, g
        Density [kg/m³] and gravity [m/s²].
    settings
        :class:`MarchSettings` (``n_body``, free-surface panels, step).
    """
    from scipy.integrate import simpson
    from scipy.interpolate import PchipInterpolator

    from seakeep.errors import check_option

    check_option("theory", theory, ("linear",))
    u = float(forward_speed)
    if not (math.isfinite(u) and u > 0):
        raise InputError(f"forward_speed must be > 0 m/s; got {forward_speed!r}.")
    froude_validity(hull, u, g)
    wet = hull.wetted(heave=heave, pitch=pitch)
    spacing = float(np.mean(np.diff(wet.x)))
    py, pz, x_bow, x_end, beam, slope, y_ref, z_ref = _march_geometry(hull, settings.n_body, wet=wet, corner_deg=180.0)
    length = x_bow - x_end
    t_max = length / u
    lam = 2 * math.pi * u * u / g  # transverse wavelength: the diverging waves are shorter
    offs, fs_mid, nsteps = _surface_and_steps(
        settings, beam=beam, y_ref=y_ref, z_ref=z_ref, g=g, u=u, length=length, slope=slope,
        width=max(8 * beam, 2 * lam, 4 * math.sqrt(g * beam) * t_max), hmax=lam / 24, dx_limits=(length / 80,),
        corner=STEADY_CORNER_GRADING)
    xs = np.linspace(x_bow, x_end, nsteps + 1)
    times = (x_bow - xs) / u
    phi = np.zeros((fs_mid.size, 1))
    zeta = np.zeros_like(phi)
    flux_all = np.zeros((xs.size, settings.n_body))
    nz_all = np.zeros_like(flux_all)
    len_all = np.zeros_like(flux_all)
    zeta_all = np.zeros((xs.size, fs_mid.size))

    def contour_flux(xv):
        """Normal velocity −U ∂P/∂x · N of the contour at x, at its panel midpoints."""
        y, z = py(xv), pz(xv)
        dy, dz = py(xv, 1), pz(xv, 1)
        ly, lz = np.diff(y), np.diff(z)
        ln = np.hypot(ly, lz)
        ny_, nz_ = lz / ln, -ly / ln
        vy_, vz_ = -u * 0.5 * (dy[:-1] + dy[1:]), -u * 0.5 * (dz[:-1] + dz[1:])
        return vy_ * ny_ + vz_ * nz_

    def state(k, phi_):
        y, z = py(xs[k]), pz(xs[k])
        dy, dz = py(xs[k], 1), pz(xs[k], 1)
        cs = CrossSection.build(y, z, y[-1] + offs, symmetric=True)
        # velocity of the contour at the panel midpoints, V = -U dP/dx; its normal part is the flux
        vy, vz = -u * 0.5 * (dy[:-1] + dy[1:]), -u * 0.5 * (dz[:-1] + dz[1:])
        flux = vy * cs.normal_y + vz * cs.normal_z
        body, dphidz = cs.solve(flux[:, None], phi_)
        motion = ContourMotion(y=y, z=z, vy=-u * dy, vz=-u * dz, dvn_dt=flux_rate(k))
        return cs, y[-1], flux, body[:, 0], dphidz, motion

    def flux_rate(k):
        """The rate of the contour's flux at fixed nodes, for the boundary-value problem of
        :func:`seakeep.hydro.moving_body.potential_rate` (the full condition on a moving,
        deforming contour), by a central difference in x over ± one station spacing: it holds
        ∂²P/∂x², which the C¹ interpolation of the stations makes jump at every station (with a difference step of 10⁻⁴ L the sectional
        force jittered from station to station and F3 moved by 12 % between 81 and 161
        stations; over a spacing, within 2 %)."""
        xa, xb = min(xs[k] + spacing, x_bow), max(xs[k] - spacing, x_end)
        return -u * (contour_flux(xa) - contour_flux(xb)) / (xa - xb)

    def shifter(db):
        return _shift(fs_mid, db, 2, span=2 * abs(db))

    p_all = np.zeros_like(flux_all)
    q_all = np.zeros_like(flux_all)  # ½ρ|∇φ|² on the hull: the quadratic pressure the linear theory leaves out
    wake = [0.0]

    def bvp(k, phi_):
        cs, bw, flux, body, dz, motion = state(k, phi_)
        return (cs, bw, flux, body, phi_, dz, motion), dz

    def record(k, st, zeta_):
        """p = −ρ ∂φ/∂t on the hull at fixed points of the plane, and ½ρ|∇φ|² there."""
        cs, _, flux, body, phi_, dz, motion = st
        flux_all[k] = flux
        rate = potential_rate(cs, motion, body, phi_[:, 0], -g * zeta_[:, 0])
        p_all[k] = -rho * rate.hull
        q_all[k] = 0.5 * rho * (rate.tangential_velocity**2 + flux**2)
        if k in (0, xs.size - 1):  # the energy per metre in the plane (both sides), at the first and last section
            kinetic = 0.5 * rho * (np.sum(phi_[:, 0] * dz[:, 0] * cs.fs_length) - np.sum(body * flux * cs.body_length))
            energy = 2 * (kinetic + 0.5 * rho * g * np.sum(zeta_[:, 0] ** 2 * cs.fs_length))
            wake[0] += energy if k else -energy
        nz_all[k], len_all[k] = cs.normal_z, cs.body_length
        zeta_all[k] = zeta_[:, 0]

    def carry(k, st, phi_, zeta_):
        move = shifter(float(py(xs[k + 1])[-1]) - st[1])
        return move(phi_), move(zeta_)

    _verlet(times, g, phi, zeta, bvp, record, carry)
    p = p_all
    f3 = -2 * np.sum(p * nz_all * len_all, axis=1)
    rx = 2 * np.sum(p * flux_all / u * len_all, axis=1)
    rq = -2 * np.sum(q_all * flux_all / u * len_all, axis=1)
    # the potential energy the linear surface z = 0 gives up or takes on where the waterline point
    # moves over it: −ρ g ζ_wl² ḃ per unit time, both sides (ḃ = −U ∂b/∂x)
    zeta_wl_all = 1.5 * zeta_all[:, 0] - 0.5 * zeta_all[:, 1]  # extrapolated to the waterline point
    rwl = -rho * g * zeta_wl_all**2 * (-u * py(xs, 1)[:, -1]) / u
    order = np.argsort(xs)
    xo = xs[order]
    r_w = float(simpson(rx[order], x=xo))
    f3o = f3[order]
    zeta_wl = zeta_wl_all[order]
    return SteadyFlow(
        theory=theory, forward_speed=u, wave_resistance=r_w, wave_profile=(xo, zeta_wl),
        vertical_force_per_length=(xo, f3o), vertical_force=float(simpson(f3o, x=xo)),
        pitch_moment=float(simpson(-xo * f3o, x=xo)), surface_y=fs_mid, surface_elevation=zeta_all[order], x=xo,
        transom_resistance=_transom_resistance(wet, rho=rho, g=g),
        quadratic_resistance=float(simpson(rq[order], x=xo)), waterline_energy=float(simpson(rwl[order], x=xo)),
        wake_energy=float(wake[0]),
    )


def _transom_resistance(wet, *, rho, g):
    """ρ g A z̄ of the aftmost wetted section when it has breadth (an immersed transom), else 0."""
    aft = wet.sections[0]
    if aft.y.size < 2 or aft.half_breadth <= 0.0 or aft.area <= 0.0:
        return 0.0
    return float(rho * g * aft.area * (aft.waterline_z - aft.centroid_z))
