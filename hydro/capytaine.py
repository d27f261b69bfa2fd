"""Capytaine's results brought into seakeep's hydro dataset (conjugated to e^{+iωt}, dims by name).

:func:`from_capytaine` reads what Capytaine gives: the Dataset of ``capytaine.assemble_dataset``,
the NetCDF file Capytaine writes (``capytaine.io.xarray.save_dataset_as_netcdf`` /
``export_dataset``: complex values as two planes along a ``complex`` dimension, DOF names as
strings) from its path, or that file opened by plain ``xarray.open_dataset``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from seakeep import lazy
from seakeep.conventions import dof_indices, from_capytaine_phasor
from seakeep.errors import InputError
from seakeep.hydro.dataset import UNITS, ExcitationArrays, RadiationArrays, hydro_dataset
from seakeep.netcdf import merge_complex, read_dataset

xr = lazy.module("xarray")

__all__ = ["from_capytaine"]

#: Capytaine's dims that may hold one value (then squeezed) but not several.
_ONE_VALUE = ("g", "rho", "water_depth", "forward_speed")
_FORCES = (
    ("excitation_force", "excitation_force"),
    ("froude_krylov_force", "Froude_Krylov_force"),
    ("diffraction_force", "diffraction_force"),
)


def from_capytaine(source, *, theory: str = "capytaine") -> xr.Dataset:
    """Convert Capytaine's results to seakeep's hydro dataset.

    Parameters
    ----------
    source
        A Capytaine ``xarray.Dataset`` (``capytaine.assemble_dataset``, or a Capytaine NetCDF file
        opened by ``xarray.open_dataset``), or the path [str or Path] of such a file.
    theory
        The label stored in the dataset's attributes.

    Returns
    -------
    xarray.Dataset
        The hydro dataset (:mod:`seakeep.hydro.dataset`): complex amplitudes conjugated
        (Capytaine's e^{-iωt} → e^{+iωt}), radiation on (omega, influenced_dof, radiating_dof),
        excitation on (wave_omega, wave_direction, influenced_dof), Capytaine's DOF names (which
        must be seakeep's). Capytaine's ``hydrostatic_stiffness`` holds the rigid body's gravity
        terms (it is computed with the body's mass and centre of mass), so the dataset says
        ``stiffness_includes_gravity = 1``; Capytaine's ``inertia_matrix`` is kept (checked against
        the mass properties by :meth:`seakeep.sim.VesselModel.from_hydro`). Frequencies ω = 0 and
        ω = ∞ are left out (a fit estimates A∞ from the finite ones).

    Notes
    -----
    Capytaine's frame must be seakeep's: x forward, y to port, z up, origin (and
    ``rotation_center``) in the calm waterplane — the excitation's phase is referred to it. At zero
    speed ``omega`` is both the radiation and the wave frequency; with ``forward_speed`` ≠ 0 the
    radiation problems are at Capytaine's ``encounter_omega`` (for one wave direction), the
    excitation at ``omega``.

    Raises
    ------
    InputError
        A missing file or variable (named, with how to compute it), a dimension with several values
        that seakeep cannot take at once (e.g. two water depths), a rotation centre off the origin.
    """
    cds = _normalised(_opened(source))
    dofs = [str(d) for d in cds["added_mass"]["influenced_dof"].values]
    dof_indices(dofs)  # names must be seakeep DOF names (raises, listing them)
    omega, radiation = _radiation(cds, dofs)
    c = None
    if "hydrostatic_stiffness" in cds:
        c = cds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof")
        c = c.sel(influenced_dof=dofs, radiating_dof=dofs).values
    ds = hydro_dataset(
        RadiationArrays(omega=omega, dofs=tuple(dofs), **radiation),
        forward_speed=_scalar(cds, "forward_speed", 0.0),
        hydrostatic_stiffness=c,
        theory=theory,
        excitation=_excitation(cds, dofs),
        rho=_scalar(cds, "rho", 1025.0),
        g=_scalar(cds, "g", 9.81),
        stiffness_includes_gravity=c is not None,
    )
    if "inertia_matrix" in cds:
        m = cds["inertia_matrix"].transpose("influenced_dof", "radiating_dof")
        ds["inertia_matrix"] = (
            ("influenced_dof", "radiating_dof"),
            m.sel(influenced_dof=dofs, radiating_dof=dofs).values,
        )
        ds["inertia_matrix"].attrs["units"] = UNITS["inertia_matrix"]
    return ds


def _opened(source) -> xr.Dataset:
    """The Dataset of ``source`` (a Dataset, or a path read whole), complex values joined."""
    if isinstance(source, xr.Dataset):
        return merge_complex(source)
    if not isinstance(source, (str, Path)):
        raise InputError(
            f"from_capytaine takes a Capytaine xarray.Dataset or the path of its NetCDF file; got "
            f"{type(source).__name__}."
        )
    p = Path(source)
    if not p.is_file():
        raise InputError(
            f"Capytaine file {str(source)!r}: no such file; write one with "
            "capytaine.io.xarray.save_dataset_as_netcdf(path, dataset)."
        )
    return read_dataset(p)


def _normalised(cds: xr.Dataset) -> xr.Dataset:
    """Check what seakeep needs is there; squeeze the dims of one value; DOF names as str."""
    missing = [v for v in ("added_mass", "radiation_damping") if v not in cds]
    if missing:
        raise InputError(
            f"the Capytaine dataset has no {' and no '.join(missing)} (it has "
            f"{sorted(map(str, cds.data_vars)) or 'no variables'}); solve the radiation problems "
            "(capytaine.RadiationProblem for each DOF) and assemble them with capytaine.assemble_dataset."
        )
    if "omega" not in cds["added_mass"].dims:
        raise InputError(
            f"the Capytaine added_mass has dims {cds['added_mass'].dims}; seakeep needs them on 'omega' "
            "(the angular frequency [rad/s]): assemble the dataset with the frequencies as omega, or "
            "swap its dims, e.g. cds.swap_dims({'period': 'omega'})."
        )
    for d in _ONE_VALUE:
        if d in cds.dims:
            if cds.sizes[d] != 1:
                raise InputError(
                    f"the Capytaine dataset has {cds.sizes[d]} values of {d!r} "
                    f"({np.asarray(cds[d].values).tolist()}); seakeep takes one: select it, e.g. "
                    f"cds.sel({d}=...)."
                )
            cds = cds.isel({d: 0})
    extra = [d for d in cds["added_mass"].dims if d not in ("omega", "influenced_dof", "radiating_dof")]
    if extra:
        raise InputError(
            f"the Capytaine added_mass has the dims {extra} besides (omega, influenced_dof, "
            f"radiating_dof); seakeep takes one value of each: select it, e.g. cds.sel({extra[0]}=...)."
        )
    for d in ("influenced_dof", "radiating_dof"):
        if d in cds.coords:
            cds = cds.assign_coords({d: [str(v) for v in np.asarray(cds[d].values).astype(str)]})
    if "rotation_center" in cds.coords:
        rc = np.asarray(cds["rotation_center"].values, float).reshape(-1)
        if rc.size and np.any(np.abs(rc) > 1e-9):
            raise InputError(
                f"the Capytaine rotation_center is {rc.tolist()} m; seakeep's coefficients and "
                "excitation phases are about the vessel-frame origin: solve with the rotation centre "
                "at (0, 0, 0), the origin in the calm waterplane."
            )
    return cds


def _radiation(cds, dofs) -> tuple:
    """(encounter frequencies (W,), {added_mass, radiation_damping} (W, n, n)): finite ω > 0 only,
    sorted; at speed the frequencies are Capytaine's encounter_omega."""
    am = cds["added_mass"].sel(radiating_dof=dofs).transpose("omega", "influenced_dof", "radiating_dof")
    bm = (
        cds["radiation_damping"].sel(radiating_dof=dofs).transpose("omega", "influenced_dof", "radiating_dof")
    )
    w = np.asarray(am["omega"].values, float)
    if _scalar(cds, "forward_speed", 0.0) != 0.0:
        if "encounter_omega" not in cds.coords:
            raise InputError(
                "the Capytaine dataset has a forward speed but no encounter_omega coordinate; the "
                "radiation problems at speed are at the encounter frequency: assemble the dataset with "
                "capytaine.assemble_dataset, which adds it."
            )
        we = cds["encounter_omega"].squeeze(drop=True)
        if we.dims != ("omega",):
            raise InputError(
                f"the Capytaine encounter_omega has dims {we.dims}: radiation problems at speed for "
                "several wave directions; seakeep takes the radiation of one wave direction: select it "
                "(cds.sel(wave_direction=beta)) before merging with the diffraction results."
            )
        w = np.abs(np.asarray(we.values, float))
    a, b = np.asarray(am.values, float), np.asarray(bm.values, float)
    # finite ω > 0 (not Capytaine's 0 and ∞), and not the NaN rows an outer merge with diffraction
    # results on other frequencies leaves
    keep = np.isfinite(w) & (w > 0) & np.isfinite(a).all(axis=(1, 2)) & np.isfinite(b).all(axis=(1, 2))
    order = np.argsort(w[keep], kind="stable")
    pick = np.flatnonzero(keep)[order]
    return w[pick], {"added_mass": a[pick], "radiation_damping": b[pick]}


def _excitation(cds, dofs) -> ExcitationArrays | None:
    """The wave loads, conjugated to e^{+iωt}, at the finite wave frequencies ω > 0."""
    present = {ours: theirs for ours, theirs in _FORCES if theirs in cds}
    if not present:
        return None
    if "excitation_force" not in present and len(present) == 1:
        (have,) = present.values()
        other = "Froude_Krylov_force" if have == "diffraction_force" else "diffraction_force"
        raise InputError(
            f"the Capytaine dataset has {have} but no {other} and no excitation_force; seakeep needs "
            "the excitation: solve the diffraction problems (capytaine.DiffractionProblem) and assemble "
            "both with capytaine.assemble_dataset."
        )
    w = np.asarray(cds["omega"].values, float)
    forces = {}
    for ours, theirs in present.items():
        v = cds[theirs]
        if "wave_direction" not in v.dims:
            v = v.expand_dims("wave_direction")
        v = v.transpose("omega", "wave_direction", "influenced_dof").sel(influenced_dof=dofs)
        forces[ours] = from_capytaine_phasor(np.asarray(v.values))
    keep = np.isfinite(w) & (w > 0)
    for f in forces.values():
        keep &= np.isfinite(f).all(axis=(1, 2))
    forces = {k: f[keep] for k, f in forces.items()}
    beta = np.atleast_1d(np.asarray(cds["wave_direction"].values, float))
    return ExcitationArrays(wave_omega=w[keep], wave_direction=beta, **forces)


def _scalar(cds, name: str, default: float) -> float:
    """A scalar coordinate of the Capytaine dataset (its default when absent)."""
    if name not in cds.coords:
        return default
    return float(np.asarray(cds.coords[name].values).reshape(-1)[0])
