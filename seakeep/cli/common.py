"""What several commands share: the hull source options, the speed options, the logging sinks,
number formatting and the summary of a run."""

from __future__ import annotations

import math

import numpy as np

from seakeep.conventions import froude_speed, knots_to_mps
from seakeep.errors import InputError
from seakeep.hydro import Hull, MassProperties, default_mass_properties
from seakeep.sim import McapRecorder, RerunRecorder

__all__ = [
    "hull_from_args",
    "speed_from_args",
    "recorders",
    "fmt",
    "summary_rows",
    "print_summary",
    "print_rao_peaks",
]


def hull_from_args(args):
    """The hull and (when known) its mass properties from the parser's hull options."""
    chosen = [a for a in ("file", "default", "wigley", "journee") if getattr(args, a)]
    if len(chosen) != 1:
        raise SystemExit(
            f"seakeep {args.command}: give exactly one of FILE, --default, --wigley L B T or --journee N."
        )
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


def speed_from_args(args, hull) -> float:
    """U [m/s] from exactly one of --speed, --fn, --speed-kn."""
    given = [v is not None for v in (args.speed, args.fn, args.speed_kn)]
    if sum(given) != 1:
        raise SystemExit("seakeep hydro: give exactly one of --speed M/S, --fn FROUDE or --speed-kn KNOTS.")
    if args.speed is not None:
        return float(args.speed)
    if args.fn is not None:
        return froude_speed(args.fn, hull.length, g=args.g)
    return float(knots_to_mps(args.speed_kn))


def recorders(args) -> list:
    """The logging sinks asked for with --mcap and --rrd."""
    out = []
    if getattr(args, "mcap", None):
        out.append(McapRecorder(args.mcap))
    if getattr(args, "rrd", None):
        out.append(RerunRecorder(args.rrd))
    return out


def fmt(v) -> str:
    """A value for a table: 5 significant digits, yes/no, tuples in parentheses, '-' for None."""
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (list, tuple)):
        return "(" + ", ".join(fmt(a) for a in v) + ")"
    if isinstance(v, float):
        return "0" if abs(v) < 1e-12 else f"{v:.5g}"
    return str(v)


def summary_rows(run) -> list:
    """Rows (channel, unit, RMS, significant = 4 RMS) of a simulation record, after its start-up
    (the first tenth of the record, at most 60 s, is left out)."""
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


def print_summary(run) -> None:
    """The table of :func:`summary_rows` and the MSI / MSDV per point."""
    print(f"{'channel':<34} {'unit':>6} {'RMS':>9} {'significant':>12}")
    for name, unit, rms, sig in summary_rows(run):
        print(f"{name:<34} {unit:>6} {rms:>9.3g} {sig:>12.3g}")
    for j, p in enumerate(run["point"].values if "msi" in run else ()):
        print(
            f"MSI at {p} (O'Hanlon & McCauley, 2 h): {float(run['msi'].values[j]):.1f} %;  "
            f"MSDV (ISO 2631-1, this record): {float(run['msdv'].values[j]):.3g} m/s^1.5"
        )


def print_rao_peaks(r, *, g: float) -> None:
    """Peak heave RAO and pitch RAO / k per heading (k = ω²/g the wave number)."""
    if "Heave" not in r.dof or "Pitch" not in r.dof:
        raise InputError(f"the RAO peaks table needs heave and pitch; the RAOs have {list(r.dof.values)}.")
    print(
        f"{'heading [deg]':>13}  {'peak heave RAO [m/m]':>21}  {'at w [rad/s]':>12}  "
        f"{'peak pitch/k [-]':>16}  {'at w [rad/s]':>12}"
    )
    w = r["wave_omega"].values
    k = w**2 / g
    for b in r["wave_direction"].values:
        h = np.abs(r.sel(wave_direction=b, dof="Heave").values)
        p = np.abs(r.sel(wave_direction=b, dof="Pitch").values) / k
        ih, ip = int(np.argmax(h)), int(np.argmax(p))
        print(
            f"{math.degrees(float(b)):>13.0f}  {h[ih]:>21.3f}  {w[ih]:>12.3f}  {p[ip]:>16.3f}  {w[ip]:>12.3f}"
        )
