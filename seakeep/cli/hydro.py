"""``seakeep hydro``: a hull's hydrodynamics into a hydro dataset (NetCDF), with RAOs and plots."""

from __future__ import annotations

import math

import numpy as np

from seakeep.cli.common import check_outputs, hull_from_args, print_rao_peaks, speed_from_args
from seakeep.conventions import froude_number
from seakeep.errors import InputError
from seakeep.hydro import rao, solve, to_netcdf
from seakeep.hydro.plot import plot_hydro
from seakeep.hydro.solve import radiation_omega_grid

__all__ = ["run", "hydro_run"]


def hydro_run(
    hull, mass, *, speed, theory, nd_min, nd_max, n_omega, headings_deg, rho, g, sections, progress
):
    """Solve a hull over the wave band nd_min..nd_max [ω √(L/g)]; returns (dataset, RAOs or None)."""
    w0 = np.linspace(nd_min, nd_max, n_omega) * math.sqrt(g / hull.length)
    beta = np.radians(np.asarray(headings_deg, dtype=float))
    omega = radiation_omega_grid(w0, beta, speed, g=g)
    ds = solve(
        hull,
        forward_speed=speed,
        omega=omega,
        wave_omega=w0,
        wave_direction=beta,
        theory=theory,
        rho=rho,
        g=g,
        keep_sections=sections,
        progress=progress,
    )
    return ds, (rao(ds, mass) if mass is not None else None)


def _check_band(args) -> None:
    """The wave band of the options, refused before the hull is solved when it is empty or reversed."""
    lo, hi, n = args.omega_min, args.omega_max, args.n_omega
    if n < 1 or not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo <= hi):
        raise InputError(
            f"--omega-min {lo:g} --omega-max {hi:g} --n-omega {n}: expected 0 < omega-min <= omega-max "
            "(as w sqrt(L/g)) and n-omega >= 1; e.g. --omega-min 1 --omega-max 4 --n-omega 40."
        )


def run(args) -> int:
    check_outputs(args)
    _check_band(args)
    hull, mass = hull_from_args(args)
    speed = speed_from_args(args, hull)
    ds, r = hydro_run(
        hull,
        mass,
        speed=speed,
        theory=args.theory,
        nd_min=args.omega_min,
        nd_max=args.omega_max,
        n_omega=args.n_omega,
        headings_deg=args.heading_deg,
        rho=args.rho,
        g=args.g,
        sections=args.sections,
        progress=not args.quiet,
    )
    print(
        f"{hull.name}: {args.theory}, U = {speed:.4g} m/s "
        f"(Fn = {froude_number(speed, hull.length, g=args.g):.3f}), "
        f"{ds.sizes['omega']} frequencies, headings {', '.join(f'{h:g}' for h in args.heading_deg)} deg"
    )
    if args.output:
        print(f"wrote {to_netcdf(ds, args.output)}")
    if r is not None:
        print_rao_peaks(r, g=args.g)
    if args.plot:
        print(f"wrote {plot_hydro(ds, args.plot, rao=r)}")
    return 0
