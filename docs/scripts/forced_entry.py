"""Forced heave and pitch of the default vessel in the nonlinear 2D+t march, beside the linear 2.5D
theory (issue 18; seakeep.hydro.twofive.forced).

The seed's case (Faltinsen & Zhao 1991, Fig. 6): Keuning's model (L = 2 m), Fn 1.14, trim 1.62°
stern down, ω √(L/g) = 2.26, 4.97, 6.77. Each frequency, mode and amplitude is a march of four
cross-planes (:func:`~seakeep.hydro.twofive.forced.march_forced`); the tasks run in ``--jobs``
processes. Prints the table of A and B (the forced march's A holds −C_dyn/ω², the steady flow's
restoring; the hydrostatic ρ g A_wp is in neither), the static C_dyn from steady marches at
displaced attitudes for comparison, and the timings; writes docs/figures/forced_entry.png with
the sectional a33(x), b33(x) beside the linear theory's.

The linear theory of ``solve`` takes the hull at its calm waterline (no trim): it is the level
hull's, the forced march the trimmed one's.

    python3 docs/scripts/forced_entry.py [--jobs 2] [--stations 21]
"""

from __future__ import annotations

import argparse
import math
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from scipy.integrate import simpson

from seakeep.hydro import Hull, solve
from seakeep.hydro.twofive.forced import MODES, ForcedMotion, march_forced
from seakeep.hydro.twofive.nonlinear import march_nonlinear

ROOT = Path(__file__).resolve().parents[2]
G, RHO, FN, TRIM = 9.81, 1025.0, 1.14, math.radians(1.62)
OMEGA_ND = (2.26, 4.97, 6.77)
#: (heave [m per draft T], pitch [deg]) amplitudes, two each
AMPLITUDES = ((0.025, 0.25), (0.05, 0.5))


def _task(args):
    wn, mode, k, stations = args
    hull = Hull.default()
    u, w = FN * math.sqrt(G * hull.length), wn * math.sqrt(G / hull.length)
    a = AMPLITUDES[k][0] * hull.draft if mode == "Heave" else math.radians(AMPLITUDES[k][1])
    t = time.perf_counter()
    m = march_forced(
        hull, ForcedMotion(mode, a, w), forward_speed=u, pitch=-TRIM, rho=RHO, g=G, n_stations=stations
    )
    return args, m, time.perf_counter() - t


def _static_stiffness(hull, u, stations):
    """C_dyn = −∂(F3, M5)/∂(η3, η5) of the nonlinear steady flow by central differences."""

    def forces(heave, pitch):
        m = march_nonlinear(
            hull, forward_speed=u, heave=heave, pitch=-TRIM + pitch, rho=RHO, g=G, n_stations=stations
        )
        o = np.argsort(m.x)
        x, f = m.x[o], np.array([m.solutions[i].vertical_force for i in o])
        return np.array([simpson(f, x=x), simpson(-x * f, x=x)])

    d3, d5 = 0.05 * hull.draft, math.radians(0.25)
    c3 = -(forces(d3, 0.0) - forces(-d3, 0.0)) / (2 * d3)
    c5 = -(forces(0.0, d5) - forces(0.0, -d5)) / (2 * d5)
    return np.stack([c3, c5], axis=1)  # rows F3, M5; columns heave, pitch


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--stations", type=int, default=21)
    args = ap.parse_args()
    hull = Hull.default()
    u = FN * math.sqrt(G * hull.length)
    ws = np.array(OMEGA_ND) * math.sqrt(G / hull.length)
    t0 = time.perf_counter()
    ds = solve(
        hull, theory="2.5d-linear", forward_speed=u, omega=ws, dofs=MODES, keep_sections=True, rho=RHO, g=G
    )
    print(f"linear 2.5D (level hull): {time.perf_counter() - t0:.1f} s")
    t0 = time.perf_counter()
    c_dyn = _static_stiffness(hull, u, args.stations)
    dt = time.perf_counter() - t0
    print(f"static C_dyn, rows F3, M5, columns heave, pitch ({dt:.1f} s): {c_dyn.round(1).tolist()}")
    tasks = [(wn, mode, k, args.stations) for wn in OMEGA_ND for mode in MODES for k in range(2)]
    runs = {}
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        for key, m, dt in pool.map(_task, tasks):
            runs[key[:3]] = m
            print(f"  ω√(L/g) {key[0]:.2f} {key[1]:5s} amplitude {key[2]}: {dt:6.1f} s", flush=True)
    print(f"forced marches: {time.perf_counter() - t0:.1f} s wall, {args.jobs} jobs")
    _table(runs, ds, ws, c_dyn)
    _plot(runs, ds, ws, hull)


