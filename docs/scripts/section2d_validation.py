"""Figures and tables of docs/validation.md §2 (2D sections) and §3 (strip theory vs Capytaine).

Run from the repository root: ``python3 docs/scripts/section2d_validation.py`` (about a minute;
the Capytaine part needs the test extra). Writes docs/figures/section2d_*.png and
docs/figures/strip_vs_capytaine.png and prints the tables in markdown.
"""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seakeep.hydro import Hull, from_capytaine, solve  # noqa: E402
from seakeep.hydro.section2d.solver import solve_sections  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
FIG = ROOT / "docs" / "figures"
RHO, G = 1025.0, 9.81


def _load(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def semicircle_figure():
    u = _load(ROOT / "tests" / "oracles" / "ursell_multipole.py", "ursell")
    th = np.linspace(0, np.pi / 2, 400)
    contour = (np.sin(th), -np.cos(th))
    nu = np.geomspace(0.05, 3.0, 40)
    w = np.sqrt(nu * G)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    print("| panels | heave max dA/A | heave max dB/B | sway max dA/A | sway max dB/B |")
    print("|---|---|---|---|---|")
    sols = {n: solve_sections([contour], w, n_panels=n) for n in (12, 24, 48, 96)}
    for n, s in sols.items():
        row = []
        for mode, m in (("heave", 1), ("sway", 0)):
            a, b = u.semicircle_coefficients(mode, nu)
            row += [
                np.abs(s.added_mass[0, :, m, m] / (RHO * np.pi / 2) / a - 1).max(),
                np.abs(s.damping[0, :, m, m] / (RHO * w * np.pi / 2) / b - 1).max(),
            ]
        print(f"| {n} | " + " | ".join(f"{100 * v:.2f} %" for v in row) + " |")
    for ax, (mode, m) in zip(axes, (("heave", 1), ("sway", 0))):
        a, b = u.semicircle_coefficients(mode, nu)
        ax.plot(nu, a, "k-", label="added mass, multipole (oracle)")
        ax.plot(nu, b, "k--", label="damping, multipole (oracle)")
        for n, mk in ((12, "o"), (48, "x")):
            s = sols[n]
            ax.plot(
                nu,
                s.added_mass[0, :, m, m] / (RHO * np.pi / 2),
                mk,
                ms=4,
                mfc="none",
                label=f"added mass, BEM {n} panels",
            )
            ax.plot(
                nu,
                s.damping[0, :, m, m] / (RHO * w * np.pi / 2),
                mk,
                ms=4,
                mfc="none",
                label=f"damping, BEM {n} panels",
            )
        ax.set_xscale("log")
        ax.set_xlabel("ω²R/g")
        ax.set_ylabel("a/(ρπR²/2),  b/(ρωπR²/2)")
        ax.set_title(f"semicircle, {mode}")
        ax.legend(fontsize="x-small")
    fig.savefig(FIG / "section2d_semicircle.png", dpi=110)
    plt.close(fig)


def irregular_figure():
    b, t = 2.0, 1.0
    contour = (np.array([0.0, b / 2, b / 2]), np.array([-t, -t, 0.0]))
    nu = np.linspace(0.2, 5.0, 193)
    w = np.sqrt(nu * 2 * G / b)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    for lid, style in ((False, "r-"), (True, "k-")):
        s = solve_sections([contour], w, n_panels=32, lid=lid)
        for ax, m, name in ((axes[0], 1, "heave"), (axes[1], 0, "sway")):
            ax.plot(
                nu,
                s.added_mass[0, :, m, m] / (RHO * b * t),
                style,
                lw=1.2 if lid else 0.8,
                label=f"{name} added mass, {'with' if lid else 'without'} lid",
            )
            ax.plot(
                nu,
                s.damping[0, :, m, m] / (RHO * w * b * t),
                style.replace("-", "--"),
                lw=1.2 if lid else 0.8,
                label=f"{name} damping, {'with' if lid else 'without'} lid",
            )
    for ax in axes:
        ax.axvline(
            0.5 * math.pi / math.tanh(math.pi * t / b),
            color="0.6",
            ls=":",
            label="1st interior eigenfrequency",
        )
        ax.set_xlabel("ω²B/(2g)")
        ax.set_ylabel("a/(ρBT),  b/(ρωBT)")
        ax.legend(fontsize="x-small")
    axes[0].set_title("rectangle B/T = 2: heave")
    axes[1].set_title("rectangle B/T = 2: sway")
    fig.savefig(FIG / "section2d_irregular.png", dpi=110)
    plt.close(fig)


def capytaine_figure():
    try:
        cases = _load(ROOT / "tests" / "hydro" / "capytaine_cases.py", "capytaine_cases")
    except ImportError:
        print("(Capytaine not installed: skipped the 3D comparison)")
        return
    length = 2.0
    nd = np.linspace(1.5, 6.0, 10)
    w = nd * math.sqrt(G / length)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    print("\n| hull | ω√(L/g) | A33 strip / 3D | B33 strip / 3D |")
    print("|---|---|---|---|")
    for ax, name in zip(axes, ("box", "wigley")):
        if name == "box":
            cds = cases.box_barge(w, length=length, beam=0.2, draft=0.1, dofs=("Heave",))
            hull = Hull.prismatic(section="rectangle", beam=0.2, draft=0.1, length=length, n_stations=21)
            title = "box barge L/B = 10, B/T = 2"
        else:
            cds = cases.wigley(w, length=length, beam=0.2, draft=0.125, dofs=("Heave",))
            hull = Hull.wigley(length=length, beam=0.2, draft=0.125, n_stations=31)
            title = "Wigley L/B = 10, B/T = 1.6"
        theirs = from_capytaine(cds)
        ours = solve(hull, forward_speed=0.0, omega=w, dofs=("Heave", "Pitch"))
        sel = dict(influenced_dof="Heave", radiating_dof="Heave")
        vol = float(hull.particulars["displacement_volume"])
        norm_a, norm_b = RHO * vol, RHO * vol * math.sqrt(G / length)
        a_o, b_o = ours.added_mass.sel(**sel).values, ours.radiation_damping.sel(**sel).values
        a_c, b_c = theirs.added_mass.sel(**sel).values, theirs.radiation_damping.sel(**sel).values
        ax.plot(nd, a_c / norm_a, "k-", label="A33, Capytaine 3D")
        ax.plot(nd, a_o / norm_a, "ko", mfc="none", label="A33, seakeep strip (U = 0)")
        ax.plot(nd, b_c / norm_b, "b-", label="B33, Capytaine 3D")
        ax.plot(nd, b_o / norm_b, "bs", mfc="none", label="B33, seakeep strip (U = 0)")
        ax.axvspan(3.0, 5.0, color="0.92", zorder=0, label="band of the test (10 %)")
        ax.set_xlabel("ω√(L/g)")
        ax.set_ylabel("A33/(ρ∇),  B33/(ρ∇)·√(L/g)")
        ax.set_title(title)
        ax.legend(fontsize="x-small")
        for i in range(0, nd.size, 2):
            print(f"| {name} | {nd[i]:.1f} | {a_o[i] / a_c[i]:.3f} | {b_o[i] / b_c[i]:.3f} |")
    fig.savefig(FIG / "strip_vs_capytaine.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    FIG.mkdir(parents=True, exist_ok=True)
    semicircle_figure()
    irregular_figure()
    capytaine_figure()
