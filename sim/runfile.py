"""The NetCDF file of a simulated run: the Dataset of :func:`~seakeep.sim.simulate`,
:func:`~seakeep.sim.simulate_many` or :func:`~seakeep.sim.read_log`, with ``units`` on every
variable with a physical dimension (:data:`UNITS`: the logging sinks' units,
:data:`seakeep.sim.recorders.base.CHANNELS`), written as NetCDF-4 (:mod:`seakeep.netcdf`).
"""

from __future__ import annotations

from pathlib import Path

from seakeep import lazy
from seakeep.netcdf import with_units, write_dataset
from seakeep.sim.recorders.base import CHANNELS, OPTIONAL

xr = lazy.module("xarray")

__all__ = ["UNITS", "run_with_units", "write_run"]

#: The ``units`` attribute of each variable of a run's Dataset ("1": dimensionless; "m | rad":
#: m for the translations, rad for the rotations).
UNITS = {
    **{name: unit for name, (_, unit) in CHANNELS.items()},
    **{name: unit for name, (_, unit) in OPTIONAL.items()},
    "time": "s",
    "point_x": "m",
    "point_y": "m",
    "msi": "% (motion sickness incidence, 2 h exposure)",
    "msdv": "m/s^1.5",
    "run": "1",
    "seed": "1",
}


def run_with_units(ds: xr.Dataset) -> xr.Dataset:
    """A copy of the run ``ds`` with :data:`UNITS` on the variables that have none."""
    return with_units(ds, UNITS)


def write_run(ds: xr.Dataset, path) -> Path:
    """Write the run ``ds`` to ``path`` (NetCDF-4, compressed, with units); returns the path."""
    return write_dataset(run_with_units(ds), path)
