"""The report of a radiation fit: :func:`fit_report` builds the :class:`FitReport` of a fitted
memory, :func:`summary_line` says in one line what it achieved — the R² of A(ω), B(ω) and of
the retardation function K(t) on the diagonal, each as computed, never rounded up.

:func:`seakeep.retardation.fit_radiation` (:mod:`seakeep.retardation.fit`) calls
:func:`fit_report`; ``seakeep fit`` and ``seakeep demo`` print :func:`summary_line`.
"""

from __future__ import annotations

import numpy as np

from seakeep.hydro.causality import kramers_kronig_residual
from seakeep.retardation.impulse import Asymptotics, RadiationData, default_time_grid, retardation_kernel
from seakeep.retardation.model import FitReport, StateSpace, r_squared
from seakeep.retardation.passivity import passivity_margin

__all__ = ["fit_report", "summary_line", "memory_added_mass", "format_r2", "IMPULSE_R2_NOTED"]

#: A diagonal K(t) R² below this is flagged in :func:`summary_line` (the added mass and damping
#: can fit to R² 0.9999 while the kernel, a cosine transform of B − B∞ over the band and its
#: assumed tail, does not: the fit weights frequencies, not times).
IMPULSE_R2_NOTED = 0.9


def memory_added_mass(data: RadiationData, asy: Asymptotics) -> np.ndarray:
    """A − A∞ + C∞/ω² (W, n, n) [kg, kg m, kg m²]: the memory's part of the added mass (C∞/ω² is
    stiffness)."""
    w = data.omega[:, None, None]
    return data.added_mass - asy.added_mass_inf + asy.stiffness_inf / w**2


def _low_band_note(data: RadiationData, asy: Asymptotics, memory: StateSpace) -> str:
    """How large the memory's diagonal added mass is below the valid band, against its size on it."""
    w, v = data.omega, data.valid
    w_low, wv = w[~v], w[v]
    mem_low = np.einsum("wii->wi", memory.transfer(1j * w_low).imag / w_low[:, None, None])
    mem_val = np.einsum("wii->wi", memory_added_mass(data, asy)[v])
    excess = float(np.max(np.abs(mem_low).max(axis=0) / np.maximum(np.abs(mem_val).max(axis=0), 1e-300)))
    return (
        f"; there the memory's diagonal added mass is at most {excess:.2g} x its largest on the valid "
        f"band ({wv[0]:.3g}-{wv[-1]:.3g} rad/s)"
    )


def fit_report(
    ds,
    data: RadiationData,
    asy: Asymptotics,
    memory: StateSpace,
    *,
    poles: np.ndarray,
    n_poles: int,
    r2_added_mass: np.ndarray,
    r2_damping: np.ndarray,
    damping_inf: np.ndarray,
    active: np.ndarray,
    low_note: str,
    passivity_enforced: bool,
) -> FitReport:
    """The fit report: R², poles, passivity margin, band, the low band's note, K(t) and KK checks.

    Parameters
    ----------
    ds
        The hydro dataset fitted (for its Kramers–Kronig residual).
    data, asy
        Its radiation arrays and asymptotics (:func:`~seakeep.retardation.radiation_data`,
        :func:`~seakeep.retardation.asymptotics`).
    memory
        The fitted memory block.
    poles, n_poles
        The distinct poles (real ones and the upper member of each complex pair) [rad/s], and
        the number of poles (a complex pair counts two).
    r2_added_mass, r2_damping
        R² (n, n) of the model's A and B on the valid band (NaN for entries that are zero).
    damping_inf
        B∞ (n, n) of the model [N s/m, ...].
    active
        (n, n) the entries that are not zero.
    low_note, passivity_enforced
        How the band below the valid one was treated; whether the residues were made passive.
    """
    w, v = data.omega, data.valid
    low_note = low_note + ("" if v.all() else _low_band_note(data, asy, memory))
    t = default_time_grid(w)
    r2k = np.where(active, r_squared(retardation_kernel(data, damping_inf, t), memory.impulse(t)), np.nan)
    poles = np.asarray(poles, complex)
    return FitReport(
        order=memory.order,
        n_poles=int(n_poles),
        r2_added_mass=r2_added_mass,
        r2_damping=r2_damping,
        max_pole_real=float(poles.real.max()),
        passivity_margin=passivity_margin(memory, damping_inf, w, data.damping),
        band=(float(w[v][0]), float(w[v][-1])),
        low_frequency=low_note,
        added_mass_inf_spread=asy.added_mass_inf_spread,
        kramers_kronig_residual=kramers_kronig_residual(ds).values,
        impulse_r2=r2k,
        passivity_enforced=passivity_enforced,
    )


def _worst(values) -> float:
    """The smallest of the finite values (NaN: none)."""
    values = np.asarray(values, float)
    finite = values[np.isfinite(values)]
    return float(finite.min()) if finite.size else float("nan")


def summary_line(report: FitReport, dofs) -> str:
    """One line on what a fit achieved, each figure as the report holds it.

    Parameters
    ----------
    report
        :class:`~seakeep.retardation.FitReport` (``model.report``).
    dofs
        The DOF names of its matrix axes (``model.dofs``).

    Returns
    -------
    str
        Poles and states, the slowest pole's real part [rad/s], the smallest diagonal R² of
        A(ω) and of B(ω) over the valid band, the diagonal R² of K(t) (the model's C e^{At} B
        against the data's kernel) DOF by DOF — those below :data:`IMPULSE_R2_NOTED` flagged —
        and the band [rad/s]. Each R² is printed by :func:`format_r2` (4 decimals, rounded
        towards −∞).
    """
    diag = np.eye(len(dofs), dtype=bool)
    kt = [float(report.impulse_r2[i, i]) for i in range(len(dofs))]
    kt_text = ", ".join(f"{d} {format_r2(r)}" for d, r in zip(dofs, kt) if np.isfinite(r)) or "none"
    if any(np.isfinite(r) and r < IMPULSE_R2_NOTED for r in kt):
        kt_text += (
            f" (below {IMPULSE_R2_NOTED:g}: the model's kernel departs from the data's; the fit matches "
            "A and B in frequency, not K in time)"
        )
    a_min = format_r2(_worst(report.r2_added_mass[diag]))
    b_min = format_r2(_worst(report.r2_damping[diag]))
    band = f"{report.band[0]:.3g}-{report.band[1]:.3g} rad/s"
    return (
        f"{report.n_poles} shared poles ({report.order} states), slowest pole real part "
        f"{report.max_pole_real:.3g} rad/s; R² on the diagonal: A >= {a_min}, B >= {b_min}, "
        f"K(t) {kt_text}; band {band}"
    )


def format_r2(r: float) -> str:
    """An R² to 4 decimals, rounded towards −∞ (0.99996 is "0.9999", never "1.0000"); "nan"
    for an entry without one."""
    if not np.isfinite(r):
        return "nan"
    return f"{np.floor(r * 1e4) / 1e4:.4f}"
