"""The radiation model as data: :class:`RadiationModel`, its memory :class:`StateSpace`, :class:`FitReport`.

The impedance Z(iω) = B(ω) + iω A(ω) of the radiation force −Z ẋ is written (see
:mod:`seakeep.retardation.impulse`) as

    Z(s) = s A∞ + B∞ + C∞/s + K̂(s),

and the model holds A∞, B∞, C∞ and a state-space realization of K̂,

    ξ' = A ξ + B ẋ,     μ = C ξ + D ẋ,     μ(s) = (C (sI − A)⁻¹ B + D) ẋ(s) ≈ K̂(s) ẋ(s).

The memory force on the hull is −μ; the C∞ part is not in the memory block — it is a stiffness,
applied as −C∞ x (``stiffness_inf``). This module evaluates a model, writes it to an xarray
Dataset and a NetCDF-4 file with ``units`` on every variable (:meth:`RadiationModel.to_netcdf`)
and reads it back (:meth:`RadiationModel.from_netcdf`, also the NetCDF-3 files of earlier
versions); :func:`seakeep.retardation.fit_radiation`
(:mod:`seakeep.retardation.fit`) identifies one from a hydro dataset.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError
from seakeep.netcdf import read_dataset, with_units, write_dataset

xr = lazy.module("xarray")
linalg = lazy.module("scipy.linalg")

__all__ = ["StateSpace", "FitReport", "RadiationModel", "r_squared", "UNITS"]

_PAIRS = "by DOF pair: translation-translation, translation-rotation, rotation-rotation"
#: The ``units`` attribute of each variable of :meth:`RadiationModel.to_dataset` ("1":
#: dimensionless; the memory states carry the units the realization gives them).
UNITS = {
    "forward_speed": "m/s",
    "state": "1",
    "state_in": "1",
    "added_mass_inf": f"kg, kg m, kg m^2 ({_PAIRS})",
    "damping_inf": f"kg/s, kg m/s, kg m^2/s ({_PAIRS})",
    "stiffness_inf": f"N/m, N, N m/rad ({_PAIRS})",
    "memory_A": "1/s",
    "memory_B": "state/(m/s) or state/(rad/s): xi' = A xi + B xdot + E x",
    "memory_C": "N/state or N m/state: mu = C xi + D xdot",
    "memory_D": f"kg/s, kg m/s, kg m^2/s ({_PAIRS})",
    "memory_E": "state/(m s) or state/(rad s): xi' = A xi + B xdot + E x",
    "r2_added_mass": "1",
    "r2_damping": "1",
    "impulse_r2": "1",
    "added_mass_inf_spread": f"kg, kg m, kg m^2 ({_PAIRS})",
    "kramers_kronig_residual": "1",
}


def _frozen(a) -> np.ndarray:
    a = np.array(a, dtype=float, copy=True)
    a.setflags(write=False)
    return a


@dataclass(frozen=True)
class StateSpace:
    """A continuous state-space block, plain read-only arrays:

        ξ' = A ξ + B ẋ + E x,     μ = C ξ + D ẋ.

    The memory of a fit takes the velocity only (E = 0). ``E``, the input of the position, is
    the speed term of a strip-theory model built from zero-speed kernels
    (:func:`seakeep.retardation.strip_speed_model`: the kernels act on ẋ + U L x).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    E: np.ndarray | None = None

    def __post_init__(self):
        if self.E is None:
            object.__setattr__(self, "E", np.zeros_like(np.asarray(self.B, dtype=float)))
        for k in "ABCDE":
            object.__setattr__(self, k, _frozen(getattr(self, k)))

    @property
    def order(self) -> int:
        return self.A.shape[0]

    def transfer(self, s) -> np.ndarray:
        """μ(s)/ẋ(s) = C (sI − A)⁻¹ (B + E/s) + D at the complex frequencies s (K,) → (K, n, n)."""
        s = np.atleast_1d(np.asarray(s, complex))
        eye = np.eye(self.order)
        return np.stack(
            [self.C @ np.linalg.solve(si * eye - self.A, self.B + self.E / si) + self.D for si in s]
        )

    def impulse(self, t) -> np.ndarray:
        """C e^{At} B (T, n, n) at times t ≥ 0 — the kernel of the velocity input (D contributes a
        delta at 0 and is left out; E, the position input, is not in it)."""
        t = np.asarray(t, float)
        if self.order == 0:
            return np.zeros((t.size,) + self.D.shape)
        lam, v = np.linalg.eig(self.A)
        vinv_b = np.linalg.solve(v, self.B)
        cv = self.C @ v
        out = np.einsum("ik,tk,kj->tij", cv, np.exp(np.outer(t, lam)), vinv_b)
        if not np.all(np.isfinite(out)):  # defective A: fall back on the matrix exponential
            out = np.stack([self.C @ linalg.expm(self.A * ti) @ self.B for ti in t])
        return out.real


