"""``seakeep/TrimTab-v0``: trim-tab ride control of the built-in fast vessel in head seas.

The env is a thin adapter over the simulator's batched step API
(:class:`seakeep.sim.batch.BatchSimulator`); the single env and the vector env
(:mod:`seakeep.envs.vector`) share one core (:class:`RideCore`), so that copy i of a vector
env is the single env with the same seed, step for step.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from seakeep.errors import ComputationError, InputError

__all__ = ["TrimTabEnv", "RideCore", "default_env_vessel", "HEADINGS_DEG"]

#: the headings the env's vessel carries excitation for [deg] (β = 180° head seas)
HEADINGS_DEG = (150.0, 165.0, 180.0, 195.0, 210.0)
G = 9.81


#: the five DOFs of the lateral variant, and its course keeping period [s] (docs/validation.md §6)
LATERAL_DOFS = ("Sway", "Heave", "Roll", "Pitch", "Yaw")
COURSE_KEEPING = 8.0


def default_env_vessel(*, fn: float = 0.57, theory: str = "2.5d-linear", lateral: bool = False):
    """The built-in 40 m vessel for the env: heave and pitch (or, ``lateral``, all five DOFs with
    the 8 s course keeping the lateral system needs), trim tabs, excitation at
    :data:`HEADINGS_DEG` (cached on disk after the first build)."""
    from seakeep.sim import default_vessel

    kw = dict(dofs=LATERAL_DOFS, course_keeping=COURSE_KEEPING) if lateral else {}
    return default_vessel(forward_speed=fn * math.sqrt(G * 40.0), theory=theory,
                          headings=tuple(math.radians(h) for h in HEADINGS_DEG), **kw)


class RideCore:
    """N vessels in N seas with the env's observation, reward and termination (batched).

    Parameters are those of :class:`TrimTabEnv`; ``n`` the number of copies.
    """

    def __init__(self, n, *, vessel=None, fn=0.57, theory="2.5d-linear", lateral=False, dt=0.05, hs_range=(1.5, 3.0),
                 tp_range=(10.0, 12.0), heading_range_deg=(165.0, 195.0), n_components=100, preview=(),
                 passenger=(10.0, 0.0), bow=(16.0, 0.0), rate_penalty=0.01, max_pitch_deg=20.0,
                 max_roll_deg=30.0):
        from seakeep.sim.batch import BatchSimulator
        from seakeep.sim.comfort import RunningMSI, WfFilter

        self.vessel = default_env_vessel(fn=fn, theory=theory, lateral=lateral) if vessel is None else vessel
        v = self.vessel
        if not {"Heave", "Pitch"} <= set(v.dofs) or len(v.actuators) != 1 or v.actuators[0].n_inputs != 2:
            raise InputError(f"TrimTab-v0 needs a vessel with heave, pitch and one pair of trim tabs; got dofs {v.dofs} "
                             f"and {len(v.actuators)} actuator(s).")
        nd = len(v.dofs)
        self._ih, self._ip = v.dofs.index("Heave"), v.dofs.index("Pitch")
        self._ir = v.dofs.index("Roll") if "Roll" in v.dofs else None
        self._idx = [self._ih, self._ip, nd + self._ih, nd + self._ip]  # heave, pitch and their rates in z
        if self._ir is not None:
            self._idx_roll = [self._ir, nd + self._ir]
        self.max_roll = math.radians(max_roll_deg)
        for name, (lo, hi) in (("hs_range", hs_range), ("tp_range", tp_range),
                               ("heading_range_deg", heading_range_deg)):
            if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
                raise InputError(f"{name} must be (low, high) with low <= high; got {(lo, hi)!r}.")
        grid = np.degrees(v.hydro["wave_direction"].values)
        if heading_range_deg[0] < grid.min() - 1e-9 or heading_range_deg[1] > grid.max() + 1e-9:
            raise InputError(f"heading_range_deg {heading_range_deg} lies outside the vessel's excitation headings "
                             f"{grid.min():.0f}-{grid.max():.0f} deg.")
        self.n, self.dt = int(n), float(dt)
        self.tabs = v.actuators[0]
        self.hs_range, self.tp_range = tuple(map(float, hs_range)), tuple(map(float, tp_range))
        self.heading_range = tuple(math.radians(h) for h in heading_range_deg)
        self.n_components = int(n_components)
        self.preview = tuple(float(p) for p in preview)
        self.passenger, self.bow = tuple(map(float, passenger)), tuple(map(float, bow))
        self.rate_penalty, self.max_pitch = float(rate_penalty), math.radians(max_pitch_deg)
        self.sim = BatchSimulator(v, self.dt, self.n, n_components=self.n_components)
        self.wf = WfFilter(self.dt, self.n)
        self.msi = RunningMSI(self.dt, self.n)
        self.bias = 0.5 * self.tabs.max_deflection
        self.realizations = [None] * self.n
        self.seas = [None] * self.n
        roll = [math.pi / 2, 10.0] if self._ir is not None else []
        hi = np.array([20.0, math.pi / 2, 50.0, 10.0, 200.0, 200.0] + [self.tabs.max_deflection] * 2 + roll
                      + [50.0] * len(self.preview), np.float32)
        lo = -hi.copy()
        lo[6:8] = 0.0
        self.observation_space = spaces.Box(lo, hi, dtype=np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)

    # -- seas ----------------------------------------------------------------------------------
    def draw(self, i, rng, options=None):
        """A sea state and a realization for copy i from ``rng``; ``options`` may fix hs, tp,
        heading (deg)."""
        from seakeep.sim import Sea
        from seakeep.sim.simulate import _realize

        o = options or {}
        hs = float(o["hs"]) if "hs" in o else float(rng.uniform(*self.hs_range))
        tp = float(o["tp"]) if "tp" in o else float(rng.uniform(*self.tp_range))
        beta = math.radians(float(o["heading"])) if "heading" in o else float(rng.uniform(*self.heading_range))
        sea = Sea.jonswap(hs=hs, tp=tp, direction=beta)
        rz = _realize(self.vessel, sea, rng=rng, n_components=self.n_components)
        self.sim.set_waves(i, rz)
        self.realizations[i], self.seas[i] = rz, {"hs": hs, "tp": tp, "heading": math.degrees(beta)}

    def reset(self, idx):
        self.sim.reset(idx)
        self.wf.reset(idx)
        self.msi.reset(idx)
        self._m1 = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]  # one copy's running MSI sums (see step_one)
        self._acc_one = None

    # -- step ----------------------------------------------------------------------------------
    def command(self, action) -> np.ndarray:
        """Tab commands [rad] (N, 2) of actions in [−1, 1]: bias ± half the range."""
        a = np.clip(np.asarray(action, float).reshape(self.n, 2), -1.0, 1.0)
        return self.bias + a * self.bias

    def step(self, action):
        """Advance all copies; returns reward (N,), terminated (N,), terms dict of (N,)."""
        before = self.sim.act.copy()
        diverged = self.sim.step(self.command(action), on_divergence="freeze")  # the others go on
        rate = (self.sim.act - before) / self.dt
        a_p = self._vertical(self.passenger)
        a_w = self.wf.step(a_p)
        self.msi.update(a_p)
        accel = -(a_w**2)
        rate_term = -self.rate_penalty * np.sum((rate / self.tabs.rate_limit) ** 2, axis=1)
        pitch = self.sim.position[:, self._ip]
        terminated = diverged | ~np.isfinite(pitch) | (np.abs(pitch) > self.max_pitch)
        if self._ir is not None:
            roll = self.sim.position[:, self._ir]
            terminated |= ~np.isfinite(roll) | (np.abs(roll) > self.max_roll)
        return accel + rate_term, terminated, {"accel_term": accel, "rate_term": rate_term, "a_w": a_w,
                                               "msi": self.msi.value()}

    # -- one copy, fast: the single env's step (the same arithmetic as step/observe) ----------
    def _fuse_one(self):
        d = self.sim.disc
        n = d.n
        rows_a, rows_f = d.a[n:2 * n], d.b[n:2 * n]
        pts = np.zeros((2, n))  # heave − x pitch + y roll at the bow and the passenger
        for k, (x, y) in enumerate((self.bow, self.passenger)):
            pts[k, self._ih], pts[k, self._ip] = 1.0, -x
            if self._ir is not None:
                pts[k, self._ir] = y
        wf = self.wf
        self._one = (pts @ rows_a, pts @ rows_f, wf._at.T.copy(), wf._b, wf._c, wf._d,
                     self.observation_space.low.astype(float), self.observation_space.high.astype(float))
        self._lo_list = self.observation_space.low.astype(float).tolist()
        self._hi_list = self.observation_space.high.astype(float).tolist()

    def step_one(self, action):
        """:meth:`step` for the single env: (reward, terminated, info) as floats."""
        if getattr(self, "_one", None) is None:
            self._fuse_one()
        acc_z, acc_f, aw, bw, cw, dw, _, _ = self._one
        s = self.sim
        a = action
        cmd = (self.bias + min(max(float(a[0]), -1.0), 1.0) * self.bias,
               self.bias + min(max(float(a[1]), -1.0), 1.0) * self.bias)
        d0, d1 = float(s.act[0, 0]), float(s.act[0, 1])
        diverged = False
        try:
            s.step_one(cmd)
        except ComputationError:
            diverged = True
        accs = acc_z @ s.z[0] + acc_f @ s._f_now[0]
        self._acc_one = accs
        a_p = float(accs[1])
        w = self.wf.state[0]
        a_w = float(cw @ w) + dw * a_p
        self.wf.state[0] = aw @ w + bw * a_p
        m = self._m1
        if m[0] > 0:
            m[4] += (a_p - m[5]) ** 2
        m[0] += 1.0
        m[1] += a_p
        m[2] += a_p * a_p
        m[3] += abs(a_p)
        m[5] = a_p
        msi = self.msi._scalar(m[0], m[1], m[2], m[3], m[4])
        r0 = (float(s.act[0, 0]) - d0) / self.dt / self.tabs.rate_limit
        r1 = (float(s.act[0, 1]) - d1) / self.dt / self.tabs.rate_limit
        accel = -a_w * a_w
        rate_term = -self.rate_penalty * (r0 * r0 + r1 * r1)
        pitch = float(s.z[0, self._ip])
        terminated = diverged or not math.isfinite(pitch) or abs(pitch) > self.max_pitch
        if self._ir is not None:
            roll = float(s.z[0, self._ir])
            terminated = terminated or not math.isfinite(roll) or abs(roll) > self.max_roll
        return accel + rate_term, terminated, {"accel_term": accel, "rate_term": rate_term, "a_w": a_w, "msi": msi}

    def observe_one(self) -> np.ndarray:
        """:meth:`observe` for the single env."""
        if getattr(self, "_one", None) is None:
            self._fuse_one()
        acc_z, acc_f, *_, lo, hi = self._one
        s = self.sim
        z = s.z[0]
        accs = self._acc_one if self._acc_one is not None else acc_z @ z + acc_f @ s._f_now[0]
        i = self._idx
        vals = [float(z[i[0]]), float(z[i[1]]), float(z[i[2]]), float(z[i[3]]), float(accs[0]), float(accs[1]),
                float(s.act[0, 0]), float(s.act[0, 1])]
        if self._ir is not None:
            vals += [float(z[self._idx_roll[0]]), float(z[self._idx_roll[1]])]
        if self.preview:
            rz = self.realizations[0]
            vals += list(rz.elevation(s.time[0], np.array(self.preview), 0.0)) if rz is not None else [0.0] * len(self.preview)
        if any(not (a <= v <= b) for v, a, b in zip(vals, self._lo_list, self._hi_list)):  # out of bounds or NaN
            vals = [min(max(v, a), b) if v == v else 0.0 for v, a, b in zip(vals, self._lo_list, self._hi_list)]
        return np.array(vals, np.float32)

    def _vertical(self, point) -> np.ndarray:
        acc = self.sim.acceleration
        out = acc[:, self._ih] - point[0] * acc[:, self._ip]
        return out + point[1] * acc[:, self._ir] if self._ir is not None else out

    def observe(self) -> np.ndarray:
        s = self.sim
        ih, ip = self._ih, self._ip
        cols = [s.position[:, ih], s.position[:, ip], s.velocity[:, ih], s.velocity[:, ip],
                self._vertical(self.bow), self._vertical(self.passenger), s.act[:, 0], s.act[:, 1]]
        if self._ir is not None:
            cols += [s.position[:, self._ir], s.velocity[:, self._ir]]
        if self.preview:
            x = np.array(self.preview)
            eta = np.zeros((self.n, x.size))
            for i, rz in enumerate(self.realizations):
                if rz is not None:
                    eta[i] = rz.elevation(s.time[i], x, 0.0)
            cols += list(eta.T)
        obs = np.nan_to_num(np.stack(cols, axis=1), nan=0.0)  # a diverged copy: bounded and finite
        return np.clip(obs, self.observation_space.low, self.observation_space.high).astype(np.float32)


class TrimTabEnv(gym.Env):
    """Trim-tab ride control of a 40 m fast craft in head seas (``seakeep/TrimTab-v0``).

    The vessel is seakeep's built-in craft (the seed paper's model × 20) at Fn 0.57 (11.3 m/s),
    heave and pitch with linear 2.5D radiation and STF excitation, Cummins equation with the
    radiation memory, a pair of Savitsky–Brown trim tabs (0 … 15°, 20°/s, 0.1 s servo lag).
    Each step is ``dt`` = 0.05 s of simulated time (20 Hz control).

    Action space
    ------------
    ``Box(-1, 1, (2,), float32)``: port and starboard tab commands. a ↦ δ_cmd = 7.5° + a·7.5°
    (0 … 15°, the bias half the range); the servo's lag and rate limit act on the command.

    Observation space
    -----------------
    ``Box(float32)``, 8 (+ 2 with ``lateral``, + len(preview)) values:

    =====  ========================================  ==========  ==================
    index  observation                               unit        bound
    =====  ========================================  ==========  ==================
    0      heave (up positive)                       m           ±20
    1      pitch (bow down positive)                 rad         ±π/2
    2      heave rate                                m/s         ±50
    3      pitch rate                                rad/s       ±10
    4      vertical acceleration at the bow (16 m)   m/s²        ±200
    5      vertical acceleration at the passenger    m/s²        ±200
    6, 7   port, starboard tab deflection            rad         0 … 0.262
    8, 9   roll, roll rate (``lateral=True`` only)    rad, rad/s  ±π/2, ±10
    …      wave elevation at ``preview`` x [m]       m           ±50
    =====  ========================================  ==========  ==================

    Reward
    ------
    r = −a_w² − ``rate_penalty`` Σ (δ̇ / δ̇_max)², with a_w the ISO 2631-1 Wf-weighted vertical
    acceleration at the passenger point [m/s²] (an online filter) and δ̇ the tab rates. ``info``
    holds ``accel_term``, ``rate_term``, ``a_w``, the running ``msi`` [%] at the passenger point
    (O'Hanlon & McCauley, 2 h) and the episode's sea (``hs``, ``tp``, ``heading`` [deg]).

    Starting state and episode
    --------------------------
    At rest in calm-water trim, tabs at 0. ``reset`` draws Hs ∈ ``hs_range`` [m] (1.5 … 3),
    Tp ∈ ``tp_range`` [s] (10 … 12), heading ∈ ``heading_range_deg`` (165 … 195°) and a JONSWAP
    realization (γ 3.3, ``n_components`` = 100) from ``self.np_random``; ``options={"hs": …,
    "tp": …, "heading": …}`` fixes them. ``terminated`` on physical failure only (|pitch| >
    ``max_pitch_deg`` = 20°, or a non-finite state); truncation at 2400 steps (120 s) by the
    registration.

    Arguments
    ---------
    ``fn`` (0.57), ``theory`` ("2.5d-linear" or "stf"), ``lateral`` (all five DOFs — sway, roll
    and yaw with the 8 s course keeping, roll observed, |roll| > 30° terminates; the tabs'
    differential deflection acts on roll), ``dt``, the ranges above, ``preview``
    (x positions [m] of wave-elevation preview, e.g. ``(20.0, 30.0)`` ahead of the origin),
    ``passenger`` ((10, 0) m: the forward cabin), ``rate_penalty`` (0.01), ``render_mode``
    ("rgb_array": a side view of hull, waves and tabs, drawn without a GUI), ``vessel`` (a
    ready :class:`~seakeep.sim.VesselModel`).

    Version History
    ---------------
    * v0: initial version.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(self, *, render_mode=None, **kwargs):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise InputError(f"render_mode must be one of {self.metadata['render_modes']} or None; got {render_mode!r}.")
        self.core = RideCore(1, **kwargs)
        self.observation_space = self.core.observation_space
        self.action_space = self.core.action_space
        self.render_mode = render_mode
        self.metadata = dict(self.metadata, render_fps=int(round(1.0 / self.core.dt)))

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.core.draw(0, self.np_random, options)
        self.core.reset([0])
        return self.core.observe_one(), {**self.core.seas[0], "msi": 0.0}

    def step(self, action):
        reward, terminated, info = self.core.step_one(action)
        info.update(self.core.seas[0])
        return self.core.observe_one(), reward, terminated, False, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        from seakeep.envs.render import side_view

        return side_view(self.core, 0)
