"""The hydro dataset: one ``xarray.Dataset`` layout for every theory (Capytaine's names).

Layout (schema version 1)
-------------------------
coordinates
    ``omega`` (encounter frequency [rad/s]), ``influenced_dof``, ``radiating_dof`` (DOF names,
    "Sway", "Heave", ...), ``wave_omega`` [rad/s], ``wave_direction`` [rad] and
    ``encounter_omega(wave_omega, wave_direction)`` [rad/s, signed], ``x`` (stations [m]) when
    sectional distributions are kept; scalars ``forward_speed`` [m/s], ``rho`` [kg/m³], ``g`` [m/s²].
radiation
    ``added_mass``, ``radiation_damping`` on ``(omega, influenced_dof, radiating_dof)``;
    index [k, j] is the force in DOF k due to motion in DOF j (with speed A_kj ≠ A_jk).
excitation (when computed)
    ``excitation_force``, ``Froude_Krylov_force``, ``diffraction_force`` on
    ``(wave_omega, wave_direction, influenced_dof)``: complex amplitudes per unit wave amplitude,
    e^{+iωt}, phase referenced to the vessel-frame origin.
restoring
    ``hydrostatic_stiffness`` on ``(influenced_dof, radiating_dof)``; with the quasi-steady
    interaction of the 2.5D theory also ``interaction_stiffness`` and its standard error
    ``interaction_stiffness_error`` there (the restoring is their sum: :func:`restoring_stiffness`),
    ``section_interaction_stiffness`` on ``(x, influenced_dof, radiating_dof)`` with the sections,
    and per calm-waterline station (coordinate ``station``) ``waterline_fluid_angle`` [rad] and
    ``waterline_exponent`` (π/(2α) − 2, the growth of the steady flow's second derivatives there)
    and the flag ``waterline_m_integrable`` (α ≤ 90.5°: where the seed's m_j terms are integrable).
validity
    ``valid`` on ``(omega,)``: False where the theory does not apply (τ = ωU/g ≤ 1/4 for the 2.5D
    theory); described in the attribute ``validity``.
sections (on request)
    ``section_added_mass``, ``section_radiation_damping`` on
    ``(x, omega, influenced_dof, radiating_dof)`` and ``section_Froude_Krylov_force``,
    ``section_diffraction_force`` on ``(x, wave_omega, wave_direction, influenced_dof)`` [per metre].
attributes
    ``theory``, ``frame``, ``phasor``, ``schema_version``, ``validity``, ``stiffness_includes_gravity``.

Every variable with a physical dimension has a ``units`` attribute (:data:`UNITS`; the matrices'
units depend on the DOF pair and say so). Dims are never squeezed: one frequency is an ``omega``
of length 1. NetCDF files (:func:`to_netcdf`, :func:`load`) are NetCDF-4, compressed, and store
complex variables with an extra ``complex`` dimension (``re``, ``im``), as Capytaine does
(:mod:`seakeep.netcdf`); the NetCDF-3 files of earlier versions are still read.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from seakeep import lazy
from seakeep.conventions import DOF_NAMES, dof_indices, encounter_frequency
from seakeep.errors import DimensionError, InputError
from seakeep.netcdf import read_dataset, with_units, write_dataset

xr = lazy.module("xarray")

__all__ = [
    "SCHEMA_VERSION",
    "FRAME",
    "PHASOR",
    "RadiationArrays",
    "ExcitationArrays",
    "SectionArrays",
    "hydro_dataset",
    "to_netcdf",
    "load",
    "check_dataset",
    "restoring_stiffness",
    "UNITS",
]

SCHEMA_VERSION = 1
FRAME = "seakeep vessel frame: x forward, y to port, z up; origin in the calm-water plane above G"
PHASOR = "x(t) = Re[X exp(+i omega t)]"
_PAIRS = "by DOF pair: translation-translation, translation-rotation, rotation-rotation"
_LOADS = "force (translations) or moment (rotations)"
#: The ``units`` attribute of each variable of the hydro dataset ("1": dimensionless).
UNITS = {
    "omega": "rad/s",
    "wave_omega": "rad/s",
    "wave_direction": "rad",
    "encounter_omega": "rad/s",
    "x": "m",
    "forward_speed": "m/s",
    "rho": "kg/m^3",
    "g": "m/s^2",
    "added_mass": f"kg, kg m, kg m^2 ({_PAIRS})",
    "radiation_damping": f"kg/s, kg m/s, kg m^2/s ({_PAIRS})",
    "hydrostatic_stiffness": f"N/m, N, N m/rad ({_PAIRS})",
    "inertia_matrix": f"kg, kg m, kg m^2 ({_PAIRS})",
    "valid": "1",
    "excitation_force": f"N/m, N m/m ({_LOADS} per metre of wave amplitude)",
    "Froude_Krylov_force": f"N/m, N m/m ({_LOADS} per metre of wave amplitude)",
    "diffraction_force": f"N/m, N m/m ({_LOADS} per metre of wave amplitude)",
    "section_added_mass": f"kg/m, kg, kg m ({_PAIRS}; per metre of hull length)",
    "section_radiation_damping": f"kg/(m s), kg/s, kg m/s ({_PAIRS}; per metre of hull length)",
    "section_Froude_Krylov_force": f"N/m^2, N/m ({_LOADS} per metre of hull length and of wave amplitude)",
    "section_diffraction_force": f"N/m^2, N/m ({_LOADS} per metre of hull length and of wave amplitude)",
    "interaction_stiffness": f"N/m, N, N m/rad ({_PAIRS})",
    "interaction_stiffness_error": f"N/m, N, N m/rad ({_PAIRS})",
    "section_interaction_stiffness": f"N/m^2, N/m, N/rad ({_PAIRS}; per metre of hull length)",
    "station": "m",
    "waterline_fluid_angle": "rad",
    "waterline_exponent": "1",
    "waterline_m_integrable": "1",
}
_RADIATION = ("added_mass", "radiation_damping")
_FLAGS = ("valid", "waterline_m_integrable")  # bool variables, int8 in the files
_EXCITATION = ("excitation_force", "Froude_Krylov_force", "diffraction_force")


def _dofs(dofs) -> list[str]:
    names = [DOF_NAMES[i] for i in dof_indices(dofs)]
    return names


@dataclass(frozen=True)
class RadiationArrays:
    """Radiation coefficients on an encounter-frequency grid, for :func:`hydro_dataset`.

    Parameters
    ----------
    omega
        (W,) encounter frequencies [rad/s], strictly increasing.
    added_mass, radiation_damping
        (W, n, n) [influenced, radiating] in SI units of the DOFs.
    dofs
        The n DOF names, in the order of the matrix axes.
    valid
        (W,) bool validity mask (default all True).
    """

    omega: np.ndarray
    added_mass: np.ndarray
    radiation_damping: np.ndarray
    dofs: tuple = DOF_NAMES
    valid: np.ndarray | None = None


@dataclass(frozen=True)
class ExcitationArrays:
    """Wave excitation per unit wave amplitude (complex, e^{+iωt}), for :func:`hydro_dataset`.

    ``wave_omega`` (Ω,) [rad/s] and ``wave_direction`` (D,) [rad]; the forces (Ω, D, n).
    ``excitation_force`` defaults to Froude–Krylov + diffraction when those two are given.
    """

    wave_omega: np.ndarray
    wave_direction: np.ndarray
    excitation_force: np.ndarray | None = None
    froude_krylov_force: np.ndarray | None = None
    diffraction_force: np.ndarray | None = None


@dataclass(frozen=True)
class SectionArrays:
    """Sectional distributions [per metre], for :func:`hydro_dataset`: stations ``x`` (S,) [m],
    ``added_mass`` and ``radiation_damping`` (S, W, n, n), and optionally the complex wave loads
    ``froude_krylov_force``, ``diffraction_force`` (S, Ω, D, n)."""

    x: np.ndarray
    added_mass: np.ndarray
    radiation_damping: np.ndarray
    froude_krylov_force: np.ndarray | None = None
    diffraction_force: np.ndarray | None = None


def hydro_dataset(
    radiation: RadiationArrays,
    *,
    hydrostatic_stiffness=None,
    excitation: ExcitationArrays | None = None,
    sections: SectionArrays | None = None,
    forward_speed: float = 0.0,
    rho: float = 1025.0,
    g: float = 9.81,
    theory: str = "user",
    validity: str = "all frequencies valid",
    stiffness_includes_gravity: bool = False,
) -> xr.Dataset:
    """Build a hydro dataset from arrays (data from another code, or a theory of seakeep).

    Parameters
    ----------
    radiation
        :class:`RadiationArrays`: frequencies, added mass, damping, DOFs, validity mask.
    hydrostatic_stiffness
        (n, n) restoring matrix (default zeros).
    excitation
        :class:`ExcitationArrays`, optional.
    sections
        :class:`SectionArrays`, optional.
    forward_speed
        U [m/s].
    rho, g
        Density [kg/m³] and gravity [m/s²].
    theory, validity
        Labels stored in the attributes.
    stiffness_includes_gravity
        Whether the stiffness already holds the mass's gravity terms (then ``rao`` adds none).

    Examples
    --------
    >>> import numpy as np
    >>> w = np.array([1.0, 2.0, 3.0])
    >>> a = np.ones((3, 1, 1))
    >>> ds = hydro_dataset(RadiationArrays(omega=w, added_mass=a, radiation_damping=0.1 * a, dofs=("Heave",)),
    ...                    forward_speed=3.0)
    >>> dict(ds.sizes)
    {'omega': 3, 'influenced_dof': 1, 'radiating_dof': 1}
    """
    names = _dofs(radiation.dofs)
    w = _check_omega(radiation.omega)
    ds = _radiation_dataset(radiation, names, w, hydrostatic_stiffness)
    ds = ds.assign_coords(forward_speed=float(forward_speed), rho=float(rho), g=float(g))
    ds.attrs.update(
        theory=theory,
        frame=FRAME,
        phasor=PHASOR,
        schema_version=SCHEMA_VERSION,
        validity=validity,
        stiffness_includes_gravity=int(bool(stiffness_includes_gravity)),
    )
    ds["omega"].attrs.update(long_name="encounter frequency")
    if excitation is not None:
        ds = _with_excitation(ds, excitation, len(names), forward_speed, g)
    if sections is not None:
        ds = _with_sections(ds, sections, w.size, len(names))
    return with_units(ds, UNITS)


def _check_omega(omega) -> np.ndarray:
    w = np.asarray(omega, dtype=float)
    if w.ndim != 1 or w.size == 0:
        raise DimensionError(f"omega must be 1-D with at least one frequency; got shape {w.shape}.")
    if not np.all(np.isfinite(w)):
        raise InputError("omega contains NaN or inf; give finite frequencies [rad/s].")
    if w.size > 1 and np.any(np.diff(w) <= 0):
        raise InputError("omega must be strictly increasing (sorted, no duplicates).")
    return w


def _radiation_dataset(radiation: RadiationArrays, names, w, hydrostatic_stiffness) -> xr.Dataset:
    n = len(names)
    am = np.asarray(radiation.added_mass, dtype=float)
    bm = np.asarray(radiation.radiation_damping, dtype=float)
    for name, arr in (("added_mass", am), ("radiation_damping", bm)):
        if arr.shape != (w.size, n, n):
            raise DimensionError(
                f"{name} has shape {arr.shape}, expected {(w.size, n, n)} "
                f"(omega, influenced_dof, radiating_dof) for dofs {names}."
            )
        if not np.all(np.isfinite(arr)):
            raise InputError(f"{name} contains NaN or inf.")
    c = np.zeros((n, n)) if hydrostatic_stiffness is None else np.asarray(hydrostatic_stiffness, dtype=float)
    if c.shape != (n, n):
        raise DimensionError(f"hydrostatic_stiffness has shape {c.shape}, expected {(n, n)}.")
    mask = np.ones(w.size, dtype=bool) if radiation.valid is None else np.asarray(radiation.valid, dtype=bool)
    if mask.shape != w.shape:
        raise DimensionError(f"valid has shape {mask.shape}, expected {w.shape}.")
    return xr.Dataset(
        {
            "added_mass": (("omega", "influenced_dof", "radiating_dof"), am),
            "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), bm),
            "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), c),
            "valid": (("omega",), mask),
        },
        coords={"omega": w, "influenced_dof": names, "radiating_dof": names},
    )


def _with_excitation(
    ds: xr.Dataset, exc: ExcitationArrays, n: int, forward_speed: float, g: float
) -> xr.Dataset:
    w0 = np.atleast_1d(np.asarray(exc.wave_omega, dtype=float))
    beta = np.atleast_1d(np.asarray(exc.wave_direction, dtype=float))
    shape = (w0.size, beta.size, n)
    parts = {}
    for name, arr in (
        ("Froude_Krylov_force", exc.froude_krylov_force),
        ("diffraction_force", exc.diffraction_force),
        ("excitation_force", exc.excitation_force),
    ):
        if arr is None:
            continue
        arr = np.asarray(arr, dtype=complex)
        if arr.shape != shape:
            raise DimensionError(
                f"{name} has shape {arr.shape}, expected {shape} (wave_omega, wave_direction, dof)."
            )
        parts[name] = arr
    if "excitation_force" not in parts:
        if "Froude_Krylov_force" not in parts or "diffraction_force" not in parts:
            raise InputError("give excitation_force, or both froude_krylov_force and diffraction_force.")
        parts["excitation_force"] = parts["Froude_Krylov_force"] + parts["diffraction_force"]
    ds = ds.assign_coords(wave_omega=w0, wave_direction=beta)
    we = encounter_frequency(w0[:, None], forward_speed, beta[None, :], g=g)
    ds = ds.assign_coords(encounter_omega=(("wave_omega", "wave_direction"), we))
    for name, arr in parts.items():
        ds[name] = (("wave_omega", "wave_direction", "influenced_dof"), arr)
    return ds


def _with_sections(ds: xr.Dataset, sec: SectionArrays, nw: int, n: int) -> xr.Dataset:
    xs = np.asarray(sec.x, dtype=float)
    for name, arr in (
        ("section_added_mass", sec.added_mass),
        ("section_radiation_damping", sec.radiation_damping),
    ):
        arr = np.asarray(arr, dtype=float)
        if arr.shape != (xs.size, nw, n, n):
            raise DimensionError(f"{name} has shape {arr.shape}, expected {(xs.size, nw, n, n)}.")
        ds[name] = (("x", "omega", "influenced_dof", "radiating_dof"), arr)
    for name, arr in (
        ("section_Froude_Krylov_force", sec.froude_krylov_force),
        ("section_diffraction_force", sec.diffraction_force),
    ):
        if arr is None:
            continue
        arr = np.asarray(arr, dtype=complex)
        if "wave_omega" not in ds.coords or arr.shape != (
            xs.size,
            ds.sizes["wave_omega"],
            ds.sizes["wave_direction"],
            n,
        ):
            raise DimensionError(
                f"{name} needs the excitation coordinates and shape (x, wave_omega, wave_direction, dof)."
            )
        ds[name] = (("x", "wave_omega", "wave_direction", "influenced_dof"), arr)
    return ds.assign_coords(x=xs)


def check_dataset(ds: xr.Dataset) -> xr.Dataset:
    """Check that ``ds`` follows the hydro dataset layout; return it.

    Raises
    ------
    InputError
        Naming the missing variable, coordinate or wrong dimension order.
    """
    for name in _RADIATION:
        if name not in ds:
            raise InputError(f"not a seakeep hydro dataset: variable {name!r} is missing.")
        if ds[name].dims != ("omega", "influenced_dof", "radiating_dof"):
            raise InputError(
                f"{name} has dims {ds[name].dims}, expected ('omega', 'influenced_dof', 'radiating_dof'); "
                "use from_capytaine() for Capytaine data."
            )
    for c in ("forward_speed", "rho", "g"):
        if c not in ds.coords:
            raise InputError(f"not a seakeep hydro dataset: coordinate {c!r} is missing.")
    if ds.attrs.get("schema_version") != SCHEMA_VERSION:
        raise InputError(
            f"schema_version {ds.attrs.get('schema_version')!r}; this seakeep reads {SCHEMA_VERSION}."
        )
    return ds


def restoring_stiffness(ds: xr.Dataset) -> np.ndarray:
    """(n, n) the restoring of a hydro dataset [N/m, N, N m/rad]: ``hydrostatic_stiffness`` plus
    the quasi-steady ``interaction_stiffness`` when the dataset has one."""
    c = np.asarray(ds["hydrostatic_stiffness"].values, float).copy()
    if "interaction_stiffness" in ds:
        c = c + np.asarray(ds["interaction_stiffness"].values, float)
    return c


def to_netcdf(ds: xr.Dataset, path) -> Path:
    """Write a hydro dataset to ``path``: NetCDF-4 (HDF5), the big variables compressed, ``units``
    on every variable (:data:`UNITS`), complex variables with a ``complex`` = (re, im) dimension
    (:func:`seakeep.netcdf.write_dataset`); returns the path."""
    check_dataset(ds)
    out = with_units(ds, UNITS)
    for name in _FLAGS:
        if name in out:
            out[name] = out[name].astype("int8").assign_attrs(out[name].attrs)
    return write_dataset(out, path)


def load(path) -> xr.Dataset:
    """Read a hydro dataset written by :func:`to_netcdf` (complex variables restored); NetCDF-3
    files written by earlier versions are read too."""
    ds = read_dataset(path)
    for name in _FLAGS:
        if name in ds:
            ds[name] = ds[name].astype(bool).assign_attrs(ds[name].attrs)
    return check_dataset(ds)
