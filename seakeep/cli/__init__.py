"""seakeep.cli — the ``seakeep`` command line: the roof of the package (no physics here).

One module per command, each with ``add_parser(sub)`` and the function the command runs:

hull
    A hull's particulars and hydrostatics (table or JSON), its body plan.
hydro
    Hydrodynamics into a hydro dataset (NetCDF), RAOs, plots.
fit
    A state-space radiation model of a hydro dataset, with its fit report.
simulate
    A time-domain run from a TOML configuration (read by :mod:`seakeep.cli.config` into frozen
    config objects).
replay
    A logged run: summary, conversion to rerun, re-simulation.
env
    The reference controllers against passive tabs on seeded episodes.
demo
    The whole pipeline on the built-in vessel.

:mod:`seakeep.cli.common` holds what several commands share (among it the checks of input and
output paths every command makes before any work, and the NetCDF writer), :mod:`seakeep.cli.tomlcheck`
the type-checked reading of TOML tables, :mod:`seakeep.cli.parser` the arguments and
:mod:`seakeep.cli.main` the entry point.
"""

from seakeep.cli.main import main

__all__ = ["main"]
