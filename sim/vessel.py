"""The vessel the simulator integrates: mass, restoring, radiation model, excitation, actuators.

:meth:`VesselModel.build` runs the hydrodynamics (:func:`seakeep.hydro.solve`) and the radiation
fit (:func:`seakeep.retardation.fit_radiation`) and caches both on disk under a hash of every
input (:mod:`seakeep.sim.hydrocache`), so that the second build of the same vessel is a file
read. Where the radiation theory
has no excitation of its own (the 2.5D theories) the excitation is STF's of the same hull,
speed and headings — ``sources`` records which theory gave which part.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from seakeep import lazy
from seakeep.conventions import dof_indices, encounter_frequency
from seakeep.errors import InputError, SeakeepWarning, check_option
from seakeep.hydro import Hull, MassProperties, default_mass_properties
from seakeep.retardation import RadiationModel
from seakeep.sim.actuators import default_trim_tabs
from seakeep.sim.cummins import continuous_system
from seakeep.sim.hydrocache import FrequencyGrid, cache_dir, hydro_and_fit

xr = lazy.module("xarray")
interpolate = lazy.module("scipy.interpolate")

__all__ = ["VesselModel", "default_vessel", "cache_dir"]

THEORIES = ("2.5d-linear", "stf", "strip")


@dataclass(frozen=True)
class VesselModel:
    """Everything :func:`seakeep.sim.simulate` needs, for the DOFs ``dofs`` (vessel frame, SI).

    Attributes
    ----------
    dofs
        DOF names simulated, e.g. ("Heave", "Pitch").
    forward_speed
        U [m/s].
    mass_matrix
        (n, n) rigid-body mass about the origin [kg, kg m, kg m²].
    stiffness
        (n, n) restoring: hydrostatic plus the mass's gravity terms.
    radiation
        :class:`~seakeep.retardation.RadiationModel`: A∞, B∞, C∞ and the memory block.
    hydro
        The hydro dataset (radiation and excitation ``excitation_force`` on
        (wave_omega, wave_direction, influenced_dof)).
    mass_properties
        :class:`~seakeep.hydro.MassProperties`.
    actuators
        Tuple of actuators (:mod:`seakeep.sim.actuators`).
    roll_damping
        Extra linear viscous roll damping [N m s/rad] (0 unless given).
    course_damping
        (n, n) damping of the course keeping (zero unless ``course_keeping`` was given; its
        stiffness is in ``stiffness``).
    sources
        Which theory gave the radiation and which the excitation.
    length, hull
        Hull length [m] and the :class:`~seakeep.hydro.Hull` (for the logs' 3D mesh).
    build_args
        How the vessel was built (JSON-ready), written into run logs so a replay can rebuild it.
    """

    dofs: tuple
    forward_speed: float
    mass_matrix: np.ndarray
    stiffness: np.ndarray
    radiation: RadiationModel
    hydro: xr.Dataset = field(repr=False)
    mass_properties: MassProperties = field(repr=False)
    actuators: tuple = ()
    roll_damping: float = 0.0
    sources: dict = field(default_factory=dict)
    course_damping: np.ndarray | None = None
    length: float = math.nan
    hull: Hull | None = field(default=None, repr=False)
    build_args: dict = field(default_factory=dict, repr=False)

    @classmethod
    def build(
        cls,
        hull: Hull,
        *,
        mass: MassProperties,
        forward_speed: float,
        theory: str = "2.5d-linear",
        dofs=("Heave", "Pitch"),
        headings=(math.pi,),
        omega=None,
        wave_omega=None,
        actuators=(),
        roll_damping: float = 0.0,
        course_keeping: float | None = None,
        rho: float = 1025.0,
        g: float = 9.81,
        fit_tol: float = 0.9999,
        cache: bool = True,
        progress: bool = False,
    ) -> "VesselModel":
        """Solve the hydrodynamics, fit the radiation model and assemble the vessel.

        Parameters
        ----------
        hull, mass
            The hull and its mass properties.
        forward_speed
            U [m/s] > 0 (the 2.5D theory needs speed).
        theory
            Radiation theory: "2.5d-linear" (default), "stf" or "strip"; the excitation is STF's.
            The 2.5D and ordinary strip data are fitted at speed (:func:`fit_radiation`); STF is
            built from its zero-speed kernels and exact speed operators
            (:func:`~seakeep.retardation.strip_speed_model`) — a fit of STF's own coefficients
            at speed is unstable in the time domain.
        dofs
            DOFs to simulate: heave and pitch (head seas) by default, or all five.
        headings
            Wave directions β [rad] of the excitation (π head seas); a sea's directions must lie
            on this grid (or between its points).
        omega, wave_omega
            Radiation (encounter) and excitation (wave) frequencies [rad/s]; defaults: waves
            ω√(L/g) = 0.4 … 3.8, encounter 0.3 … the highest encounter frequency of those waves
            (at Fn 0.57 that keeps the strip sections within K b ≤ 16, where the 2D solver is
            verified).
        fit_tol
            R² the radiation fit must reach (default 0.9999: with 0.999 the default vessel's
            STF RAOs were up to 4 % off the raw data's near the peak, with 0.9999 1.7 %).
        actuators
            Actuators (e.g. :class:`seakeep.sim.actuators.TrimTabs`).
        roll_damping
            Linear viscous roll damping [N m s/rad] added to B∞ in roll.
        course_keeping
            Period T_c [s] of a linear course keeping in sway and yaw — springs
            (M + A∞)_kk (2π/T_c)² and dampers at 0.7 of critical, like the soft springs or the
            autopilot time-domain seakeeping codes add: a hull alone has no sway or yaw restoring
            and is directionally unstable at speed. None (default): none, and a warning if the
            lateral system is unstable.
        cache
            Read and write the build cache (:func:`cache_dir`).
        """
        check_option("theory", theory, THEORIES)
        u = float(forward_speed)
        if not (math.isfinite(u) and u > 0):
            raise InputError(f"forward_speed must be > 0 m/s; got {forward_speed!r}.")
        dofs = tuple(str(d) for d in dofs)
        dof_indices(dofs)
        grid = FrequencyGrid.of(hull, u, omega=omega, wave_omega=wave_omega, headings=headings, g=g)
        ds, model = hydro_and_fit(
            hull, mass, u, theory, dofs, grid, rho=rho, g=g, fit_tol=fit_tol, cache=cache, progress=progress
        )
        mm, c, cdamp = _matrices(ds, mass, model, dofs, g=g, course_keeping=course_keeping)
        sources = _sources(theory, model, course_keeping)
        vessel = cls(
            dofs=dofs,
            forward_speed=u,
            mass_matrix=mm,
            stiffness=c,
            radiation=model,
            hydro=ds,
            mass_properties=mass,
            actuators=tuple(actuators),
            roll_damping=float(roll_damping),
            sources=sources,
            length=float(hull.length),
            course_damping=cdamp,
            hull=hull,
            build_args={
                "kind": "build",
                "hull": hull.name,
                "forward_speed": u,
                "theory": theory,
                "dofs": list(dofs),
                "headings": [float(b) for b in grid.headings],
                "roll_damping": float(roll_damping),
                "course_keeping": course_keeping,
                "fit_tol": fit_tol,
            },
        )
        growth = vessel.max_growth_rate()
        sources["max_growth_rate"] = growth
        if growth > 0:
            _warn_unstable(growth, theory=theory, u=u, model=model, dofs=dofs)
        return vessel

    def max_growth_rate(self) -> float:
        """Largest real part [1/s] of the eigenvalues of the continuous Cummins system (with the
        memory): < 0 for a vessel whose free motions decay."""
        a, _ = continuous_system(self)
        return float(np.linalg.eigvals(a).real.max())

    # -- frequency domain, the same model ---------------------------------------------------
    def damping_matrix_extra(self) -> np.ndarray:
        """The viscous roll damping and the course keeping's damping, (n, n)."""
        b = (
            np.zeros((len(self.dofs),) * 2)
            if self.course_damping is None
            else np.array(self.course_damping, float)
        )
        if self.roll_damping and "Roll" in self.dofs:
            i = self.dofs.index("Roll")
            b[i, i] = self.roll_damping
        return b

    def excitation(self, omega, direction) -> np.ndarray:
        """X(ω, β) (N, n) per unit wave amplitude, interpolated linearly (real and imaginary
        parts) in ω and β from the hydro dataset; e^{+iω_e t}, phase at the origin."""
        x = self.hydro["excitation_force"]
        wq = np.asarray(omega, float).reshape(-1)
        bq = np.broadcast_to(np.asarray(direction, float), wq.shape)
        ww = x["wave_omega"].values
        bb = x["wave_direction"].values
        if wq.min() < ww[0] * (1 - 1e-9) or wq.max() > ww[-1] * (1 + 1e-9):
            raise InputError(
                f"wave frequencies {wq.min():.4g}-{wq.max():.4g} rad/s outside the excitation data "
                f"{ww[0]:.4g}-{ww[-1]:.4g} rad/s; build the vessel with a wider wave_omega."
            )
        vals = x.values  # (Ω, D, n)
        if bb.size == 1:
            if not np.allclose(np.angle(np.exp(1j * (bq - bb[0]))), 0.0, atol=1e-9):
                raise InputError(
                    f"the excitation is known at β = {bb[0]:.4g} rad only; got directions "
                    f"{np.unique(bq)}; build the vessel with headings that cover them."
                )
            per = vals[:, 0, :]
            return np.stack(
                [
                    np.interp(wq, ww, per[:, k].real) + 1j * np.interp(wq, ww, per[:, k].imag)
                    for k in range(per.shape[1])
                ],
                axis=1,
            )
        # directions onto the grid's turn [bb0, bb0 + 2π); periodic when the grid closes the circle
        bq = bb[0] + np.mod(bq - bb[0], 2 * math.pi)
        closes = bb[-1] - bb[0] >= 2 * math.pi - 1e-9
        if closes:
            bq = np.where(bq > bb[-1], bq - 2 * math.pi, bq)
        elif bq.max() > bb[-1] + 1e-9:
            raise InputError(
                f"wave directions up to {math.degrees(float(bq.max())):.4g} deg (taken onto "
                f"[{math.degrees(bb[0]):.4g}, {math.degrees(bb[0]) + 360:.4g}) deg) lie outside the "
                f"excitation headings {np.round(np.degrees(bb), 4).tolist()} deg; build the vessel with "
                "headings that cover the sea's spread."
            )
        bq = np.clip(bq, bb[0], bb[-1])
        out = np.zeros((wq.size, vals.shape[2]), complex)
        for k in range(vals.shape[2]):
            for part, f in ((1.0, np.real), (1j, np.imag)):
                itp = interpolate.RegularGridInterpolator((ww, bb), f(vals[:, :, k]), bounds_error=True)
                out[:, k] += part * itp(np.stack([wq, bq], axis=1))
        return out

    def rao(self, wave_omega, wave_direction) -> xr.DataArray:
        """The frequency-domain RAO of this model (its fitted A(ω), B(ω), C∞ and the same
        excitation): (wave_omega, wave_direction, dof), complex, e^{+iω_e t}."""
        w = np.atleast_1d(np.asarray(wave_omega, float))
        b = np.atleast_1d(np.asarray(wave_direction, float))
        g = float(self.hydro["g"])
        out = np.zeros((w.size, b.size, len(self.dofs)), complex)
        we_all = np.zeros((w.size, b.size))
        for j, bj in enumerate(b):
            we = np.asarray(encounter_frequency(w, self.forward_speed, bj, g=g), float)
            we_all[:, j] = we
            x = self.excitation(w, np.full(w.size, bj))
            for i, wi in enumerate(we):
                out[i, j] = np.linalg.solve(self.impedance(wi), x[i])
        return xr.DataArray(
            out,
            dims=("wave_omega", "wave_direction", "dof"),
            coords={
                "wave_omega": w,
                "wave_direction": b,
                "dof": list(self.dofs),
                "encounter_omega": (("wave_omega", "wave_direction"), we_all),
            },
            name="rao",
        )

    def impedance(self, omega_e: float) -> np.ndarray:
        """−ω_e² (M + A(ω_e)) + iω_e B(ω_e) + C of the fitted model at a signed ω_e [rad/s]
        (A, B even in ω_e: negative frequencies give the conjugate system)."""
        we = float(omega_e)
        r = self.radiation
        if we == 0.0:  # the static limit: the speed's stiffness C∞ stays (A's −C∞/ω² times −ω²)
            return self.stiffness + r.stiffness_inf
        a, b = r.frequency_response(np.array([abs(we)]))
        return (
            -(we**2) * (self.mass_matrix + a[0])
            + 1j * we * (b[0] + self.damping_matrix_extra())
            + self.stiffness
        )


def _matrices(ds, mass, model, dofs, *, g, course_keeping) -> tuple:
    """(mass (n, n), restoring (n, n), course-keeping damping (n, n)) of the simulated DOFs."""
    idx = list(dof_indices(dofs))
    mm = mass.mass_matrix[np.ix_(idx, idx)]
    c = ds["hydrostatic_stiffness"].values.copy()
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


def _sources(theory, model, course_keeping) -> dict:
    """Which theory gave which part, and the fit's size and quality."""
    r2 = min(np.nanmin(np.diag(model.report.r2_added_mass)), np.nanmin(np.diag(model.report.r2_damping)))
    sources = {
        "radiation": theory,
        "excitation": "stf",
        "fit": f"{model.report.n_poles} poles, R² diagonal >= {r2:.4f}",
    }
    if course_keeping is not None:
        sources["course_keeping"] = (
            f"sway and yaw springs and dampers, period {float(course_keeping):g} s, 0.7 critical"
        )
    return sources


def _warn_unstable(growth, *, theory, u, model, dofs) -> None:
    cause = (
        "with sway and yaw and nothing to keep the course (no rudder or autopilot in the model), a "
        "directionally unstable hull drifts off — add course keeping, or simulate heave and pitch"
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
        stacklevel=4,
    )


#: Full-scale factor of the built-in vessel: the seed's 2 m model × 20 → a 40 m craft.
DEFAULT_SCALE = 20.0


def default_vessel(
    *,
    forward_speed: float,
    theory: str = "2.5d-linear",
    dofs=("Heave", "Pitch"),
    headings=(math.pi,),
    tabs: bool = True,
    course_keeping: float | None = None,
    cache: bool = True,
    progress: bool = False,
) -> VesselModel:
    """The built-in fast vessel at full scale: the seed's model (Table 1) Froude-scaled by 20 to a
    40 m craft (:func:`seakeep.hydro.Hull.default`), its documented mass properties
    (:func:`seakeep.hydro.default_mass_properties`) and a pair of transom trim tabs
    (:func:`seakeep.sim.actuators.default_trim_tabs`)."""
    hull = Hull.default(scale=DEFAULT_SCALE)
    mass = default_mass_properties(scale=DEFAULT_SCALE)
    acts = (default_trim_tabs(hull),) if tabs else ()
    v = VesselModel.build(
        hull,
        mass=mass,
        forward_speed=forward_speed,
        theory=theory,
        dofs=dofs,
        headings=headings,
        actuators=acts,
        course_keeping=course_keeping,
        cache=cache,
        progress=progress,
    )
    return replace(
        v,
        build_args={
            "kind": "default_vessel",
            "forward_speed": float(forward_speed),
            "theory": theory,
            "dofs": list(dofs),
            "headings": [float(b) for b in headings],
            "tabs": bool(tabs),
            "course_keeping": course_keeping,
        },
    )
