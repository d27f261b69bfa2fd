"""Capytaine's results brought into seakeep's hydro dataset (conjugated to e^{+iωt}, dims by name)."""

from __future__ import annotations

from seakeep import lazy
from seakeep.conventions import dof_indices, from_capytaine_phasor
from seakeep.errors import InputError
from seakeep.hydro.dataset import ExcitationArrays, RadiationArrays, hydro_dataset

xr = lazy.module("xarray")

__all__ = ["from_capytaine"]


def from_capytaine(cds: xr.Dataset, *, theory: str = "capytaine") -> xr.Dataset:
    """Convert a Capytaine dataset (``capytaine.assemble_dataset``) to seakeep's layout.

    Conjugates complex amplitudes (Capytaine's e^{-iωt} → e^{+iωt}), orders the radiation dims
    by name as (omega, influenced_dof, radiating_dof) and the excitation dims as
    (wave_omega, wave_direction, influenced_dof), and keeps Capytaine's DOF names when they are
    seakeep's. Capytaine's frame must already be x forward, y to port, z up (the usual choice);
    its ``omega`` is the frequency of the radiation problems.
    """
    if "added_mass" not in cds or "radiation_damping" not in cds:
        raise InputError(
            "the Capytaine dataset has no added_mass / radiation_damping (solve radiation problems)."
        )
    am = cds["added_mass"].transpose("omega", "influenced_dof", "radiating_dof")
    bm = cds["radiation_damping"].transpose("omega", "influenced_dof", "radiating_dof")
    dofs = [str(d) for d in am["influenced_dof"].values]
    if [str(d) for d in am["radiating_dof"].values] != dofs:
        am = am.sel(radiating_dof=dofs)
        bm = bm.sel(radiating_dof=dofs)
    dof_indices(dofs)  # names must be seakeep DOF names (raises, listing them)
    excitation = None
    if "excitation_force" in cds or "diffraction_force" in cds:
        forces = {}
        for ours, theirs in (
            ("excitation_force", "excitation_force"),
            ("froude_krylov_force", "Froude_Krylov_force"),
            ("diffraction_force", "diffraction_force"),
        ):
            if theirs in cds:
                v = (
                    cds[theirs]
                    .transpose("omega", "wave_direction", "influenced_dof")
                    .sel(influenced_dof=dofs)
                )
                forces[ours] = from_capytaine_phasor(v.values)
        excitation = ExcitationArrays(
            wave_omega=cds["omega"].values, wave_direction=cds["wave_direction"].values, **forces
        )
    c = None
    if "hydrostatic_stiffness" in cds:
        c = (
            cds["hydrostatic_stiffness"]
            .transpose("influenced_dof", "radiating_dof")
            .sel(influenced_dof=dofs, radiating_dof=dofs)
            .values
        )
    speed = float(cds.coords["forward_speed"].values) if "forward_speed" in cds.coords else 0.0
    return hydro_dataset(
        RadiationArrays(
            omega=am["omega"].values, added_mass=am.values, radiation_damping=bm.values, dofs=tuple(dofs)
        ),
        forward_speed=speed,
        hydrostatic_stiffness=c,
        theory=theory,
        excitation=excitation,
        rho=float(cds.coords["rho"].values) if "rho" in cds.coords else 1025.0,
        g=float(cds.coords["g"].values) if "g" in cds.coords else 9.81,
    )
