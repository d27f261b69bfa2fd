"""The command line refuses bad input before any work, with one line that says what it got, what it
expected and how to fix it (issue 20); and every file it writes opens again.

Commands run in-process (``seakeep.cli.main``); where a refusal must come before the work, the
work is replaced by a function that fails the test if it is called.
"""

import argparse
import math
import os
import re

import numpy as np
import pytest

from seakeep.cli import main
from seakeep.cli.common import check_output_path, write_netcdf
from seakeep.cli.config import MAX_SEED, SimulationConfig
from seakeep.cli.parser import build_parser
from seakeep.errors import InputError
from seakeep.hydro import Hull

#: A good configuration: table -> key -> the value as written in TOML.
BASE = {
    "vessel": {"fn": "0.57"},
    "sea": {"kind": '"jonswap"', "hs": "1.5", "tp": "10.0"},
    "run": {"duration": "10.0", "dt": "0.05", "seed": "3", "n_components": "50"},
}


def _toml(changes=(), drop=()) -> str:
    """BASE with ``changes`` ((table, key, value as TOML) each) and without ``drop`` ((table,
    key), or (table, None) for the whole table), as TOML text."""
    tables = {t: dict(kv) for t, kv in BASE.items()}
    for table, key in drop:
        if key is None:
            del tables[table]
        else:
            del tables[table][key]
    for table, key, value in changes:
        tables.setdefault(table, {})[key] = value
    return "\n".join(f"[{t}]\n" + "".join(f"{k} = {v}\n" for k, v in kv.items()) for t, kv in tables.items())


GOOD = _toml()


def _cli(capsys, *argv):
    """(exit code, stdout, stderr) of ``seakeep ARGV`` run in-process."""
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def _refused(capsys, *argv, says=()):
    """Run ``seakeep ARGV``, expect exit code 2 and one error line holding each of ``says``."""
    code, out, err = _cli(capsys, *argv)
    assert code == 2, (out, err)
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and "error:" in lines[0] and "Traceback" not in err, err
    for s in says:
        assert s in lines[0], (s, lines[0])
    return lines[0]


def _no_work(monkeypatch, module, *names):
    """Replace ``module.name`` for each name by a function that fails the test when called."""

    def fail(*args, **kwargs):
        raise AssertionError(f"the work started ({module}) although the input is bad")

    for name in names:
        monkeypatch.setattr(f"{module}.{name}", fail)


@pytest.fixture
def config(tmp_path):
    """A function writing a configuration file (text) and returning its path."""

    def write(text, name="run.toml"):
        p = tmp_path / name
        p.write_text(text)
        return p

    return write


@pytest.fixture
def no_simulation(monkeypatch):
    _no_work(monkeypatch, "seakeep.cli.simulate", "vessel_of", "simulate")


# --- item 1: configurations ----------------------------------------------------------------------


def test_config_missing_tables_and_keys_are_all_named(capsys, config, no_simulation):
    line = _refused(capsys, "simulate", config(_toml(drop=[("vessel", None), ("sea", None)])))
    assert "2 problems" in line and "missing table [vessel]" in line and "missing table [sea]" in line
    line = _refused(capsys, "simulate", config(_toml(drop=[("sea", "hs"), ("sea", "tp")])))
    assert "[sea] is missing hs, tp" in line and "hs = 2.0" in line and "tp = 10.0" in line
    line = _refused(
        capsys, "simulate", config(_toml([("sea", "kind", '"regular"')], [("sea", "hs"), ("sea", "tp")]))
    )
    assert "[sea] is missing amplitude, omega" in line
    line = _refused(
        capsys, "simulate", config(_toml(drop=[("vessel", "fn")], changes=[("vessel", "theory", '"stf"')]))
    )
    assert "[vessel] gives no speed" in line and "fn, speed [m/s], speed_kn" in line
    with pytest.raises(InputError, match=r"hull needs vcg"):
        SimulationConfig.from_toml(config(_toml([("vessel", "hull", '"h.toml"')])))


