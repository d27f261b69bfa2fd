"""Figures and tables of docs/validation.md §5 (retardation and state-space radiation models).

Run from the repository root: ``python3 docs/scripts/retardation_validation.py`` (about 20 s).
Writes docs/figures/retardation_stf.png (default vessel, STF at Fn 0.57, all five DOFs, the
diagonal and the heave–pitch couplings) and retardation_2p5d.png (linear 2.5D heave and pitch,
frequencies below τ = 1/4 masked), and prints the fit reports and the force-to-motion check.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np

from seakeep.hydro import Hull, default_mass_properties, rao, solve
from seakeep.retardation import fit_radiation
from seakeep.retardation.plot import plot_fit

ROOT = Path(__file__).resolve().parents[2]
FIG = ROOT / "docs" / "figures"


def main():
    FIG.mkdir(parents=True, exist_ok=True)
    hull = Hull.default()
    u = 0.57 * math.sqrt(9.81 * hull.length)
    ds = solve(
        hull,
        forward_speed=u,
        omega=np.geomspace(1.0, 30.0, 40),
        wave_omega=np.linspace(2.5, 8.0, 23),
        wave_direction=[math.pi],
        theory="stf",
    )
    m = fit_radiation(ds)
    print("STF, Fn 0.57, 5 DOFs\n" + m.report.table(m.dofs))
    plot_fit(
        ds,
        m,
        FIG / "retardation_stf.png",
        entries=[
            ("Heave", "Heave"),
            ("Pitch", "Pitch"),
            ("Heave", "Pitch"),
            ("Pitch", "Heave"),
            ("Sway", "Sway"),
            ("Roll", "Roll"),
            ("Yaw", "Yaw"),
        ],
        title="default vessel, STF, Fn 0.57: data against the state-space model",
    )
    mass = default_mass_properties()
    r0, r1 = rao(ds, mass), rao(m.applied_to(ds), mass)
    for dof in ("Heave", "Pitch"):
        x0, x1 = np.abs(r0.sel(dof=dof).values), np.abs(r1.sel(dof=dof).values)
        print(
            f"{dof} RAO, model against raw: largest difference {np.abs(x1 - x0).max() / x0.max():.2%} "
            "of the peak"
        )
    w = np.geomspace(0.5, 30.0, 40)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d25 = solve(hull, forward_speed=u, omega=w, theory="2.5d-linear", dofs=("Heave", "Pitch"))
    m2 = fit_radiation(d25)
    print("\n2.5D linear, Fn 0.57, heave-pitch\n" + m2.report.table(m2.dofs))
    plot_fit(
        d25,
        m2,
        FIG / "retardation_2p5d.png",
        entries=[("Heave", "Heave"), ("Pitch", "Pitch"), ("Heave", "Pitch"), ("Pitch", "Heave")],
        title="default vessel, linear 2.5D, Fn 0.57 (hollow: masked, tau <= 1/4)",
    )
    d0 = solve(hull, forward_speed=0.0, omega=np.geomspace(1.0, 30.0, 40), theory="stf")
    for enf in (False, True):
        m0 = fit_radiation(d0, enforce_passivity=enf)
        r2_min = min(np.nanmin(np.diag(m0.report.r2_added_mass)), np.nanmin(np.diag(m0.report.r2_damping)))
        print(
            f"\nSTF at U = 0, enforce_passivity={enf}: margin {m0.report.passivity_margin:.3g}, "
            f"R² diagonal >= {r2_min:.4f}"
        )


if __name__ == "__main__":
    main()
