"""Figures and tables of docs/validation.md §4 (linear 2.5D theory).

Run from the repository root: ``python3 docs/scripts/twofive_validation.py [radiation|steady|plate]``
(a few minutes for all). Writes docs/figures/twofive_sections_fn*.png (sectional heave added mass and
damping of the default vessel at ω√(L/g) = 2.26, 4.97, 6.77, 2.5D linear beside STF: the linear-theory
curves of the seed's Fig. 6, with the paper's axes: X = −L/2 at the bow) and prints the
convergence table under halving of the panels and the marching step.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seakeep.hydro import Hull, solve  # noqa: E402
from seakeep.hydro.twofive.grid import MarchSettings  # noqa: E402
from seakeep.hydro.twofive.radiation import march_radiation, radiation_coefficients  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
FIG = ROOT / "docs" / "figures"
G, RHO = 9.81, 1025.0
ND = (2.26, 4.97, 6.77)


def sections_figure(fn: float):
    hull = Hull.default(n_stations=41)
    length = hull.length
    u = fn * math.sqrt(G * length)
    w = np.array(ND) * math.sqrt(G / length)
    res = {
        t: solve(hull, forward_speed=u, omega=w, theory=t, keep_sections=True, dofs=("Heave", "Pitch"))
        for t in ("2.5d-linear", "stf")
    }
    x_mid = 0.5 * (hull.x[0] + hull.x[-1])
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5), layout="constrained", sharex=True)
    for j, nd in enumerate(ND):
        for t, style in (("2.5d-linear", "k-s"), ("stf", "b--o")):
            ds = res[t]
            xp = (x_mid - ds.x.values) / length  # the paper's X/L, -1/2 at the bow
            a = ds.section_added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values[:, j]
            b = ds.section_radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values[:, j]
            lab = "linear 2.5D" if t != "stf" else "STF strip theory"
            axes[0, j].plot(xp, a / (RHO * hull.beam**2), style, ms=3, lw=1, label=lab)
            axes[1, j].plot(xp, b / (RHO * hull.beam**2 * w[j]), style, ms=3, lw=1, label=lab)
        axes[0, j].set_title(f"ω√(L/g) = {nd}")
        axes[1, j].set_xlabel("X/L (−1/2 at the bow)")
    axes[0, 0].set_ylabel("a33 / (ρB²)")
    axes[1, 0].set_ylabel("b33 / (ρωB²)")
    axes[0, 0].legend(fontsize="small")
    fig.suptitle(f"default vessel, Fn = {fn}: sectional heave added mass and damping (pressure per metre)")
    fig.savefig(FIG / f"twofive_sections_fn{str(fn).replace('.', '')}.png", dpi=110)
    plt.close(fig)
    for t in ("2.5d-linear", "stf"):
        ds = res[t]
        a = ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
        b = ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
        vol = hull.particulars["displacement_volume"]
        print(
            f"| {fn} | {t} | "
            + " | ".join(
                f"{ai / (RHO * vol):.3f} / {bi / (RHO * vol) * math.sqrt(length / G):.3f}"
                for ai, bi in zip(a, b)
            )
            + " |"
        )


def convergence_table():
    hull = Hull.default(n_stations=41)
    u = 1.14 * math.sqrt(G * hull.length)
    w = np.array(ND) * math.sqrt(G / hull.length)
    print("\n| n_body | steps | A33 | B33 | A55 | B55 (at ω√(L/g) = 4.97) |")
    print("|---|---|---|---|---|---|")
    base = None
    for n in (12, 24, 48, 96):  # the default step follows the first surface panel, ~ B/(2 n_body)
        r = march_radiation(hull, w, forward_speed=u, settings=MarchSettings(n_body=n))
        dx = r.x.size - 1
        rc = radiation_coefficients(r, dofs=("Heave", "Pitch"))
        am, bm = rc.added_mass, rc.radiation_damping
        vals = (am[1, 0, 0], bm[1, 0, 0], am[1, 1, 1], bm[1, 1, 1])
        print(f"| {n} | {dx} | " + " | ".join(f"{v:.4g}" for v in vals) + " |")
        base = vals
    return base


def resistance_figure():
    """Wave resistance against Fn 0.4 … 2: the marched 2.5D steady flow, its thin-hull closed form
    and Michell's integral, for a parabolic strut and the Wigley hull."""
    from seakeep.hydro import michell_resistance, slender_body_resistance, solve_steady
    from seakeep.hydro.michell import wetted_surface

    fns = np.array([0.4, 0.5, 0.6, 0.7, 0.85, 1.0, 1.25, 1.5, 1.75, 2.0])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), layout="constrained")
    print("\n| hull | Fn | 2.5D / Michell | slender / Michell |")
    print("|---|---|---|---|")
    for ax, (name, hull) in zip(
        axes,
        (
            ("strut L/B = 25, B/T = 0.16", Hull.wigley(length=1.0, beam=0.04, draft=0.25, n_stations=81)),
            ("Wigley L/B = 10, B/T = 1.6", Hull.wigley(length=1.0, beam=0.1, draft=0.0625, n_stations=81)),
        ),
    ):
        s_area = wetted_surface(hull)
        rows = []
        for fn in fns:
            u = fn * math.sqrt(G)
            q = 0.5 * 1000.0 * u * u * s_area
            rows.append(
                (
                    solve_steady(hull, forward_speed=u, rho=1000.0).wave_resistance / q,
                    slender_body_resistance(hull, u, rho=1000.0) / q,
                    michell_resistance(hull, u, rho=1000.0) / q,
                )
            )
        r = np.array(rows) * 1e3
        ax.plot(fns, r[:, 2], "k-", label="Michell (thin ship)")
        ax.plot(fns, r[:, 1], "b--", label="slender-body integral (2.5D thin limit)")
        ax.plot(fns, r[:, 0], "rs", mfc="none", label="marched linear 2.5D")
        ax.set_xlabel("Fn")
        ax.set_ylabel("10³ C_w = R/(½ρU²S)")
        ax.set_title(name)
        ax.legend(fontsize="small")
        for fn, (a, b, c) in zip(fns, r):
            if fn in (0.4, 0.7, 1.0, 2.0):
                print(f"| {name.split()[0]} | {fn} | {a / c:.3f} | {b / c:.3f} |")
    fig.savefig(FIG / "twofive_resistance.png", dpi=110)
    plt.close(fig)


