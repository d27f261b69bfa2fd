"""The Cummins equation in the time domain: one linear state vector, exact discretisation.

    (M + A∞) ẍ + (B∞ + B_v) ẋ + (C + C∞) x + μ = F_wave(t) + F_act(t),
    ξ' = A_m ξ + B_m ẋ + E_m x,   μ = C_m ξ + D_m ẋ      (the radiation memory, seakeep.retardation)

is written z' = 𝒜 z + ℬ F with z = (x, ẋ, ξ). It is linear and time-invariant, so it is
discretised exactly for forcing that is linear over each step (first-order hold): one matrix
exponential of the augmented system gives z_{k+1} = Φ z_k + Γ₀ F_k + Γ₁ F_{k+1}, exact for
the wave force's own samples and with an error O(ω² dt²) for its curvature between them. The
actuators are the nonlinear part (deflection and rate limits, servo lag): their state is
advanced once per step from the command, and their force enters held over the step (zero-order
hold) — the choice a digital ride-control system makes anyway. Cost per step: one (2n + m)²
matrix–vector product.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from seakeep.errors import ComputationError, InputError

__all__ = ["Discretised", "discretise", "continuous_system", "wave_forcing", "Simulator"]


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
    a[:n, n:2 * n] = np.eye(n)
    a[n:2 * n, :n] = -minv @ cs
    a[n:2 * n, n:2 * n] = -minv @ bd
    if m:
        a[n:2 * n, 2 * n:] = -minv @ mem.C
        a[2 * n:, n:2 * n] = mem.B
        a[2 * n:, :n] = mem.E
        a[2 * n:, 2 * n:] = mem.A
    b = np.zeros((2 * n + m, n))
    b[n:2 * n] = minv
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
    big[:ns, ns:ns + ni] = b * dt
    big[ns:ns + ni, ns + ni:] = np.eye(ni)
    e = expm(big)
    phi, g0, g1 = e[:ns, :ns], e[:ns, ns:ns + ni], e[:ns, ns + ni:]
    return Discretised(phi=phi, gamma0=g0 - g1, gamma1=g1, a=a, b=b, dt=float(dt), n=n, n_memory=m)


def wave_forcing(vessel, realization):
    """Per-component force amplitudes a_j e^{iφ_j} X(ω_j, β_j) (N, n) and signed ω_e,j (N,):
    F_wave(t) = Re Σ_j (…)_j e^{iω_e,j t}, in phase with η at the origin."""
    if realization is None:
        return np.zeros((0, len(vessel.dofs)), complex), np.zeros(0)
    x = vessel.excitation(realization.omega, realization.direction)  # (N, n)
    return x * realization.complex_amplitudes()[:, None], realization.encounter_omega


class Simulator:
    """The step API: ``reset()``, ``step(command)``, ``state``; used by :func:`simulate` and the envs.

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
    """

    def __init__(self, vessel, realization, dt: float, *, memory: bool = True):
        self.vessel = vessel
        self.disc = discretise(vessel, dt, memory=memory)
        self.realization = realization
        self._dt = float(dt)
        self._fx, self._we = wave_forcing(vessel, realization)
        self._rho = float(vessel.hydro["rho"])  # read once: a Dataset lookup per step costs more than the step
        self.reset()

    # -- forcing ---------------------------------------------------------------------------
    def wave_force(self, t) -> np.ndarray:
        """F_wave at times t (T,) → (T, n): Re Σ_j a_j X_j e^{i(ω_e,j t + φ_j)}."""
        t = np.atleast_1d(np.asarray(t, float))
        if self._we.size == 0:
            return np.zeros((t.size, len(self.vessel.dofs)))
        return np.real(np.exp(1j * np.outer(t, self._we)) @ self._fx)

    def actuator_force(self, act_states) -> np.ndarray:
        f = np.zeros(len(self.vessel.dofs))
        for a, s in zip(self.vessel.actuators, act_states):
            f = f + a.force(s, forward_speed=self.vessel.forward_speed, dofs=self.vessel.dofs, rho=self._rho)
        return f

    # -- state -----------------------------------------------------------------------------
    def reset(self, *, position=None, velocity=None, time: float = 0.0):
        """Start at rest (or at the given position and velocity), memory empty, actuators at 0."""
        d = self.disc
        self.time = float(time)
        self.z = np.zeros(d.phi.shape[0])
        if position is not None:
            self.z[:d.n] = np.asarray(position, float)
        if velocity is not None:
            self.z[d.n:2 * d.n] = np.asarray(velocity, float)
        self.act_states = [a.initial_state() for a in self.vessel.actuators]
        self._f_now = self.wave_force(self.time)[0] + self.actuator_force(self.act_states)
        return self.state

    @property
    def state(self) -> dict:
        """Time, position, velocity, acceleration (n,), actuator states and forces."""
        d = self.disc
        f = self._f_now
        acc = d.a[d.n:2 * d.n] @ self.z + d.b[d.n:2 * d.n] @ f
        return {"time": self.time, "position": self.z[:d.n].copy(), "velocity": self.z[d.n:2 * d.n].copy(),
                "acceleration": acc, "actuators": [np.array(s, copy=True) for s in self.act_states],
                "force": f.copy()}

    def step(self, commands=None) -> dict:
        """Advance one step with the actuator ``commands`` (one array per actuator, or None)."""
        d = self.disc
        t1 = self.time + self._dt
        if commands is None:
            commands = [None] * len(self.vessel.actuators)
        new_states = [a.advance(s, c, self._dt) for a, s, c in zip(self.vessel.actuators, self.act_states, commands)]
        f_act0 = self.actuator_force(self.act_states)  # held over the step (zero-order hold)
        fw0 = self._f_now - f_act0
        fw1 = self.wave_force(t1)[0]
        self.z = d.phi @ self.z + d.gamma0 @ (fw0 + f_act0) + d.gamma1 @ (fw1 + f_act0)
        if not np.all(np.isfinite(self.z)):
            bad = int(np.flatnonzero(~np.isfinite(self.z[:d.n]))[0]) if not np.all(np.isfinite(self.z[:d.n])) else 0
            raise ComputationError(f"the simulation diverged at t = {t1:.4g} s in {self.vessel.dofs[bad]} "
                                   "(non-finite state); check the model's stability and the step.")
        self.time = t1
        self.act_states = new_states
        self._f_now = fw1 + self.actuator_force(self.act_states)
        return self.state
