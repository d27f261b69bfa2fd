"""The Cummins equation in the time domain: one linear state vector, exact discretisation.

    (M + A∞) ẍ + (B∞ + B_v) ẋ + (C + C∞) x + μ = F_wave(t) + F_act(t),
    ξ' = A_m ξ + B_m ẋ + E_m x,   μ = C_m ξ + D_m ẋ      (the radiation memory, seakeep.retardation)

is written z' = 𝒜 z + ℬ F with z = (x, ẋ, ξ). It is linear and time-invariant, so it is
discretised exactly for forcing that is linear over each step (first-order hold): one matrix
exponential of the augmented system gives z_{k+1} = Φ z_k + Γ₀ F_k + Γ₁ F_{k+1}, exact for
the wave force's own samples and with an error O(ω² dt²) for its curvature between them. The
actuators are the nonlinear part (deflection and rate limits, servo lag): their state is
advanced once per step from the command, and their force enters held over the step (zero-order
hold) — the choice a digital ride-control system makes anyway. The step itself is
:class:`~seakeep.sim.cummins.CumminsStep` (one matrix–vector product of (2n + m) rows).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from seakeep.errors import ComputationError, InputError
from seakeep.sim.actuators import ActuatorSet
from seakeep.sim.cummins import CumminsStep
from seakeep.sim.forcing import wave_forcing

__all__ = ["Discretised", "discretise", "continuous_system", "Simulator"]


@dataclass(frozen=True)
class Discretised:
    """Φ, Γ₀ (force at the step's start), Γ₁ (at its end), the continuous 𝒜 and ℬ, and the
    index slices of x, ẋ and ξ in the state."""

    phi: np.ndarray
    gamma0: np.ndarray
    gamma1: np.ndarray
    a: np.ndarray
    b: np.ndarray
    dt: float
    n: int
    n_memory: int


def _continuous(vessel, memory: bool = True):
    r = vessel.radiation
    n = len(vessel.dofs)
    mem = r.memory
    m = mem.order if memory else 0
    mt = vessel.mass_matrix + r.added_mass_inf
    minv = np.linalg.inv(mt)
    bd = r.damping_inf + vessel.damping_matrix_extra() + (mem.D if memory else 0.0)
    cs = vessel.stiffness + r.stiffness_inf
    a = np.zeros((2 * n + m, 2 * n + m))
    a[:n, n : 2 * n] = np.eye(n)
    a[n : 2 * n, :n] = -minv @ cs
    a[n : 2 * n, n : 2 * n] = -minv @ bd
    if m:
        a[n : 2 * n, 2 * n :] = -minv @ mem.C
        a[2 * n :, n : 2 * n] = mem.B
        a[2 * n :, :n] = mem.E
        a[2 * n :, 2 * n :] = mem.A
    b = np.zeros((2 * n + m, n))
    b[n : 2 * n] = minv
    return a, b, n, m


def continuous_system(vessel, *, memory: bool = True):
    """The continuous 𝒜 (2n + m square) and ℬ (forces in) of z' = 𝒜 z + ℬ F, z = (x, ẋ, ξ)."""
    a, b, _, _ = _continuous(vessel, memory)
    return a, b


def discretise(vessel, dt: float, *, memory: bool = True) -> Discretised:
    """Exact first-order-hold discretisation of the vessel's linear system at step ``dt`` [s]."""
    if not (math.isfinite(dt) and dt > 0):
        raise InputError(f"dt must be > 0 s; got {dt!r}.")
    a, b, n, m = _continuous(vessel, memory)
    ns, ni = a.shape[0], b.shape[1]
    big = np.zeros((ns + 2 * ni, ns + 2 * ni))
    big[:ns, :ns] = a * dt
    big[:ns, ns : ns + ni] = b * dt
    big[ns : ns + ni, ns + ni :] = np.eye(ni)
    e = expm(big)
    phi, g0, g1 = e[:ns, :ns], e[:ns, ns : ns + ni], e[:ns, ns + ni :]
    return Discretised(phi=phi, gamma0=g0 - g1, gamma1=g1, a=a, b=b, dt=float(dt), n=n, n_memory=m)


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
        self.disc = discretise(vessel, dt, memory=memory)
        self.kernel = CumminsStep.from_discretised(self.disc)
        self.realization = realization
        self.forcing = wave_forcing(vessel, realization)
        self.actuators = ActuatorSet.of(vessel)
        self._dt = float(dt)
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
    def reset(self, *, position=None, velocity=None, time: float = 0.0):
        """Start at rest (or at the given position and velocity), memory empty, actuators at 0."""
        d = self.disc
        self.time = float(time)
        self.z = np.zeros(d.phi.shape[0])
        if position is not None:
            self.z[: d.n] = np.asarray(position, float)
        if velocity is not None:
            self.z[d.n : 2 * d.n] = np.asarray(velocity, float)
        self._act = self.actuators.initial()
        self._force = self.forcing.at(self.time) + self.actuators.force(self._act)
        return self.state

    @property
    def act_states(self) -> list:
        """The actuators' deflections, one array per actuator."""
        return self.actuators.split(self._act)

    @property
    def state(self) -> dict:
        """Time, position, velocity, acceleration (n,), actuator states and forces."""
        n = self.disc.n
        f = self._force
        return {
            "time": self.time,
            "position": self.z[:n].copy(),
            "velocity": self.z[n : 2 * n].copy(),
            "acceleration": self.kernel.acceleration(self.z, f),
            "actuators": [np.array(s, copy=True) for s in self.act_states],
            "force": f.copy(),
        }

    def step(self, commands=None) -> dict:
        """Advance one step with the actuator ``commands`` (one array per actuator, or None)."""
        t1 = self.time + self._dt
        new = self.actuators.advance(self._act, commands, self._dt)
        f_act0 = self.actuators.force(self._act)  # held over the step (zero-order hold)
        fw1 = self.forcing.at(t1)
        z = self.kernel.step(self.z, self._force, fw1 + f_act0)
        if not np.all(np.isfinite(z)):
            n = self.disc.n
            bad = int(np.flatnonzero(~np.isfinite(z[:n]))[0]) if not np.all(np.isfinite(z[:n])) else 0
            raise ComputationError(
                f"the simulation diverged at t = {t1:.4g} s in {self.vessel.dofs[bad]} "
                "(non-finite state); check the model's stability and the step."
            )
        self.z, self.time, self._act = z, t1, new
        self._force = fw1 + self.actuators.force(self._act)
        return self.state
