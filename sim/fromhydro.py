"""How a :class:`~seakeep.sim.VesselModel` is assembled from a hydro dataset and its fit.

:meth:`~seakeep.sim.VesselModel.build` solves the hydrodynamics of a hull and fits them;
:meth:`~seakeep.sim.VesselModel.from_hydro` takes a hydro dataset made elsewhere (Capytaine
through :func:`seakeep.hydro.from_capytaine`, another code through
:func:`seakeep.hydro.hydro_dataset`, a file read by :func:`seakeep.hydro.load`). Both end here:
:func:`vessel_matrices` (mass, restoring, course keeping), :func:`fit_sources`,
:func:`warn_unstable`. :func:`hydro_for_vessel` is what ``from_hydro`` checks first — that the
dataset holds what a simulation needs, each refusal naming what is missing and how to supply it.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from seakeep import lazy
from seakeep.conventions import dof_indices
from seakeep.errors import DimensionError, InputError, SeakeepWarning
from seakeep.hydro import MassProperties
from seakeep.hydro.dataset import check_dataset, restoring_stiffness
from seakeep.retardation.impulse import MIN_FREQUENCIES
from seakeep.retardation.report import format_r2

xr = lazy.module("xarray")

__all__ = ["hydro_for_vessel", "vessel_matrices", "fit_sources", "warn_unstable", "RESTORED_DOFS"]

#: DOFs that a floating vessel must restore (a positive diagonal of the restoring matrix).
RESTORED_DOFS = ("Heave", "Roll", "Pitch")
#: At U = 0, the diagonal damping at the highest frequency must have fallen below this fraction of
#: its peak: else the data stop before the radiation has died out and A∞ cannot be found from them.
DAMPING_TAIL_FRACTION = 0.5


def hydro_for_vessel(ds, mass, *, dofs=None, forward_speed=None, hydrostatic_stiffness=None) -> tuple:
    """The dataset cut to the simulated DOFs, those DOFs and the speed: ``(ds, dofs, U)``.

    Refuses (:class:`~seakeep.errors.InputError`, naming what is missing and how to supply it):
    not a hydro dataset; mass properties that are not :class:`~seakeep.hydro.MassProperties` (or
    differ from the ``inertia_matrix`` the dataset's restoring was computed with); a DOF the
    dataset lacks; a speed other than the dataset's; no ``excitation_force``; fewer than
    :data:`~seakeep.retardation.impulse.MIN_FREQUENCIES` valid frequencies; at U = 0 data that end
    before the damping has fallen (no A∞); no restoring in heave, roll or pitch.
    ``hydrostatic_stiffness`` (n, n on the simulated DOFs, without the mass's gravity terms)
    replaces the dataset's.
    """
    if not isinstance(ds, xr.Dataset):
        raise InputError(
            f"from_hydro needs a hydro dataset (xarray.Dataset); got {type(ds).__name__}. Read a file "
            "with seakeep.hydro.load(path), or Capytaine's with seakeep.hydro.from_capytaine(path)."
        )
    check_dataset(ds)
    if not isinstance(mass, MassProperties):
        raise InputError(
            f"mass_properties must be a seakeep.hydro.MassProperties; got {type(mass).__name__}. Give "
            "MassProperties(mass=m, center_of_gravity=(xG, yG, zG), radii_of_gyration=(kxx, kyy, kzz)) "
            "[kg, m] (or inertia= a 3x3 matrix about G [kg m^2])."
        )
    have = [str(d) for d in ds["influenced_dof"].values]
    dofs = tuple(have) if dofs is None else tuple(str(d) for d in dofs)
    dof_indices(dofs)
    lacking = [d for d in dofs if d not in have]
    if lacking:
        raise InputError(
            f"the hydro dataset has the DOFs {have}, not {lacking}; simulate those it has (dofs=...) or "
            f"compute its hydrodynamics with {lacking} too."
        )
    ds = ds.sel(influenced_dof=list(dofs), radiating_dof=list(dofs))
    u = _speed(ds, forward_speed)
    if "excitation_force" not in ds:
        raise InputError(
            "the hydro dataset has no 'excitation_force' (wave_omega, wave_direction, influenced_dof): "
            "a simulation in waves needs it; compute the wave loads (Capytaine: DiffractionProblem, "
            "then assemble_dataset; seakeep: solve(..., wave_omega=...))."
        )
    _check_frequencies(ds, u)
    if hydrostatic_stiffness is not None:
        ds = _with_stiffness(ds, hydrostatic_stiffness, dofs)
    _check_restoring(ds, mass, dofs)
    return ds, dofs, u


def _speed(ds, forward_speed) -> float:
    u_ds = float(ds["forward_speed"].values)
    if forward_speed is None:
        return u_ds
    u = float(forward_speed)
    if not math.isfinite(u) or abs(u - u_ds) > 1e-9 * max(1.0, abs(u_ds)):
        raise InputError(
            f"forward_speed = {forward_speed!r} m/s, but the hydro dataset was computed at U = {u_ds:.6g} "
            "m/s (its coordinate forward_speed): the radiation and excitation depend on the speed; "
            "give the dataset's speed (or leave forward_speed out), or compute the hydrodynamics at "
            f"{forward_speed!r} m/s."
        )
    return u_ds


def _check_frequencies(ds, u: float) -> None:
    w = np.asarray(ds["omega"].values, float)
    valid = np.asarray(ds["valid"].values, bool) if "valid" in ds else np.ones(w.size, bool)
    if valid.sum() < MIN_FREQUENCIES:
        raise InputError(
            f"the hydro dataset has {int(valid.sum())} valid radiation frequencies; the radiation fit "
            f"needs at least {MIN_FREQUENCIES}, from below the damping's peak to where it has died "
            "out: compute more frequencies (omega)."
        )
    if u != 0.0:  # with speed B∞ ≠ 0: the damping need not fall
        return
    b = np.einsum("wkk->wk", np.asarray(ds["radiation_damping"].values, float)[valid])
    for k, name in enumerate(ds["influenced_dof"].values):
        peak = float(b[:, k].max())
        if peak > 0 and b[-1, k] > DAMPING_TAIL_FRACTION * peak:
            wv = w[valid]
            raise InputError(
                f"the hydro dataset ends at omega = {wv[-1]:.4g} rad/s, where the {name} damping is still "
                f"{b[-1, k] / peak:.0%} of its peak: the added mass at infinite frequency (A∞) cannot be "
                "found from it; compute higher frequencies, past where the damping has fallen below "
                f"{DAMPING_TAIL_FRACTION:.0%} of its peak (and check the top of the band for the "
                "irregular frequencies of a panel code: Capytaine removes them with a lid_mesh)."
            )


def _with_stiffness(ds, c, dofs):
    c = np.asarray(c, float)
    if c.shape != (len(dofs), len(dofs)) or not np.all(np.isfinite(c)):
        raise DimensionError(
            f"hydrostatic_stiffness must be a finite {len(dofs)}x{len(dofs)} matrix on the DOFs {list(dofs)} "
            f"[N/m, N, N m/rad]; got shape {c.shape}."
        )
    out = ds.copy()
    out["hydrostatic_stiffness"] = (("influenced_dof", "radiating_dof"), c, ds["hydrostatic_stiffness"].attrs)
    out.attrs["stiffness_includes_gravity"] = 0
    return out.drop_vars("inertia_matrix", errors="ignore")


def _check_restoring(ds, mass: MassProperties, dofs) -> None:
    idx = list(dof_indices(dofs))
    g = float(ds["g"].values)
    c = np.asarray(ds["hydrostatic_stiffness"].values, float)
    with_g = bool(ds.attrs.get("stiffness_includes_gravity", 0))
    grav = np.zeros_like(c) if with_g else mass.gravity_stiffness(g)[np.ix_(idx, idx)]
    if with_g and "inertia_matrix" in ds:
        theirs = np.asarray(ds["inertia_matrix"].values, float)
        ours = mass.mass_matrix[np.ix_(idx, idx)]
        if not np.allclose(ours, theirs, rtol=1e-6, atol=1e-9 * np.abs(theirs).max()):
            raise InputError(
                "the hydro dataset's hydrostatic_stiffness holds the gravity terms of the mass in its "
                f"inertia_matrix (mass {theirs[0, 0]:.6g} kg), which differs from mass_properties (mass "
                f"{mass.mass:.6g} kg, G {mass.center_of_gravity.tolist()} m); give the mass properties "
                "the hydrostatics were computed with, or hydrostatic_stiffness= without gravity terms."
            )
    for name in RESTORED_DOFS:
        if name in dofs:
            k = dofs.index(name)
            if not c[k, k] + grav[k, k] > 0:
                raise InputError(
                    f"the restoring of {name} is {c[k, k] + grav[k, k]:.6g} (hydrostatic_stiffness "
                    f"{c[k, k]:.6g}, gravity of the mass {grav[k, k]:.6g}; SI): a floating vessel needs it "
                    "> 0. If the dataset lacks it (Capytaine computes hydrostatic_stiffness only for a "
                    "body with a center_of_mass), give it: from_hydro(..., hydrostatic_stiffness=C) "
                    "(buoyancy part, on the simulated DOFs); else check the centre of gravity."
                )


def vessel_matrices(ds, mass, model, dofs, *, g, course_keeping) -> tuple:
    """(mass (n, n), restoring (n, n), course-keeping damping (n, n)) of the simulated DOFs."""
    idx = list(dof_indices(dofs))
    mm = mass.mass_matrix[np.ix_(idx, idx)]
    c = restoring_stiffness(ds)
    if not ds.attrs.get("stiffness_includes_gravity", 0):
        c = c + mass.gravity_stiffness(g)[np.ix_(idx, idx)]
    cdamp = np.zeros_like(c)
    if course_keeping is not None:
        tc = float(course_keeping)
        if not (math.isfinite(tc) and tc > 0):
            raise InputError(f"course_keeping is a period in seconds > 0; got {course_keeping!r}.")
        for name in ("Sway", "Yaw"):
            if name in dofs:
                k = dofs.index(name)
                m_k = mm[k, k] + model.added_mass_inf[k, k]
                c[k, k] += m_k * (2 * math.pi / tc) ** 2
                cdamp[k, k] += 2 * 0.7 * math.sqrt(m_k * m_k * (2 * math.pi / tc) ** 2)
    return mm, c, cdamp


def fit_sources(theory, model, course_keeping, *, excitation: str = "stf") -> dict:
    """Which theory gave which part, and the fit's size and quality."""
    r2 = min(np.nanmin(np.diag(model.report.r2_added_mass)), np.nanmin(np.diag(model.report.r2_damping)))
    sources = {
        "radiation": theory,
        "excitation": excitation,
        "fit": f"{model.report.n_poles} poles, R² diagonal >= {format_r2(r2)}",
    }
    if course_keeping is not None:
        sources["course_keeping"] = (
            f"sway and yaw springs and dampers, period {float(course_keeping):g} s, 0.7 critical"
        )
    return sources


def warn_unstable(growth, *, theory, u, model, dofs, stacklevel: int = 4) -> None:
    """The warning that the vessel's Cummins system grows (eigenvalue real part ``growth`` > 0)."""
    cause = (
        "with sway and yaw and nothing to keep the course (no rudder under an autopilot), a "
        "directionally unstable hull drifts off — give it a rudder and autopilot='auto', or course "
        "keeping, or simulate heave and pitch"
        if {"Sway", "Yaw"} & set(dofs)
        else "the ordinary strip method's coefficients at speed fit no causal model: use theory='stf' or "
        "'2.5d-linear'"
        if theory == "strip"
        else "check the fit report (vessel.radiation.report)"
    )
    warnings.warn(
        f"the Cummins system of this vessel is unstable: an eigenvalue with real part {growth:.3g} 1/s > 0 "
        f"({theory} radiation at U = {u:.3g} m/s, fit passivity margin {model.report.passivity_margin:.3g}); "
        f"a simulation will grow without bound. {cause}.",
        SeakeepWarning,
        stacklevel=stacklevel,
    )
