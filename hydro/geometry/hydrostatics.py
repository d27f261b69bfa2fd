"""Hydrostatics of a hull: displacement, centres, waterplane, metacentres and the restoring matrix.

Integrals along the hull use Simpson's rule over the stations (scipy ``simpson``, which takes
unequal spacing); integrals over a section use the exact polygon formulas of its contour. The
restoring matrix is the linear hydrostatic–gravitational stiffness about the vessel-frame
origin, in the vessel frame (x fwd, y port, z up; DOF order Surge..Yaw)::

    C33 = ρ g A_wp                  C35 = C53 = −ρ g ∫ x dA
    C44 = ρ g ∫ y² dA + ρ g ∇ z_B − m g z_G
    C55 = ρ g ∫ x² dA + ρ g ∇ z_B − m g z_G
    C46 = −ρ g ∇ x_B + m g x_G      C56 = −ρ g ∇ y_B + m g y_G   (zero for a balanced hull)

This is the paper's eq. (2.21) turned into the vessel frame (its C35 = −ρg∫x ds keeps its form,
because x and the pitch angle both change sign), with two additions the paper leaves out as
small for a slender ship: the volume and gravity term of C55 (ρg∇ z_B − m g z_G, of relative
size BG/BM_L ≈ 10⁻³ here) and the C46, C56 terms of an unbalanced G. For a given steady
waterline ζ(x) (the paper's definition) A_wp, ∇ and z_B are those below that waterline.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from seakeep.arrays import readonly
from seakeep.errors import InputError, MassBalanceWarning, StabilityWarning
from seakeep.hydro.geometry.hull import Hull
from seakeep.hydro.geometry.wetted import volume_integrals, waterplane_integrals

if TYPE_CHECKING:  # annotations only: mass.py builds on this module (MassProperties.from_displacement)
    from seakeep.hydro.geometry.mass import MassProperties

__all__ = ["Hydrostatics", "hydrostatics", "MASS_TOLERANCE", "LCG_TOLERANCE"]

#: Relative difference between m and ρ∇ above which :func:`hydrostatics` warns.
MASS_TOLERANCE = 0.01
#: |x_G − x_B| / L above which :func:`hydrostatics` warns (the hull would trim).
LCG_TOLERANCE = 0.005


@dataclass(frozen=True)
class Hydrostatics:
    """Hydrostatic quantities of a hull at one attitude and waterline (vessel frame, SI).

    Attributes
    ----------
    rho, g
        Water density [kg/m³] and gravity [m/s²].
    heave, pitch
        Attitude of the hull [m, up] and [rad, bow down].
    displacement_volume
        ∇ [m³].
    displacement_mass
        ρ∇ [kg].
    center_of_buoyancy
        (x_B, y_B, z_B) [m], or None when ∇ = 0.
    waterplane_area
        A_wp [m²] (horizontal projection for a non-planar waterline).
    center_of_flotation
        (x_F, 0, z_F) [m]: centroid of the waterplane, z_F its area-weighted mean elevation.
    waterplane_first_moment
        ∫ x dA [m³] about the origin.
    waterplane_inertia_longitudinal
        ∫ x² dA [m⁴] about the origin (y axis).
    waterplane_inertia_transverse
        ∫ y² dA [m⁴] about the centreline (x axis).
    bm_t, bm_l
        Metacentric radii I_T/∇ and I_L/∇ [m] (I_L about the centre of flotation), None when ∇ = 0.
    gm_t, gm_l
        Metacentric heights z_B + BM − z_G [m]; None without mass properties.
    stiffness
        6×6 restoring matrix about the origin [N/m, N, N m/rad]; see the module docstring.
        Without mass properties the gravity terms (−m g z_G, m g x_G) are left out.
    mass_properties
        The :class:`MassProperties` used, or None.
    """

    rho: float
    g: float
    heave: float
    pitch: float
    displacement_volume: float
    displacement_mass: float
    center_of_buoyancy: np.ndarray | None
    waterplane_area: float
    center_of_flotation: np.ndarray | None
    waterplane_first_moment: float
    waterplane_inertia_longitudinal: float
    waterplane_inertia_transverse: float
    bm_t: float | None
    bm_l: float | None
    gm_t: float | None
    gm_l: float | None
    stiffness: np.ndarray
    mass_properties: MassProperties | None

    @property
    def transverse_metacentre_z(self) -> float | None:
        """z of the transverse metacentre, z_B + BM_T [m]."""
        return None if self.bm_t is None else float(self.center_of_buoyancy[2] + self.bm_t)

    @property
    def longitudinal_metacentre_z(self) -> float | None:
        """z of the longitudinal metacentre, z_B + BM_L [m]."""
        return None if self.bm_l is None else float(self.center_of_buoyancy[2] + self.bm_l)


def _check_physics(rho: float, g: float) -> None:
    if not (math.isfinite(rho) and rho > 0):
        raise InputError(f"rho must be a finite density > 0 kg/m^3 (sea water 1025); got {rho!r}.")
    if not (math.isfinite(g) and g > 0):
        raise InputError(f"g must be a finite acceleration > 0 m/s^2 (9.81); got {g!r}.")


def hydrostatics(
    hull: Hull,
    *,
    rho: float = 1025.0,
    g: float = 9.81,
    mass_properties: MassProperties | None = None,
    heave: float = 0.0,
    pitch: float = 0.0,
    waterline=None,
) -> Hydrostatics:
    """Hydrostatics of ``hull`` at an attitude, in calm water or below a given waterline.

    Parameters
    ----------
    hull
        The hull.
    rho, g
        Water density [kg/m³] and gravity [m/s²].
    mass_properties
        Mass and centre of gravity; adds the gravity terms to the stiffness, gives GM_T and
        GM_L, and checks the balance (warns with :class:`MassBalanceWarning` when m and ρ∇
        differ by more than :data:`MASS_TOLERANCE`, or x_G and x_B by more than
        :data:`LCG_TOLERANCE` · L) and the stability (warns with :class:`StabilityWarning`
        when GM_T or GM_L is negative: G above the metacentre).
    heave
        η3 [m], positive up.
    pitch
        θ [rad], positive bow down (vessel frame).
    waterline
        Optional ``(x, elevation)`` arrays [m]: the water elevation along the hull (the steady
        wave profile). The paper's eq. (2.21) then takes A_wp, ∇ and z_B below it.

    Returns
    -------
    Hydrostatics
    """
    _check_physics(rho, g)
    w = hull.wetted(heave=heave, pitch=pitch, waterline=waterline)
    vol, cb = volume_integrals(w)
    awp, sx, ixx, iyy, zf = waterplane_integrals(w)
    xf = sx / awp if awp > 0 else 0.0
    rg = rho * g
    c = np.zeros((6, 6))
    c[2, 2] = rg * awp
    c[2, 4] = c[4, 2] = -rg * sx
    zb = cb[2] if cb is not None else 0.0
    xb = cb[0] if cb is not None else 0.0
    c[3, 3] = rg * iyy + rg * vol * zb
    c[4, 4] = rg * ixx + rg * vol * zb
    c[3, 5] = -rg * vol * xb
    bm_t = iyy / vol if vol > 0 else None
    bm_l = (ixx - awp * xf * xf) / vol if vol > 0 else None
    gm_t = gm_l = None
    if mass_properties is not None:
        m = mass_properties.mass
        xg, yg, zg = mass_properties.center_of_gravity
        c[3, 3] -= m * g * zg
        c[4, 4] -= m * g * zg
        c[3, 5] += m * g * xg
        c[4, 5] += m * g * yg
        if vol > 0:
            gm_t = zb + bm_t - zg
            gm_l = zb + bm_l - zg
            _check_stability(zg, (("GM_T", gm_t, zb + bm_t, "roll"), ("GM_L", gm_l, zb + bm_l, "pitch")))
        _check_balance(hull, rho, vol, cb, mass_properties)
    return Hydrostatics(
        rho=float(rho),
        g=float(g),
        heave=float(heave),
        pitch=float(pitch),
        displacement_volume=vol,
        displacement_mass=rho * vol,
        center_of_buoyancy=None if cb is None else readonly(cb),
        waterplane_area=awp,
        center_of_flotation=readonly([xf, 0.0, zf]) if awp > 0 else None,
        waterplane_first_moment=sx,
        waterplane_inertia_longitudinal=ixx,
        waterplane_inertia_transverse=iyy,
        bm_t=bm_t,
        bm_l=bm_l,
        gm_t=gm_t,
        gm_l=gm_l,
        stiffness=readonly(c),
        mass_properties=mass_properties,
    )


def _check_stability(zg: float, heights) -> None:
    """Warn with :class:`StabilityWarning` for each negative metacentric height (threshold 0)."""
    for name, gm, zm, motion in heights:
        if gm < 0:
            warnings.warn(
                f"{name} = {gm:.3g} m < 0 (threshold 0): the metacentre (z = {zm:.4g} m) lies below the "
                f"centre of gravity (z_G = {zg:.4g} m), so the hull is unstable in {motion} and would "
                f"{'heel' if motion == 'roll' else 'trim'} over at this loading; lower the centre of gravity "
                f"(vcg) below z = {zm:.4g} m or choose a {'beamier' if motion == 'roll' else 'longer'} hull.",
                StabilityWarning,
                stacklevel=3,
            )


def _check_balance(hull: Hull, rho: float, vol: float, cb, mp: MassProperties) -> None:
    disp = rho * vol
    if disp <= 0:
        warnings.warn(
            f"the hull displaces no water but the mass is {mp.mass:.6g} kg; it cannot float.",
            MassBalanceWarning,
            stacklevel=3,
        )
        return
    rel = abs(mp.mass - disp) / disp
    if rel > MASS_TOLERANCE:
        warnings.warn(
            f"mass {mp.mass:.6g} kg and displacement rho*V = {disp:.6g} kg differ by {100 * rel:.2f} % "
            f"(threshold {100 * MASS_TOLERANCE:g} %): the hull is not in vertical equilibrium at this "
            "waterline; change the mass or the draft (heave).",
            MassBalanceWarning,
            stacklevel=3,
        )
    length = hull.length
    dx = abs(mp.center_of_gravity[0] - cb[0])
    if length > 0 and dx / length > LCG_TOLERANCE:
        warnings.warn(
            f"x_G = {mp.center_of_gravity[0]:.6g} m and x_B = {cb[0]:.6g} m differ by "
            f"{100 * dx / length:.2f} % of L (threshold {100 * LCG_TOLERANCE:g} %): "
            "the hull is not in trim equilibrium; move G or "
            "change the pitch.",
            MassBalanceWarning,
            stacklevel=3,
        )
