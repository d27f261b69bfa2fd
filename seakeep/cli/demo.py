"""``seakeep demo``: the whole pipeline on the built-in vessel, each stage printing what it found.

Stages: the hull and its hydrostatics → STF hydrodynamics and RAOs → the linear 2.5D theory
beside STF, its steady flow, Chapman's plate → the state-space radiation model → a 10-minute
simulation at full scale logged to MCAP and rerun → ride control (passive tabs, LQR, MPC).
"""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

import numpy as np

import seakeep
from seakeep.cli.common import check_outputs, print_rao_peaks, print_summary, write_netcdf
from seakeep.cli.demo_control import five_dof_stage, ride_control_stage
from seakeep.cli.hull import print_report, report
from seakeep.cli.hydro import hydro_run
from seakeep.conventions import RHO_SEA, G, froude_speed, mps_to_knots
from seakeep.errors import ComputationError
from seakeep.hydro import (
    Hull,
    default_mass_properties,
    rao,
    solve,
    solve_steady,
    steady_equilibrium,
    to_netcdf,
)
from seakeep.hydro.plot import plot_hull, plot_hydro
from seakeep.hydro.twofive import march_radiation, radiation_coefficients
from seakeep.hydro.twofive.thin import impulsive_sway_mass
from seakeep.retardation import fit_radiation
from seakeep.retardation.plot import plot_fit
from seakeep.retardation.report import summary_line
from seakeep.sim import McapRecorder, RerunRecorder, Sea, default_vessel, read_log, simulate
from seakeep.sim.bounds import STEPS_REFUSED, STEPS_WARNED, energetic_encounter_frequency
from seakeep.sim.builtin import DEFAULT_SCALE
from seakeep.sim.plot import plot_run
from seakeep.sim.vessel import cache_dir
from seakeep.sim.waves import realize

__all__ = ["run"]

#: The demo's Froude number (the seed's Fig. 6 case is near it).
FN = 0.57


def _bar(total: int, desc: str, show: bool):
    """A tqdm bar of ``total`` steps (none unless ``show``)."""
    from tqdm.auto import tqdm  # here: the tqdm package alone takes ~60 ms to import

    return tqdm(total=total, desc=desc, disable=not show, unit="step", leave=False)


def run(args) -> int:
    check_outputs(args)
    # progress bars on a terminal only, and never with --quiet
    show = not getattr(args, "quiet", False) and sys.stderr.isatty()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"seakeep {seakeep.__version__} demo: the built-in fast vessel (scale {args.scale:g})")
    hull = Hull.default(scale=args.scale)
    mass = default_mass_properties(scale=args.scale)
    _hull_stage(hull, mass, out)
    speed = froude_speed(FN, hull.length)
    ds = _hydro_stage(hull, mass, speed, out, show)
    _twofive_stage(hull, speed, out)
    _steady_and_plate_stage(hull, speed, show)
    _fit_stage(ds, mass, out, show)
    vessel, sea = _simulation_stage(out, show)
    ride_control_stage(vessel, sea, out, show)
    five_dof_stage(out, show)
    print(
        f"\ndone: everything is in {out}/ (the envs: python3 -c 'import gymnasium, seakeep.envs; "
        'gymnasium.make("seakeep/TrimTab-v0")\' or "seakeep/RideControl-v0"; seakeep env evaluate '
        "compares the controllers)"
    )
    return 0


def _hull_stage(hull, mass, out) -> None:
    rep = report(hull, mass, rho=RHO_SEA, g=G, heave=0.0, pitch=0.0)
    print_report(rep)
    (out / "hull.json").write_text(json.dumps(rep, indent=2) + "\n")
    hull.to_file(out / "hull.toml")
    plot_hull(hull, out / "hull.png")
    print(f"wrote {out / 'hull.json'}, {out / 'hull.toml'} and {out / 'hull.png'}")


