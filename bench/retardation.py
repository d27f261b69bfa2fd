"""Benchmark: fitting the radiation model, and a state-space step against the direct convolution.

Cases (issue 5):
1. fit the full 5-DOF default vessel (STF, Fn 0.57, 40 frequencies 1-30 rad/s) — target < 2 s;
2. the memory force of a 600 s velocity record, stepped as a simulator steps it (one step per
   time step, in a Python loop): the fitted state-space block (exact zero-order-hold
   discretisation) against the direct trapezoidal convolution of K(t) (30 s of kernel) at the
   same step — target: the state-space step >= 20x cheaper. Both are compared, for accuracy,
   with scipy's lsim of the same continuous model.

Prints a table and writes JSON (``bench/results/retardation.json``). One core:
``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python3 bench/retardation.py``.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np
from scipy.linalg import expm
from scipy.signal import StateSpace, lsim

from seakeep.hydro import Hull, solve
from seakeep.retardation import fit_radiation


def main() -> int:
    hull = Hull.default()
    u = 0.57 * math.sqrt(9.81 * hull.length)
    ds = solve(hull, forward_speed=u, omega=np.geomspace(1.0, 30.0, 40), theory="stf")
    fit_radiation(ds)  # warm-up
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        model = fit_radiation(ds)
        times.append(time.perf_counter() - t0)
    fit_s = min(times)

    mem = model.memory
    n = len(model.dofs)
    dt, duration, k_len = 0.02, 600.0, 30.0
    nt = int(round(duration / dt))
    t = np.arange(nt) * dt
    rng = np.random.default_rng(1)
    freqs = rng.uniform(2.0, 12.0, (8, n))
    phases = rng.uniform(0, 2 * math.pi, (8, n))
    v = np.sum(np.sin(freqs[None] * t[:, None, None] + phases[None]), axis=1) * 0.05
    v[0] = 0.0
    # reference: the continuous model, lsim (linear interpolation of the input)
    _, y_ref, _ = lsim(StateSpace(mem.A, mem.B, mem.C, mem.D), v, t, interp=True)

    # state space, exact discretisation of the first-order-hold input (as lsim): augmented expm
    ns = mem.order
    big = np.zeros((ns + 2 * n, ns + 2 * n))
    big[:ns, :ns] = mem.A * dt
    big[:ns, ns : ns + n] = mem.B * dt
    big[ns : ns + n, ns + n :] = np.eye(n)
    e = expm(big)
    phi, g0, g1 = e[:ns, :ns], e[:ns, ns : ns + n], e[:ns, ns + n :]
    gam0, gam1 = g0 - g1, g1
    x = np.zeros(ns)
    y_ss = np.zeros((nt, n))
    t0 = time.perf_counter()
    for k in range(nt - 1):
        y_ss[k] = mem.C @ x
        x = phi @ x + gam0 @ v[k] + gam1 @ v[k + 1]
    y_ss[-1] = mem.C @ x
    ss_s = time.perf_counter() - t0

    def convolution(step, record):
        """Direct trapezoidal convolution at ``step`` over ``record`` seconds; (time, error)."""
        tt = np.arange(int(round(record / step))) * step
        vv = np.sum(np.sin(freqs[None] * tt[:, None, None] + phases[None]), axis=1) * 0.05
        vv[0] = 0.0
        _, yr, _ = lsim(StateSpace(mem.A, mem.B, mem.C, mem.D), vv, tt, interp=True)
        kt = mem.impulse(np.arange(int(round(k_len / step)) + 1) * step)
        wts = np.ones(kt.shape[0])
        wts[0] = 0.5
        y = np.zeros_like(vv)
        t0 = time.perf_counter()
        for k in range(tt.size):
            m = min(k + 1, kt.shape[0])
            ww = wts[:m].copy()
            if m == k + 1 and m > 1:
                ww[-1] = 0.5
            y[k] = step * np.einsum("t,tij,tj->i", ww, kt[:m], vv[k::-1][:m])
        return time.perf_counter() - t0, float(np.abs(y - yr).max() / np.abs(yr).max())

    # the convolution's error comes from the kernel's fast early part, which a coarse step does not
    # resolve: find the step at which it is within 1 % (on 60 s records), and cost 600 s at that step
    # (the cost of a step is proportional to the kernel samples it sums: scaled from 60 s to 600 s)
    conv_rows = []
    for step in (0.02, 0.01, 0.005, 0.0025):
        sec, err = convolution(step, 60.0)
        kernel = int(round(k_len / step)) + 1

        def work(record):  # kernel samples summed over the record's steps
            m = np.minimum(np.arange(int(round(record / step))) + 1, kernel)
            return float(m.sum())

        conv_rows.append({"step_s": step, "error": err, "seconds_600s_est": sec * work(600.0) / work(60.0)})
        if err <= 0.01:
            break
    cv_s = conv_rows[-1]["seconds_600s_est"]
    scale = np.abs(y_ref).max()
    err_ss = float(np.abs(y_ss - y_ref).max() / scale)
    rows = [
        {
            "case": "fit 5-DOF default vessel (40 frequencies)",
            "seconds": fit_s,
            "order": model.report.order,
            "poles": model.report.n_poles,
        },
        {
            "case": f"memory 600 s, state space ({ns} states), step {dt} s",
            "seconds": ss_s,
            "per_step_us": 1e6 * ss_s / nt,
            "max_error": err_ss,
        },
    ] + [
        {
            "case": f"memory 600 s, direct convolution, step {r['step_s']} s (estimated from 60 s)",
            "seconds": r["seconds_600s_est"],
            "max_error": r["error"],
        }
        for r in conv_rows
    ]
    speedup = cv_s / ss_s
    print(f"{'case':<64} {'time [s]':>9} {'per step [us]':>14} {'max error':>10}")
    for r in rows:
        print(
            f"{r['case']:<64} {r['seconds']:>9.3f} {r.get('per_step_us', float('nan')):>14.1f} "
            f"{r.get('max_error', float('nan')):>10.2e}"
        )
    print(
        f"at 1 % accuracy the state-space memory is {speedup:.0f}x cheaper than the convolution "
        f"(target >= 20x); fit {fit_s:.2f} s (target < 2 s)"
    )
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from _report import write

    write("retardation", {"rows": rows, "speedup": speedup, "targets": {"fit_s": 2.0, "speedup": 20.0}})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
