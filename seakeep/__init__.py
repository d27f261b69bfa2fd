"""seakeep — seakeeping of fast ships in the time domain.

Parts (one namespace; dependencies point one way, ``cli → envs → sim → retardation → hydro →
seakeep``, checked by ``tests/test_architecture.py``):

- :mod:`seakeep.hydro` — hull geometry and hydrostatics, the 2D section solver and the strip
  theories (ordinary, Salvesen–Tuck–Faltinsen), the 2.5D high-speed theory of Faltinsen & Zhao
  (1991), the hydro dataset;
- :mod:`seakeep.retardation` — retardation functions, A∞ and state-space radiation models;
- :mod:`seakeep.sim` — Cummins-equation simulation in waves with ride-control actuators, logs to
  MCAP and rerun, replay;
- :mod:`seakeep.envs` — gymnasium ride-control environments, controllers, evaluation;
- :mod:`seakeep.cli` — the ``seakeep`` command line.

The root holds what every part shares: :mod:`seakeep.conventions` (frames, DOFs, phasor sign,
headings, g, ρ, units), :mod:`seakeep.errors`, :mod:`seakeep.arrays` and
:mod:`seakeep.lazy` (lazy imports of heavy third-party modules). docs/architecture.md
shows the data flow and the object each stage returns.
"""

__version__ = "0.1.0"

__all__ = ["__version__"]
