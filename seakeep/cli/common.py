"""What several commands share: the checks of input and output paths made before any work, the
NetCDF writer, the hull source options, the speed options, the logging sinks, number formatting
and the summary of a run."""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path

import numpy as np

from seakeep import lazy
from seakeep.conventions import froude_speed, knots_to_mps
from seakeep.errors import InputError
from seakeep.hydro import Hull, MassProperties, default_mass_properties
from seakeep.sim import McapRecorder, RerunRecorder
from seakeep.sim.runfile import write_run

xr = lazy.module("xarray")

__all__ = [
    "check_outputs",
    "check_output_path",
    "check_input_file",
    "check_netcdf_input",
    "write_netcdf",
    "hull_from_args",
    "speed_from_args",
    "recorders",
    "fmt",
    "summary_rows",
    "print_summary",
    "print_rao_peaks",
]


#: A file name to suggest, per output option, when the path given is a folder.
EXAMPLE_NAMES = {
    "--output": "out.nc",
    "--plot": "plot.png",
    "--mcap": "run.mcap",
    "--rrd": "run.rrd",
    "--json": "results.json",
}
#: How to fix an unwritable path.
_ELSEWHERE = "give a path in a folder you can write to"


def check_outputs(args) -> None:
    """Check, before any work, every output path the command was given: the options its parser
    lists in ``output_options`` (files) and ``output_folders`` (see :func:`check_output_path`);
    two options naming one file are refused too. Raises :class:`~seakeep.errors.InputError`."""
    seen = {}
    for flags, folder in (
        (getattr(args, "output_options", ()), False),
        (getattr(args, "output_folders", ()), True),
    ):
        for flag in flags:
            value = getattr(args, flag.lstrip("-").replace("-", "_"), None)
            if value is None:
                continue
            option = "-o/--output" if flag == "--output" else flag
            check_output_path(value, option, folder=folder)
            key = os.path.realpath(value)
            if key in seen:
                raise InputError(
                    f"{seen[key]} and {option} {value} name the same file; give each its own path."
                )
            seen[key] = f"{option} {value}"


def check_output_path(path, option: str, *, folder: bool = False) -> Path:
    """``path``, checked as the output of ``option`` before any work is done.

    A file path must not be a folder, and its folder must exist and let a file be created in it
    (tried: a temporary file is made there and removed at once, since permission bits do not tell,
    e.g. for root or in ``/proc``); an existing file must be writable. With ``folder``, ``path`` is a
    folder that exists or will be made: it must not be a file, and its nearest existing parent must
    be a writable folder. Raises :class:`~seakeep.errors.InputError` saying what is wrong and how
    to fix it.
    """
    text = os.fspath(path)
    if not text.strip():
        raise InputError(f"{option} got an empty path; give a {'folder' if folder else 'file'} name.")
    p = Path(text)
    if folder:
        return _check_output_folder(p, option)
    if p.is_dir():
        example = EXAMPLE_NAMES.get(option.split("/")[-1], "out")
        raise InputError(
            f"{option} {text} is a folder; expected a file path: give a file name in it, "
            f"e.g. {option.split('/')[0]} {p / example}."
        )
    parent = p.parent
    if not parent.exists():
        raise InputError(
            f"{option} {text}: the folder {parent} does not exist; create it first (mkdir -p {parent}) "
            "or give a path in an existing folder."
        )
    if not parent.is_dir():
        raise InputError(f"{option} {text}: {parent} is not a folder; {_ELSEWHERE}.")
    if p.exists() and not os.access(p, os.W_OK):
        raise InputError(
            f"{option} {text} exists and cannot be overwritten (no write permission); {_ELSEWHERE}."
        )
    _try_writing_in(parent, option, text)
    return p


def _check_output_folder(p: Path, option: str) -> Path:
    if p.exists() and not p.is_dir():
        raise InputError(f"{option} {p} is a file; expected a folder (made if missing): give a folder path.")
    base = p
    while not base.exists() and base != base.parent:
        base = base.parent
    if not base.is_dir():
        raise InputError(f"{option} {p}: {base} is a file, not a folder; give a folder path.")
    _try_writing_in(base, option, str(p))
    return p


