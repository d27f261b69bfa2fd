"""The Cummins step kernel: the one recursion every integrator of :mod:`seakeep.sim` runs.

With z = (x, ẋ, ξ) and the exact first-order-hold discretisation of
:func:`~seakeep.sim.integrate.discretise`, a step is

    z_{k+1} = Φ z_k + Γ₀ F_k + Γ₁ F_{k+1},      ẍ_k = 𝒜_ẋ z_k + ℬ_ẋ F_k,

F the total force (waves and actuators) at the step's ends. :class:`CumminsStep` holds the
matrices once, transposed for row-major batches: every method works on a state (ns,) or a batch
of states (..., ns) alike. :meth:`CumminsStep.step` is the step with F known at both ends
(:class:`~seakeep.sim.Simulator`, :class:`~seakeep.sim.batch.BatchSimulator`);
:func:`run_forced` is the same recursion for a force known in advance (the open-loop runs of
:func:`~seakeep.sim.simulate` and :func:`~seakeep.sim.simulate_many`), its forcing terms
Γ₀ F_k + Γ₁ F_{k+1} computed for every step at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seakeep.errors import ComputationError

__all__ = ["CumminsStep", "ForcedRun", "run_forced"]


@dataclass(frozen=True)
class CumminsStep:
    """The step's matrices.

    Attributes
    ----------
    matrix
        (ns + 2n, ns): [Φᵀ; Γ₀ᵀ; Γ₁ᵀ], so that z_{k+1} = (z_k, F_k, F_{k+1}) @ matrix.
    acc_state, acc_force
        (ns, n) and (n, n): ẍ = z @ acc_state + F @ acc_force.
    n, ns
        DOFs and states.
    """

    matrix: np.ndarray
    acc_state: np.ndarray
    acc_force: np.ndarray
    n: int
    ns: int

    @classmethod
    def from_discretised(cls, d) -> "CumminsStep":
        """The kernel of a :class:`~seakeep.sim.integrate.Discretised` system."""
        n, ns = d.n, d.phi.shape[0]
        matrix = np.ascontiguousarray(np.vstack([d.phi.T, d.gamma0.T, d.gamma1.T]))
        return cls(
            matrix=matrix,
            acc_state=np.ascontiguousarray(d.a[n : 2 * n].T),
            acc_force=np.ascontiguousarray(d.b[n : 2 * n].T),
            n=n,
            ns=ns,
        )

    @property
    def phi_t(self) -> np.ndarray:
        """Φᵀ (ns, ns)."""
        return self.matrix[: self.ns]

    def step(self, z, f0, f1) -> np.ndarray:
        """z_{k+1} of z_k (..., ns) with the force F_k (..., n) at the step's start and F_{k+1} at
        its end: one matrix product."""
        return np.concatenate((z, f0, f1), axis=-1) @ self.matrix

    def forcing(self, f0, f1) -> np.ndarray:
        """Γ₀ F_k + Γ₁ F_{k+1} (..., ns) of forces known in advance (F_k, F_{k+1} (..., n))."""
        ns, n = self.ns, self.n
        return f0 @ self.matrix[ns : ns + n] + f1 @ self.matrix[ns + n :]

    def acceleration(self, z, f) -> np.ndarray:
        """ẍ (..., n) of the state z (..., ns) under the force f (..., n)."""
        return z @ self.acc_state + f @ self.acc_force


@dataclass(frozen=True)
class ForcedRun:
    """Position, velocity and acceleration (R, T, n) of R runs from rest."""

    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


def run_forced(kernel: CumminsStep, force, *, bar=None) -> ForcedRun:
    """R runs from rest (z₀ = 0) under forces known in advance, ``force`` (R, T, n).

    The recursion runs time-major, so that each step reads and writes contiguous rows: one
    (R, ns) × (ns, ns) product a step, the forcing Γ₀ F_k + Γ₁ F_{k+1} of all steps computed
    before. ``bar``: a progress bar (``update``, ``close``) or None. Raises
    :class:`~seakeep.errors.ComputationError` when the states turn non-finite.
    """
    r, nt, n = force.shape
    ns = kernel.ns
    ft = np.ascontiguousarray(force.transpose(1, 0, 2))  # (T, R, n)
    g = np.zeros((nt, r, ns))
    g[:-1] = kernel.forcing(ft[:-1], ft[1:])  # (the last row stays unused)
    phi_t = kernel.phi_t
    pv = np.zeros((nt, r, 2 * n))
    acc = np.zeros((nt, r, n))
    zk = np.zeros((r, ns))
    tmp = np.empty((r, ns))
    acc[0] = ft[0] @ kernel.acc_force
    for k in range(nt - 1):
        np.dot(zk, phi_t, out=tmp)
        np.add(tmp, g[k], out=zk)
        pv[k + 1] = zk[:, : 2 * n]
        acc[k + 1] = zk @ kernel.acc_state
        if bar is not None and k % 1000 == 0:
            bar.update(min(1000, nt - 1 - k))
    acc[1:] += ft[1:] @ kernel.acc_force
    if not np.all(np.isfinite(zk)):
        raise ComputationError(
            "the simulation diverged (non-finite states); check the model's stability "
            "(VesselModel.max_growth_rate) and the step."
        )
    return ForcedRun(
        position=pv[..., :n].transpose(1, 0, 2),
        velocity=pv[..., n:].transpose(1, 0, 2),
        acceleration=acc.transpose(1, 0, 2),
    )
