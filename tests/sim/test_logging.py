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


@pytest.fixture(scope="module", autouse=True)
def _cache(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    mp.setenv("SEAKEEP_CACHE", str(tmp_path_factory.mktemp("seakeep-cache")))
    yield
    mp.undo()


@pytest.fixture(scope="module")
def logged(tmp_path_factory):
    path = tmp_path_factory.mktemp("log") / "run.mcap"
    v = default_vessel(forward_speed=U)
    tabs = [np.radians([4.0, 6.0])]
    run = simulate(v, Sea.jonswap(hs=2.0, tp=10.0), duration=30.0, dt=0.05, seed=7,
                   controller=lambda state: tabs, recorders=[McapRecorder(path, chunk_size=16384)])
    return run, path


def test_mcap_round_trip_is_exact(logged):
    run, path = logged
    back = read_log(path)
    for name in ("position", "velocity", "acceleration", "force", "wave_elevation", "actuator",
                 "vertical_acceleration", "msi", "msdv"):
        np.testing.assert_array_equal(back[name].values, run[name].values, err_msg=name)
    np.testing.assert_array_equal(back["time"].values, run["time"].values)
    assert list(back["dof"].values) == list(run["dof"].values)
    assert back.attrs["seed"] == 7 and back.attrs["forward_speed"] == run.attrs["forward_speed"]
    assert np.abs(run["actuator"].values[-1] - np.radians([4.0, 6.0])).max() < 1e-12


def test_the_file_is_self_describing_mcap(logged):
    """Read with the mcap package's indexed reader: one JSON-schema channel per group and the
    Foxglove pose, a message per sample on each, in time order, chunked and compressed, the
    run's header in a metadata record."""
    from mcap.reader import make_reader

    run, path = logged
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        topics = {c.topic: summary.schemas[c.schema_id] for c in summary.channels.values()}
        assert set(topics) == {"/motions", "/waves", "/actuators", "/comfort", "/vessel/pose"}
        assert topics["/vessel/pose"].name == "foxglove.FrameTransform"
        for sch in topics.values():
            assert sch.encoding == "jsonschema" and "properties" in json.loads(sch.data)
        counts = summary.statistics.channel_message_counts
        assert set(counts.values()) == {run.sizes["time"]}
        assert len(summary.chunk_indexes) > 1 and all(c.compression == "zstd" for c in summary.chunk_indexes)
        times = [m.log_time for _, ch, m in reader.iter_messages(topics=["/motions"])]
        assert times == sorted(times) and times[1] - times[0] == 50_000_000  # ns of simulated time
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
        assert json.loads(meta["seakeep.run"]["header"])["dofs"] == ["Heave", "Pitch"]
        desc = json.loads(topics["/motions"].data)["properties"]["position"]["description"]
        assert "rad" in desc and "bow down" in desc  # units and signs in the schema


def test_a_truncated_log_gives_its_complete_chunks_and_says_what_was_lost(logged, tmp_path):
    run, path = logged
    data = path.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) // 2])
    with pytest.warns(SeakeepWarning, match="incomplete"):
        back = read_log(cut)
    n = back.sizes["time"]
    assert 0 < n < run.sizes["time"]
    np.testing.assert_array_equal(back["position"].values, run["position"].values[:n])


def test_files_that_are_not_run_logs_are_refused_clearly(tmp_path):
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(np.random.default_rng(0).bytes(4096))
    with pytest.raises(LogFileError, match="not an MCAP file"):
        read_log(junk)
    assert issubclass(LogFileError, ValueError)
