"""Logs of runs that were killed (SIGKILL) or interrupted (Ctrl-C, SIGINT), open loop and
controlled, both sinks at once.

Oracles: the same run computed again in this process (the samples recovered are its first ones,
exactly); the mcap package's indexed reader and ``rerun rrd verify`` for the files' structure;
rerun's own reader (``rerun.chunk.RrdReader``) for what a killed .rrd holds.
"""

import math
import os
import shutil
import signal
import subprocess
import sys
import time
import warnings

import numpy as np
import pytest
from mcap.reader import make_reader

from seakeep.errors import SeakeepWarning
from seakeep.sim import Sea, default_vessel, read_log, simulate
from seakeep.sim.recorders import Recorder
from seakeep.sim.recording import BLOCK_SECONDS

U = 0.57 * math.sqrt(9.81 * 40.0)
DT, DURATION = 0.05, 10800.0  # a 3 h run: far longer than the tests let it go

_RUN = """
import math, sys, numpy as np
from seakeep.sim import McapRecorder, RerunRecorder, Sea, default_vessel, simulate
v = default_vessel(forward_speed=0.57 * math.sqrt(9.81 * 40.0))
def controller(state):
    if round(state["time"] / 0.05) % 1000 == 0:  # every 50 s of simulated time
        print("t", state["time"], flush=True)
    return [np.radians([4.0, 6.0])]
print("start", flush=True)
simulate(v, Sea.jonswap(hs=2.0, tp=10.0), duration=10800.0, dt=0.05, seed=7,
         controller=controller if sys.argv[2] == "controlled" else None,
         recorders=[McapRecorder(sys.argv[1] + ".mcap"), RerunRecorder(sys.argv[1] + ".rrd")])
"""


def _start(stem, mode):
    env = {**os.environ, "CI": "true"}
    proc = subprocess.Popen(
        [sys.executable, "-c", _RUN, str(stem), mode], stdout=subprocess.PIPE, text=True, env=env
    )
    assert proc.stdout.readline().strip() == "start"
    return proc


def _wait_for(path, size, proc, limit=240.0):
    deadline = time.monotonic() + limit
    while (not path.exists() or path.stat().st_size < size) and time.monotonic() < deadline:
        assert proc.poll() is None, "the run ended before it was stopped"
        time.sleep(0.05)


def _reference(mode, n):
    """The first n samples of the same run, computed here (a sink of no effect gives the open loop
    the same segments as the logged run)."""
    v = default_vessel(forward_speed=U)
    tabs = [np.radians([4.0, 6.0])]
    duration = DURATION if mode == "open" else (n + 5) * DT
    run = simulate(
        v,
        Sea.jonswap(hs=2.0, tp=10.0),
        duration=duration,
        dt=DT,
        seed=7,
        controller=(lambda s: tabs) if mode == "controlled" else None,
        recorders=[Recorder()],
    )
    return run.isel(time=slice(0, n))


def _rrd_rows(path) -> dict:
    from collections import Counter

    from rerun.chunk import RrdReader

    counts = Counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "no footer": a legacy scan, which is what a killed file needs
        for ch in RrdReader(str(path)).stream().filter(components="Scalars:scalars", is_static=False):
            counts[ch.entity_path] += ch.num_rows
    return dict(counts)


def _rerun(*args, check=True):
    out = subprocess.run(
        [shutil.which("rerun"), *args],
        capture_output=True,
        text=True,
        env={**os.environ, "CI": "true"},
        timeout=180,
    )
    assert out.returncode == 0 or not check, out.stderr
    return out


@pytest.mark.parametrize("mode", ["open", "controlled"])
def test_a_killed_run_keeps_its_complete_chunks_in_both_sinks(mode, tmp_path):
    """SIGKILL mid-run: the MCAP gives every complete chunk (the run's first samples, exactly,
    with the loss reported), losing no more than the samples not yet handed over (≤ 1 s of wall
    time, or 60 s of simulated time) and its chunks not yet written; the .rrd holds what rerun
    had flushed of each series — rerun reads it, `rerun rrd verify` refuses it for its missing footer, and
    `rerun rrd migrate` rewrites it into a file that verifies, with the same rows."""
    stem = tmp_path / "killed"
    proc = _start(stem, mode)
    reached = 0.0
    try:
        _wait_for(stem.with_suffix(".mcap"), 600_000, proc)
        _wait_for(stem.with_suffix(".rrd"), 600_000, proc)
    finally:
        proc.send_signal(signal.SIGKILL)
        out, _ = proc.communicate(timeout=60)
    assert proc.returncode == -signal.SIGKILL
    reached = max([float(line.split()[1]) for line in out.splitlines() if line.startswith("t ")], default=0.0)
    with pytest.warns(SeakeepWarning, match=rf"recovered \d+ of {int(DURATION / DT) + 1} samples"):
        back = read_log(stem.with_suffix(".mcap"))
    n = back.sizes["time"]
    assert n > 1000
    ref = _reference(mode, n)
    for name in ("position", "velocity", "acceleration", "actuator", "wave_elevation"):
        np.testing.assert_array_equal(back[name].values, ref[name].values, err_msg=name)
    if mode == "controlled":  # the controller printed how far the run had got
        assert back["time"].values[-1] >= reached - (BLOCK_SECONDS + 3 * 5.0)
    rows = _rrd_rows(stem.with_suffix(".rrd"))  # each series up to what rerun had flushed of it
    assert min(rows.values()) > 1000 and max(rows.values()) <= int(DURATION / DT) + 1
    assert abs(rows["/motions/position"] - n) <= (BLOCK_SECONDS + 25.0) / DT  # within what each sink holds
    bad = _rerun("rrd", "verify", str(stem.with_suffix(".rrd")), check=False)
    assert bad.returncode != 0 and "footer" in (bad.stdout + bad.stderr)
    _rerun("rrd", "migrate", str(stem.with_suffix(".rrd")))
    _rerun("rrd", "verify", str(stem.with_suffix(".rrd")))
    assert _rrd_rows(stem.with_suffix(".rrd")) == rows


@pytest.mark.parametrize("mode", ["open", "controlled"])
def test_ctrl_c_finishes_both_files_with_every_sample_handed_over(mode, tmp_path):
    """SIGINT (Ctrl-C) mid-run: the run stops with KeyboardInterrupt, both files are finished —
    the MCAP has its summary and indexes (the indexed reader opens it; the run's summary record
    is missing, so read_log says it is incomplete), the .rrd its footer (`rerun rrd verify`) —
    and the samples are the run's first ones, exactly."""
    stem = tmp_path / "stopped"
    proc = _start(stem, mode)
    try:
        _wait_for(stem.with_suffix(".mcap"), 400_000, proc)
    finally:
        proc.send_signal(signal.SIGINT)
        proc.communicate(timeout=120)
    assert proc.returncode == -signal.SIGINT  # KeyboardInterrupt, after the files were closed
    with open(stem.with_suffix(".mcap"), "rb") as f:
        summary = make_reader(f).get_summary()
    assert summary is not None and summary.statistics.message_count > 0
    with pytest.warns(SeakeepWarning, match="incomplete"):
        back = read_log(stem.with_suffix(".mcap"))
    n = back.sizes["time"]
    assert summary.statistics.channel_message_counts[1] == n  # /motions: every message read back
    ref = _reference(mode, n)
    np.testing.assert_array_equal(back["position"].values, ref["position"].values)
    _rerun("rrd", "verify", str(stem.with_suffix(".rrd")))
    rows = _rrd_rows(stem.with_suffix(".rrd"))
    assert set(rows.values()) == {n}  # the .rrd got every sample the MCAP got