def _hydro_stage(hull, mass, speed, out, show):
    print(f"\nhydrodynamics: STF strip theory at Fn = {FN} (U = {speed:.3g} m/s), head to beam seas")
    ds, r = hydro_run(
        hull,
        mass,
        speed=speed,
        theory="stf",
        nd_min=1.0,
        nd_max=4.0,
        n_omega=40,
        headings_deg=[180.0, 135.0, 90.0],
        rho=RHO_SEA,
        g=G,
        sections=True,
        progress=show,
    )
    to_netcdf(ds, out / "hydro.nc")
    plot_hydro(ds, out / "hydro.png", rao=r, title=f"built-in vessel, STF, Fn = {FN}")
    print_rao_peaks(r, g=G)
    print(f"wrote {out / 'hydro.nc'} and {out / 'hydro.png'}")
    return ds


def _twofive_stage(hull, speed, out) -> None:
    """Linear 2.5D heave radiation of the demo vessel beside STF, at the seed's Fig. 6 frequencies."""
    nd = np.array([2.26, 4.97, 6.77])
    w = nd * math.sqrt(G / hull.length)
    print("\nlinear 2.5D theory beside STF, heave, at the seed paper's Fig. 6 frequencies")
    res = {
        t: solve(hull, forward_speed=speed, omega=w, theory=t, dofs=("Heave", "Pitch"), keep_sections=True)
        for t in ("2.5d-linear", "stf")
    }
    vol = hull.particulars["displacement_volume"]
    print(
        f"{'w sqrt(L/g)':>11}  {'A33/(rho V) 2.5D':>17}  {'STF':>6}  "
        f"{'B33/(rho V) sqrt(L/g) 2.5D':>27}  {'STF':>6}"
    )
    sel = dict(influenced_dof="Heave", radiating_dof="Heave")
    for i, v in enumerate(nd):
        a = [float(res[t].added_mass.sel(**sel)[i]) / (RHO_SEA * vol) for t in ("2.5d-linear", "stf")]
        b = [
            float(res[t].radiation_damping.sel(**sel)[i]) / (RHO_SEA * vol) * math.sqrt(hull.length / G)
            for t in ("2.5d-linear", "stf")
        ]
        print(f"{v:>11.2f}  {a[0]:>17.3f}  {a[1]:>6.3f}  {b[0]:>27.3f}  {b[1]:>6.3f}")
    _quasi_steady_lines(hull, speed, w)
    to_netcdf(res["2.5d-linear"], out / "hydro_2p5d.nc")
    print(f"wrote {out / 'hydro_2p5d.nc'}")


def _quasi_steady_lines(hull, speed, w) -> None:
    """The quasi-steady interaction of the linear 2.5D theory (issue 18, item 1) on the demo hull."""
    qs = solve(
        hull,
        forward_speed=speed,
        omega=w,
        theory="2.5d-linear",
        dofs=("Heave", "Pitch"),
        interaction="quasi-steady",
    )
    dc, err, c = (
        qs[v].values
        for v in ("interaction_stiffness", "interaction_stiffness_error", "hydrostatic_stiffness")
    )
    alpha = qs.waterline_fluid_angle.values
    flared = int(np.sum(alpha[np.isfinite(alpha)] > math.radians(90.5)))
    pct = 100 * np.diag(dc) / np.diag(c)
    print(
        "quasi-steady interaction (the linear steady flow's change with heave and pitch, less the "
        f"radiation theory's own at omega -> 0): dC33 {dc[0, 0]:.4g} +- {err[0, 0]:.2g} N/m "
        f"({pct[0]:+.1f} % of C33), dC55 {dc[1, 1]:.4g} +- {err[1, 1]:.2g} N m/rad ({pct[1]:+.1f} % "
        f"of C55), dC35 {dc[0, 1]:.4g} N/rad, dC53 {dc[1, 0]:.4g} N m/m; the seed's m_j terms would "
        f"not be integrable at the waterline of {flared} of {np.isfinite(alpha).sum()} stations "
        "(flared, fluid angle > 90 deg), so the interaction march (interaction='march', the interaction "
        "at every omega; on a wall-sided Wigley its omega -> 0 limit is the steady derivative within 2 %) "
        "refuses it (docs/validation.md §4)"
    )