def _impedance(runs, wn, k):
    ms = [runs[(wn, mode, k)] for mode in MODES]
    eta = np.array([m.motion.phasor for m in ms])
    f = np.array([[m.heave_force for m in ms], [m.pitch_moment for m in ms]])
    return -f / eta[None, :]


def _table(runs, ds, ws, c_dyn):
    names = [
        ("A33", 0, 0),
        ("B33", 0, 0),
        ("A55", 1, 1),
        ("B55", 1, 1),
        ("A35", 0, 1),
        ("A53", 1, 0),
        ("B35", 0, 1),
        ("B53", 1, 0),
    ]
    print("\nrows: forced (amplitude 1: heave 0.025 T, pitch 0.25°; 2: 0.05 T, 0.5°), linear 2.5D; SI")
    print("ω√(L/g)  source     " + "".join(f"{n:>10s}" for n, _, _ in names))
    for j, wn in enumerate(OMEGA_ND):
        w = ws[j]
        rows = []
        for k in range(2):
            z = _impedance(runs, wn, k)
            rows.append((f"forced {k + 1}", -z.real / w**2, z.imag / w))
        rows.append(("linear", ds.added_mass.values[j], ds.radiation_damping.values[j]))
        rows.append(("lin−C/ω²", ds.added_mass.values[j] - c_dyn / w**2, ds.radiation_damping.values[j]))
        for label, am, bm in rows:
            vals = [(am if n[0] == "A" else bm)[r, c] for n, r, c in names]
            print(f"{wn:7.2f}  {label:9s}  " + "".join(f"{v:10.4g}" for v in vals))


def _plot(runs, ds, ws, hull):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, len(OMEGA_ND), figsize=(13, 6.5), sharex=True)
    norm = RHO * hull.beam**2  # a33 / (ρ B²), b33 / (ρ B² √(g/L))
    for j, wn in enumerate(OMEGA_ND):
        w = ws[j]
        lin = ds.sel(influenced_dof="Heave", radiating_dof="Heave").isel(omega=j)
        xl = lin.x.values
        axes[0, j].plot(xl, lin.section_added_mass.values / norm, "k-", label="linear 2.5D (level)")
        axes[1, j].plot(xl, lin.section_radiation_damping.values / (norm * math.sqrt(G / hull.length)), "k-")
        for k, style in ((0, "o-"), (1, "s--")):
            m = runs[(wn, "Heave", k)]
            sec = m.force / m.motion.phasor  # f̂/η̂3
            axes[0, j].plot(
                m.x, sec.real / w**2 / norm, style, ms=3, label=f"forced, a = {AMPLITUDES[k][0]} T"
            )
            axes[1, j].plot(m.x, -sec.imag / w / (norm * math.sqrt(G / hull.length)), style, ms=3)
        axes[0, j].set_title(f"ω√(L/g) = {wn}")
        axes[1, j].set_xlabel("x [m] (bow +)")
    axes[0, 0].set_ylabel("a33 / (ρ B²)")
    axes[1, 0].set_ylabel("b33 / (ρ B² √(g/L))")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(
        "default vessel, Fn 1.14: forced heave in the nonlinear march (trim 1.62°, a33 holds −c_dyn/ω²)"
    )
    fig.tight_layout()
    out = ROOT / "docs" / "figures" / "forced_entry.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
