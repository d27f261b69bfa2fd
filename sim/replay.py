"""Reading run logs back: :func:`read_log` → the Dataset :func:`~seakeep.sim.simulate` returns.

The MCAP file is read with the non-seeking reader in file order (``log_time_order=False``), so a
file cut short — a killed run — still gives every complete chunk; how much was lost is said in a
:class:`~seakeep.errors.SeakeepWarning` (the run's length from its header against the samples
recovered). A file that is not MCAP, or not a seakeep run, raises
:class:`~seakeep.errors.LogFileError` (a ``ValueError``).
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import xarray as xr

from seakeep.errors import LogFileError, SeakeepWarning
from seakeep.sim.recorders.mcap import _OUT, TOPICS

__all__ = ["read_log"]

_MAGIC = b"\x89MCAP0\r\n"


def read_log(path) -> xr.Dataset:
    """The run logged in the MCAP file ``path`` as an xarray Dataset (the variables and
    coordinates of :func:`~seakeep.sim.simulate`; float64 values exact)."""
    import struct

    import zstandard
    from mcap.exceptions import McapError
    from mcap.reader import NonSeekingReader

    damaged = (McapError, EOFError, ValueError, OSError, KeyError, struct.error, zstandard.ZstdError)

    path = Path(path)
    with open(path, "rb") as f:
        head = f.read(len(_MAGIC))
        if head != _MAGIC:
            raise LogFileError(f"{path}: not an MCAP file (it starts with {head[:8]!r}, MCAP files with "
                               f"{_MAGIC!r}); give a log written by seakeep (McapRecorder, seakeep simulate --mcap).")
        f.seek(0)
        reader = NonSeekingReader(f, validate_crcs=True)
        meta, rows, complete = {}, {t: [] for t in TOPICS}, True
        try:
            for rec in reader.iter_metadata():
                meta[rec.name] = dict(rec.metadata)
        except damaged:
            complete = False
        f.seek(0)
        reader = NonSeekingReader(f, validate_crcs=True)
        try:
            for _, channel, message in reader.iter_messages(log_time_order=False):
                if channel.topic in rows and channel.topic != "/vessel/pose":
                    rows[channel.topic].append(json.loads(message.data))
        except damaged:
            complete = False
    if "seakeep.run" not in meta:
        raise LogFileError(f"{path}: an MCAP file without the seakeep.run metadata record — not a seakeep run log, "
                           "or cut before its header; nothing to read.")
    header = json.loads(meta["seakeep.run"]["header"])
    attrs = json.loads(meta["seakeep.run"]["attrs"])
    dofs, inputs, points = header["dofs"], header["actuator_inputs"], header["points"]
    n = min(len(r) for t, r in rows.items() if t != "/vessel/pose" and (t not in ("/actuators", "/controller") or inputs))
    keys = {"position": dofs, "velocity": dofs, "acceleration": dofs, "force": dofs, "wave_elevation": None,
            "actuator": inputs, "command": inputs, "vertical_acceleration": list(points)}
    data = {}
    for topic, (_, cols) in TOPICS.items():
        for c in cols:
            msgs = rows[topic][:n]
            k = keys[c]
            if k is None:
                data[c] = (("time",), np.array([m[_OUT.get(c, c)] for m in msgs], float))
            elif not k:
                data[c] = (("time", "actuator_input"), np.zeros((n, 0)))
            else:
                dim = {"position": "dof", "velocity": "dof", "acceleration": "dof", "force": "dof",
                       "actuator": "actuator_input", "command": "actuator_input", "vertical_acceleration": "point"}[c]
                data[c] = (("time", dim), np.array([[m[_OUT.get(c, c)][name] for name in k] for m in msgs], float)
                           .reshape(n, len(k)))
    t = np.array([m["time"] for m in rows["/motions"][:n]], float)
    if "seakeep.summary" in meta:
        for name in ("msi", "msdv"):
            data[name] = (("point",), np.array([np.nan if v is None else v for v in
                                                json.loads(meta["seakeep.summary"][name])], float))
    expected = attrs.get("n_samples")
    if not complete or "seakeep.summary" not in meta:
        total = f" of {expected}" if expected else ""
        warnings.warn(f"{path}: the log is incomplete (cut short or damaged); recovered {n}{total} samples "
                      f"({t[-1] if n else 0.0:.6g} s of simulated time) from its complete chunks.", SeakeepWarning,
                      stacklevel=2)
    return xr.Dataset(data, coords={"time": t, "dof": dofs, "actuator_input": inputs, "point": list(points),
                                    "point_x": ("point", [float(v[0]) for v in points.values()]),
                                    "point_y": ("point", [float(v[1]) for v in points.values()])}, attrs=attrs)
