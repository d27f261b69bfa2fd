"""The wave force on the vessel: F_wave(t) = Re Σ_j a_j e^{iφ_j} X(ω_j, β_j) e^{iω_e,j t}.

:func:`wave_forcing` turns a realization into the per-component force amplitudes and signed
encounter frequencies (:class:`WaveForcing`), in phase with η at the origin. The force is then
evaluated in one place for each use: :func:`force_at` (one realization at given times),
:func:`force_series` (realizations on one time grid, in blocks by matrix products: the
open-loop runs); the batched step API rotates its own phasors (:mod:`seakeep.sim.batch`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.errors import InputError

__all__ = ["WaveForcing", "ForcedSeries", "wave_forcing", "force_at", "force_series", "sinusoids"]


@dataclass(frozen=True)
class WaveForcing:
    """Force amplitudes ``amplitudes`` (N, n) complex [N, N m] and signed encounter frequencies
    ``omega`` (N,) [rad/s] of the N wave components — or (R, N, n) and (R, N) for R realizations
    (:meth:`stack`)."""

    amplitudes: np.ndarray
    omega: np.ndarray

    @property
    def n_components(self) -> int:
        return int(self.omega.shape[-1])

    @classmethod
    def stack(cls, forcings) -> "WaveForcing":
        """R forcings with the same number of components as one (R, N, n), (R, N)."""
        forcings = list(forcings)
        if len({f.n_components for f in forcings}) != 1:
            raise InputError(
                "realizations integrated together need the same number of components; got "
                f"{sorted({f.n_components for f in forcings})}."
            )
        return cls(
            amplitudes=np.stack([f.amplitudes for f in forcings]), omega=np.stack([f.omega for f in forcings])
        )

    def at(self, t) -> np.ndarray:
        """F_wave at times ``t`` (...) → (..., n) (one realization): :func:`force_at`."""
        return force_at(self.amplitudes, self.omega, t)


def wave_forcing(vessel, realization) -> WaveForcing:
    """The :class:`WaveForcing` of ``realization`` on ``vessel`` (None: calm water, no components)."""
    if realization is None:
        return WaveForcing(amplitudes=np.zeros((0, len(vessel.dofs)), complex), omega=np.zeros(0))
    x = vessel.excitation(realization.omega, realization.direction)  # (N, n)
    return WaveForcing(
        amplitudes=x * realization.complex_amplitudes()[:, None], omega=realization.encounter_omega
    )


def force_at(amplitudes, omega, t) -> np.ndarray:
    """One realization's force, ``amplitudes`` (N, n), ``omega`` (N,), at times ``t`` (...) → (..., n)."""
    return np.real(np.exp(1j * np.multiply.outer(t, omega)) @ amplitudes)


@dataclass(frozen=True)
class ForcedSeries:
    """The wave force (R, T, n) and the elevation at the origin (R, T) of R realizations."""

    force: np.ndarray
    elevation: np.ndarray


def force_series(forcing: WaveForcing, t, *, elevation=None) -> ForcedSeries:
    """The force of R realizations (``forcing`` stacked, (R, N, n)) on one uniform time grid ``t``
    (T,), with the elevation at the origin when ``elevation`` (R, N) — the components' a e^{iφ} —
    is given (else it is zero).

    Blocks of the record by matrix products: with t = t₀ + (bB + j) dt,

        F(t) = Re Σ_c e^{iω_c j dt} · (X_c e^{iω_c (t₀ + bB dt)}),

    so the whole record is one real product (B, 2N) @ (2N, ⌈T/B⌉ q) of the block's phasors
    (cos, sin) and each block's start times the amplitudes, q = n (+ 1 for the elevation), with
    B ≈ √T: (B + T/B) N exponentials, exact (no rotation rounding), and a product that stays in
    the cache. Runs that share their frequencies share the block's phasors and one product.
    """
    fx, we = forcing.amplitudes, forcing.omega
    r, nt, n = we.shape[0], t.size, fx.shape[2]
    force, eta = np.zeros((r, nt, n)), np.zeros((r, nt))
    if we.shape[1] == 0:
        return ForcedSeries(force=force, elevation=eta)
    amps = fx if elevation is None else np.concatenate([fx, np.asarray(elevation)[..., None]], axis=2)
    dt = float(t[1] - t[0]) if nt > 1 else 0.0
    groups = [slice(None)] if r > 1 and np.all(we == we[:1]) else [slice(i, i + 1) for i in range(r)]
    for sel in groups:
        out = sinusoids(we[sel][0], amps[sel], t0=float(t[0]), dt=dt, nt=nt)
        force[sel] = out[..., :n]
        if elevation is not None:
            eta[sel] = out[..., n]
    return ForcedSeries(force=force, elevation=eta)


def sinusoids(omega, amplitudes, *, t0: float, dt: float, nt: int) -> np.ndarray:
    """Re Σ_c a_c e^{iω_c t} on t = t₀ + k dt, k < ``nt``, for ``amplitudes`` (R, N, q) complex
    sharing ``omega`` (N,) [rad/s] → (R, nt, q) — the block product of :func:`force_series`."""
    r, nc, q = amplitudes.shape
    b = max(1, math.isqrt(max(nt - 1, 0)) + 1)
    nb = -(-nt // b)
    p = np.exp(1j * np.multiply.outer(np.arange(b) * dt, omega))  # (B, N)
    start = np.exp(1j * np.multiply.outer(t0 + np.arange(nb) * (b * dt), omega))  # (nb, N)
    qc = start[:, None, :, None] * amplitudes[None]  # (nb, R, N, q)
    rhs = np.concatenate([qc.real, -qc.imag], axis=2).transpose(2, 0, 1, 3).reshape(2 * nc, nb * r * q)
    res = np.hstack([p.real, p.imag]) @ rhs  # (B, nb R q)
    return res.reshape(b, nb, r, q).transpose(2, 1, 0, 3).reshape(r, nb * b, q)[:, :nt]
