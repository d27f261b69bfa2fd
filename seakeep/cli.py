"""The ``seakeep`` command line (argparse subcommands).

``seakeep hull`` prints a hull's particulars and hydrostatics; ``seakeep hydro`` solves its
hydrodynamics into a hydro dataset; ``seakeep demo`` runs the main job on the built-in vessel.
Later issues add ``fit``, ``simulate``, ``replay`` and ``env``.

The CLI is the application layer: it is the one module of the root package that imports the
parts (hydro, ...); no other root module does (tests/test_architecture.py checks it).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import seakeep

__all__ = ["main"]


def _hull_from_args(args):
    from seakeep.hydro import Hull, MassProperties, default_mass_properties

    chosen = [a for a in ("file", "default", "wigley", "journee") if getattr(args, a)]
    if len(chosen) != 1:
        raise SystemExit(f"seakeep {args.command}: give exactly one of FILE, --default, --wigley L B T or --journee N.")
    if args.scale != 1.0 and not args.default:
        raise SystemExit(f"seakeep {args.command}: --scale applies to --default only.")
    mass = None
    if args.default:
        hull = Hull.default(scale=args.scale)
        mass = default_mass_properties(scale=args.scale, rho=args.rho)
    elif args.wigley:
        length, beam, draft = args.wigley
        hull = Hull.wigley(length=length, beam=beam, draft=draft)
    elif args.journee:
        hull = Hull.journee_wigley(args.journee)
    else:
        hull = Hull.from_file(args.file)
    if args.vcg is not None:
        mass = MassProperties.from_displacement(hull, vcg=args.vcg, rho=args.rho)
    return hull, mass


def _report(hull, mass, args) -> dict:
    from seakeep.hydro import hydrostatics

    pitch = math.radians(args.pitch_deg)
    hs = hydrostatics(hull, rho=args.rho, g=args.g, mass_properties=mass, heave=args.heave, pitch=pitch)
    p = hull.particulars
    out = {
        "name": hull.name,
        "length": p["length"],
        "beam": p["beam"],
        "draft": p["draft"],
        "block_coefficient": p["block_coefficient"],
        "midship_coefficient": p["midship_coefficient"],
        "prismatic_coefficient": p["prismatic_coefficient"],
        "waterplane_coefficient": p["waterplane_coefficient"],
        "transom": p["transom"],
        "transom_area": p["transom_area"],
        "stations": p["stations"],
        "rho": hs.rho,
        "g": hs.g,
        "heave": hs.heave,
        "pitch": hs.pitch,
        "displacement_volume": hs.displacement_volume,
        "displacement_mass": hs.displacement_mass,
        "center_of_buoyancy": None if hs.center_of_buoyancy is None else hs.center_of_buoyancy.tolist(),
        "waterplane_area": hs.waterplane_area,
        "center_of_flotation": None if hs.center_of_flotation is None else hs.center_of_flotation.tolist(),
        "bm_t": hs.bm_t,
        "bm_l": hs.bm_l,
        "gm_t": hs.gm_t,
        "gm_l": hs.gm_l,
        "mass": None if mass is None else mass.mass,
        "center_of_gravity": None if mass is None else mass.center_of_gravity.tolist(),
        "radii_of_gyration": None if mass is None else mass.radii_of_gyration.tolist(),
        "stiffness": hs.stiffness.tolist(),
        "units": {
            "length": "m", "beam": "m", "draft": "m", "transom_area": "m^2", "rho": "kg/m^3", "g": "m/s^2",
            "heave": "m", "pitch": "rad (positive bow down)", "displacement_volume": "m^3",
            "displacement_mass": "kg", "center_of_buoyancy": "m (vessel frame x fwd, y port, z up)",
            "waterplane_area": "m^2", "center_of_flotation": "m", "bm_t": "m", "bm_l": "m", "gm_t": "m",
            "gm_l": "m", "mass": "kg", "center_of_gravity": "m", "radii_of_gyration": "m",
            "stiffness": "6x6 Surge..Yaw: N/m, N, N m/rad",
        },
    }
    return out


def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (list, tuple)):
        return "(" + ", ".join(_fmt(a) for a in v) + ")"
    if isinstance(v, float):
        return "0" if abs(v) < 1e-12 else f"{v:.5g}"
    return str(v)


def _print_table(rep: dict, file=sys.stdout) -> None:
    print(rep["name"], file=file)
    rows = [
        ("waterline length L", rep["length"], "m"),
        ("waterline beam B", rep["beam"], "m"),
        ("draft T", rep["draft"], "m"),
        ("block coefficient C_B", rep["block_coefficient"], "-"),
        ("midship coefficient C_M", rep["midship_coefficient"], "-"),
        ("prismatic coefficient C_P", rep["prismatic_coefficient"], "-"),
        ("waterplane coefficient C_WP", rep["waterplane_coefficient"], "-"),
        ("transom stern", rep["transom"], ""),
        ("immersed transom area", rep["transom_area"], "m^2"),
        ("stations", rep["stations"], ""),
        ("attitude: heave, pitch", (rep["heave"], rep["pitch"]), "m, rad (bow down)"),
        ("displacement volume", rep["displacement_volume"], "m^3"),
        ("displacement (rho V)", rep["displacement_mass"], "kg"),
        ("centre of buoyancy", rep["center_of_buoyancy"], "m"),
        ("waterplane area A_wp", rep["waterplane_area"], "m^2"),
        ("centre of flotation", rep["center_of_flotation"], "m"),
        ("BM_T, BM_L", (rep["bm_t"], rep["bm_l"]), "m"),
        ("mass", rep["mass"], "kg"),
        ("centre of gravity", rep["center_of_gravity"], "m"),
        ("radii of gyration", rep["radii_of_gyration"], "m"),
        ("GM_T, GM_L", (rep["gm_t"], rep["gm_l"]), "m"),
    ]
    c = rep["stiffness"]
    rows += [
        ("C33", c[2][2], "N/m"),
        ("C35 = C53", c[2][4], "N"),
        ("C44", c[3][3], "N m/rad"),
        ("C55", c[4][4], "N m/rad"),
        ("C46", c[3][5], "N m/rad"),
    ]
    w = max(len(r[0]) for r in rows)
    vw = max(len(_fmt(r[1])) for r in rows)
    print(f"{'quantity':<{w}}  {'value':>{vw}}  unit", file=file)
    print(f"{'-' * w}  {'-' * vw}  ----", file=file)
    for name, val, unit in rows:
        print(f"{name:<{w}}  {_fmt(val):>{vw}}  {unit}", file=file)
    if rep["mass"] is None:
        print("(GM and the gravity terms of C44, C55 need the mass: pass --vcg Z.)", file=file)


def _cmd_hull(args) -> int:
    hull, mass = _hull_from_args(args)
    rep = _report(hull, mass, args)
    if args.json:
        json.dump(rep, sys.stdout, indent=2)
        print()
    else:
        _print_table(rep)
    if args.plot:
        from seakeep.hydro.plot import plot_hull

        out = plot_hull(hull, args.plot, heave=args.heave, pitch=math.radians(args.pitch_deg))
        print(f"wrote {out}", file=sys.stderr if args.json else sys.stdout)
    return 0


def _speed(args, hull) -> float:
    given = [v is not None for v in (args.speed, args.fn, args.speed_kn)]
    if sum(given) != 1:
        raise SystemExit("seakeep hydro: give exactly one of --speed M/S, --fn FROUDE or --speed-kn KNOTS.")
    if args.speed is not None:
        return float(args.speed)
    if args.fn is not None:
        return float(args.fn) * math.sqrt(args.g * hull.length)
    from seakeep.conventions import knots_to_mps

    return float(knots_to_mps(args.speed_kn))


def _hydro_run(hull, mass, *, speed, theory, nd_min, nd_max, n_omega, headings_deg, rho, g, sections, progress):
    """Solve a hull over a nondimensional frequency band; returns (dataset, rao or None)."""
    import numpy as np

    from seakeep.hydro import rao, solve

    scale = math.sqrt(g / hull.length)
    w0 = np.linspace(nd_min, nd_max, n_omega) * scale
    beta = np.radians(np.asarray(headings_deg, dtype=float))
    from seakeep.conventions import encounter_frequency

    we = np.abs(encounter_frequency(w0[:, None], speed, beta[None, :], g=g))
    we = we[we > 1e-6]
    omega = np.geomspace(min(w0.min(), we.min()), max(w0.max(), we.max()), max(n_omega, 40))
    ds = solve(hull, forward_speed=speed, omega=omega, wave_omega=w0, wave_direction=beta, theory=theory, rho=rho, g=g,
               keep_sections=sections, progress=progress)
    r = rao(ds, mass) if mass is not None else None
    return ds, r


def _cmd_hydro(args) -> int:
    from seakeep.hydro import to_netcdf

    hull, mass = _hull_from_args(args)
    speed = _speed(args, hull)
    ds, r = _hydro_run(hull, mass, speed=speed, theory=args.theory, nd_min=args.omega_min, nd_max=args.omega_max,
                       n_omega=args.n_omega, headings_deg=args.heading_deg, rho=args.rho, g=args.g,
                       sections=args.sections, progress=not args.quiet)
    print(f"{hull.name}: {args.theory}, U = {speed:.4g} m/s (Fn = {speed / math.sqrt(args.g * hull.length):.3f}), "
          f"{ds.sizes['omega']} frequencies, headings {', '.join(f'{h:g}' for h in args.heading_deg)} deg")
    if args.output:
        print(f"wrote {to_netcdf(ds, args.output)}")
    if r is not None:
        _print_rao_peaks(r)
    if args.plot:
        from seakeep.hydro.plot import plot_hydro

        print(f"wrote {plot_hydro(ds, args.plot, rao=r)}")
    return 0


def _cmd_fit(args) -> int:
    """Fit a state-space radiation model to a hydro dataset file."""
    from seakeep.hydro import load
    from seakeep.retardation import fit_radiation

    ds = load(args.hydro)
    model = fit_radiation(ds, tol=args.tol, max_order=args.max_order, enforce_passivity=args.enforce_passivity)
    print(f"{args.hydro}: {ds.attrs.get('theory', '?')}, U = {float(ds['forward_speed']):.4g} m/s, "
          f"DOFs {', '.join(model.dofs)}")
    print(model.report.table(model.dofs))
    if args.output:
        model.to_dataset().to_netcdf(args.output)
        print(f"wrote {args.output}")
    if args.plot:
        from seakeep.retardation.plot import plot_fit

        print(f"wrote {plot_fit(ds, model, args.plot)}")
    return 0


_SIM_KEYS = {"vessel": {"fn", "speed", "speed_kn", "theory", "dofs", "hull", "vcg", "course_keeping"},
             "sea": {"kind", "hs", "tp", "gamma", "direction_deg", "spreading", "amplitude", "omega"},
             "run": {"duration", "dt", "seed", "n_components"},
             "controller": {"kind", "deflection_deg"},
             "outputs": {"points", "variables"}}


def _config_controller(cfg, vessel, path):
    """[controller] kind = "none" (tabs at rest) or "fixed" (every actuator input held at
    deflection_deg); the feedback controllers (PID, LQR, MPC) are seakeep.envs'."""
    import numpy as np

    from seakeep.errors import InputError

    kind = cfg.get("kind", "none")
    if kind == "none":
        return None
    if kind != "fixed":
        raise InputError(f"{path}: [controller] kind must be 'none' or 'fixed'; got {kind!r}.")
    if not vessel.actuators:
        raise InputError(f"{path}: [controller] kind = 'fixed' but the vessel has no actuators (no transom).")
    cmd = [np.full(a.n_inputs, math.radians(float(cfg.get("deflection_deg", 0.0)))) for a in vessel.actuators]
    return lambda state: cmd


