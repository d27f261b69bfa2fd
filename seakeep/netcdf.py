"""The NetCDF files seakeep writes: NetCDF-4 (HDF5, through h5netcdf), compressed, with ``units``.

Every stage writes its Dataset with :func:`write_dataset` (the hydro dataset, the radiation
model, a simulated run) and reads one with :func:`read_dataset`:

- the format is NetCDF-4 (an HDF5 file: it starts with ``b"\\x89HDF"``), written by xarray's
  ``h5netcdf`` engine; the data variables of :data:`COMPRESS_MIN_VALUES` values or more are
  compressed (gzip level :data:`COMPLEVEL` behind the byte shuffle — lossless);
- complex variables are stored as two real planes along a trailing ``complex`` dimension with the
  coordinate ("re", "im"), the convention of Capytaine's NetCDF files, and joined again on reading;
- each writer gives its variables a ``units`` attribute (:func:`with_units` fills them in from a
  table, ``"1"`` for dimensionless numbers); :func:`missing_units` lists the numeric variables
  without one;
- :func:`read_dataset` also reads the NetCDF-3 files that seakeep wrote before (xarray's scipy
  engine): xarray picks the engine from the file's first bytes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from seakeep import lazy

xr = lazy.module("xarray")

__all__ = [
    "ENGINE",
    "COMPLEVEL",
    "COMPRESS_MIN_VALUES",
    "CHUNK_MAX_VALUES",
    "HDF5_SIGNATURE",
    "split_complex",
    "merge_complex",
    "with_units",
    "missing_units",
    "write_dataset",
    "read_dataset",
]

#: The xarray engine seakeep writes with (NetCDF-4 / HDF5).
ENGINE = "h5netcdf"
#: gzip level of the compressed variables (1 fastest … 9 smallest).
COMPLEVEL = 4
#: Data variables with at least this many values are compressed; smaller ones are stored whole:
#: a chunked variable costs its B-tree (a few kB), which compressing 1201 float64 of a run (9.6 kB
#: to ~8.3 kB) did not win back — the file grew from 85 to 92 kB.
COMPRESS_MIN_VALUES = 4096
#: A compressed variable of up to this many values is one HDF5 chunk (bigger ones: h5netcdf's
#: chunking, which a reader of a part of the variable prefers).
CHUNK_MAX_VALUES = 2**20
#: The first 8 bytes of an HDF5 (NetCDF-4) file.
HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"


def split_complex(ds: xr.Dataset) -> xr.Dataset:
    """A copy of ``ds`` whose complex data variables are real, with a trailing ``complex``
    dimension (coordinate "re", "im"); their attributes are kept."""
    out = ds.copy()
    split = False
    for name in list(out.data_vars):
        v = out[name]
        if np.iscomplexobj(v.values):
            parts = xr.concat([v.real, v.imag], dim="complex").transpose(*v.dims, "complex")
            out[name] = parts.assign_attrs(v.attrs)
            split = True
    if split:
        out = out.assign_coords(complex=["re", "im"])
    return out


def merge_complex(ds: xr.Dataset) -> xr.Dataset:
    """The inverse of :func:`split_complex`: every data variable with a ``complex`` dimension
    (anywhere — Capytaine puts it first, seakeep last) becomes complex, re + i im."""
    out = ds.copy()
    for name in list(ds.data_vars):
        v = ds[name]
        if "complex" in v.dims:
            re = v.isel(complex=_plane(v, "re"), drop=True)
            im = v.isel(complex=_plane(v, "im"), drop=True)
            out[name] = (re + 1j * im).assign_attrs(v.attrs)
    if "complex" in out.dims or "complex" in out.coords:
        out = out.drop_dims("complex", errors="ignore").drop_vars("complex", errors="ignore")
    return out


def _plane(v, label: str) -> int:
    """Index of the plane ``label`` ("re" or "im") on v's complex dimension (by its coordinate if
    it has one, else 0 for re and 1 for im)."""
    if "complex" in v.coords:
        names = [str(c) for c in v["complex"].values]
        return names.index(label)
    return 0 if label == "re" else 1


def with_units(ds: xr.Dataset, table) -> xr.Dataset:
    """A copy of ``ds`` where each variable (data or coordinate) named in ``table`` and without a
    ``units`` attribute has the table's; the others are left as they are."""
    out = ds.copy()
    for name, var in out.variables.items():
        if name in table and "units" not in var.attrs:
            var.attrs["units"] = table[name]
    return out


def missing_units(ds: xr.Dataset) -> list:
    """Names of the numeric variables with values (data and coordinates; not strings, not the
    empty axis of a zero-length dimension) without a ``units`` attribute."""
    return sorted(
        str(name)
        for name, var in ds.variables.items()
        if var.dtype.kind in "biufc" and var.size and name != "complex" and not var.attrs.get("units")
    )


def write_dataset(ds: xr.Dataset, path, *, complevel: int = COMPLEVEL) -> Path:
    """Write ``ds`` to ``path`` as NetCDF-4 (HDF5, engine h5netcdf), complex variables split
    (:func:`split_complex`), the data variables of :data:`COMPRESS_MIN_VALUES` values or more
    gzip-compressed at ``complevel`` (0: none) with the byte shuffle; returns the path.

    The values come back exactly (:func:`read_dataset`); no fill value is set, so NaN stays NaN.
    """
    out = split_complex(ds)
    encoding = {}
    for name, var in out.variables.items():
        enc = {"_FillValue": None} if var.dtype.kind == "f" else {}
        if (
            name in out.data_vars
            and complevel
            and var.size >= COMPRESS_MIN_VALUES
            and var.dtype.kind in "biuf"
        ):
            # one chunk per variable up to CHUNK_MAX_VALUES: small chunks compress poorly
            chunks = var.shape if var.size <= CHUNK_MAX_VALUES else None
            enc.update(zlib=True, complevel=int(complevel), shuffle=True, chunksizes=chunks)
        if enc:
            encoding[name] = enc
    for var in out.variables.values():  # encodings read from another file would fight ours
        var.encoding = {}
    path = Path(path)
    out.to_netcdf(path, engine=ENGINE, encoding=encoding)
    return path


def read_dataset(path) -> xr.Dataset:
    """Read a NetCDF file (NetCDF-4 as :func:`write_dataset` writes it, or NetCDF-3) into memory,
    complex variables joined (:func:`merge_complex`)."""
    with xr.open_dataset(path) as f:
        ds = f.load()
    return merge_complex(ds)
