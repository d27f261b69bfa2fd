"""Journée's (1992) Wigley hulls I-IV: seakeep's strip theories against the published values.

Run from the repository root:

    python3 docs/scripts/journee_validation.py

Computes, with seakeep's Salvesen-Tuck-Faltinsen theory ("stf") and the ordinary strip method
("strip"), the heave and pitch added mass and damping of the four hulls at Fn = 0.2, 0.3, 0.4,
and for Wigley III the wave loads on the restrained hull and the heave and pitch RAOs in head
waves; compares them with Journée's measurements (Journée 1992, "Experiments and calculations on
four Wigley hullforms", Delft University of Technology, Ship Hydromechanics Laboratory, report
909), as quoted by the risingtideresearch/michell repository
(crates/michell-seakeeping/src/validation.rs and docs/seakeeping-findings.md); writes PNG
figures to docs/figures/journee_*.png and prints a markdown table of the comparison.

Nondimensional forms (Journée's): ω' = ω_e √(L/g); A33/(ρ∇), B33/(ρ∇)·√(L/g);
A55/(ρ∇L²), B55/(ρ∇L²)·√(L/g); |X3|/(C33 ζ), |X5|/(k C55 ζ); heave |z|/ζ; pitch θ/(k ζ).
Fresh water (ρ = 1000 kg/m³), g = 9.81 m/s², as in the tank.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.interpolate import CubicSpline  # noqa: E402

from seakeep.hydro import Hull, MassProperties, hydrostatics, rao, solve  # noqa: E402

RHO = 1000.0  # fresh water (Journée's tank)
G = 9.81
L = 3.0
N_STATIONS = 31
N_PANELS = 24
FROUDE = (0.2, 0.3, 0.4)
THEORIES = ("stf", "strip")
HEAD = math.pi  # beta = pi: head seas
ROMAN = ("I", "II", "III", "IV")
BEAM = {1: 0.3, 2: 0.6, 3: 0.3, 4: 0.6}
ALPHA = {1: 1, 2: 1, 3: 0, 4: 0}
SQ = math.sqrt(L / G)  # omega' = omega * SQ

FIGURES = Path(__file__).resolve().parents[1] / "figures"
SOURCE = (
    "Journée (1992), Delft report 909, as quoted by risingtideresearch/michell "
    "(crates/michell-seakeeping/src/validation.rs, docs/seakeeping-findings.md)"
)

# ---------------------------------------------------------------------------- reference values
# Wigley III, Fn 0.3, forced heave: omega' -> (A33/(rho V), B33/(rho V) sqrt(L/g))
REF_HEAVE_COEF = [
    (2.22, 0.707, 1.963),
    (2.78, 0.537, 1.994),
    (3.34, 0.465, 1.854),
    (3.88, 0.425, 1.706),
    (4.45, 0.421, 1.518),
]
# Wigley III, Fn 0.3, restrained hull in head waves: lambda/L -> (|X3|/(C33 zeta), |X5|/(k C55 zeta))
REF_EXCITATION = [(1.25, 0.345, 0.444), (1.5, 0.454, 0.546), (1.75, 0.515, 0.600), (2.0, 0.577, 0.658)]
# Wigley III heave RAO |z/zeta| in head waves: Fn -> [(lambda/L, value)]
REF_HEAVE_RAO = {
    0.2: [(1.25, 0.71), (1.5, 0.81), (2.0, 0.90)],
    0.3: [(1.25, 1.28), (1.384, 1.11), (1.5, 1.01), (2.0, 0.99)],
}

# curves
OMEGA_ND = np.linspace(1.5, 7.0, 56)  # omega' grid of the coefficient curves
LAMBDA_CURVE = np.linspace(0.6, 3.0, 49)  # lambda/L grid of the excitation and RAO curves
COLORS = {0.2: "tab:blue", 0.3: "tab:orange", 0.4: "tab:green"}
STYLE = {"stf": "-", "strip": "--"}
LABEL = {"stf": "STF", "strip": "strip"}


def speed(fn: float) -> float:
    return fn * math.sqrt(G * L)


def wave_omega_of(lam_over_l) -> np.ndarray:
    k = 2 * np.pi / (np.asarray(lam_over_l, dtype=float) * L)
    return np.sqrt(G * k)


def encounter(w0, fn):
    """Head seas, deep water: omega_e = omega + k U."""
    return w0 + w0 * w0 / G * speed(fn)


def radiation_grid(extra_nd=(), wave_omega=None, fn=0.0) -> np.ndarray:
    """Encounter-frequency grid [rad/s]: OMEGA_ND plus exact points ``extra_nd`` (omega'),
    extended to cover the encounter frequencies of ``wave_omega`` (rao does not extrapolate)."""
    nd = np.union1d(OMEGA_ND, np.asarray(extra_nd, dtype=float))
    if wave_omega is not None:
        we = encounter(np.asarray(wave_omega), fn) * SQ
        lo, hi = we.min() * 0.995, we.max() * 1.005
        nd = np.union1d(nd, [x for x in (lo, hi) if x < nd[0] or x > nd[-1]])
    return nd / SQ


def coef(ds, k, j, kind):
    return ds[kind].sel(influenced_dof=k, radiating_dof=j).values


def pct(a, b) -> str:
    return f"{100 * (a - b) / b:+.1f} %"


def solve_all(w0_all):
    """Solve every hull, Froude number and theory; (results, volume): datasets by (hull, fn, theory),
    displacement volumes by hull."""
    results = {}  # (hull, fn, theory) -> dataset
    volume = {}
    for n in (1, 2, 3, 4):
        hull = Hull.journee_wigley(n, n_stations=N_STATIONS)
        volume[n] = hydrostatics(hull, rho=RHO, g=G).displacement_volume
        for fn in FROUDE:
            waves = n == 3 and fn in REF_HEAVE_RAO
            extra = [p[0] for p in REF_HEAVE_COEF] if n == 3 and fn == 0.3 else ()
            omega = radiation_grid(extra, w0_all if waves else None, fn)
            for theory in THEORIES:
                kw = dict(wave_omega=w0_all, wave_direction=[HEAD]) if waves else {}
                results[n, fn, theory] = solve(
                    hull,
                    forward_speed=speed(fn),
                    omega=omega,
                    theory=theory,
                    rho=RHO,
                    g=G,
                    n_panels=N_PANELS,
                    **kw,
                )
    return results, volume


def coefficient_figures(results, volume) -> None:
    """The heave and pitch added mass and damping figures of the four hulls."""
    for n in (1, 2, 3, 4):
        fig, axs = plt.subplots(2, 2, figsize=(11, 8), sharex=True)
        v = volume[n]
        for fn in FROUDE:
            for th in THEORIES:
                ds = results[n, fn, th]
                wnd = ds["omega"].values * SQ
                sel = (wnd >= 1.5 - 1e-9) & (wnd <= 7 + 1e-9)
                kw = dict(color=COLORS[fn], ls=STYLE[th], label=f"Fn {fn}, {LABEL[th]}")
                axs[0, 0].plot(wnd[sel], coef(ds, "Heave", "Heave", "added_mass")[sel] / (RHO * v), **kw)
                axs[0, 1].plot(
                    wnd[sel], coef(ds, "Heave", "Heave", "radiation_damping")[sel] / (RHO * v) * SQ, **kw
                )
                axs[1, 0].plot(
                    wnd[sel], coef(ds, "Pitch", "Pitch", "added_mass")[sel] / (RHO * v * L * L), **kw
                )
                axs[1, 1].plot(
                    wnd[sel],
                    coef(ds, "Pitch", "Pitch", "radiation_damping")[sel] / (RHO * v * L * L) * SQ,
                    **kw,
                )
        if n == 3:
            wr = [p[0] for p in REF_HEAVE_COEF]
            axs[0, 0].plot(wr, [p[1] for p in REF_HEAVE_COEF], "ko", mfc="none", label="Journée, Fn 0.3")
            axs[0, 1].plot(wr, [p[2] for p in REF_HEAVE_COEF], "ko", mfc="none", label="Journée, Fn 0.3")
        for ax, yl in zip(
            axs.flat,
            (
                "A33 / (ρ∇)  [-]",
                "B33 / (ρ∇) · √(L/g)  [-]",
                "A55 / (ρ∇L²)  [-]",
                "B55 / (ρ∇L²) · √(L/g)  [-]",
            ),
        ):
            ax.set_ylabel(yl)
            ax.grid(alpha=0.3)
            ax.set_xlim(1.5, 7)
        for ax in axs[1]:
            ax.set_xlabel("ω_e √(L/g)  [-]")
        axs[0, 0].legend(fontsize=8, ncol=2)
        fig.suptitle(
            f"Journée Wigley {ROMAN[n - 1]} (L = 3 m, B = {BEAM[n]} m, T = 0.1875 m, α = {ALPHA[n]})\n"
            f"heave and pitch added mass and damping: seakeep STF (solid) and ordinary strip (dashed)"
        )
        cap = (
            f"{N_STATIONS} stations, {N_PANELS} panels per half-section, ρ = 1000 kg/m³. "
            "On these closed-ended hulls A33, B33 (both theories) and the strip method's B55 do not depend "
            "on speed, and A55 is the same in both theories: those curves lie on top of each other."
        )
        if n == 3:
            cap += f" Points: {SOURCE}."
        fig.text(0.5, 0.01, cap, ha="center", fontsize=8, wrap=True)
        fig.tight_layout(rect=(0, 0.03, 1, 0.96))
        fig.savefig(FIGURES / f"journee_wigley{n}_coefficients.png", dpi=110)
        plt.close(fig)


def wigley3_figure(results, raos, x3, x5, lam_of_w0, k_all, v3, c33, c55) -> None:
    """Wigley III, Fn 0.3, with the reference points."""
    fig, axs = plt.subplots(2, 3, figsize=(15, 8.5))
    for th in THEORIES:
        ds = results[3, 0.3, th]
        wnd = ds["omega"].values * SQ
        sel = (wnd >= 1.5 - 1e-9) & (wnd <= 7 + 1e-9)
        kw = dict(color="k" if th == "stf" else "tab:red", ls=STYLE[th], label=f"seakeep {LABEL[th]}")
        axs[0, 0].plot(wnd[sel], coef(ds, "Heave", "Heave", "added_mass")[sel] / (RHO * v3), **kw)
        axs[0, 1].plot(wnd[sel], coef(ds, "Heave", "Heave", "radiation_damping")[sel] / (RHO * v3) * SQ, **kw)
    pts = dict(marker="o", ls="none", mfc="none", color="tab:blue", ms=7, label="Journée (1992)")
    axs[0, 0].plot([p[0] for p in REF_HEAVE_COEF], [p[1] for p in REF_HEAVE_COEF], **pts)
    axs[0, 1].plot([p[0] for p in REF_HEAVE_COEF], [p[2] for p in REF_HEAVE_COEF], **pts)
    axs[0, 0].set(
        xlabel="ω_e √(L/g)  [-]", ylabel="A33 / (ρ∇)  [-]", title="heave added mass, Fn 0.3", xlim=(1.5, 7)
    )
    axs[0, 1].set(
        xlabel="ω_e √(L/g)  [-]",
        ylabel="B33 / (ρ∇) · √(L/g)  [-]",
        title="heave damping, Fn 0.3",
        xlim=(1.5, 7),
    )
    axs[0, 2].plot(lam_of_w0, x3["stf"], "k-", label="seakeep |X3|/(C33 ζ)")
    axs[0, 2].plot(lam_of_w0, x5["stf"], "k-.", label="seakeep |X5|/(k C55 ζ)")
    axs[0, 2].plot(
        [p[0] for p in REF_EXCITATION],
        [p[1] for p in REF_EXCITATION],
        "o",
        mfc="none",
        color="tab:blue",
        ms=7,
        label="Journée |X3|/(C33 ζ)",
    )
    axs[0, 2].plot(
        [p[0] for p in REF_EXCITATION],
        [p[2] for p in REF_EXCITATION],
        "s",
        mfc="none",
        color="tab:purple",
        ms=7,
        label="Journée |X5|/(k C55 ζ)",
    )
    axs[0, 2].set(
        xlabel="λ / L  [-]",
        ylabel="wave load  [-]",
        title="restrained hull, head waves, Fn 0.3\n(STF excitation, used by both theories)",
    )
    for fn in REF_HEAVE_RAO:
        for th in THEORIES:
            r = raos[fn, th]
            kw = dict(color=COLORS[fn], ls=STYLE[th], label=f"Fn {fn}, seakeep {LABEL[th]}")
            axs[1, 0].plot(lam_of_w0, np.abs(r.sel(dof="Heave").values), **kw)
            axs[1, 1].plot(lam_of_w0, np.abs(r.sel(dof="Pitch").values) / k_all, **kw)
        axs[1, 0].plot(
            [p[0] for p in REF_HEAVE_RAO[fn]],
            [p[1] for p in REF_HEAVE_RAO[fn]],
            "o",
            ls="none",
            color=COLORS[fn],
            mec="k",
            ms=7,
            label=f"Fn {fn}, Journée (1992)",
        )
    axs[1, 0].set(xlabel="λ / L  [-]", ylabel="|z| / ζ  [-]", title="heave RAO, head waves")
    axs[1, 1].set(
        xlabel="λ / L  [-]", ylabel="θ / (k ζ)  [-]", title="pitch RAO, head waves (no reference values)"
    )
    for ax in axs.flat[:5]:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axs[1, 2].axis("off")
    axs[1, 2].text(
        0.0,
        0.95,
        "\n".join(
            [
                "Wigley III: L = 3 m, B = 0.3 m, T = 0.1875 m,",
                f"∇ = {v3:.4f} m³, ρ = 1000 kg/m³ (fresh water).",
                f"{N_STATIONS} stations, {N_PANELS} panels per half-section.",
                "",
                f"C33 = ρ g A_wp = {c33:.0f} N/m;",
                f"C55 = {c55:.0f} N m/rad = ρ g (∫x² dA + ∇ z_B)",
                "(seakeep's hydrostatic_stiffness).",
                "",
                "RAO mass properties (assumed):",
                "m = ρ∇, G above B, z_G = 0 (waterplane),",
                "k_yy = 0.25 L (the report's), k_xx = 0.35 B.",
                "Pitch θ positive bow down; k = 2π/λ.",
            ]
        ),
        va="top",
        fontsize=9,
        transform=axs[1, 2].transAxes,
    )
    fig.suptitle(
        "Journée Wigley III: seakeep STF (solid) and ordinary strip (dashed) against Journée's measurements"
    )
    fig.text(0.5, 0.01, f"Points: {SOURCE}.", ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.03, 1, 0.96))
    fig.savefig(FIGURES / "journee_wigley3_fn03.png", dpi=110)
    plt.close(fig)


def main() -> None:
    t0 = time.perf_counter()
    FIGURES.mkdir(parents=True, exist_ok=True)
    # lambda/L grid of Wigley III's waves: the curve plus every reference point exactly
    lam_ref = sorted({p[0] for p in REF_EXCITATION} | {p[0] for pts in REF_HEAVE_RAO.values() for p in pts})
    lam_all = np.union1d(LAMBDA_CURVE, lam_ref)
    w0_all = np.sort(wave_omega_of(lam_all))  # increasing omega = decreasing lambda
    lam_of_w0 = 2 * np.pi * G / (w0_all**2) / L

    results, volume = solve_all(w0_all)
    t_solve = time.perf_counter() - t0

    # ------------------------------------------------------------ Wigley III mass properties
    hull3 = Hull.journee_wigley(3, n_stations=N_STATIONS)
    hs3 = hydrostatics(hull3, rho=RHO, g=G)
    v3 = hs3.displacement_volume
    mp = MassProperties(
        mass=RHO * v3,
        center_of_gravity=(hs3.center_of_buoyancy[0], 0.0, 0.0),
        radii_of_gyration=(0.35 * BEAM[3], 0.25 * L, 0.25 * L),
    )
    ds3 = results[3, 0.3, "stf"]
    c33 = float(ds3["hydrostatic_stiffness"].sel(influenced_dof="Heave", radiating_dof="Heave"))
    c55 = float(ds3["hydrostatic_stiffness"].sel(influenced_dof="Pitch", radiating_dof="Pitch"))
    c55_wp = RHO * G * hs3.waterplane_inertia_longitudinal

    # RAOs (head seas) and excitation of Wigley III
    raos = {
        (fn, th): rao(results[3, fn, th], mp).sel(wave_direction=HEAD)
        for fn in REF_HEAVE_RAO
        for th in THEORIES
    }
    k_all = w0_all**2 / G
    exc = {th: results[3, 0.3, th]["excitation_force"].sel(wave_direction=HEAD) for th in THEORIES}
    x3 = {th: np.abs(exc[th].sel(influenced_dof="Heave").values) / c33 for th in THEORIES}
    x5 = {th: np.abs(exc[th].sel(influenced_dof="Pitch").values) / (k_all * c55) for th in THEORIES}

    def at_lambda(arr, lam):
        i = int(np.argmin(np.abs(lam_of_w0 - lam)))
        assert abs(lam_of_w0[i] - lam) < 1e-9
        return float(arr[i])

    def at_omega(ds, kind, wnd):
        i = int(np.argmin(np.abs(ds["omega"].values * SQ - wnd)))
        assert abs(ds["omega"].values[i] * SQ - wnd) < 1e-9
        return float(coef(ds, "Heave", "Heave", kind)[i])

    # ------------------------------------------------------------------------ the table
    rows = []
    for wnd, a_ref, b_ref in REF_HEAVE_COEF:
        vals = {}
        for th in THEORIES:
            ds = results[3, 0.3, th]
            vals[th] = (
                at_omega(ds, "added_mass", wnd) / (RHO * v3),
                at_omega(ds, "radiation_damping", wnd) / (RHO * v3) * SQ,
            )
        rows.append(("A33/(ρ∇)", f"ω' = {wnd}", a_ref, vals["stf"][0], vals["strip"][0]))
        rows.append(("B33/(ρ∇)·√(L/g)", f"ω' = {wnd}", b_ref, vals["stf"][1], vals["strip"][1]))
    for lam, x3_ref, x5_ref in REF_EXCITATION:
        rows.append(
            (
                "\\|X3\\|/(C33 ζ)",
                f"λ/L = {lam}",
                x3_ref,
                at_lambda(x3["stf"], lam),
                at_lambda(x3["strip"], lam),
            )
        )
        rows.append(
            (
                "\\|X5\\|/(k C55 ζ)",
                f"λ/L = {lam}",
                x5_ref,
                at_lambda(x5["stf"], lam),
                at_lambda(x5["strip"], lam),
            )
        )
    for fn, pts in REF_HEAVE_RAO.items():
        for lam, z_ref in pts:
            zs = [at_lambda(np.abs(raos[fn, th].sel(dof="Heave").values), lam) for th in THEORIES]
            rows.append((f"heave \\|z\\|/ζ, Fn {fn}", f"λ/L = {lam}", z_ref, zs[0], zs[1]))

    print("## Journée (1992) Wigley III: seakeep against the measurements\n")
    print(f"Reference values: {SOURCE}.\n")
    print(
        "Coefficients and wave loads at Fn 0.3; ω' = ω_e √(L/g). The wave loads of both theories are "
        "seakeep's STF excitation (the strip option changes the radiation terms only).\n"
    )
    print("| quantity | point | Journée | seakeep STF | STF diff. | seakeep strip | strip diff. |")
    print("|---|---|---|---|---|---|---|")
    for q, p, ref, s, o in rows:
        print(f"| {q} | {p} | {ref:.3f} | {s:.3f} | {pct(s, ref)} | {o:.3f} | {pct(o, ref)} |")
    print()
    print(
        f"Wigley III ({N_STATIONS} stations, {N_PANELS} panels per half-section): ∇ = {v3:.5f} m³, "
        f"mass ρ∇ = {mp.mass:.2f} kg, C33 = ρ g A_wp = {c33:.1f} N/m, "
        f"C55 = {c55:.1f} N m/rad (the dataset's hydrostatic_stiffness: ρ g (∫x² dA + ∇ z_B), "
        f"= the full C55 with z_G = 0; ρ g ∫x² dA alone = {c55_wp:.1f}, {pct(c55_wp, c55)})."
    )
    # sensitivity to the unknown KG: G at the centre of buoyancy instead of the waterplane
    mp_b = MassProperties(
        mass=mp.mass,
        center_of_gravity=(mp.center_of_gravity[0], 0.0, hs3.center_of_buoyancy[2]),
        radii_of_gyration=mp.radii_of_gyration,
    )
    dz = 0.0
    for fn, pts_ in REF_HEAVE_RAO.items():
        r_b = rao(results[3, fn, "stf"], mp_b).sel(wave_direction=HEAD)
        for lam, _ in pts_:
            a = at_lambda(np.abs(raos[fn, "stf"].sel(dof="Heave").values), lam)
            b = at_lambda(np.abs(r_b.sel(dof="Heave").values), lam)
            dz = max(dz, abs(b - a) / a)
    print(
        f"RAO mass properties (assumed; KG is not in the quoted material): m = ρ∇, G above B "
        f"(x_G = {abs(mp.center_of_gravity[0]):.3f} m), z_G = 0 (in the waterplane), "
        f"k_xx = 0.35 B = {0.35 * BEAM[3]:.3f} m, k_yy = k_zz = 0.25 L = {0.25 * L:.2f} m "
        "(k_yy is the report's value). "
        f"KG only enters through −m g z_G in C55 ({100 * mp.mass * G * 0.1875 / c55:.1f} % of C55 "
        f"per T of height): with G at B instead (z_G = {hs3.center_of_buoyancy[2]:.4f} m) "
        f"the STF heave RAO at the reference points changes by at most {100 * dz:.2f} %."
    )

    x5_wp = {lam: at_lambda(x5["stf"], lam) * c55 / c55_wp for lam, _, _ in REF_EXCITATION}
    print(
        "|X5|/(k ρg∫x²dA ζ) (waterplane-only C55), STF: "
        + ", ".join(
            f"λ/L {lam}: {v:.3f} ({pct(v, ref)})" for (lam, _, ref), v in zip(REF_EXCITATION, x5_wp.values())
        )
    )
    for fn in (0.3,):  # at Fn 0.2 the heave RAO has no peak in lambda/L 0.6-3
        i = int(np.argmax(np.abs(raos[fn, "stf"].sel(dof="Heave").values)))
        print(
            f"STF heave RAO peak, Fn {fn}: {abs(complex(raos[fn, 'stf'].sel(dof='Heave').values[i])):.3f} at "
            f"λ/L = {lam_of_w0[i]:.3f} (ω' = {encounter(w0_all[i], fn) * SQ:.2f}) on the λ/L grid"
        )
    b55 = []
    for fn in FROUDE:
        for th in THEORIES:
            ds = results[3, fn, th]
            b = CubicSpline(ds["omega"].values * SQ, coef(ds, "Pitch", "Pitch", "radiation_damping"))(2.22)
            b55.append(f"Fn {fn} {th} {b / (RHO * v3 * L * L) * SQ:.3f}")
    print("Wigley III B55/(ρ∇L²)·√(L/g) at ω' = 2.22 (spline): " + ", ".join(b55))

    # sanity: long-wave limits (heave -> 1, pitch theta/(k zeta) -> 1 with phase -90 deg, bow down)
    i_long = int(np.argmax(lam_of_w0))
    for (fn, th), r in raos.items():
        z = complex(r.sel(dof="Heave").values[i_long])
        p = complex(r.sel(dof="Pitch").values[i_long]) / k_all[i_long]
        print(
            f"check λ/L = {lam_of_w0[i_long]:.2f}, Fn {fn}, {th}: "
            f"heave {abs(z):.3f} ∠{np.degrees(np.angle(z)):+.0f}°, "
            f"pitch θ/(kζ) {abs(p):.3f} ∠{np.degrees(np.angle(p)):+.0f}°"
        )

    # ------------------------------------------------------------------------ figures
    coefficient_figures(results, volume)
    wigley3_figure(results, raos, x3, x5, lam_of_w0, k_all, v3, c33, c55)

    names = [f"journee_wigley{n}_coefficients.png" for n in (1, 2, 3, 4)] + ["journee_wigley3_fn03.png"]
    print(f"\nfigures in {FIGURES}: {', '.join(names)}")
    print(f"runtime: {time.perf_counter() - t0:.1f} s ({t_solve:.1f} s in solve)")


if __name__ == "__main__":
    main()
