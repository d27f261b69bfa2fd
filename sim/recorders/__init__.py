"""Logging sinks of a run: the :class:`Recorder` interface and the MCAP sink."""

from seakeep.sim.recorders.base import CHANNELS, Recorder, RunHeader
from seakeep.sim.recorders.mcap import McapRecorder

__all__ = ["Recorder", "RunHeader", "CHANNELS", "McapRecorder"]
