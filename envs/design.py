"""The linear models the model-based ride controllers are designed on.

- :func:`linear_model` — the simulator's own step with its tabs as a discrete linear system;
- :func:`design_plant` — that model with the waves' force as a resonator disturbance (the LQR's
  and the MPC's plant, with the measurements of the env's observation);
- :func:`weighted_plant` — a plant with the ISO 2631-1 Wf filter on its passenger acceleration
  (the env's reward term).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.conventions import vertical_arms
from seakeep.errors import InputError, check_option
from seakeep.sim.actuators import ActuatorSet, Servo
from seakeep.sim.comfort import WfFilter
from seakeep.sim.cummins import discretise

linalg = lazy.module("scipy.linalg")

__all__ = ["LinearModel", "linear_model", "passenger_arms", "Plant", "design_plant", "weighted_plant"]


@dataclass(frozen=True)
class LinearModel:
    """The simulator's step as a discrete linear system (:func:`linear_model`).

    Attributes
    ----------
    a, b
        s_{k+1} = a s_k + b u_k, s = (x, ẋ, ξ, δ).
    c_acc
        (ns,): the passenger's vertical acceleration a_k = c_acc·s_k (waves aside).
    n, n_memory, m
        DOFs, memory states and tab inputs.
    dt
        Step [s].
    memory
        (Am, Bm): the discrete memory filter ξ_{k+1} = Am ξ + Bm (x, ẋ) (ZOH).
    tabs
        The vessel's trim tabs; ``servo`` their servo at ``dt``.
    """

    a: np.ndarray
    b: np.ndarray
    c_acc: np.ndarray
    n: int
    n_memory: int
    m: int
    dt: float
    memory: tuple
    tabs: object
    servo: Servo


def linear_model(vessel, dt: float, *, passenger=(10.0, 0.0), tab_input: str = "command") -> LinearModel:
    """The simulator's own step, with its tabs, as a discrete linear system at ``dt`` [s].

    State s = (x, ẋ, ξ, δ): motions, velocities, radiation-memory states and tab deflections;
    input u = tab commands [rad]. Exactly the simulator's step (:class:`~seakeep.sim.Simulator`)
    without the limits: the tab force held over the step at δ_k, z_{k+1} = Φ z_k + (Γ₀ + Γ₁) G δ_k
    (+ the waves' share, unknown to the controller), and the servo lag
    δ_{k+1} = δ_k + (u_k − δ_k)(1 − e^{−dt/τ}). ``c_acc`` (ns,) gives the passenger's vertical
    acceleration a_k = c_acc·s_k (waves aside); ``memory`` the discrete memory filter
    ξ_{k+1} = Am ξ + Bm (x, ẋ) (ZOH), which rebuilds the unmeasured memory states.

    ``tab_input="increment"``: the input is the deflection's change over the step instead,
    δ_{k+1} = δ_k + v_k — what a controller that plans deflections within the rate limit
    (|v| ≤ δ̇_max dt) uses; the servo gets the command u_k = δ_k + v_k/(1 − e^{−dt/τ}), which its
    lag turns into exactly v_k.
    """
    check_option("tab_input", tab_input, ("command", "increment"))
    d = discretise(vessel, dt)
    n = len(vessel.dofs)
    tabs = vessel.actuators[0]
    gain = ActuatorSet.of(vessel).gain  # (m, n): F = δ @ gain
    if gain is None:
        raise InputError("linear_model needs actuators whose force is linear in their deflection.")
    nz, m = d.phi.shape[0], gain.shape[0]
    servo = tabs.servo(dt)
    lag = servo.lag
    a = np.zeros((nz + m, nz + m))
    a[:nz, :nz] = d.phi
    a[:nz, nz:] = (d.gamma0 + d.gamma1) @ gain.T
    b = np.zeros((nz + m, m))
    if tab_input == "increment":
        a[nz:, nz:] = np.eye(m)
        b[nz:] = np.eye(m)
    else:
        a[nz:, nz:] = (1.0 - lag) * np.eye(m)
        b[nz:] = lag * np.eye(m)
    rows = passenger_arms(vessel, passenger)
    c_acc = np.concatenate([rows @ d.a[n : 2 * n], rows @ d.b[n : 2 * n] @ gain.T])
    mem_a, mem_b = d.a[2 * n :, 2 * n :], d.a[2 * n :, : 2 * n]
    k = mem_a.shape[0]
    blk = np.zeros((k + 2 * n, k + 2 * n))
    blk[:k, :k], blk[:k, k:] = mem_a * dt, mem_b * dt
    em = linalg.expm(blk)
    return LinearModel(
        a=a,
        b=b,
        c_acc=c_acc,
        n=n,
        n_memory=k,
        m=m,
        dt=float(dt),
        memory=(em[:k, :k], em[:k, k:]),
        tabs=tabs,
        servo=servo,
    )


def passenger_arms(vessel, passenger) -> np.ndarray:
    """The arms (n,) of the passenger's vertical motion in heave and pitch (the design's model: the
    controllers are designed on the heave-pitch vessel)."""
    arms = vertical_arms(passenger, vessel.dofs)
    return np.where([d in ("Heave", "Pitch") for d in vessel.dofs], arms, 0.0)


@dataclass(frozen=True)
class Plant:
    """The design plant of the LQR and MPC: s_{k+1} = a s_k + b u_k (the waves' force as a
    resonator disturbance), the passenger acceleration c_acc·s, the measurements meas @ s and
    the :class:`LinearModel` it extends."""

    a: np.ndarray
    b: np.ndarray
    c_acc: np.ndarray
    meas: np.ndarray
    model: LinearModel


def design_plant(vessel, dt, passenger, *, tab_input, tp, zeta):
    """:func:`linear_model` with the waves' force as a disturbance: per DOF a resonator
    d'' + 2ζω₀ d' + ω₀² d = white noise at the design sea's peak encounter frequency ω₀ (head
    seas, peak period ``tp``), its force held over the step as the tabs' is: a :class:`Plant`
    with state (x, ẋ, ξ, δ, d₁, d₁', d₂, d₂'); the measurements are the observation's x, ẋ,
    passenger acceleration and δ."""
    md = linear_model(vessel, dt, passenger=passenger, tab_input=tab_input)
    d = discretise(vessel, dt)
    n = md.n
    a, b = md.a, md.b
    ns, nz = a.shape[0], d.phi.shape[0]
    w_p = 2 * math.pi / tp
    w0 = w_p + w_p**2 * vessel.forward_speed / 9.81
    res = linalg.expm(np.array([[0.0, 1.0], [-(w0**2), -2 * zeta * w0]]) * dt)
    big = np.zeros((ns + 2 * n, ns + 2 * n))
    big[:ns, :ns] = a
    gsum = d.gamma0 + d.gamma1
    rows = passenger_arms(vessel, passenger)
    c_acc = np.concatenate([md.c_acc, np.zeros(2 * n)])
    for i in range(n):
        j = ns + 2 * i
        big[j : j + 2, j : j + 2] = res
        big[:nz, j] = gsum[:, i]
        c_acc[j] = rows @ d.b[n : 2 * n][:, i]
    bb = np.vstack([b, np.zeros((2 * n, md.m))])
    meas = np.zeros((2 * n + 1 + md.m, ns + 2 * n))
    meas[: 2 * n, : 2 * n] = np.eye(2 * n)
    meas[2 * n] = c_acc
    meas[2 * n + 1 :, nz : nz + md.m] = np.eye(md.m)
    return Plant(a=big, b=bb, c_acc=c_acc, meas=meas, model=md)


def weighted_plant(a, b, c, dt):
    """The plant with the Wf filter on its output a = c·s appended: (A, B, c_w) with
    a_w = c_w·(s, w) — the env's reward term, so the design minimises what the env scores."""
    wf = WfFilter(dt, 1)
    aw, bw, cw, dw = wf.a, wf.b, wf.c, wf.d
    ns, nw = a.shape[0], aw.shape[0]
    a2 = np.zeros((ns + nw, ns + nw))
    a2[:ns, :ns], a2[ns:, :ns], a2[ns:, ns:] = a, np.outer(bw, c), aw
    b2 = np.vstack([b, np.zeros((nw, b.shape[1]))])
    return a2, b2, np.concatenate([dw * c, cw]), wf
