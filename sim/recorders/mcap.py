"""MCAP sink: a self-describing, chunked, compressed log of a run (Foxglove reads it).

Topics, one per group, protobuf messages (a message per sample; SI units and signs as the
fields' comments in the schemas), ``log_time`` = ``publish_time`` = simulated time in ns:

- ``/motions`` (``seakeep.Motions``): ``time`` [s], ``position``, ``velocity``, ``acceleration``,
  ``force`` — nested messages with a double per DOF (``position.Heave``);
- ``/waves`` (``seakeep.Waves``): ``elevation`` at the vessel-frame origin;
- ``/actuators`` (``seakeep.Actuators``): ``actuator`` (the deflection) keyed by actuator input;
- ``/controller`` (``seakeep.ControllerOutput``): ``command`` keyed by actuator input;
- ``/comfort`` (``seakeep.VerticalAcceleration``): ``vertical_acceleration`` keyed by point;
- ``/reward`` (``seakeep.Reward``, an env's runs only): the reward and its terms, keyed by name;
- ``/vessel/pose`` (``foxglove.FrameTransform``, the official schema): the vessel frame in the ``world`` frame
  (heave as z; roll, pitch, yaw as a quaternion), for Foxglove's 3D panel;
- ``/vessel/hull`` (``foxglove.SceneUpdate``, once): the hull mesh, frame-locked to the vessel;
- ``/log`` (``foxglove.Log``): the run's setup and the warnings raised setting it up.

A metadata record ``seakeep.run`` holds the header (axes, dt, attributes) and the run's
configuration as JSON strings, written before the first message; ``seakeep.summary`` (MSI,
MSDV) at the end. Chunks span at most ``chunk_seconds`` of simulated time, are zstd-compressed
and the full indexes are kept (:mod:`seakeep.sim.recorders.mcapio`, the writer). Floats are
float64 on the wire — exact. The seakeep schemas are built per run (their fields are the run's
names, made protobuf identifiers by :func:`~seakeep.sim.recorders.protowire.field_names`); the
field order follows the run's header, which :func:`~seakeep.sim.read_log` decodes by.
"""

from __future__ import annotations

import importlib
import json
import math
from pathlib import Path

import numpy as np

import seakeep
from seakeep.sim.recorders.base import Recorder, RunHeader
from seakeep.sim.recorders.mcapio import McapFile
from seakeep.sim.recorders.protowire import (
    FixedLayout,
    descriptor_set,
    field_names,
    frame_transforms,
    seakeep_descriptor_set,
)

__all__ = [
    "McapRecorder",
    "TOPICS",
    "GROUPS",
    "message_field",
    "topic_keys",
    "topic_layout",
    "live_topics",
    "foxglove_schema",
]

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
    """The field of a topic's message that carries the block column ``column`` (the column's
    own name, but ``elevation`` for ``wave_elevation``)."""
    return _OUT.get(column, column)


#: the nested message of each column's names (None: a double)
GROUPS = {
    "position": "Dofs",
    "velocity": "Dofs",
    "acceleration": "Dofs",
    "force": "Dofs",
    "wave_elevation": None,
    "actuator": "Inputs",
    "command": "Inputs",
    "vertical_acceleration": "Points",
    "reward": "Terms",
}


def topic_keys(header: RunHeader) -> dict:
    """The names of each column's entries ({column: names or None}) in the run ``header``."""
    dofs, inputs = tuple(header.dofs), tuple(header.actuator_inputs)
    return {
        "position": dofs,
        "velocity": dofs,
        "acceleration": dofs,
        "force": dofs,
        "wave_elevation": None,
        "actuator": inputs,
        "command": inputs,
        "vertical_acceleration": tuple(header.points),
        "reward": tuple(header.reward_terms),
    }


def topic_layout(topic: str, keys: dict) -> FixedLayout:
    """The wire layout of a seakeep data topic's messages: ``time`` (field 1), then the topic's
    columns (fields 2, …), each a double or a nested message of doubles numbered 1 … m in the
    order of ``keys``."""
    cols = TOPICS[topic][1]
    return FixedLayout.of(
        [(1, None)] + [(i + 2, None if keys[c] is None else len(keys[c])) for i, c in enumerate(cols)]
    )


def live_topics(header: RunHeader) -> tuple:
    """The data topics a run has (the actuator topics only with actuators, the reward only with
    reward terms)."""
    return tuple(
        t
        for t in TOPICS
        if not (t in ("/actuators", "/controller") and not header.actuator_inputs)
        and not (t == "/reward" and not header.reward_terms)
    )


def _schema(topic: str, keys: dict) -> bytes:
    name, cols = TOPICS[topic]
    groups = {GROUPS[c]: field_names(keys[c]) for c in cols if keys[c] is not None}
    fields = [("time", None)] + [(message_field(c), GROUPS[c]) for c in cols]
    docs = {"time": "simulated time [s]", **{message_field(c): _DESCRIPTION[c] for c in cols}}
    return seakeep_descriptor_set(name.split(".")[1], fields, groups, docs)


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


