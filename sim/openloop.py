"""The Cummins recursion under a force known in advance (the open-loop runs), in blocks of steps.

With z_{k+1} = Φ z_k + Γ₀ F_k + Γ₁ F_{k+1} from rest and the outputs y = (x, ẋ, 𝒜_ẋ z), a block
of B steps from its first state s_b = z_{bB} is

    y_{bB+j}  = C Φ^j s_b + Σ_{i=0}^{B} L_{ji} F_{bB+i},            j < B,
    s_{b+1}   = Φ^B s_b   + Σ_{i=0}^{B} D_i  F_{bB+i},

with L_{ji} = CΦ^{j−1−i}Γ₀ [i < j] + CΦ^{j−i}Γ₁ [1 ≤ i ≤ j] (the Markov parameters, (3n, n)) and
D_i = Φ^{B−1−i}Γ₀ [i < B] + Φ^{B−i}Γ₁ [i ≥ 1]. The force enters through n ≪ ns inputs, so the
whole record is three matrix products — the block's forces against D and L, the first states
against CΦ^j — and a recursion over the ⌈T/B⌉ blocks only: the exact first-order-hold result,
summed in another order (``tests/sim/test_openloop.py``: 1e-12 of today's step-by-step
recursion).

A model whose Φ^j grows strongly before it decays (a non-normal Φ: the five-DOF model with its
course keeping, ‖Φ^8‖ ≈ 6000) amplifies the rounding of Φ^B s_b; :meth:`BlockRecursion.of`
checks the blocks against the step-by-step recursion on a probe force, and a model that misses
:data:`PROBE_TOLERANCE` runs step by step (one (R, ns) × (ns, ns) product a step). The blocks
and their probe are remembered for the last eight kernels (keyed by their matrices' bytes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.errors import ComputationError
from seakeep.sim.cummins import CumminsStep

__all__ = ["ForcedRun", "BlockRecursion", "run_forced", "stepwise", "PROBE_TOLERANCE"]

#: largest deviation of the blocks from the step-by-step recursion on the probe (relative to the
#: outputs' scale) for which a model runs in blocks
PROBE_TOLERANCE = 1e-12


@dataclass(frozen=True)
class ForcedRun:
    """Position, velocity and acceleration (R, T, n) of R runs, and their last state ``state``
    (R, ns) (z at the last sample; None when the blocks do not end there, see :func:`run_forced`)."""

    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    state: np.ndarray | None = None


@dataclass(frozen=True)
class BlockRecursion:
    """The block matrices of a kernel (see the module notes).

    Attributes
    ----------
    size
        B, steps a block.
    state_map
        (ns, B·3n): the outputs of a block from its first state, (CΦ^j)ᵀ side by side.
    force_map
        ((B+1)·n, B·3n): the outputs of a block from its B + 1 forces (L).
    drive
        ((B+1)·n, ns): the next block's first state from the forces (D).
    power_t
        (Φ^B)ᵀ (ns, ns).
    deviation
        The probe's deviation from the step-by-step recursion (relative to its scale).
    """

    size: int
    state_map: np.ndarray
    force_map: np.ndarray
    drive: np.ndarray
    power_t: np.ndarray
    deviation: float

    @classmethod
    def of(cls, kernel: CumminsStep, *, size: int = 32) -> "BlockRecursion":
        """The blocks of ``kernel`` with B = ``size`` steps, and their probe."""
        b, ns, n = int(size), kernel.ns, kernel.n
        phi = kernel.phi_t.T
        g0, g1 = kernel.matrix[ns : ns + n].T, kernel.matrix[ns + n :].T
        obs = np.empty((b + 1, 3 * n, ns))  # CΦ^j
        obs[0] = np.vstack([np.eye(2 * n, ns), kernel.acc_state.T])
        ctr = np.empty((2, b + 1, ns, n))  # Φ^m Γ₀, Φ^m Γ₁
        ctr[:, 0] = g0, g1
        for j in range(b):
            obs[j + 1] = obs[j] @ phi
            ctr[:, j + 1] = phi @ ctr[:, j]
        mk0, mk1 = obs[:b] @ g0, obs @ g1  # Markov parameters (3n, n)
        lmat = np.zeros((b, b + 1, 3 * n, n))
        dmat = np.zeros((b + 1, ns, n))
        for j in range(b):
            lmat[j, :j] += mk0[j - 1 :: -1][:j]
            lmat[j, 1 : j + 1] += mk1[j - 1 :: -1][:j] if j else 0.0
            dmat[j] += ctr[0, b - 1 - j]
            dmat[j + 1] += ctr[1, b - 1 - j]
        blocks = cls(
            size=b,
            state_map=obs[:b].transpose(2, 0, 1).reshape(ns, b * 3 * n),
            force_map=lmat.transpose(1, 3, 0, 2).reshape((b + 1) * n, b * 3 * n),
            drive=dmat.transpose(0, 2, 1).reshape((b + 1) * n, ns),
            power_t=np.linalg.matrix_power(phi, b).T,
            deviation=0.0,
        )
        probe = np.random.default_rng(0).standard_normal((1, 8 * b + 1, n))
        ref = stepwise(kernel, probe)
        dev = float(np.abs(blocks.outputs(probe)[0] - ref).max() / np.abs(ref).max())
        return cls(**{**blocks.__dict__, "deviation": dev})

    def outputs(self, force, state=None) -> tuple:
        """(x, ẋ, 𝒜_ẋ z) (R, T, 3n) from rest (or from ``state`` (R, ns) at the first sample)
        under ``force`` (R, T, n), and the state at the last sample when T − 1 is a multiple of
        the block size (else None)."""
        r, nt, n = force.shape
        b = self.size
        nb = -(-nt // b)
        fpad = np.zeros((r, nb * b + 1, n))
        fpad[:, :nt] = force
        win = np.lib.stride_tricks.sliding_window_view(fpad, b + 1, axis=1)[:, ::b]  # (R, nb, n, B+1)
        fb = np.ascontiguousarray(win.transpose(0, 1, 3, 2)).reshape(r, nb, (b + 1) * n)
        drive = fb @ self.drive  # (R, nb, ns)
        first = np.zeros_like(drive)
        if state is not None:
            first[:, 0] = state
        for k in range(nb - 1):
            first[:, k + 1] = first[:, k] @ self.power_t + drive[:, k]
        y = first @ self.state_map
        y += fb @ self.force_map
        last = first[:, -1].copy() if (nt - 1) % b == 0 else None
        return y.reshape(r, nb * b, 3 * n)[:, :nt], last


def stepwise(kernel: CumminsStep, force, bar=None, *, state=None) -> np.ndarray:
    """(x, ẋ, 𝒜_ẋ z) (R, T, 3n) from rest (or from ``state`` (R, ns), changed in place to the
    last sample's) under ``force`` (R, T, n) by the recursion step by step, time-major (each step
    reads and writes contiguous rows)."""
    r, nt, n = force.shape
    ft = np.ascontiguousarray(force.transpose(1, 0, 2))  # (T, R, n)
    g = np.zeros((nt, r, kernel.ns))
    g[:-1] = kernel.forcing(ft[:-1], ft[1:])
    phi_t = kernel.phi_t
    out = np.zeros((nt, r, 3 * n))
    zk, tmp = (np.zeros((r, kernel.ns)) if state is None else state), np.empty((r, kernel.ns))
    out[0, :, : 2 * n] = zk[:, : 2 * n]
    out[0, :, 2 * n :] = zk @ kernel.acc_state
    for k in range(nt - 1):
        np.dot(zk, phi_t, out=tmp)
        np.add(tmp, g[k], out=zk)
        out[k + 1, :, : 2 * n] = zk[:, : 2 * n]
        out[k + 1, :, 2 * n :] = zk @ kernel.acc_state
        if bar is not None and k % 1000 == 0:
            bar.update(min(1000, nt - 1 - k))
    return out.transpose(1, 0, 2)


def _blocks_of(kernel: CumminsStep, size: int) -> BlockRecursion:
    """:meth:`BlockRecursion.of`, remembered for the last few kernels (a run's set-up is then the
    forcing alone when a vessel is run again at the same step)."""
    key = (size, kernel.matrix.shape, kernel.matrix.tobytes(), kernel.acc_state.tobytes())
    if key not in _BLOCKS:
        if len(_BLOCKS) >= 8:
            _BLOCKS.pop(next(iter(_BLOCKS)))
        _BLOCKS[key] = BlockRecursion.of(kernel, size=size)
    return _BLOCKS[key]


_BLOCKS: dict = {}


def run_forced(
    kernel: CumminsStep, force, *, bar=None, state=None, block: int | None = None, check: bool = True
) -> ForcedRun:
    """R runs from rest (z₀ = 0, or ``state`` (R, ns) at the first sample) under forces known
    in advance, ``force`` (R, T, n): in blocks (:class:`BlockRecursion`, ``block`` steps each;
    default ≈ √T, 8 … 32) when the model's probe passes, else step by step (see the module
    notes). The run's last state is returned when T − 1 is a multiple of ``block`` (or the run
    went step by step): a record in segments of whole blocks continues from it exactly.
    ``bar``: a progress bar (``update``, ``close``) or None. Raises
    :class:`~seakeep.errors.ComputationError` when the states turn non-finite (unless ``check``
    is False: the caller checks the motions itself).
    """
    r, nt, n = force.shape
    blocks = _blocks_of(kernel, block or max(8, min(32, math.isqrt(nt))))
    if blocks.deviation <= PROBE_TOLERANCE:
        out, last = blocks.outputs(force, state)
        if bar is not None:
            bar.update(nt)
    else:
        last = np.zeros((r, kernel.ns)) if state is None else np.array(state, float)
        out = stepwise(kernel, force, bar, state=last)
    if check and not np.all(np.isfinite(out[:, -1])):
        raise ComputationError(
            "the simulation diverged (non-finite states); check the model's stability "
            "(VesselModel.max_growth_rate) and the step."
        )
    acc = out[..., 2 * n :] + force @ kernel.acc_force
    return ForcedRun(position=out[..., :n], velocity=out[..., n : 2 * n], acceleration=acc, state=last)
