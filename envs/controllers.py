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
import time

import numpy as np

from seakeep import lazy
from seakeep.conventions import vertical_arms
from seakeep.envs.design import LinearModel, Plant, design_plant, linear_model, weighted_plant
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
    (:func:`~seakeep.envs.design.design_plant`), the equilibrium under the bias, and a
    steady-state Kalman estimator of the whole state — memory states and wave force included —
    from the measured motions, passenger acceleration and tab deflections."""

    def __init__(
        self,
        vessel,
        *,
        rho: float = 1.0,
        design_tp: float = 11.0,
        zeta: float = 0.3,
        disturbance=(1e5, 1e6),
        **kw,
    ):
        super().__init__(vessel, **kw)
        if tuple(vessel.dofs) != ("Heave", "Pitch"):
            raise InputError(
                f"the LQR and MPC are designed on the heave-pitch vessel; got dofs {vessel.dofs} (the "
                "lateral env): use the PID or passive tabs there."
            )
        self.rho = float(rho)
        self.plant = design_plant(
            vessel, self.dt, self.passenger, tab_input="command", tp=design_tp, zeta=zeta
        )
        a, meas, md = self.plant.a, self.plant.meas, self.plant.model
        self.model = md
        self._design = dict(tp=design_tp, zeta=zeta)
        ns, n, m = md.a.shape[0], md.n, md.m
        self.u_b = np.full(m, self.bias)
        self.s_b = np.zeros(a.shape[0])
        self.s_b[:ns] = np.linalg.solve(np.eye(ns) - md.a, md.b @ self.u_b)
        q = np.zeros_like(a)
        q[:ns, :ns] = 1e-10 * np.eye(ns)
        for i in range(n):
            q[ns + 2 * i + 1, ns + 2 * i + 1] = float(disturbance[i]) ** 2 * self.dt
        r = np.diag([1e-6] * (2 * n) + [1e-4] + [1e-8] * m)  # m and rad; m/s, rad/s; m/s²; rad
        p = linalg.solve_discrete_are(a.T, meas.T, q, r)
        self._gain_kf = p @ meas.T @ np.linalg.inv(meas @ p @ meas.T + r)
        self.reset()

    def reset(self) -> None:
        self._xh = self.s_b.copy()
        self._u = self.u_b.copy()
        if hasattr(self, "_wf"):
            self._wf.reset()

    def _estimate(self, obs) -> np.ndarray:
        """The state estimate after the measurement ``obs`` (then advanced by the command given)."""
        meas = self.plant.meas
        y = np.array([obs[0], obs[1], obs[2], obs[3], obs[5], obs[6], obs[7]], float)
        self._xh = self._xh + self._gain_kf @ (y - meas @ self._xh)
        return self._xh

    def _commit(self, u) -> np.ndarray:
        u = np.clip(np.asarray(u, float), 0.0, self.model.tabs.max_deflection)
        self._xh = self.plant.a @ self._xh + self.plant.b @ u
        self._u = u
        return self._action(u)

    def _filtered(self, obs) -> np.ndarray:
        w = self._wf.state[0].copy()
        self._wf.step(np.array([float(obs[5])]))
        return w

    def _action(self, u) -> np.ndarray:
        return np.clip((np.asarray(u, float) - self.bias) / self.bias, -1.0, 1.0).astype(np.float32)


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
    """Model-predictive control on the Kalman estimate: over ``horizon`` steps it plans the tab
    deflections' changes v_k (the plant with ``tab_input="increment"``, the wave disturbance
    predicted by its resonator) to minimise Σ a_w² + ρ |δ − δ_b|² + ρ_v |v|² plus the
    infinite-horizon cost-to-go at the end (the DARE's), with |v_k| ≤ δ̇_max dt and
    0 ≤ δ_k ≤ δ_max — the servo's limits, so the plan is what the tabs can do — condensed to a QP
    in v and solved each step by DAQP through casadi (``solver="qpoases"`` works too, but prints
    its licence banner on first use); the command is then δ_0 + v_0/(1 − e^{−dt/τ}).
    ``solve_times`` [s] are kept."""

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
        import casadi as ca

        super().__init__(vessel, rho=rho, **kw)
        plant = design_plant(vessel, self.dt, self.passenger, tab_input="increment", **self._design)
        inc = plant.model
        a, b, c, self._wf = weighted_plant(plant.a, plant.b, plant.c_acc, self.dt)
        ns_model, m, h = inc.a.shape[0], inc.m, int(horizon)
        ns = a.shape[0]
        self.horizon, self._lag = h, inc.servo.lag
        powers = [np.eye(ns)]
        for _ in range(h):
            powers.append(a @ powers[-1])
        phi = np.stack(powers[1:])  # (h, ns, ns): s_k = Φ_k s0 + Γ_k V, k = 1 … h
        gam = np.zeros((h, ns, h * m))
        for k in range(h):
            for j in range(k + 1):
                gam[k, :, j * m : (j + 1) * m] = powers[k - j] @ b
        d_idx = slice(ns_model - m, ns_model)
        c_rows = np.einsum("i,kij->kj", c, gam)
        self._c_phi, self._c_rows = np.einsum("i,kij->kj", c, phi), c_rows
        delta = gam[:, d_idx, :].reshape(h * m, h * m)  # δ_k − δ_b rows (deviations)
        self._delta_phi = phi[:, d_idx, :].reshape(h * m, ns)
        hess = c_rows.T @ c_rows + self.rho * delta.T @ delta + float(rho_rate) * np.eye(h * m)
        self._hd = 2.0 * self.rho * delta
        e_d = np.zeros((m, ns))
        e_d[:, d_idx] = np.eye(m)
        q = np.outer(c, c) + self.rho * e_d.T @ e_d + 1e-12 * np.eye(ns)
        p_term = linalg.solve_discrete_are(a, b, q, max(float(rho_rate), 1e-9) * np.eye(m))
        hess = hess + gam[-1].T @ p_term @ gam[-1]
        self._g_term = 2.0 * gam[-1].T @ p_term @ phi[-1]
        self._h, self._a_con = 2.0 * hess, delta
        self._dmax, self._rate = inc.servo.top, inc.servo.most
        self._db = self.s_b[d_idx]
        opts = {"printLevel": "none"} if solver == "qpoases" else {}
        self._solver = ca.conic(
            "mpc", solver, {"h": ca.DM(self._h).sparsity(), "a": ca.DM(self._a_con).sparsity()}, opts
        )
        self.solve_times = []
        self._warm = np.zeros(h * m)

    @property
    def n_decision(self) -> int:
        """Decision variables of the QP (the horizon × the tab inputs)."""
        return int(self._a_con.shape[1])

    def __call__(self, obs) -> np.ndarray:
        m, h = self.model.m, self.horizon
        xh = self._estimate(obs)
        s0 = np.concatenate(
            [xh - self.s_b, self._filtered(obs)]
        )  # deviations from the equilibrium at the bias
        free_d = self._delta_phi @ s0  # δ_k − δ_b with no change planned
        g = 2.0 * self._c_rows.T @ (self._c_phi @ s0) + self._hd.T @ free_d + self._g_term @ s0
        db = np.tile(self._db, h)
        t0 = time.perf_counter()
        sol = self._solver(
            h=self._h,
            g=g,
            a=self._a_con,
            lba=-db - free_d,
            uba=self._dmax - db - free_d,
            lbx=-self._rate,
            ubx=self._rate,
            x0=self._warm,
        )
        self.solve_times.append(time.perf_counter() - t0)
        v = np.asarray(sol["x"]).ravel()
        self._warm = np.concatenate([v[m:], np.zeros(m)])
        d0 = np.asarray(obs[6:8], float)
        return self._commit(d0 + v[:m] / self._lag)


CONTROLLERS = {"passive": Passive, "pid": PitchRatePID, "lqr": LQR, "mpc": MPC}
