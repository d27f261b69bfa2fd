"""Forced harmonic heave and pitch in the nonlinear 2D+t march: an independent reference for the
steady–unsteady interaction of the 2.5D theory (issue 18).

The linearised unsteady problem of Faltinsen & Zhao (1991, eqs. 2.13–2.14, 2.20, 2.23) carries the
steady flow in its body condition (m_j) and pressure (ψ), ill-posed at a flared waterline
(docs/validation.md §4, "Towards the full theory"). Here the hull instead *moves* in the nonlinear
march of :mod:`~seakeep.hydro.twofive.nonlinear` — body condition on the moving hull, exact surface
conditions, no m_j — as Sun & Faltinsen computed added mass and damping of planing hulls in 2D+t.

The motion. The ship at speed U heaves η3(τ) = a cos(ωτ + φ0) or pitches η5(τ) = a cos(ωτ + φ0)
(ω the encounter frequency, τ earth time; vessel frame x forward, z up, pitch positive bow down):
station x is displaced by δz = η3 − x η5. A cross-plane fixed in the earth, which the bow passes
at τ0, sees at its time t station x(t) = x_bow − U t at τ = τ0 + t: the mean-attitude section
shifted by δz and moving with dδz/dt = η̇3 − x η̇5 + U η5, the last term the pitched hull's slope
swept through the plane (the linear theory's U Φ[n3] in pitch). The section's change of shape under
pitch, −z η5 ∂P/∂x, is O(T B / L²) relative to δz and left out; so is surge.

The harmonic. With N planes at τ0_k = 2πk/(Nω), f_k(x) the force per metre at station x of plane k
at τ_k(x) = τ0_k + (x_bow − x)/U, f̂(x) = (2/N) Σ_k f_k(x) e^{−iω τ_k(x)} is the first harmonic,
f = Re[f̂ e^{+iωτ}]: exact for N ≥ 4 when the force holds harmonics 0, 1, 2 (the n-th aliases onto
the first when n ± 1 is a multiple of N). F̂3 = ∫ f̂ dx, F̂5 = −∫ x f̂ dx (as
:func:`~seakeep.hydro.twofive.nonlinear.nonlinear_flow` books the moment), Z_kj = −F̂_k/η̂_j with
η̂_j = a e^{iφ0}, and Z = −ω² A + iω B + C_dyn, A = −Re Z/ω², B = Im Z/ω (as returned). The march's
pressure excludes the calm-water −ρ g z (:mod:`~seakeep.hydro.twofive.entry_pressure`): C_dyn is
the steady flow's restoring only (the dynamic lift's change with attitude, Keuning's "restoring"
at speed), ρ g A_wp is not in Z, and A holds −C_dyn/ω² (the seed's Fig. 6 convention).

Beyond the steady march: its RK4 step, limited by the panels' strain only, outran the shortest
gravity wave without a steady flow (:data:`GRAVITY_STEP`); its pressure's time fit over ± 8 % of t
smears an oscillation late in the march (a quadratic through a sinusoid over ± ωh underestimates
its slope by (ωh)²/10), so the fit is kept within ± 0.2 rad of the motion; the surface resolves
the radiated wave (a plane costs 10–50 steady marches). Too small an amplitude drowns: the jet
cuts and regridding fall at other instants in each plane, a noise ∝ 1/a in f̂.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError
from seakeep.hydro.geometry import Hull
from seakeep.hydro.twofive.entry import EntrySettings, WaterEntry
from seakeep.hydro.twofive.entry_pressure import hull_pressure
from seakeep.hydro.twofive.nonlinear import N_STATIONS, HullContours, hull_contours
from seakeep.hydro.twofive.spray import Contour

integrate = lazy.module("scipy.integrate")

__all__ = [
    "MODES",
    "ForcedCoefficients",
    "ForcedMarch",
    "ForcedMotion",
    "first_harmonic",
    "forced_body",
    "forced_coefficients",
    "march_forced",
]

#: The forced modes, in the order of the rows and columns of :attr:`ForcedCoefficients.impedance`.
MODES = ("Heave", "Pitch")
#: The free-surface panels resolve the radiated wave λ = 2π g/ω² with at least this many.
PANELS_PER_WAVE = 12
#: Largest step Δt √(g π/h) of the march, h the first surface panel (the RK4 of WaterEntry is stable
#: below 2.8; its own step limit does not see gravity: on a semicircle heaving from rest, no steady
#: flow, the first step was 0.1 s, 15 times the limit, and the surface collapsed at t = 0.83 s).
GRAVITY_STEP = 1.0


@dataclass(frozen=True)
class ForcedMotion:
    """A harmonic motion η(τ) = amplitude · cos(ω τ + phase) of one mode.

    Attributes
    ----------
    mode
        "Heave" (η3 [m], up) or "Pitch" (η5 [rad], bow down).
    amplitude
        a [m or rad], finite and nonzero.
    omega
        Encounter frequency ω [rad/s] > 0.
    phase
        φ0 [rad]; the phasor is η̂ = a e^{iφ0}.
    """

    mode: str
    amplitude: float
    omega: float
    phase: float = 0.0

    def __post_init__(self):
        if self.mode not in MODES:
            raise InputError(f"the forced mode must be one of {MODES}; got {self.mode!r}.")
        a, w = float(self.amplitude), float(self.omega)
        if not (math.isfinite(a) and a != 0.0):
            raise InputError(
                f"the forced {self.mode.lower()} amplitude must be a finite nonzero number (m for heave, "
                f"rad for pitch); got {self.amplitude!r}. A zero amplitude has no impedance −F̂/η̂: "
                "give a small one (e.g. 0.01 T in heave, 0.1° in pitch)."
            )
        if not (math.isfinite(w) and w > 0.0):
            raise InputError(
                f"the forced motion's omega must be a finite number > 0 rad/s; got {self.omega!r}."
            )

    @property
    def phasor(self) -> complex:
        """η̂ = a e^{iφ0} [m or rad]."""
        return complex(self.amplitude * np.exp(1j * self.phase))

    def displacement(self, x, tau, forward_speed: float):
        """(δz, dδz/dt) [m, m/s] of station x [m] at earth time τ [s], the rate seen in a plane
        fixed in the earth, whose station moves aft at dx/dt = −U: η̇3 − x η̇5 + U η5."""
        ph = self.omega * np.asarray(tau, float) + self.phase
        eta, rate = self.amplitude * np.cos(ph), -self.amplitude * self.omega * np.sin(ph)
        if self.mode == "Heave":
            return eta, rate
        x = np.asarray(x, float)
        return -x * eta, -x * rate + forward_speed * eta


def forced_body(hc: HullContours, *, forward_speed: float, motion: ForcedMotion, tau0: float):
    """The body of the plane the bow passes at earth time ``tau0`` [s]: t [s] → the
    :class:`~seakeep.hydro.twofive.spray.Contour` of station x_bow − U t at its mean attitude,
    shifted by δz and moving with dδz/dt (:meth:`ForcedMotion.displacement`) on top of −U ∂P/∂x."""
    u = float(forward_speed)

    def body(t):
        x = hc.x_bow - u * t
        c = hc.contour(x, u)
        dz, w = motion.displacement(x, tau0 + t, u)
        return Contour(y=c.y, z=c.z + dz, vy=c.vy, vz=c.vz + w, chine=c.chine)

    return body


def first_harmonic(f, tau, omega: float) -> np.ndarray:
    """(2/N) Σ_k f_k e^{−iω τ_k}: the first harmonic f̂ of samples f (N, ...) taken at earth times
    tau (N, ...) [s] spaced by 2π/(Nω) along the first axis, in the convention f = Re[f̂ e^{iωτ}]."""
    f, tau = np.asarray(f, float), np.asarray(tau, float)
    return 2.0 / f.shape[0] * np.sum(f * np.exp(-1j * omega * tau), axis=0)


@dataclass(frozen=True)
class ForcedMarch:
    """The first harmonic of the sectional vertical force of one forced motion.

    Attributes
    ----------
    motion
        The :class:`ForcedMotion`.
    x
        (X,) stations [m], increasing (stern to bow).
    force
        (X,) complex f̂(x) [N/m], upwards, f = Re[f̂ e^{iωτ}] (hydrostatics excluded).
    mean_force
        (X,) the plane-mean of the sectional force [N/m] (the steady force to O(a²)).
    heave_force, pitch_moment
        F̂3 = ∫ f̂ dx [N] and F̂5 = −∫ x f̂ dx [N m] (vessel frame: bow-down moment positive).
    planes
        N, the number of cross-planes marched.
    halves
        For an even N ≥ 8, ((F̂3, F̂5) of the even planes, (F̂3, F̂5) of the odd ones), each an
        N/2-plane estimate: their difference measures the plane-to-plane noise of the march (the
        jet cuts and regridding happen at different instants in each plane); else None.
    """

    motion: ForcedMotion
    x: np.ndarray
    force: np.ndarray
    mean_force: np.ndarray
    heave_force: complex
    pitch_moment: complex
    planes: int
    halves: tuple | None = None


def _surface(hc: HullContours, u: float, g: float, omega: float, width, panel_max):
    """Width and largest panel of the free surface: march_nonlinear's rules (the steady flow),
    the panels also at most λ/:data:`PANELS_PER_WAVE` of the radiated wave λ = 2π g/ω²."""
    beam, length = 2 * hc.half_breadth, hc.x_bow - hc.x_end
    lam = 2 * math.pi * u * u / g
    if width is None:
        width = max(8 * beam, min(2 * lam, 40 * beam), min(4 * math.sqrt(g * beam) * length / u, 40 * beam))
    if panel_max is None:
        panel_max = min(lam / 24, 4 * beam, 2 * math.pi * g / omega**2 / PANELS_PER_WAVE)
    return float(width), float(panel_max)


def _march_times(hc: HullContours, times, u: float, g: float, settings: EntrySettings):
    """The times the planes are marched through — the stations' ``times`` with steps between
    them of at most :data:`GRAVITY_STEP` / √(g π/h), h the first surface panel of the section
    there — and the index of each station's time among them."""
    out = [float(times[0])]
    for t0, t1 in zip(times[:-1], times[1:]):
        c = hc.contour(hc.x_bow - u * t0, u)
        h = settings.first_panel * c.calm_arc() / settings.n_body
        n = max(1, math.ceil((t1 - t0) / (GRAVITY_STEP * math.sqrt(h / (g * math.pi)))))
        out.extend(np.linspace(t0, t1, n + 1)[1:].tolist())
    fine = np.array(out)
    return fine, np.searchsorted(fine, np.asarray(times) - 1e-12 * max(1.0, float(times[-1])))