def _cmd_simulate(args) -> int:
    """Run the simulator from a TOML configuration (docs/validation.md §6 shows one)."""
    import tomllib

    from seakeep.errors import InputError
    from seakeep.sim import Sea, simulate
    from seakeep.sim.vessel import default_vessel

    try:
        cfg = tomllib.loads(Path(args.config).read_text())
    except tomllib.TOMLDecodeError as err:
        raise InputError(f"{args.config}: not valid TOML ({err}).") from None
    for table, keys in _SIM_KEYS.items():
        extra = set(cfg.get(table, {})) - keys
        if extra:
            raise InputError(f"{args.config}: unknown key(s) {sorted(extra)} in [{table}]; allowed: {sorted(keys)}.")
    extra = set(cfg) - set(_SIM_KEYS)
    if extra:
        raise InputError(f"{args.config}: unknown table(s) {sorted(extra)}; allowed: {sorted(_SIM_KEYS)}.")
    ves, sea_c, run_c = cfg.get("vessel", {}), cfg.get("sea", {}), cfg.get("run", {})
    hull = None
    if "hull" in ves:  # an offsets file (docs/hull_format.md), relative to the config's folder
        from seakeep.hydro import Hull

        hull = Hull.from_file(Path(args.config).parent / ves["hull"])
        if "vcg" not in ves:
            raise InputError(f"{args.config}: a [vessel] hull needs vcg, the height of G above the waterline [m].")
    length = 40.0 if hull is None else hull.length
    given = [k for k in ("fn", "speed", "speed_kn") if k in ves]
    if len(given) != 1:
        raise InputError(f"{args.config}: give exactly one of fn, speed [m/s], speed_kn in [vessel]; got {given}.")
    u = {"fn": lambda v: v * math.sqrt(9.81 * length), "speed": lambda v: v,
         "speed_kn": lambda v: v * 0.514444}[given[0]](float(ves[given[0]]))
    direction = math.radians(float(sea_c.get("direction_deg", 180.0)))
    common = dict(forward_speed=u, theory=ves.get("theory", "2.5d-linear"), dofs=tuple(ves.get("dofs", ("Heave", "Pitch"))),
                  headings=(direction,), course_keeping=ves.get("course_keeping"), progress=True)
    if hull is None:
        vessel = default_vessel(**common)
    else:
        from seakeep.hydro import MassProperties
        from seakeep.sim import VesselModel
        from seakeep.sim.actuators import default_trim_tabs

        mass = MassProperties.from_displacement(hull, vcg=float(ves["vcg"]))
        tabs = (default_trim_tabs(hull),) if hull.transom else ()
        vessel = VesselModel.build(hull, mass=mass, actuators=tabs, **common)
    kind = sea_c.get("kind", "jonswap")
    if kind == "regular":
        sea = Sea.regular(amplitude=float(sea_c["amplitude"]), omega=float(sea_c["omega"]), direction=direction)
    elif kind in ("jonswap", "pierson_moskowitz"):
        sea = Sea.jonswap(hs=float(sea_c["hs"]), tp=float(sea_c["tp"]),
                          gamma=float(sea_c.get("gamma", 3.3 if kind == "jonswap" else 1.0)), direction=direction,
                          spreading=sea_c.get("spreading"))
    else:
        raise InputError(f"{args.config}: [sea] kind must be regular, jonswap or pierson_moskowitz; got {kind!r}.")
    out_c = cfg.get("outputs", {})
    points = None
    if "points" in out_c:
        points = {str(k): (float(v[0]), float(v[1])) for k, v in out_c["points"].items()}
    run = simulate(vessel, sea, duration=float(run_c.get("duration", 600.0)), dt=float(run_c.get("dt", 0.05)),
                   seed=int(run_c.get("seed", 1)), n_components=int(run_c.get("n_components", 200)),
                   controller=_config_controller(cfg.get("controller", {}), vessel, args.config), points=points,
                   progress=not args.quiet, recorders=_recorders(args))
    if "variables" in out_c:
        missing = sorted(set(out_c["variables"]) - set(run.data_vars))
        if missing:
            raise InputError(f"{args.config}: [outputs] variables {missing} are not in a run; it has "
                             f"{sorted(run.data_vars)}.")
    name = "the built-in 40 m vessel" if hull is None else f"{hull.name} (L = {hull.length:.3g} m)"
    print(f"{args.config}: {name} at U = {u:.3g} m/s, {vessel.sources['radiation']} radiation, "
          f"{kind} sea; {run.sizes['time']} steps")
    _print_summary(run)
    if args.output:
        (run[list(out_c["variables"])] if "variables" in out_c else run).to_netcdf(args.output)
        print(f"wrote {args.output}")
    for path in (args.mcap, args.rrd):
        if path:
            print(f"wrote {path}")
    return 0


