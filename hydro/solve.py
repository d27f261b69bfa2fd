"""``solve``: hydrodynamic coefficients and wave excitation of a hull, as a hydro dataset."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.conventions import G, dof_indices, encounter_frequency
from seakeep.errors import InputError, check_option
from seakeep.hydro.dataset import ExcitationArrays, RadiationArrays, SectionArrays, hydro_dataset
from seakeep.hydro.geometry import Hull, hydrostatics
from seakeep.hydro.strip import DOFS, StripResult, section_solutions, strip_excitation, strip_radiation
from seakeep.hydro.twofive import (
    FN_MIN,
    MarchSettings,
    froude_validity,
    march_radiation,
    radiation_coefficients,
)
from seakeep.hydro.twofive.validity import validity

__all__ = ["solve", "THEORIES", "radiation_omega_grid"]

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


def radiation_omega_grid(
    wave_omega, wave_direction, forward_speed: float, *, g: float = G, n_min: int = 40
) -> np.ndarray:
    """Encounter frequencies [rad/s] for the radiation problems of an excitation grid.

    Log-spaced over the wave frequencies and every |ω_e| of (wave_omega × wave_direction) at the
    speed U (zero encounter frequencies, a ship riding with a wave, left out), with as many points
    as the wave grid and at least ``n_min``: the band the RAOs of that grid interpolate A, B in.
    """
    w0 = np.atleast_1d(np.asarray(wave_omega, dtype=float))
    beta = np.atleast_1d(np.asarray(wave_direction, dtype=float))
    we = np.abs(encounter_frequency(w0[:, None], forward_speed, beta[None, :], g=g))
    we = we[we > 1e-6]
    return np.geomspace(min(w0.min(), we.min()), max(w0.max(), we.max()), max(w0.size, n_min))


def solve(
    hull: Hull,
    *,
    forward_speed: float,
    omega,
    wave_omega=None,
    wave_direction=None,
    theory: str = "stf",
    rho: float = 1025.0,
    g: float = 9.81,
    dofs=DOFS,
    keep_sections: bool = False,
    n_panels: int = 24,
    progress: bool = False,
):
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

    Examples
    --------
    The default vessel at Fn 0.6 in heave and pitch, by STF strip theory and by the 2.5D theory:

    >>> import math
    >>> from seakeep.hydro import Hull, solve
    >>> hull = Hull.default(n_stations=21)
    >>> u = 0.6 * math.sqrt(9.81 * hull.length)
    >>> ds = solve(hull, forward_speed=u, omega=[8.0, 12.0], dofs=("Heave", "Pitch"))
    >>> dict(ds.sizes)
    {'omega': 2, 'influenced_dof': 2, 'radiating_dof': 2}
    >>> bool((ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave") > 0).all())
    True
    """
    u, dofs, w = _check_inputs(theory, forward_speed, dofs, omega)
    waves = _waves(wave_omega, wave_direction, u, g)
    from tqdm.auto import tqdm  # here: the tqdm package alone takes ~60 ms to import

    bar = tqdm(total=3 if waves else 2, desc=f"seakeep {theory}", disable=not progress, unit="stage")
    wet = hull.calm
    x = wet.x
    sol = _section_solutions(
        wet, [w] if theory != "2.5d-linear" else [], waves, rho=rho, g=g, n_panels=n_panels
    )
    bar.update()
    march = (
        _march(hull, w, u, rho=rho, g=g, dofs=dofs, n_panels=n_panels) if theory == "2.5d-linear" else None
    )
    rad = march.strip if march else strip_radiation(x, sol, w, forward_speed=u, theory=theory, dofs=dofs)
    bar.update()
    loads = None
    if waves:
        loads = strip_excitation(
            x,
            sol,
            waves.omega,
            waves.direction,
            forward_speed=u,
            rho=rho,
            g=g,
            dofs=dofs,
            encounter_omega=waves.encounter,
        )
        bar.update()
    bar.close()
    idx = list(dof_indices(dofs))
    ds = hydro_dataset(
        RadiationArrays(
            omega=w,
            added_mass=rad.added_mass,
            radiation_damping=rad.damping,
            dofs=dofs,
            valid=march.valid if march else None,
        ),
        hydrostatic_stiffness=hydrostatics(hull, rho=rho, g=g).stiffness[np.ix_(idx, idx)],
        excitation=_excitation(waves, loads),
        sections=_sections(rad, loads if theory != "2.5d-linear" else None) if keep_sections else None,
        forward_speed=u,
        theory=theory,
        rho=rho,
        g=g,
        validity=_VALIDITY_2P5D
        if march
        else f"{_LABELS[theory]}: no validity limit is imposed (strip theories lose "
        "accuracy at high speed and low frequency)",
    )
    if march is None:
        return ds
    return ds.assign_attrs(
        froude_number=march.froude_number,
        froude_number_valid=int(march.froude_valid),
        froude_number_min=FN_MIN,
        froude_number_source="Faltinsen & Zhao (1991) §3: agreement with Michell's integral "
        "at Fn > ca. 0.5, large disagreement below (transverse waves neglected)",
    )