def _station_forces(hist, times, omega: float, *, rho: float, g: float, window: float, phase: float):
    """f3 [N/m] at the samples nearest ``times``
    (:func:`~seakeep.hydro.twofive.entry_pressure.hull_pressure`), the time fit of Dφ/Dt over
    ± min(window · t, phase/ω): a quadratic through a sinusoid of the motion over ± ωh
    underestimates its slope by (ωh)²/10."""
    ts = np.array([h.t for h in hist])
    out = []
    for tk in times:
        k = int(np.argmin(np.abs(ts - tk)))
        win = window if tk <= 0 else min(window, phase / (omega * tk))
        out.append(hull_pressure(hist, k, window=win, rho=rho, g=g).vertical_force)
    return np.array(out)


def march_forced(
    hull: Hull,
    motion: ForcedMotion,
    *,
    forward_speed: float,
    heave: float = 0.0,
    pitch: float = 0.0,
    rho: float = 1025.0,
    g: float = 9.81,
    n_planes: int = 4,
    n_stations: int = N_STATIONS,
    settings: EntrySettings = EntrySettings(),
    window: float = 0.08,
    phase: float = 0.2,
    start_fraction: float = 0.2,
    width: float | None = None,
    panel_max: float | None = None,
) -> ForcedMarch:
    """March ``n_planes`` cross-planes of the nonlinear 2D+t flow with the hull in forced motion.

    Parameters
    ----------
    hull
        The hull; ``heave`` [m, up] and ``pitch`` [rad, bow down] its mean attitude.
    motion
        The :class:`ForcedMotion`.
    forward_speed
        U [m/s] > 0.
    rho, g
        Density [kg/m³] and gravity [m/s²] > 0.
    n_planes
        N ≥ 4 planes, the bow passing them at τ0 = 2πk/(Nω).
    n_stations
        Recorded stations from where the march starts (``start_fraction`` of the largest
        half-breadth, as :func:`~seakeep.hydro.twofive.nonlinear.march_nonlinear`) to the stern.
    settings
        :class:`~seakeep.hydro.twofive.entry.EntrySettings`.
    window, phase
        The pressure's time fit of Dφ/Dt spans ± min(window · t, phase/ω) (``window`` as in
        :meth:`~seakeep.hydro.twofive.entry.WaterEntry.march`; ``phase`` [rad] of the motion).
    width, panel_max
        Free surface [m]: by default march_nonlinear's width, and panels at most λ_U/24, 4 B and
        λ/:data:`PANELS_PER_WAVE` of the radiated wave λ = 2π g/ω².

    Returns
    -------
    ForcedMarch

    Raises
    ------
    InputError
        U or g not a finite number > 0, ``n_planes`` < 4 (and from :class:`ForcedMotion`: a zero
        amplitude, ω ≤ 0, another mode).
    """
    u = float(forward_speed)
    if not (math.isfinite(u) and u > 0):
        raise InputError(f"the forced march needs forward_speed > 0 m/s; got {forward_speed!r}.")
    if not (math.isfinite(g) and g > 0):
        raise InputError(f"the forced march needs g > 0 m/s² (the radiated waves); got {g!r}.")
    if int(n_planes) != n_planes or n_planes < 4:
        raise InputError(
            f"n_planes must be an integer ≥ 4 (with fewer the second harmonic aliases onto the first); "
            f"got {n_planes!r}."
        )
    n = int(n_planes)
    hc = hull_contours(hull, heave=heave, pitch=pitch, start_fraction=start_fraction)
    wid, pmax = _surface(hc, u, g, motion.omega, width, panel_max)
    xs = np.linspace(hc.x_start, hc.x_end, n_stations)
    times = (hc.x_bow - xs) / u
    fine, at = _march_times(hc, times, u, g, settings)
    tau0 = 2 * math.pi * np.arange(n) / (n * motion.omega)
    f = np.empty((n, xs.size))
    for k in range(n):
        body = forced_body(hc, forward_speed=u, motion=motion, tau0=float(tau0[k]))
        we = WaterEntry(body, width=wid, g=g, panel_max=pmax, settings=settings)
        we.march(fine, rho=rho)
        f[k] = _station_forces(we.samples, fine[at], motion.omega, rho=rho, g=g, window=window, phase=phase)
    tau = tau0[:, None] + times[None, :]
    order = np.argsort(xs)
    xo = xs[order]

    def totals(rows):
        fo = first_harmonic(f[rows], tau[rows], motion.omega)[order]
        return fo, complex(integrate.simpson(fo, x=xo)), complex(integrate.simpson(-xo * fo, x=xo))

    fo, f3, f5 = totals(slice(None))
    halves = None
    if n % 2 == 0 and n >= 8:
        halves = tuple(totals(slice(j, None, 2))[1:] for j in (0, 1))
    return ForcedMarch(
        motion=motion,
        x=xo,
        force=fo,
        mean_force=f.mean(axis=0)[order],
        heave_force=f3,
        pitch_moment=f5,
        planes=n,
        halves=halves,
    )


