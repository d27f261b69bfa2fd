"""The core of ``seakeep/TrimTab-v0``: N vessels in N seas with the env's observation, reward and
termination, batched (:class:`RideCore`); the single env (:mod:`seakeep.envs.trimtab`) is its
copy 0, stepped with plain floats, the vector env (:mod:`seakeep.envs.vector`) all of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from seakeep.conventions import vertical_arms
from seakeep.errors import ComputationError, InputError
from seakeep.sim import Sea, default_vessel, realize
from seakeep.sim.batch import BatchSimulator
from seakeep.sim.comfort import RecordMSI, RunningMSI, WfFilter

__all__ = ["RideCore", "default_env_vessel", "HEADINGS_DEG", "LATERAL_DOFS", "COURSE_KEEPING"]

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
    kw = dict(dofs=LATERAL_DOFS, course_keeping=COURSE_KEEPING) if lateral else {}
    return default_vessel(
        forward_speed=fn * math.sqrt(G * 40.0),
        theory=theory,
        headings=tuple(math.radians(h) for h in HEADINGS_DEG),
        **kw,
    )


@dataclass(frozen=True)
class _Maps:
    """What the single env's step reads, as plain floats: the observation's bounds."""

    low: list
    high: list


class RideCore:
    """N vessels in N seas with the env's observation, reward and termination (batched).

    Parameters are those of :class:`~seakeep.envs.TrimTabEnv`; ``n`` the number of copies.
    """

    def __init__(
        self,
        n,
        *,
        vessel=None,
        fn=0.57,
        theory="2.5d-linear",
        lateral=False,
        dt=0.05,
        hs_range=(1.5, 3.0),
        tp_range=(10.0, 12.0),
        heading_range_deg=(165.0, 195.0),
        n_components=100,
        preview=(),
        passenger=(10.0, 0.0),
        bow=(16.0, 0.0),
        rate_penalty=0.01,
        max_pitch_deg=20.0,
        max_roll_deg=30.0,
    ):
        self.vessel = default_env_vessel(fn=fn, theory=theory, lateral=lateral) if vessel is None else vessel
        v = self.vessel
        _check(v, hs_range=hs_range, tp_range=tp_range, heading_range_deg=heading_range_deg)
        nd = len(v.dofs)
        self._ih, self._ip = v.dofs.index("Heave"), v.dofs.index("Pitch")
        self._ir = v.dofs.index("Roll") if "Roll" in v.dofs else None
        self._idx = [self._ih, self._ip, nd + self._ih, nd + self._ip]  # heave, pitch and their rates in z
        if self._ir is not None:
            self._idx_roll = [self._ir, nd + self._ir]
        self.max_roll = math.radians(max_roll_deg)
        self.n, self.dt = int(n), float(dt)
        self.tabs = v.actuators[0]
        self.hs_range, self.tp_range = tuple(map(float, hs_range)), tuple(map(float, tp_range))
        self.heading_range = tuple(math.radians(h) for h in heading_range_deg)
        self.n_components = int(n_components)
        self.preview = tuple(float(p) for p in preview)
        self.passenger, self.bow = tuple(map(float, passenger)), tuple(map(float, bow))
        # the arms of the vertical motion at the bow and the passenger, (n, 2)
        self._arms = np.stack(
            [vertical_arms(self.bow, v.dofs), vertical_arms(self.passenger, v.dofs)], axis=1
        )
        self.rate_penalty, self.max_pitch = float(rate_penalty), math.radians(max_pitch_deg)
        self.sim = BatchSimulator(v, self.dt, self.n, n_components=self.n_components, point_arms=self._arms)
        self.wf = WfFilter(self.dt, self.n)
        self.msi = RunningMSI(self.dt, self.n)
        self.msi_one = RecordMSI(self.dt)  # copy 0's running MSI in plain floats (see step_one)
        self.bias = 0.5 * self.tabs.max_deflection
        self.realizations = [None] * self.n
        self.seas = [None] * self.n
        #: (N, 3): each copy's hs [m], tp [s], heading [deg] (the infos' columns, vectorised)
        self.sea_table = np.full((self.n, 3), np.nan)
        self.observation_space, self.action_space = _spaces(
            self.tabs, roll=self._ir is not None, n_preview=len(self.preview)
        )
        self._one = None
        self._one_state = None
        self._points_at = self.sim.layout.out_points.start  # the bow's and passenger's ẍ in the outputs

    # -- seas ----------------------------------------------------------------------------------
    def draw(self, i, rng, options=None):
        """A sea state and a realization for copy i from ``rng``; ``options`` may fix hs, tp,
        heading (deg)."""
        o = options or {}
        hs = float(o["hs"]) if "hs" in o else float(rng.uniform(*self.hs_range))
        tp = float(o["tp"]) if "tp" in o else float(rng.uniform(*self.tp_range))
        beta = (
            math.radians(float(o["heading"])) if "heading" in o else float(rng.uniform(*self.heading_range))
        )
        sea = Sea.jonswap(hs=hs, tp=tp, direction=beta)
        rz = realize(self.vessel, sea, rng=rng, n_components=self.n_components)
        self.sim.set_waves(i, rz)
        self.realizations[i], self.seas[i] = rz, {"hs": hs, "tp": tp, "heading": math.degrees(beta)}
        self.sea_table[i] = (hs, tp, math.degrees(beta))

    def reset(self, idx):
        self.sim.reset(idx)
        self.wf.reset(idx)
        self.msi.reset(idx)
        self.msi_one.reset()
        self._one_state = None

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
        a_p = self._vertical()[:, 1]
        a_w = self.wf.step(a_p)
        self.msi.update(a_p)
        accel = -(a_w**2)
        rate_term = -self.rate_penalty * np.sum((rate / self.tabs.rate_limit) ** 2, axis=1)
        pitch = self.sim.position[:, self._ip]
        terminated = diverged | ~np.isfinite(pitch) | (np.abs(pitch) > self.max_pitch)
        if self._ir is not None:
            roll = self.sim.position[:, self._ir]
            terminated |= ~np.isfinite(roll) | (np.abs(roll) > self.max_roll)
        return (
            accel + rate_term,
            terminated,
            {"accel_term": accel, "rate_term": rate_term, "a_w": a_w, "msi": self.msi.value()},
        )

    # -- one copy, fast: the single env's step (the same arithmetic as step/observe) ----------
    def _maps(self) -> _Maps:
        if self._one is None:
            self._one = _Maps(
                low=self.observation_space.low.astype(float).tolist(),
                high=self.observation_space.high.astype(float).tolist(),
            )
        return self._one

    def step_one(self, action):
        """:meth:`step` for the single env: (reward, terminated, info) as floats."""
        s = self.sim
        a0, a1 = float(action[0]), float(action[1])
        cmd = [
            self.bias + (-1.0 if a0 < -1.0 else (1.0 if a0 > 1.0 else a0)) * self.bias,
            self.bias + (-1.0 if a1 < -1.0 else (1.0 if a1 > 1.0 else a1)) * self.bias,
        ]
        d0, d1 = self._last_one()[1]
        diverged = False
        try:
            s.step(cmd)
        except ComputationError:
            diverged = True
        self._one_state = None
        out, act, acc_bow, a_p = self._last_one()
        a_w = self.wf.step_one(a_p)
        self.msi_one.update(a_p)
        scale = 1.0 / (self.dt * self.tabs.rate_limit)
        r0, r1 = (act[0] - d0) * scale, (act[1] - d1) * scale
        accel = -a_w * a_w
        rate_term = -self.rate_penalty * (r0 * r0 + r1 * r1)
        pitch = out[self._ip]
        terminated = diverged or not math.isfinite(pitch) or abs(pitch) > self.max_pitch
        if self._ir is not None:
            roll = out[self._ir]
            terminated = terminated or not math.isfinite(roll) or abs(roll) > self.max_roll
        return (
            accel + rate_term,
            terminated,
            {"accel_term": accel, "rate_term": rate_term, "a_w": a_w, "msi": self.msi_one.value()},
        )

    def _last_one(self) -> tuple:
        """Copy 0's outputs (z, F, ẍ) and deflections as lists of floats, and the vertical
        accelerations at the bow and the passenger — read once a step."""
        if self._one_state is None:
            out = self.sim.outputs[0].tolist()
            p = self._points_at
            self._one_state = (out, self.sim.act[0].tolist(), out[p], out[p + 1])
        return self._one_state

    def observe_one(self) -> np.ndarray:
        """:meth:`observe` for the single env."""
        maps = self._maps()
        out, act, acc_bow, acc_p = self._last_one()
        i = self._idx
        vals = [out[i[0]], out[i[1]], out[i[2]], out[i[3]], acc_bow, acc_p, act[0], act[1]]
        if self._ir is not None:
            vals += [out[self._idx_roll[0]], out[self._idx_roll[1]]]
        if self.preview:
            rz = self.realizations[0]
            vals += (
                list(rz.elevation(self.sim.time_of(0), np.array(self.preview), 0.0))
                if rz is not None
                else [0.0] * len(self.preview)
            )
        if any(not (a <= v <= b) for v, a, b in zip(vals, maps.low, maps.high)):  # out of bounds or NaN
            vals = [min(max(v, a), b) if v == v else 0.0 for v, a, b in zip(vals, maps.low, maps.high)]
        return np.array(vals, np.float32)

    def _vertical(self) -> np.ndarray:
        """Vertical accelerations (N, 2) at the bow and the passenger."""
        return self.sim.point_acceleration

    def observe(self) -> np.ndarray:
        s = self.sim
        ih, ip = self._ih, self._ip
        acc = self._vertical()
        cols = [
            s.position[:, ih],
            s.position[:, ip],
            s.velocity[:, ih],
            s.velocity[:, ip],
            acc[:, 0],
            acc[:, 1],
            s.act[:, 0],
            s.act[:, 1],
        ]
        if self._ir is not None:
            cols += [s.position[:, self._ir], s.velocity[:, self._ir]]
        if self.preview:
            x = np.array(self.preview)
            eta, t = np.zeros((self.n, x.size)), s.time
            for i, rz in enumerate(self.realizations):
                if rz is not None:
                    eta[i] = rz.elevation(t[i], x, 0.0)
            cols += list(eta.T)
        obs = np.nan_to_num(np.stack(cols, axis=1), nan=0.0)  # a diverged copy: bounded and finite
        return np.clip(obs, self.observation_space.low, self.observation_space.high).astype(np.float32)


def _check(v, *, hs_range, tp_range, heading_range_deg) -> None:
    """The env's vessel (heave, pitch, one pair of tabs) and its sea ranges, or InputError."""
    if not {"Heave", "Pitch"} <= set(v.dofs) or len(v.actuators) != 1 or v.actuators[0].n_inputs != 2:
        raise InputError(
            f"TrimTab-v0 needs a vessel with heave, pitch and one pair of trim tabs; got dofs {v.dofs} "
            f"and {len(v.actuators)} actuator(s)."
        )
    for name, (lo, hi) in (
        ("hs_range", hs_range),
        ("tp_range", tp_range),
        ("heading_range_deg", heading_range_deg),
    ):
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise InputError(f"{name} must be (low, high) with low <= high; got {(lo, hi)!r}.")
    grid = np.degrees(v.hydro["wave_direction"].values)
    if heading_range_deg[0] < grid.min() - 1e-9 or heading_range_deg[1] > grid.max() + 1e-9:
        raise InputError(
            f"heading_range_deg {heading_range_deg} lies outside the vessel's excitation headings "
            f"{grid.min():.0f}-{grid.max():.0f} deg."
        )


def _spaces(tabs, *, roll: bool, n_preview: int) -> tuple:
    """(observation space, action space) of the env (the table in :class:`TrimTabEnv`)."""
    hi = np.array(
        [20.0, math.pi / 2, 50.0, 10.0, 200.0, 200.0]
        + [tabs.max_deflection] * 2
        + ([math.pi / 2, 10.0] if roll else [])
        + [50.0] * n_preview,
        np.float32,
    )
    lo = -hi.copy()
    lo[6:8] = 0.0
    return spaces.Box(lo, hi, dtype=np.float32), spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
