"""The wave force on the vessel: F_wave(t) = Re Σ_j a_j e^{iφ_j} X(ω_j, β_j) e^{iω_e,j t}.

:func:`wave_forcing` turns a realization into the per-component force amplitudes and signed
encounter frequencies (:class:`WaveForcing`), in phase with η at the origin. The force is then
evaluated in one place for each use: :func:`force_at` (one realization at given times: the step
API), :func:`force_each` (a batch of realizations, each at its own time: the batched step API) and
:func:`force_series` (realizations on one time grid, by repeated rotation: the open-loop runs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seakeep.errors import InputError

__all__ = ["WaveForcing", "ForcedSeries", "wave_forcing", "force_at", "force_each", "force_series"]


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


def force_each(amplitudes, omega, t) -> np.ndarray:
    """R realizations' forces, ``amplitudes`` (R, N, n), ``omega`` (R, N), copy r at time t[r] → (R, n)."""
    return np.einsum("nc,ncd->nd", np.exp(1j * t[:, None] * omega), amplitudes).real


@dataclass(frozen=True)
class ForcedSeries:
    """The wave force (R, T, n) and the elevation at the origin (R, T) of R realizations."""

    force: np.ndarray
    elevation: np.ndarray


def force_series(forcing: WaveForcing, t, *, elevation=None, chunk: int | None = None) -> ForcedSeries:
    """The force of R realizations (``forcing`` stacked, (R, N, n)) on one uniform time grid ``t``
    (T,), with e^{iω t} by repeated rotation (a product a step, not an exponential; rounding grows
    like the steps in a chunk × 1e-16), evaluated in chunks of ``chunk`` steps (memory
    O(chunk · N · R)). With ``elevation`` (R, N) — the components' a e^{iφ} — the elevation at the
    origin comes out of the same rotations (else it is zero). When every realization has the same
    frequencies, one set of rotations serves them all and the forces come from one matrix product.
    """
    fx, we = forcing.amplitudes, forcing.omega
    r, nt, n = we.shape[0], t.size, fx.shape[2]
    force, eta = np.zeros((r, nt, n)), np.zeros((r, nt))
    if we.shape[1] == 0:
        return ForcedSeries(force=force, elevation=eta)
    if r > 1 and np.all(we == we[:1]):
        _shared(fx, we[0], t, elevation, force, eta)
    else:
        if chunk is None:
            chunk = int(max(64, min(4000, 2_000_000 // max(1, r * we.shape[1]))))
        step = np.exp(1j * we * (t[1] - t[0])) if nt > 1 else np.ones_like(we, dtype=complex)  # (R, N)
        for a in range(0, nt, chunk):
            b = min(nt, a + chunk)
            e = np.broadcast_to(step[:, None, :], (r, b - a, we.shape[1])).copy()
            e[:, 0] = np.exp(1j * we * t[a])
            np.cumprod(e, axis=1, out=e)
            force[:, a:b] = np.matmul(e, fx).real  # (R, T, N) @ (R, N, n)
            if elevation is not None:
                eta[:, a:b] = np.einsum("rtj,rj->rt", e, elevation).real
    return ForcedSeries(force=force, elevation=eta)


def _shared(fx, w0, t, elevation, force, eta) -> None:
    """:func:`force_series` when all R runs share the frequencies ``w0`` (N,): one set of
    rotations, the forces of all runs from one matrix product (T, N) @ (N, R n); fills ``force``
    and ``eta`` in place."""
    r, nt, n = fx.shape[0], t.size, fx.shape[2]
    step0 = np.exp(1j * w0 * (t[1] - t[0])) if nt > 1 else np.ones_like(w0, dtype=complex)
    fx_all = fx.transpose(1, 0, 2).reshape(w0.size, r * n)
    big = max(64, min(4000, 4_000_000 // max(1, w0.size)))
    for a in range(0, nt, big):
        b = min(nt, a + big)
        e = np.broadcast_to(step0, (b - a, w0.size)).copy()
        e[0] = np.exp(1j * w0 * t[a])
        np.cumprod(e, axis=0, out=e)
        force[:, a:b] = (e @ fx_all).real.reshape(b - a, r, n).transpose(1, 0, 2)
        if elevation is not None:
            eta[:, a:b] = (e @ elevation.T).real.T