def _cmd_env_evaluate(args) -> int:
    """seakeep env evaluate: controllers against passive tabs."""
    import json

    from seakeep.envs.evaluate import evaluate, format_table

    names = ["passive"] + (args.controller or ["pid", "lqr", "mpc"])
    if args.episodes < 1 or args.steps < 8:
        from seakeep.errors import InputError

        raise InputError(f"--episodes must be >= 1 and --steps >= 8; got {args.episodes}, {args.steps}.")
    res = evaluate(names, episodes=args.episodes, seed=args.seed, steps=args.steps, progress=True)
    print(f"seakeep/TrimTab-v0: {args.episodes} episodes of {args.steps * 0.05:g} s, seeds {args.seed}-"
          f"{args.seed + args.episodes - 1} (Hs 1.5-3 m, Tp 10-12 s, heading 165-195 deg drawn per seed), "
          "MSI at the passenger point (10 m forward of the origin)")
    print(format_table(res))
    if args.json:
        Path(args.json).write_text(json.dumps({k: {**v, "msi": v["msi"].tolist()} for k, v in res.items()}, indent=2))
        print(f"wrote {args.json}")
    return 0


def _recorders(args) -> list:
    """The logging sinks asked for with --mcap and --rrd."""
    from seakeep.sim import McapRecorder, RerunRecorder

    out = []
    if getattr(args, "mcap", None):
        out.append(McapRecorder(args.mcap))
    if getattr(args, "rrd", None):
        out.append(RerunRecorder(args.rrd))
    return out


