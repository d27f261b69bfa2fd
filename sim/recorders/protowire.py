"""Protobuf messages for a block of samples at once, in numpy (https://protobuf.dev/programming-guides/encoding).

A seakeep data message (``seakeep.Motions``, …) is a ``time`` double and nested messages of
doubles, every field always written (proto3 parsers accept explicit zeros), so its wire bytes
have one layout for the whole run: a template of tags and lengths with 8-byte slots for the
floats. :class:`FixedLayout` fills the slots of k messages with one fancy assignment and reads
them back the same way; no Python runs per message. ``foxglove.FrameTransform`` holds a
``google.protobuf.Timestamp`` (two varints, of varying length), so :func:`frame_transforms`
builds its rows at their widest and drops the padding with a mask.

The schemas go into the MCAP file as ``FileDescriptorSet`` s (the ``protobuf`` schema encoding
of the MCAP spec): the Foxglove ones from the official ``foxglove-schemas-protobuf`` package,
seakeep's built per run (their field names are the run's DOFs, actuator inputs and points), with
each field's units as its leading comment.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from seakeep.errors import InputError

__all__ = [
    "FixedLayout",
    "varints",
    "frame_transforms",
    "field_names",
    "descriptor_set",
    "seakeep_descriptor_set",
]

_DOUBLE, _LEN, _VARINT = 1, 2, 0


def _varint(v: int) -> bytes:
    out = bytearray()
    while True:
        b, v = v & 0x7F, v >> 7
        out.append(b | (0x80 if v else 0))
        if not v:
            return bytes(out)


def _key(number: int, wire: int) -> bytes:
    return _varint(number << 3 | wire)


def varints(values, width: int) -> tuple:
    """Varints of the non-negative integers ``values`` (k,) (< 2⁶³) as rows (k, ``width``) uint8
    and their lengths (k,) (the bytes past a row's length are zero)."""
    v = np.asarray(values, np.int64)[:, None]
    shifts = 7 * np.arange(width)
    n = 1 + (v >= np.left_shift(1, shifts[1:] % 63)).sum(axis=1)
    rows = ((v >> shifts) & 0x7F).astype(np.uint8)
    col = np.arange(width)[None, :]
    rows[col < (n - 1)[:, None]] |= 0x80
    rows[col >= n[:, None]] = 0
    return rows, n


@dataclass(frozen=True)
class FixedLayout:
    """The wire layout of a message of doubles: ``template`` (L,) uint8 and the byte offset of
    each float's 8-byte slot, ``slots`` (w,), in the order of the values' columns.

    Build one with :meth:`of` from the fields: ``[(number, None)]`` for a double,
    ``[(number, m)]`` for a nested message of m doubles numbered 1 … m.
    """

    template: np.ndarray
    slots: np.ndarray

    @classmethod
    def of(cls, fields) -> "FixedLayout":
        out, slots = bytearray(), []
        for number, m in fields:
            if m is None:
                out += _key(number, _DOUBLE)
                slots.append(len(out))
                out += bytes(8)
                continue
            body = bytearray()
            inner = []
            for j in range(1, m + 1):
                body += _key(j, _DOUBLE)
                inner.append(len(body))
                body += bytes(8)
            out += _key(number, _LEN) + _varint(len(body))
            slots += [len(out) + s for s in inner]
            out += body
        return cls(template=np.frombuffer(bytes(out), np.uint8).copy(), slots=np.array(slots, np.int64))

    @property
    def size(self) -> int:
        return int(self.template.size)

    def _index(self) -> np.ndarray:
        return (self.slots[:, None] + np.arange(8)[None, :]).ravel()

    def encode(self, values) -> np.ndarray:
        """k messages (k, L) uint8 of ``values`` (k, w) float64 (each column into its slots
        through a structured view of the rows: w strided copies)."""
        v = np.asarray(values, float)
        k = v.shape[0]
        rows = np.empty((k, self.size), np.uint8)
        rows[:] = self.template
        view = rows.view(self._slots_dtype()).reshape(k)
        for j in range(self.slots.size):
            view[f"v{j}"] = v[:, j]
        return rows

    def _slots_dtype(self) -> np.dtype:
        return np.dtype(
            {
                "names": [f"v{j}" for j in range(self.slots.size)],
                "formats": ["<f8"] * self.slots.size,
                "offsets": self.slots.tolist(),
                "itemsize": self.size,
            }
        )

    def decode(self, rows) -> np.ndarray:
        """The values (k, w) of k messages (k, L) uint8 in this layout; raises ``ValueError``
        when a row's tags and lengths are not the template's."""
        rows = np.asarray(rows, np.uint8)
        fixed = np.ones(self.size, bool)
        fixed[self._index()] = False
        if rows.shape[1] != self.size or not (rows[:, fixed] == self.template[fixed]).all():
            raise ValueError("the messages are not in the expected layout")
        return np.ascontiguousarray(rows[:, self._index()]).view("<f8").reshape(rows.shape[0], -1)


def _string(number: int, s: str) -> bytes:
    b = s.encode()
    return _key(number, _LEN) + _varint(len(b)) + b


#: the translation (4) and rotation (5) of foxglove.FrameTransform after its frame ids
_TRANSFORM_TAIL = FixedLayout.of([(4, 3), (5, 4)])
_FRAMES = _string(2, "world") + _string(3, "vessel")
#: an unknown field (number 15, bytes) after the Timestamp that pads the two varints to one width
_PAD_KEY = _key(15, _LEN)[0]


def frame_transforms(ns, values) -> np.ndarray:
    """``foxglove.FrameTransform`` messages of the vessel frame in ``world``, one width for all:
    rows (k, W) uint8, for times ``ns`` (k,) [ns] and ``values`` (k, 7): translation x, y, z [m],
    rotation quaternion x, y, z, w.

    The Timestamp's seconds and nanos are varints (1–5 bytes each: int64 ns reach 2⁶³ ns, under
    2³⁵ s); an unknown field after it (number 15, a string of zeros) takes up the rest of 10
    bytes, so every message has the same length and a block of them is one array. Unknown fields
    are part of the wire format: every parser skips them (the tests decode with protobuf's
    runtime and with protobufjs, as Foxglove does)."""
    ns = np.asarray(ns, np.int64)
    k = ns.size
    sec, sec_n = varints(ns // 1_000_000_000, 5)
    nsec, nsec_n = varints(ns % 1_000_000_000, 5)
    pad = 10 - sec_n - nsec_n
    wide = np.zeros((k, 3 + 5 + 1 + 5 + 2 + 10), np.uint8)
    wide[:, 0], wide[:, 1], wide[:, 2] = _key(1, _LEN)[0], 2 + sec_n + nsec_n, _key(1, _VARINT)[0]
    wide[:, 3:8], wide[:, 8], wide[:, 9:14] = sec, _key(2, _VARINT)[0], nsec
    wide[:, 14], wide[:, 15] = _PAD_KEY, pad
    keep = np.ones(wide.shape, bool)
    keep[:, 3:8] = np.arange(5)[None, :] < sec_n[:, None]
    keep[:, 9:14] = np.arange(5)[None, :] < nsec_n[:, None]
    keep[:, 16:] = np.arange(10)[None, :] < pad[:, None]
    head = wide[keep].reshape(k, 16)  # 3 + seconds + 1 + nanos + 2 + padding
    frames = np.broadcast_to(np.frombuffer(_FRAMES, np.uint8), (k, len(_FRAMES)))
    return np.hstack([head, frames, _TRANSFORM_TAIL.encode(values)])


def field_names(names) -> tuple:
    """``names`` (DOFs, actuator inputs, points) as protobuf field names: characters other than
    letters, digits and ``_`` become ``_``, a leading digit gets a ``_``. Raises
    :class:`~seakeep.errors.InputError` when two names become one."""
    out = []
    for n in names:
        s = re.sub(r"[^A-Za-z0-9_]", "_", str(n)) or "_"
        out.append("_" + s if s[0].isdigit() else s)
    if len(set(out)) != len(out):
        raise InputError(
            f"the names {list(names)} give the same message field twice ({out}); rename them so "
            "that they differ in letters, digits or '_'."
        )
    return tuple(out)


def descriptor_set(message_class) -> bytes:
    """The ``FileDescriptorSet`` of a generated protobuf message class and every file it imports
    (dependencies first), serialised: the MCAP ``protobuf`` schema data."""
    from google.protobuf import descriptor_pb2  # the protobuf runtime: loaded when a log is written

    files, seen = [], set()

    def add(fd):
        if fd.name in seen:
            return
        for dep in fd.dependencies:
            add(dep)
        seen.add(fd.name)
        proto = descriptor_pb2.FileDescriptorProto()
        fd.CopyToProto(proto)
        files.append(proto)

    add(message_class.DESCRIPTOR.file)
    return descriptor_pb2.FileDescriptorSet(file=files).SerializeToString()


def seakeep_descriptor_set(name: str, fields, groups: dict, docs: dict) -> bytes:
    """The ``FileDescriptorSet`` of one seakeep data message ``seakeep.<name>``: ``fields`` is
    [(field name, group or None)] (None: a double; a group: a nested message whose double fields
    are ``groups[group]``, a tuple of names), ``docs`` {field name: its units and signs}, kept as
    the fields' leading comments."""
    from google.protobuf import descriptor_pb2  # the protobuf runtime: loaded when a log is written

    f = descriptor_pb2.FileDescriptorProto(name=f"seakeep/{name}.proto", package="seakeep", syntax="proto3")
    double = descriptor_pb2.FieldDescriptorProto.TYPE_DOUBLE
    msg = descriptor_pb2.FieldDescriptorProto.TYPE_MESSAGE
    optional = descriptor_pb2.FieldDescriptorProto.LABEL_OPTIONAL
    top = f.message_type.add(name=name)
    for i, (field, group) in enumerate(fields, start=1):
        kind = {"type": double} if group is None else {"type": msg, "type_name": f".seakeep.{name}.{group}"}
        top.field.add(name=field, number=i, label=optional, **kind)
        loc = f.source_code_info.location.add(path=[4, 0, 2, i - 1], span=[0, 0, 0])
        loc.leading_comments = " " + docs.get(field, "")
    for group in dict.fromkeys(g for _, g in fields if g is not None):
        nested = top.nested_type.add(name=group)
        for j, key in enumerate(groups[group], start=1):
            nested.field.add(name=key, number=j, label=optional, type=double)
    return descriptor_pb2.FileDescriptorSet(file=[f]).SerializeToString()
