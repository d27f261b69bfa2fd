"""Run logs: simulate → MCAP → read_log gives the run back; damaged files are recovered or refused.

Oracles: the simulated Dataset itself (exact float64 round trip), the mcap package's own
reader for the file's structure (schemas, channels, message counts, time order), and files
damaged on purpose.
"""

import json
import math

import numpy as np
import pytest

from seakeep.errors import LogFileError, SeakeepWarning
from seakeep.sim import McapRecorder, Sea, default_vessel, read_log, simulate

U = 0.57 * math.sqrt(9.81 * 40.0)
SAMPLED = (
    "/motions",
    "/waves",
    "/actuators",
    "/controller",
    "/comfort",
    "/vessel/pose",
)  # a message per sample each


@pytest.fixture(scope="module")
def logged(tmp_path_factory):
    path = tmp_path_factory.mktemp("log") / "run.mcap"
    v = default_vessel(forward_speed=U)
    tabs = [np.radians([4.0, 6.0])]
    run = simulate(
        v,
        Sea.jonswap(hs=2.0, tp=10.0),
        duration=30.0,
        dt=0.05,
        seed=7,
        controller=lambda state: tabs,
        recorders=[McapRecorder(path, chunk_size=16384)],
    )
    return run, path


def test_mcap_round_trip_is_exact(logged):
    run, path = logged
    back = read_log(path)
    assert set(back.data_vars) == set(run.data_vars)
    for name in run.data_vars:
        np.testing.assert_array_equal(back[name].values, run[name].values, err_msg=name)
    np.testing.assert_array_equal(back["time"].values, run["time"].values)
    assert list(back["dof"].values) == list(run["dof"].values)
    assert back.attrs["seed"] == 7 and back.attrs["forward_speed"] == run.attrs["forward_speed"]
    assert np.abs(run["actuator"].values[-1] - np.radians([4.0, 6.0])).max() < 1e-12


def test_the_file_is_self_describing_mcap(logged):
    """Read with the mcap package's indexed reader and decoded by ``mcap-protobuf-support`` from
    the file's own schemas (FileDescriptorSets): one protobuf channel per group and the official
    Foxglove schemas, a message per sample on each, in time order, chunked and compressed, the
    values the run's exactly, the units and signs in the schema, the run's header in metadata."""
    from google.protobuf import descriptor_pb2
    from mcap.reader import make_reader
    from mcap_protobuf.decoder import DecoderFactory

    run, path = logged
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        topics = {c.topic: summary.schemas[c.schema_id] for c in summary.channels.values()}
        assert set(topics) == set(SAMPLED) | {"/vessel/hull", "/log"}
        assert topics["/vessel/pose"].name == "foxglove.FrameTransform"
        assert topics["/vessel/hull"].name == "foxglove.SceneUpdate" and topics["/log"].name == "foxglove.Log"
        assert all(s.encoding == "protobuf" for s in topics.values())
        assert all(c.message_encoding == "protobuf" for c in summary.channels.values())
        counts = {summary.channels[c].topic: n for c, n in summary.statistics.channel_message_counts.items()}
        assert counts == {**{t: run.sizes["time"] for t in SAMPLED}, "/vessel/hull": 1, "/log": 1}
        hull = [m for _, _, _, m in reader.iter_decoded_messages(topics=["/vessel/hull"])][0]
        tri = hull.entities[0].triangles[0]
        assert hull.entities[0].frame_id == "vessel" and len(tri.indices) % 3 == 0
        assert max(tri.indices) == len(tri.points) - 1
        assert len(summary.chunk_indexes) > 1 and all(c.compression == "zstd" for c in summary.chunk_indexes)
        msgs = list(reader.iter_decoded_messages(topics=["/motions", "/vessel/pose", "/comfort"]))
        motions = [(m.log_time, d) for _, ch, m, d in msgs if ch.topic == "/motions"]
        times = [t for t, _ in motions]
        assert times == sorted(times) and times[1] - times[0] == 50_000_000  # ns of simulated time
        heave = np.array([d.position.Heave for _, d in motions])
        np.testing.assert_array_equal(heave, run["position"].sel(dof="Heave").values)
        np.testing.assert_array_equal([d.time for _, d in motions], run["time"].values)
        bow = [d.vertical_acceleration.bow for _, ch, _, d in msgs if ch.topic == "/comfort"]
        np.testing.assert_array_equal(bow, run["vertical_acceleration"].sel(point="bow").values)
        poses = [(m.log_time, d) for _, ch, m, d in msgs if ch.topic == "/vessel/pose"]
        assert all(d.timestamp.seconds * 10**9 + d.timestamp.nanos == t for t, d in poses)
        np.testing.assert_array_equal([d.translation.z for _, d in poses], heave)
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
        assert json.loads(meta["seakeep.run"]["header"])["dofs"] == ["Heave", "Pitch"]
        fds = descriptor_pb2.FileDescriptorSet.FromString(topics["/motions"].data)
        docs = {tuple(loc.path): loc.leading_comments for loc in fds.file[0].source_code_info.location}
        assert "rad" in docs[(4, 0, 2, 1)] and "bow down" in docs[(4, 0, 2, 1)]  # position: units and signs


