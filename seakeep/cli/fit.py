"""``seakeep fit``: a state-space radiation model fitted to a hydro dataset file."""

from __future__ import annotations

from seakeep.cli.common import check_netcdf_input, check_outputs, write_netcdf
from seakeep.hydro import load
from seakeep.retardation import DEFAULT_TOL, fit_radiation
from seakeep.retardation.plot import plot_fit
from seakeep.retardation.report import summary_line

__all__ = ["run"]


def run(args) -> int:
    check_outputs(args)
    ds = load(check_netcdf_input(args.hydro, "the hydro dataset", "seakeep hydro ... -o OUT.nc writes one"))
    tol = DEFAULT_TOL if args.tol is None else args.tol
    model = fit_radiation(ds, tol=tol, max_order=args.max_order, enforce_passivity=args.enforce_passivity)
    print(
        f"{args.hydro}: {ds.attrs.get('theory', '?')}, U = {float(ds['forward_speed']):.4g} m/s, "
        f"DOFs {', '.join(model.dofs)}"
    )
    print(f"fit to R² >= {tol:g} (--tol): {summary_line(model.report, model.dofs)}")
    print(model.report.table(model.dofs))
    if args.output:
        note = write_netcdf(model.to_dataset(), args.output)
        print(f"wrote {args.output}{note}")
    if args.plot:
        print(f"wrote {plot_fit(ds, model, args.plot)}")
    return 0
