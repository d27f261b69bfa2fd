"""Reference ride controllers for ``seakeep/TrimTab-v0`` — and for :func:`seakeep.sim.simulate`.

Each controller maps the env's observation to its action (``controller(obs) -> action`` in
[−1, 1]², ``reset()`` between episodes) and, through :meth:`Controller.for_simulate`, a
:attr:`Simulator.state` to tab commands [rad].

- :class:`Passive` — tabs held at the bias (the action 0): the baseline.
- :class:`PitchRatePID` — both tabs on the pitch rate (tabs up when the bow goes down).
- :class:`LQR` — state feedback designed on the vessel's linear model (:func:`linear_model`:
  the simulator's own step with the radiation memory and the tabs' servo lag), minimising the
  Wf-weighted passenger acceleration² plus ρ × the commands', on a steady-state Kalman estimate
  of the state with the waves' force as a resonator disturbance (LQG).
- :class:`MPC` — the same plant, estimator and cost over a horizon as a condensed QP (casadi,
  DAQP), planning the deflections within their range and rate limits; the solve time is kept
  (``solve_times``).
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.linalg import expm, solve_discrete_are

from seakeep.errors import InputError

__all__ = ["linear_model", "Controller", "Passive", "PitchRatePID", "LQR", "MPC", "CONTROLLERS"]


def linear_model(vessel, dt: float, *, passenger=(10.0, 0.0), tab_input: str = "command") -> dict:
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
    from seakeep.sim.batch import BatchSimulator
    from seakeep.sim.integrate import discretise

    d = discretise(vessel, dt)
    n = len(vessel.dofs)
    tabs = vessel.actuators[0]
    gain = BatchSimulator(vessel, dt, 1, n_components=0)._gain  # (m, n): F = δ @ gain
    if gain is None:
        raise InputError("linear_model needs actuators whose force is linear in their deflection.")
    nz, m = d.phi.shape[0], gain.shape[0]
    lag = 1.0 - math.exp(-dt / tabs.time_constant)
    a = np.zeros((nz + m, nz + m))
    a[:nz, :nz] = d.phi
    a[:nz, nz:] = (d.gamma0 + d.gamma1) @ gain.T
    b = np.zeros((nz + m, m))
    if tab_input == "increment":
        a[nz:, nz:] = np.eye(m)
        b[nz:] = np.eye(m)
    elif tab_input == "command":
        a[nz:, nz:] = (1.0 - lag) * np.eye(m)
        b[nz:] = lag * np.eye(m)
    else:
        raise InputError(f"tab_input must be 'command' or 'increment'; got {tab_input!r}.")
    rows = np.zeros(n)
    for name, arm in (("Heave", 1.0), ("Pitch", -float(passenger[0]))):
        if name in vessel.dofs:
            rows[vessel.dofs.index(name)] = arm
    c_acc = np.concatenate([rows @ d.a[n:2 * n], rows @ d.b[n:2 * n] @ gain.T])
    mem_a, mem_b = d.a[2 * n:, 2 * n:], d.a[2 * n:, :2 * n]
    k = mem_a.shape[0]
    blk = np.zeros((k + 2 * n, k + 2 * n))
    blk[:k, :k], blk[:k, k:] = mem_a * dt, mem_b * dt
    em = expm(blk)
    return {"A": a, "B": b, "c_acc": c_acc, "n": n, "n_memory": k, "m": m, "dt": float(dt),
            "memory": (em[:k, :k], em[:k, k:]), "tabs": tabs, "lag": lag}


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

        def control(state):
            x, v, acc = state["position"], state["velocity"], state["acceleration"]
            roll_acc = acc[ir] * self.passenger[1] if ir is not None else 0.0
            extra = [x[ir], v[ir]] if ir is not None else []
            obs = np.array([x[ih], x[ip], v[ih], v[ip], acc[ih] - bow * acc[ip],
                            acc[ih] - self.passenger[0] * acc[ip] + roll_acc, *np.concatenate(state["actuators"]),
                            *extra], np.float32)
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
        self._int = float(np.clip(self._int + q * self.dt, -1.0 / max(self.ki, 1e-9), 1.0 / max(self.ki, 1e-9)))
        dq = 0.0 if self._last is None else (q - self._last) / self.dt
        self._last = q
        u = -(self.kp * q + self.ki * self._int + self.kd * dq)
        return np.full(2, np.clip(u, -1.0, 1.0), np.float32)


def _plant(vessel, dt, passenger, *, tab_input, tp, zeta):
    """:func:`linear_model` with the waves' force as a disturbance: per DOF a resonator
    d'' + 2ζω₀ d' + ω₀² d = white noise at the design sea's peak encounter frequency ω₀ (head
    seas, peak period ``tp``), its force held over the step as the tabs' is. Returns (A, B,
    c_acc, C_meas, model): state (x, ẋ, ξ, δ, d₁, d₁', d₂, d₂'); the measurements are the
    observation's x, ẋ, passenger acceleration and δ."""
    from seakeep.sim.integrate import discretise

    md = linear_model(vessel, dt, passenger=passenger, tab_input=tab_input)
    d = discretise(vessel, dt)
    n = md["n"]
    a, b = md["A"], md["B"]
    ns, nz = a.shape[0], d.phi.shape[0]
    w_p = 2 * math.pi / tp
    w0 = w_p + w_p**2 * vessel.forward_speed / 9.81
    res = expm(np.array([[0.0, 1.0], [-w0**2, -2 * zeta * w0]]) * dt)
    big = np.zeros((ns + 2 * n, ns + 2 * n))
    big[:ns, :ns] = a
    gsum = d.gamma0 + d.gamma1
    rows = np.zeros(n)
    for name, arm in (("Heave", 1.0), ("Pitch", -float(passenger[0]))):
        rows[vessel.dofs.index(name)] = arm
    c_acc = np.concatenate([md["c_acc"], np.zeros(2 * n)])
    for i in range(n):
        j = ns + 2 * i
        big[j:j + 2, j:j + 2] = res
        big[:nz, j] = gsum[:, i]
        c_acc[j] = rows @ d.b[n:2 * n][:, i]
    bb = np.vstack([b, np.zeros((2 * n, md["m"]))])
    meas = np.zeros((2 * n + 1 + md["m"], ns + 2 * n))
    meas[:2 * n, :2 * n] = np.eye(2 * n)
    meas[2 * n] = c_acc
    meas[2 * n + 1:, nz:nz + md["m"]] = np.eye(md["m"])
    return big, bb, c_acc, meas, md