def _steady_and_plate_stage(hull, speed, show) -> None:
    """The linear and nonlinear steady flow of the demo vessel at the seed's trim, its dynamic
    equilibrium, and Chapman's plate in sway."""
    flow = solve_steady(hull, forward_speed=speed, pitch=-math.radians(1.62))
    x, zeta = flow.wave_profile
    work = flow.wave_resistance + flow.quadratic_resistance + flow.waterline_energy
    print(
        f"\nlinear 2.5D steady flow at 1.62 deg trim (stern down): largest wave elevation at the hull "
        f"{zeta.max() / hull.draft:.2f} T at x = {x[np.argmax(zeta)]:.3g} m, dynamic vertical force "
        f"{flow.vertical_force:.3g} N, pitch moment {flow.pitch_moment:.3g} N m, wave resistance "
        f"{flow.wave_resistance:.3g} N (+ {flow.transom_resistance:.3g} N of the dry transom); "
        f"energy balance of the march: work {work:.4g} N against {flow.wake_energy:.4g} J/m left in the plane"
    )
    try:
        nl = solve_steady(
            hull, forward_speed=speed, pitch=-math.radians(1.62), theory="nonlinear", progress=show
        )
    except ComputationError as err:  # the unfinished theory may stall; the main job goes on without it
        print(
            "nonlinear 2.5D steady flow (issue 17, not finished: docs/validation.md §4): not computed "
            f"— {err}"
        )
    else:
        xr_, root = nl.wave_profile
        print(
            f"nonlinear 2.5D steady flow (issue 17, not finished: docs/validation.md §4): spray root up to "
            f"{root.max() / hull.draft:.2f} T at x = {xr_[np.argmax(root)]:.3g} m (the seed's Fig. 4: about "
            f"0.7 T measured at Fn 1.14), dynamic vertical force {nl.vertical_force:.3g} N, pitch moment "
            f"{nl.pitch_moment:.3g} N m, wave resistance {nl.wave_resistance:.3g} N, "
            f"{int(nl.spray.cuts.max())} jet cuts"
        )
    mp = default_mass_properties(scale=hull.length / 2.0)
    eq = steady_equilibrium(
        hull, forward_speed=speed, mass=mp.mass, lcg=mp.center_of_gravity[0], vcg=mp.center_of_gravity[2]
    )
    print(
        f"dynamic equilibrium (linear steady flow, the model's own weight): sinkage {-eq.heave * 1e3:.2f} "
        f"mm, trim {-math.degrees(eq.pitch):.2f} deg bow up, in {eq.flows_computed} steady flows"
    )
    plate = Hull.flat_plate(length=hull.length, draft=0.1 * hull.length)
    m = impulsive_sway_mass(0.1 * hull.length)
    print(
        "Chapman's plate (T/L = 0.1) in sway, linear 2.5D with the leading-edge force, against the "
        "slender-wing limit (A22 = m L, B22 = U m, m = 2 rho T^2 / pi):"
    )
    for fn in (0.8, 10.0):
        u = froude_speed(fn, hull.length)
        w = np.array([4.0 * math.sqrt(G / hull.length)])
        rc = radiation_coefficients(march_radiation(plate, w, forward_speed=u), dofs=("Sway",))
        print(
            f"  Fn = {fn:>4}: A22/(m L) = {rc.added_mass[0, 0, 0] / (m * hull.length):.3f}, "
            f"B22/(U m) = {rc.radiation_damping[0, 0, 0] / (u * m):.3f} at w sqrt(L/g) = 4"
        )


def _fit_stage(ds, mass, out, show) -> None:
    """State-space radiation model of the demo's STF data: report, force-to-motion check, files."""
    print("\nretardation: state-space radiation model of the STF data (all five DOFs)")
    with _bar(3, "fit", show) as bar:
        model = fit_radiation(ds)
        bar.update()
        print(f"  {summary_line(model.report, model.dofs)}")
        r0, r1 = rao(ds, mass), rao(model.applied_to(ds), mass)
        for dof in ("Heave", "Pitch"):
            x0, x1 = np.abs(r0.sel(dof=dof).values), np.abs(r1.sel(dof=dof).values)
            print(
                f"  {dof} RAO of the model against the raw A, B: "
                f"largest difference {np.abs(x1 - x0).max() / x0.max():.2%} of the peak"
            )
        bar.update()
        model.to_netcdf(out / "radiation.nc")
        plot_fit(
            ds,
            model,
            out / "fit.png",
            title="built-in vessel, STF at Fn 0.57: data against the state-space model",
        )
        bar.update()
    print(f"wrote {out / 'radiation.nc'} and {out / 'fit.png'} (A, B and K(t): data against the model)")