def _cmd_replay(args) -> int:
    """A logged run: its summary; to rerun (--rrd, --viewer); run again and compared (--resimulate)."""
    from seakeep.sim.replay import read_log, resimulate, to_rerun

    ds = read_log(args.log)
    a = ds.attrs
    print(f"{args.log}: {ds.sizes['time']} samples ({float(ds['time'].values[-1]) if ds.sizes['time'] else 0:.6g} s), "
          f"{a.get('radiation_theory', '?')} radiation, U = {float(a.get('forward_speed', 0)):.4g} m/s, "
          f"seed {a.get('seed', -1)}, {'controlled' if a.get('controlled') else 'open loop'}")
    if ds.sizes["time"]:
        _print_summary(ds)
    if args.rrd or args.viewer:
        to_rerun(args.log, args.rrd, spawn=args.viewer)
        if args.rrd:
            print(f"wrote {args.rrd} (open it with: rerun {args.rrd})")
    if args.resimulate:
        _, _, diff = resimulate(args.log)
        worst = max(diff.values())
        print("resimulated from the log's metadata and commands: largest difference "
              + ", ".join(f"{k} {v:.3g}" for k, v in diff.items())
              + (" — bit-identical" if worst == 0.0 else ""))
        if worst > args.tolerance:
            print(f"seakeep replay: the run differs from its log by {worst:.3g} > --tolerance {args.tolerance:g}",
                  file=sys.stderr)
            return 1
    return 0


def _print_rao_peaks(r) -> None:
    import numpy as np

    print(f"{'heading [deg]':>13}  {'peak heave RAO [m/m]':>21}  {'at w [rad/s]':>12}  {'peak pitch/k [-]':>16}  {'at w [rad/s]':>12}")
    k = r["wave_omega"].values ** 2 / 9.81
    for b in r["wave_direction"].values:
        h = np.abs(r.sel(wave_direction=b, dof="Heave").values) if "Heave" in r.dof else None
        p = np.abs(r.sel(wave_direction=b, dof="Pitch").values) / k if "Pitch" in r.dof else None
        ih, ip = int(np.argmax(h)), int(np.argmax(p))
        w = r["wave_omega"].values
        print(f"{math.degrees(float(b)):>13.0f}  {h[ih]:>21.3f}  {w[ih]:>12.3f}  {p[ip]:>16.3f}  {w[ip]:>12.3f}")


