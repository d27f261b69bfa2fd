"""Logging sinks of a run: the :class:`Recorder` interface, the MCAP and the rerun sinks."""

from seakeep.sim.recorders.base import CHANNELS, Recorder, RunHeader
from seakeep.sim.recorders.mcap import McapRecorder
from seakeep.sim.recorders.rerun import RerunRecorder

__all__ = ["Recorder", "RunHeader", "CHANNELS", "McapRecorder", "RerunRecorder"]