def foxglove_schema(name: str):
    """The official Foxglove schema ``foxglove.<name>`` (its generated protobuf class)."""
    return getattr(importlib.import_module(f"foxglove_schemas_protobuf.{name}_pb2"), name)


def _hull_scene(scene_update, vertices, triangles) -> bytes:
    """A ``foxglove.SceneUpdate`` with the hull as one triangle list, frame-locked to the vessel."""
    update = scene_update()
    entity = update.entities.add(frame_id="vessel", id="hull", frame_locked=True)
    tri = entity.triangles.add()
    tri.pose.orientation.w = 1.0
    for x, y, z in np.asarray(vertices, float).tolist():
        tri.points.add(x=x, y=y, z=z)
    tri.color.r, tri.color.g, tri.color.b, tri.color.a = 0.85, 0.35, 0.2, 1.0
    tri.indices.extend(int(i) for i in np.asarray(triangles).ravel())
    return update.SerializeToString()


def _pose(position, dofs) -> np.ndarray:
    """Translation (x, y, z) and quaternion (x, y, z, w) of the vessel frame, (k, 7)."""
    x = np.asarray(position, float)
    get = {
        d: x[:, dofs.index(d)] if d in dofs else np.zeros(x.shape[0])
        for d in ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
    }
    return np.column_stack(
        (get["Surge"], get["Sway"], get["Heave"]) + quaternion(get["Roll"], get["Pitch"], get["Yaw"])
    )


class McapRecorder(Recorder):
    """Write a run to an MCAP file at ``path`` (see the module notes for the topics).

    Parameters
    ----------
    path
        Output file (.mcap).
    chunk_size
        Uncompressed bytes of messages per chunk at most (default 1 MiB).
    chunk_seconds
        Simulated time a chunk spans at most [s] (default 5 s): each chunk is compressed and
        written when full, so a killed run loses at most its last few seconds.
    """

    def __init__(self, path, *, chunk_size: int = 1 << 20, chunk_seconds: float = 5.0):
        self.path = Path(path)
        self.chunk_size = int(chunk_size)
        self.chunk_seconds = float(chunk_seconds)
        self._file = None

    def start(self, header: RunHeader) -> None:
        self._header = header
        self._file = McapFile(
            self.path,
            library=f"seakeep {seakeep.__version__}",
            chunk_size=self.chunk_size,
            chunk_seconds=self.chunk_seconds,
        )
        keys = topic_keys(header)
        self._channels, self._layouts = {}, {}
        for topic in live_topics(header):
            name = TOPICS[topic][0]
            if topic == "/vessel/pose":
                sid = self._file.schema(name, descriptor_set(foxglove_schema("FrameTransform")))
            else:
                sid = self._file.schema(name, _schema(topic, keys))
                self._layouts[topic] = topic_layout(topic, keys)
            self._channels[topic] = self._file.channel(topic, sid)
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
                "encoding": "protobuf",
            },
        )
        self._once(header)

    def _once(self, header: RunHeader) -> None:
        """At t = 0: the hull mesh (Foxglove's 3D panel) and the run's notes (its Log panel)."""
        once = []
        if header.mesh is not None:
            scene = foxglove_schema("SceneUpdate")
            sid = self._file.schema("foxglove.SceneUpdate", descriptor_set(scene))
            once.append((self._file.channel("/vessel/hull", sid), _hull_scene(scene, *header.mesh)))
        log = foxglove_schema("Log")
        log_ch = self._file.channel("/log", self._file.schema("foxglove.Log", descriptor_set(log)))
        a = header.attrs
        lines = [
            (
                log.INFO,
                f"seakeep {seakeep.__version__}: {a.get('radiation_theory', '')} radiation, "
                f"U = {a.get('forward_speed', float('nan')):.4g} m/s, dt = {header.dt:g} s",
            )
        ]
        lines += [(log.WARNING, note) for note in header.notes]
        once += [(log_ch, log(level=lvl, message=m, name="seakeep").SerializeToString()) for lvl, m in lines]
        self._file.messages([c for c, _ in once], [0] * len(once), [m for _, m in once])

    def write(self, block: dict) -> None:
        t = np.asarray(block["time"], float)
        k = t.size
        ns = np.rint(t * 1e9).astype(np.int64)
        topics = []
        for topic, cid in self._channels.items():
            if topic == "/vessel/pose":
                topics.append((cid, frame_transforms(ns, _pose(block["position"], self._header.dofs))))
                continue
            cols = [np.asarray(block[c], float).reshape(k, -1) for c in TOPICS[topic][1]]
            topics.append((cid, self._layouts[topic].encode(np.concatenate([t[:, None], *cols], axis=1))))
        self._file.samples(ns, topics)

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
