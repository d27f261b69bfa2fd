"""Benchmark: logging a run (issues 7 and 20). (Not ``bench/logging.py``: a script's folder comes
first on ``sys.path``, and a ``logging.py`` there shadows the standard library's.)

Case: the default vessel (40 m, Fn 0.57, 2.5D radiation), heave and pitch, JONSWAP Hs 2 m,
Tp 10 s, 200 components, 600 s at 100 Hz (dt = 0.01 s, 60 001 samples), all channels, each sink
alone and both (MCAP with protobuf messages, rerun .rrd), in two modes:

1. controlled — a controller called every step (the step path, as the envs run); target ≤ 10 %;
2. open loop — the fast path (the forcing precomputed, the recursion in blocks); target ≤ 20 %.

Each row is the best of ``ROUNDS`` runs, the four configurations interleaved round by round;
"in sinks" is the wall time spent inside the hand-offs to the sinks (``RunLog.write``, ``finish``,
``close``: the main thread's cost of logging, measured in the run itself, so not blurred by the
machine's drift between runs, which here exceeds ±10 %).
Also measured: the Foxglove SDK's own MCAP writer (one Python call a message, the way it is
used) per message; ``read_log`` of the 600 s log [MB/s]; and the
peak memory (max RSS) of a 3 h open-loop run at dt = 0.05 s without and with both sinks, each in
a fresh process. Prints a table and writes JSON (``bench/results/logging.json``).
One core: ``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python3 bench/logging_speed.py``.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROUNDS = 5

_MEMORY = """
import math, resource, sys
from seakeep.sim import McapRecorder, RerunRecorder, Sea, default_vessel, simulate
v = default_vessel(forward_speed=0.57 * math.sqrt(9.81 * 40.0), theory="2.5d-linear")
both = [McapRecorder(sys.argv[1] + ".mcap"), RerunRecorder(sys.argv[1] + ".rrd")]
recs = both if sys.argv[2] == "both" else []
simulate(v, Sea.jonswap(hs=2.0, tp=10.0), duration=float(sys.argv[3]), dt=0.05, seed=1, recorders=recs)
print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
"""


def _memory(folder: Path) -> dict:
    """Peak RSS [MiB] of open-loop runs of 1 h and 3 h at dt = 0.05 s, without and with both sinks."""
    out = {}
    for hours in (1, 3):
        for sinks in ("none", "both"):
            res = subprocess.run(
                [sys.executable, "-c", _MEMORY, str(folder / f"mem{hours}"), sinks, str(3600.0 * hours)],
                capture_output=True,
                text=True,
                check=True,
                env={**os.environ, "CI": "true"},
            )
            out[f"{hours}h_{sinks}_MiB"] = float(res.stdout.split()[-1])
    return out


def _foxglove_sdk(folder: Path, n: int = 60_000, topics: int = 7) -> float:
    """µs a message with the Foxglove SDK's MCAP writer (``Channel.log`` per message)."""
    import foxglove

    writer = foxglove.open_mcap(str(folder / "sdk.mcap"), allow_overwrite=True)
    schema = foxglove.Schema(name="seakeep.Motions", encoding="protobuf", data=b"")
    chans = [foxglove.Channel(f"/t{i}", schema=schema, message_encoding="protobuf") for i in range(topics)]
    payload = bytes(80)
    t0 = time.perf_counter()
    for k in range(n):
        for c in chans:
            c.log(payload, log_time=k * 10_000_000)
    wall = time.perf_counter() - t0
    writer.close()
    return wall / (n * topics) * 1e6


