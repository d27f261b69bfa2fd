"""Reference ride controllers for ``seakeep/TrimTab-v0`` — and for :func:`seakeep.sim.simulate`.

Each controller maps the env's observation to its action (``controller(obs) -> action`` in
[−1, 1]², ``reset()`` between episodes) and, through :meth:`Controller.for_simulate`, a
:attr:`Simulator.state` to tab commands [rad].

- :class:`Passive` — tabs held at the bias (the action 0): the baseline.
- :class:`PitchRatePID` — both tabs on the pitch rate (tabs up when the bow goes down).
- :class:`LQR` — state feedback designed on the vessel's linear model
  (:func:`~seakeep.envs.design.linear_model`: the simulator's own step with the radiation memory
  and the tabs' servo lag), minimising the Wf-weighted passenger acceleration² plus ρ × the
  commands', on a steady-state Kalman estimate of the state with the waves' force as a
  resonator disturbance (LQG).
- :class:`MPC` — the same plant, estimator and cost over a horizon as a condensed QP (casadi,
  DAQP), planning the deflections within their range and rate limits; the solve time is kept
  (``solve_times``).
"""

from __future__ import annotations

import math

import numpy as np

from seakeep import lazy
from seakeep.conventions import vertical_arms
from seakeep.envs.design import (
    TRIMTAB_MEASURED,
    TRIMTAB_OBSERVATION,
    LinearModel,
    Plant,
    design_plant,
    linear_model,
    weighted_plant,
)
from seakeep.envs.mpc import LinearMPC
from seakeep.errors import InputError

linalg = lazy.module("scipy.linalg")

__all__ = [
    "linear_model",
    "LinearModel",
    "Plant",
    "Controller",
    "Passive",
    "PitchRatePID",
    "LQR",
    "MPC",
    "CONTROLLERS",
]


class Controller:
    """Base: ``__call__(obs) -> action`` (2,) in [−1, 1]; ``reset()``. The action maps to tab
    commands bias + a·bias with the bias half the deflection range (the env's convention)."""

    name = "controller"

    def __init__(self, vessel=None, *, dt: float = 0.05, passenger=(10.0, 0.0)):
        self.vessel, self.dt, self.passenger = vessel, float(dt), tuple(map(float, passenger))
        self.bias = 0.5 * vessel.actuators[0].max_deflection if vessel is not None else math.radians(7.5)

    def reset(self) -> None:
        pass

    def __call__(self, obs) -> np.ndarray:
        raise NotImplementedError

    def for_simulate(self):
        """``state -> commands`` for :func:`seakeep.sim.simulate` (called every simulator step;
        use the simulator's step equal to the controller's ``dt``): the env's observation built
        from the simulator's state (accelerations at the bow, 0.4 L, and the passenger point)."""
        self.reset()

        bow = 0.4 * self.vessel.length if self.vessel is not None else 16.0
        dofs = tuple(self.vessel.dofs) if self.vessel is not None else ("Heave", "Pitch")
        ih, ip = dofs.index("Heave"), dofs.index("Pitch")
        ir = dofs.index("Roll") if "Roll" in dofs else None
        arms = np.stack(
            [vertical_arms((bow, 0.0), dofs), vertical_arms(self.passenger, dofs)], axis=1
        )  # (n, 2)

        def control(state):
            x, v = state["position"], state["velocity"]
            extra = [x[ir], v[ir]] if ir is not None else []
            obs = np.array(
                [
                    x[ih],
                    x[ip],
                    v[ih],
                    v[ip],
                    *(state["acceleration"] @ arms),
                    *np.concatenate(state["actuators"]),
                    *extra,
                ],
                np.float32,
            )
            a = np.clip(np.asarray(self(obs), float), -1.0, 1.0)
            return [self.bias + a * self.bias]

        return control


class Passive(Controller):
    """Tabs held at the bias (7.5° on the built-in vessel)."""

    name = "passive"

    def __call__(self, obs) -> np.ndarray:
        return np.zeros(2, np.float32)


class PitchRatePID(Controller):
    """u = −(Kp q + Ki ∫q dt + Kd dq/dt) on the pitch rate q [rad/s], both tabs alike (in units
    of the action: 1 = half the tab range); the integral is clipped against wind-up."""

    name = "pid"

    def __init__(self, vessel=None, *, kp: float = 8.0, ki: float = 0.5, kd: float = 0.3, **kw):
        super().__init__(vessel, **kw)
        self.kp, self.ki, self.kd = float(kp), float(ki), float(kd)
        self.reset()

    def reset(self) -> None:
        self._int, self._last = 0.0, None

    def __call__(self, obs) -> np.ndarray:
        q = float(obs[3])
        self._int = float(
            np.clip(self._int + q * self.dt, -1.0 / max(self.ki, 1e-9), 1.0 / max(self.ki, 1e-9))
        )
        dq = 0.0 if self._last is None else (q - self._last) / self.dt
        self._last = q
        u = -(self.kp * q + self.ki * self._int + self.kd * dq)
        return np.full(2, np.clip(u, -1.0, 1.0), np.float32)


