"""``fit_radiation`` refuses what it cannot fit before any work, saying what it got, what it
expected and where to get it (issue 20)."""

import numpy as np
import pytest
import xarray as xr

from seakeep.errors import InputError
from seakeep.hydro import RadiationArrays, hydro_dataset
from seakeep.retardation import fit_radiation


def _heave_dataset():
    """A heave memory with one resonance at rest on A∞ = 5 (the docstring's example)."""
    w = np.geomspace(0.2, 20.0, 40)
    k = 2.0 * (1j * w) / ((1j * w) ** 2 + 1.2 * (1j * w) + 4.0)
    a, b = (5.0 + k.imag / w).reshape(-1, 1, 1), k.real.reshape(-1, 1, 1)
    return hydro_dataset(RadiationArrays(omega=w, added_mass=a, radiation_damping=b, dofs=("Heave",)))


@pytest.mark.parametrize(
    "ds, received",
    [
        (None, r"got None \(NoneType\)"),
        ("hydro.nc", r"got 'hydro\.nc' \(str\)"),
        (xr.DataArray(np.zeros(3)), r"got <xarray\.DataArray .*\(DataArray\)"),
        ({"added_mass": 1.0}, r"got \{'added_mass': 1\.0\} \(dict\)"),
    ],
)
def test_anything_but_a_hydro_dataset_is_refused_with_where_to_get_one(ds, received):
    with pytest.raises(InputError, match=received) as err:
        fit_radiation(ds)
    msg = str(err.value)
    assert "xarray.Dataset with added_mass and radiation_damping on (omega, influenced_dof" in msg
    assert "seakeep.hydro.solve(...)" in msg and "seakeep.hydro.load(path)" in msg


def test_a_long_received_value_is_shortened_in_the_message():
    with pytest.raises(InputError) as err:
        fit_radiation("x" * 500)
    assert "x" * 100 not in str(err.value) and "(str)" in str(err.value)


@pytest.mark.parametrize(
    "options, match",
    [
        (dict(tol=None), r"tol is an R² in \(0, 1\), e\.g\. 0\.999; got None"),
        (dict(tol=True), r"tol is an R² in \(0, 1\), e\.g\. 0\.999; got True"),
        (dict(tol=1.5), r"tol is an R² in \(0, 1\), e\.g\. 0\.999; got 1\.5"),
        (dict(max_order=None), r"max_order must be a number of poles >= 2, e\.g\. 24; got None"),
        (dict(max_order=1), r"max_order must be a number of poles >= 2, e\.g\. 24; got 1"),
    ],
)
def test_options_are_checked_before_the_data(options, match):
    """Options of the wrong type or range are refused, not a TypeError deep in the fit."""
    with pytest.raises(InputError, match=match):
        fit_radiation(_heave_dataset(), **options)
