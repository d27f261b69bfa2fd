"""Spectra of a run: the sea's spectrum as the moving vessel meets it, and the response spectra
of a run's channels (smoothed periodograms), all one-sided in encounter frequency ω_e [rad/s].

A spectrum S(ω) here is one-sided per rad/s: ∫₀^∞ S dω is the variance. The sea's spectrum seen
at the vessel, :func:`encounter_spectrum`, carries the variance of each wave component from its
frequency ω to |ω_e| = |ω − ω² U cos β / g| (deep water), so that it integrates to Hs²/16 too;
following seas fold three wave frequencies onto one encounter frequency and the map's Jacobian
is singular at ω_e = g / (4 U cos β) (the spectrum has an integrable peak there).
:func:`run_spectra` gathers what :func:`seakeep.sim.plot.plot_run` draws.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.conventions import G, encounter_frequency
from seakeep.errors import InputError
from seakeep.sim.waves import Sea, spreading

ndimage = lazy.module("scipy.ndimage")
xr = lazy.module("xarray")

__all__ = [
    "encounter_spectrum",
    "record_spectrum",
    "run_spectra",
    "RunSpectra",
    "TRANSIENT",
    "BANDWIDTH",
]

#: The start of a run left out of its spectra [s] (at most a fifth of the record): a run starts
#: at rest, and the default vessel's slowest free mode decays at 0.06 1/s (a 17 s time constant).
TRANSIENT = 60.0
#: The half-width [rad/s] of the raised-cosine average :func:`record_spectrum` takes over a
#: periodogram: ± nine bins of a 540 s record (about the smoothing of a Welch average of
#: half-overlapping 100 s segments), narrow beside a sea's peak (≈ 0.3 rad/s wide at Tp 10 s).
BANDWIDTH = 0.1


def _long_crested(sea: Sea, we: np.ndarray, direction: float, u: float, g: float) -> np.ndarray:
    """S_e(|ω_e|) of a long-crested sea towards ``direction``: Σ over the wave frequencies ω_i
    with |ω_i − a ω_i²| = ω_e (a = U cos β / g) of S(ω_i) / |1 − 2 a ω_i|."""
    a = u * math.cos(direction) / g
    if abs(a) * float(we.max(initial=0.0)) < 1e-9:  # no speed, or beam seas: no Doppler shift
        return sea.spectrum(we)
    with np.errstate(invalid="ignore"):
        if a < 0:  # head-ish seas: ω_e = ω + |a| ω², one root (written without cancellation)
            roots = [2 * we / (1 + np.sqrt(1 + 4 * -a * we))]
        else:  # following-ish seas: ω − a ω² = ±ω_e
            disc = np.sqrt(1 - 4 * a * we)  # NaN above the turning point ω_e = 1/(4a)
            roots = [2 * we / (1 + disc), (1 + disc) / (2 * a), (1 + np.sqrt(1 + 4 * a * we)) / (2 * a)]
    out = np.zeros_like(we)
    for w in roots:
        ok = np.isfinite(w) & (w > 0)
        jac = np.abs(1 - 2 * a * np.where(ok, w, 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            out += np.where(ok & (jac > 0), sea.spectrum(np.where(ok, w, 1.0)) / jac, 0.0)
    return out


def encounter_spectrum(
    sea: Sea, omega_e, *, forward_speed: float, g: float = G, n_directions: int = 361
) -> np.ndarray:
    """The sea's one-sided spectrum S_e(ω_e) [m² s/rad] at the encounter frequencies ``omega_e``
    [rad/s] ≥ 0 of a vessel at ``forward_speed`` U [m/s] (deep water).

    Parameters
    ----------
    sea
        A JONSWAP or Pierson–Moskowitz :class:`~seakeep.sim.Sea` (a regular sea has no spectrum:
        :class:`~seakeep.errors.InputError`), long-crested or with cos-2s spreading.
    omega_e
        Encounter frequencies [rad/s] (≥ 0; the spectrum is folded onto |ω_e|).
    forward_speed
        U [m/s] along +x; 0 gives the sea's own S(ω).
    g
        Gravity [m/s²].
    n_directions
        Directions of the quadrature over a spread sea's D(θ) (trapezoid over a full turn).

    Returns
    -------
    numpy.ndarray
        S_e, with ∫₀^∞ S_e dω_e = ∫₀^∞ S dω (= Hs²/16): the variance of each component moved
        from ω to |ω_e|.
    """
    if sea.kind == "regular":
        raise InputError(
            "a regular sea has no spectrum; its encounter frequency is "
            "seakeep.conventions.encounter_frequency(sea.omega, U, sea.direction)."
        )
    we = np.asarray(omega_e, float)
    if np.any(we < 0) or not np.all(np.isfinite(we)):
        raise InputError(
            f"omega_e must be finite and >= 0 rad/s; got values from {we.min():g} to {we.max():g}."
        )
    u = float(forward_speed)
    if sea.spreading is None:
        return _long_crested(sea, we, sea.direction, u, g)
    th = np.linspace(-math.pi, math.pi, int(n_directions))
    d = spreading(th, s=sea.spreading)
    parts = np.stack([_long_crested(sea, we, sea.direction + t, u, g) for t in th])
    return np.trapezoid(d[:, None] * parts, th, axis=0)


def record_spectrum(x, dt: float, *, bandwidth: float | None = None) -> tuple:
    """The one-sided spectrum of a sampled record: its periodogram (the record's mean removed)
    smoothed in frequency by a raised-cosine average ± ``bandwidth`` wide, so that Σ S Δω is
    the record's variance exactly (Parseval; the average is symmetric and mirrors at ω = 0 and
    at the Nyquist frequency, so it moves no variance out of the band).

    Parameters
    ----------
    x
        Samples (T,) or (T, k) (one spectrum per column), at the time step ``dt`` [s].
    dt
        Time step [s].
    bandwidth
        Half-width of the average [rad/s] (default :data:`BANDWIDTH`), in periodogram bins
        Δω = 2π/(T dt) (a record shorter than π/bandwidth is not averaged).

    Returns
    -------
    omega : numpy.ndarray
        (F,) [rad/s], 0, Δω, ... up to the Nyquist frequency π/dt.
    spectrum : numpy.ndarray
        (F,) or (F, k) [unit² s/rad], the density per rad/s: Σ S Δω = the variance of ``x``.
    """
    x = np.asarray(x, float)
    n = x.shape[0]
    if n < 8:
        raise InputError(f"a spectrum needs a record of at least 8 samples; got {n}.")
    dw = 2 * math.pi / (n * dt)
    xf = np.fft.rfft(x - x.mean(axis=0), axis=0)
    weight = np.full(xf.shape[0], 2.0)
    weight[0] = 1.0
    if n % 2 == 0:
        weight[-1] = 1.0  # the Nyquist bin has no mirror image
    s = (weight * (np.abs(xf) ** 2).T).T / (n**2 * dw)
    half = int(round((BANDWIDTH if bandwidth is None else float(bandwidth)) / dw))
    if half >= 1:
        kernel = np.hanning(2 * half + 3)[1:-1]  # 2 half + 1 positive weights, a raised cosine
        s = ndimage.convolve1d(s, kernel / kernel.sum(), axis=0, mode="reflect")
    return dw * np.arange(xf.shape[0]), s


@dataclass(frozen=True)
class RunSpectra:
    """What :func:`run_spectra` measured on a run: ``omega`` (F,) [rad/s] the encounter
    frequencies; ``spectra`` {name: (S (F,), unit)} of the wave elevation at the origin
    ("wave_elevation", m), each DOF's motion (its name, m or rad) and each point's vertical
    acceleration ("vertical_acceleration at <point>", m/s²), S in unit² s/rad; ``skipped`` [s]
    the start left out; ``sea_omega``, ``sea_spectrum`` (G,) the sea's encounter spectrum
    [m² s/rad] (None without a sea, or for a regular sea), ``regular_omega`` a regular sea's
    encounter frequency [rad/s] (else None)."""

    omega: np.ndarray
    spectra: dict
    skipped: float
    sea_omega: np.ndarray | None = None
    sea_spectrum: np.ndarray | None = None
    regular_omega: float | None = None


def _channels(ds: xr.Dataset, k0: int) -> dict:
    """{name: (samples (T,), unit)} of the channels whose spectra are taken."""
    out = {"wave_elevation": (ds["wave_elevation"].values[k0:], "m")}
    for i, d in enumerate(ds["dof"].values.tolist()):
        out[d] = (ds["position"].values[k0:, i], "m" if d in ("Surge", "Sway", "Heave") else "rad")
    for j, p in enumerate(ds["point"].values.tolist()):
        out[f"vertical_acceleration at {p}"] = (ds["vertical_acceleration"].values[k0:, j], "m/s^2")
    return out


def run_spectra(
    ds: xr.Dataset, *, sea: Sea | None = None, skip: float | None = None, bandwidth: float | None = None
) -> RunSpectra:
    """The response spectra of a run (:func:`~seakeep.sim.simulate` or
    :func:`~seakeep.sim.read_log`), and the sea's spectrum met at the run's speed.

    Parameters
    ----------
    ds
        The run.
    sea
        The run's sea (None: no sea spectrum).
    skip
        The start left out [s] (default: :data:`TRANSIENT`, at most a fifth of the record).
    bandwidth
        The average's width [rad/s] (see :func:`record_spectrum`).
    """
    t = ds["time"].values
    if t.size < 40:
        raise InputError(f"a run's spectra need at least 40 samples; the run has {t.size}.")
    dt = float(ds.attrs.get("dt", t[1] - t[0]))
    skipped = min(TRANSIENT, 0.2 * float(t[-1] - t[0])) if skip is None else float(skip)
    k0 = int(np.searchsorted(t, t[0] + skipped - 1e-9 * dt))
    spectra, omega = {}, None
    for name, (x, unit) in _channels(ds, k0).items():
        omega, s = record_spectrum(x, dt, bandwidth=bandwidth)
        spectra[name] = (s, unit)
    u = float(ds.attrs.get("forward_speed", 0.0))
    if sea is None:
        return RunSpectra(omega=omega, spectra=spectra, skipped=skipped)
    if sea.kind == "regular":
        we = abs(float(encounter_frequency(sea.omega, u, sea.direction, g=G)))
        return RunSpectra(omega=omega, spectra=spectra, skipped=skipped, regular_omega=we)
    grid = np.linspace(0.0, float(omega[-1]), 2001)
    return RunSpectra(
        omega=omega,
        spectra=spectra,
        skipped=skipped,
        sea_omega=grid,
        sea_spectrum=encounter_spectrum(sea, grid, forward_speed=u),
    )
