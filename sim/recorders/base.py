"""The recorder interface: what a simulation hands to its logging sinks.

A run is written as a header (:class:`RunHeader`: the axes, units and the configuration), then
blocks of whole columns (:meth:`Recorder.write`: many samples of every channel per call — never
a call per sample per channel), then a summary; ``close`` is called in any case (normal end, an
exception, Ctrl-C), so a sink can finish its file cleanly. The simulator imports this module
only: the sinks (:mod:`seakeep.sim.recorders.mcap`, …) import their SDKs themselves.
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["RunHeader", "Recorder", "CHANNELS", "OPTIONAL"]

#: Column names of a block, with their axes after ``time``, and units.
CHANNELS = {
    "position": ("dof", "m | rad"),
    "velocity": ("dof", "m/s | rad/s"),
    "acceleration": ("dof", "m/s^2 | rad/s^2"),
    "force": ("dof", "N | N m (waves + actuators)"),
    "wave_elevation": (None, "m (at the vessel-frame origin)"),
    "actuator": ("actuator_input", "rad (deflection)"),
    "command": ("actuator_input", "rad (the controller's output; zero in an open-loop run)"),
    "vertical_acceleration": ("point", "m/s^2"),
}

#: Channels a block may carry besides :data:`CHANNELS` (when the header names their axis).
OPTIONAL = {"reward": ("reward_term", "1 (an env's reward and its terms, per step)")}


@dataclass(frozen=True)
class RunHeader:
    """What a sink needs before the first block.

    ``dofs``, ``actuator_inputs``, ``points`` ({name: (x, y)} [m]) name the columns' axes;
    ``dt`` [s]; ``attrs`` the run's attributes (as :func:`~seakeep.sim.simulate` sets them);
    ``config`` a JSON-serialisable description of the run (vessel, sea, seed, package version);
    ``mesh`` the hull's (vertices (V, 3) [m], triangles (F, 3)) in the vessel frame, or None;
    ``notes`` the warnings raised while the run was set up; ``wave_field`` the realization's
    ``surface_patch``: (x (V,), y (V,)) [m] → (t (F,) → η (F, V) [m]) at vessel-frame points, or
    None in calm water; ``reward_terms`` the names of the reward columns (an env's), or ().
    """

    dofs: tuple
    actuator_inputs: tuple
    points: dict
    dt: float
    attrs: dict = field(default_factory=dict)
    config: dict = field(default_factory=dict)
    mesh: tuple | None = None
    notes: tuple = ()
    wave_field: object = None
    reward_terms: tuple = ()


class Recorder:
    """Base class of the logging sinks (every method optional to override).

    Call order: ``start(header)``, ``write(block)`` any number of times with consecutive time
    ranges (``block["time"]`` (k,) [s] and the :data:`CHANNELS` columns, each (k, …)),
    ``finish(summary)`` on a complete run (``summary``: ``msi`` and ``msdv`` per point), and
    ``close()`` always, last.
    """

    def start(self, header: RunHeader) -> None:
        pass

    def write(self, block: dict) -> None:
        pass

    def finish(self, summary: dict) -> None:
        pass

    def close(self) -> None:
        pass
