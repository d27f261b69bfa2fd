"""The vessel the simulator integrates: mass, restoring, radiation model, excitation, actuators.

:meth:`VesselModel.build` runs the hydrodynamics (:func:`seakeep.hydro.solve`) and the radiation
fit (:func:`seakeep.retardation.fit_radiation`) and caches both on disk under a hash of every
input (:mod:`seakeep.sim.hydrocache`), so that the second build of the same vessel is a file
read. Where the radiation theory
has no excitation of its own (the 2.5D theories) the excitation is STF's of the same hull,
speed and headings — ``sources`` records which theory gave which part.
:meth:`VesselModel.from_hydro` takes a hydro dataset made elsewhere (Capytaine's, another code's)
and fits it the same way (:mod:`seakeep.sim.fromhydro`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from seakeep import lazy
from seakeep.conventions import dof_indices
from seakeep.errors import InputError, check_option
from seakeep.hydro import Hull, MassProperties
from seakeep.retardation import DEFAULT_TOL, RadiationModel, fit_radiation
from seakeep.sim import response
from seakeep.sim.appendages import closed_loop, motion_terms, wave_terms
from seakeep.sim.autopilot import Autopilot
from seakeep.sim.cummins import continuous_system
from seakeep.sim.excitation import excitation_at
from seakeep.sim.fromhydro import fit_sources, hydro_for_vessel, vessel_matrices, warn_unstable
from seakeep.sim.hydrocache import FIT_MAX_ORDER, FrequencyGrid, cache_dir, hydro_and_fit

xr = lazy.module("xarray")

__all__ = ["VesselModel", "cache_dir"]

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
        (n, n) restoring: hydrostatic plus the mass's gravity terms (and the quasi-steady
        interaction's ΔC when built with ``interaction="quasi-steady"``).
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
    autopilot: Autopilot | None = None

    @classmethod
    def build(
        cls,
        hull: Hull,
        *,
        mass: MassProperties,
        forward_speed: float,
        theory: str = "2.5d-linear",
        interaction: str | None = None,
        steady_theory: str = "linear",
        dofs=("Heave", "Pitch"),
        headings=(math.pi,),
        omega=None,
        wave_omega=None,
        actuators=(),
        roll_damping: float = 0.0,
        course_keeping: float | None = None,
        autopilot=None,
        rho: float = 1025.0,
        g: float = 9.81,
        fit_tol: float = DEFAULT_TOL,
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
        interaction, steady_theory
            None, or "quasi-steady" with the 2.5D theory: the steady force's change with heave and
            pitch, of the "linear" or "nonlinear" steady flow, joins the restoring
            (:func:`seakeep.hydro.solve`'s ``interaction`` and ``steady_theory``).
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
        autopilot
            An :class:`~seakeep.sim.autopilot.Autopilot` for the rudder, or "auto": Fossen's PID
            designed on this vessel's own linear model (:func:`seakeep.sim.response.
            default_autopilot`); None (default): none. With it the rudder is steered by it in
            every run, and the stability check and the RAOs include its loop.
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
            hull,
            mass,
            u,
            theory,
            dofs,
            grid,
            rho=rho,
            g=g,
            fit_tol=fit_tol,
            cache=cache,
            progress=progress,
            interaction=interaction,
            steady_theory=steady_theory,
        )
        return cls._assembled(
            ds,
            mass,
            model,
            dofs=dofs,
            sources=fit_sources(theory, model, course_keeping),
            actuators=actuators,
            roll_damping=roll_damping,
            course_keeping=course_keeping,
            autopilot=autopilot,
            length=float(hull.length),
            hull=hull,
            build_args={
                "kind": "build",
                "hull": hull.name,
                "forward_speed": u,
                "theory": theory,
                "interaction": interaction,
                "steady_theory": steady_theory,
                "dofs": list(dofs),
                "headings": [float(b) for b in grid.headings],
                "roll_damping": float(roll_damping),
                "course_keeping": course_keeping,
                "fit_tol": fit_tol,
            },
        )

    @classmethod
    def from_hydro(
        cls,
        ds: xr.Dataset,
        mass_properties: MassProperties,
        *,
        forward_speed: float | None = None,
        dofs=None,
        hydrostatic_stiffness=None,
        length: float | None = None,
        actuators=(),
        roll_damping: float = 0.0,
        course_keeping: float | None = None,
        autopilot=None,
        fit_tol: float = DEFAULT_TOL,
    ) -> "VesselModel":
        """The vessel of a hydro dataset made elsewhere — Capytaine's
        (:func:`seakeep.hydro.from_capytaine`), another code's (:func:`seakeep.hydro.hydro_dataset`),
        a file (:func:`seakeep.hydro.load`): its radiation fitted as :meth:`build` fits it, its
        restoring and excitation taken as they are.

        Parameters
        ----------
        ds
            The hydro dataset: radiation, ``excitation_force`` and ``hydrostatic_stiffness``.
        mass_properties
            :class:`~seakeep.hydro.MassProperties` (mass, centre of gravity, radii or inertia).
        forward_speed
            U [m/s]: the dataset's (default); another value is refused.
        dofs
            The DOFs to simulate (default: all of the dataset's).
        hydrostatic_stiffness
            (n, n) buoyancy restoring on ``dofs`` [N/m, N, N m/rad], without the mass's gravity
            terms, replacing the dataset's (for data without it).
        length
            Hull length [m] (default none: give ``points=`` to :func:`~seakeep.sim.simulate`).
        actuators, roll_damping, course_keeping, autopilot, fit_tol
            As :meth:`build`.

        Raises
        ------
        InputError
            What the dataset lacks for a simulation, named, with how to supply it
            (:func:`seakeep.sim.fromhydro.hydro_for_vessel`).
        """
        ds, dofs, u = hydro_for_vessel(
            ds,
            mass_properties,
            dofs=dofs,
            forward_speed=forward_speed,
            hydrostatic_stiffness=hydrostatic_stiffness,
        )
        model = fit_radiation(ds, tol=fit_tol, max_order=FIT_MAX_ORDER)
        theory = str(ds.attrs.get("theory", "user"))
        args = {"kind": "from_hydro", "theory": theory, "forward_speed": u, "dofs": list(dofs)}
        return cls._assembled(
            ds,
            mass_properties,
            model,
            dofs=dofs,
            sources=fit_sources(theory, model, course_keeping, excitation=theory),
            actuators=actuators,
            roll_damping=roll_damping,
            course_keeping=course_keeping,
            autopilot=autopilot,
            length=math.nan if length is None else float(length),
            build_args=args | {"roll_damping": float(roll_damping), "course_keeping": course_keeping},
        )

    @classmethod
    def _assembled(
        cls, ds, mass, model, *, dofs, sources, course_keeping, autopilot, build_args, **kw
    ) -> "VesselModel":
        """The vessel of a hydro dataset and its fit (and autopilot); warns when its Cummins
        system grows."""
        g = float(ds["g"].values)
        mm, c, cdamp = vessel_matrices(ds, mass, model, dofs, g=g, course_keeping=course_keeping)
        u = float(ds["forward_speed"].values)
        vessel = cls(
            dofs=dofs,
            forward_speed=u,
            mass_matrix=mm,
            stiffness=c,
            radiation=model,
            hydro=ds,
            mass_properties=mass,
            sources=sources,
            course_damping=cdamp,
            build_args=build_args,
            **(kw | {"actuators": tuple(kw["actuators"]), "roll_damping": float(kw["roll_damping"])}),
        )
        if isinstance(autopilot, str):
            check_option("autopilot", autopilot, ("auto",))
            autopilot = response.default_autopilot(vessel)
        if autopilot is not None:
            vessel = replace(vessel, autopilot=autopilot)
            sources["autopilot"] = (
                f"PID heading autopilot on {autopilot.rudder!r}: K_p {autopilot.kp:.3g}, K_i "
                f"{autopilot.ki:.3g} 1/s, K_d {autopilot.kd:.3g} s"
            )
        growth = vessel.max_growth_rate()
        sources["max_growth_rate"] = growth
        if growth > 0:
            warn_unstable(growth, theory=sources["radiation"], u=u, model=model, dofs=dofs, stacklevel=5)
        return vessel

    def max_growth_rate(self) -> float:
        """Largest real part [1/s] of the eigenvalues of the continuous Cummins system (with the
        memory, the appendages and, when the vessel has one, the autopilot's loop): < 0 for a
        vessel whose free motions decay. A position no force depends on (a steered craft's
        sway) drifts neutrally and is left out."""
        a, b = continuous_system(self)
        if self.autopilot is not None:
            a = closed_loop(self, a, b)
        # a position nothing depends on (sway: no force changes with a sideways offset) is a
        # neutral drift, eigenvalue 0 exactly; left out, so that rounding cannot make it "grow"
        keep = np.flatnonzero(np.any(a != 0.0, axis=0))
        return float(np.linalg.eigvals(a[np.ix_(keep, keep)]).real.max())

    def restoring(self) -> np.ndarray:
        """The restoring (n, n): ``stiffness`` and the fixed appendages' (a foil's lift of the
        vessel's attitude, :func:`seakeep.sim.appendages.motion_terms`)."""
        return self.stiffness + motion_terms(self)[1]

    # -- frequency domain, the same model ---------------------------------------------------
    def damping_matrix_extra(self) -> np.ndarray:
        """The viscous roll damping, the course keeping's damping and the fixed appendages'
        (a foil's lift of the vessel's velocities), (n, n)."""
        b = motion_terms(self)[0]
        if self.course_damping is not None:
            b = b + np.asarray(self.course_damping, float)
        if self.roll_damping and "Roll" in self.dofs:
            i = self.dofs.index("Roll")
            b[i, i] = self.roll_damping
        return b

    def excitation(self, omega, direction) -> np.ndarray:
        """X(ω, β) (N, n) per unit wave amplitude, interpolated linearly (real and imaginary
        parts) in ω and β from the hydro dataset, plus the appendages' (the orbital velocity at
        each foil, :func:`seakeep.sim.appendages.wave_terms`); e^{+iω_e t}, phase at the origin
        (:func:`seakeep.sim.excitation.excitation_at`)."""
        hull = excitation_at(self.hydro, omega, direction)
        if not any(hasattr(a, "wave_force") for a in self.actuators):
            return hull
        return hull + wave_terms(self, np.asarray(omega, float).ravel(), np.asarray(direction, float).ravel())

    def rao(self, wave_omega, wave_direction) -> xr.DataArray:
        """The frequency-domain RAO of this model (its fitted A(ω), B(ω), C∞, appendages and
        autopilot, and the same excitation): (wave_omega, wave_direction, dof), complex,
        e^{+iω_e t} (:func:`seakeep.sim.response.rao`)."""
        return response.rao(self, wave_omega, wave_direction)

    def impedance(self, omega_e: float) -> np.ndarray:
        """−ω_e² (M + A(ω_e)) + iω_e B(ω_e) + C of the fitted model at a signed ω_e [rad/s], with
        the appendages' terms and the autopilot's loop (:func:`seakeep.sim.response.impedance`)."""
        return response.impedance(self, omega_e)