@pytest.mark.parametrize(
    "table, key, value, says",
    [
        ("sea", "hs", "true", "[sea] hs = true (a boolean) is not a number > 0"),
        ("sea", "hs", '"2"', '[sea] hs = "2" (a string) is not a number > 0'),
        ("sea", "tp", "nan", "[sea] tp = nan (not finite) is not a number > 0"),
        ("sea", "gamma", "0.5", "[sea] gamma = 0.5 (a float) is not a number >= 1"),
        ("run", "seed", "3.5", "[run] seed = 3.5 (a float) is not an integer 0 <= seed <= 2147483647"),
        ("run", "seed", "true", "[run] seed = true (a boolean) is not an integer"),
        ("run", "n_components", "50.0", "[run] n_components = 50.0 (a float) is not an integer >= 1"),
        ("run", "duration", "false", "[run] duration = false (a boolean) is not a number > 0"),
        ("vessel", "fn", "true", "[vessel] fn = true (a boolean) is not a number > 0"),
        (
            "vessel",
            "dofs",
            '"Heave"',
            '[vessel] dofs = "Heave" (a string) is not a non-empty list of distinct',
        ),
        ("vessel", "dofs", '["Heave", "Heave"]', "is not a non-empty list of distinct DOF names"),
        ("vessel", "course_keeping", "-5", "[vessel] course_keeping = -5 (an integer) is not a number > 0"),
        ("vessel", "theory", "2", "[vessel] theory = 2 (an integer) is not a string"),
        ("outputs", "points", "{ bow = [16.0] }", "[outputs] points = { bow = [16.0] } (a table) is not"),
        (
            "outputs",
            "variables",
            '"position"',
            '[outputs] variables = "position" (a string) is not a non-empty',
        ),
        ("controller", "kind", '"pid"', '[controller] kind = "pid" is not "none" or "fixed"'),
    ],
)
def test_config_types_are_checked_not_coerced(capsys, config, no_simulation, table, key, value, says):
    """A boolean is not a number, 3.5 is not an integer: each is named with its table, what was
    expected and (for a wrong kind) an example to write instead."""
    line = _refused(capsys, "simulate", config(_toml([(table, key, value)])), says=(says,))
    assert "1 problem:" in line and ("write e.g." in line or key == "kind")


def test_config_problems_are_named_together(capsys, config, no_simulation):
    text = _toml([("sea", "hs", "true"), ("run", "seed", "3.5")])
    line = _refused(capsys, "simulate", config(text), says=("2 problems", "hs = true", "seed = 3.5"))
    assert line.index("hs = true") < line.index("seed = 3.5")


@pytest.mark.parametrize("seed", [-3, -1, 2**31, 2**63, 10**30])
def test_config_seed_outside_the_range_is_refused(capsys, config, no_simulation, seed):
    """numpy's default_rng needs seed >= 0; the run's file keeps the seed as a 32-bit integer
    attribute (as the NetCDF-3 files of earlier versions had to): 0 <= seed <= 2**31 - 1 is the range
    both take."""
    line = _refused(capsys, "simulate", config(_toml([("run", "seed", str(seed))])))
    assert f"seed = {seed} (an integer) is not an integer 0 <= seed <= {MAX_SEED}" in line
    assert "32-bit integer" in line and "default_rng" in line


@pytest.mark.parametrize("seed", [0, MAX_SEED])
def test_config_seed_at_the_ends_of_the_range_is_taken(config, seed):
    cfg = SimulationConfig.from_toml(config(_toml([("run", "seed", str(seed))])))
    assert cfg.run.seed == seed and type(cfg.run.seed) is int