def test_the_message_layout_is_protobufs_own(logged):
    """The numpy-built payloads are byte for byte what the protobuf runtime serialises for the
    same values (the seakeep message with every field set, the Foxglove pose), and decode back."""
    from google.protobuf import descriptor_pool, message_factory
    from google.protobuf.descriptor_pb2 import FileDescriptorSet

    from seakeep.sim.recorders.mcap import foxglove_schema
    from seakeep.sim.recorders.protowire import FixedLayout, frame_transforms, seakeep_descriptor_set

    fds = FileDescriptorSet.FromString(
        seakeep_descriptor_set(
            "Motions",
            [("time", None), ("position", "Dofs"), ("force", "Dofs")],
            {"Dofs": ("Heave", "Pitch")},
            {},
        )
    )
    pool = descriptor_pool.DescriptorPool()
    pool.Add(fds.file[0])
    cls = message_factory.GetMessageClass(pool.FindMessageTypeByName("seakeep.Motions"))
    vals = np.random.default_rng(1).standard_normal((5, 5))
    vals[2, 1:3] = 0.0  # explicit zeros: written all the same (proto3 parsers accept them)
    rows = FixedLayout.of([(1, None), (2, 2), (3, 2)]).encode(vals)
    for row, v in zip(rows, vals):
        msg = cls.FromString(row.tobytes())
        assert [msg.time, msg.position.Heave, msg.position.Pitch, msg.force.Heave, msg.force.Pitch] == list(v)
        if np.all(v):
            assert msg.SerializeToString() == row.tobytes()
    np.testing.assert_array_equal(FixedLayout.of([(1, None), (2, 2), (3, 2)]).decode(rows), vals)
    ns = np.array([0, 5, 127_000_000, 1_000_000_000, 129_999_999_999, 10_800_000_000_000, 2**63 - 1])
    pose = np.random.default_rng(2).standard_normal((ns.size, 7))
    rows = frame_transforms(ns, pose)  # one width for all: the Timestamp padded by an unknown field
    ft = foxglove_schema("FrameTransform")
    for row, t, p in zip(rows, ns, pose):
        ref = ft(parent_frame_id="world", child_frame_id="vessel")
        ref.timestamp.seconds, ref.timestamp.nanos = int(t // 10**9), int(t % 10**9)
        ref.translation.x, ref.translation.y, ref.translation.z = p[:3]
        ref.rotation.x, ref.rotation.y, ref.rotation.z, ref.rotation.w = p[3:]
        got = ft.FromString(row.tobytes())
        got.DiscardUnknownFields()  # the padding
        assert got == ref and got.SerializeToString() == ref.SerializeToString()


@pytest.mark.parametrize("fraction", [0.1, 0.33, 0.5, 0.77, 0.999])
def test_a_truncated_log_gives_its_complete_chunks_and_says_what_was_lost(logged, tmp_path, fraction):
    """Cut anywhere: the samples of every complete chunk before the cut come back, exactly, and
    the warning says how many of the run's samples that is (a cut in the summary section loses
    the summary and indexes, not a sample)."""
    run, path = logged
    data = path.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(len(data) * fraction)])
    with pytest.warns(SeakeepWarning, match=rf"recovered \d+ of {run.sizes['time']} samples"):
        back = read_log(cut)
    n = back.sizes["time"]
    assert 0.8 * fraction * run.sizes["time"] - 60 < n <= run.sizes["time"]  # cut in the summary: all samples
    np.testing.assert_array_equal(back["position"].values, run["position"].values[:n])
    np.testing.assert_array_equal(back["actuator"].values, run["actuator"].values[:n])