def steady_default_figure():
    """The default vessel's steady flow at Fn = 1.14 with the seed's trim of 1.62° (stern down),
    linear theory: wave profile along the hull (Fig. 4) and vertical force per length (Fig. 5)."""
    from seakeep.hydro import solve_steady

    hull = Hull.default(n_stations=41)
    u = 1.14 * math.sqrt(G * hull.length)
    flow = solve_steady(hull, forward_speed=u, pitch=-math.radians(1.62), rho=1000.0)
    x_mid = 0.5 * (hull.x[0] + hull.x[-1])
    xp = (x_mid - flow.x) / hull.length
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), layout="constrained")
    axes[0].plot(xp, flow.wave_profile[1] / hull.draft, "k-s", ms=3)
    axes[0].set_ylabel("ζ / T at the hull")
    axes[0].set_title("steady wave profile (linear 2.5D), cf. the seed's Fig. 4")
    axes[1].plot(xp, flow.vertical_force_per_length[1] / (1000.0 * G * hull.beam * hull.draft), "k-s", ms=3)
    axes[1].set_ylabel("F3 per length / (ρ g B T)")
    axes[1].set_title("steady vertical force (dynamic), cf. Fig. 5")
    for ax in axes:
        ax.set_xlabel("X/L (−1/2 at the bow)")
        ax.axhline(0, color="0.7", lw=0.8)
    fig.suptitle("default vessel, Fn = 1.14, trim 1.62° stern down")
    fig.savefig(FIG / "twofive_steady_default.png", dpi=110)
    plt.close(fig)
    print(
        "\ndefault vessel Fn 1.14, trim 1.62 deg: "
        f"max wave elevation {flow.wave_profile[1].max() / hull.draft:.2f} T "
        f"(measured about 0.7 T, seed Fig. 4), F3 = {flow.vertical_force:.3g} N, "
        f"M5 = {flow.pitch_moment:.3g} N m, R_w = {flow.wave_resistance:.3g} N"
    )