@pytest.mark.parametrize(
    "changes, says",
    [
        (
            [("sea", "kind", '"regular"'), ("sea", "amplitude", "0.5"), ("sea", "omega", "1.0")],
            "[sea] hs, tp are not used",
        ),
        ([("sea", "kind", '"pierson_moskowitz"'), ("sea", "gamma", "2.0")], "[sea] gamma is not used"),
        ([("vessel", "vcg", "0.3")], "[vessel] vcg is not used without a hull file"),
        ([("controller", "deflection_deg", "5.0")], "[controller] deflection_deg is not used"),
        ([("vessel", "speed", "10.0")], "[vessel] gives fn and speed; give exactly one"),
        ([("run", "dt", "20.0")], "dt = 20.0 s is longer than duration = 10.0 s"),
        ([("sea", "height", "2.0")], "unknown key(s) ['height'] in [sea]"),
        ([("wind", "speed", "2.0")], "unknown table(s) ['wind']"),
    ],
)
def test_config_keys_that_would_be_ignored_are_refused(capsys, config, no_simulation, changes, says):
    _refused(capsys, "simulate", config(_toml(changes)), says=(says,))


def test_config_that_is_not_a_table_is_refused(capsys, config, no_simulation):
    _refused(capsys, "simulate", config("vessel = 3\n"), says=("vessel = 3 (an integer) is not a table",))


def test_config_binary_file_folder_or_missing_file_is_refused(capsys, tmp_path, no_simulation):
    binary = tmp_path / "run.toml"
    binary.write_bytes(bytes(range(256)))
    _refused(capsys, "simulate", binary, says=("not a text file", "is not UTF-8"))
    nul = tmp_path / "nul.toml"
    nul.write_bytes(b"a = 1\x00\x00")
    _refused(capsys, "simulate", nul, says=("not valid TOML",))
    _refused(capsys, "simulate", tmp_path, says=("is a folder; expected a file",))
    _refused(capsys, "simulate", tmp_path / "none.toml", says=("no such file",))


def test_config_hull_file_is_checked_before_the_run(capsys, tmp_path, config, no_simulation):
    text = _toml([("vessel", "hull", '"hulls/h.toml"'), ("vessel", "vcg", "0.3")])
    _refused(capsys, "simulate", config(text), says=('[vessel] hull = "hulls/h.toml"', "does not exist"))
    (tmp_path / "hulls" / "h.toml").mkdir(parents=True)
    _refused(capsys, "simulate", config(text), says=("is a folder",))


def test_simulate_refuses_what_a_run_cannot_give_before_building_the_vessel(
    capsys, tmp_path, config, no_simulation
):
    Hull.wigley(length=20.0, beam=2.0, draft=1.25).to_file(tmp_path / "w.toml")
    fixed = [("controller", "kind", '"fixed"'), ("controller", "deflection_deg", "5.0")]
    text = _toml([("vessel", "hull", '"w.toml"'), ("vessel", "vcg", "0.3"), *fixed])
    _refused(capsys, "simulate", config(text), says=("has no transom", "no trim tabs"))
    text = _toml([("outputs", "variables", '["position", "heave_rms"]')])
    _refused(capsys, "simulate", config(text), says=("['heave_rms'] are not in a run",))
    _refused(capsys, "simulate", config(_toml([("sea", "spreading", "0")])), says=("spreading",))


def test_a_spread_sea_builds_the_vessel_with_headings_that_cover_the_spread(monkeypatch, config):
    """A [sea] spreading used to fail after the vessel build (its excitation known at one heading
    only): the vessel is now built with headings spanning the spread."""
    import seakeep.cli.simulate as sim_cli

    got = {}
    monkeypatch.setattr(sim_cli, "default_vessel", lambda **kw: got.update(kw) or "vessel")
    cfg = SimulationConfig.from_toml(config(_toml([("sea", "spreading", "10.0")])))
    assert sim_cli.vessel_of(cfg) == ("vessel", None)
    deg = np.degrees(got["headings"])
    np.testing.assert_allclose(deg, np.arange(105.0, 256.0, 15.0))
    assert sim_cli.headings_of(SimulationConfig.from_toml(config(GOOD))) == (math.pi,)


# --- item 2: output paths ------------------------------------------------------------------------


def _subparsers():
    """{command name (env commands as "env evaluate"): its parser}."""
    out = {}

    def walk(parser, prefix):
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for name, sub in action.choices.items():
                    out[f"{prefix}{name}"] = sub
                    walk(sub, f"{prefix}{name} ")

    walk(build_parser(), "")
    return out


