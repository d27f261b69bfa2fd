"""Frequency-domain response amplitude operators (RAOs) from a hydro dataset."""

from __future__ import annotations

import numpy as np

from seakeep import lazy
from seakeep.conventions import dof_indices, vertical_arms
from seakeep.errors import InputError
from seakeep.hydro.dataset import check_dataset, restoring_stiffness
from seakeep.hydro.geometry.mass import MassProperties

xr = lazy.module("xarray")
interpolate = lazy.module("scipy.interpolate")

__all__ = ["rao", "point_motion", "point_acceleration"]


def rao(
    ds: xr.Dataset, mass_properties: MassProperties, *, wave_omega=None, wave_direction=None
) -> xr.DataArray:
    """Complex RAOs: motion per unit wave amplitude, solving per wave frequency and heading

        [−ω_e² (M + A(ω_e)) + iω_e B(ω_e) + C] X = F(ω, β),

    with A, B interpolated (cubic spline) from the dataset's ``omega`` grid at |ω_e| (A and B are
    even in ω, so negative encounter frequencies in following seas use |ω_e|), M the rigid-body
    mass matrix about the origin and C the dataset's stiffness plus the gravity terms of the mass
    (unless the dataset's stiffness includes them).

    Parameters
    ----------
    ds
        Hydro dataset with excitation.
    mass_properties
        Mass, centre of gravity and inertia.
    wave_omega, wave_direction
        Subsets of the dataset's excitation coordinates (default: all).

    Returns
    -------
    xarray.DataArray
        Dims (wave_omega, wave_direction, dof): m per m for translations, rad per m for
        rotations, e^{+iωt}, phase relative to the wave crest at the origin.
    """
    check_dataset(ds)
    if "excitation_force" not in ds:
        raise InputError("the dataset has no excitation_force; solve with wave_omega= and wave_direction=.")
    sub = ds
    if wave_omega is not None:
        sub = sub.sel(wave_omega=np.atleast_1d(wave_omega))
    if wave_direction is not None:
        sub = sub.sel(wave_direction=np.atleast_1d(wave_direction))
    dofs = [str(d) for d in ds["influenced_dof"].values]
    idx = list(dof_indices(dofs))
    g = float(ds.coords["g"])
    m = mass_properties.mass_matrix[np.ix_(idx, idx)]
    c = restoring_stiffness(ds)
    if not ds.attrs.get("stiffness_includes_gravity", 0):
        c = c + mass_properties.gravity_stiffness(g)[np.ix_(idx, idx)]
    w = ds["omega"].values
    we = sub["encounter_omega"].values
    awe = np.abs(we)
    lo, hi = w[0], w[-1]
    if awe.min() < lo * (1 - 1e-12) or awe.max() > hi * (1 + 1e-12):
        raise InputError(
            f"encounter frequencies span {awe.min():.4g} .. {awe.max():.4g} rad/s but the radiation data "
            f"cover {lo:.4g} .. {hi:.4g} rad/s; solve with an omega grid that covers them (no extrapolation)."
        )
    if w.size < 4:
        raise InputError(f"rao needs the radiation data at >= 4 frequencies to interpolate; got {w.size}.")
    a = interpolate.CubicSpline(w, ds["added_mass"].values, axis=0)(awe)
    b = interpolate.CubicSpline(w, ds["radiation_damping"].values, axis=0)(awe)
    f = sub["excitation_force"].values
    wee = we[..., None, None]
    lhs = -(wee**2) * (m + a) + 1j * wee * b + c
    x = np.linalg.solve(lhs, f[..., None])[..., 0]
    return xr.DataArray(
        x,
        dims=("wave_omega", "wave_direction", "dof"),
        coords={
            "wave_omega": sub["wave_omega"].values,
            "wave_direction": sub["wave_direction"].values,
            "dof": dofs,
            "encounter_omega": (("wave_omega", "wave_direction"), we),
        },
        attrs={"units": "m/m for translations, rad/m for rotations", "phasor": ds.attrs.get("phasor", "")},
        name="rao",
    )


def point_motion(rao_da: xr.DataArray, point) -> xr.DataArray:
    """Vertical motion transfer function at a point (x, y, z) of the vessel [m per m of wave]:
    z_p = η3 + y η4 − x η5 (small rotations; positive roll lifts port, positive pitch lowers the
    bow). See :func:`point_acceleration` for the acceleration."""
    dofs = [str(d) for d in rao_da["dof"].values]
    arms = xr.DataArray(vertical_arms(point, dofs), dims="dof", coords={"dof": rao_da["dof"].values})
    return (arms * rao_da).sum("dof")


def point_acceleration(rao_da: xr.DataArray, point) -> xr.DataArray:
    """Vertical acceleration transfer function at a point [m/s² per m of wave]: −ω_e² z_p, with
    ω_e the RAO's ``encounter_omega`` coordinate (the motion is seen at the encounter frequency)."""
    we = rao_da["encounter_omega"]
    out = -(we**2) * point_motion(rao_da, point)
    out.attrs["units"] = "m/s^2 per m of wave amplitude"
    return out