def test_rerun_mcap_check_accepts_the_file_and_rejects_a_cut_one(logged, tmp_path):
    """rerun's own MCAP reader (`rerun mcap check`, in the rerun-sdk wheel): every topic ok;
    a truncated copy fails there (and passes with --recover)."""
    import os
    import shutil
    import subprocess

    run, path = logged
    env = {**os.environ, "CI": "true"}
    exe = shutil.which("rerun")
    assert exe, "the rerun CLI ships with rerun-sdk"
    ok = subprocess.run(
        [exe, "mcap", "check", str(path)], capture_output=True, text=True, env=env, timeout=120
    )
    assert ok.returncode == 0, ok.stderr
    for topic in SAMPLED:
        assert any(line.split()[:1] == ["ok"] and topic in line for line in ok.stdout.splitlines()), ok.stdout
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(path.read_bytes()[:-100])
    bad = subprocess.run(
        [exe, "mcap", "check", str(cut)], capture_output=True, text=True, env=env, timeout=120
    )
    assert bad.returncode != 0


def test_files_that_are_not_run_logs_are_refused_clearly(tmp_path):
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(np.random.default_rng(0).bytes(4096))
    with pytest.raises(LogFileError, match="not an MCAP file"):
        read_log(junk)
    assert issubclass(LogFileError, ValueError)