def test_every_output_option_is_declared_for_the_check():
    """Every option that takes a file name to write (its metavar ends in an extension) is listed in
    its command's ``output_options``, which ``check_outputs`` checks before the work."""
    found = {}
    for name, sub in _subparsers().items():
        declared = set(sub.get_default("output_options") or ())
        for action in sub._actions:
            if action.option_strings and re.search(r"\.\w+$", str(action.metavar or "")):
                flag = max(action.option_strings, key=len)
                assert flag in declared, f"seakeep {name} {flag} is an output but not in output_options"
                found.setdefault(name, set()).add(flag)
        assert declared <= found.get(name, set()), (name, declared)
    assert found["simulate"] == {"--output", "--mcap", "--rrd", "--plot"} and found["replay"] == {
        "--rrd",
        "--plot",
    }
    assert _subparsers()["demo"].get_default("output_folders") == ("--out",)


def _inputs(tmp_path):
    """Valid inputs for every command, so that only the output path is bad."""
    cfg = tmp_path / "run.toml"
    cfg.write_text(GOOD)
    return {"config": cfg, "file": tmp_path / "any.nc"}


# command argv (before the output option), the output option, the module and the work it must not reach
OUTPUTS = [
    (["hull", "--default"], "--plot", "seakeep.cli.hull", ("report", "plot_hull")),
    (["hydro", "--default", "--fn", "0.5", "--quiet"], "-o", "seakeep.cli.hydro", ("hydro_run",)),
    (["hydro", "--default", "--fn", "0.5", "--quiet"], "--plot", "seakeep.cli.hydro", ("hydro_run",)),
    (["fit", "{file}"], "-o", "seakeep.cli.fit", ("load", "fit_radiation")),
    (["fit", "{file}"], "--plot", "seakeep.cli.fit", ("load", "fit_radiation")),
    (["simulate", "{config}", "--quiet"], "-o", "seakeep.cli.simulate", ("vessel_of", "simulate")),
    (["simulate", "{config}", "--quiet"], "--mcap", "seakeep.cli.simulate", ("vessel_of", "simulate")),
    (["simulate", "{config}", "--quiet"], "--rrd", "seakeep.cli.simulate", ("vessel_of", "simulate")),
    (["replay", "{file}"], "--rrd", "seakeep.cli.replay", ("read_log", "to_rerun")),
    (["env", "evaluate", "--episodes", "1"], "--json", "seakeep.cli.env", ("evaluate",)),
]


@pytest.mark.parametrize("argv, option, module, work", OUTPUTS, ids=[f"{a[0]} {o}" for a, o, _, _ in OUTPUTS])
@pytest.mark.parametrize("bad", ["missing folder", "/proc", "a folder", "a file as folder"])
def test_bad_output_paths_are_refused_before_any_work(
    capsys, monkeypatch, tmp_path, argv, option, module, work, bad
):
    _no_work(monkeypatch, module, *work)
    inputs = _inputs(tmp_path)
    (tmp_path / "dir").mkdir()
    path, says = {
        "missing folder": (tmp_path / "nodir" / "out.x", "does not exist; create it first (mkdir -p"),
        "/proc": ("/proc/seakeep-out.x", "cannot create a file in /proc"),
        "a folder": (tmp_path / "dir", "is a folder; expected a file path"),
        "a file as folder": (inputs["config"] / "out.x", "is not a folder"),
    }[bad]
    line = _refused(capsys, *[a.format(**inputs) for a in argv], option, path, says=(says,))
    assert str(path) in line
    assert not os.path.exists(str(path)) or os.path.isdir(path)


def test_two_outputs_naming_one_file_are_refused(capsys, config, no_simulation, tmp_path):
    out = tmp_path / "run.out"
    _refused(capsys, "simulate", config(GOOD), "-o", out, "--mcap", out, says=("name the same file",))