def vprism_figure():
    """The V-prisms of tests/data at 4° trim and g → 0 against the self-similar wedge entry
    (tests/oracles/rhombus.py): f3 / (ρ V² h C(β)) along the hull, and the same with the pressure
    of the flux rate alone (the formulation before issue 16), which vanishes with g."""
    import sys

    from seakeep.hydro import solve_steady

    sys.path.insert(0, str(ROOT / "tests" / "oracles"))
    from rhombus import wedge_force_coefficient

    tau, u = math.radians(4.0), 10.0
    v = u * math.tan(tau)
    fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
    print("\n| deadrise | C(β) oracle | C tan²β/π | f3 / oracle where h ≥ h_transom / 2 (min … max) |")
    print("|---|---|---|---|")
    for beta, mk in ((10, "o"), (20, "s"), (30, "^")):
        hull = Hull.from_file(ROOT / "tests" / "data" / f"vprism_{beta}.toml")
        flow = solve_steady(
            hull,
            forward_speed=u,
            pitch=-tau,
            g=0.01,
            rho=1000.0,
            settings=MarchSettings(fs_width=8.0, fs_panel_max=0.05),
        )
        x, f3 = flow.vertical_force_per_length
        keep = x < 0.8 - 1e-9
        x, f3 = x[keep], f3[keep]
        depth = (0.8 - x) * math.tan(tau)
        c = wedge_force_coefficient(math.radians(beta))[0]
        r = f3 / (1000.0 * v * v * depth * c)
        ax.plot(x, r, "-" + mk, ms=3, label=f"β = {beta}°")
        clear = (depth >= 0.5 * depth.max()) & (x > x.min() + 0.02)
        print(
            f"| {beta}° | {c:.4f} | {c * math.tan(math.radians(beta)) ** 2 / math.pi:.4f} | "
            f"{r[clear].min():.4f} … {r[clear].max():.4f} |"
        )
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.set_ylim(0.95, 1.3)
    ax.set_xlabel("x [m] (keel leaves the water at x = 0.8 m; transom at −1 m)")
    ax.set_ylabel("f3 / (ρ V² h C(β))")
    ax.set_title("V-prism, 4° trim, g → 0: f3 over the self-similar wedge entry")
    ax.legend()
    fig.savefig(FIG / "twofive_vprism.png", dpi=110)
    plt.close(fig)


def steady_convergence_table():
    """The trimmed default vessel's F3, M5, R_w over stations, body panels and step, and the Wigley
    (B/L 0.1) resistance over panels at Fn 1, 1.5, 2."""
    from seakeep.hydro import slender_body_resistance, solve_steady

    hull0 = Hull.default(n_stations=41)
    u = 1.14 * math.sqrt(G * hull0.length)
    print("\n| stations | n_body | dx | F3 [N] | M5 [N m] | R_w [N] | max ζ / T | max / median |f3| |")
    print("|---|---|---|---|---|---|---|---|")
    for nst, nb, dx in ((41, 24, None), (81, 24, None), (161, 24, None), (81, 48, None), (81, 24, 0.005)):
        hull = Hull.default(n_stations=nst)
        f = solve_steady(
            hull,
            forward_speed=u,
            pitch=-math.radians(1.62),
            rho=1000.0,
            settings=MarchSettings(n_body=nb, dx=dx),
        )
        f3 = f.vertical_force_per_length[1]
        print(
            f"| {nst} | {nb} | {dx or 'default'} | {f.vertical_force:.2f} | {f.pitch_moment:.2f} | "
            f"{f.wave_resistance:.3f} | {f.wave_profile[1].max() / hull.draft:.3f} | "
            f"{np.abs(f3).max() / np.median(np.abs(f3)):.1f} |"
        )
    print("\n| Wigley B/L 0.1, B/T 1.6: R_w / slender | Fn 1 | Fn 1.5 | Fn 2 |")
    print("|---|---|---|---|")
    wig = Hull.wigley(length=1.0, beam=0.1, draft=0.0625, n_stations=81)
    for nb in (24, 48):
        cells = []
        for fn in (1.0, 1.5, 2.0):
            uu = fn * math.sqrt(G)
            steady = solve_steady(wig, forward_speed=uu, rho=1000.0, settings=MarchSettings(n_body=nb))
            rw = steady.wave_resistance
            cells.append(f"{rw / slender_body_resistance(wig, uu, rho=1000.0):.3f}")
        print(f"| n_body {nb} | " + " | ".join(cells) + " |")


