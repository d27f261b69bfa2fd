"""Benchmark: logging a run (issue 7). (Not ``bench/logging.py``: a script's folder comes first on
``sys.path``, and a ``logging.py`` there shadows the standard library's for every script in it.)

Case: the default vessel (40 m, Fn 0.57, 2.5D radiation), heave and pitch, JONSWAP Hs 2 m,
Tp 10 s, 200 components, 600 s at 100 Hz (dt = 0.01 s, 60 001 samples), all channels, both
sinks (MCAP and rerun .rrd), in two modes:

1. controlled — a controller called every step (the step path, as the envs and ride-control
   studies run): the target is that logging adds under 50 % to the run time;
2. open loop — the fast path (the forcing precomputed, one matrix–vector product a step), which
   is several times faster than any per-sample log of exact float64 JSON can be written.

Each row is the best of three. Prints a table and writes JSON (``bench/results/logging.json``).
One core: ``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python3 bench/logging_speed.py``.
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def main() -> int:
    os.environ.setdefault("CI", "true")  # no analytics from rerun
    from seakeep.sim import McapRecorder, RerunRecorder, Sea, default_vessel, simulate

    u = 0.57 * math.sqrt(9.81 * 40.0)
    v = default_vessel(forward_speed=u, theory="2.5d-linear")
    sea = Sea.jonswap(hs=2.0, tp=10.0)
    tabs = [np.radians([3.0, 3.0])]
    folder = Path(tempfile.mkdtemp())

    def run(controlled, sinks):
        recs = {
            "none": [],
            "mcap": [McapRecorder(folder / "r.mcap")],
            "rrd": [RerunRecorder(folder / "r.rrd")],
            "both": [McapRecorder(folder / "r.mcap"), RerunRecorder(folder / "r.rrd")],
        }[sinks]
        t0 = time.perf_counter()
        simulate(
            v,
            sea,
            duration=600.0,
            dt=0.01,
            seed=1,
            controller=(lambda s: tabs) if controlled else None,
            recorders=recs,
        )
        return time.perf_counter() - t0

    run(False, "both")  # warm-up: imports, caches
    rows = []
    for controlled in (True, False):
        base = min(run(controlled, "none") for _ in range(3))
        for sinks in ("mcap", "rrd", "both"):
            wall = min(run(controlled, sinks) for _ in range(3))
            rows.append(
                {
                    "mode": "controlled" if controlled else "open loop",
                    "sinks": sinks,
                    "run_s": base,
                    "logged_s": wall,
                    "overhead": (wall - base) / base,
                }
            )
    sizes = {
        "mcap_MB": (folder / "r.mcap").stat().st_size / 1e6,
        "rrd_MB": (folder / "r.rrd").stat().st_size / 1e6,
    }
    print(f"{'mode':<11} {'sinks':<5} {'run [s]':>8} {'logged [s]':>10} {'added':>7}")
    for r in rows:
        print(
            f"{r['mode']:<11} {r['sinks']:<5} {r['run_s']:>8.3f} {r['logged_s']:>10.3f} {r['overhead']:>7.0%}"
        )
    both = {r["mode"]: r["overhead"] for r in rows if r["sinks"] == "both"}
    print(
        f"600 s at 100 Hz, both sinks: +{both['controlled']:.0%} on a controlled run (target < 50 %), "
        f"+{both['open loop']:.0%} on the open-loop fast path; files {sizes['mcap_MB']:.1f} MB MCAP, "
        f"{sizes['rrd_MB']:.1f} MB rrd"
    )
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from _report import write

    write("logging", {"rows": rows, "files": sizes, "target_overhead": 0.5})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