def _cmd_demo(args) -> int:
    """The main job on the built-in vessel. For now: hull, hydrostatics, body plan and offsets."""
    from seakeep.hydro import Hull, default_mass_properties
    from seakeep.hydro.plot import plot_hull

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"seakeep {seakeep.__version__} demo: the built-in fast vessel (scale {args.scale:g})")
    hull = Hull.default(scale=args.scale)
    mass = default_mass_properties(scale=args.scale)
    ns = argparse.Namespace(rho=1025.0, g=9.81, heave=0.0, pitch_deg=0.0)
    rep = _report(hull, mass, ns)
    _print_table(rep)
    (out / "hull.json").write_text(json.dumps(rep, indent=2) + "\n")
    hull.to_file(out / "hull.toml")
    plot_hull(hull, out / "hull.png")
    print(f"wrote {out / 'hull.json'}, {out / 'hull.toml'} and {out / 'hull.png'}")
    from seakeep.hydro import to_netcdf
    from seakeep.hydro.plot import plot_hydro

    fn = 0.57
    speed = fn * math.sqrt(9.81 * hull.length)
    print(f"\nhydrodynamics: STF strip theory at Fn = {fn} (U = {speed:.3g} m/s), head to beam seas")
    ds, r = _hydro_run(hull, mass, speed=speed, theory="stf", nd_min=1.0, nd_max=4.0, n_omega=40,
                       headings_deg=[180.0, 135.0, 90.0], rho=1025.0, g=9.81, sections=True, progress=True)
    to_netcdf(ds, out / "hydro.nc")
    plot_hydro(ds, out / "hydro.png", rao=r, title=f"built-in vessel, STF, Fn = {fn}")
    _print_rao_peaks(r)
    print(f"wrote {out / 'hydro.nc'} and {out / 'hydro.png'}")
    _demo_2p5d(hull, speed, out)
    _demo_fit(ds, mass, out)
    _demo_simulation(out)
    print(f"\ndone: everything is in {out}/ (the env: python3 -c 'import gymnasium, seakeep.envs; "
          "gymnasium.make(\"seakeep/TrimTab-v0\")'; seakeep env evaluate compares the controllers)")
    return 0


def _summary(run) -> list:
    """Rows (channel, unit, RMS, significant = 4 RMS) of a simulation record, and MSI rows."""
    import numpy as np

    t = run["time"].values
    keep = t >= min(0.1 * t[-1], 60.0)
    rows = []
    for k, d in enumerate(run["dof"].values):
        x = run["position"].values[keep, k]
        unit, f = ("m", 1.0) if d in ("Sway", "Heave") else ("deg", 180.0 / math.pi)
        rms = float(np.std(x)) * f
        rows.append((str(d), unit, rms, 4 * rms))
    for j, p in enumerate(run["point"].values):
        a = run["vertical_acceleration"].values[keep, j]
        rms = float(np.std(a))
        rows.append((f"vertical acceleration at {p}", "m/s^2", rms, 4 * rms))
    return rows


def _print_summary(run) -> None:
    print(f"{'channel':<34} {'unit':>6} {'RMS':>9} {'significant':>12}")
    for name, unit, rms, sig in _summary(run):
        print(f"{name:<34} {unit:>6} {rms:>9.3g} {sig:>12.3g}")
    for j, p in enumerate(run["point"].values if "msi" in run else ()):
        print(f"MSI at {p} (O'Hanlon & McCauley, 2 h): {float(run['msi'].values[j]):.1f} %;  "
              f"MSDV (ISO 2631-1, this record): {float(run['msdv'].values[j]):.3g} m/s^1.5")


def _demo_simulation(out) -> None:
    """The main job's time domain: the 40 m vessel, 2.5D radiation, a 10-minute JONSWAP head sea."""
    from seakeep.sim import Sea, default_vessel, simulate

    fn = 0.57
    u = fn * math.sqrt(9.81 * 40.0)
    print(f"\nsimulation: the built-in vessel at full scale (L = 40 m), Fn = {fn} (U = {u:.3g} m/s = "
          f"{u / 0.514444:.1f} kn), linear 2.5D radiation with STF excitation, heave and pitch")
    vessel = default_vessel(forward_speed=u, theory="2.5d-linear", progress=True)
    print(f"  radiation model: {vessel.sources['fit']}; slowest free mode decays at "
          f"{-vessel.max_growth_rate():.3g} 1/s (hydro and fit cached under {_cache_hint()})")
    sea = Sea.jonswap(hs=2.5, tp=10.0, gamma=3.3)
    print("  sea: JONSWAP Hs 2.5 m, Tp 10 s, gamma 3.3, head seas, 200 components, seed 1; 10 minutes at dt 0.05 s")
    from seakeep.sim import McapRecorder, RerunRecorder

    run = simulate(vessel, sea, duration=600.0, dt=0.05, seed=1, progress=True,
                   recorders=[McapRecorder(out / "demo.mcap"), RerunRecorder(out / "demo.rrd")])
    run.to_netcdf(out / "demo.nc")
    _print_summary(run)
    print(f"wrote {out / 'demo.nc'}, {out / 'demo.mcap'} (Foxglove, or: seakeep replay {out / 'demo.mcap'}) and "
          f"{out / 'demo.rrd'} (open with: rerun {out / 'demo.rrd'})")
    _demo_ride_control(vessel, sea)


