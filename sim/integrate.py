"""The step API: one vessel in one sea, stepped by the command of a controller or an env.

:class:`Simulator` is the fused step of :class:`~seakeep.sim.batch.BatchSimulator` with one copy
(waves by rotating phasors, the servos in plain floats, the Cummins recursion, the actuators'
force and the acceleration in one matrix product — :mod:`seakeep.sim.cummins`), behind the
interface a controller sees: ``reset()``, ``step(commands)`` → the state as a dict. The
actuators are the nonlinear part (deflection and rate limits, servo lag): their state is
advanced once per step from the command, and their force enters held over the step (zero-order
hold) — the choice a digital ride-control system makes anyway.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from seakeep.sim.batch import BatchSimulator
from seakeep.sim.forcing import wave_forcing

__all__ = ["Simulator", "StepState"]

#: the entries of a :class:`StepState`
STATE_KEYS = ("time", "position", "velocity", "acceleration", "actuators", "force")


class StepState(Mapping):
    """The state after a step as a read-only mapping: ``time`` [s], ``position``, ``velocity``,
    ``acceleration``, ``force`` (n,) and ``actuators`` (one array per actuator). Each entry is
    taken from the step's outputs when it is read (a step costs nothing for the entries a
    controller does not use); the arrays are views of outputs the simulator never writes again.
    """

    __slots__ = ("_sim", "_out", "_time")

    def __init__(self, sim, out, time: float):
        self._sim, self._out, self._time = sim, out, time

    def __getitem__(self, key):
        if key == "time":
            return self._time
        if key == "actuators":
            return self._sim._actuators_of(self._out)
        sl = self._sim.output_slices.get(key)
        if sl is None:
            raise KeyError(key)
        return self._out[sl]

    def __iter__(self):
        return iter(STATE_KEYS)

    def __len__(self) -> int:
        return len(STATE_KEYS)

    def __repr__(self) -> str:
        return f"StepState({dict(self)!r})"


class Simulator:
    """The step API: ``reset()``, ``step(commands)``, ``state``; used by :func:`simulate` and the envs.

    Parameters
    ----------
    vessel
        :class:`~seakeep.sim.VesselModel`.
    realization
        :class:`~seakeep.sim.waves.WaveRealization` (or None for calm water).
    dt
        Step [s].
    memory
        Include the radiation memory (False: constant A∞, B∞ — for checks).

    Attributes
    ----------
    kernel
        The :class:`~seakeep.sim.cummins.CumminsStep` it steps with.
    forcing
        The realization's :class:`~seakeep.sim.forcing.WaveForcing`.
    actuators
        The vessel's :class:`~seakeep.sim.actuators.ActuatorSet`.
    time, z
        Time [s] and the state (x, ẋ, ξ) (2n + m,).

    Examples
    --------
    A heave of 0.3 m released in calm water decays:

    >>> import math
    >>> from seakeep.sim import Simulator, default_vessel
    >>> vessel = default_vessel(forward_speed=0.57 * math.sqrt(9.81 * 40.0))
    >>> sim = Simulator(vessel, None, dt=0.05)
    >>> state = sim.reset(position=[0.3, 0.0])
    >>> for _ in range(200):
    ...     state = sim.step()
    >>> round(state["time"], 6), bool(abs(state["position"][0]) < 0.03)
    (10.0, True)
    >>> sorted(state)
    ['acceleration', 'actuators', 'force', 'position', 'time', 'velocity']
    """

    def __init__(self, vessel, realization, dt: float, *, memory: bool = True):
        self.vessel = vessel
        self.realization = realization
        self.forcing = wave_forcing(vessel, realization)
        self._batch = BatchSimulator(vessel, dt, 1, n_components=self.forcing.n_components, memory=memory)
        self._batch.set_waves(0, realization)
        self.disc, self.kernel, self.actuators = self._batch.disc, self._batch.kernel, self._batch.actuators
        m = self.actuators.n_inputs
        bounds = np.cumsum([0] + list(self.actuators.sizes))
        self._act_slices = [slice(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:])]
        # the deflections in the step's outputs (a new array each step), or copied from the batch
        u0 = self._batch.layout.out_u.start
        self._out_act = [slice(s.start + u0, s.stop + u0) for s in self._act_slices]
        lay = self._batch.layout
        #: where ``position``, ``velocity``, ``acceleration`` and ``force`` lie in the step's outputs
        self.output_slices = {
            "position": lay.out_position,
            "velocity": lay.out_velocity,
            "acceleration": lay.out_acceleration,
            "force": lay.out_force,
        }
        self._m = m
        self.reset()

    # -- forcing ---------------------------------------------------------------------------
    def wave_force(self, t) -> np.ndarray:
        """F_wave at times t (T,) → (T, n): Re Σ_j a_j X_j e^{i(ω_e,j t + φ_j)}."""
        return self.forcing.at(np.atleast_1d(np.asarray(t, float)))

    def actuator_force(self, act_states) -> np.ndarray:
        """The actuators' force (n,) at the deflections ``act_states`` (one array per actuator)."""
        if not act_states:
            return np.zeros(len(self.vessel.dofs))
        return self.actuators.force(np.concatenate(act_states))

    # -- state -----------------------------------------------------------------------------
    @property
    def time(self) -> float:
        return self._batch.time_of(0)

    @property
    def z(self) -> np.ndarray:
        """The state (x, ẋ, ξ) (ns,), a view: writing it sets the state stepped from."""
        return self._batch.z[0]

    def reset(self, *, position=None, velocity=None, time: float = 0.0):
        """Start at rest (or at the given position and velocity), memory empty, actuators at 0."""
        self._batch.reset([0], time=time)
        if position is not None or velocity is not None:
            self._batch.set_state(0, position=position, velocity=velocity)
        return self.state

    @property
    def act_states(self) -> list:
        """The actuators' deflections, one array per actuator."""
        return self.actuators.split(self._batch.act[0])

    @property
    def state(self) -> StepState:
        """Time, position, velocity, acceleration (n,), actuator states and forces."""
        return StepState(self, self._batch.outputs[0].copy(), self._batch.time_of(0))

    def step(self, commands=None) -> StepState:
        """Advance one step with the actuator ``commands`` (one array per actuator, each None to
        hold it; or the stacked inputs (m,); or None: all hold) and return the new state."""
        if commands is not None and self._m:
            commands = self._stacked(commands)
        self._batch.step(commands if self._m else None)
        return StepState(self, self._batch.outputs[0], self._batch.time_of(0))

    def _actuators_of(self, out) -> list:
        """The deflections, one array per actuator: views of the outputs ``out`` when they hold
        them, else copies."""
        if self._batch.deflections_in_outputs:
            return [out[s] for s in self._out_act]
        act = self._batch.act[0].copy()
        return [act[s] for s in self._act_slices]

    def _stacked(self, commands) -> list:
        """The commands as the stacked inputs, a list of m floats; a None entry holds its actuator."""
        if not isinstance(commands, (list, tuple)):
            return np.asarray(commands, float).ravel().tolist()
        if len(commands) == 1 and commands[0] is not None:
            c = commands[0]
            if type(c) is np.ndarray and c.dtype == np.float64 and c.shape == (self._m,):
                return c.tolist()
            return np.asarray(c, float).ravel().tolist()
        act = self._batch.act[0]
        return np.concatenate(
            [
                act[s] if c is None else np.atleast_1d(np.asarray(c, float))
                for s, c in zip(self._act_slices, commands)
            ]
        ).tolist()
