"""``solve``: hydrodynamic coefficients and wave excitation of a hull, as a hydro dataset."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.conventions import G, dof_indices, encounter_frequency, froude_number
from seakeep.errors import InputError, check_option
from seakeep.hydro.dataset import ExcitationArrays, RadiationArrays, SectionArrays, hydro_dataset
from seakeep.hydro.geometry import Hull, hydrostatics
from seakeep.hydro.inputs import check_gravity, check_interaction, check_positive, frequencies, headings
from seakeep.hydro.strip import DOFS, StripResult, section_solutions, strip_excitation, strip_radiation
from seakeep.hydro.twofive import (
    FN_MIN,
    MarchSettings,
    froude_validity,
    march_radiation,
    radiation_coefficients,
)
from seakeep.hydro.twofive.interaction_march import interaction_coefficients, march_interaction
from seakeep.hydro.twofive.quasi_steady import dataset_variables, quasi_steady, waterline_variables
from seakeep.hydro.twofive.validity import validity

__all__ = ["solve", "THEORIES", "radiation_omega_grid", "MAX_SECTION_BYTES", "MAX_SECTION_ENTRIES"]

#: Theories of :func:`solve`.
THEORIES = ("stf", "strip", "2.5d-linear")
#: Limits of the 2D section problems :func:`solve` sets up, estimated before anything is allocated:
#: the memory of the solver's largest block of work arrays [bytes] and the influence-matrix
#: entries over all frequencies (stations × panels² × frequencies; 3–6 µs each, measured on 2 cores).
MAX_SECTION_BYTES = 4 * 2**30
MAX_SECTION_ENTRIES = 200_000_000
_BYTES_PER_ENTRY = 320  # measured: section2d's blocks hold ~20 complex (S, W, M, M) work arrays
_BLOCK_ENTRIES = 4_000_000  # section2d.solve_sections stacks frequencies into blocks this large
_MAX_DIRECT = 32  # distinct frequencies solved directly (strip.section_solutions' max_direct)


def radiation_omega_grid(
    wave_omega, wave_direction, forward_speed: float, *, g: float = G, n_min: int = 40
) -> np.ndarray:
    """Encounter frequencies [rad/s] for the radiation problems of an excitation grid.

    Log-spaced over the wave frequencies and every |ω_e| of (wave_omega × wave_direction) at the
    speed U (zero encounter frequencies, a ship riding with a wave, left out), with as many points
    as the wave grid and at least ``n_min``: the band the RAOs of that grid interpolate A, B in.
    """
    check_gravity(g)
    w0 = np.atleast_1d(np.asarray(wave_omega, dtype=float))
    beta = headings(wave_direction)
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
    interaction: str | None = None,
    steady_theory: str = "linear",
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
    interaction
        None, or "quasi-steady" (theory "2.5d-linear" only): the part of the steady–unsteady
        interaction that survives as ω → 0, the steady force's change with heave and pitch beyond
        the radiation theory's own (:func:`seakeep.hydro.twofive.quasi_steady.quasi_steady`), as
        ``interaction_stiffness`` with its standard error and the waterline diagnostics per
        station (``waterline_fluid_angle``, ``waterline_exponent``); nine steady flows more.
        Or "march": the interaction at every ω, the radiation marched with the linear steady
        flow's particular solutions and the free surface as the control surface
        (:func:`seakeep.hydro.twofive.interaction_march.march_interaction`): the translation
        identity exact, the Wigley's heave and pitch at ω → 0 the steady derivative within 2 %;
        refused for a hull flared at its waterline (``waterline_m_integrable`` false anywhere: it
        does not converge there) and for roll (not verified); docs/validation.md §4.
    steady_theory
        The steady flow of the interaction: "linear" or "nonlinear".
    progress
        Show a progress bar (tqdm) over the stages.

    Returns
    -------
    xarray.Dataset
        The hydro dataset (``seakeep.hydro.dataset``); the hydrostatic stiffness is the buoyancy
        part (no mass is known here: ``rao`` adds the gravity terms).

    Raises
    ------
    InputError
        Before any work: g or rho not a finite number > 0, a heading beyond ±2π (degrees given
        for radians), or 2D section problems estimated beyond :data:`MAX_SECTION_BYTES` or
        :data:`MAX_SECTION_ENTRIES` (the message gives the estimate and what to lower).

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
    u, dofs, w = _check_inputs(hull, theory, forward_speed, dofs, omega)
    check_interaction(interaction, steady_theory, theory=theory, forward_speed=u, hull=hull, dofs=dofs)
    check_gravity(g)
    check_positive("rho", rho, "the water density, a finite number > 0 kg/m³ (sea water 1025, fresh 1000)")
    waves = _waves(wave_omega, wave_direction, u, g)
    wet = hull.calm
    x = wet.x
    need = _section_omega([w] if theory != "2.5d-linear" else [], waves)
    _check_section_grid(hull, need, u=u, g=g, n_panels=n_panels)
    from tqdm.auto import tqdm  # here: the tqdm package alone takes ~60 ms to import

    bar = tqdm(
        total=(3 if waves else 2) + (interaction == "quasi-steady"),
        desc=f"seakeep {theory}",
        disable=not progress,
        unit="stage",
    )
    sol = _section_solutions(wet, need, rho=rho, g=g, n_panels=n_panels)
    bar.update()
    march = (
        _march(hull, w, u, rho=rho, g=g, dofs=dofs, n_panels=n_panels, interaction=interaction)
        if theory == "2.5d-linear"
        else None
    )
    rad = march.strip if march else strip_radiation(x, sol, w, forward_speed=u, theory=theory, dofs=dofs)
    bar.update()
    loads = None
    if waves:
        loads = strip_excitation(
            x, sol, waves.omega, waves.direction, forward_speed=u, rho=rho, g=g, dofs=dofs,
            encounter_omega=waves.encounter,
        )  # fmt: skip
        bar.update()
    qs = None
    if interaction == "quasi-steady":
        qs = quasi_steady(hull, forward_speed=u, steady_theory=steady_theory, rho=rho, g=g, n_panels=n_panels)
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
    return _with_march_and_interaction(
        ds, march, qs, hull, dofs, rad.x if keep_sections else None, interaction
    )


def _with_march_and_interaction(ds, march, qs, hull, dofs, section_x, interaction):
    """The 2.5D theory's Froude-number attributes and the interaction's variables."""
    if qs is not None:
        extra, stations = dataset_variables(qs, hull, dofs, section_x=section_x)
        ds = ds.assign_coords(station=stations).assign(extra)
        ds = ds.assign_attrs(interaction="quasi-steady", interaction_steady_theory=qs.steady_theory)
    elif interaction == "march":
        extra, stations = waterline_variables(hull)
        ds = ds.assign_coords(station=stations).assign(extra)
        ds = ds.assign_attrs(interaction="march", interaction_steady_theory="linear")
    if march is None:
        return ds
    return ds.assign_attrs(
        froude_number=march.froude_number,
        froude_number_valid=int(march.froude_valid),
        froude_number_min=FN_MIN,
        froude_number_source="Faltinsen & Zhao (1991) §3: agreement with Michell's integral "
        "at Fn > ca. 0.5, large disagreement below (transverse waves neglected)",
    )


def _section_omega(radiation_omega, waves) -> np.ndarray | None:
    """The distinct |ω| > 0 the 2D sections are solved at: the strip radiation's
    (``radiation_omega``) and every |ω_e| of the excitation (None when neither needs them)."""
    need = list(radiation_omega) + ([np.abs(waves.encounter).ravel()] if waves else [])
    if not need:
        return None
    need = np.unique(np.abs(np.concatenate(need)))
    return need[need > 1e-6]


def _section_solutions(wet, need, *, rho, g, n_panels):
    """The 2D solutions at the frequencies ``need`` (:func:`_section_omega`), or None when
    nothing needs them (2.5D radiation without excitation)."""
    if need is None:
        return None
    contours = [(s.y, s.z - s.waterline_z) for s in wet.sections]
    return section_solutions(contours, need, rho=rho, g=g, n_panels=n_panels, max_direct=_MAX_DIRECT)


def _check_section_grid(hull, need, *, u, g, n_panels) -> None:
    """Estimate the 2D section problems' size before any is allocated and refuse too large ones.

    The section solver puts max(2, n_panels // 2, ⌈K b⌉) panels on each half-lid, K = ω_max²/g
    at the highest frequency and b the largest waterline half-breadth, so that the lid resolves
    the shortest wave: the panels M = n_panels + lid grow with ω_max², and at forward speed
    ω_max = ω + ω² U/g (head seas) grows with U.
    """
    if need is None or need.size == 0:
        return
    wet = hull.calm
    b = max(s.half_breadth for s in wet.sections)
    kb = float(need.max()) ** 2 / g * b
    lid = max(2, n_panels // 2, math.ceil(kb))
    m, ns, nw = n_panels + lid, len(wet.sections), min(need.size, _MAX_DIRECT)
    per_omega = ns * m * m
    block = min(nw, max(1, _BLOCK_ENTRIES // per_omega)) * per_omega
    est_bytes, entries = _BYTES_PER_ENTRY * block, nw * per_omega
    if est_bytes <= MAX_SECTION_BYTES and entries <= MAX_SECTION_ENTRIES:
        return
    fn = froude_number(u, hull.length, g=g)
    raise InputError(
        f"the 2D section problems would need about {est_bytes / 2**30:.3g} GiB at once and "
        f"{entries:.3g} matrix entries ({ns} stations x {m}² panels: {n_panels} on the body and {lid} "
        f"on the lid for K b = {kb:.4g} at the highest |omega_e| = {float(need.max()):.4g} rad/s, x {nw} "
        f"frequencies); the limits are {MAX_SECTION_BYTES / 2**30:g} GiB and {MAX_SECTION_ENTRIES:.3g} "
        f"entries. The encounter frequency grows with the speed (omega_e = omega + omega² U/g in head "
        f"seas): lower forward_speed (U = {u:.4g} m/s is Fn = {fn:.3g} on this {hull.length:.3g} m hull), "
        "the highest wave or radiation frequency, or the number of stations."
    )


def _excitation(waves, loads) -> ExcitationArrays | None:
    if loads is None:
        return None
    return ExcitationArrays(
        wave_omega=waves.omega,
        wave_direction=waves.direction,
        froude_krylov_force=loads[0],
        diffraction_force=loads[1],
    )


def _check_inputs(hull, theory, forward_speed, dofs, omega):
    if not isinstance(hull, Hull):
        raise InputError(
            f"hull must be a seakeep.hydro.Hull; got {type(hull).__name__}: build one with "
            "Hull.from_file(path), Hull.default() or Hull.wigley(...)."
        )
    check_option("theory", theory, THEORIES)
    u = float(forward_speed)
    if not (math.isfinite(u) and u >= 0):
        raise InputError(f"forward_speed must be a finite speed >= 0 m/s; got {forward_speed!r}.")
    dofs = tuple(dofs)
    for d in dofs:
        check_option("dofs entry", d, DOFS)
    return u, dofs, frequencies("omega", omega)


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
    w0 = frequencies("wave_omega", wave_omega)
    beta = headings(wave_direction)
    return _Waves(omega=w0, direction=beta, encounter=encounter_frequency(w0[:, None], u, beta[None, :], g=g))


@dataclass(frozen=True)
class _March:
    """The 2.5D radiation of :func:`solve`: coefficients in the strip theories' layout, the τ mask,
    the Froude number and whether it is in the theory's range."""

    strip: StripResult
    valid: np.ndarray
    froude_number: float
    froude_valid: bool


def _march(hull, w, u, *, rho, g, dofs, n_panels, interaction=None) -> _March:
    valid = validity(w, u, g)
    fn, fn_ok = froude_validity(hull, u, g)
    kw = dict(
        forward_speed=u,
        rho=rho,
        g=g,
        settings=MarchSettings(n_body=n_panels),
        symmetric=any(d in dofs for d in ("Heave", "Pitch")),
        antisymmetric=any(d in dofs for d in ("Sway", "Roll", "Yaw")),
    )
    if interaction == "march":
        rc = interaction_coefficients(march_interaction(hull, w, **kw), dofs=dofs)
    else:
        rc = radiation_coefficients(march_radiation(hull, w, **kw), dofs=dofs)
    rad = StripResult(
        omega=w,
        x=rc.x,
        added_mass=rc.added_mass,
        damping=rc.radiation_damping,
        section_added_mass=rc.section_added_mass,
        section_damping=rc.section_radiation_damping,
    )
    return _March(strip=rad, valid=valid, froude_number=fn, froude_valid=fn_ok)
