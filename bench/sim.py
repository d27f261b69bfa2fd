"""Benchmark: the simulator (issue 6).

Case: the default vessel (40 m, Fn 0.57, linear 2.5D radiation with STF excitation), heave and
pitch, a JONSWAP head sea (Hs 2 m, Tp 10 s) of 200 components, dt = 0.01 s:

1. one open-loop run of 600 s with ``simulate`` — simulated time / wall time (target >= 1000);
2. the step API (``Simulator.step``, as an env or a controller drives it): the same ratio;
3. 256 runs of 60 s: ``simulate_many`` (one batched recursion) against 256 single runs through
   the step API — time per run (target: the batch >= 50x faster per run); also with
   ``common_frequencies=True`` (one frequency draw, phases per seed).

Prints a table and writes JSON (``bench/results/sim.json``). One core:
``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python3 bench/sim.py``.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path


def main() -> int:
    from seakeep.sim import Sea, Simulator, default_vessel, simulate, simulate_many

    u = 0.57 * math.sqrt(9.81 * 40.0)
    v = default_vessel(forward_speed=u, theory="2.5d-linear")
    sea = Sea.jonswap(hs=2.0, tp=10.0)
    wq = v.hydro["wave_omega"].values
    lo, hi = sea.frequency_range()
    rng_range = (max(lo, wq[0]), min(hi, wq[-1]))
    dt = 0.01
    rz = sea.realize(forward_speed=u, seed=1, n_components=200, omega_range=rng_range)
    simulate(v, None, realization=rz, duration=10.0, dt=dt)  # warm-up
    t0 = time.perf_counter()
    simulate(v, None, realization=rz, duration=600.0, dt=dt)
    open_s = time.perf_counter() - t0

    # the same run with STF radiation (zero-speed kernels and speed operators: more memory states)
    v_stf = default_vessel(forward_speed=u, theory="stf")
    simulate(v_stf, None, realization=rz, duration=10.0, dt=dt)
    t0 = time.perf_counter()
    simulate(v_stf, None, realization=rz, duration=600.0, dt=dt)
    open_stf = time.perf_counter() - t0

    sim = Simulator(v, rz, dt)
    n_steps = 6000
    t0 = time.perf_counter()
    for _ in range(n_steps):
        sim.step()
    step_s = (time.perf_counter() - t0) / n_steps

    runs, dur = 256, 60.0
    t0 = time.perf_counter()
    simulate_many(v, sea, seeds=list(range(runs)), duration=dur, dt=dt, n_components=200)
    batch_per_run = (time.perf_counter() - t0) / runs
    t0 = time.perf_counter()
    simulate_many(
        v,
        sea,
        seeds=list(range(runs)),
        duration=dur,
        dt=dt,
        n_components=200,
        batch=256,
        common_frequencies=True,
    )
    common_per_run = (time.perf_counter() - t0) / runs
    single_per_run = step_s * dur / dt  # the step API, timed above, for one 60 s run
    rows = [
        {"case": "simulate, open loop, 600 s", "wall_s": open_s, "realtime_factor": 600.0 / open_s},
        {
            "case": f"same, STF radiation ({v_stf.radiation.memory.order} memory states, 2.5D "
            f"{v.radiation.memory.order})",
            "wall_s": open_stf,
            "realtime_factor": 600.0 / open_stf,
        },
        {"case": "Simulator.step (per step)", "wall_s": step_s, "realtime_factor": dt / step_s},
        {
            "case": f"simulate_many, {runs} runs of {dur:g} s (per run)",
            "wall_s": batch_per_run,
            "realtime_factor": dur / batch_per_run,
        },
        {
            "case": f"simulate_many, common frequencies, {runs} runs (per run)",
            "wall_s": common_per_run,
            "realtime_factor": dur / common_per_run,
        },
        {
            "case": f"single runs through the step API, {dur:g} s (per run)",
            "wall_s": single_per_run,
            "realtime_factor": dur / single_per_run,
        },
    ]
    print(f"{'case':<58} {'wall [s]':>10} {'sim/wall':>10}")
    for r in rows:
        print(f"{r['case']:<58} {r['wall_s']:>10.4g} {r['realtime_factor']:>10.0f}")
    speedup = single_per_run / batch_per_run
    speedup_common = single_per_run / common_per_run
    print(
        f"open loop {600.0 / open_s:.0f}x real time (target >= 1000); batch {speedup:.0f}x faster per run "
        f"than single step-API runs, {speedup_common:.0f}x with common frequencies (target >= 50)"
    )
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from _report import write

    write(
        "sim",
        {
            "rows": rows,
            "batch_speedup": speedup,
            "batch_speedup_common_frequencies": speedup_common,
            "targets": {"realtime": 1000, "batch_speedup": 50},
        },
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
