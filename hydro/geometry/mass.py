"""Rigid-body mass properties of a vessel (frozen), and those of the built-in fast vessel."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.errors import DimensionError, InputError
from seakeep.hydro.geometry.forms import DEFAULT_VESSEL
from seakeep.hydro.geometry.hull import Hull
from seakeep.hydro.geometry.hydrostatics import hydrostatics

__all__ = ["MassProperties", "TYPICAL_RADII_OF_GYRATION", "default_mass_properties"]

#: Typical radii of gyration of ships as fractions (of B, L, L), used by
#: :meth:`MassProperties.from_displacement` when none are given: k_xx ≈ 0.30–0.40 B,
#: k_yy ≈ k_zz ≈ 0.22–0.28 L (Journée & Massie, *Offshore Hydromechanics*, TU Delft 2001, §6).
TYPICAL_RADII_OF_GYRATION = {"kxx_over_beam": 0.35, "kyy_over_length": 0.25, "kzz_over_length": 0.25}


def _vec3(name, v) -> np.ndarray:
    a = np.array(v, dtype=float)
    if a.shape != (3,):
        raise DimensionError(f"{name} must have 3 components (x, y, z); got shape {a.shape}.")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name} must be finite; got {a.tolist()}.")
    return a


@dataclass(frozen=True)
class MassProperties:
    """Mass, centre of gravity and inertia of the vessel (vessel frame, SI).

    Parameters
    ----------
    mass
        m [kg] > 0.
    center_of_gravity
        (x_G, y_G, z_G) [m] in the vessel frame (x fwd, y port, z up, origin in the calm-water
        plane). By the frame's definition x_G = y_G = 0; other values are accepted (restoring
        and mass matrices are then taken about the origin).
    radii_of_gyration
        (k_xx, k_yy, k_zz) [m] about axes through G parallel to the vessel axes; exclusive with
        ``inertia``.
    inertia
        3×3 inertia matrix about G [kg m²] (symmetric, positive definite).
    """

    mass: float
    center_of_gravity: np.ndarray
    radii_of_gyration: np.ndarray | None = None
    inertia: np.ndarray | None = None

    def __post_init__(self):
        m = float(self.mass)
        if not (math.isfinite(m) and m > 0):
            raise InputError(f"mass must be a finite number > 0 kg; got {self.mass!r}.")
        object.__setattr__(self, "mass", m)
        cg = _vec3("center_of_gravity", self.center_of_gravity)
        cg.flags.writeable = False
        object.__setattr__(self, "center_of_gravity", cg)
        if (self.radii_of_gyration is None) == (self.inertia is None):
            raise InputError(
                "give exactly one of radii_of_gyration=(kxx, kyy, kzz) [m] or inertia= (3x3) [kg m^2]."
            )
        if self.radii_of_gyration is not None:
            k = _vec3("radii_of_gyration", self.radii_of_gyration)
            if np.any(k <= 0):
                raise InputError(f"radii_of_gyration must be > 0 m; got {k.tolist()}.")
            inertia = np.diag(m * k * k)
        else:
            inertia = np.array(self.inertia, dtype=float)
            if inertia.shape != (3, 3):
                raise DimensionError(f"inertia must be 3x3 [kg m^2]; got shape {inertia.shape}.")
            if not np.all(np.isfinite(inertia)) or not np.allclose(inertia, inertia.T, rtol=1e-10, atol=0):
                raise InputError("inertia must be a finite symmetric 3x3 matrix about the centre of gravity.")
            if np.any(np.linalg.eigvalsh(inertia) <= 0):
                raise InputError(
                    f"inertia must be positive definite; eigenvalues {np.linalg.eigvalsh(inertia)}."
                )
            k = np.sqrt(np.diag(inertia) / m)
        k = np.array(k, dtype=float)
        k.flags.writeable = False
        inertia.flags.writeable = False
        object.__setattr__(self, "radii_of_gyration", k)
        object.__setattr__(self, "inertia", inertia)

    @classmethod
    def from_displacement(
        cls, hull, *, vcg: float, rho: float = 1025.0, radii_of_gyration=None
    ) -> "MassProperties":
        """Mass properties of a hull floating freely at its calm waterline.

        m = ρ∇ and G above the centre of buoyancy at height ``vcg`` [m, vessel frame z; negative
        below the waterline]. Radii of gyration default to :data:`TYPICAL_RADII_OF_GYRATION`
        (k_xx = 0.35 B, k_yy = k_zz = 0.25 L).
        """
        if not (isinstance(vcg, (int, float)) and math.isfinite(vcg)):
            raise InputError(f"vcg must be a finite height [m] of G above the waterline; got {vcg!r}.")
        hs = hydrostatics(hull, rho=rho)
        if hs.displacement_volume <= 0:
            raise InputError(f"hull {hull.name!r} displaces no water; give its mass properties explicitly.")
        if radii_of_gyration is None:
            r = TYPICAL_RADII_OF_GYRATION
            radii_of_gyration = (
                r["kxx_over_beam"] * hull.beam,
                r["kyy_over_length"] * hull.length,
                r["kzz_over_length"] * hull.length,
            )
        xb = hs.center_of_buoyancy
        return cls(
            mass=rho * hs.displacement_volume,
            center_of_gravity=(xb[0], 0.0, float(vcg)),
            radii_of_gyration=radii_of_gyration,
        )

    @property
    def mass_matrix(self) -> np.ndarray:
        """6×6 rigid-body mass matrix about the vessel-frame origin [kg, kg m, kg m²].

        [[m I, −m S(r_G)], [m S(r_G), I_O]] with S the cross-product matrix and
        I_O = I_G + m (|r_G|² I − r_G r_Gᵀ) (parallel axes).
        """
        m, r = self.mass, self.center_of_gravity
        s = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
        io = self.inertia + m * (r @ r * np.eye(3) - np.outer(r, r))
        out = np.block([[m * np.eye(3), -m * s], [m * s, io]])
        out.flags.writeable = False
        return out

    def gravity_stiffness(self, g: float) -> np.ndarray:
        """6×6 restoring of the mass's weight about the vessel-frame origin [N/m, N, N m/rad].

        The weight m g acting at G = (x_G, y_G, z_G) adds −m g z_G to roll and pitch (a high G
        destabilises) and the yaw couplings C46 = m g x_G, C56 = m g y_G: the mass's part of the paper's
        restoring (eq. 2.21), whose buoyancy part is :func:`~seakeep.hydro.geometry.hydrostatics`'.
        Zero outside rows Roll and Pitch.
        """
        c = np.zeros((6, 6))
        xg, yg, zg = self.center_of_gravity
        m = self.mass
        c[3, 3] = c[4, 4] = -m * g * zg
        c[3, 5] = m * g * xg
        c[4, 5] = m * g * yg
        c.flags.writeable = False
        return c

    def scaled(self, factor: float, *, rho_ratio: float = 1.0) -> "MassProperties":
        """Froude-scaled copy: lengths × factor, mass × factor³ × rho_ratio."""
        if not (math.isfinite(factor) and factor > 0):
            raise InputError(f"scale factor must be a finite number > 0; got {factor!r}.")
        return MassProperties(
            mass=self.mass * factor**3 * rho_ratio,
            center_of_gravity=self.center_of_gravity * factor,
            inertia=self.inertia * factor**5 * rho_ratio,
        )


def default_mass_properties(*, scale: float = 1.0, rho: float = 1025.0) -> MassProperties:
    """Mass properties of the built-in fast vessel floating at its design waterline.

    m = ρ∇ of :meth:`Hull.default <seakeep.hydro.Hull.default>` at ``scale``; G above the centre of
    buoyancy at z_G = 0.5 T above the waterline (KG = 1.5 T, GM_T ≈ 0.30 B); radii of gyration
    k_xx = 0.35 B, k_yy = k_zz = 0.25 L (typical values; Keuning's are not in the seed paper).
    """
    hull = Hull.default(scale=scale)
    return MassProperties.from_displacement(hull, vcg=DEFAULT_VESSEL["vcg_ratio"] * hull.draft, rho=rho)
