"""The NetCDF files seakeep writes — the hydro dataset, the radiation model, a simulated run — are
NetCDF-4 (HDF5), compressed, carry ``units`` and give back exactly what was written.

Oracles: the HDF5 signature b"\\x89HDF\\r\\n\\x1a\\n" at the start of each file; h5py's view of the
file (the gzip filter on every variable of 256 values or more; a file smaller than the same data
written uncompressed); exact equality of every value after the round trip (complex ones too);
Capytaine's own reader of complex values (``merge_complex_values``) on a seakeep file, which keeps
Capytaine's real/imag ``complex`` dimension; and the NetCDF-3 files the earlier writers made
(xarray's scipy engine), which must still be read.
"""

import math
from dataclasses import replace

import numpy as np
import pytest

import seakeep.netcdf as nc
from seakeep.cli.common import write_netcdf
from seakeep.hydro import (
    ExcitationArrays,
    MassProperties,
    RadiationArrays,
    SectionArrays,
    hydro_dataset,
    load,
    to_netcdf,
)
from seakeep.retardation import FitReport, RadiationModel, StateSpace
from seakeep.sim import Sea, VesselModel, simulate, simulate_many
from seakeep.sim.runfile import write_run

xr = pytest.importorskip("xarray")
h5py = pytest.importorskip("h5py")

DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
VERTICAL = [0, 2, 4]


def _hydro() -> xr.Dataset:
    """A hydro dataset with every part of the layout (radiation, the three wave loads, sections),
    smooth in ω like a hull's and zero between the vertical and the lateral DOFs, like a port-
    starboard symmetric hull's."""
    w = np.geomspace(0.3, 6.0, 40)
    wave = np.geomspace(0.3, 4.0, 30)
    beta = np.array([0.0, math.pi / 2, math.pi])
    x = np.linspace(-10.0, 10.0, 11)
    n = len(DOFS)
    shape = np.zeros((n, n))
    for group in (VERTICAL, [1, 3, 5]):
        shape[np.ix_(group, group)] = 1.0 + np.add.outer(group, group)
    a = (1e4 + 2e3 / (1.0 + w**2))[:, None, None] * shape
    b = (3e3 * w**2 / (1.0 + w**4))[:, None, None] * shape
    phase = np.exp(-1j * np.outer(wave, np.cos(beta)))[:, :, None]
    fk = 1e5 * np.exp(-wave / 2)[:, None, None] * phase * (1.0 + np.arange(n))
    diff = 0.1j * fk
    sec = np.exp(-((x[:, None] / 10.0) ** 2))
    return hydro_dataset(
        RadiationArrays(omega=w, added_mass=a, radiation_damping=b, dofs=DOFS),
        hydrostatic_stiffness=np.diag([0.0, 0.0, 2e5, 1e6, 5e7, 0.0]),
        excitation=ExcitationArrays(
            wave_omega=wave, wave_direction=beta, froude_krylov_force=fk, diffraction_force=diff
        ),
        sections=SectionArrays(
            x=x,
            added_mass=sec[:, :, None, None] * a[None] / 20.0,
            radiation_damping=sec[:, :, None, None] * b[None] / 20.0,
            froude_krylov_force=sec[:, 0, None, None, None] * fk[None] / 20.0,
            diffraction_force=sec[:, 0, None, None, None] * diff[None] / 20.0,
        ),
        forward_speed=5.0,
        theory="user",
    )


def _model(n_states=24) -> RadiationModel:
    """A radiation model of ``n_states`` states on six DOFs, random numbers."""
    rng = np.random.default_rng(7)
    n = len(DOFS)
    m = lambda *s: rng.standard_normal(s)  # noqa: E731
    report = FitReport(
        order=n_states,
        n_poles=n_states,
        r2_added_mass=m(n, n),
        r2_damping=np.where(np.eye(n) > 0, 0.9999, np.nan),
        max_pole_real=-0.01,
        passivity_margin=0.2,
        band=(0.3, 6.0),
        low_frequency="none",
        added_mass_inf_spread=m(n, n),
        kramers_kronig_residual=m(n, n),
        impulse_r2=m(n, n),
    )
    memory = StateSpace(
        A=np.diag(-np.linspace(0.1, 3.0, n_states)), B=m(n_states, n), C=m(n, n_states), D=m(n, n)
    )
    return RadiationModel(
        dofs=DOFS,
        forward_speed=5.0,
        added_mass_inf=m(n, n),
        damping_inf=m(n, n),
        stiffness_inf=m(n, n),
        memory=memory,
        report=report,
    )


