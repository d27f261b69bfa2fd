"""The seed's Fig. 6 cases with the quasi-steady interaction (docs/validation.md §4, issue 18).

Run from the repository root: ``python3 docs/scripts/interaction_fig6.py`` (about a minute).
The default vessel (Keuning's model, L = 2 m) at Fn 1.14 and its calm waterline: the sectional heave
added mass and damping at ω√(L/g) = 2.26, 4.97, 6.77 of the linear 2.5D theory, of the same with the
quasi-steady interaction (the sectional stiffness ΔC33(x) shown as the added mass it is at that
frequency, a33 − Δc33/ω²; the damping is unchanged) with the linear and with the nonlinear steady
flow, and of STF; writes docs/figures/interaction_fig6.png (the paper's axes: X = −L/2 at the bow)
and prints the totals A33/(ρ∇), B33/(ρ∇)·√(L/g), and the stiffness ΔC beside C.
"""

from __future__ import annotations

import math
import time
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seakeep.hydro import Hull, solve  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
FIG = ROOT / "docs" / "figures"
G, RHO, FN = 9.81, 1025.0, 1.14
ND = (2.26, 4.97, 6.77)


def main():
    hull = Hull.default(n_stations=41)
    length, vol = hull.length, hull.particulars["displacement_volume"]
    u = FN * math.sqrt(G * length)
    w = np.array(ND) * math.sqrt(G / length)
    kw = dict(forward_speed=u, omega=w, keep_sections=True, dofs=("Heave", "Pitch"), rho=RHO, g=G)
    runs = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for label, extra in (
            ("linear 2.5D", dict(theory="2.5d-linear")),
            ("+ quasi-steady (linear steady)", dict(theory="2.5d-linear", interaction="quasi-steady")),
            ("+ quasi-steady (nonlinear steady)", dict(theory="2.5d-linear", interaction="quasi-steady",
                                                       steady_theory="nonlinear")),
            ("STF", dict(theory="stf")),
        ):  # fmt: skip
            t0 = time.perf_counter()
            runs[label] = solve(hull, **kw, **extra)
            print(f"{label}: {time.perf_counter() - t0:.1f} s")
    sel = dict(influenced_dof="Heave", radiating_dof="Heave")
    fig, ax = plt.subplots(2, 3, figsize=(13, 6.5), sharex=True)
    x_mid = 0.5 * (hull.x[0] + hull.x[-1])
    print(f"{'theory':<34} " + "  ".join(f"w sqrt(L/g) = {v}: A33, B33" for v in ND))
    for label, ds in runs.items():
        x = ds.x.values
        a = ds.section_added_mass.sel(**sel).values  # (X, W)
        b = ds.section_radiation_damping.sel(**sel).values
        if "section_interaction_stiffness" in ds:
            a = a - ds.section_interaction_stiffness.sel(**sel).values[:, None] / w[None, :] ** 2
        xp = (x_mid - x) / length  # the paper's X/L, −1/2 at the bow
        tot = []
        for i, v in enumerate(ND):
            ax[0, i].plot(xp, a[:, i] / (RHO * vol / length), label=label)
            ax[1, i].plot(xp, b[:, i] / (RHO * vol / length) * math.sqrt(length / G), label=label)
            ax[0, i].set_title(f"ω√(L/g) = {v}")
            a33 = float(ds.added_mass.sel(**sel)[i])
            if "interaction_stiffness" in ds:
                a33 -= float(ds.interaction_stiffness.sel(**sel)) / w[i] ** 2
            b33 = float(ds.radiation_damping.sel(**sel)[i])
            tot.append(f"{a33 / (RHO * vol):.3f} / {b33 / (RHO * vol) * math.sqrt(length / G):.3f}")
            if i == 0 and "section_interaction_stiffness" in ds:
                bow = xp < -0.3
                print(f"  {label}: smallest a33 − Δc33/ω² forward of X/L = −0.3 at ω√(L/g) = {v}: "
                      f"{(a[bow, 0] / (RHO * vol / length)).min():.3f} ρ∇/L")  # fmt: skip
        print(f"{label:<34} " + "  ".join(f"{t:>28}" for t in tot))
        if "interaction_stiffness" in ds:
            dc, err = ds.interaction_stiffness.values, ds.interaction_stiffness_error.values
            c = ds.hydrostatic_stiffness.values
            print(f"  ΔC = {np.round(dc, 1).tolist()} ± {np.round(err, 1).tolist()}")
            print(f"  C = {np.round(c, 1).tolist()}")
    b_t = hull.calm.sections[0].half_breadth  # the transom's waterline half-breadth
    for i, v in enumerate(ND):  # the seed's "AV": added mass and restoring cancel at the last section
        av = RHO * G * 2 * b_t / w[i] ** 2 / (RHO * vol / length)
        ax[0, i].plot([0.5], [av], "k*", ms=9, label="AV (transom: −ω²a33 + ρg·2b = 0)")
        print(f"  AV at ω√(L/g) = {v}: {av:.2f} ρ∇/L")
    ax[0, 0].set_ylabel("a33 / (ρ∇/L)  [a33 − Δc33/ω² with the interaction]")
    ax[1, 0].set_ylabel("b33 √(L/g) / (ρ∇/L)")
    for a_ in ax[1]:
        a_.set_xlabel("X/L (−0.5 bow)")
    for a_ in ax.ravel():
        a_.axhline(0.0, color="0.6", lw=0.5)
    ax[0, 0].legend(fontsize=7)
    fig.suptitle(f"default vessel, Fn {FN}, calm waterline: sectional heave added mass and damping")
    fig.tight_layout()
    FIG.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIG / "interaction_fig6.png", dpi=110)
    print(f"wrote {FIG / 'interaction_fig6.png'}")


if __name__ == "__main__":
    main()