def test_demo_folder_is_checked_before_any_work(capsys, monkeypatch, tmp_path):
    class NoHull:
        @staticmethod
        def default(*args, **kwargs):
            raise AssertionError("the demo started although --out is bad")

    monkeypatch.setattr("seakeep.cli.demo.Hull", NoHull)
    afile = tmp_path / "f"
    afile.write_text("")
    _refused(capsys, "demo", "--out", afile, says=("is a file; expected a folder",))
    _refused(capsys, "demo", "--out", afile / "sub" / "demo", says=("is a file, not a folder",))
    _refused(capsys, "demo", "--out", "/proc/seakeep/demo", says=("cannot create a file in /proc",))


def test_a_good_output_path_passes_and_leaves_nothing_behind(tmp_path):
    assert check_output_path(tmp_path / "run.nc", "--output") == tmp_path / "run.nc"
    (tmp_path / "old.nc").write_text("")
    check_output_path(tmp_path / "old.nc", "--output")  # an existing file is overwritten
    check_output_path(tmp_path / "new" / "deeper", "--out", folder=True)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.nc"]


# --- item 3: every file written opens again ------------------------------------------------------


def test_write_netcdf_leaves_out_variables_on_a_zero_length_dimension(tmp_path):
    """NetCDF-3 marks the record dimension with length 0: a fixed dimension of length 0 cannot be
    stored (written silently, unreadable after); its variables hold nothing and are listed."""
    import xarray as xr

    ds = xr.Dataset(
        {"x": (("time", "dof"), np.ones((3, 2))), "a": (("time", "input"), np.zeros((3, 0)))},
        coords={"time": [0.0, 1.0, 2.0], "dof": ["Heave", "Pitch"], "input": np.array([], dtype=str)},
        attrs={"seed": MAX_SEED},
    )
    note = write_netcdf(ds, tmp_path / "r.nc")
    assert "a, input" in note and "NetCDF-3" in note
    with xr.open_dataset(tmp_path / "r.nc") as back:
        assert back.attrs["empty_variables"] == "a(time, input) input(input)"
        assert back.attrs["seed"] == MAX_SEED
        np.testing.assert_array_equal(back["x"].values, ds["x"].values)
        assert "input" not in back.sizes
    assert write_netcdf(ds.drop_vars(["a", "input"]), tmp_path / "s.nc") == ""


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("cache")


@pytest.mark.parametrize("actuators", [True, False], ids=["with actuators", "without actuators"])
def test_every_file_the_cli_writes_opens_again(capsys, monkeypatch, tmp_path, cache, actuators):
    """simulate -o, hydro -o and fit -o, for a vessel with trim tabs (the built-in one, its transom)
    and one without (a Wigley hull file: no transom), each read back with xarray."""
    import xarray as xr

    from seakeep.hydro import load
    from seakeep.retardation import RadiationModel

    monkeypatch.setenv("SEAKEEP_CACHE", str(cache))
    changes = [("run", "seed", str(MAX_SEED))]
    if actuators:
        hull_args = ["--default"]
        changes += [("controller", "kind", '"fixed"'), ("controller", "deflection_deg", "4.0")]
    else:
        Hull.wigley(length=20.0, beam=2.0, draft=1.25).to_file(tmp_path / "w.toml")
        changes += [("vessel", "hull", '"w.toml"'), ("vessel", "vcg", "0.3"), ("sea", "tp", "8.0")]
        hull_args = ["--wigley", "2", "0.2", "0.125"]
    text = _toml(changes)
    cfg = tmp_path / "run.toml"
    cfg.write_text(text)
    code, out, err = _cli(capsys, "simulate", cfg, "-o", tmp_path / "run.nc", "--quiet")
    assert code == 0, err
    assert f"wrote {tmp_path / 'run.nc'}" in out
    with xr.open_dataset(tmp_path / "run.nc") as run:
        assert run.sizes["time"] == 201 and run.attrs["seed"] == MAX_SEED
        if actuators:
            assert run.sizes["actuator_input"] == 2 and "empty_variables" not in run.attrs
            np.testing.assert_allclose(run["actuator"].values[-1], math.radians(4.0), rtol=1e-9)
        else:
            assert "actuator" not in run and "actuator_input" not in run.sizes
            assert run.attrs["empty_variables"] == (
                "actuator(time, actuator_input) command(time, actuator_input) actuator_input(actuator_input)"
            )
            assert "without actuator, command" in out
    hydro, model = tmp_path / "h.nc", tmp_path / "m.nc"
    code, out, err = _cli(
        capsys, "hydro", *hull_args, "--fn", "0.4", "--n-omega", "12", "-o", hydro, "--quiet"
    )
    assert code == 0, err
    assert load(hydro).sizes["wave_omega"] == 12
    code, out, err = _cli(capsys, "fit", hydro, "-o", model)
    assert code == 0, err
    with xr.open_dataset(model) as f:
        assert RadiationModel.from_dataset(f.load()).report.max_pole_real < 0


