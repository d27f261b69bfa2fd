"""seakeep.hydro.twofive — the 2.5D (2D+t) high-speed theory of Faltinsen & Zhao (1991).

Modules, each building only on those above it:

cross
    The cross-plane boundary-value solver (Rankine panels on the body and the free surface) and
    the double-layer sections of a thin plate.
moving_body
    ∂φ/∂t on a moving, deforming section: the steady pressure's boundary-value problem.
interaction
    The steady–unsteady interaction terms (control surface, particular solutions).
validity
    Where the theory applies: τ > 1/4, Fn ≥ 0.5.
grid
    Settings, the hull and free-surface grids, the Störmer–Verlet integrator.
thin
    The radiation march of a zero-thickness hull with its trailing vortex sheet.
radiation
    The linear radiation march and its added mass and damping.
steady_flow
    :class:`SteadyFlow`, the steady flow's data object (forces, wave profile, energy balance,
    the pressure along each marched contour), shared by the steady theories.
spray
    The section contour and the free surface next to it in the nonlinear water entry: the jet
    cut, the spray root.
entry_pressure
    The hull pressure of the nonlinear water entry from the body potential's time history.
entry
    The nonlinear water entry of a moving, deforming section (one cross-plane of the nonlinear
    steady flow).
nonlinear
    The nonlinear steady flow: the hull's cross-planes as nonlinear water entries.
steady
    The linear steady flow: wave resistance, wave profile, vertical force, the energy balance.
equilibrium
    The dynamic sinkage and trim: weight against buoyancy and the steady force and moment.
quasi_steady
    The quasi-steady interaction: the steady force's change with heave and pitch beyond the
    radiation theory's own ω → 0 stiffness; the waterline's fluid angle per station.
interaction_terms, interaction_march
    The interaction march with the free surface as control surface (ψ = Φ − Φ_p in the whole
    fluid), the linear steady flow marched alongside; not in ``solve`` yet.
forced
    Forced heave and pitch of the hull in the nonlinear march: an independent reference.
"""

from seakeep.hydro.twofive.equilibrium import SteadyEquilibrium, steady_equilibrium
from seakeep.hydro.twofive.grid import MarchSettings
from seakeep.hydro.twofive.radiation import (
    RadiationCoefficients,
    RadiationMarch,
    march_radiation,
    radiation_coefficients,
)
from seakeep.hydro.twofive.steady import solve_steady
from seakeep.hydro.twofive.steady_flow import SteadyFlow
from seakeep.hydro.twofive.validity import FN_MIN, TAU_MIN, froude_validity

__all__ = [
    "FN_MIN",
    "TAU_MIN",
    "MarchSettings",
    "RadiationMarch",
    "RadiationCoefficients",
    "SteadyEquilibrium",
    "SteadyFlow",
    "froude_validity",
    "march_radiation",
    "radiation_coefficients",
    "solve_steady",
    "steady_equilibrium",
]
