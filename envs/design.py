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
from seakeep.errors import InputError, check_option
from seakeep.sim.actuators import ActuatorSet, Servo
from seakeep.sim.comfort import WfFilter
from seakeep.sim.linearize import linearize

linalg = lazy.module("scipy.linalg")

__all__ = [
    "TRIMTAB_OBSERVATION",
    "TRIMTAB_MEASURED",
    "LinearModel",
    "linear_model",
    "Plant",
    "design_plant",
    "weighted_plant",
]


#: The TrimTab-v0 observation as :func:`~seakeep.sim.linearize` output names (the bow at 16 m,
#: the passenger at (10, 0) m): the default ``observation`` of the model-based controllers.
TRIMTAB_OBSERVATION = (
    "heave",
    "pitch",
    "heave_velocity",
    "pitch_velocity",
    "accel_bow",
    "accel_passenger",
    "tab_port_deflection",
    "tab_starboard_deflection",
)
#: The observation's entries the controllers' Kalman filter measures (the bow's acceleration
#: adds nothing the passenger's does not tell a heave-pitch model).
TRIMTAB_MEASURED = tuple(k for k in TRIMTAB_OBSERVATION if k != "accel_bow")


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
    tabs
        The vessel's trim tabs; ``servo`` their servo at ``dt``.
    system
        The named system it was taken from (:func:`seakeep.sim.linearize`, commands in; with
        ``tab_input="increment"`` its servo rows are replaced as described there).
    """

    a: np.ndarray
    b: np.ndarray
    c_acc: np.ndarray
    n: int
    n_memory: int
    m: int
    dt: float
    tabs: object
    servo: Servo
    system: object


def linear_model(vessel, dt: float, *, passenger=(10.0, 0.0), tab_input: str = "command") -> LinearModel:
    """The simulator's own step, with its tabs, as a discrete linear system at ``dt`` [s]:
    :func:`seakeep.sim.linearize` with the tab commands in and the passenger's vertical
    acceleration out.

    State s = (x, ẋ, ξ, δ): motions, velocities, radiation-memory states and tab deflections;
    input u = tab commands [rad]. Exactly the simulator's step (:class:`~seakeep.sim.Simulator`)
    without the limits: the tab force held over the step at δ_k and the servo lag
    δ_{k+1} = δ_k + (u_k − δ_k)(1 − e^{−dt/τ}).

    ``tab_input="increment"``: the input is the deflection's change over the step instead,
    δ_{k+1} = δ_k + v_k — what a controller that plans deflections within the rate limit
    (|v| ≤ δ̇_max dt) uses; the servo gets the command u_k = δ_k + v_k/(1 − e^{−dt/τ}), which its
    lag turns into exactly v_k.
    """
    check_option("tab_input", tab_input, ("command", "increment"))
    acts = ActuatorSet.of(vessel)
    if acts.gain is None:
        raise InputError("linear_model needs actuators whose force is linear in their deflection.")
    sys = linearize(
        vessel, inputs=list(acts.names), outputs=["accel_passenger"], points={"passenger": passenger}, dt=dt
    )
    a, b = np.array(sys.A), np.array(sys.B)
    m = acts.n_inputs
    nz = a.shape[0] - m
    if tab_input == "increment":
        a[nz:, nz:] = np.eye(m)
        b[nz:] = np.eye(m)
    tabs = vessel.actuators[0]
    return LinearModel(
        a=a,
        b=b,
        c_acc=np.array(sys.C[0]),
        n=len(vessel.dofs),
        n_memory=vessel.radiation.memory.order,
        m=m,
        dt=float(dt),
        tabs=tabs,
        servo=tabs.servo(dt),
        system=sys,
    )


@dataclass(frozen=True)
class Plant:
    """The design plant of the LQR and MPC: s_{k+1} = a s_k + b u_k (the waves' force as a
    resonator disturbance), the passenger acceleration c_acc·s, the measurements meas @ s (rows:
    ``measured``, names of :func:`seakeep.sim.linearize` outputs) and the :class:`LinearModel`
    it extends."""

    a: np.ndarray
    b: np.ndarray
    c_acc: np.ndarray
    meas: np.ndarray
    model: LinearModel
    measured: tuple = TRIMTAB_MEASURED


def design_plant(vessel, dt, passenger, *, tab_input, tp, zeta, measured=TRIMTAB_MEASURED, points=None):
    """:func:`linear_model` with the waves' force as a disturbance: per DOF a resonator
    d'' + 2ζω₀ d' + ω₀² d = white noise at the design sea's peak encounter frequency ω₀ (head
    seas, peak period ``tp``), the force F_k = d_k entering as :func:`seakeep.sim.linearize`'s
    wave-force inputs do (the simulator's first-order hold): a :class:`Plant` with state
    (w, δ, d₁, d₁', d₂, d₂'), w = z − Γ₁F. The measurements are the named outputs ``measured``
    (default the TrimTab-v0 observation's, :data:`TRIMTAB_MEASURED`; ``points`` {name: (x, y)}
    for ``accel_<name>`` outputs, the passenger's always given)."""
    md = linear_model(vessel, dt, passenger=passenger, tab_input=tab_input)
    n, m = md.n, md.m
    pts = {"bow": (16.0, 0.0), **dict(points or {}), "passenger": tuple(passenger)}
    outs = ["accel_passenger"] + [k for k in measured if k != "accel_passenger"]
    forces = [f"wave_force_{d.lower()}" for d in vessel.dofs]
    sys = linearize(
        vessel, inputs=list(ActuatorSet.of(vessel).names) + forces, outputs=outs, points=pts, dt=dt
    )
    bf, df = np.array(sys.B[:, m:]), np.array(sys.D[:, m:])
    a, b = md.a, md.b
    ns = a.shape[0]
    w_p = 2 * math.pi / tp
    w0 = w_p + w_p**2 * vessel.forward_speed / 9.81
    res = linalg.expm(np.array([[0.0, 1.0], [-(w0**2), -2 * zeta * w0]]) * dt)
    big = np.zeros((ns + 2 * n, ns + 2 * n))
    big[:ns, :ns] = a
    rows = np.zeros((len(outs), ns + 2 * n))
    rows[:, :ns] = sys.C
    for i in range(n):
        j = ns + 2 * i
        big[j : j + 2, j : j + 2] = res
        big[:ns, j] = bf[:, i]
        rows[:, j] = df[:, i]
    bb = np.vstack([b, np.zeros((2 * n, m))])
    meas = np.array([rows[outs.index(k)] for k in measured])
    return Plant(a=big, b=bb, c_acc=rows[0], meas=meas, model=md, measured=tuple(measured))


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