def _demo_ride_control(vessel, sea) -> None:
    """Passive tabs against the LQR and the MPC on the demo's sea: one line each."""
    import numpy as np

    from seakeep.envs.controllers import LQR, MPC, Passive
    from seakeep.sim import simulate

    print("\nride control on the same sea (10 minutes, tabs at 7.5 deg passive; control step 0.05 s; "
          "passenger 10 m forward of the origin)")
    print(f"{'controller':<10} {'MSI passenger [%]':>18} {'RMS a passenger [m/s^2]':>24} {'RMS a bow [m/s^2]':>18} "
          f"{'tab use [deg]':>14}")
    base = None
    pts = {"passenger": (10.0, 0.0), "bow": (16.0, 0.0)}
    for ctl in (Passive(vessel), LQR(vessel), MPC(vessel, horizon=30)):
        run = simulate(vessel, sea, duration=600.0, dt=0.05, seed=1, controller=ctl.for_simulate(), points=pts)
        m = float(run["msi"].sel(point="passenger"))
        base = m if base is None else base
        acc = run["vertical_acceleration"].values[1200:]
        use = np.degrees(np.abs(run["actuator"].values[1200:] - ctl.bias).mean())
        rel = "" if ctl.name == "passive" else f"  ({(m / base - 1) * 100:+.1f} %)"
        print(f"{ctl.name:<10} {m:>18.2f} {np.sqrt((acc[:, 0] ** 2).mean()):>24.3f} "
              f"{np.sqrt((acc[:, 1] ** 2).mean()):>18.3f} {use:>14.2f}{rel}")


def _cache_hint() -> str:
    from seakeep.sim.vessel import cache_dir

    return str(cache_dir())


def _demo_fit(ds, mass, out) -> None:
    """State-space radiation model of the demo's STF data: report, force-to-motion check, files."""
    import numpy as np

    from seakeep.hydro import rao
    from seakeep.retardation import fit_radiation
    from seakeep.retardation.plot import plot_fit

    print("\nretardation: state-space radiation model of the STF data (all five DOFs)")
    model = fit_radiation(ds)
    rep = model.report
    diag = np.eye(len(model.dofs), dtype=bool)
    print(f"  {rep.n_poles} shared poles ({rep.order} states), slowest pole real part {rep.max_pole_real:.3g} rad/s, "
          f"R² on the diagonal >= {min(np.nanmin(rep.r2_added_mass[diag]), np.nanmin(rep.r2_damping[diag])):.4f} "
          f"(A and B), band {rep.band[0]:.3g}-{rep.band[1]:.3g} rad/s")
    r0, r1 = rao(ds, mass), rao(model.applied_to(ds), mass)
    for dof in ("Heave", "Pitch"):
        x0, x1 = np.abs(r0.sel(dof=dof).values), np.abs(r1.sel(dof=dof).values)
        print(f"  {dof} RAO of the model against the raw A, B: largest difference {np.abs(x1 - x0).max() / x0.max():.2%} "
              "of the peak")
    model.to_dataset().to_netcdf(out / "radiation.nc")
    plot_fit(ds, model, out / "fit.png", title="built-in vessel, STF at Fn 0.57: data against the state-space model")
    print(f"wrote {out / 'radiation.nc'} and {out / 'fit.png'}")


def _hull_source_args(p) -> None:
    p.add_argument("file", nargs="?", help="TOML offsets file (docs/hull_format.md)")
    p.add_argument("--default", action="store_true", help="the built-in fast vessel")
    p.add_argument("--scale", type=float, default=1.0, help="scale of the built-in vessel (1 = 2 m model)")
    p.add_argument("--wigley", type=float, nargs=3, metavar=("L", "B", "T"), help="parabolic Wigley hull [m]")
    p.add_argument("--journee", type=int, choices=(1, 2, 3, 4), help="Journee (1992) Wigley hull I..IV")
    p.add_argument("--vcg", type=float, help="height of G above the waterline [m]; mass = rho * volume")
    p.add_argument("--rho", type=float, default=1025.0, help="water density [kg/m^3] (default 1025)")
    p.add_argument("--g", type=float, default=9.81, help="gravity [m/s^2] (default 9.81)")


