"""MCAP sink: a self-describing, chunked, compressed log of a run (Foxglove reads it).

Topics, one per group, JSON messages with a JSON schema each (SI units and signs in the
schemas' descriptions), ``log_time`` = ``publish_time`` = simulated time in ns:

- ``/motions`` (``seakeep.Motions``): ``position``, ``velocity``, ``acceleration``, ``force`` —
  objects keyed by DOF name;
- ``/waves`` (``seakeep.Waves``): ``elevation`` at the vessel-frame origin;
- ``/actuators`` (``seakeep.Actuators``): ``actuator`` (the deflection) keyed by actuator input;
- ``/controller`` (``seakeep.ControllerOutput``): ``command`` keyed by actuator input;
- ``/comfort`` (``seakeep.VerticalAcceleration``): ``vertical_acceleration`` keyed by point;
- ``/reward`` (``seakeep.Reward``, an env's runs only): the reward and its terms, keyed by name;
- ``/vessel/pose`` (``foxglove.FrameTransform``): the vessel frame in the ``world`` frame
  (heave as z; roll, pitch, yaw as a quaternion), for Foxglove's 3D panel;
- ``/vessel/hull`` (``foxglove.SceneUpdate``, once): the hull mesh, frame-locked to the vessel;
- ``/log`` (``foxglove.Log``): the run's setup and the warnings raised setting it up.

A metadata record ``seakeep.run`` holds the header (axes, dt, attributes) and the run's
configuration as JSON strings, written before the first message; ``seakeep.summary`` (MSI,
MSDV) at the end. Chunks are zstd-compressed (``chunk_size`` bytes of messages each) and the
full indexes are kept (:mod:`seakeep.sim.recorders.mcapio`, the writer). Floats are written by
``repr`` — exact for float64.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

import seakeep
from seakeep.sim.recorders.base import Recorder, RunHeader
from seakeep.sim.recorders.mcapio import McapFile

__all__ = ["McapRecorder", "TOPICS", "message_field"]

_NUM = {"type": "number"}

#: topic → (schema name, the block columns it carries)
TOPICS = {
    "/motions": ("seakeep.Motions", ("position", "velocity", "acceleration", "force")),
    "/waves": ("seakeep.Waves", ("wave_elevation",)),
    "/actuators": ("seakeep.Actuators", ("actuator",)),
    "/controller": ("seakeep.ControllerOutput", ("command",)),
    "/comfort": ("seakeep.VerticalAcceleration", ("vertical_acceleration",)),
    "/reward": ("seakeep.Reward", ("reward",)),
    "/vessel/pose": ("foxglove.FrameTransform", ()),
}

_DESCRIPTION = {
    "position": "x per DOF: m (Surge, Sway, Heave) and rad (Roll, Pitch, Yaw); vessel frame x forward, "
    "y port, z up; pitch positive bow down",
    "velocity": "dx/dt per DOF: m/s and rad/s",
    "acceleration": "d2x/dt2 per DOF: m/s^2 and rad/s^2",
    "force": "wave and actuator force per DOF: N and N m",
    "wave_elevation": "wave elevation at the vessel-frame origin: m, positive up",
    "actuator": "actuator deflection per input: rad (trim tabs: positive trailing edge down)",
    "command": "the controller's output per actuator input: rad (the commanded deflection; 0 open loop)",
    "vertical_acceleration": "vertical acceleration at named points of the hull: m/s^2, positive up",
    "reward": "the env's reward and its terms at this step (dimensionless; see seakeep.envs)",
}
_OUT = {"wave_elevation": "elevation"}


def message_field(column: str) -> str:
    """The field of a topic's JSON message that carries the block column ``column`` (the
    column's own name, but ``elevation`` for ``wave_elevation``)."""
    return _OUT.get(column, column)


def _schema(name, cols, keys):
    props = {"time": {"type": "number", "description": "simulated time [s]"}}
    for c in cols:
        if keys[c] is None:
            props[message_field(c)] = {"type": "number", "description": _DESCRIPTION[c]}
        else:
            props[message_field(c)] = {
                "type": "object",
                "description": _DESCRIPTION[c],
                "properties": {k: _NUM for k in keys[c]},
            }
    return {"title": name, "type": "object", "properties": props}


def _frame_transform_schema():
    vec = {"type": "object", "properties": {"x": _NUM, "y": _NUM, "z": _NUM}}
    quat = {"type": "object", "properties": {"x": _NUM, "y": _NUM, "z": _NUM, "w": _NUM}}
    stamp = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
    return {
        "title": "foxglove.FrameTransform",
        "type": "object",
        "description": "the vessel frame (child) in the world frame (parent): heave as z, roll/pitch/yaw as "
        "rotation; world x along the course, z up (pitch positive bow down in seakeep's frame "
        "is a positive rotation about y)",
        "properties": {
            "timestamp": stamp,
            "parent_frame_id": {"type": "string"},
            "child_frame_id": {"type": "string"},
            "translation": vec,
            "rotation": quat,
        },
    }