def _try_writing_in(folder: Path, option: str, text: str) -> None:
    try:
        fd, name = tempfile.mkstemp(prefix=".seakeep-write-test-", dir=folder)
    except OSError as err:
        raise InputError(
            f"{option} {text}: cannot create a file in {folder} ({err.strerror}); {_ELSEWHERE}."
        ) from None
    os.close(fd)
    os.unlink(name)


def check_input_file(path, what: str, hint: str = "") -> Path:
    """``path`` as a readable file (not a folder), else :class:`~seakeep.errors.InputError`;
    ``what`` names it ("the configuration"), ``hint`` says where such a file comes from."""
    p = Path(path)
    fix = f" ({hint})" if hint else ""
    if not p.exists():
        raise InputError(f"{what} {path}: no such file; check the path{fix}.")
    if p.is_dir():
        raise InputError(f"{what} {path} is a folder; expected a file: give the file itself{fix}.")
    if not os.access(p, os.R_OK):
        raise InputError(f"{what} {path} cannot be read (no read permission).")
    return p


_NETCDF3 = (b"CDF\x01", b"CDF\x02", b"CDF\x05")
_HDF5 = b"\x89HDF\r\n\x1a\n"
#: what reading a damaged NetCDF file raises (xarray's and scipy's readers)
_READ_ERRORS = (ValueError, TypeError, IndexError, KeyError, OSError, OverflowError, EOFError)


def check_netcdf_input(path, what: str, hint: str) -> Path:
    """``path`` as a NetCDF file that opens (its header and the layout of its variables are read;
    a truncated or damaged file fails here), else :class:`~seakeep.errors.InputError` naming it as
    ``what`` and saying (``hint``) how such a file is written."""
    p = check_input_file(path, what, hint)
    with open(p, "rb") as f:
        head = f.read(8)
    if not head:
        raise InputError(f"{what} {path} is empty (0 bytes); expected a NetCDF file ({hint}).")
    if head[:4] not in _NETCDF3 and head != _HDF5:
        raise InputError(
            f"{what} {path} is not a NetCDF file (it starts with {head!r}; NetCDF-3 files start with "
            f"b'CDF', NetCDF-4 files with {_HDF5!r}); {hint}."
        )
    try:
        xr.open_dataset(p).close()
    except _READ_ERRORS as err:
        why = (
            "a NetCDF-4 (HDF5) file: it may be truncated or damaged, or an HDF5 file that is not NetCDF"
            if head == _HDF5
            else "it may be truncated or damaged"
        )
        msg = str(err) if len(str(err)) <= 160 else str(err)[:157] + "..."
        raise InputError(
            f"{what} {path} is a NetCDF file that cannot be read ({type(err).__name__}: {msg}): {why}; "
            f"write it again ({hint})."
        ) from None
    return p


def write_netcdf(ds, path) -> str:
    """Write the Dataset ``ds`` to ``path`` so that ``xarray.open_dataset`` opens it again: a
    NetCDF-4 (HDF5) file, its big variables compressed, ``units`` on the run's variables
    (:func:`seakeep.sim.runfile.write_run`; a hydro dataset or a radiation model carries its own);
    returns "" or a note, for the "wrote" line, of what was left out.

    Variables on a zero-length dimension (``actuator`` (time, actuator_input) of a vessel without
    actuators) hold no values: they are left out, as in the NetCDF-3 files of earlier versions (a
    NetCDF-3 header gives the record dimension the length 0, so such a file was unreadable), and
    the attribute ``empty_variables`` lists them with their dimensions, e.g.
    ``"actuator(time, actuator_input) command(time, actuator_input) actuator_input(actuator_input)"``.
    """
    empty = {d for d, n in ds.sizes.items() if n == 0}
    dropped = [name for name, v in ds.variables.items() if empty & set(v.dims)]
    out = ds
    if dropped:
        listed = " ".join(f"{n}({', '.join(ds.variables[n].dims)})" for n in dropped)
        out = ds.drop_vars(dropped).assign_attrs(empty_variables=listed)
    write_run(out, path)
    if not dropped:
        return ""
    return (
        f" (without {', '.join(dropped)}: the dimension {', '.join(sorted(empty))} has length 0; left "
        "out as NetCDF-3 files could not store it; the attribute empty_variables lists them)"
    )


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
        hull = Hull.from_file(check_input_file(args.file, "the hull offsets file", "docs/hull_format.md"))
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
