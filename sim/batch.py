"""N copies of one vessel stepped together: the batched step API of the vector env.

Each copy has its own waves (its own realization, the same number of components), actuator
states and time; all share the vessel's exact discretisation and its step kernel
(:class:`~seakeep.sim.cummins.CumminsStep`), so a step is one (N, ns + 2n) × (ns + 2n, ns)
product, the wave forces one (N, C) complex exponential and a contraction. Step by step it is
:class:`~seakeep.sim.Simulator` on each copy (``tests/sim/test_batch.py``: equal to 1e-12).
"""

from __future__ import annotations

import numpy as np

from seakeep.errors import ComputationError, InputError
from seakeep.sim.actuators import ActuatorSet
from seakeep.sim.cummins import CumminsStep
from seakeep.sim.forcing import force_at, force_each, wave_forcing
from seakeep.sim.integrate import discretise

__all__ = ["BatchSimulator"]


class BatchSimulator:
    """``n`` copies of ``vessel`` stepped at ``dt`` [s].

    Attributes (read-only views; (N, …))
    ------------------------------------
    time (N,) [s], position, velocity, acceleration, force (N, n), act (N, m) — the deflections
    of every actuator input, in the vessel's actuator order; ``kernel`` the
    :class:`~seakeep.sim.cummins.CumminsStep`, ``actuators`` the
    :class:`~seakeep.sim.actuators.ActuatorSet`.
    """

    def __init__(self, vessel, dt: float, n: int, *, n_components: int, memory: bool = True):
        if int(n) < 1:
            raise InputError(f"n must be >= 1 copies; got {n!r}.")
        self.vessel = vessel
        self.disc = discretise(vessel, dt, memory=memory)
        self.kernel = CumminsStep.from_discretised(self.disc)
        self.actuators = ActuatorSet.of(vessel)
        self.n = int(n)
        self._dt = float(dt)
        nd = len(vessel.dofs)
        self._c = int(n_components)
        self._fx = np.zeros((self.n, self._c, nd), complex)
        self._we = np.zeros((self.n, self._c))
        self.time = np.zeros(self.n)
        self.z = np.zeros((self.n, self.kernel.ns))
        self.act = np.zeros((self.n, self.actuators.n_inputs))
        self._f_now = np.zeros((self.n, nd))
        self._acc = None
        self._servo = None

    # -- waves ---------------------------------------------------------------------------------
    def set_waves(self, i: int, realization) -> None:
        """Copy ``i`` sails in ``realization`` (None: calm water) from now on."""
        w = wave_forcing(self.vessel, realization)
        if w.n_components not in (0, self._c):
            raise InputError(
                f"realization with {w.n_components} components for a batch of {self._c}; draw it with "
                f"n_components={self._c}."
            )
        self._fx[i] = w.amplitudes if w.n_components else 0.0
        self._we[i] = w.omega if w.n_components else 0.0

    # -- reset and step ----------------------------------------------------------------------
    def reset(self, idx) -> None:
        """Copies ``idx`` (indices or a boolean mask) back to rest at t = 0, actuators at 0."""
        idx = np.flatnonzero(np.asarray(idx)) if np.asarray(idx).dtype == bool else np.asarray(idx, int)
        self.time[idx] = 0.0
        self.z[idx] = 0.0
        self.act[idx] = 0.0
        self._f_now[idx] = force_each(self._fx[idx], self._we[idx], self.time[idx]) + self.actuators.force(
            self.act[idx]
        )
        self._acc = None

    def step(self, commands, *, on_divergence: str = "raise"):
        """Advance every copy one step with ``commands`` (N, m) [rad] (the actuators' inputs).

        A copy whose state turns non-finite raises :class:`ComputationError` (``on_divergence=
        "raise"``), or is left where it was and flagged (``"freeze"``: the others advance; the
        return value is the (N,) mask of the copies that diverged)."""
        cmd = np.asarray(commands, float).reshape(self.n, -1)
        new = self.actuators.advance(self.act, cmd, self._dt)
        f_act0 = self.actuators.force(self.act)  # held over the step (zero-order hold), as Simulator does
        t1 = self.time + self._dt
        fw1 = force_each(self._fx, self._we, t1)
        with np.errstate(invalid="ignore", over="ignore"):  # a diverging copy is caught just below
            z = self.kernel.step(self.z, self._f_now, fw1 + f_act0)
        bad = ~np.all(np.isfinite(z), axis=1)
        if bad.any():
            if on_divergence == "raise":
                i = int(np.flatnonzero(bad)[0])
                raise ComputationError(
                    f"copy {i} of the batch diverged at t = {t1[i]:.4g} s (non-finite state)."
                )
            z[bad], t1[bad], new[bad], fw1[bad] = (
                self.z[bad],
                self.time[bad],
                self.act[bad],
                (self._f_now - f_act0)[bad],
            )
        self.z, self.time, self.act = z, t1, new
        self._f_now = fw1 + self.actuators.force(self.act)
        self._acc = None
        return bad

    def step_one(self, command) -> None:
        """:meth:`step` for a batch of one with one linear servo actuator (a single env's step):
        the same kernel and servo with plain floats for the tabs — a few µs instead of tens.
        Raises ComputationError on a non-finite state."""
        if self._servo is None:
            acts = self.vessel.actuators
            if self.n != 1 or len(acts) != 1 or self.actuators.gain is None or not hasattr(acts[0], "servo"):
                raise InputError("step_one is for one copy with one linear servo actuator; use step().")
            self._servo = acts[0].servo(self._dt)
        gain = self.actuators.gain
        d0 = self.act[0]
        new = np.array(self._servo.advance_floats(d0, command))
        t1 = self.time[0] + self._dt
        fw1 = force_at(self._fx[0], self._we[0], t1)
        z = self.kernel.step(self.z[0], self._f_now[0], fw1 + d0 @ gain)
        if not np.isfinite(z).all():
            raise ComputationError(f"the vessel diverged at t = {t1:.4g} s (non-finite state).")
        self.z[0] = z
        self.time[0] = t1
        self.act[0] = new
        self._f_now[0] = fw1 + new @ gain
        self._acc = None

    # -- state --------------------------------------------------------------------------------
    @property
    def position(self):
        return self.z[:, : self.disc.n]

    @property
    def velocity(self):
        return self.z[:, self.disc.n : 2 * self.disc.n]

    @property
    def acceleration(self):
        if self._acc is None:  # once a step
            with np.errstate(invalid="ignore", over="ignore"):  # NaN for a copy that diverged, no warning
                self._acc = self.kernel.acceleration(self.z, self._f_now)
        return self._acc

    @property
    def force(self):
        return self._f_now
