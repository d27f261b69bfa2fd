"""``simulate``: a vessel in a sea for a duration, to an xarray Dataset with fixed dims."""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from scipy.integrate import trapezoid

from seakeep.errors import ComputationError, InputError
from seakeep.sim.integrate import Simulator

__all__ = ["simulate", "simulate_many", "point_vertical", "StepLog"]


def point_vertical(values, dofs, point) -> np.ndarray:
    """Vertical motion (or velocity, acceleration) at a point (x, y) of the vessel from the DOF
    series (T, n): η3 + y η4 − x η5 (small angles; pitch positive bow down)."""
    x, y = float(point[0]), float(point[1])
    out = np.zeros(values.shape[0])
    for name, arm in (("Heave", 1.0), ("Roll", y), ("Pitch", -x)):
        if name in dofs:
            out = out + arm * values[:, list(dofs).index(name)]
    return out


def _bar(progress, total):
    if not progress:
        return None
    from tqdm import tqdm

    return tqdm(total=total, desc="simulate", unit="step", leave=False, mininterval=0.5)


def _open_loop(sim, t, *, progress=False, chunk: int | None = None, amplitudes=None):
    """Position, velocity, acceleration and wave force (R, T, n) and elevation at the origin
    (R, T; zero without ``amplitudes``) of R runs from rest, open loop.

    ``sim`` holds the discretisation; ``t`` (R, T) the times (the same grid for every run); the
    runs' forcings are ``sim._fx`` / ``sim._we`` stacked as (R, N, n) / (R, N) when R > 1. The
    forcing is evaluated in chunks of ``chunk`` steps (memory O(chunk · N · R)). With
    ``amplitudes`` (R, N) — a e^{iφ} of the components — the elevation comes out of the same
    rotations.
    """
    d = sim.disc
    fx = sim._fx if sim._fx.ndim == 3 else sim._fx[None]
    we = sim._we if sim._we.ndim == 2 else sim._we[None]
    r, nt = t.shape
    n, ns = d.n, d.phi.shape[0]
    force = np.zeros((r, nt, n))
    tt = t[0]
    eta = np.zeros((r, nt))
    if chunk is None:
        chunk = int(max(64, min(4000, 2_000_000 // max(1, r * we.shape[1]))))
    shared = r > 1 and we.shape[1] and np.all(we == we[:1])
    if shared:
        # one set of component frequencies for every run: one set of rotations, and the forces
        # of all runs from one matrix product (T, N) @ (N, R n)
        w0 = we[0]
        step0 = np.exp(1j * w0 * (tt[1] - tt[0])) if nt > 1 else np.ones_like(w0, dtype=complex)
        fx_all = fx.transpose(1, 0, 2).reshape(w0.size, r * n)
        big = max(64, min(4000, 4_000_000 // max(1, w0.size)))
        for a in range(0, nt, big):
            b = min(nt, a + big)
            e = np.broadcast_to(step0, (b - a, w0.size)).copy()
            e[0] = np.exp(1j * w0 * tt[a])
            np.cumprod(e, axis=0, out=e)
            force[:, a:b] = (e @ fx_all).real.reshape(b - a, r, n).transpose(1, 0, 2)
            if amplitudes is not None:
                eta[:, a:b] = (e @ amplitudes.T).real.T
    elif we.shape[1]:
        step = np.exp(1j * we * (tt[1] - tt[0])) if nt > 1 else np.ones_like(we, dtype=complex)  # (R, N)
        for a in range(0, nt, chunk):
            b = min(nt, a + chunk)
            # e^{iω t} on the chunk by repeated rotation (a product a step, not an exponential):
            # rounding grows like (steps in a chunk) × 1e-16
            e = np.broadcast_to(step[:, None, :], (r, b - a, we.shape[1])).copy()
            e[:, 0] = np.exp(1j * we * tt[a])
            np.cumprod(e, axis=1, out=e)
            force[:, a:b] = np.matmul(e, fx).real  # (R, T, N) @ (R, N, n)
            if amplitudes is not None:
                eta[:, a:b] = np.einsum("rtj,rj->rt", e, amplitudes).real
    # the recursion, time-major so that each step reads and writes contiguous rows
    ft = np.ascontiguousarray(force.transpose(1, 0, 2))  # (T, R, n)
    g = ft @ d.gamma0.T  # (T, R, ns): Γ₀ F_k
    g[:-1] += ft[1:] @ d.gamma1.T  # + Γ₁ F_{k+1}
    phi_t = d.phi.T
    a_rows = d.a[n:2 * n].T  # (ns, n): the acceleration from the state …
    b_rows = d.b[n:2 * n].T  # … and from the force
    pv = np.zeros((nt, r, 2 * n))
    acc = np.zeros((nt, r, n))
    zk = np.zeros((r, ns))
    tmp = np.empty((r, ns))
    acc[0] = ft[0] @ b_rows
    bar = _bar(progress, nt)
    for k in range(nt - 1):
        np.dot(zk, phi_t, out=tmp)
        np.add(tmp, g[k], out=zk)
        pv[k + 1] = zk[:, :2 * n]
        acc[k + 1] = zk @ a_rows
        if bar is not None and k % 1000 == 0:
            bar.update(min(1000, nt - 1 - k))
    if bar is not None:
        bar.close()
    acc[1:] += ft[1:] @ b_rows
    if not np.all(np.isfinite(zk)):
        raise ComputationError("the simulation diverged (non-finite states); check the model's stability "
                               "(VesselModel.max_growth_rate) and the step.")
    pos = pv[..., :n].transpose(1, 0, 2)
    vel = pv[..., n:].transpose(1, 0, 2)
    acc = acc.transpose(1, 0, 2)
    return pos, vel, acc, force, eta


def _realize(vessel, sea, *, rng=None, seed=None, n_components=200):
    """Draw ``sea`` over the part of its band the vessel's excitation covers; warn (naming the
    share) when more than 1 % of the sea's variance lies outside it."""
    g = float(vessel.hydro["g"])
    if math.isfinite(sea.depth):
        raise InputError(f"the sea has a finite depth ({sea.depth:g} m) but the vessel's hydrodynamics are for deep "
                         "water; the wavenumbers, encounter frequencies and excitation would not match. Use "
                         "depth=math.inf (finite depth in the hydro stage is not there yet).")
    if sea.kind == "regular":
        return sea.realize(forward_speed=vessel.forward_speed, g=g)
    wq = vessel.hydro["wave_omega"].values
    lo, hi = sea.frequency_range()
    a, b = max(lo, wq[0]), min(hi, wq[-1])
    if not a < b:
        raise InputError(f"the sea ({lo:.3g}-{hi:.3g} rad/s) lies outside the vessel's excitation data "
                         f"({wq[0]:.3g}-{wq[-1]:.3g} rad/s); build the vessel with a wave_omega that covers it.")
    if (a, b) != (lo, hi):
        grid = np.linspace(lo, hi, 4000)
        s = sea.spectrum(grid)
        lost = 1 - float(trapezoid(np.where((grid >= a) & (grid <= b), s, 0.0), grid) / trapezoid(s, grid))
        if lost > 0.01:
            import warnings

            from seakeep.errors import SeakeepWarning

            warnings.warn(f"{lost:.1%} of the sea's variance lies outside the vessel's excitation data "
                          f"({wq[0]:.3g}-{wq[-1]:.3g} rad/s) and is left out of the realization (threshold 1 %); "
                          "build the vessel with a wider wave_omega to keep it.", SeakeepWarning, stacklevel=3)
    drange = None
    if sea.spreading is not None:
        bb = vessel.hydro["excitation_force"]["wave_direction"].values
        if bb.size < 2:
            raise InputError("a spread sea needs the vessel's excitation at several headings; build it with "
                             "headings= spanning the spread (e.g. mean ± 90°).")
        drange = (float(bb.min()), float(bb.max()))
        th = np.linspace(-math.pi, math.pi, 20001)
        from seakeep.sim.waves import spreading

        d = spreading(th, s=sea.spreading)
        rel = np.angle(np.exp(1j * (np.array(drange) - sea.direction)))
        inside = (th >= rel.min()) & (th <= rel.max())
        lost_d = 1 - float(trapezoid(np.where(inside, d, 0.0), th))
        if lost_d > 0.01:
            import warnings

            from seakeep.errors import SeakeepWarning

            warnings.warn(f"{lost_d:.1%} of the spreading lies outside the vessel's headings "
                          f"{np.round(np.degrees(bb), 3).tolist()} deg and is left out (threshold 1 %); build the "
                          "vessel with headings that cover the spread.", SeakeepWarning, stacklevel=3)
    return sea.realize(forward_speed=vessel.forward_speed, rng=rng, seed=seed, n_components=n_components, g=g,
                       omega_range=(a, b), direction_range=drange)


def simulate(vessel, sea, *, duration: float, dt: float, seed: int | None = None, rng=None, controller=None,
             recorders=(), points=None, n_components: int = 200, memory: bool = True, progress: bool = False,
             realization=None) -> xr.Dataset:
    """Integrate the Cummins equation of ``vessel`` in ``sea`` for ``duration`` seconds.

    Parameters
    ----------
    vessel
        :class:`~seakeep.sim.VesselModel`.
    sea
        :class:`~seakeep.sim.Sea` (drawn with ``seed``/``rng``), or None for calm water.
    duration, dt
        Length of the record and step [s].
    seed, rng
        The sea's random draw (same seed, same record).
    controller
        ``controller(state) -> commands`` called every step (one array per actuator, radians),
        or None (actuators hold zero).
    recorders
        Logging sinks (:class:`~seakeep.sim.recorders.Recorder`, e.g.
        :class:`~seakeep.sim.McapRecorder`): given the run's header, its columns in blocks and
        its summary, and closed in any case.
    points
        {name: (x, y)} points [m] for vertical accelerations (default: bow at 0.4 L, origin).
    n_components
        Wave components of an irregular sea.
    memory
        Radiation memory on (default) or off (constant A∞, B∞).
    realization
        A ready :class:`~seakeep.sim.waves.WaveRealization` instead of ``sea``.

    Returns
    -------
    xarray.Dataset
        ``position``, ``velocity``, ``acceleration`` on (time, dof); ``wave_elevation`` (time,)
        at the origin; ``force`` (time, dof) wave + actuators; ``actuator`` (time, actuator_input)
        deflections [rad]; ``command`` (time, actuator_input) the controller's output [rad] (zero
        open loop); ``vertical_acceleration`` (time, point); ``msi`` [%] (O'Hanlon &
        McCauley, 2 h) and ``msdv`` [m/s^1.5] (ISO 2631-1) per point, from the record after its
        first tenth (at most 60 s); attributes with units.
    """
    if not (math.isfinite(duration) and duration > 0):
        raise InputError(f"duration must be > 0 s; got {duration!r}.")
    notes = []
    if realization is None and sea is not None:
        import warnings

        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            realization = _realize(vessel, sea, rng=rng, seed=seed, n_components=n_components)
        for w in caught:  # said again to the caller, and kept for the logs
            notes.append(str(w.message))
            warnings.warn(w.message, w.category, stacklevel=2)
    sim = Simulator(vessel, realization, dt, memory=memory)
    nt = int(round(duration / dt)) + 1
    n = len(vessel.dofs)
    n_act = sum(a.n_inputs for a in vessel.actuators)
    act = np.zeros((nt, n_act))
    cmd = np.zeros((nt, n_act))  # the controller's output at each step (held over the step after it)
    t = np.arange(nt) * dt
    pts = points if points is not None else {"bow": (0.4 * vessel.length, 0.0), "origin": (0.0, 0.0)}
    names = [nm for a in vessel.actuators for nm in a.names]
    attrs = _run_attrs(vessel, dt=dt, memory=memory, seed=seed, n_samples=nt, controlled=controller is not None,
                       n_components=n_components)
    log = _Log(recorders, vessel, realization, pts, names, attrs, sea=sea, duration=duration,
               n_components=n_components, notes=tuple(notes))
    try:
        if controller is None:
            # open loop (actuators at rest): the forcing is known in advance, so the recursion is one
            # matrix–vector product a step (see simulate_many for many runs at once)
            pos, vel, acc, force, _ = (a[0] for a in _open_loop(sim, t[None], progress=progress))
            log.columns(t, pos, vel, acc, force, act, cmd, 0, nt)
        else:
            pos, vel, acc, force = (np.zeros((nt, n)) for _ in range(4))
            st = sim.state
            bar = _bar(progress, nt)
            done = filled = 0
            try:
                for k in range(nt):
                    pos[k], vel[k], acc[k], force[k] = st["position"], st["velocity"], st["acceleration"], st["force"]
                    if n_act:
                        act[k] = np.concatenate(st["actuators"])
                    filled = k + 1
                    if k == nt - 1:
                        break
                    u = controller(st)
                    if n_act:
                        cmd[k] = np.concatenate([np.atleast_1d(np.asarray(c, float)) for c in u])
                    if k + 1 - done >= log.block:  # hand a block to the sinks while the run goes on
                        log.columns(t, pos, vel, acc, force, act, cmd, done, k + 1)
                        done = k + 1
                    st = sim.step(u)
                    if bar is not None:
                        bar.update()
            finally:  # also on an exception or Ctrl-C: the sinks get every sample reached
                if bar is not None:
                    bar.close()
                log.columns(t, pos, vel, acc, force, act, cmd, done, filled)
        if log.eta is not None:  # computed block by block for the sinks
            eta = log.eta
        else:
            eta = realization.elevation(t) if realization is not None else np.zeros(nt)
        vacc = np.stack([point_vertical(acc, vessel.dofs, p) for p in pts.values()], axis=1)
        msi_p, msdv_p = _comfort(vacc, dt)
        log.finish({"msi": msi_p, "msdv": msdv_p})
    finally:
        log.close()
    return xr.Dataset(
        {"position": (("time", "dof"), pos), "velocity": (("time", "dof"), vel),
         "acceleration": (("time", "dof"), acc), "force": (("time", "dof"), force),
         "wave_elevation": (("time",), eta), "actuator": (("time", "actuator_input"), act),
         "command": (("time", "actuator_input"), cmd),
         "vertical_acceleration": (("time", "point"), vacc),
         "msi": (("point",), np.array(msi_p)), "msdv": (("point",), np.array(msdv_p))},
        coords={"time": t, "dof": list(vessel.dofs), "actuator_input": names, "point": list(pts),
                "point_x": ("point", [float(p[0]) for p in pts.values()]),
                "point_y": ("point", [float(p[1]) for p in pts.values()])},
        attrs=attrs)


def _run_attrs(vessel, *, dt, memory, seed, n_samples, controlled, n_components) -> dict:
    """The attributes of a run's Dataset (and of its logs)."""
    return {"units": "SI: m and rad, m/s and rad/s, m/s^2 and rad/s^2, N and N m; actuator deflections in rad",
            "frame": "seakeep vessel frame: x forward, y to port, z up; pitch positive bow down",
            "forward_speed": vessel.forward_speed, "dt": float(dt), "memory": int(bool(memory)),
            "radiation_theory": vessel.sources.get("radiation", ""),
            "excitation_theory": vessel.sources.get("excitation", ""),
            "seed": -1 if seed is None else int(seed), "n_samples": int(n_samples),
            "controlled": int(bool(controlled)), "n_components": int(n_components)}


def _comfort(vacc, dt) -> tuple:
    """MSI [%] and MSDV per point (columns of ``vacc``), leaving out the start-up transient (the
    first tenth of the record, at most 60 s)."""
    from seakeep.sim.comfort import msdv, msi

    nt = vacc.shape[0]
    skip = int(round(min(0.1 * (nt - 1) * dt, 60.0) / dt))
    ok = nt - skip >= 8
    return (np.array([msi(vacc[skip:, j], dt) if ok else math.nan for j in range(vacc.shape[1])]),
            np.array([msdv(vacc[skip:, j], dt) if ok else math.nan for j in range(vacc.shape[1])]))


class StepLog:
    """Log a run driven through the step API (:class:`~seakeep.sim.Simulator`, as the envs do).

    Parameters
    ----------
    simulator
        The :class:`~seakeep.sim.Simulator` being stepped.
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

    def __init__(self, simulator, recorders, *, points=None, sea=None, seed=None, n_components: int = 0,
                 reward_terms=()):
        v = simulator.vessel
        self._dt = float(simulator.disc.dt)
        self._pts = points if points is not None else {"bow": (0.4 * v.length, 0.0), "origin": (0.0, 0.0)}
        names = [nm for a in v.actuators for nm in a.names]
        attrs = _run_attrs(v, dt=self._dt, memory=simulator.disc.n_memory > 0, seed=seed, n_samples=-1,
                           controlled=True, n_components=n_components)
        self._terms = tuple(reward_terms)
        self._log = _Log(recorders, v, simulator.realization, self._pts, names, attrs, sea=sea,
                         duration=float("nan"), n_components=n_components, reward_terms=self._terms)
        self._rows = []
        self._rewards = []
        self._vacc = []
        self._n_act = len(names)

    def add(self, state, command=None, reward=None) -> None:
        """One sample: a :attr:`Simulator.state`, the command given for the step after it, and
        the reward terms (in ``reward_terms`` order; NaN where not given)."""
        cmd = (np.zeros(self._n_act) if command is None else
               np.concatenate([np.atleast_1d(np.asarray(c, float)) for c in command]))
        act = np.concatenate(state["actuators"]) if self._n_act else np.zeros(0)
        self._rows.append((state["time"], state["position"], state["velocity"], state["acceleration"],
                           state["force"], act, cmd))
        if self._terms:
            self._rewards.append(np.full(len(self._terms), np.nan) if reward is None else
                                 np.asarray(reward, float).reshape(len(self._terms)))
        if len(self._rows) >= self._log.block:
            self._flush()

    def _flush(self) -> None:
        if not self._rows:
            return
        t, pos, vel, acc, force, act, cmd = (np.array(c, float) for c in zip(*self._rows))
        rew = np.array(self._rewards, float) if self._terms else None
        self._rows, self._rewards = [], []
        k = t.size
        self._log.eta = None
        self._log.columns(t, pos, vel, acc, force, act.reshape(k, -1), cmd.reshape(k, -1), 0, k, reward=rew)
        self._vacc.append(np.stack([point_vertical(acc, self._log.vessel.dofs, p) for p in self._pts.values()], 1))

    def close(self, *, complete: bool = True) -> None:
        """Hand over the rest; with ``complete`` the summary (MSI, MSDV of what was logged) too."""
        try:
            self._flush()
            if complete and self._vacc:
                msi_p, msdv_p = _comfort(np.concatenate(self._vacc), self._dt)
                self._log.finish({"msi": msi_p, "msdv": msdv_p})
        finally:
            self._log.close()

    def __enter__(self):
        return self

    def __exit__(self, kind, value, tb):
        self.close(complete=kind is None)
        return False


class _Log:
    """The run's side of the recorder interface: the header at the start, column blocks (with
    the derived wave elevation and point accelerations) as the run goes, the summary, ``close``
    (whatever happens)."""

    block = 2000

    def __init__(self, recorders, vessel, realization, points, names, attrs, *, sea, duration, n_components,
                 notes=(), reward_terms=()):
        self.recorders = tuple(recorders)
        self.vessel, self.realization, self.points = vessel, realization, points
        self._started = []
        self.eta = None
        if not self.recorders:
            return
        import dataclasses

        import seakeep
        from seakeep.sim.recorders.base import RunHeader

        sea_d = None if sea is None else {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
                                         for k, v in dataclasses.asdict(sea).items()}
        config = {"seakeep": seakeep.__version__, "vessel": dict(vessel.build_args), "sea": sea_d,
                  "duration": float(duration) if math.isfinite(duration) else None, "n_components": int(n_components),
                  **attrs}
        header = RunHeader(dofs=tuple(vessel.dofs), actuator_inputs=tuple(names),
                           points={k: (float(v[0]), float(v[1])) for k, v in points.items()}, dt=attrs["dt"],
                           attrs=attrs, config=config, notes=notes,
                           mesh=vessel.hull.mesh() if vessel.hull is not None else None,
                           wave_field=None if realization is None else realization.surface,
                           reward_terms=tuple(reward_terms))
        try:
            for r in self.recorders:
                self._started.append(r)  # closed even if its own start fails half-way
                r.start(header)
        except BaseException:
            self.close()
            raise

    def columns(self, t, pos, vel, acc, force, act, cmd, k0, k1, reward=None):
        """Hand samples k0 … k1 − 1 to the sinks; fills ``self.eta`` there (the run's elevation,
        computed once)."""
        if not self.recorders or k1 <= k0:
            return
        sl = slice(k0, k1)
        if self.eta is None:
            self.eta = np.full(t.size, np.nan)
        eta = self.realization.elevation(t[sl]) if self.realization is not None else np.zeros(k1 - k0)
        self.eta[sl] = eta
        vacc = np.stack([point_vertical(acc[sl], self.vessel.dofs, p) for p in self.points.values()], axis=1)
        block = {"time": t[sl], "position": pos[sl], "velocity": vel[sl], "acceleration": acc[sl],
                 "force": force[sl], "wave_elevation": eta, "actuator": act[sl], "command": cmd[sl],
                 "vertical_acceleration": vacc}
        if reward is not None:
            block["reward"] = reward[sl]
        for r in self.recorders:
            r.write(block)

    def finish(self, summary):
        for r in self._started:
            r.finish(summary)

    def close(self):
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


def _batch(vessel, realizations, duration, dt, memory):
    """Open-loop runs of one vessel in several realizations at once: (R, T, ns) and (R, T, n)."""
    from seakeep.sim.integrate import wave_forcing

    sim = Simulator(vessel, None, dt, memory=memory)
    forcing = [wave_forcing(vessel, rz) for rz in realizations]
    sizes = {f[1].size for f in forcing}
    if len(sizes) != 1:
        raise InputError("simulate_many needs realizations with the same number of components.")
    sim._fx = np.stack([f[0] for f in forcing])
    sim._we = np.stack([f[1] for f in forcing])
    nt = int(round(duration / dt)) + 1
    t = np.broadcast_to(np.arange(nt) * dt, (len(realizations), nt))
    amps = np.stack([rz.complex_amplitudes() for rz in realizations])
    return _open_loop(sim, t, amplitudes=amps)


def simulate_many(vessel, sea, *, seeds, duration: float, dt: float, n_components: int = 200, memory: bool = True,
                  batch: int = 64, executor=None, common_frequencies: bool = False) -> xr.Dataset:
    """Many open-loop runs of one vessel: one per seed (or per (sea, seed) when ``sea`` is a list
    as long as ``seeds``), integrated together as one batched linear recursion.

    Parameters
    ----------
    vessel
        :class:`~seakeep.sim.VesselModel`.
    sea
        A :class:`~seakeep.sim.Sea` for all runs, or a list of them (one per seed).
    seeds
        Integer seeds, one per run.
    duration, dt, n_components, memory
        As :func:`simulate`.
    batch
        Runs integrated together per task.
    executor
        Any :class:`concurrent.futures.Executor` (a process pool, or a Dask or Ray executor for a
        cluster): the batches are submitted to it; default: in this process.
    common_frequencies
        Draw the component frequencies and directions once (with the first seed) and only the
        phases (and Rayleigh amplitudes) per seed — the usual Monte-Carlo design over phases. The
        forcing of a batch is then one set of rotations and one matrix product (in the
        benchmark ~6× cheaper per run); each run is then no longer ``simulate`` with its seed.
        One sea for all runs only.

    Returns
    -------
    xarray.Dataset
        ``position``, ``velocity``, ``acceleration``, ``force`` on (run, time, dof) and
        ``wave_elevation`` on (run, time); coordinate ``seed`` on ``run``.
    """
    seeds = [int(s) for s in np.atleast_1d(seeds)]
    seas = list(sea) if isinstance(sea, (list, tuple)) else [sea] * len(seeds)
    if len(seas) != len(seeds):
        raise InputError(f"{len(seas)} seas for {len(seeds)} seeds; give one sea, or one per seed.")
    if common_frequencies:
        if any(s is not seas[0] for s in seas):
            raise InputError("common_frequencies=True needs one sea for all runs.")
        from seakeep.sim.waves import WaveRealization

        base = _realize(vessel, seas[0], seed=seeds[0], n_components=n_components)
        reals = []
        for seed in seeds:
            ph = np.random.default_rng(seed).uniform(0.0, 2 * math.pi, size=base.omega.size)
            reals.append(WaveRealization(omega=base.omega, direction=base.direction, amplitude=base.amplitude,
                                         phase=ph, wavenumber=base.wavenumber, forward_speed=base.forward_speed,
                                         g=base.g))
    else:
        reals = [_realize(vessel, s, seed=seed, n_components=n_components) for s, seed in zip(seas, seeds)]
    groups = [reals[i:i + int(batch)] for i in range(0, len(reals), int(batch))]
    if executor is None:
        parts = [_batch(vessel, grp, duration, dt, memory) for grp in groups]
    else:
        futs = [executor.submit(_batch, vessel, grp, duration, dt, memory) for grp in groups]
        parts = [f.result() for f in futs]
    pos, vel, acc, force, eta = (np.concatenate([p[i] for p in parts]) for i in range(5))
    t = np.arange(pos.shape[1]) * dt
    return xr.Dataset(
        {"position": (("run", "time", "dof"), pos), "velocity": (("run", "time", "dof"), vel),
         "acceleration": (("run", "time", "dof"), acc), "force": (("run", "time", "dof"), force),
         "wave_elevation": (("run", "time"), eta)},
        coords={"run": np.arange(len(seeds)), "seed": ("run", seeds), "time": t, "dof": list(vessel.dofs)},
        attrs={"units": "SI", "forward_speed": vessel.forward_speed, "dt": float(dt), "memory": int(bool(memory))})
