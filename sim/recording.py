"""A run's side of the recorder interface: the header, the column blocks, the summary.

:class:`RunLog` hands a run to its sinks (:mod:`seakeep.sim.recorders`): the header at the start,
blocks of :class:`RunColumns` with the derived wave elevation and point accelerations as the run
goes, the summary, ``close`` whatever happens. :func:`~seakeep.sim.simulate` uses it directly;
:class:`StepLog` logs a run driven through the step API (the envs' way) the same way.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import signal
import threading
import time
from dataclasses import dataclass

import numpy as np

import seakeep
from seakeep.conventions import vertical_arms
from seakeep.errors import InputError
from seakeep.sim.comfort import comfort_summary
from seakeep.sim.forcing import sinusoids
from seakeep.sim.recorders.base import RunHeader

__all__ = [
    "point_vertical",
    "default_points",
    "run_attrs",
    "RunColumns",
    "RunLog",
    "StepLog",
    "BLOCK_SECONDS",
    "HANDOFF_WALL",
]

#: a run driven step by step hands its samples to the sinks every HANDOFF_WALL seconds of wall
#: time, or every BLOCK_SECONDS of simulated time if that comes first (a killed run loses at most
#: that much of its log, plus the sinks' open chunks)
HANDOFF_WALL = 1.0
BLOCK_SECONDS = 60.0


def point_vertical(values, dofs, point) -> np.ndarray:
    """Vertical motion (or velocity, acceleration) at a point (x, y) of the vessel from the DOF
    series (T, n): η3 + y η4 − x η5 (small angles; pitch positive bow down), with the arms of
    :func:`seakeep.conventions.vertical_arms`."""
    return np.asarray(values, float) @ vertical_arms(point, dofs)


def default_points(vessel) -> dict:
    """The points a run reports vertical accelerations at by default: the bow at 0.4 L, the origin.
    A vessel without a length (built from another code's data) has no default bow: refused."""
    if not math.isfinite(vessel.length):
        raise InputError(
            "the vessel has no length (it was not built from a seakeep Hull), so there is no default "
            "bow point; give points={'bow': (x, y), ...} [m] in the vessel frame."
        )
    return {"bow": (0.4 * vessel.length, 0.0), "origin": (0.0, 0.0)}


def run_attrs(vessel, *, dt, memory, seed, n_samples, controlled, n_components) -> dict:
    """The attributes of a run's Dataset (and of its logs)."""
    return {
        "units": "SI: m and rad, m/s and rad/s, m/s^2 and rad/s^2, N and N m; actuator deflections in rad",
        "frame": "seakeep vessel frame: x forward, y to port, z up; pitch positive bow down",
        "forward_speed": vessel.forward_speed,
        "dt": float(dt),
        "memory": int(bool(memory)),
        "radiation_theory": vessel.sources.get("radiation", ""),
        "excitation_theory": vessel.sources.get("excitation", ""),
        "seed": -1 if seed is None else int(seed),
        "n_samples": int(n_samples),
        "controlled": int(bool(controlled)),
        "n_components": int(n_components),
    }


@dataclass(frozen=True)
class RunColumns:
    """A run's columns: ``time`` (T,), ``position``, ``velocity``, ``acceleration``, ``force``
    (T, n), ``actuator`` and ``command`` (T, m) — buffers a run fills as it goes."""

    time: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    force: np.ndarray
    actuator: np.ndarray
    command: np.ndarray

    @classmethod
    def empty(cls, time, n: int, m: int) -> "RunColumns":
        """Zeros for a run of ``time`` (T,) samples, n DOFs and m actuator inputs."""
        nt = time.size
        return cls(time, *(np.zeros((nt, n)) for _ in range(4)), np.zeros((nt, m)), np.zeros((nt, m)))


def _config(vessel, sea, attrs, duration, n_components) -> dict:
    """The run's configuration as the logs keep it (JSON-ready)."""
    sea_d = (
        None
        if sea is None
        else {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in dataclasses.asdict(sea).items()
        }
    )
    return {
        "seakeep": seakeep.__version__,
        "vessel": dict(vessel.build_args),
        "sea": sea_d,
        "duration": float(duration) if math.isfinite(duration) else None,
        "n_components": int(n_components),
        **attrs,
    }


@contextlib.contextmanager
def whole_blocks():
    """Hold a Ctrl-C (SIGINT) that arrives while a block is handed to the sinks until every sink
    has it, then act on it (KeyboardInterrupt, or the handler that was set): an interrupted run's
    sinks hold the same samples. Outside the main thread it does nothing (signals go there)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    held = []
    previous = signal.signal(signal.SIGINT, lambda sig, frame: held.append(frame))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if held:
            if callable(previous) and previous is not signal.default_int_handler:
                previous(signal.SIGINT, held[0])
            else:
                raise KeyboardInterrupt


class RunLog:
    """The run's side of the recorder interface (see the module notes).

    Parameters
    ----------
    recorders
        The sinks; none: every call is a no-op.
    vessel, realization, points, names, attrs
        The vessel, the waves (or None), {name: (x, y)} [m], the actuator inputs' names and the
        run's attributes (:func:`run_attrs`).
    sea, duration, n_components, notes, reward_terms
        The run's configuration for the header (``notes``: warnings raised setting it up;
        ``reward_terms``: the names of an env's reward columns).
    """

    def __init__(
        self,
        recorders,
        vessel,
        realization,
        points,
        names,
        attrs,
        *,
        sea,
        duration,
        n_components,
        notes=(),
        reward_terms=(),
    ):
        self.recorders = tuple(recorders)
        #: most samples a block handed to the sinks holds: :data:`BLOCK_SECONDS` of simulated time
        self.block = max(1, int(round(BLOCK_SECONDS / attrs["dt"])))
        self._handed = time.monotonic()
        self.vessel, self.realization, self.points = vessel, realization, points
        self._started = []
        self.eta = None
        self._amps = None if realization is None else realization.complex_amplitudes()[None, :, None]
        self._dt = float(attrs["dt"])
        if not self.recorders:
            return
        header = RunHeader(
            dofs=tuple(vessel.dofs),
            actuator_inputs=tuple(names),
            points={k: (float(v[0]), float(v[1])) for k, v in points.items()},
            dt=attrs["dt"],
            attrs=attrs,
            config=_config(vessel, sea, attrs, duration, n_components),
            notes=notes,
            mesh=vessel.hull.mesh() if vessel.hull is not None else None,
            wave_field=None if realization is None else realization.surface_patch,
            reward_terms=tuple(reward_terms),
        )
        try:
            for r in self.recorders:
                self._started.append(r)  # closed even if its own start fails half-way
                r.start(header)
        except BaseException:
            self.close()
            raise

    def due(self, n: int) -> bool:
        """Whether ``n`` samples held since the last hand-off go to the sinks now: a full block
        (rounded up to 64 samples when asked every 64), or :data:`HANDOFF_WALL` seconds of wall
        time since then (looked at every 64 samples)."""
        if not self.recorders:
            return False
        return n >= self.block or (n % 64 == 0 and time.monotonic() - self._handed >= HANDOFF_WALL)

    def elevation(self, t) -> np.ndarray:
        """η at the origin on the run's consecutive samples ``t`` [s]: Re Σ a e^{i(ω_e t + φ)} by
        :func:`~seakeep.sim.forcing.sinusoids` on fixed blocks of 256 samples counted from t = 0,
        so that a sample's value does not depend on how the run was cut into hand-offs."""
        rz = self.realization
        if rz is None:
            return np.zeros(t.size)
        dt, size = self._dt, 256
        g0 = int(round(t[0] / dt))
        first, last = g0 // size, (g0 + t.size - 1) // size
        parts = [
            sinusoids(rz.encounter_omega, self._amps, t0=m * size * dt, dt=dt, nt=size)[0, :, 0]
            for m in range(first, last + 1)
        ]
        return np.concatenate(parts)[g0 - first * size : g0 - first * size + t.size]

    def vertical(self, acc) -> np.ndarray:
        """Vertical accelerations (T, P) at the log's points of the DOF accelerations (T, n)."""
        return np.stack([point_vertical(acc, self.vessel.dofs, p) for p in self.points.values()], axis=1)

    def write(self, cols: RunColumns, k0: int, k1: int, reward=None, *, eta=None) -> None:
        """Hand samples k0 … k1 − 1 to the sinks; fills ``self.eta`` there (the run's elevation,
        computed once, or the given ``eta`` of those samples)."""
        if not self.recorders or k1 <= k0:
            return
        self._handed = time.monotonic()
        sl = slice(k0, k1)
        t = cols.time
        if self.eta is None:
            self.eta = np.full(t.size, np.nan)
        if eta is None:
            eta = self.elevation(t[sl])
        self.eta[sl] = eta
        block = {
            "time": t[sl],
            "position": cols.position[sl],
            "velocity": cols.velocity[sl],
            "acceleration": cols.acceleration[sl],
            "force": cols.force[sl],
            "wave_elevation": eta,
            "actuator": cols.actuator[sl],
            "command": cols.command[sl],
            "vertical_acceleration": self.vertical(cols.acceleration[sl]),
        }
        if reward is not None:
            block["reward"] = reward[sl]
        with whole_blocks():
            for r in self.recorders:
                r.write(block)

    def finish(self, summary: dict) -> None:
        """Hand the summary (``msi``, ``msdv`` per point) to the sinks."""
        for r in self._started:
            r.finish(summary)

    def close(self) -> None:
        """Close every sink, each on its own (one failing does not leave the others open)."""
        first = None
        for r in self._started:
            try:
                r.close()
            except Exception as err:  # noqa: BLE001 — re-raised below, after the others are closed
                first = first or err
        self._started = []
        if first is not None:
            raise first


class StepLog:
    """Log a run driven through the step API (:class:`~seakeep.sim.Simulator`, as the envs do).

    Parameters
    ----------
    simulator
        The :class:`~seakeep.sim.Simulator` being stepped (or anything with its ``vessel``,
        ``realization`` and ``disc.dt``, ``disc.n_memory``).
    recorders
        The sinks (:class:`~seakeep.sim.McapRecorder`, :class:`~seakeep.sim.RerunRecorder`).
    points
        {name: (x, y)} [m] for vertical accelerations (default: bow at 0.4 L, origin).
    sea, seed, n_components
        What the realization was drawn from (written into the log's configuration, so that a
        replay can rebuild it).
    reward_terms
        Names of the reward columns given to :meth:`add` (an env's reward and its terms).

    Call :meth:`add` with each state (and the command then applied), and :meth:`close` at the
    end (or use it as a context manager: an exception closes the files with what was logged).
    """

    def __init__(
        self,
        simulator,
        recorders,
        *,
        points=None,
        sea=None,
        seed=None,
        n_components: int = 0,
        reward_terms=(),
    ):
        v = simulator.vessel
        self._dt = float(simulator.disc.dt)
        self._pts = points if points is not None else default_points(v)
        names = [nm for a in v.actuators for nm in a.names]
        attrs = run_attrs(
            v,
            dt=self._dt,
            memory=simulator.disc.n_memory > 0,
            seed=seed,
            n_samples=-1,
            controlled=True,
            n_components=n_components,
        )
        self._terms = tuple(reward_terms)
        self._log = RunLog(
            recorders,
            v,
            simulator.realization,
            self._pts,
            names,
            attrs,
            sea=sea,
            duration=float("nan"),
            n_components=n_components,
            reward_terms=self._terms,
        )
        self._rows = []
        self._rewards = []
        self._vacc = []
        self._n_act = len(names)

    def add(self, state, command=None, reward=None) -> None:
        """One sample: a :attr:`Simulator.state`, the command given for the step after it, and
        the reward terms (in ``reward_terms`` order; NaN where not given)."""
        cmd = (
            np.zeros(self._n_act)
            if command is None
            else np.concatenate([np.atleast_1d(np.asarray(c, float)) for c in command])
        )
        act = np.concatenate(state["actuators"]) if self._n_act else np.zeros(0)
        self._rows.append(
            (
                state["time"],
                state["position"],
                state["velocity"],
                state["acceleration"],
                state["force"],
                act,
                cmd,
            )
        )
        if self._terms:
            self._rewards.append(
                np.full(len(self._terms), np.nan)
                if reward is None
                else np.asarray(reward, float).reshape(len(self._terms))
            )
        if self._log.due(len(self._rows)):
            self._flush()

    def _flush(self) -> None:
        if not self._rows:
            return
        t, pos, vel, acc, force, act, cmd = (np.array(c, float) for c in zip(*self._rows))
        rew = np.array(self._rewards, float) if self._terms else None
        self._rows, self._rewards = [], []
        k = t.size
        self._log.eta = None
        cols = RunColumns(t, pos, vel, acc, force, act.reshape(k, -1), cmd.reshape(k, -1))
        self._log.write(cols, 0, k, reward=rew)
        self._vacc.append(self._log.vertical(acc))

    def close(self, *, complete: bool = True) -> None:
        """Hand over the rest; with ``complete`` the summary (MSI, MSDV of what was logged) too."""
        try:
            self._flush()
            if complete and self._vacc:
                self._log.finish(comfort_summary(np.concatenate(self._vacc), self._dt).as_dict())
        finally:
            self._log.close()

    def __enter__(self):
        return self

    def __exit__(self, kind, value, tb):
        self.close(complete=kind is None)
        return False
