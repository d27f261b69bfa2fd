"""N copies of one vessel stepped together: the batched step API of the vector env.

Each copy has its own waves (its own realization, the same number of components), actuator
states and time; all share the vessel's exact discretisation, so a step is one (N, ns) × (ns, ns)
product, the wave forces one (N, C) complex exponential and a contraction. Step by step it is
:class:`~seakeep.sim.Simulator` on each copy (``tests/sim/test_batch.py``: equal to 1e-12).
"""

from __future__ import annotations

import math

import numpy as np

from seakeep.errors import ComputationError, InputError
from seakeep.sim.integrate import discretise, wave_forcing

__all__ = ["BatchSimulator"]


class BatchSimulator:
    """``n`` copies of ``vessel`` stepped at ``dt`` [s].

    Attributes (read-only views; (N, …))
    ------------------------------------
    time (N,) [s], position, velocity, acceleration, force (N, n), actuators (N, m) — the
    deflections of every actuator input, in the vessel's actuator order.
    """

    def __init__(self, vessel, dt: float, n: int, *, n_components: int, memory: bool = True):
        if int(n) < 1:
            raise InputError(f"n must be >= 1 copies; got {n!r}.")
        self.vessel = vessel
        self.disc = discretise(vessel, dt, memory=memory)
        self.n = int(n)
        self._dt = float(dt)
        nd = len(vessel.dofs)
        self._c = int(n_components)
        self._fx = np.zeros((self.n, self._c, nd), complex)
        self._we = np.zeros((self.n, self._c))
        self._rho = float(vessel.hydro["rho"])
        self._sizes = [a.n_inputs for a in vessel.actuators]
        self._split = np.cumsum(self._sizes)[:-1]
        self.time = np.zeros(self.n)
        self.z = np.zeros((self.n, self.disc.phi.shape[0]))
        self.act = np.zeros((self.n, sum(self._sizes)))
        self._f_now = np.zeros((self.n, nd))
        self._acc = None
        self._phit, self._g0t, self._g1t = self.disc.phi.T, self.disc.gamma0.T, self.disc.gamma1.T
        self._gain = self._linear_actuators()
        self._one = None

    # -- waves and forces ------------------------------------------------------------------
    def set_waves(self, i: int, realization) -> None:
        """Copy ``i`` sails in ``realization`` (None: calm water) from now on."""
        fx, we = wave_forcing(self.vessel, realization)
        if fx.shape[0] not in (0, self._c):
            raise InputError(f"realization with {fx.shape[0]} components for a batch of {self._c}; draw it with "
                             f"n_components={self._c}.")
        self._fx[i] = fx if fx.shape[0] else 0.0
        self._we[i] = we if we.size else 0.0

    def _wave(self, t, idx=slice(None)) -> np.ndarray:
        return np.einsum("nc,ncd->nd", np.exp(1j * t[:, None] * self._we[idx]), self._fx[idx]).real

    def _linear_actuators(self):
        """(m, n) with F = δ @ G when every actuator's force is linear in its inputs (checked on
        unit and random deflections), else None (then each actuator's ``force`` is called)."""
        m = sum(self._sizes)
        if m == 0:
            return None
        g = self._act_force_each(np.eye(m))
        probe = np.random.default_rng(0).uniform(0.0, 0.1, size=(3, m))
        return g if np.allclose(self._act_force_each(probe), probe @ g, rtol=1e-12, atol=0.0) else None

    def _act_force(self, act) -> np.ndarray:
        if self._gain is not None:
            return act @ self._gain
        return self._act_force_each(act)

    def _act_force_each(self, act) -> np.ndarray:
        f = np.zeros((act.shape[0], len(self.vessel.dofs)))
        for a, s in zip(self.vessel.actuators, np.split(act, self._split, axis=1)):
            f = f + a.force(s, forward_speed=self.vessel.forward_speed, dofs=self.vessel.dofs, rho=self._rho)
        return f

    # -- reset and step ----------------------------------------------------------------------
    def reset(self, idx) -> None:
        """Copies ``idx`` (indices or a boolean mask) back to rest at t = 0, actuators at 0."""
        idx = np.flatnonzero(np.asarray(idx)) if np.asarray(idx).dtype == bool else np.asarray(idx, int)
        self.time[idx] = 0.0
        self.z[idx] = 0.0
        self.act[idx] = 0.0
        self._f_now[idx] = self._wave(self.time[idx], idx) + self._act_force(self.act[idx])
        self._acc = None

    def step(self, commands, *, on_divergence: str = "raise"):
        """Advance every copy one step with ``commands`` (N, m) [rad] (the actuators' inputs).

        A copy whose state turns non-finite raises :class:`ComputationError` (``on_divergence=
        "raise"``), or is left where it was and flagged (``"freeze"``: the others advance; the
        return value is the (N,) mask of the copies that diverged)."""
        cmd = np.asarray(commands, float).reshape(self.n, -1)
        acts = self.vessel.actuators
        if len(acts) == 1:
            new = acts[0].advance(self.act, cmd, self._dt)
        elif acts:
            new = np.concatenate([a.advance(s, c, self._dt) for a, s, c in
                                  zip(acts, np.split(self.act, self._split, axis=1), np.split(cmd, self._split, axis=1))],
                                 axis=1)
        else:
            new = self.act
        f_act0 = self._act_force(self.act)  # held over the step (zero-order hold), as Simulator does
        fw0 = self._f_now - f_act0
        t1 = self.time + self._dt
        fw1 = self._wave(t1)
        with np.errstate(invalid="ignore", over="ignore"):  # a diverging copy is caught just below
            z = self.z @ self._phit + (fw0 + f_act0) @ self._g0t + (fw1 + f_act0) @ self._g1t
        bad = ~np.all(np.isfinite(z), axis=1)
        if bad.any():
            if on_divergence == "raise":
                i = int(np.flatnonzero(bad)[0])
                raise ComputationError(f"copy {i} of the batch diverged at t = {t1[i]:.4g} s (non-finite state).")
            z[bad], t1[bad], new[bad], fw1[bad] = self.z[bad], self.time[bad], self.act[bad], fw0[bad]
        self.z, self.time, self.act = z, t1, new
        self._f_now = fw1 + self._act_force(self.act)
        self._acc = None
        return bad

    def step_one(self, command) -> None:
        """:meth:`step` for a batch of one with one linear actuator (a single env's step): the
        same arithmetic with plain floats for the tabs and one fused matrix–vector product for
        the state — a few µs instead of tens. Raises ComputationError on a non-finite state."""
        if self._one is None:
            self._one = self._fuse()
        top, most, lag, gain, big = self._one
        d0 = self.act[0]
        new = np.empty_like(d0)
        for j in range(d0.size):  # the servo: lag, rate limit, deflection limits (as TrimTabs.advance)
            c = min(max(float(command[j]), 0.0), top)
            st = min(max((c - d0[j]) * lag, -most), most)
            new[j] = min(max(d0[j] + st, 0.0), top)
        fa0 = d0 @ gain
        t1 = self.time[0] + self._dt
        fw1 = (np.exp(1j * t1 * self._we[0]) @ self._fx[0]).real
        z = big @ np.concatenate((self.z[0], self._f_now[0], fw1, fa0))
        if not np.isfinite(z).all():
            raise ComputationError(f"the vessel diverged at t = {t1:.4g} s (non-finite state).")
        self.z[0] = z
        self.time[0] = t1
        self.act[0] = new
        self._f_now[0] = fw1 + new @ gain
        self._acc = None

    def _fuse(self):
        acts = self.vessel.actuators
        if self.n != 1 or len(acts) != 1 or self._gain is None or not hasattr(acts[0], "time_constant"):
            raise InputError("step_one is for one copy with one linear servo actuator; use step().")
        a = acts[0]
        d = self.disc
        # z' = Φ z + Γ₀ (f_now − fa0 + fa0) + Γ₁ (fw1 + fa0) = [Φ, Γ₀, Γ₁, Γ₁] (z, f_now, fw1, fa0)
        big = np.hstack([d.phi, d.gamma0, d.gamma1, d.gamma1])
        return (a.max_deflection, a.rate_limit * self._dt, 1.0 - math.exp(-self._dt / a.time_constant), self._gain,
                big)

    # -- state --------------------------------------------------------------------------------
    @property
    def position(self):
        return self.z[:, :self.disc.n]

    @property
    def velocity(self):
        return self.z[:, self.disc.n:2 * self.disc.n]

    @property
    def acceleration(self):
        if self._acc is None:  # once a step
            d = self.disc
            with np.errstate(invalid="ignore", over="ignore"):  # NaN for a copy that diverged, no warning
                self._acc = self.z @ d.a[d.n:2 * d.n].T + self._f_now @ d.b[d.n:2 * d.n].T
        return self._acc

    @property
    def force(self):
        return self._f_now
