"""``seakeep fit``: a state-space radiation model fitted to a hydro dataset file."""

from __future__ import annotations

from seakeep.cli.common import check_netcdf_input, check_outputs, write_netcdf
from seakeep.hydro import load
from seakeep.retardation import fit_radiation
from seakeep.retardation.plot import plot_fit

__all__ = ["run"]


def run(args) -> int:
    check_outputs(args)
    ds = load(check_netcdf_input(args.hydro, "the hydro dataset", "seakeep hydro ... -o OUT.nc writes one"))
    model = fit_radiation(
        ds, tol=args.tol, max_order=args.max_order, enforce_passivity=args.enforce_passivity
    )
    print(
        f"{args.hydro}: {ds.attrs.get('theory', '?')}, U = {float(ds['forward_speed']):.4g} m/s, "
        f"DOFs {', '.join(model.dofs)}"
    )
    print(model.report.table(model.dofs))
    if args.output:
        note = write_netcdf(model.to_dataset(), args.output)
        print(f"wrote {args.output}{note}")
    if args.plot:
        print(f"wrote {plot_fit(ds, model, args.plot)}")
    return 0