def chapman_plate_figure():
    """Chapman's plate (L/T = 10) in sway and yaw over frequency at three Froude numbers, with the
    slender-wing limits of U → ∞ (m = 2ρT²/π): A22 → mL, B22 → Um, A66 → mL³/12 + U²mL/(2ω²);
    and a convergence table under halving of the panels and the step."""
    length, draft = 1.0, 0.1
    hull = Hull.flat_plate(length=length, draft=draft)
    m = 2 * RHO * draft**2 / math.pi
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), layout="constrained", sharex=True)
    nd = np.linspace(1.0, 12.0, 23)
    for fn, style in ((0.4, "b-o"), (0.8, "g-s"), (1.6, "k-^")):
        u = fn * math.sqrt(G * length)
        w = nd * math.sqrt(G / length)
        ok = w * u / G > 0.25
        res = march_radiation(hull, w[ok], forward_speed=u)
        rc = radiation_coefficients(res, dofs=("Sway", "Yaw"))
        am, bm = rc.added_mass, rc.radiation_damping
        x = nd[ok]
        axes[0, 0].plot(x, am[:, 0, 0] / (m * length), style, ms=3, lw=1, label=f"Fn = {fn}")
        axes[0, 1].plot(x, bm[:, 0, 0] / (u * m), style, ms=3, lw=1, label=f"Fn = {fn}")
        a66 = am[:, 1, 1] - u**2 * m * length / (2 * w[ok] ** 2)
        axes[1, 0].plot(x, a66 / (m * length**3 / 12), style, ms=3, lw=1, label=f"Fn = {fn}")
        axes[1, 1].plot(x, bm[:, 1, 1] / (u * m * length**2 / 4), style, ms=3, lw=1, label=f"Fn = {fn}")
    for ax, lab in zip(
        axes.flat, ("A22 / (m L)", "B22 / (U m)", "(A66 − U²mL/(2ω²)) / (m L³/12)", "B66 / (U m L²/4)")
    ):
        ax.axhline(1.0, color="r", lw=0.8, ls=":", label="U → ∞ (slender wing)")
        ax.set_ylabel(lab)
    for ax in axes[1]:
        ax.set_xlabel("ω √(L/g)")
    axes[0, 0].legend(fontsize="small")
    fig.suptitle(
        "Chapman's surface-piercing plate, T/L = 0.1, linear 2.5D (τ = ωU/g > 1/4 shown); m = 2ρT²/π"
    )
    fig.savefig(FIG / "twofive_chapman_plate.png", dpi=110)
    plt.close(fig)
    u = 0.8 * math.sqrt(G * length)
    w = np.array([4.0, 8.0]) * math.sqrt(G / length)
    print(
        "\n| n_body | steps | A22/(mL) | B22/(Um) | A66/(mL³/12) | B66/(UmL²/4) |  (Fn 0.8, ω√(L/g) = 4 / 8)"
    )
    print("|---|---|---|---|---|---|")
    for n, dx in ((12, None), (24, None), (48, None), (24, 0.5 / 120), (24, 0.25 / 120)):
        res = march_radiation(hull, w, forward_speed=u, settings=MarchSettings(n_body=n, dx=dx))
        rc = radiation_coefficients(res, dofs=("Sway", "Yaw"))
        am, bm = rc.added_mass, rc.radiation_damping
        cells = [
            " / ".join(f"{v:.4f}" for v in vals)
            for vals in (
                am[:, 0, 0] / (m * length),
                bm[:, 0, 0] / (u * m),
                am[:, 1, 1] / (m * length**3 / 12),
                bm[:, 1, 1] / (u * m * length**2 / 4),
            )
        ]
        print(f"| {n} | {res.x.size - 1} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    import sys

    FIG.mkdir(parents=True, exist_ok=True)
    only = set(sys.argv[1:])  # e.g. "steady": the steady-flow figures and tables only
    if not only or "radiation" in only:
        print("| Fn | theory | A33/(ρ∇) / B33/(ρ∇)·√(L/g) at ω√(L/g) = 2.26, 4.97, 6.77 |")
        print("|---|---|---|")
        for fn in (0.57, 1.14):
            sections_figure(fn)
        convergence_table()
    if not only or "steady" in only:
        resistance_figure()
        steady_default_figure()
        vprism_figure()
        steady_convergence_table()
    if not only or "plate" in only:
        chapman_plate_figure()
