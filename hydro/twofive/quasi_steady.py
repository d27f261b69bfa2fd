"""The quasi-steady part of the steady–unsteady interaction: the steady force's change with the
hull's attitude, beyond what the linear 2.5D radiation theory already carries at ω → 0.

Faltinsen & Zhao (1991) put the local steady flow φs into the radiation problem (m_j of 2.13–2.14,
the ψ and G terms of 2.20–2.23). The part of it that survives as ω → 0 is a stiffness: a hull held
at a new heave or trim meets a new steady flow (Keuning's heave "restoring" at speed, which the
seed discusses under 2.20). This module computes it from the steady solver itself,

    K_kj = −∂F_k/∂η_j        (k, j ∈ heave, pitch),

F = (F3, M5) the steady flow's dynamic vertical force and pitch moment
(:func:`~seakeep.hydro.twofive.steady.solve_steady`, linear or nonlinear theory; the calm-water
buoyancy, whose derivative is the hydrostatic C of (2.21), is not in F), and subtracts the
stiffness the linear radiation theory has of its own at ω → 0,

    S_kj = lim_{ω→0} (−ω² A_kj + iω B_kj)        (zero in the heave column; in the pitch column
                                                   the U n3 of m5, the trim's angle of attack),

so that ``"2.5d-linear"`` plus ΔC = K − S has the steady theory's ω → 0 limit and nothing is counted
twice. The identity behind it: on a prismatic hull (U·n1 = 0, φs = 0 at zero trim) the trimmed
hull's steady flow is the radiation problem's at ω → 0, station by station
(``tests/hydro/test_quasi_steady.py``).

The derivative is the least-squares slope of the steady force over a symmetric stencil of
attitudes, not a two-point difference: the steady marches' forces are not smooth in the attitude
at the level of a few tenths of a newton (on the default vessel at Fn 1.14 the linear F3 scatters
by ~0.2 N about its trend over ±4 mm of heave, the start of the march and its panels move with
the waterline; the nonlinear one by ~0.7 N, its jet cuts), and a slope over the stencil has that
noise's standard error, which is reported. What this is not: the interaction at finite ω (the
seed: "when we do the calculations for finite ω-value, the interaction with the local steady
flow is not the same as for ω = 0"). Against forced heave in the nonlinear march (the default
vessel, Fn 1.14, ω√(L/g) = 4.97) it brings the linear theory's A33 from −21 % to −9 % of the
forced value but moves A55 the wrong way, and leaves the damping alone, where the two differ
most (docs/validation.md §4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.errors import InputError
from seakeep.hydro.geometry import Hull
from seakeep.hydro.twofive.grid import MarchSettings
from seakeep.hydro.twofive.radiation import march_radiation, radiation_coefficients
from seakeep.hydro.twofive.steady import solve_steady

#: The attitudes of the stencil, in units of the step: symmetric, so the slope is central.
STENCIL = (-2.0, -1.0, 0.0, 1.0, 2.0)
#: The two small frequencies ω √(L/g) of the radiation theory's own ω → 0 stiffness (the real
#: part of −ω²A + iωB is even in ω: extrapolated in ω² from these two).
LOW_OMEGA = (0.05, 0.1)
#: A waterline within this fluid angle [deg] counts as wall-sided (the m_j integrable there).
WALL_SIDED_DEG = 90.5

__all__ = [
    "LOW_OMEGA",
    "STENCIL",
    "WALL_SIDED_DEG",
    "QuasiSteady",
    "dataset_variables",
    "quasi_steady",
    "speed_stiffness",
    "stencil_slope",
    "waterline_corners",
    "waterline_variables",
]


@dataclass(frozen=True)
class QuasiSteady:
    """The quasi-steady interaction of a hull at one speed, heave and pitch.

    Attributes
    ----------
    dofs
        ("Heave", "Pitch"): rows k (force F3 up, moment M5 bow down) and columns j (η3 [m] up,
        η5 [rad] bow down) of the matrices.
    derivative
        (2, 2) K = −∂F/∂η of the steady theory [N/m, N/rad; N m/m, N m/rad].
    derivative_error
        (2, 2) the standard error of each slope (the steady force's scatter about its trend).
    speed_stiffness
        (2, 2) S, the linear radiation theory's own stiffness at ω → 0.
    x
        (X,) the steady flow's stations at the mean attitude [m], increasing.
    section_derivative
        (X, 2) −∂f3/∂η_j per metre of hull (its pitch row is −x times it).
    section_speed_stiffness
        (X', 2) the radiation theory's −ω² a3j + iω b3j at ω → 0 per metre, on ``radiation_x``.
    radiation_x
        (X',) the radiation march's stations [m], increasing.
    steady_theory
        "linear" or "nonlinear".
    steps
        (heave step [m], pitch step [rad]) of the stencil :data:`STENCIL`.
    """

    dofs: tuple
    derivative: np.ndarray
    derivative_error: np.ndarray
    speed_stiffness: np.ndarray
    x: np.ndarray
    section_derivative: np.ndarray
    section_speed_stiffness: np.ndarray
    radiation_x: np.ndarray
    steady_theory: str
    steps: tuple

    @property
    def stiffness(self) -> np.ndarray:
        """(2, 2) ΔC = K − S: the stiffness to add to the linear 2.5D theory's restoring."""
        return self.derivative - self.speed_stiffness


def _slope(q, f):
    """The least-squares slope of f (N, ...) over q (N,) and its standard error."""
    q = np.asarray(q, float)
    a = np.stack([np.ones_like(q), q], axis=1)
    coef, *_ = np.linalg.lstsq(a, f.reshape(q.size, -1), rcond=None)
    res = f.reshape(q.size, -1) - a @ coef
    dof = max(q.size - 2, 1)
    err = np.sqrt(np.sum(res**2, axis=0) / dof / np.sum((q - q.mean()) ** 2))
    return coef[1].reshape(f.shape[1:]), err.reshape(f.shape[1:])


def speed_stiffness(hull: Hull, *, forward_speed: float, rho: float, g: float, n_panels: int = 24):
    """S = lim_{ω→0} (−ω² A + iω B) of the linear 2.5D radiation theory in heave and pitch, total
    (2, 2) and per metre (X, 2) of its heave row, with the march's stations (X,): the real part at
    ω √(L/g) = :data:`LOW_OMEGA`, extrapolated in ω² (the imaginary part vanishes like ω)."""
    w = np.array(LOW_OMEGA) * math.sqrt(g / float(hull.length))
    res = march_radiation(
        hull,
        w,
        forward_speed=forward_speed,
        rho=rho,
        g=g,
        settings=MarchSettings(n_body=n_panels),
        antisymmetric=False,
    )
    rc = radiation_coefficients(res, dofs=("Heave", "Pitch"))
    z = (-(w**2)[:, None, None] * rc.added_mass).real
    zs = (-(w**2)[None, :, None] * rc.section_added_mass[:, :, 0, :]).real
    r = w[0] ** 2 / (w[1] ** 2 - w[0] ** 2)
    return z[0] - r * (z[1] - z[0]), zs[:, 0] - r * (zs[:, 1] - zs[:, 0]), rc.x


def quasi_steady(
    hull: Hull,
    *,
    forward_speed: float,
    steady_theory: str = "linear",
    rho: float = 1025.0,
    g: float = 9.81,
    heave_step: float | None = None,
    pitch_step: float = math.radians(0.125),
    settings=None,
    n_panels: int = 24,
    progress=None,
) -> QuasiSteady:
    """The quasi-steady interaction ΔC = −∂F/∂η − S of ``hull`` at its calm waterline.

    Parameters
    ----------
    hull
        The hull at its calm waterline (heave and pitch zero).
    forward_speed
        U [m/s] > 0.
    steady_theory
        "linear" or "nonlinear" (:func:`~seakeep.hydro.twofive.steady.solve_steady`).
    rho, g
        Density [kg/m³], gravity [m/s²].
    heave_step, pitch_step
        The stencil's steps [m] and [rad] (default T/60 and 0.125°: ±2 steps span ±3.3 % of the
        draft and ±0.25°). Wider stencils average more of the steady force's scatter but meet its
        glitches and curvature: on the rectangular prism at Fn 1.14 the trim derivative per metre
        is within 0.9 % of the radiation theory's at ±0.25°, 17 % off at two stations at ±0.5°
        (a jump of the steady march there); on the default vessel K33 is −146 / −223 / −247 N/m
        and K55 −210 / −257 / −297 N m/rad at ±(T/15, 0.5°), ±(T/30, 0.25°), ±(T/60, 0.125°),
        K35 and K53 within 3 % — the derivative of the heave and pitch diagonal is known to
        about ±20 %, which ``derivative_error`` does not capture.
    settings
        The steady theory's settings (``MarchSettings`` / ``EntrySettings``; default its own).
    n_panels
        Body panels of the radiation march for S.
    progress
        A callable ``progress(done, total)`` after each steady flow, or None.

    Returns
    -------
    QuasiSteady

    Raises
    ------
    InputError
        A step that is not a finite number > 0.
    """
    draft = float(hull.particulars["draft"])
    h3 = draft / 60.0 if heave_step is None else float(heave_step)
    for name, v in (("heave_step", h3), ("pitch_step", pitch_step)):
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"{name} must be a finite number > 0; got {v!r} (default T/30 and 0.25 deg).")
    kw = {} if settings is None else {"settings": settings}
    steps, hs = np.array(STENCIL), (h3, float(pitch_step))
    keys = [[(q, 0.0) if j == 0 else (0.0, q) for q in steps * hs[j]] for j in range(2)]
    flows = {}
    for key in dict.fromkeys(keys[0] + keys[1]):  # the mean attitude once
        flows[key] = solve_steady(
            hull,
            forward_speed=forward_speed,
            theory=steady_theory,
            heave=key[0],
            pitch=key[1],
            rho=rho,
            g=g,
            **kw,
        )
        if progress is not None:
            progress(len(flows), 2 * steps.size - 1)
    x = flows[(0.0, 0.0)].vertical_force_per_length[0]
    k, e, ks = np.zeros((2, 2)), np.zeros((2, 2)), np.zeros((x.size, 2))
    for j in range(2):
        f = np.array([[flows[kk].vertical_force, flows[kk].pitch_moment] for kk in keys[j]])
        fx = np.array(
            [np.interp(x, *flows[kk].vertical_force_per_length, left=0.0, right=0.0) for kk in keys[j]]
        )
        slope, err = _slope(steps * hs[j], f)
        k[:, j], e[:, j] = -slope, err
        ks[:, j] = -_slope(steps * hs[j], fx)[0]
    s_tot, s_sec, xr = speed_stiffness(hull, forward_speed=forward_speed, rho=rho, g=g, n_panels=n_panels)
    return QuasiSteady(
        dofs=("Heave", "Pitch"),
        derivative=k,
        derivative_error=e,
        speed_stiffness=s_tot,
        x=np.asarray(x, float),
        section_derivative=ks,
        section_speed_stiffness=s_sec,
        radiation_x=np.asarray(xr, float),
        steady_theory=steady_theory,
        steps=(h3, float(pitch_step)),
    )


def stencil_slope(q, f):
    """The least-squares slope of the rows of f (N, ...) over q (N,), and its standard error
    (the residuals' scatter; exact for f linear in q, and on a symmetric stencil the slope is
    not biased by a quadratic term)."""
    return _slope(q, np.asarray(f, float))


def waterline_corners(hull: Hull):
    """The fluid angle α [rad] at each calm-waterline station's waterline point, between the
    free surface (outwards) and the hull (downwards) — π/2 wall-sided, π − β on a V of deadrise β
    below a flare, less than π/2 under tumblehome — and the exponent π/(2α) − 2 with which the
    steady flow's second derivatives (the m_j terms of the seed's 2.14) grow towards it: they are
    integrable along the hull only where it exceeds −1, α < π/2 (at α = π/2 the leading term is
    linear and has none). Returns (x (X,) [m], α (X,), exponent (X,)); NaN where a station has no
    breadth at the waterline."""
    xs, alpha = [], []
    for sec in hull.calm.sections:
        xs.append(float(sec.x))
        y, z = np.asarray(sec.y, float), np.asarray(sec.z, float)
        if y.size < 2 or y[-1] <= 0:
            alpha.append(math.nan)
            continue
        dy, dz = _end_tangent(y[::-1], z[::-1])
        alpha.append(math.atan2(-dz, dy))
    a = np.array(alpha)
    return np.array(xs), a, math.pi / (2 * a) - 2.0


def waterline_variables(hull: Hull):
    """The hydro dataset's waterline diagnostics of :func:`waterline_corners` on ``station`` and the
    stations (X,) [m]: ``waterline_fluid_angle``, ``waterline_exponent`` and the flag
    ``waterline_m_integrable`` — where the seed's m_j are integrable along the hull: tumblehome, or
    wall-sided within :data:`WALL_SIDED_DEG` (the quasi-steady interaction needs no m_j and is
    applied at every station; the interaction march is refused where the flag is false)."""
    xs, alpha, expo = waterline_corners(hull)
    ok = np.isfinite(alpha) & (alpha <= math.radians(WALL_SIDED_DEG))
    return {
        "waterline_fluid_angle": (("station",), alpha),
        "waterline_exponent": (("station",), expo),
        "waterline_m_integrable": (("station",), ok),
    }, xs


def _end_tangent(y, z):
    """The tangent (dy/ds, dz/ds) at the first point of a polyline: the derivative at s = 0 of
    the parabolas through its first three points in chord length (the first chord with two)."""
    if y.size < 3:
        return y[1] - y[0], z[1] - z[0]
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y[:3]), np.diff(z[:3])))])
    s1, s2 = s[1], s[2]
    w = np.array([-(s1 + s2) / (s1 * s2), s2 / (s1 * (s2 - s1)), -s1 / (s2 * (s2 - s1))])
    return float(w @ y[:3]), float(w @ z[:3])


