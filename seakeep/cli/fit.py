"""``seakeep fit``: a state-space radiation model fitted to a hydro dataset file."""

from __future__ import annotations

from seakeep.hydro import load
from seakeep.retardation import fit_radiation
from seakeep.retardation.plot import plot_fit

__all__ = ["run"]


def run(args) -> int:
    ds = load(args.hydro)
    model = fit_radiation(
        ds, tol=args.tol, max_order=args.max_order, enforce_passivity=args.enforce_passivity
    )
    print(
        f"{args.hydro}: {ds.attrs.get('theory', '?')}, U = {float(ds['forward_speed']):.4g} m/s, "
        f"DOFs {', '.join(model.dofs)}"
    )
    print(model.report.table(model.dofs))
    if args.output:
        model.to_dataset().to_netcdf(args.output)
        print(f"wrote {args.output}")
    if args.plot:
        print(f"wrote {plot_fit(ds, model, args.plot)}")
    return 0
