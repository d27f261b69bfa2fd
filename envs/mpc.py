"""A linear model-predictive controller condensed to a QP (casadi), usable on any linear model.

:class:`LinearMPC` takes a discrete model s_{k+1} = a s_k + b v_k (any — e.g. one built from
:func:`seakeep.sim.linearize`), quadratic output weights, output constraints and input bounds,
and plans v_0 … v_{h−1} from a state s_0 by

    min  Σ_{k=1..h−1} Σ_i w_i |C_i s_k|² + ρ_v Σ_{k=0..h−1} |v_k|² + s_hᵀ P s_h
    s.t. lower ≤ E s_k ≤ upper (k = 1 … h),   |v_k| ≤ v_max,

with P the infinite-horizon cost-to-go of the same weights (the discrete Riccati equation's; it
holds s_h's own stage cost, so the sum stops at h − 1 — with no constraint active the first move
is then exactly the LQR's, −K s_0, at any horizon),
condensed into V = (v_0, …, v_{h−1}): s_k = Φ_k s_0 + Γ_k V. The QP

    min ½ Vᵀ H V + (G s_0)ᵀ V   s.t.  lower − F s_0 ≤ A V ≤ upper − F s_0,  |V| ≤ v_max

has its matrices public (:class:`CondensedQP`); it is solved by casadi's ``conic`` interface
(DAQP by default; ``"qpoases"`` works too). The trim-tab env's :class:`~seakeep.envs.MPC` is this
controller on the Wf-weighted design plant.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError

linalg = lazy.module("scipy.linalg")
ca = lazy.module("casadi")

__all__ = ["CondensedQP", "LinearMPC", "condense"]


@dataclass(frozen=True)
class CondensedQP:
    """The condensed QP of :class:`LinearMPC` at a horizon h (hm decision variables, m inputs).

    Attributes
    ----------
    hessian
        H (hm, hm): the cost ½ Vᵀ H V + (G s_0)ᵀ V.
    gradient
        G (hm, ns).
    constraint
        A (hq, hm): the constrained outputs E s_k (k = 1 … h) that V adds.
    free
        F (hq, ns): the constrained outputs' free response to s_0.
    lower, upper
        (hq,): their bounds; ``input_bound`` (hm,) the bound on |V|.
    phi, gamma
        (h, ns, ns) and (h, ns, hm): the prediction s_k = Φ_k s_0 + Γ_k V, k = 1 … h.
    terminal
        P (ns, ns), the cost-to-go at the horizon's end.
    """

    hessian: np.ndarray
    gradient: np.ndarray
    constraint: np.ndarray
    free: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    input_bound: np.ndarray
    phi: np.ndarray
    gamma: np.ndarray
    terminal: np.ndarray


def _prediction(a, b, h):
    ns, m = b.shape
    powers = [np.eye(ns)]
    for _ in range(h):
        powers.append(a @ powers[-1])
    phi = np.stack(powers[1:])
    gam = np.zeros((h, ns, h * m))
    for k in range(h):
        for j in range(k + 1):
            gam[k, :, j * m : (j + 1) * m] = powers[k - j] @ b
    return phi, gam


def condense(a, b, *, costs, horizon: int, rate_weight: float, constrained, lower, upper, input_bound):
    """The :class:`CondensedQP` of the problem in the module's docstring.

    ``costs``: a list of (C_i (p_i, ns), w_i); ``constrained`` E (q, ns) with ``lower``,
    ``upper`` (q,); ``input_bound`` (m,) > 0; ``rate_weight`` ρ_v ≥ 0 (the Riccati equation of the
    cost-to-go takes max(ρ_v, 1e-9))."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    ns, m = b.shape
    h = int(horizon)
    if a.shape != (ns, ns) or h < 1:
        raise InputError(
            f"condense: a must be ({ns}, {ns}) for b {b.shape} and horizon ≥ 1; got a {a.shape}, h {h}."
        )
    phi, gam = _prediction(a, b, h)
    q = 1e-12 * np.eye(ns)
    hess = float(rate_weight) * np.eye(h * m)
    grad = np.zeros((h * m, ns))
    for c, w in costs:
        c = np.atleast_2d(np.asarray(c, float))
        q = q + float(w) * c.T @ c
        rows = np.einsum("pi,kij->kpj", c, gam[:-1]).reshape(-1, h * m)  # s_1 … s_{h−1}
        free = np.einsum("pi,kij->kpj", c, phi[:-1]).reshape(-1, ns)
        hess = hess + float(w) * rows.T @ rows
        grad = grad + float(w) * rows.T @ free
    p = linalg.solve_discrete_are(a, b, q, max(float(rate_weight), 1e-9) * np.eye(m))
    hess = hess + gam[-1].T @ p @ gam[-1]
    grad = grad + gam[-1].T @ p @ phi[-1]
    e = np.atleast_2d(np.asarray(constrained, float))
    return CondensedQP(
        hessian=2.0 * hess,
        gradient=2.0 * grad,
        constraint=np.einsum("qi,kij->kqj", e, gam).reshape(-1, h * m),
        free=np.einsum("qi,kij->kqj", e, phi).reshape(-1, ns),
        lower=np.tile(np.asarray(lower, float), h),
        upper=np.tile(np.asarray(upper, float), h),
        input_bound=np.tile(np.asarray(input_bound, float), h),
        phi=phi,
        gamma=gam,
        terminal=p,
    )


class LinearMPC:
    """A receding-horizon controller on a linear model (see the module's docstring).

    Parameters
    ----------
    a, b
        The discrete model s_{k+1} = a s_k + b v_k.
    costs, horizon, rate_weight, constrained, lower, upper, input_bound
        As :func:`condense`.
    solver
        casadi conic solver: ``"daqp"`` (default) or ``"qpoases"``.

    Attributes
    ----------
    qp
        The :class:`CondensedQP`.
    solve_times
        Wall time of each solve [s].
    """

    def __init__(
        self, a, b, *, costs, horizon, rate_weight, constrained, lower, upper, input_bound, solver="daqp"
    ):
        self.qp = condense(
            a,
            b,
            costs=costs,
            horizon=horizon,
            rate_weight=rate_weight,
            constrained=constrained,
            lower=lower,
            upper=upper,
            input_bound=input_bound,
        )
        self.m, self.horizon = np.asarray(b).shape[1], int(horizon)
        opts = {"printLevel": "none"} if solver == "qpoases" else {}
        qp = self.qp
        self._solver = ca.conic(
            "mpc", solver, {"h": ca.DM(qp.hessian).sparsity(), "a": ca.DM(qp.constraint).sparsity()}, opts
        )
        self.solve_times = []
        self.reset()

    def reset(self) -> None:
        """Forget the warm start."""
        self._warm = np.zeros(self.qp.hessian.shape[0])

    def plan(self, s0) -> np.ndarray:
        """The plan V (h, m) from the state ``s0`` (ns,); the next solve is warm-started with it
        shifted by one step."""
        qp, s0 = self.qp, np.asarray(s0, float)
        free = qp.free @ s0
        t0 = time.perf_counter()
        sol = self._solver(
            h=qp.hessian,
            g=qp.gradient @ s0,
            a=qp.constraint,
            lba=qp.lower - free,
            uba=qp.upper - free,
            lbx=-qp.input_bound,
            ubx=qp.input_bound,
            x0=self._warm,
        )
        self.solve_times.append(time.perf_counter() - t0)
        v = np.asarray(sol["x"]).ravel()
        self._warm = np.concatenate([v[self.m :], np.zeros(self.m)])
        return v.reshape(self.horizon, self.m)
