"""A run as a tidy table: one row per (sample, field) of every channel, in pandas' long format.

The run is the Dataset :func:`~seakeep.sim.read_log` reads from an MCAP log (or
:func:`~seakeep.sim.simulate` returns: the same variables); :func:`tidy_table` lays its time
series out as the columns

======= ========================================================================================
time    [s]
topic   the MCAP topic the channel is logged on ("/motions", "/waves", "/actuators", ...)
channel the run's variable ("position", "wave_elevation", "vertical_acceleration", ...)
field   the entry: a DOF ("Heave"), an actuator input ("tab_port"), a point ("bow"), a reward
        term, or "elevation" for the wave
value   the sample, float64, exactly the run's
unit    SI: "m", "rad", "m/s", "rad/s", "m/s^2", "rad/s^2", "N", "N m", "1" (the reward)
======= ========================================================================================

for ``groupby``, ``pivot``, plotting libraries that take long data, or a CSV / Parquet file.
Rows are ordered by channel (the order of :data:`~seakeep.sim.recorders.base.CHANNELS`), then
field, then time; ``topic``, ``channel``, ``field`` and ``unit`` are pandas categoricals.
"""

from __future__ import annotations

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError
from seakeep.sim.recorders.base import CHANNELS, OPTIONAL
from seakeep.sim.recorders.mcap import TOPICS, message_field

pd = lazy.module("pandas")
xr = lazy.module("xarray")

__all__ = ["tidy_table", "TIDY_COLUMNS"]

#: The columns of :func:`tidy_table`, in order.
TIDY_COLUMNS = ("time", "topic", "channel", "field", "value", "unit")

_ROTATIONS = ("Roll", "Pitch", "Yaw")
#: channel -> (unit of a translation, unit of a rotation) for the per-DOF channels
_DOF_UNITS = {
    "position": ("m", "rad"),
    "velocity": ("m/s", "rad/s"),
    "acceleration": ("m/s^2", "rad/s^2"),
    "force": ("N", "N m"),
}
_UNITS = {
    "wave_elevation": "m",
    "actuator": "rad",
    "command": "rad",
    "vertical_acceleration": "m/s^2",
    "reward": "1",
}


def _topic_of(channel: str) -> str:
    return next(t for t, (_, cols) in TOPICS.items() if channel in cols)


def _unit(channel: str, field: str) -> str:
    if channel in _DOF_UNITS:
        return _DOF_UNITS[channel][field in _ROTATIONS]
    return _UNITS[channel]


def tidy_table(run: xr.Dataset):
    """Every channel of a run as a long table (see the module notes for its columns).

    Parameters
    ----------
    run
        A run read by :func:`~seakeep.sim.read_log` (or returned by :func:`~seakeep.sim.simulate`).

    Returns
    -------
    pandas.DataFrame
        One row per (sample, field): ``time`` [s], ``topic``, ``channel``, ``field``, ``value``,
        ``unit``. A channel with no fields (the actuators of a vessel without any) has no rows.
        The run's summary values (``msi``, ``msdv``: one per point, not time series) are not in it.

    Examples
    --------
    >>> import xarray as xr
    >>> position = (("time", "dof"), [[0.0, 0.0], [0.1, 0.02]])
    >>> run = xr.Dataset(
    ...     {"position": position, "wave_elevation": ("time", [0.5, 0.4])},
    ...     coords={"time": [0.0, 0.05], "dof": ["Heave", "Pitch"]},
    ... )
    >>> print(tidy_table(run).to_string(index=False))
     time    topic        channel     field  value unit
     0.00 /motions       position     Heave   0.00    m
     0.05 /motions       position     Heave   0.10    m
     0.00 /motions       position     Pitch   0.00  rad
     0.05 /motions       position     Pitch   0.02  rad
     0.00   /waves wave_elevation elevation   0.50    m
     0.05   /waves wave_elevation elevation   0.40    m
    """
    if not isinstance(run, xr.Dataset) or "time" not in run.dims:
        raise InputError(
            f"tidy_table needs a run (an xarray.Dataset on a time dimension, as seakeep.sim.read_log "
            f"returns); got {type(run).__name__}."
        )
    t = np.asarray(run["time"].values, float)
    parts = []
    for channel in (*CHANNELS, *OPTIONAL):
        if channel not in run:
            continue
        da = run[channel]
        if da.dims == ("time",):
            fields, values = [message_field(channel)], np.asarray(da.values, float)[:, None]
        else:
            other = [d for d in da.dims if d != "time"]
            da = da.transpose("time", *other)
            fields = [str(f) for f in run[other[0]].values.tolist()]
            values = np.asarray(da.values, float).reshape(t.size, -1)
        for j, field in enumerate(fields):
            parts.append((channel, field, values[:, j]))
    return _frame(t, parts)


def _categorical(labels: list, n: int, categories=None):
    """The categorical column of ``labels`` (one per part), each repeated ``n`` times."""
    cats = list(dict.fromkeys(labels)) if categories is None else list(categories)
    codes = np.array([cats.index(x) for x in labels], dtype=np.int32)
    return pd.Categorical.from_codes(np.repeat(codes, n), categories=cats)


def _frame(t: np.ndarray, parts: list):
    """The table of ``parts`` [(channel, field, values (T,))] on the times ``t``."""
    n = t.size
    channels = [c for c, _, _ in parts]
    return pd.DataFrame(
        {
            "time": np.tile(t, len(parts)),
            "topic": _categorical([_topic_of(c) for c in channels], n, categories=TOPICS),
            "channel": _categorical(channels, n),
            "field": _categorical([f for _, f, _ in parts], n),
            "value": np.concatenate([v for _, _, v in parts]) if parts else np.zeros(0),
            "unit": _categorical([_unit(c, f) for c, f, _ in parts], n),
        },
        columns=list(TIDY_COLUMNS),
    )