class _ModelBased(Controller):
    """Shared by LQR and MPC: the plant with the wave disturbance
    (:func:`~seakeep.envs.design.design_plant`, built from :func:`seakeep.sim.linearize`), the
    equilibrium under the bias, and a steady-state Kalman estimator of the whole state — memory
    states and wave force included — from the measured entries of the observation.

    ``observation``: the observation's entries as :func:`~seakeep.sim.linearize` output names
    (default TrimTab-v0's, :data:`~seakeep.envs.design.TRIMTAB_OBSERVATION`; an entry the linear
    model does not describe may be named None and is not measured); ``measured`` the names the
    filter uses (default :data:`~seakeep.envs.design.TRIMTAB_MEASURED`); ``noise`` their
    measurement noise standard deviations (default by kind: 1e-3 m or rad, 1e-3 m/s or rad/s,
    1e-2 m/s², 1e-4 rad)."""

    def __init__(
        self,
        vessel,
        *,
        rho: float = 1.0,
        design_tp: float = 11.0,
        zeta: float = 0.3,
        disturbance=(1e5, 1e6),
        observation=TRIMTAB_OBSERVATION,
        measured=TRIMTAB_MEASURED,
        noise=None,
        **kw,
    ):
        super().__init__(vessel, **kw)
        if tuple(vessel.dofs) != ("Heave", "Pitch"):
            raise InputError(
                f"the LQR and MPC are designed on the heave-pitch vessel; got dofs {vessel.dofs} (the "
                "lateral env): use the PID or passive tabs there."
            )
        missing = [k for k in measured if k not in observation]
        if missing:
            raise InputError(f"measured {missing} are not in the observation {list(observation)}.")
        self.observation, self.measured = tuple(observation), tuple(measured)
        self._obs_idx = np.array([self.observation.index(k) for k in measured])
        self.rho = float(rho)
        self._design = dict(tp=design_tp, zeta=zeta, measured=self.measured)
        self.plant = design_plant(vessel, self.dt, self.passenger, tab_input="command", **self._design)
        a, meas, md = self.plant.a, self.plant.meas, self.plant.model
        self.model = md
        ns, n, m = md.a.shape[0], md.n, md.m
        self.u_b = np.full(m, self.bias)
        self.s_b = np.zeros(a.shape[0])
        self.s_b[:ns] = np.linalg.solve(np.eye(ns) - md.a, md.b @ self.u_b)
        q = np.zeros_like(a)
        q[:ns, :ns] = 1e-10 * np.eye(ns)
        for i in range(n):
            q[ns + 2 * i + 1, ns + 2 * i + 1] = float(disturbance[i]) ** 2 * self.dt
        sd = [_noise(k) for k in self.measured] if noise is None else list(noise)
        r = np.diag(np.square(np.asarray(sd, float)))
        p = linalg.solve_discrete_are(a.T, meas.T, q, r)
        self._gain_kf = p @ meas.T @ np.linalg.inv(meas @ p @ meas.T + r)
        self._i_acc = self.observation.index("accel_passenger")
        self._i_tabs = [self.observation.index(f"{k}_deflection") for k in md.system.input_labels]
        self.reset()

    def reset(self) -> None:
        self._xh = self.s_b.copy()
        self._u = self.u_b.copy()
        if hasattr(self, "_wf"):
            self._wf.reset()

    def _estimate(self, obs) -> np.ndarray:
        """The state estimate after the measurement ``obs`` (then advanced by the command given)."""
        y = np.asarray(obs, float)[self._obs_idx]
        self._xh = self._xh + self._gain_kf @ (y - self.plant.meas @ self._xh)
        return self._xh

    def _commit(self, u) -> np.ndarray:
        u = np.clip(np.asarray(u, float), 0.0, self.model.tabs.max_deflection)
        self._xh = self.plant.a @ self._xh + self.plant.b @ u
        self._u = u
        return self._action(u)

    def _filtered(self, obs) -> np.ndarray:
        w = self._wf.state[0].copy()
        self._wf.step(np.array([float(obs[self._i_acc])]))
        return w

    def _action(self, u) -> np.ndarray:
        return np.clip((np.asarray(u, float) - self.bias) / self.bias, -1.0, 1.0).astype(np.float32)