def _demo_2p5d(hull, speed, out) -> None:
    """Linear 2.5D heave radiation of the demo vessel beside STF, at the seed's Fig. 6 frequencies."""
    import numpy as np

    from seakeep.hydro import solve, to_netcdf

    nd = np.array([2.26, 4.97, 6.77])
    w = nd * math.sqrt(9.81 / hull.length)
    print("\nlinear 2.5D theory beside STF, heave, at the seed paper's Fig. 6 frequencies")
    res = {t: solve(hull, forward_speed=speed, omega=w, theory=t, dofs=("Heave", "Pitch"), keep_sections=True)
           for t in ("2.5d-linear", "stf")}
    vol = hull.particulars["displacement_volume"]
    print(f"{'w sqrt(L/g)':>11}  {'A33/(rho V) 2.5D':>17}  {'STF':>6}  {'B33/(rho V) sqrt(L/g) 2.5D':>27}  {'STF':>6}")
    sel = dict(influenced_dof="Heave", radiating_dof="Heave")
    for i, v in enumerate(nd):
        a = [float(res[t].added_mass.sel(**sel)[i]) / (1025.0 * vol) for t in ("2.5d-linear", "stf")]
        b = [float(res[t].radiation_damping.sel(**sel)[i]) / (1025.0 * vol) * math.sqrt(hull.length / 9.81)
             for t in ("2.5d-linear", "stf")]
        print(f"{v:>11.2f}  {a[0]:>17.3f}  {a[1]:>6.3f}  {b[0]:>27.3f}  {b[1]:>6.3f}")
    to_netcdf(res["2.5d-linear"], out / "hydro_2p5d.nc")
    print(f"wrote {out / 'hydro_2p5d.nc'}")
    _demo_steady_and_plate(hull, speed)