def main() -> int:
    os.environ.setdefault("CI", "true")  # no analytics from rerun
    from seakeep.sim import McapRecorder, RerunRecorder, Sea, default_vessel, read_log, simulate

    u = 0.57 * math.sqrt(9.81 * 40.0)
    v = default_vessel(forward_speed=u, theory="2.5d-linear")
    sea = Sea.jonswap(hs=2.0, tp=10.0)
    tabs = [np.radians([3.0, 3.0])]
    folder = Path(tempfile.mkdtemp())

    from seakeep.sim import recording

    inside = {"s": 0.0}  # wall time spent in the hand-offs to the sinks, measured inside the run

    def timed(method):
        def wrapper(*args, **kwargs):
            t0 = time.perf_counter()
            try:
                return method(*args, **kwargs)
            finally:
                inside["s"] += time.perf_counter() - t0

        return wrapper

    for name in ("write", "finish", "close"):
        setattr(recording.RunLog, name, timed(getattr(recording.RunLog, name)))

    def run(controlled, sinks):
        recs = {
            "none": [],
            "mcap": [McapRecorder(folder / "r.mcap")],
            "rrd": [RerunRecorder(folder / "r.rrd")],
            "both": [McapRecorder(folder / "r.mcap"), RerunRecorder(folder / "r.rrd")],
        }[sinks]
        t0 = time.perf_counter()
        inside["s"] = 0.0
        simulate(
            v,
            sea,
            duration=600.0,
            dt=0.01,
            seed=1,
            controller=(lambda s: tabs) if controlled else None,
            recorders=recs,
        )
        wall = time.perf_counter() - t0
        spent[(controlled, sinks)] = min(spent.get((controlled, sinks), math.inf), inside["s"])
        return wall

    spent = {}
    run(False, "both")  # warm-up: imports, caches
    rows = []
    for controlled in (True, False):
        # rounds of all four, interleaved: the machine's speed drifts between minutes by more than
        # the effect measured, so each configuration's best comes from the same stretch of time
        walls = {k: [] for k in ("none", "mcap", "rrd", "both")}
        for _ in range(ROUNDS):
            for sinks in walls:
                walls[sinks].append(run(controlled, sinks))
        base = min(walls["none"])
        for sinks in ("mcap", "rrd", "both"):
            wall = min(walls[sinks])
            rows.append(
                {
                    "mode": "controlled" if controlled else "open loop",
                    "sinks": sinks,
                    "run_s": base,
                    "logged_s": wall,
                    "added_s": wall - base,
                    "overhead": (wall - base) / base,
                    "in_sinks_s": spent[(controlled, sinks)],
                    "in_sinks": spent[(controlled, sinks)] / base,
                }
            )
    run(False, "mcap")
    mb = (folder / "r.mcap").stat().st_size / 1e6
    t0 = time.perf_counter()
    read_log(folder / "r.mcap")
    read_s = time.perf_counter() - t0
    sizes = {"mcap_MB": mb, "rrd_MB": (folder / "r.rrd").stat().st_size / 1e6}
    sdk = _foxglove_sdk(folder)
    memory = _memory(folder)
    print(
        f"{'mode':<11} {'sinks':<5} {'run [s]':>8} {'logged [s]':>10} {'added [s]':>9} {'added':>7} "
        f"{'in sinks [s]':>12} {'in sinks':>8}"
    )
    for r in rows:
        print(
            f"{r['mode']:<11} {r['sinks']:<5} {r['run_s']:>8.3f} {r['logged_s']:>10.3f} "
            f"{r['added_s']:>9.3f} {r['overhead']:>7.0%} {r['in_sinks_s']:>12.3f} {r['in_sinks']:>8.0%}"
        )
    both = {r["mode"]: r["overhead"] for r in rows if r["sinks"] == "both"}
    print(
        f"600 s at 100 Hz, both sinks: +{both['controlled']:.0%} on a controlled run (target ≤ 10 %), "
        f"+{both['open loop']:.0%} on the open-loop fast path (target ≤ 20 %); files {mb:.1f} MB MCAP, "
        f"{sizes['rrd_MB']:.1f} MB rrd"
    )
    print(f"read_log: {read_s:.3f} s for {mb:.1f} MB ({mb / read_s:.0f} MB/s)")
    print(f"Foxglove SDK MCAP writer: {sdk:.2f} µs a message (420 000 messages: {sdk * 0.42:.2f} s)")
    print(
        "peak memory [MiB], 3 h open loop at dt 0.05 s: "
        + ", ".join(f"{k} {v:.0f}" for k, v in memory.items())
    )
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from _report import write

    write(
        "logging",
        {
            "rows": rows,
            "files": sizes,
            "read_log_s": read_s,
            "read_log_MB_per_s": mb / read_s,
            "foxglove_sdk_us_per_message": sdk,
            "memory": memory,
            "target_overhead": {"controlled": 0.10, "open loop": 0.20},
        },
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