def _noise(name: str) -> float:
    """The Kalman filter's measurement noise s.d. of an output, by its kind."""
    if name.startswith("accel_") or name.endswith("_acceleration"):
        return 1e-2
    return 1e-4 if name.endswith("_deflection") else 1e-3


class LQR(_ModelBased):
    """LQR state feedback on the plant with the Wf filter appended, min Σ a_w² + ρ |u − u_b|²
    (a_w the Wf-weighted passenger acceleration [m/s²], u the commands [rad]), on the Kalman
    estimate (an LQG design: the estimator's wave-disturbance states let it counter the waves'
    force it sees building up)."""

    name = "lqr"

    def __init__(self, vessel, *, rho: float = 1.0, **kw):
        super().__init__(vessel, rho=rho, **kw)
        a2, b2, cw, self._wf = weighted_plant(self.plant.a, self.plant.b, self.plant.c_acc, self.dt)
        q = np.outer(cw, cw) + 1e-12 * np.eye(cw.size)
        r = self.rho * np.eye(self.model.m)
        p = linalg.solve_discrete_are(a2, b2, q, r)
        self.K = np.linalg.solve(r + b2.T @ p @ b2, b2.T @ p @ a2)

    def __call__(self, obs) -> np.ndarray:
        xh = self._estimate(obs)
        ds = np.concatenate([xh - self.s_b, self._filtered(obs)])
        return self._commit(self.u_b - self.K @ ds)


class MPC(_ModelBased):
    """Model-predictive control on the Kalman estimate: a :class:`~seakeep.envs.mpc.LinearMPC`
    that over ``horizon`` steps plans the tab deflections' changes v_k (the plant with
    ``tab_input="increment"``, the wave disturbance predicted by its resonator) to minimise
    Σ a_w² + ρ |δ − δ_b|² + ρ_v |v|² plus the infinite-horizon cost-to-go at the end, with
    |v_k| ≤ δ̇_max dt and 0 ≤ δ_k ≤ δ_max — the servo's limits, so the plan is what the tabs can
    do — solved each step by DAQP through casadi (``solver="qpoases"`` works too, but prints its
    licence banner on first use); the command is then δ_0 + v_0/(1 − e^{−dt/τ}). The QP's
    matrices are ``mpc.qp`` (:class:`~seakeep.envs.mpc.CondensedQP`); ``solve_times`` [s]."""

    name = "mpc"

    def __init__(
        self,
        vessel,
        *,
        horizon: int = 50,
        rho: float = 1.0,
        rho_rate: float = 1e-3,
        solver: str = "daqp",
        **kw,
    ):
        super().__init__(vessel, rho=rho, **kw)
        plant = design_plant(vessel, self.dt, self.passenger, tab_input="increment", **self._design)
        inc = plant.model
        a, b, c, self._wf = weighted_plant(plant.a, plant.b, plant.c_acc, self.dt)
        ns_model, m = inc.a.shape[0], inc.m
        self._lag = inc.servo.lag
        e_d = np.zeros((m, a.shape[0]))
        e_d[:, ns_model - m : ns_model] = np.eye(m)  # δ − δ_b (deviations)
        db = self.s_b[ns_model - m : ns_model]
        self.controller = LinearMPC(
            a,
            b,
            costs=[(c, 1.0), (e_d, self.rho)],
            horizon=horizon,
            rate_weight=rho_rate,
            constrained=e_d,
            lower=-db,
            upper=inc.servo.top - db,
            input_bound=np.full(m, inc.servo.most),
            solver=solver,
        )
        self.horizon, self.qp, self.solve_times = (
            int(horizon),
            self.controller.qp,
            self.controller.solve_times,
        )

    @property
    def n_decision(self) -> int:
        """Decision variables of the QP (the horizon × the tab inputs)."""
        return int(self.qp.hessian.shape[0])

    def reset(self) -> None:
        super().reset()
        if hasattr(self, "controller"):
            self.controller.reset()

    def __call__(self, obs) -> np.ndarray:
        xh = self._estimate(obs)
        s0 = np.concatenate([xh - self.s_b, self._filtered(obs)])  # deviations from the equilibrium
        v = self.controller.plan(s0)[0]
        d0 = np.asarray(obs, float)[self._i_tabs]
        return self._commit(d0 + v / self._lag)


CONTROLLERS = {"passive": Passive, "pid": PitchRatePID, "lqr": LQR, "mpc": MPC}