def _section_solutions(wet, radiation_omega, waves, *, rho, g, n_panels):
    """The 2D solutions the strip radiation (at ``radiation_omega``) and the excitation (at every
    |ω_e|) need, or None when neither does (2.5D radiation without excitation)."""
    need = list(radiation_omega) + ([np.abs(waves.encounter).ravel()] if waves else [])
    if not need:
        return None
    need = np.concatenate(need)
    contours = [(s.y, s.z - s.waterline_z) for s in wet.sections]
    return section_solutions(contours, need[need > 1e-6], rho=rho, g=g, n_panels=n_panels)


def _excitation(waves, loads) -> ExcitationArrays | None:
    if loads is None:
        return None
    return ExcitationArrays(
        wave_omega=waves.omega,
        wave_direction=waves.direction,
        froude_krylov_force=loads[0],
        diffraction_force=loads[1],
    )


def _check_inputs(theory, forward_speed, dofs, omega):
    check_option("theory", theory, THEORIES)
    u = float(forward_speed)
    if not (math.isfinite(u) and u >= 0):
        raise InputError(f"forward_speed must be a finite speed >= 0 m/s; got {forward_speed!r}.")
    dofs = tuple(dofs)
    for d in dofs:
        check_option("dofs entry", d, DOFS)
    return u, dofs, _frequencies("omega", omega)


def _sections(rad: StripResult, loads) -> SectionArrays:
    """The sectional distributions; the strip theories' wave loads along the hull when given."""
    return SectionArrays(
        x=rad.x,
        added_mass=rad.section_added_mass,
        radiation_damping=rad.section_damping,
        froude_krylov_force=None if loads is None else np.moveaxis(loads[2], 2, 0),
        diffraction_force=None if loads is None else np.moveaxis(loads[3], 2, 0),
    )


_LABELS = {
    "stf": "strip theory, Salvesen-Tuck-Faltinsen (1970) with transom terms",
    "strip": "ordinary strip method (Korvin-Kroukovsky & Jacobs 1957)",
    "2.5d-linear": "linear 2.5D theory",
}
_VALIDITY_2P5D = (
    "linear 2.5D theory (Faltinsen & Zhao 1991): valid where tau = omega U / g > 1/4, "
    "see 'valid'; excitation from STF strip theory"
)


@dataclass(frozen=True)
class _Waves:
    """The excitation's wave frequencies (Ω,) [rad/s], headings (D,) [rad] and signed encounter
    frequencies (Ω, D) [rad/s]."""

    omega: np.ndarray
    direction: np.ndarray
    encounter: np.ndarray


def _waves(wave_omega, wave_direction, u, g) -> _Waves | None:
    if (wave_omega is None) != (wave_direction is None):
        raise InputError("give both wave_omega and wave_direction for the excitation, or neither.")
    if wave_omega is None:
        return None
    w0 = _frequencies("wave_omega", wave_omega)
    beta = np.atleast_1d(np.asarray(wave_direction, dtype=float))
    if not np.all(np.isfinite(beta)):
        raise InputError("wave_direction must be finite [rad].")
    return _Waves(omega=w0, direction=beta, encounter=encounter_frequency(w0[:, None], u, beta[None, :], g=g))


@dataclass(frozen=True)
class _March:
    """The 2.5D radiation of :func:`solve`: coefficients in the strip theories' layout, the τ mask,
    the Froude number and whether it is in the theory's range."""

    strip: StripResult
    valid: np.ndarray
    froude_number: float
    froude_valid: bool


def _march(hull, w, u, *, rho, g, dofs, n_panels) -> _March:
    valid = validity(w, u, g)
    fn, fn_ok = froude_validity(hull, u, g)
    res = march_radiation(
        hull,
        w,
        forward_speed=u,
        rho=rho,
        g=g,
        settings=MarchSettings(n_body=n_panels),
        symmetric=any(d in dofs for d in ("Heave", "Pitch")),
        antisymmetric=any(d in dofs for d in ("Sway", "Roll", "Yaw")),
    )
    rc = radiation_coefficients(res, dofs=dofs)
    rad = StripResult(
        omega=w,
        x=rc.x,
        added_mass=rc.added_mass,
        damping=rc.radiation_damping,
        section_added_mass=rc.section_added_mass,
        section_damping=rc.section_radiation_damping,
    )
    return _March(strip=rad, valid=valid, froude_number=fn, froude_valid=fn_ok)
