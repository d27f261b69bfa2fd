"""Ride-control actuators: transom trim tabs (Savitsky & Brown 1976).

An actuator has a state (its deflections), advanced once per step from a command by
:meth:`advance` (first-order servo lag, rate limit, deflection limits), and gives a generalised
force on the simulated DOFs by :meth:`force`. The integrator knows nothing else of it, so a
T-foil or an interceptor is another class with the same three methods.

Trim tabs: the lift of a transom flap of chord c, span b_f on a hull of beam B, deflected δ
(degrees, trailing edge down), is (Savitsky & Brown 1976, Marine Technology 13(4), eq. for the
flap lift)

    ΔL = 0.046 (c/B) σ δ (ρ/2) U² B²,      σ = b_f / B,

acting 0.6 B + c(1 − σ) forward of the flap's trailing edge. Here each tab is its own flap
with σ = its span over the transom beam, and the lift is positive upwards: tabs down lift the
stern — heave up, pitch bow down (positive in the vessel frame), and a port tab down rolls the
vessel to starboard (positive roll).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.errors import InputError

__all__ = ["TrimTabs", "default_trim_tabs"]

#: Savitsky & Brown (1976): ΔC_L per (c/B) σ δ[deg].
SAVITSKY_BROWN_FLAP = 0.046


@dataclass(frozen=True)
class TrimTabs:
    """A port and a starboard transom trim tab.

    Attributes
    ----------
    beam
        B [m], the hull's beam the formula is scaled on (the transom beam).
    chord, span
        Chord c and span b_f of each tab [m].
    x_transom
        x of the transom (the tabs' hinge line) [m], vessel frame (negative: aft of G).
    y
        Lateral positions (port, starboard) of the tabs' centres [m] (port > 0).
    max_deflection
        Deflection limit [rad] (0 … max; tabs only go down).
    rate_limit
        Largest deflection rate [rad/s].
    time_constant
        First-order servo lag [s].
    """

    beam: float
    chord: float
    span: float
    x_transom: float
    y: tuple
    max_deflection: float
    rate_limit: float
    time_constant: float

    n_inputs = 2
    names = ("tab_port", "tab_starboard")

    def __post_init__(self):
        for k in ("beam", "chord", "span", "max_deflection", "rate_limit", "time_constant"):
            v = getattr(self, k)
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"TrimTabs.{k} must be > 0; got {v!r}.")
        if 2 * self.span > self.beam * (1 + 1e-9):
            raise InputError(f"two tabs of span {self.span} m do not fit a transom of beam {self.beam} m.")

    def initial_state(self) -> np.ndarray:
        return np.zeros(2)

    def advance(self, state, command, dt: float) -> np.ndarray:
        """Deflections after one step toward ``command`` [rad] (None: hold the last command…
        i.e. keep the present deflections): servo lag exp(−dt/τ), rate and deflection limits.
        ``state`` (2,) or a batch (..., 2), ``command`` broadcast to it."""
        s = np.asarray(state, float)
        if command is None:
            return s.copy()
        top, most = self.max_deflection, self.rate_limit * dt
        cmd = np.minimum(np.maximum(np.asarray(command, float), 0.0), top)
        step = np.minimum(np.maximum((cmd - s) * (1.0 - math.exp(-dt / self.time_constant)), -most), most)
        return np.minimum(np.maximum(s + step, 0.0), top) + np.zeros_like(s)

    def lift(self, state, *, forward_speed: float, rho: float = 1025.0) -> np.ndarray:
        """Lift of each tab [N], upwards: 0.046 (c/B) σ δ_deg (ρ/2) U² B²."""
        sigma = self.span / self.beam
        delta_deg = np.degrees(np.asarray(state, float))
        return SAVITSKY_BROWN_FLAP * (self.chord / self.beam) * sigma * delta_deg * 0.5 * rho * forward_speed**2 \
            * self.beam**2

    @property
    def x_lift(self) -> float:
        """x of the lift's centre [m]: 0.6 B + c(1 − σ) forward of the trailing edge x_transom − c."""
        sigma = self.span / self.beam
        return self.x_transom - self.chord + 0.6 * self.beam + self.chord * (1 - sigma)

    def force(self, state, *, forward_speed: float, dofs, rho: float = 1025.0) -> np.ndarray:
        """Generalised force on ``dofs``: heave Σ L, roll Σ y L, pitch −x Σ L (vessel frame);
        ``state`` (2,) or a batch (..., 2) → (n,) or (..., n)."""
        lift = self.lift(state, forward_speed=forward_speed, rho=rho)
        total = lift.sum(axis=-1)
        comp = {"Heave": total, "Roll": lift @ np.asarray(self.y, float), "Pitch": -self.x_lift * total}
        return np.stack([comp.get(d, np.zeros_like(total)) for d in dofs], axis=-1)


def default_trim_tabs(hull) -> TrimTabs:
    """Tabs for the built-in vessel: each a third of the transom beam in span, chord 3 % of the
    waterline length, 0 … 15° with 20°/s and a 0.1 s servo lag (docs/validation.md §6 gives the
    sources of these sizes)."""
    sec = hull.calm.sections[0]
    b_t = 2 * sec.half_breadth
    if b_t <= 0:
        raise InputError("the hull has no transom (its aftmost station has no breadth) to carry trim tabs.")
    span = b_t / 3
    return TrimTabs(beam=b_t, chord=0.03 * hull.length, span=span, x_transom=float(hull.x[0]),
                    y=(0.25 * b_t, -0.25 * b_t), max_deflection=math.radians(15.0),
                    rate_limit=math.radians(20.0), time_constant=0.1)
