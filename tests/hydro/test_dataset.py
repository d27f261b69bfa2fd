"""The hydro dataset: layout, NetCDF round trip, no squeezed dims, clear errors for bad arrays."""

import math

import numpy as np
import pytest

from seakeep.errors import DimensionError, InputError, UnknownOptionError
from seakeep.hydro import Hull, RadiationArrays, hydro_dataset, load, solve, to_netcdf


@pytest.fixture(scope="module")
def strip_ds():
    hull = Hull.default(n_stations=15)
    return solve(
        hull,
        forward_speed=2.0,
        omega=np.linspace(2.0, 20.0, 6),
        wave_omega=[2.0, 4.0, 6.0],
        wave_direction=[math.pi, math.pi / 2],
        keep_sections=True,
        n_panels=12,
    )


def test_layout_follows_the_design(strip_ds):
    ds = strip_ds
    assert ds.added_mass.dims == ("omega", "influenced_dof", "radiating_dof")
    assert ds.excitation_force.dims == ("wave_omega", "wave_direction", "influenced_dof")
    assert ds.encounter_omega.dims == ("wave_omega", "wave_direction")
    assert ds.section_added_mass.dims == ("x", "omega", "influenced_dof", "radiating_dof")
    assert list(ds.influenced_dof.values) == ["Sway", "Heave", "Roll", "Pitch", "Yaw"]
    for c in ("forward_speed", "rho", "g"):
        assert c in ds.coords
    for a in ("theory", "frame", "phasor", "schema_version", "validity"):
        assert a in ds.attrs
    np.testing.assert_allclose(ds.excitation_force, ds.Froude_Krylov_force + ds.diffraction_force)
    # head seas raise the encounter frequency: w + w^2 U / g
    np.testing.assert_allclose(
        ds.encounter_omega.sel(wave_direction=math.pi),
        [2 + 4 * 2 / 9.81, 4 + 16 * 2 / 9.81, 6 + 36 * 2 / 9.81],
    )


def test_netcdf_round_trip_is_exact(strip_ds, tmp_path):
    path = to_netcdf(strip_ds, tmp_path / "hydro.nc")
    back = load(path)
    for name in strip_ds.data_vars:
        np.testing.assert_array_equal(back[name].values, strip_ds[name].values, err_msg=name)
        assert back[name].dims == strip_ds[name].dims
    assert back.attrs["theory"] == "stf"
    assert np.iscomplexobj(back.excitation_force.values)


def test_dims_are_never_squeezed():
    ds = solve(
        Hull.default(n_stations=11),
        forward_speed=1.0,
        omega=[5.0],
        wave_omega=[3.0],
        wave_direction=[math.pi],
        dofs=("Heave",),
        n_panels=8,
    )
    assert ds.added_mass.shape == (1, 1, 1)
    assert ds.excitation_force.shape == (1, 1, 1)


def test_dataset_from_arrays_and_its_errors():
    w = np.array([1.0, 2.0, 3.0])
    a = np.ones((3, 2, 2))
    ds = hydro_dataset(
        RadiationArrays(omega=w, added_mass=a, radiation_damping=a, dofs=["Heave", "Pitch"]),
        forward_speed=3.0,
    )
    assert ds.attrs["theory"] == "user" and float(ds.forward_speed) == 3.0
    with pytest.raises(DimensionError, match=r"expected \(3, 2, 2\)"):
        hydro_dataset(
            RadiationArrays(
                omega=w, added_mass=np.ones((3, 3, 3)), radiation_damping=a, dofs=["Heave", "Pitch"]
            )
        )
    with pytest.raises(InputError, match="strictly increasing"):
        hydro_dataset(
            RadiationArrays(omega=[1.0, 1.0, 3.0], added_mass=a, radiation_damping=a, dofs=["Heave", "Pitch"])
        )
    with pytest.raises(InputError, match="NaN"):
        hydro_dataset(
            RadiationArrays(omega=w, added_mass=a * np.nan, radiation_damping=a, dofs=["Heave", "Pitch"])
        )
    with pytest.raises(InputError, match="not a DOF name"):
        hydro_dataset(RadiationArrays(omega=w, added_mass=a, radiation_damping=a, dofs=["Heave", "Bob"]))


def test_solve_refuses_bad_options():
    hull = Hull.default(n_stations=11)
    with pytest.raises(UnknownOptionError, match="'stf', 'strip'"):
        solve(hull, forward_speed=1.0, omega=[2.0], theory="panel")
    with pytest.raises(InputError, match="increasing"):
        solve(hull, forward_speed=1.0, omega=[3.0, 2.0])
    with pytest.raises(InputError, match="both"):
        solve(hull, forward_speed=1.0, omega=[2.0], wave_omega=[1.0])
    with pytest.raises(InputError, match="forward_speed"):
        solve(hull, forward_speed=-1.0, omega=[2.0])