_TIME = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
_VEC = {"type": "object", "properties": {"x": _NUM, "y": _NUM, "z": _NUM}}
_QUAT = {"type": "object", "properties": {"x": _NUM, "y": _NUM, "z": _NUM, "w": _NUM}}
_COLOR = {"type": "object", "properties": {"r": _NUM, "g": _NUM, "b": _NUM, "a": _NUM}}


def _scene_update_schema():
    """foxglove.SceneUpdate with the parts used here (a triangle list per entity)."""
    tri = {
        "type": "object",
        "properties": {
            "pose": {"type": "object", "properties": {"position": _VEC, "orientation": _QUAT}},
            "points": {"type": "array", "items": _VEC},
            "color": _COLOR,
            "colors": {"type": "array", "items": _COLOR},
            "indices": {"type": "array", "items": {"type": "integer"}},
        },
    }
    arr = {"type": "array", "items": {"type": "object"}}
    entity = {
        "type": "object",
        "properties": {
            "timestamp": _TIME,
            "frame_id": {"type": "string"},
            "id": {"type": "string"},
            "lifetime": _TIME,
            "frame_locked": {"type": "boolean"},
            "metadata": arr,
            "arrows": arr,
            "cubes": arr,
            "spheres": arr,
            "cylinders": arr,
            "lines": arr,
            "triangles": {"type": "array", "items": tri},
            "texts": arr,
            "models": arr,
        },
    }
    return {
        "title": "foxglove.SceneUpdate",
        "type": "object",
        "description": "the hull as a triangle mesh in the vessel frame [m] "
        "(frame-locked: it moves with the pose)",
        "properties": {"deletions": arr, "entities": {"type": "array", "items": entity}},
    }


def _log_schema():
    return {
        "title": "foxglove.Log",
        "type": "object",
        "description": "messages of the run: its setup, and the warnings raised (level 2 info, 3 warning)",
        "properties": {
            "timestamp": _TIME,
            "level": {"type": "integer"},
            "message": {"type": "string"},
            "name": {"type": "string"},
            "file": {"type": "string"},
            "line": {"type": "integer"},
        },
    }


def _hull_scene(vertices, triangles) -> dict:
    pts = [{"x": float(x), "y": float(y), "z": float(z)} for x, y, z in vertices]
    return {
        "deletions": [],
        "entities": [
            {
                "timestamp": {"sec": 0, "nsec": 0},
                "frame_id": "vessel",
                "id": "hull",
                "lifetime": {"sec": 0, "nsec": 0},
                "frame_locked": True,
                "metadata": [],
                "arrows": [],
                "cubes": [],
                "spheres": [],
                "cylinders": [],
                "lines": [],
                "triangles": [
                    {
                        "pose": {
                            "position": {"x": 0.0, "y": 0.0, "z": 0.0},
                            "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0},
                        },
                        "points": pts,
                        "color": {"r": 0.85, "g": 0.35, "b": 0.2, "a": 1.0},
                        "colors": [],
                        "indices": [int(i) for i in np.asarray(triangles).ravel()],
                    }
                ],
                "texts": [],
                "models": [],
            }
        ],
    }


def quaternion(roll, pitch, yaw):
    """(x, y, z, w) of the rotation Rz(yaw) Ry(pitch) Rx(roll), arrays of any shape."""
    cr, sr = np.cos(roll / 2), np.sin(roll / 2)
    cp, sp = np.cos(pitch / 2), np.sin(pitch / 2)
    cy, sy = np.cos(yaw / 2), np.sin(yaw / 2)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def _reprs(a: np.ndarray) -> list:
    """The floats of ``a`` as exact JSON numbers (repr), non-finite ones as null."""
    out = list(map(float.__repr__, a.ravel().tolist()))
    if not np.isfinite(a).all():
        for i in np.flatnonzero(~np.isfinite(a.ravel())):
            out[i] = "null"
    return out


def _template(topic: str, cols, keys) -> str:
    """The JSON text of one message of ``topic`` with %s for each float, in column order."""
    parts = ['"time":%s']
    for c in cols:
        name = message_field(c)
        if keys[c] is None:
            parts.append(f'"{name}":%s')
        else:
            parts.append(f'"{name}":{{' + ",".join(f"{json.dumps(k)}:%s" for k in keys[c]) + "}")
    return "{" + ",".join(parts) + "}"


_POSE = (
    '{"timestamp":{"sec":%d,"nsec":%d},"parent_frame_id":"world","child_frame_id":"vessel",'
    '"translation":{"x":%s,"y":%s,"z":%s},"rotation":{"x":%s,"y":%s,"z":%s,"w":%s}}'
)