@dataclass(frozen=True)
class FitReport:
    """What the fit achieved: ``order`` (states), ``n_poles``, ``r2_added_mass`` and
    ``r2_damping`` (n, n) over the valid band (NaN for entries that are zero), ``max_pole_real``
    [rad/s] (< 0), ``passivity_margin`` (the smallest eigenvalue of the symmetric part of Re Z
    over an extended grid ω₁/100 … 100 ω_N, scaled by each DOF's largest diagonal damping on
    both sides — dimensionless; ≥ 0 is passive), ``band``
    (ω_min, ω_max) of the weighted data, ``low_frequency`` how the band the theory does not
    cover was treated, ``added_mass_inf_spread`` (n, n), ``kramers_kronig_residual`` (n, n) of
    the input data, ``impulse_r2`` (n, n) of C e^{At} B against the K(t) of the data,
    ``passivity_enforced`` whether the residues were changed to make the model passive."""

    order: int
    n_poles: int
    r2_added_mass: np.ndarray
    r2_damping: np.ndarray
    max_pole_real: float
    passivity_margin: float
    band: tuple
    low_frequency: str
    added_mass_inf_spread: np.ndarray
    kramers_kronig_residual: np.ndarray
    impulse_r2: np.ndarray
    passivity_enforced: bool = False

    def table(self, dofs) -> str:
        """The report as a Markdown table, one row per entry."""
        lines = [
            f"order {self.order} ({self.n_poles} poles), max pole real part {self.max_pole_real:.3g} rad/s, "
            f"passivity margin {self.passivity_margin:.3g}, "
            f"band {self.band[0]:.3g}-{self.band[1]:.3g} rad/s; "
            f"low frequencies: {self.low_frequency}",
            "",
            "| entry | R² A | R² B | R² K(t) | KK residual |",
            "|---|---|---|---|---|",
        ]
        for i, a in enumerate(dofs):
            for j, b in enumerate(dofs):
                if np.isnan(self.r2_damping[i, j]):
                    continue
                lines.append(
                    f"| {a}-{b} | {self.r2_added_mass[i, j]:.4f} | {self.r2_damping[i, j]:.4f} | "
                    f"{self.impulse_r2[i, j]:.4f} | {self.kramers_kronig_residual[i, j]:.2%} |"
                )
        return "\n".join(lines)