def _weighted(a, b, c, dt):
    """The plant with the Wf filter on its output a = c·s appended: (A, B, c_w) with
    a_w = c_w·(s, w) — the env's reward term, so the design minimises what the env scores."""
    from seakeep.sim.comfort import WfFilter

    wf = WfFilter(dt, 1)
    aw, bw, cw, dw = wf._at.T, wf._b, wf._c, wf._d
    ns, nw = a.shape[0], aw.shape[0]
    a2 = np.zeros((ns + nw, ns + nw))
    a2[:ns, :ns], a2[ns:, :ns], a2[ns:, ns:] = a, np.outer(bw, c), aw
    b2 = np.vstack([b, np.zeros((nw, b.shape[1]))])
    return a2, b2, np.concatenate([dw * c, cw]), wf


class _ModelBased(Controller):
    """Shared by LQR and MPC: the plant with the wave disturbance (:func:`_plant`), the
    equilibrium under the bias, and a steady-state Kalman estimator of the whole state —
    memory states and wave force included — from the measured motions, passenger acceleration
    and tab deflections."""

    def __init__(self, vessel, *, rho: float = 1.0, design_tp: float = 11.0, zeta: float = 0.3,
                 disturbance=(1e5, 1e6), **kw):
        super().__init__(vessel, **kw)
        if tuple(vessel.dofs) != ("Heave", "Pitch"):
            raise InputError(f"the LQR and MPC are designed on the heave-pitch vessel; got dofs {vessel.dofs} (the "
                             "lateral env): use the PID or passive tabs there.")
        self.rho = float(rho)
        a, b, c, meas, md = _plant(vessel, self.dt, self.passenger, tab_input="command", tp=design_tp, zeta=zeta)
        self.model, self.plant = md, (a, b, c, meas)
        self._design = dict(tp=design_tp, zeta=zeta)
        ns, n, m = md["A"].shape[0], md["n"], md["m"]
        self.u_b = np.full(m, self.bias)
        self.s_b = np.zeros(a.shape[0])
        self.s_b[:ns] = np.linalg.solve(np.eye(ns) - md["A"], md["B"] @ self.u_b)
        q = np.zeros_like(a)
        q[:ns, :ns] = 1e-10 * np.eye(ns)
        for i in range(n):
            q[ns + 2 * i + 1, ns + 2 * i + 1] = float(disturbance[i]) ** 2 * self.dt
        r = np.diag([1e-6] * (2 * n) + [1e-4] + [1e-8] * m)  # m and rad; m/s, rad/s; m/s²; rad
        p = solve_discrete_are(a.T, meas.T, q, r)
        self._gain_kf = p @ meas.T @ np.linalg.inv(meas @ p @ meas.T + r)
        self.reset()

    def reset(self) -> None:
        self._xh = self.s_b.copy()
        self._u = self.u_b.copy()
        if hasattr(self, "_wf"):
            self._wf.reset()

    def _estimate(self, obs) -> np.ndarray:
        """The state estimate after the measurement ``obs`` (then advanced by the command given)."""
        a, b, _, meas = self.plant
        y = np.array([obs[0], obs[1], obs[2], obs[3], obs[5], obs[6], obs[7]], float)
        self._xh = self._xh + self._gain_kf @ (y - meas @ self._xh)
        return self._xh

    def _commit(self, u) -> np.ndarray:
        a, b, _, _ = self.plant
        u = np.clip(np.asarray(u, float), 0.0, self.model["tabs"].max_deflection)
        self._xh = a @ self._xh + b @ u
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
        a, b, c, _ = self.plant
        a2, b2, cw, self._wf = _weighted(a, b, c, self.dt)
        q = np.outer(cw, cw) + 1e-12 * np.eye(cw.size)
        r = self.rho * np.eye(self.model["m"])
        p = solve_discrete_are(a2, b2, q, r)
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

    def __init__(self, vessel, *, horizon: int = 50, rho: float = 1.0, rho_rate: float = 1e-3,
                 solver: str = "daqp", **kw):
        import casadi as ca

        super().__init__(vessel, rho=rho, **kw)
        a0, b0, c0, _, inc = _plant(vessel, self.dt, self.passenger, tab_input="increment", **self._design)
        a, b, c, self._wf = _weighted(a0, b0, c0, self.dt)
        ns_model, m, h = inc["A"].shape[0], inc["m"], int(horizon)
        ns = a.shape[0]
        self.horizon, self._lag = h, inc["lag"]
        powers = [np.eye(ns)]
        for _ in range(h):
            powers.append(a @ powers[-1])
        phi = np.stack(powers[1:])  # (h, ns, ns): s_k = Φ_k s0 + Γ_k V, k = 1 … h
        gam = np.zeros((h, ns, h * m))
        for k in range(h):
            for j in range(k + 1):
                gam[k, :, j * m:(j + 1) * m] = powers[k - j] @ b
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
        p_term = solve_discrete_are(a, b, q, max(float(rho_rate), 1e-9) * np.eye(m))
        hess = hess + gam[-1].T @ p_term @ gam[-1]
        self._g_term = 2.0 * gam[-1].T @ p_term @ phi[-1]
        self._h, self._a_con = 2.0 * hess, delta
        tabs = inc["tabs"]
        self._dmax, self._rate = tabs.max_deflection, tabs.rate_limit * self.dt
        self._db = self.s_b[d_idx]
        opts = {"printLevel": "none"} if solver == "qpoases" else {}
        self._solver = ca.conic("mpc", solver, {"h": ca.DM(self._h).sparsity(), "a": ca.DM(self._a_con).sparsity()},
                                opts)
        self.solve_times = []
        self._warm = np.zeros(h * m)

    def __call__(self, obs) -> np.ndarray:
        m, h = self.model["m"], self.horizon
        xh = self._estimate(obs)
        s0 = np.concatenate([xh - self.s_b, self._filtered(obs)])  # deviations from the equilibrium at the bias
        free_d = self._delta_phi @ s0  # δ_k − δ_b with no change planned
        g = 2.0 * self._c_rows.T @ (self._c_phi @ s0) + self._hd.T @ free_d + self._g_term @ s0
        db = np.tile(self._db, h)
        t0 = time.perf_counter()
        sol = self._solver(h=self._h, g=g, a=self._a_con, lba=-db - free_d, uba=self._dmax - db - free_d,
                           lbx=-self._rate, ubx=self._rate, x0=self._warm)
        self.solve_times.append(time.perf_counter() - t0)
        v = np.asarray(sol["x"]).ravel()
        self._warm = np.concatenate([v[m:], np.zeros(m)])
        d0 = np.asarray(obs[6:8], float)
        return self._commit(d0 + v[:m] / self._lag)


CONTROLLERS = {"passive": Passive, "pid": PitchRatePID, "lqr": LQR, "mpc": MPC}