class McapRecorder(Recorder):
    """Write a run to an MCAP file at ``path`` (see the module notes for the topics).

    Parameters
    ----------
    path
        Output file (.mcap).
    chunk_size
        Uncompressed bytes of messages per chunk (default 1 MiB): each full chunk is compressed
        and written at once, so a killed run loses at most the chunk it was filling.
    """

    def __init__(self, path, *, chunk_size: int = 1 << 20):
        self.path = Path(path)
        self.chunk_size = int(chunk_size)
        self._file = None

    def start(self, header: RunHeader) -> None:
        self._header = header
        self._file = McapFile(self.path, library=f"seakeep {seakeep.__version__}", chunk_size=self.chunk_size)
        keys = {
            "position": header.dofs,
            "velocity": header.dofs,
            "acceleration": header.dofs,
            "force": header.dofs,
            "wave_elevation": None,
            "actuator": header.actuator_inputs,
            "command": header.actuator_inputs,
            "vertical_acceleration": tuple(header.points),
            "reward": tuple(header.reward_terms),
        }
        self._keys = keys
        self._channels, self._templates = {}, {}
        for topic, (name, cols) in TOPICS.items():
            if topic in ("/actuators", "/controller") and not header.actuator_inputs:
                continue
            if topic == "/reward" and not header.reward_terms:
                continue
            schema = _frame_transform_schema() if topic == "/vessel/pose" else _schema(name, cols, keys)
            sid = self._file.schema(name, json.dumps(schema).encode())
            self._channels[topic] = self._file.channel(topic, sid)
            self._templates[topic] = _POSE if topic == "/vessel/pose" else _template(topic, cols, keys)
        self._file.metadata(
            "seakeep.run",
            {
                "header": json.dumps(
                    {
                        "dofs": list(header.dofs),
                        "actuator_inputs": list(header.actuator_inputs),
                        "points": {k: list(v) for k, v in header.points.items()},
                        "dt": header.dt,
                        "reward_terms": list(header.reward_terms),
                    }
                ),
                "attrs": json.dumps(header.attrs),
                "config": json.dumps(header.config),
                "version": seakeep.__version__,
            },
        )
        # the header first (a file cut early still has it); then, once at t = 0, the hull mesh
        # (Foxglove's 3D panel) and the run's notes (its Log panel)
        once = []
        if header.mesh is not None:
            sid = self._file.schema("foxglove.SceneUpdate", json.dumps(_scene_update_schema()).encode())
            once.append(
                (self._file.channel("/vessel/hull", sid), json.dumps(_hull_scene(*header.mesh)).encode())
            )
        sid = self._file.schema("foxglove.Log", json.dumps(_log_schema()).encode())
        log_ch = self._file.channel("/log", sid)
        lines = [
            (
                2,
                f"seakeep {seakeep.__version__}: {header.attrs.get('radiation_theory', '')} radiation, "
                f"U = {header.attrs.get('forward_speed', float('nan')):.4g} m/s, dt = {header.dt:g} s",
            )
        ]
        lines += [(3, note) for note in header.notes]
        once += [
            (
                log_ch,
                json.dumps(
                    {
                        "timestamp": {"sec": 0, "nsec": 0},
                        "level": lvl,
                        "message": text,
                        "name": "seakeep",
                        "file": "",
                        "line": 0,
                    }
                ).encode(),
            )
            for lvl, text in lines
        ]
        self._file.messages([c for c, _ in once], [0] * len(once), [m for _, m in once])

    def write(self, block: dict) -> None:
        t = np.asarray(block["time"], float)
        k = t.size
        ns = np.rint(t * 1e9).astype(np.int64)
        dofs = self._header.dofs
        ts = _reprs(t)  # once for every topic
        per_topic = []
        for topic, cid in self._channels.items():
            if topic == "/vessel/pose":
                x = np.asarray(block["position"], float)
                get = {
                    d: x[:, dofs.index(d)] if d in dofs else np.zeros(k)
                    for d in ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
                }
                vals = np.column_stack(
                    (get["Surge"], get["Sway"], get["Heave"])
                    + quaternion(get["Roll"], get["Pitch"], get["Yaw"])
                )
                strs = _reprs(vals)
                w = vals.shape[1]
                sec, nsec = (ns // 1_000_000_000).tolist(), (ns % 1_000_000_000).tolist()
                tmpl = self._templates[topic]
                per_topic.append(
                    [(tmpl % (sec[i], nsec[i], *strs[i * w : (i + 1) * w])).encode() for i in range(k)]
                )
                continue
            vals = np.concatenate(
                [np.asarray(block[c], float).reshape(k, -1) for c in TOPICS[topic][1]], axis=1
            )
            strs = _reprs(vals)
            w = vals.shape[1]
            tmpl = self._templates[topic]
            per_topic.append([(tmpl % (ts[i], *strs[i * w : (i + 1) * w])).encode() for i in range(k)])
        # sample by sample, every topic: the file is in time order
        nch = len(per_topic)
        ids = np.tile(np.array(list(self._channels.values()), np.uint16), k)
        times = np.repeat(ns, nch)
        payloads = [m for row in zip(*per_topic) for m in row]
        self._file.messages(ids, times, payloads)

    def finish(self, summary: dict) -> None:
        self._file.metadata(
            "seakeep.summary",
            {
                k: json.dumps([None if not math.isfinite(x) else x for x in map(float, np.ravel(v))])
                for k, v in summary.items()
            },
        )

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None