@pytest.fixture(scope="module")
def vessel():
    """A heave vessel of one memory resonance, K̂(s) = 2s/(s² + 1.2s + 4) in state space, on
    A∞ = 5 kg, with its hydro dataset (no fit: the model is exact)."""
    w = np.geomspace(0.2, 20.0, 40)
    exc = ExcitationArrays(
        wave_omega=w, wave_direction=[math.pi], excitation_force=(20.0 + 1j * w).reshape(-1, 1, 1)
    )
    ds = hydro_dataset(
        RadiationArrays(
            omega=w,
            added_mass=np.full((40, 1, 1), 5.0),
            radiation_damping=np.zeros((40, 1, 1)),
            dofs=("Heave",),
        ),
        hydrostatic_stiffness=[[20.0]],
        excitation=exc,
    )
    memory = StateSpace(A=[[0.0, 1.0], [-4.0, -1.2]], B=[[0.0], [1.0]], C=[[0.0, 2.0]], D=[[0.0]])
    model = replace(
        _model(2),
        dofs=("Heave",),
        forward_speed=0.0,
        memory=memory,
        **{k: np.zeros((1, 1)) for k in ("damping_inf", "stiffness_inf")},
    )
    model = replace(model, added_mass_inf=np.full((1, 1), 5.0))
    mass = MassProperties(mass=10.0, center_of_gravity=(0, 0, 0), radii_of_gyration=(1, 1, 1))
    return VesselModel(
        dofs=("Heave",),
        forward_speed=0.0,
        mass_matrix=np.array([[10.0]]),
        stiffness=np.array([[20.0]]),
        radiation=model,
        hydro=ds,
        mass_properties=mass,
    )


@pytest.fixture(scope="module")
def run(vessel):
    """A 5-minute run: 6001 samples per channel, compressed."""
    return simulate(
        vessel, Sea.regular(amplitude=0.5, omega=1.5), duration=300.0, dt=0.05, points={"p": (1.0, 0.0)}
    )


def _raw(path) -> xr.Dataset:
    with xr.open_dataset(path) as f:
        return f.load()


def _check_file(path, written: xr.Dataset, *, compressed=True):
    """HDF5 signature; units on every numeric variable; the big variables compressed."""
    assert path.read_bytes()[:8] == b"\x89HDF\r\n\x1a\n"
    raw = _raw(path)
    assert nc.missing_units(raw) == []
    assert set(raw.variables) >= {n for n in written.variables if written[n].size}
    with h5py.File(path, "r") as f:
        big = [name for name in raw.data_vars if raw[name].size >= nc.COMPRESS_MIN_VALUES]
        assert not compressed or big
        for name in big:
            assert f[name].compression == "gzip", name
    return raw


def _assert_same(back: xr.Dataset, ds: xr.Dataset):
    assert set(back.variables) == set(ds.variables)
    for name in ds.variables:
        assert back[name].dims == ds[name].dims, name
        np.testing.assert_array_equal(back[name].values, ds[name].values, err_msg=name)
        assert back[name].dtype == ds[name].dtype or ds[name].dtype.kind in "OU", name
        assert back[name].attrs == ds[name].attrs, name
    assert back.attrs == ds.attrs