@dataclass(frozen=True)
class ForcedCoefficients:
    """Heave and pitch impedance, added mass and damping from forced motion in the nonlinear march.

    Rows are the influenced mode (heave force, pitch moment), columns the forced one, in
    :data:`MODES` order; SI units (kg, kg m, kg m² for A; per second for B), vessel frame.

    Attributes
    ----------
    omega
        ω [rad/s].
    amplitudes
        (heave [m], pitch [rad]) forced amplitudes.
    impedance
        (2, 2) complex Z = −F̂/η̂ = −ω² A + iω B + C_dyn (C_dyn the steady flow's restoring; the
        hydrostatic ρ g A_wp is not included).
    added_mass, damping
        (2, 2) A = −Re Z/ω² (holding −C_dyn/ω²) and B = Im Z/ω.
    x
        (X,) stations [m], increasing.
    section_force
        (2, X) complex f̂(x)/η̂_j [N/m per unit motion] of each forced mode.
    section_added_mass, section_damping
        (2, X) a3j(x) = Re(f̂/η̂_j)/ω², b3j(x) = −Im(f̂/η̂_j)/ω [per metre] of the vertical force.
    mean_force
        (2, X) the plane-mean sectional force [N/m] of each march (the steady force to O(a²)).
    """

    omega: float
    amplitudes: tuple
    impedance: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    x: np.ndarray
    section_force: np.ndarray
    section_added_mass: np.ndarray
    section_damping: np.ndarray
    mean_force: np.ndarray


