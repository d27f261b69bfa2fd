"""``seakeep simulate``: a time-domain run from a TOML configuration (:mod:`seakeep.cli.config`)."""

from __future__ import annotations

import numpy as np

from seakeep.cli.common import print_summary, recorders
from seakeep.cli.config import SimulationConfig
from seakeep.errors import InputError
from seakeep.hydro import Hull, MassProperties
from seakeep.sim import Sea, VesselModel, default_trim_tabs, default_vessel, simulate
from seakeep.sim.vessel import DEFAULT_SCALE

__all__ = ["run", "vessel_of", "sea_of"]


def vessel_of(cfg: SimulationConfig):
    """The vessel model of a configuration: the built-in 40 m vessel, or a hull file's; and its hull
    (or None)."""
    ves = cfg.vessel
    hull = None if ves.hull is None else Hull.from_file(ves.hull)
    length = Hull.default(scale=DEFAULT_SCALE).length if hull is None else hull.length
    common = dict(
        forward_speed=ves.forward_speed(length),
        theory=ves.theory,
        dofs=ves.dofs,
        headings=(cfg.sea.direction,),
        course_keeping=ves.course_keeping,
        progress=True,
    )
    if hull is None:
        return default_vessel(**common), None
    mass = MassProperties.from_displacement(hull, vcg=ves.vcg)
    tabs = (default_trim_tabs(hull),) if hull.transom else ()
    return VesselModel.build(hull, mass=mass, actuators=tabs, **common), hull


def sea_of(cfg: SimulationConfig) -> Sea:
    """The sea of a configuration."""
    s = cfg.sea
    if s.kind == "regular":
        return Sea.regular(amplitude=s.amplitude, omega=s.omega, direction=s.direction)
    return Sea.jonswap(hs=s.hs, tp=s.tp, gamma=s.gamma, direction=s.direction, spreading=s.spreading)


def _controller(cfg: SimulationConfig, vessel):
    """None (actuators at rest) or a controller holding every actuator input at the deflection."""
    if cfg.controller.kind == "none":
        return None
    if not vessel.actuators:
        raise InputError(
            f"{cfg.path}: [controller] kind = 'fixed' but the vessel has no actuators (no transom)."
        )
    cmd = [np.full(a.n_inputs, cfg.controller.deflection) for a in vessel.actuators]
    return lambda state: cmd


def run(args) -> int:
    cfg = SimulationConfig.from_toml(args.config)
    vessel, hull = vessel_of(cfg)
    out = cfg.outputs
    result = simulate(
        vessel,
        sea_of(cfg),
        duration=cfg.run.duration,
        dt=cfg.run.dt,
        seed=cfg.run.seed,
        n_components=cfg.run.n_components,
        controller=_controller(cfg, vessel),
        points=out.points,
        progress=not args.quiet,
        recorders=recorders(args),
    )
    if out.variables is not None:
        missing = sorted(set(out.variables) - set(result.data_vars))
        if missing:
            raise InputError(
                f"{args.config}: [outputs] variables {missing} are not in a run; it has "
                f"{sorted(result.data_vars)}."
            )
    name = "the built-in 40 m vessel" if hull is None else f"{hull.name} (L = {hull.length:.3g} m)"
    print(
        f"{args.config}: {name} at U = {vessel.forward_speed:.3g} m/s, "
        f"{vessel.sources['radiation']} radiation, {cfg.sea.kind} sea; {result.sizes['time']} steps"
    )
    print_summary(result)
    if args.output:
        (result[list(out.variables)] if out.variables is not None else result).to_netcdf(args.output)
        print(f"wrote {args.output}")
    for path in (args.mcap, args.rrd):
        if path:
            print(f"wrote {path}")
    return 0