def _simulation_stage(out, show):
    """The main job's time domain: the 40 m vessel, 2.5D radiation, a 10-minute JONSWAP head sea."""
    u = froude_speed(FN, Hull.default(scale=DEFAULT_SCALE).length)
    print(
        f"\nsimulation: the built-in vessel at full scale (L = 40 m), Fn = {FN} (U = {u:.3g} m/s = "
        f"{float(mps_to_knots(u)):.1f} kn), linear 2.5D radiation with STF excitation, heave and pitch"
    )
    vessel = default_vessel(forward_speed=u, theory="2.5d-linear", progress=show)
    print(
        f"  radiation model: {summary_line(vessel.radiation.report, vessel.dofs)}\n"
        f"  slowest free mode decays at {-vessel.max_growth_rate():.3g} 1/s (hydro and fit cached under "
        f"{cache_dir()})"
    )
    sea = Sea.jonswap(hs=2.5, tp=10.0, gamma=3.3)
    print(
        "  sea: JONSWAP Hs 2.5 m, Tp 10 s, gamma 3.3, head seas, 200 components, seed 1; "
        "10 minutes at dt 0.05 s"
    )
    run = simulate(
        vessel,
        sea,
        duration=600.0,
        dt=0.05,
        seed=1,
        progress=show,
        recorders=[McapRecorder(out / "demo.mcap"), RerunRecorder(out / "demo.rrd")],
    )
    write_netcdf(run, out / "demo.nc")
    plot_run(
        run,
        out / "demo.png",
        sea=sea,
        title="built-in vessel, 2.5D radiation, JONSWAP Hs 2.5 m Tp 10 s, head seas",
    )
    print_summary(run)
    _read_back(run, out / "demo.mcap", sea, vessel)
    t0 = time.perf_counter()
    simulate(vessel, sea, duration=600.0, dt=0.05, seed=1)
    wall = time.perf_counter() - t0
    print(
        f"  the same 10 minutes without logs: {wall * 1e3:.0f} ms ({600.0 / wall:.0f}x real time; the "
        "forcing and the recursion in blocks of matrix products, bench/sim.py)"
    )
    print(
        f"wrote {out / 'demo.nc'}, {out / 'demo.png'} (motions and spectra), {out / 'demo.mcap'} (Foxglove, "
        f"or: seakeep replay {out / 'demo.mcap'} --plot run.png) and {out / 'demo.rrd'} (open with: rerun "
        f"{out / 'demo.rrd'})"
    )
    return vessel, sea


def _read_back(run, path, sea, vessel) -> None:
    """The log read back against the run, and the step against the sea (issue 20)."""
    t0 = time.perf_counter()
    back = read_log(path)
    wall = time.perf_counter() - t0
    same = all(np.array_equal(back[k].values, run[k].values) for k in run.data_vars)
    mb = path.stat().st_size / 1e6
    print(
        f"  {path.name} read back: {back.sizes['time']} samples, every variable "
        f"{'bit-identical' if same else 'DIFFERENT'} to the run, {mb:.1f} MB in {wall * 1e3:.0f} ms"
    )
    w99 = energetic_encounter_frequency(realize(vessel, sea, seed=1, n_components=200))
    print(
        f"  the step against the sea: 99 % of its variance below omega_e = {w99:.2f} rad/s, so dt 0.05 s is "
        f"{2 * math.pi / (w99 * 0.05):.0f} steps a period (refused below {STEPS_REFUSED:g}, a warning below "
        f"{STEPS_WARNED:g}: seakeep.sim.bounds.check_step)"
    )
