"""The tidy table of a logged run (seakeep.sim.tidy_table): one row per (sample, field) of every
channel, with values exactly the log's — checked on an MCAP log written through the recorder
interface (random columns, an actuator pair, two points, reward terms) and read back by
read_log."""

import numpy as np
import pytest

from seakeep.errors import InputError
from seakeep.sim import McapRecorder, read_log, tidy_table
from seakeep.sim.recorders import RunHeader
from seakeep.sim.recorders.base import CHANNELS, OPTIONAL
from seakeep.sim.recorders.mcap import TOPICS
from seakeep.sim.tidy import TIDY_COLUMNS

DOFS = ("Heave", "Roll", "Pitch")
INPUTS = ("tab_port", "tab_starboard")
POINTS = {"bow": (16.0, 0.0), "helm": (8.0, 1.0)}
TERMS = ("total", "comfort")
N = 257


def _log(path):
    """A log of N samples of random columns, written in blocks as a run writes them."""
    rng = np.random.default_rng(7)
    t = np.arange(N) * 0.05
    width = {"dof": len(DOFS), "actuator_input": len(INPUTS), "point": len(POINTS), "reward_term": len(TERMS)}
    cols = {c: rng.normal(size=(N,) if ax is None else (N, width[ax])) for c, (ax, _) in CHANNELS.items()}
    cols["reward"] = rng.normal(size=(N, len(TERMS)))
    header = RunHeader(
        dofs=DOFS,
        actuator_inputs=INPUTS,
        points=POINTS,
        dt=0.05,
        attrs={"forward_speed": 10.0, "dt": 0.05, "seed": 3, "n_samples": N},
        reward_terms=TERMS,
    )
    rec = McapRecorder(path)
    rec.start(header)
    for k0 in range(0, N, 100):
        rec.write({"time": t[k0 : k0 + 100], **{c: v[k0 : k0 + 100] for c, v in cols.items()}})
    rec.finish({"msi": np.zeros(len(POINTS)), "msdv": np.zeros(len(POINTS))})
    rec.close()
    return read_log(path)


@pytest.fixture(scope="module")
def logged(tmp_path_factory):
    return _log(tmp_path_factory.mktemp("tidy") / "run.mcap")


def test_one_row_per_sample_and_field(logged):
    table = tidy_table(logged)
    assert tuple(table.columns) == TIDY_COLUMNS
    fields = {
        c: 1 if logged[c].ndim == 1 else logged[c].shape[1] for c in (*CHANNELS, *OPTIONAL) if c in logged
    }
    assert fields["reward"] == len(TERMS)  # the optional channel is there
    assert len(table) == N * sum(fields.values())
    keys = table[["time", "channel", "field"]].astype(str)
    assert not keys.duplicated().any()  # one row per (sample, channel, field)
    counts = table.groupby(["channel", "field"], observed=True).size()
    assert (counts == N).all() and len(counts) == sum(fields.values())


def test_values_are_the_logs_exactly(logged):
    table = tidy_table(logged)
    t = logged["time"].values
    for channel in (*CHANNELS, *OPTIONAL):
        da = logged[channel]
        names = ["elevation"] if da.ndim == 1 else [str(v) for v in logged[da.dims[1]].values]
        for j, field in enumerate(names):
            rows = table[(table["channel"] == channel) & (table["field"] == field)]
            want = da.values if da.ndim == 1 else da.values[:, j]
            np.testing.assert_array_equal(rows["value"].to_numpy(), want)  # bit for bit
            np.testing.assert_array_equal(rows["time"].to_numpy(), t)
            assert set(rows["topic"]) == {next(k for k, (_, c) in TOPICS.items() if channel in c)}


def test_units_follow_the_dof(logged):
    table = tidy_table(logged)
    unit = table.groupby(["channel", "field"], observed=True)["unit"].first()
    assert unit["position", "Heave"] == "m" and unit["position", "Pitch"] == "rad"
    assert unit["velocity", "Roll"] == "rad/s" and unit["acceleration", "Heave"] == "m/s^2"
    assert unit["force", "Heave"] == "N" and unit["force", "Pitch"] == "N m"
    assert unit["actuator", "tab_port"] == "rad" and unit["vertical_acceleration", "helm"] == "m/s^2"
    assert unit["wave_elevation", "elevation"] == "m" and unit["reward", "comfort"] == "1"


def test_the_table_pivots_back_to_the_log(logged):
    wide = tidy_table(logged).pivot_table(
        index="time", columns=["channel", "field"], values="value", observed=True
    )
    np.testing.assert_array_equal(wide["position"][list(DOFS)].to_numpy(), logged["position"].values)


def test_not_a_run_is_refused():
    with pytest.raises(InputError, match="needs a run"):
        tidy_table({"position": [1.0]})