def forced_coefficients(
    hull: Hull, *, forward_speed: float, omega: float, amplitudes=(None, None), **options
) -> ForcedCoefficients:
    """Forced heave and forced pitch (:func:`march_forced`, keyword ``options`` passed on) and
    their :class:`ForcedCoefficients`.

    ``amplitudes`` (heave [m], pitch [rad]); None gives 0.05 T (T the hull's draft) and 0.25°.
    Smaller ones drown in the march's plane-to-plane noise (∝ 1/a: at 0.01 T the default vessel's
    A33 moved by 20 %); the first harmonic's own amplitude error is O(a²).
    """
    a3, a5 = amplitudes
    a3 = 0.05 * hull.draft if a3 is None else a3
    a5 = math.radians(0.25) if a5 is None else a5
    runs = [
        march_forced(hull, ForcedMotion(mode, a, omega), forward_speed=forward_speed, **options)
        for mode, a in zip(MODES, (a3, a5))
    ]
    w = float(omega)
    eta = np.array([r.motion.phasor for r in runs])
    forces = np.array([[r.heave_force for r in runs], [r.pitch_moment for r in runs]])
    z = -forces / eta[None, :]
    sec = np.array([r.force for r in runs]) / eta[:, None]
    return ForcedCoefficients(
        omega=w,
        amplitudes=(float(a3), float(a5)),
        impedance=z,
        added_mass=-z.real / w**2,
        damping=z.imag / w,
        x=runs[0].x,
        section_force=sec,
        section_added_mass=sec.real / w**2,
        section_damping=-sec.imag / w,
        mean_force=np.array([r.mean_force for r in runs]),
    )
