"""``seakeep replay``: a logged run's summary, its conversion to rerun, and its re-simulation."""

from __future__ import annotations

import sys

from seakeep.cli.common import check_input_file, check_outputs, print_summary
from seakeep.errors import LogFileError
from seakeep.sim.plot import plot_run
from seakeep.sim.replay import read_log, rebuild_sea, resimulate, to_rerun

__all__ = ["run"]


def _plot(log, ds, path) -> None:
    """The run's plot, with the sea's spectrum when the log's metadata describe the sea."""
    try:
        sea, _ = rebuild_sea(log)
    except LogFileError as err:
        sea = None
        print(f"seakeep replay: the sea is not drawn ({err})", file=sys.stderr)
    if ds.sizes["time"] < 40:
        print(f"seakeep replay: {ds.sizes['time']} samples are too few to plot (40 or more)", file=sys.stderr)
        return
    print(f"wrote {plot_run(ds, path, sea=sea)}")


def run(args) -> int:
    check_outputs(args)
    ds = read_log(
        check_input_file(args.log, "the MCAP log", "seakeep simulate CONFIG --mcap RUN.mcap writes one")
    )
    a = ds.attrs
    print(
        f"{args.log}: {ds.sizes['time']} samples "
        f"({float(ds['time'].values[-1]) if ds.sizes['time'] else 0:.6g} s), "
        f"{a.get('radiation_theory', '?')} radiation, U = {float(a.get('forward_speed', 0)):.4g} m/s, "
        f"seed {a.get('seed', -1)}, {'controlled' if a.get('controlled') else 'open loop'}"
    )
    if ds.sizes["time"]:
        print_summary(ds)
    if args.plot:
        _plot(args.log, ds, args.plot)
    if args.rrd or args.viewer:
        to_rerun(args.log, args.rrd, spawn=args.viewer)
        if args.rrd:
            print(f"wrote {args.rrd} (open it with: rerun {args.rrd})")
    if args.resimulate:
        _, _, diff = resimulate(args.log)
        worst = max(diff.values())
        print(
            "resimulated from the log's metadata and commands: largest difference "
            + ", ".join(f"{k} {v:.3g}" for k, v in diff.items())
            + (" — bit-identical" if worst == 0.0 else "")
        )
        if worst > args.tolerance:
            print(
                f"seakeep replay: the run differs from its log by {worst:.3g} "
                f"> --tolerance {args.tolerance:g}",
                file=sys.stderr,
            )
            return 1
    return 0