def test_foxgloves_reader_reads_the_file(logged):
    """@mcap/core (the reader Foxglove uses, installed from the npm registry by `npm ci`) finds
    the same schemas, channels, counts and time order, and decodes every payload with protobufjs
    from the file's own schemas, as Foxglove does."""
    import shutil
    import subprocess
    from pathlib import Path

    run, path = logged
    js = Path(__file__).parent / "js"
    if not (js / "node_modules" / "@mcap" / "core").exists():
        subprocess.run(
            [shutil.which("npm") or "npm", "ci", "--prefix", str(js), "--no-audit", "--no-fund"],
            check=True,
            capture_output=True,
            timeout=300,
        )
    out = subprocess.run(
        ["node", str(js / "check_mcap.mjs"), str(path)], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stdout + out.stderr
    rep = json.loads(out.stdout)
    n = run.sizes["time"]
    assert rep["messageCounts"] == {**{t: n for t in SAMPLED}, "/vessel/hull": 1, "/log": 1}
    assert all(rep["timeOrdered"].values()) and rep["chunkCompressions"] == ["zstd"] and rep["chunkCount"] > 1
    assert {s["name"] for s in rep["schemas"]} >= {"seakeep.Motions", "foxglove.FrameTransform"}
    assert rep["metadata"] == ["seakeep.run", "seakeep.summary"]
    assert int(rep["lastLogTime"]) == int(round(run["time"].values[-1] * 1e9))
    second = rep["sample"]["/motions"][1]
    assert second["position"]["Heave"] == run["position"].values[1, 0] and second["time"] == 0.05
    pose = rep["sample"]["/vessel/pose"][1]
    assert pose["timestamp"] == {"seconds": 0, "nanos": 50_000_000} and pose["child_frame_id"] == "vessel"
    assert pose["translation"]["z"] == run["position"].values[1, 0]


_KILLED = """
import math, sys, numpy as np
from seakeep.sim import McapRecorder, Sea, default_vessel, simulate
v = default_vessel(forward_speed=0.57 * math.sqrt(9.81 * 40.0))
print("start", flush=True)
simulate(v, Sea.jonswap(hs=2.0, tp=10.0), duration=3600.0, dt=0.05, seed=7,
         controller=lambda s: [np.radians([4.0, 6.0])],
         recorders=[McapRecorder(sys.argv[1], chunk_size=16384)])
"""


def test_a_killed_run_keeps_its_complete_chunks(logged, tmp_path):
    """A controlled run killed with SIGKILL mid-way: every complete chunk is recovered, the loss
    is reported, and what is recovered is the run's beginning, exactly."""
    import os
    import signal
    import subprocess
    import sys
    import time

    run, _ = logged  # the same vessel, sea, seed and controller: its first 30 s are the reference
    path = tmp_path / "killed.mcap"
    proc = subprocess.Popen(
        [sys.executable, "-c", _KILLED, str(path)], stdout=subprocess.PIPE, text=True, env=dict(os.environ)
    )
    try:
        assert proc.stdout.readline().strip() == "start"
        deadline = time.monotonic() + 120
        while (not path.exists() or path.stat().st_size < 400_000) and time.monotonic() < deadline:
            time.sleep(0.05)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    with pytest.warns(SeakeepWarning, match=r"recovered \d+ of 72001 samples"):
        back = read_log(path)
    n = back.sizes["time"]
    assert n > run.sizes["time"]  # more than 30 s were written before the kill
    np.testing.assert_array_equal(back["position"].values[: run.sizes["time"]], run["position"].values)


def _rrd_rows(path, component):
    from collections import Counter

    from rerun.chunk import RrdReader

    counts = Counter()
    for ch in RrdReader(str(path)).store().stream().filter(components=component, is_static=False):
        counts[ch.entity_path] += ch.num_rows
    return counts


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """The same controlled run to both sinks at once."""
    import os

    from seakeep.sim import RerunRecorder

    os.environ.setdefault("CI", "true")
    folder = tmp_path_factory.mktemp("both")
    v = default_vessel(forward_speed=U)
    run = simulate(
        v,
        Sea.jonswap(hs=2.0, tp=10.0),
        duration=30.0,
        dt=0.05,
        seed=7,
        controller=lambda state: [np.radians([4.0, 6.0])],
        recorders=[RerunRecorder(folder / "run.rrd"), McapRecorder(folder / "run.mcap")],
    )
    return run, folder


def test_rrd_holds_every_sample_of_every_channel(recorded):
    """Read back with rerun's own reader (rerun.chunk.RrdReader): every scalar series has one row
    per sample, the pose one per sample, the wave patch 4 frames a second; `rerun rrd verify`
    accepts the file (it has its footer)."""
    import os
    import shutil
    import subprocess

    run, folder = recorded
    n = run.sizes["time"]
    rows = _rrd_rows(folder / "run.rrd", "Scalars:scalars")
    want = [f"/motions/{g}" for g in ("position", "velocity", "acceleration", "force")]
    want += [
        "/waves/elevation",
        "/actuators/deflection",
        "/controller/command",
        "/comfort/vertical_acceleration",
    ]
    assert dict(rows) == {e: n for e in want}
    assert _rrd_rows(folder / "run.rrd", "Transform3D:translation") == {"/world/vessel": n}
    assert _rrd_rows(folder / "run.rrd", "Mesh3D:vertex_positions") == {"/world/waves": 4 * 30 + 1}
    out = subprocess.run(
        [shutil.which("rerun"), "rrd", "verify", str(folder / "run.rrd")],
        capture_output=True,
        text=True,
        env={**os.environ, "CI": "true"},
        timeout=120,
    )
    assert out.returncode == 0, out.stderr


def test_rrd_values_are_the_runs(recorded):
    """The heave series and the pose's translation in the .rrd are the run's (float64 scalars
    exactly; the pose is stored as float32)."""
    from rerun.chunk import RrdReader

    run, folder = recorded
    store = RrdReader(str(folder / "run.rrd")).store().stream()
    pos = [
        c
        for c in store.filter(components="Scalars:scalars", is_static=False)
        if c.entity_path == "/motions/position"
    ]
    got = np.concatenate([np.asarray(c.to_record_batch().column("Scalars:scalars").flatten()) for c in pos])
    np.testing.assert_array_equal(got.reshape(-1, run.sizes["dof"]), run["position"].values)


def test_a_run_through_the_step_api_logs_as_simulate_does(logged, tmp_path):
    """StepLog (the envs' way): the same vessel, sea, seed and commands stepped by hand and logged
    read back equal to simulate()'s run, summary included; the reward terms given per step come
    back on their own channel."""
    from seakeep.sim import Simulator, StepLog

    run, _ = logged
    v = default_vessel(forward_speed=U)
    sea = Sea.jonswap(hs=2.0, tp=10.0)
    from seakeep.sim.waves import realize

    rz = realize(v, sea, rng=None, seed=7, n_components=200)
    sim = Simulator(v, rz, 0.05)
    tabs = [np.radians([4.0, 6.0])]
    with StepLog(
        sim,
        [McapRecorder(tmp_path / "steps.mcap")],
        sea=sea,
        seed=7,
        n_components=200,
        reward_terms=("reward", "heave"),
    ) as log:
        st = sim.state
        for k in range(run.sizes["time"]):
            last = k == run.sizes["time"] - 1
            log.add(st, None if last else tabs, reward=(-(st["position"][0] ** 2), st["position"][0]))
            if not last:
                st = sim.step(tabs)
    back = read_log(tmp_path / "steps.mcap")
    for name in (
        "position",
        "velocity",
        "acceleration",
        "force",
        "wave_elevation",
        "actuator",
        "vertical_acceleration",
        "msi",
        "msdv",
    ):
        np.testing.assert_allclose(back[name].values, run[name].values, rtol=0, atol=1e-12, err_msg=name)
    np.testing.assert_array_equal(back["command"].values[:-1], run["command"].values[:-1])
    np.testing.assert_allclose(
        back["reward"].sel(reward_term="heave").values, run["position"].values[:, 0], rtol=0, atol=1e-12
    )  # the reward channel: the /reward topic
    assert list(back["reward_term"].values) == ["reward", "heave"]


def test_a_run_stopped_by_an_exception_leaves_finished_files(tmp_path):
    """A controller that raises at t = 12 s: the exception reaches the caller, and both files are
    finished — the MCAP has its summary and indexes (mcap's indexed reader opens it) and every
    sample up to the stop (not only the full blocks), the .rrd its footer (`rerun rrd verify`)."""
    import os
    import shutil
    import subprocess

    from mcap.reader import make_reader

    from seakeep.sim import RerunRecorder

    v = default_vessel(forward_speed=U)

    def controller(state):
        if state["time"] >= 12.0:
            raise RuntimeError("controller failed")
        return [np.radians([5.0, 5.0])]

    with pytest.raises(RuntimeError, match="controller failed"):
        simulate(
            v,
            Sea.jonswap(hs=2.0, tp=10.0),
            duration=30.0,
            dt=0.05,
            seed=3,
            controller=controller,
            recorders=[McapRecorder(tmp_path / "stop.mcap"), RerunRecorder(tmp_path / "stop.rrd")],
        )
    with open(tmp_path / "stop.mcap", "rb") as f:
        assert make_reader(f).get_summary() is not None
    with pytest.warns(SeakeepWarning, match="incomplete"):
        back = read_log(tmp_path / "stop.mcap")
    assert (
        back.sizes["time"] == 241
    )  # every sample reached, 0 … 12 s (the state at 12 s is logged, then the raise)
    assert back["time"].values[-1] == pytest.approx(12.0)
    out = subprocess.run(
        [shutil.which("rerun"), "rrd", "verify", str(tmp_path / "stop.rrd")],
        capture_output=True,
        text=True,
        env={**os.environ, "CI": "true"},
        timeout=120,
    )
    assert out.returncode == 0, out.stderr


def test_a_sink_failing_to_start_or_close_leaves_the_others_finished(tmp_path):
    """A recorder whose start raises: the MCAP sink started before it is closed (its file has its
    summary); a recorder whose close raises: the MCAP sink after it is still closed."""
    from mcap.reader import make_reader

    from seakeep.sim.recorders import Recorder

    class BadStart(Recorder):
        def start(self, header):
            raise RuntimeError("no start")

    class BadClose(Recorder):
        def close(self):
            raise RuntimeError("no close")

    v = default_vessel(forward_speed=U)
    for bad, path in ((BadStart(), tmp_path / "a.mcap"), (BadClose(), tmp_path / "b.mcap")):
        recs = [McapRecorder(path), bad] if isinstance(bad, BadStart) else [bad, McapRecorder(path)]
        with pytest.raises(RuntimeError):
            simulate(v, None, duration=2.0, dt=0.05, recorders=recs)
        with open(path, "rb") as f:
            assert make_reader(f).get_summary() is not None


def test_an_env_episode_log_converts_to_rerun_but_is_not_resimulated(tmp_path):
    """An env episode (waves drawn from the env's generator, no seed): replay converts it to
    rerun, reward plots included, and --resimulate says why it cannot rebuild the waves."""
    import os

    from seakeep.envs import TrimTabEnv
    from seakeep.envs.wrappers import RerunLogging
    from seakeep.errors import LogFileError
    from seakeep.sim.replay import resimulate, to_rerun

    os.environ.setdefault("CI", "true")
    env = RerunLogging(TrimTabEnv(), tmp_path, mcap=True)
    env.reset(seed=3)
    for _ in range(40):
        env.step(np.zeros(2, np.float32))
    env.close()
    to_rerun(tmp_path / "episode_0000.mcap", tmp_path / "again.rrd")
    assert _rrd_rows(tmp_path / "again.rrd", "Scalars:scalars")["/reward"] == 41
    with pytest.raises(LogFileError, match="without a seed"):
        resimulate(tmp_path / "episode_0000.mcap")