def test_the_hydro_file_has_units_is_compressed_and_round_trips_exactly(tmp_path):
    ds = _hydro()
    assert nc.missing_units(ds) == []  # in memory too
    path = to_netcdf(ds, tmp_path / "hydro.nc")
    raw = _check_file(path, ds)
    assert raw["excitation_force"].dims[-1] == "complex" and list(raw["complex"].values) == ["re", "im"]
    _assert_same(load(path), ds)
    plain = nc.write_dataset(
        nc.split_complex(ds.assign(valid=ds["valid"].astype("int8"))), tmp_path / "p.nc", complevel=0
    )
    assert path.stat().st_size < 0.8 * plain.stat().st_size, (path.stat().st_size, plain.stat().st_size)


def test_capytaines_reader_takes_seakeeps_complex_values(tmp_path):
    cpt_io = pytest.importorskip("capytaine.io.xarray")
    ds = _hydro()
    merged = cpt_io.merge_complex_values(_raw(to_netcdf(ds, tmp_path / "hydro.nc")))
    for name in ("excitation_force", "section_diffraction_force"):
        np.testing.assert_array_equal(merged[name].values, ds[name].values)


def test_the_radiation_model_file_has_units_and_round_trips_exactly(tmp_path):
    model = _model()
    path = model.to_netcdf(tmp_path / "model.nc")
    _check_file(path, model.to_dataset(), compressed=False)  # no variable big enough to compress
    back = RadiationModel.from_netcdf(path)
    assert back.dofs == model.dofs and back.forward_speed == model.forward_speed
    for name in ("added_mass_inf", "damping_inf", "stiffness_inf"):
        np.testing.assert_array_equal(getattr(back, name), getattr(model, name))
    for name in "ABCDE":
        np.testing.assert_array_equal(getattr(back.memory, name), getattr(model.memory, name))
    np.testing.assert_array_equal(back.report.r2_damping, model.report.r2_damping)  # NaN kept
    assert back.report.band == model.report.band and back.report.n_poles == model.report.n_poles


def test_the_run_file_has_units_is_compressed_and_round_trips_exactly(tmp_path, run):
    path = write_run(run, tmp_path / "run.nc")
    _check_file(path, run)
    assert run.sizes["actuator_input"] == 0  # a variable on a zero-length dimension is kept
    back = _raw(path)
    for name in run.variables:
        np.testing.assert_array_equal(back[name].values, run[name].values, err_msg=name)
    plain = nc.write_dataset(run, tmp_path / "p.nc", complevel=0)
    assert path.stat().st_size < plain.stat().st_size
    # the command line's writer: the same file, without the zero-length variables
    assert "without actuator, command" in write_netcdf(run, tmp_path / "cli.nc")
    cli = _check_file(tmp_path / "cli.nc", run)
    np.testing.assert_array_equal(cli["position"].values, run["position"].values)
    assert cli["position"].attrs["units"] == "m | rad" and cli["time"].attrs["units"] == "s"


def test_the_file_of_many_runs_has_units(tmp_path, vessel):
    runs = simulate_many(
        vessel, Sea.jonswap(hs=1.0, tp=4.0), seeds=[1, 2], duration=200.0, dt=0.05, n_components=20
    )
    path = write_run(runs, tmp_path / "runs.nc")
    back = _check_file(path, runs)
    np.testing.assert_array_equal(back["position"].values, runs["position"].values)


def test_the_netcdf3_files_of_earlier_versions_are_still_read(tmp_path):
    """The earlier writers: complex split along a trailing dim, ``valid`` as int8, scipy engine."""
    ds = _hydro()
    old = nc.split_complex(ds).assign(valid=ds["valid"].astype("int8"))
    old.to_netcdf(tmp_path / "old_hydro.nc", engine="scipy")
    assert (tmp_path / "old_hydro.nc").read_bytes()[:3] == b"CDF"
    back = load(tmp_path / "old_hydro.nc")
    for name in ds.variables:
        np.testing.assert_array_equal(back[name].values, ds[name].values, err_msg=name)
    model = _model()
    model.to_dataset().to_netcdf(tmp_path / "old_model.nc", engine="scipy")
    again = RadiationModel.from_netcdf(tmp_path / "old_model.nc")
    np.testing.assert_array_equal(again.memory.A, model.memory.A)
    np.testing.assert_array_equal(again.added_mass_inf, model.added_mass_inf)
