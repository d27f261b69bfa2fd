"""Benchmark: the linear 2.5D theory (radiation) of the default vessel, beside STF.

Case (issue 4): the built-in fast vessel at Fn = 0.57, 40 encounter frequencies, heave+pitch and
sway+roll+yaw, 60 stations. Targets: under 2 s on one core, and under 3x the strip-theory time
of the same run. Issue 16 adds the steady flow (the default vessel at Fn 1.14 and the seed's 1.62°
trim, 41 stations, the default settings) and asks both the radiation and the steady flow to stay
under 1 s. Prints a table and writes JSON (``bench/results/hydro_2p5d.json``). One core:
``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python3 bench/hydro_2p5d.py``.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np


def _best(fn, repeat=3):
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times), float(np.median(times))


def main() -> int:
    from seakeep.hydro import Hull, solve

    hull = Hull.default(n_stations=60)
    u = 0.57 * math.sqrt(9.81 * hull.length)
    omega = np.linspace(1.5, 30.0, 40)  # encounter frequencies, all with tau > 1/4
    rows = []
    for theory in ("2.5d-linear", "stf"):
        best, med = _best(lambda: solve(hull, forward_speed=u, omega=omega, theory=theory))
        rows.append(
            {"theory": theory, "best_s": best, "median_s": med, "frequencies": 40, "stations": 60, "dofs": 5}
        )
    from seakeep.hydro import solve_steady

    hull41 = Hull.default(n_stations=41)
    u114 = 1.14 * math.sqrt(9.81 * hull41.length)
    best, med = _best(lambda: solve_steady(hull41, forward_speed=u114, pitch=-math.radians(1.62), rho=1000.0))
    steady = {"theory": "steady", "best_s": best, "median_s": med, "stations": 41}
    # the nonlinear steady flow (issue 17) of the same hull and case, once (it takes seconds)
    tic = time.perf_counter()
    solve_steady(hull41, forward_speed=u114, pitch=-math.radians(1.62), rho=1000.0, theory="nonlinear")
    t_nl = time.perf_counter() - tic
    nonlinear = {"theory": "steady-nonlinear", "best_s": t_nl, "median_s": t_nl, "stations": 41}
    ratio = rows[0]["best_s"] / rows[1]["best_s"]
    print(f"{'theory':<12} {'best [s]':>9} {'median [s]':>11}  case")
    for r in rows:
        print(
            f"{r['theory']:<12} {r['best_s']:>9.3f} {r['median_s']:>11.3f}  "
            "default vessel Fn 0.57, 40 w, 5 DOFs, 60 stations"
        )
    print(
        f"{'steady':<12} {steady['best_s']:>9.3f} {steady['median_s']:>11.3f}  "
        "default vessel Fn 1.14, trim 1.62 deg, 41 stations"
    )
    print(
        f"{'nonlinear':<12} {t_nl:>9.3f} {t_nl:>11.3f}  the same, theory='nonlinear' (one run): "
        f"{t_nl / steady['best_s']:.1f}x the linear steady flow (target < 10x)"
    )
    print(f"2.5D / STF time: {ratio:.2f} (target < 3); 2.5D radiation and steady flow targets < 1 s")
    inter = _interaction_rows(hull, rows[0]["best_s"])
    sys.path.insert(0, str(Path(__file__).parent))
    from _report import write

    write(
        "hydro_2p5d",
        {
            "targets": {"2.5d_s": 1.0, "steady_s": 1.0, "ratio_to_stf": 3.0, "nonlinear_to_linear": 10.0},
            "ratio_to_stf": ratio,
            "nonlinear_to_linear": t_nl / steady["best_s"],
            "results": rows + [steady, nonlinear] + inter,
        },
    )
    return 0


def _interaction_rows(hull, t_linear):
    """Issue 18: the interaction (target: under 3x the linear theory's time, 40 frequencies). The
    quasi-steady option on the default vessel (5 DOFs, as the linear row); the interaction march on
    a Wigley hull (the default vessel's flared waterline is refused), sway, heave, pitch and yaw,
    beside the linear theory on the same hull."""
    from seakeep.hydro import Hull, solve

    u = 0.57 * math.sqrt(9.81 * hull.length)
    omega = np.linspace(1.5, 30.0, 40)
    best, med = _best(lambda: solve(hull, forward_speed=u, omega=omega, theory="2.5d-linear",
                                    interaction="quasi-steady"))  # fmt: skip
    out = [
        {"theory": "2.5d-linear+quasi-steady", "best_s": best, "median_s": med, "to_linear": best / t_linear}
    ]
    wig, four = Hull.wigley(length=2.0, beam=0.2, draft=0.125), ("Sway", "Heave", "Pitch", "Yaw")
    uw = math.sqrt(9.81 * 2.0)
    lin = _best(lambda: solve(wig, forward_speed=uw, omega=omega, theory="2.5d-linear", dofs=four))[0]
    best, med = _best(lambda: solve(wig, forward_speed=uw, omega=omega, theory="2.5d-linear", dofs=four,
                                    interaction="march"))  # fmt: skip
    out.append(
        {"theory": "2.5d-linear+march (Wigley)", "best_s": best, "median_s": med, "to_linear": best / lin}
    )
    q = out[0]
    print(f"{'quasi-steady':<12} {q['best_s']:>9.3f} {q['median_s']:>11.3f}  the radiation case + "
          f"interaction='quasi-steady': {q['to_linear']:.1f}x the linear theory (target < 3x)")  # fmt: skip
    print(f"{'march':<12} {best:>9.3f} {med:>11.3f}  Wigley Fn 1, 40 w, 4 DOFs, interaction='march': "
          f"{best / lin:.2f}x the linear theory's {lin:.3f} s (target < 3x)")  # fmt: skip
    return out


if __name__ == "__main__":
    raise SystemExit(main())
