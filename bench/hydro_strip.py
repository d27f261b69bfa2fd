"""Benchmark: strip theory (STF) of the default vessel.

Case (issue 3): the built-in fast vessel, 40 encounter frequencies, 5 DOFs (sway..yaw),
excitation at 3 headings, 30 stations. Target: under 1 s on one core.

Prints a table and writes JSON (``bench/results/hydro_strip.json``). Run with one thread for
the one-core figure: ``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python3 bench/hydro_strip.py``.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np


def main() -> int:
    from seakeep.hydro import Hull, solve

    hull = Hull.default(n_stations=30)
    u = 0.57 * math.sqrt(9.81 * hull.length)
    nd = np.linspace(1.0, 8.0, 40)  # omega sqrt(L/g)
    omega = nd * math.sqrt(9.81 / hull.length)
    wave_omega = np.linspace(1.0, 8.0, 40)
    headings = [math.pi, 0.75 * math.pi, 0.5 * math.pi]
    rows = []
    for theory in ("stf", "strip"):
        solve(
            hull, forward_speed=u, omega=omega, wave_omega=wave_omega, wave_direction=headings, theory=theory
        )
        times = []
        for _ in range(5):
            t0 = time.perf_counter()
            solve(
                hull,
                forward_speed=u,
                omega=omega,
                wave_omega=wave_omega,
                wave_direction=headings,
                theory=theory,
            )
            times.append(time.perf_counter() - t0)
        rows.append(
            {
                "theory": theory,
                "best_s": min(times),
                "median_s": float(np.median(times)),
                "frequencies": len(omega),
                "headings": len(headings),
                "stations": 30,
                "dofs": 5,
            }
        )
    print(f"{'theory':<8} {'best [s]':>9} {'median [s]':>11}  case")
    for r in rows:
        print(
            f"{r['theory']:<8} {r['best_s']:>9.3f} {r['median_s']:>11.3f}  "
            "default vessel, 40 w, 5 DOFs, 3 headings, 30 stations"
        )
    sys.path.insert(0, str(Path(__file__).parent))
    from _report import write

    write("hydro_strip", {"target_s": 1.0, "results": rows})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