# --- item 4: input files -------------------------------------------------------------------------


@pytest.fixture(scope="module")
def hydro_file(tmp_path_factory):
    """A small hydro dataset written by seakeep hydro -o."""
    path = tmp_path_factory.mktemp("hydro") / "h.nc"
    assert (
        main(
            [
                "hydro",
                "--wigley",
                "2",
                "0.2",
                "0.125",
                "--fn",
                "0.3",
                "--n-omega",
                "8",
                "-o",
                str(path),
                "--quiet",
            ]
        )
        == 0
    )
    return path


def test_fit_refuses_a_file_that_is_not_netcdf(capsys, monkeypatch, tmp_path):
    _no_work(monkeypatch, "seakeep.cli.fit", "load", "fit_radiation")
    junk = tmp_path / "junk.nc"
    junk.write_bytes(bytes(range(256)) * 4)
    _refused(capsys, "fit", junk, says=("is not a NetCDF file", "starts with b'\\x00\\x01", "seakeep hydro"))
    toml = tmp_path / "h.toml"
    Hull.default().to_file(toml)
    _refused(capsys, "fit", toml, says=("is not a NetCDF file",))
    empty = tmp_path / "empty.nc"
    empty.write_bytes(b"")
    _refused(capsys, "fit", empty, says=("is empty (0 bytes)",))
    _refused(capsys, "fit", tmp_path, says=("the hydro dataset", "is a folder; expected a file"))
    _refused(capsys, "fit", tmp_path / "none.nc", says=("no such file",))


@pytest.mark.parametrize("fraction", [0.002, 0.02, 0.2, 0.5, 0.99])
def test_fit_refuses_a_truncated_netcdf_file(capsys, monkeypatch, tmp_path, hydro_file, fraction):
    _no_work(monkeypatch, "seakeep.cli.fit", "fit_radiation")
    data = hydro_file.read_bytes()
    cut = tmp_path / "cut.nc"
    cut.write_bytes(data[: int(len(data) * fraction)])
    _refused(capsys, "fit", cut, says=("is a NetCDF file that cannot be read", "truncated or damaged"))


def test_replay_and_hull_refuse_a_folder(capsys, monkeypatch, tmp_path):
    _no_work(monkeypatch, "seakeep.cli.replay", "read_log")
    _refused(capsys, "replay", tmp_path, says=("the MCAP log", "is a folder; expected a file", "--mcap"))
    _refused(capsys, "replay", tmp_path / "none.mcap", says=("no such file",))
    _refused(capsys, "hull", tmp_path, says=("the hull offsets file", "is a folder"))
    _refused(capsys, "hydro", tmp_path, "--fn", "0.3", says=("the hull offsets file", "is a folder"))


def test_hydro_refuses_an_empty_wave_band(capsys, monkeypatch):
    _no_work(monkeypatch, "seakeep.cli.hydro", "hydro_run")
    _refused(capsys, "hydro", "--default", "--fn", "0.5", "--n-omega", "0", says=("n-omega >= 1",))
    _refused(
        capsys, "hydro", "--default", "--fn", "0.5", "--omega-min", "3", "--omega-max", "2", says=("<=",)
    )