@dataclass(frozen=True)
class RadiationModel:
    """A fitted radiation model (vessel frame, SI).

    Attributes
    ----------
    dofs
        DOF names of the matrix axes.
    forward_speed
        U [m/s] the data was computed at.
    added_mass_inf, damping_inf, stiffness_inf
        A∞, B∞, C∞ (n, n): the radiation force is −A∞ ẍ − B∞ ẋ − C∞ x − μ.
    memory
        :class:`StateSpace` of μ(s) = (C (sI − A)⁻¹ B + D) ẋ(s) ≈ K̂(s) ẋ(s), where
        K̂(iω) = [B(ω) − B∞] + iω [A(ω) − A∞ + C∞/ω²].
    report
        :class:`FitReport`.
    """

    dofs: tuple
    forward_speed: float
    added_mass_inf: np.ndarray
    damping_inf: np.ndarray
    stiffness_inf: np.ndarray
    memory: StateSpace
    report: FitReport = field(repr=False)

    def __post_init__(self):
        for k in ("added_mass_inf", "damping_inf", "stiffness_inf"):
            object.__setattr__(self, k, _frozen(getattr(self, k)))

    def frequency_response(self, omega):
        """Added mass and damping of the model at ω (W,) [rad/s] > 0: arrays (W, n, n)."""
        w = np.atleast_1d(np.asarray(omega, float))
        if np.any(w <= 0) or not np.all(np.isfinite(w)):
            raise InputError("omega must be finite and > 0 rad/s.")
        k = self.memory.transfer(1j * w)
        a = (
            self.added_mass_inf[None]
            - self.stiffness_inf[None] / w[:, None, None] ** 2
            + k.imag / w[:, None, None]
        )
        b = self.damping_inf[None] + k.real
        return a, b

    def applied_to(self, ds: xr.Dataset) -> xr.Dataset:
        """A copy of the hydro dataset ``ds`` with its added mass and damping replaced by the
        model's at ``ds``'s frequencies (everything else kept: excitation, restoring, mask) —
        for comparing, e.g. RAOs, the model against the data it was fitted to."""
        a, b = self.frequency_response(ds["omega"].values)
        out = ds.copy()
        out["added_mass"] = (ds["added_mass"].dims, a)
        out["radiation_damping"] = (ds["radiation_damping"].dims, b)
        return out

    def to_dataset(self) -> xr.Dataset:
        """The model as an xarray Dataset (NetCDF-ready: real arrays, the report in attributes)."""
        d = list(self.dofs)
        n_states = self.memory.order
        ds = xr.Dataset(
            {
                "added_mass_inf": (("influenced_dof", "radiating_dof"), np.array(self.added_mass_inf)),
                "damping_inf": (("influenced_dof", "radiating_dof"), np.array(self.damping_inf)),
                "stiffness_inf": (("influenced_dof", "radiating_dof"), np.array(self.stiffness_inf)),
                "memory_A": (("state", "state_in"), np.array(self.memory.A)),
                "memory_B": (("state", "radiating_dof"), np.array(self.memory.B)),
                "memory_C": (("influenced_dof", "state_in"), np.array(self.memory.C)),
                "memory_D": (("influenced_dof", "radiating_dof"), np.array(self.memory.D)),
                "memory_E": (("state", "radiating_dof"), np.array(self.memory.E)),
                "r2_added_mass": (("influenced_dof", "radiating_dof"), np.array(self.report.r2_added_mass)),
                "r2_damping": (("influenced_dof", "radiating_dof"), np.array(self.report.r2_damping)),
                "impulse_r2": (("influenced_dof", "radiating_dof"), np.array(self.report.impulse_r2)),
                "added_mass_inf_spread": (
                    ("influenced_dof", "radiating_dof"),
                    np.array(self.report.added_mass_inf_spread),
                ),
                "kramers_kronig_residual": (
                    ("influenced_dof", "radiating_dof"),
                    np.array(self.report.kramers_kronig_residual),
                ),
            },
            coords={
                "influenced_dof": d,
                "radiating_dof": d,
                "state": np.arange(n_states),
                "state_in": np.arange(n_states),
                "forward_speed": self.forward_speed,
            },
            attrs={
                "kind": "seakeep radiation model",
                "schema_version": 1,
                "order": self.report.order,
                "n_poles": self.report.n_poles,
                "max_pole_real": self.report.max_pole_real,
                "passivity_margin": self.report.passivity_margin,
                "band_min": self.report.band[0],
                "band_max": self.report.band[1],
                "low_frequency": self.report.low_frequency,
                "passivity_enforced": int(self.report.passivity_enforced),
                "memory": "xi' = A xi + B xdot + E x, mu = C xi + D xdot; "
                "radiation force -A_inf xddot - B_inf xdot - C_inf x - mu",
            },
        )
        return with_units(ds, UNITS)

    def to_netcdf(self, path) -> Path:
        """Write the model (:meth:`to_dataset`) to ``path``: NetCDF-4, compressed, ``units`` on
        every variable (:func:`seakeep.netcdf.write_dataset`); returns the path."""
        return write_dataset(self.to_dataset(), path)

    @classmethod
    def from_netcdf(cls, path) -> "RadiationModel":
        """Read a model written by :meth:`to_netcdf` (or a NetCDF-3 file of ``to_dataset()``
        written by an earlier version)."""
        return cls.from_dataset(read_dataset(path))

    @classmethod
    def from_dataset(cls, ds: xr.Dataset) -> "RadiationModel":
        """Rebuild a model written by :meth:`to_dataset` (or read back from its NetCDF file)."""
        if ds.attrs.get("kind") != "seakeep radiation model":
            raise InputError(
                "not a seakeep radiation model dataset (attribute kind is missing); write one with "
                "RadiationModel.to_dataset()."
            )
        v = {k: np.asarray(ds[k].values) for k in ds.data_vars}
        rep = FitReport(
            order=int(ds.attrs["order"]),
            n_poles=int(ds.attrs["n_poles"]),
            r2_added_mass=v["r2_added_mass"],
            r2_damping=v["r2_damping"],
            max_pole_real=float(ds.attrs["max_pole_real"]),
            passivity_margin=float(ds.attrs["passivity_margin"]),
            band=(float(ds.attrs["band_min"]), float(ds.attrs["band_max"])),
            low_frequency=str(ds.attrs["low_frequency"]),
            added_mass_inf_spread=v["added_mass_inf_spread"],
            kramers_kronig_residual=v["kramers_kronig_residual"],
            impulse_r2=v["impulse_r2"],
            passivity_enforced=bool(ds.attrs.get("passivity_enforced", 0)),
        )
        return cls(
            dofs=tuple(str(d) for d in ds["influenced_dof"].values),
            forward_speed=float(ds["forward_speed"].values),
            added_mass_inf=v["added_mass_inf"],
            damping_inf=v["damping_inf"],
            stiffness_inf=v["stiffness_inf"],
            memory=StateSpace(v["memory_A"], v["memory_B"], v["memory_C"], v["memory_D"], v.get("memory_E")),
            report=rep,
        )


def r_squared(y, yhat, axis=0):
    """Coefficient of determination 1 − Σ(y − ŷ)²/Σ(y − ȳ)² along ``axis`` (NaN where y is constant)."""
    y, yhat = np.asarray(y), np.asarray(yhat)
    ss_res = np.sum((y - yhat) ** 2, axis=axis)
    ss_tot = np.sum((y - y.mean(axis=axis, keepdims=True)) ** 2, axis=axis)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(ss_tot > 0, 1 - ss_res / ss_tot, np.nan)