def dataset_variables(qs: QuasiSteady, hull: Hull, dofs, *, section_x=None) -> dict:
    """The hydro dataset's variables of a :class:`QuasiSteady` on the solved ``dofs`` (zero outside
    heave and pitch): ``interaction_stiffness`` (ΔC) and its ``_error``, the waterline diagnostics
    of :func:`waterline_corners` on ``station``, and with ``section_x`` (the sections' stations)
    ``section_interaction_stiffness`` — the steady derivative per metre less the radiation
    theory's own, interpolated there (its pitch row −x times its heave row)."""
    dofs = list(dofs)
    n = len(dofs)
    dc, de = np.zeros((n, n)), np.zeros((n, n))
    at = [(dofs.index(d), i) for i, d in enumerate(qs.dofs) if d in dofs]
    for a, i in at:
        for b, j in at:
            dc[a, b], de[a, b] = qs.stiffness[i, j], qs.derivative_error[i, j]
    pair = ("influenced_dof", "radiating_dof")
    diag, xs = waterline_variables(hull)
    out = {"interaction_stiffness": (pair, dc), "interaction_stiffness_error": (pair, de), **diag}
    if section_x is not None:
        xv = np.asarray(section_x, float)
        sec = np.zeros((xv.size, n, n))
        for b, j in at:
            k = np.interp(xv, qs.x, qs.section_derivative[:, j], left=0.0, right=0.0)
            k = k - np.interp(xv, qs.radiation_x, qs.section_speed_stiffness[:, j], left=0.0, right=0.0)
            for a, i in at:
                sec[:, a, b] = k if i == 0 else -xv * k
        out["section_interaction_stiffness"] = (("x", *pair), sec)
    return out, xs
