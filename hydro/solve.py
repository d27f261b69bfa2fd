"""``solve``: hydrodynamic coefficients and wave excitation of a hull, as a hydro dataset."""

from __future__ import annotations

import math

import numpy as np

from seakeep.conventions import encounter_frequency
from seakeep.errors import InputError, check_option
from seakeep.hydro.dataset import hydro_dataset
from seakeep.hydro.hull import Hull
from seakeep.hydro.hydrostatics import hydrostatics
from seakeep.hydro.strip import DOFS, StripResult, section_solutions, strip_excitation, strip_radiation

__all__ = ["solve", "THEORIES"]

#: Theories of :func:`solve`.
THEORIES = ("stf", "strip", "2.5d-linear")


def _frequencies(name, values) -> np.ndarray:
    w = np.atleast_1d(np.asarray(values, dtype=float))
    if w.ndim != 1 or w.size == 0:
        raise InputError(f"{name} must be a 1-D array of frequencies [rad/s]; got shape {w.shape}.")
    if not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise InputError(f"{name} must be finite and > 0 rad/s; got min {w.min()!r}.")
    if np.any(np.diff(w) <= 0):
        raise InputError(f"{name} must be strictly increasing (sorted, no duplicates).")
    return w


def solve(hull: Hull, *, forward_speed: float, omega, wave_omega=None, wave_direction=None, theory: str = "stf",
          rho: float = 1025.0, g: float = 9.81, dofs=DOFS, keep_sections: bool = False, n_panels: int = 24,
          progress: bool = False):
    """Added mass, damping, restoring and wave excitation of ``hull`` at forward speed.

    Parameters
    ----------
    hull
        The hull, at its calm waterline (zero heave and pitch).
    forward_speed
        U [m/s] ≥ 0, along +x.
    omega
        (W,) encounter frequencies of the radiation coefficients [rad/s], increasing.
    wave_omega, wave_direction
        (Ω,) wave frequencies [rad/s] and (D,) headings β [rad] (direction of travel from +x
        towards port; π is head seas) of the excitation; both or neither.
    theory
        "stf" (Salvesen–Tuck–Faltinsen with transom terms), "strip" (the ordinary strip
        method) or "2.5d-linear" (the linear 2.5D theory of Faltinsen & Zhao 1991, radiation
        only: its excitation, when asked for, is STF's of the same hull; frequencies with
        τ = ωU/g ≤ 1/4 are flagged invalid and warned about). The excitation is STF's for all.
    rho, g
        Water density [kg/m³] and gravity [m/s²].
    dofs
        DOFs solved, a subset of ("Sway", "Heave", "Roll", "Pitch", "Yaw").
    keep_sections
        Add ``section_added_mass`` and ``section_radiation_damping`` on (x, omega, ...) and, with
        excitation, ``section_Froude_Krylov_force`` and ``section_diffraction_force`` on
        (x, wave_omega, wave_direction, influenced_dof) [per metre].
    n_panels
        Panels on each half-section of the 2D solver.
    progress
        Show a progress bar (tqdm) over the stages.

    Returns
    -------
    xarray.Dataset
        The hydro dataset (``seakeep.hydro.dataset``); the hydrostatic stiffness is the buoyancy
        part (no mass is known here: ``rao`` adds the gravity terms).
    """
    check_option("theory", theory, THEORIES)
    u = float(forward_speed)
    if not (math.isfinite(u) and u >= 0):
        raise InputError(f"forward_speed must be a finite speed >= 0 m/s; got {forward_speed!r}.")
    dofs = tuple(dofs)
    for d in dofs:
        check_option("dofs entry", d, DOFS)
    w = _frequencies("omega", omega)
    if (wave_omega is None) != (wave_direction is None):
        raise InputError("give both wave_omega and wave_direction for the excitation, or neither.")
    freqs = [w]
    we = None
    if wave_omega is not None:
        w0 = _frequencies("wave_omega", wave_omega)
        beta = np.atleast_1d(np.asarray(wave_direction, dtype=float))
        if not np.all(np.isfinite(beta)):
            raise InputError("wave_direction must be finite [rad].")
        we = encounter_frequency(w0[:, None], u, beta[None, :], g=g)
        freqs.append(np.abs(we).ravel())
    from tqdm.auto import tqdm

    bar = tqdm(total=3 if we is not None else 2, desc=f"seakeep {theory}", disable=not progress, unit="stage")
    wet = hull.calm
    x = wet.x
    contours = [(s.y, s.z - s.waterline_z) for s in wet.sections]
    sol = None
    if theory != "2.5d-linear" or we is not None:
        need = np.concatenate(freqs if theory != "2.5d-linear" else freqs[1:])
        need = need[need > 1e-6]
        sol = section_solutions(contours, need, rho=rho, g=g, n_panels=n_panels)
    bar.update()
    valid = None
    validity = None
    froude = None
    if theory == "2.5d-linear":
        from seakeep.hydro.march import (MarchSettings, froude_validity, march_radiation, radiation_coefficients,
                                         validity as _validity)

        valid = _validity(w, u, g)
        froude = froude_validity(hull, u, g)
        sym = any(d in dofs for d in ("Heave", "Pitch"))
        anti = any(d in dofs for d in ("Sway", "Roll", "Yaw"))
        res = march_radiation(hull, w, forward_speed=u, rho=rho, g=g, settings=MarchSettings(n_body=n_panels),
                              symmetric=sym, antisymmetric=anti)
        am, bm, sam, sbm, xs = radiation_coefficients(res, forward_speed=u, dofs=dofs)
        rad = StripResult(omega=w, x=xs, added_mass=am, damping=bm, section_added_mass=sam, section_damping=sbm)
        x_sections = xs
        validity = ("linear 2.5D theory (Faltinsen & Zhao 1991): valid where tau = omega U / g > 1/4, "
                    "see 'valid'; excitation from STF strip theory")
    else:
        rad = strip_radiation(x, sol, w, forward_speed=u, theory=theory, dofs=dofs)
        x_sections = x
    bar.update()
    exc = {}
    if we is not None:
        fk, fd, sfk, sfd = strip_excitation(x, sol, w0, beta, forward_speed=u, rho=rho, g=g, dofs=dofs,
                                            encounter_omega=we)
        exc = dict(wave_omega=w0, wave_direction=beta, froude_krylov_force=fk, diffraction_force=fd)
        bar.update()
    bar.close()
    from seakeep.conventions import dof_indices

    idx = list(dof_indices(dofs))
    c = hydrostatics(hull, rho=rho, g=g).stiffness[np.ix_(idx, idx)]
    sections = {}
    if keep_sections:
        sections = dict(x=x_sections, section_added_mass=rad.section_added_mass,
                        section_radiation_damping=rad.section_damping)
        if we is not None and theory != "2.5d-linear":
            sections.update(section_froude_krylov_force=np.moveaxis(sfk, 2, 0),
                            section_diffraction_force=np.moveaxis(sfd, 2, 0))
    label = {"stf": "strip theory, Salvesen-Tuck-Faltinsen (1970) with transom terms",
             "strip": "ordinary strip method (Korvin-Kroukovsky & Jacobs 1957)",
             "2.5d-linear": "linear 2.5D theory"}[theory]
    ds = hydro_dataset(
        omega=w, added_mass=rad.added_mass, radiation_damping=rad.damping, forward_speed=u, dofs=dofs,
        hydrostatic_stiffness=c, theory=theory, rho=rho, g=g, valid=valid,
        validity=validity or f"{label}: no validity limit is imposed (strip theories lose accuracy at high speed and low frequency)",
        **exc, **sections,
    )
    if froude is None:
        return ds
    from seakeep.hydro.march import FN_MIN

    return ds.assign_attrs(froude_number=froude[0], froude_number_valid=int(froude[1]), froude_number_min=FN_MIN,
                           froude_number_source="Faltinsen & Zhao (1991) §3: agreement with Michell's integral "
                                                "at Fn > ca. 0.5, large disagreement below (transverse waves neglected)")