def _demo_steady_and_plate(hull, speed) -> None:
    """The linear steady flow of the demo vessel at the seed's trim, and Chapman's plate in sway."""
    import numpy as np

    from seakeep.hydro import Hull, solve_steady
    from seakeep.hydro.march import march_radiation, radiation_coefficients

    flow = solve_steady(hull, forward_speed=speed, pitch=-math.radians(1.62))
    x, zeta = flow.wave_profile
    work = flow.wave_resistance + flow.quadratic_resistance + flow.waterline_energy
    print(f"\nlinear 2.5D steady flow at 1.62 deg trim (stern down): largest wave elevation at the hull "
          f"{zeta.max() / hull.draft:.2f} T at x = {x[np.argmax(zeta)]:.3g} m, dynamic vertical force "
          f"{flow.vertical_force:.3g} N, pitch moment {flow.pitch_moment:.3g} N m, wave resistance "
          f"{flow.wave_resistance:.3g} N (+ {flow.transom_resistance:.3g} N of the dry transom); energy balance of "
          f"the march: work {work:.4g} N against {flow.wake_energy:.4g} J/m left in the plane")
    plate = Hull.flat_plate(length=hull.length, draft=0.1 * hull.length)
    m = 2 * 1025.0 * (0.1 * hull.length) ** 2 / math.pi
    print("Chapman's plate (T/L = 0.1) in sway, linear 2.5D with the leading-edge force, against the "
          "slender-wing limit (A22 = m L, B22 = U m, m = 2 rho T^2 / pi):")
    for fn in (0.8, 10.0):
        u = fn * math.sqrt(9.81 * hull.length)
        w = np.array([4.0 * math.sqrt(9.81 / hull.length)])
        am, bm, _, _, _ = radiation_coefficients(march_radiation(plate, w, forward_speed=u), forward_speed=u,
                                                 dofs=("Sway",))
        print(f"  Fn = {fn:>4}: A22/(m L) = {am[0, 0, 0] / (m * hull.length):.3f}, B22/(U m) = {bm[0, 0, 0] / (u * m):.3f}"
              " at w sqrt(L/g) = 4")


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="seakeep", description="Seakeeping of fast ships in the time domain.")
    p.add_argument("--version", action="version", version=f"seakeep {seakeep.__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    h = sub.add_parser("hull", help="particulars and hydrostatics of a hull",
                       description="Print a hull's main particulars and hydrostatics (SI units).")
    _hull_source_args(h)
    h.add_argument("--heave", type=float, default=0.0, help="heave of the hull [m, up]")
    h.add_argument("--pitch-deg", type=float, default=0.0, help="pitch [deg, positive bow down]")
    h.add_argument("--json", action="store_true", help="print JSON (SI) instead of a table")
    h.add_argument("--plot", metavar="OUT.png", help="draw the body plan, waterplane and profile")
    h.set_defaults(func=_cmd_hull)

    y = sub.add_parser("hydro", help="added mass, damping, excitation and RAOs of a hull",
                       description="Solve a hull's hydrodynamics (strip theories) into a hydro dataset (NetCDF).")
    _hull_source_args(y)
    y.add_argument("--speed", type=float, help="forward speed [m/s]")
    y.add_argument("--fn", type=float, help="forward speed as a length Froude number")
    y.add_argument("--speed-kn", type=float, help="forward speed [knots]")
    y.add_argument("--theory", default="stf", choices=("stf", "strip", "2.5d-linear"),
                   help="stf (default), strip, or 2.5d-linear (radiation by the 2.5D theory, excitation by STF)")
    y.add_argument("--omega-min", type=float, default=1.0, help="lowest wave frequency, as w sqrt(L/g) (default 1)")
    y.add_argument("--omega-max", type=float, default=4.0, help="highest wave frequency, as w sqrt(L/g) (default 4)")
    y.add_argument("--n-omega", type=int, default=40, help="number of wave frequencies (default 40)")
    y.add_argument("--heading-deg", type=float, nargs="+", default=[180.0], help="wave directions [deg], 180 = head seas")
    y.add_argument("--sections", action="store_true", help="keep the sectional distributions")
    y.add_argument("-o", "--output", metavar="OUT.nc", help="write the hydro dataset (NetCDF)")
    y.add_argument("--plot", metavar="OUT.png", help="draw A, B, |X| and the RAOs")
    y.add_argument("--quiet", action="store_true", help="no progress bar")
    y.set_defaults(func=_cmd_hydro)

    f = sub.add_parser("fit", help="state-space radiation model from a hydro dataset",
                       description="Fit a stable state-space model of the radiation memory (with A-inf, B-inf, "
                                   "C-inf) to a hydro dataset and print the fit report.")
    f.add_argument("hydro", help="hydro dataset (NetCDF written by seakeep hydro -o)")
    f.add_argument("-o", "--output", metavar="OUT.nc", help="write the radiation model (NetCDF)")
    f.add_argument("--plot", metavar="OUT.png", help="draw data against model for A, B and K(t)")
    f.add_argument("--tol", type=float, default=0.999, help="R² to reach on every diagonal entry (default 0.999)")
    f.add_argument("--max-order", type=int, default=24, help="most poles (default 24)")
    f.add_argument("--enforce-passivity", action="store_true",
                   help="make the symmetric part of Re Z positive semi-definite (meant for U = 0)")
    f.set_defaults(func=_cmd_fit)

    m = sub.add_parser("simulate", help="time-domain run of the built-in vessel from a TOML config",
                       description="Simulate the built-in 40 m vessel (or [vessel] hull = an offsets file with "
                                   "vcg) in waves from a TOML configuration "
                                   "([vessel] fn|speed|speed_kn, theory, dofs, course_keeping; [sea] kind, hs, tp, gamma, "
                                   "direction_deg, spreading | amplitude, omega; [run] duration, dt, seed, "
                                   "n_components; [controller] kind none|fixed, deflection_deg; [outputs] "
                                   "variables, points = {name = [x, y]}) and print the summary (RMS, significant values, MSI).")
    m.add_argument("config", help="TOML configuration")
    m.add_argument("-o", "--output", metavar="OUT.nc", help="write the run (NetCDF)")
    m.add_argument("--quiet", action="store_true", help="no progress bar")
    m.add_argument("--mcap", metavar="RUN.mcap", help="log the run to MCAP (Foxglove opens it; seakeep replay reads it)")
    m.add_argument("--rrd", metavar="RUN.rrd", help="log the run to a rerun recording (open with: rerun RUN.rrd)")
    m.set_defaults(func=_cmd_simulate)

    r = sub.add_parser("replay", help="read a logged run: summary, to rerun, resimulate",
                       description="Read an MCAP run log (seakeep simulate --mcap): print its summary; convert it to "
                                   "rerun (--rrd, --viewer); run it again from its metadata and logged commands and "
                                   "report the largest difference (--resimulate). A truncated log is read up to its "
                                   "last complete chunk.")
    r.add_argument("log", help="MCAP log")
    r.add_argument("--rrd", metavar="OUT.rrd", help="write the run as a rerun recording")
    r.add_argument("--viewer", action="store_true", help="stream the run to a new rerun viewer")
    r.add_argument("--resimulate", action="store_true", help="run it again and compare with the log")
    r.add_argument("--tolerance", type=float, default=0.0,
                   help="largest difference --resimulate accepts (default 0: bit-identical)")
    r.set_defaults(func=_cmd_replay)

    e = sub.add_parser("env", help="the ride-control env: evaluate controllers",
                       description="Ride control of the built-in vessel (seakeep/TrimTab-v0).")
    esub = e.add_subparsers(dest="env_command", required=True)
    ev = esub.add_parser("evaluate", help="controllers against passive tabs on seeded episodes",
                         description="Run each controller and passive tabs on the same seeded episodes of "
                                     "seakeep/TrimTab-v0 and print MSI, RMS accelerations and tab use.")
    ev.add_argument("--controller", action="append", choices=("pid", "lqr", "mpc"),
                    help="controller(s) to compare with passive tabs (repeat; default pid, lqr, mpc)")
    ev.add_argument("--episodes", type=int, default=20, help="episodes (seeds seed … seed + episodes − 1)")
    ev.add_argument("--seed", type=int, default=0, help="first seed (default 0)")
    ev.add_argument("--steps", type=int, default=2400, help="steps of 0.05 s per episode (default 2400: 120 s)")
    ev.add_argument("--json", metavar="OUT.json", help="also write the results as JSON")
    ev.set_defaults(func=_cmd_env_evaluate)

    d = sub.add_parser("demo", help="the main job on the built-in vessel",
                       description="Run the seakeep pipeline on the built-in fast vessel.")
    d.add_argument("--out", default="seakeep-demo", help="output folder (default ./seakeep-demo)")
    d.add_argument("--scale", type=float, default=1.0, help="scale of the built-in vessel (1 = 2 m model)")
    d.set_defaults(func=_cmd_demo)
    return p


def main(argv=None) -> int:
    """Run the command line; returns the exit code."""
    from seakeep.errors import SeakeepError

    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except (SeakeepError, FileNotFoundError) as err:
        print(f"seakeep {args.command}: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
