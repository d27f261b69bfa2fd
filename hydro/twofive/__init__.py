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
steady
    The steady flow: wave resistance, wave profile, vertical force, the energy balance.
"""

from seakeep.hydro.twofive.grid import MarchSettings
from seakeep.hydro.twofive.radiation import (
    RadiationCoefficients,
    RadiationMarch,
    march_radiation,
    radiation_coefficients,
)
from seakeep.hydro.twofive.steady import SteadyFlow, solve_steady
from seakeep.hydro.twofive.validity import FN_MIN, TAU_MIN, froude_validity

__all__ = [
    "FN_MIN",
    "TAU_MIN",
    "MarchSettings",
    "RadiationMarch",
    "RadiationCoefficients",
    "SteadyFlow",
    "froude_validity",
    "march_radiation",
    "radiation_coefficients",
    "solve_steady",
]
