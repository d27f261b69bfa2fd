"""A fast reader of the MCAP files :mod:`seakeep.sim.recorders.mcapio` writes (https://mcap.dev/spec).

The file is walked record by record at the top level only (a few records a chunk); each chunk
is decompressed (its CRC checked) and its messages are found from its MessageIndex records, so
a channel's messages are gathered from the decompressed chunks with numpy, not parsed one by
one. A chunk whose indexes were cut off (the file of a killed run ends there) is walked message
by message instead. Reading stops at the first incomplete or damaged record: everything before
it is kept, and :attr:`McapContents.complete` says whether the file reached its DataEnd.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, field

import numpy as np

from seakeep.sim.recorders.mcapio import MAGIC

__all__ = ["McapContents", "read_mcap"]

_OP_SCHEMA, _OP_CHANNEL, _OP_MESSAGE, _OP_CHUNK, _OP_INDEX, _OP_META, _OP_DATA_END = 3, 4, 5, 6, 7, 12, 15
#: bytes before a Message record's data: opcode, length, channel, sequence, log and publish time
_HEAD = 31


def _str(buf, pos):
    (n,) = struct.unpack_from("<I", buf, pos)
    return bytes(buf[pos + 4 : pos + 4 + n]).decode(), pos + 4 + n


def _map(buf, pos):
    (n,) = struct.unpack_from("<I", buf, pos)
    end, pos, out = pos + 4 + n, pos + 4, {}
    while pos < end:
        k, pos = _str(buf, pos)
        v, pos = _str(buf, pos)
        out[k] = v
    return out, end


@dataclass
class _Chunk:
    data: np.ndarray
    index: dict = field(default_factory=dict)  # channel id -> (log times, offsets)
    indexed: bool = False


@dataclass(frozen=True)
class McapContents:
    """What a file held: ``metadata`` {name: {key: value}}, ``channels`` {topic: (channel id,
    schema name, schema encoding, message encoding)}, ``complete`` (the file reached its DataEnd
    undamaged and ends with its footer's magic), and the messages of each channel (:meth:`payloads`)."""

    metadata: dict
    channels: dict
    complete: bool
    chunks: tuple

    def payloads(self, topic: str) -> tuple:
        """(log times (m,) [ns], payloads (m, W) uint8) of ``topic``'s messages, in time order,
        when all have one length W; (log times, [bytes …]) otherwise; empty when none."""
        if topic not in self.channels:
            return np.zeros(0, np.int64), np.zeros((0, 0), np.uint8)
        cid = self.channels[topic][0]
        parts = [(c.data, *c.index[cid]) for c in self.chunks if cid in c.index]
        if not parts:
            return np.zeros(0, np.int64), np.zeros((0, 0), np.uint8)
        times = np.concatenate([p[1] for p in parts])
        lengths = np.concatenate([record_lengths(d, o) for d, _, o in parts])
        order = np.argsort(times, kind="stable")
        if np.all(lengths == lengths[0]):
            w = int(lengths[0]) + 9 - _HEAD
            rows = np.concatenate([d[o[:, None] + _HEAD + np.arange(w)] for d, _, o in parts])
            return times[order], rows[order]
        flat = [
            d[o + _HEAD : o + 9 + n].tobytes()
            for d, _, offs in parts
            for o, n in zip(offs, record_lengths(d, offs))
        ]
        return times[order], [flat[i] for i in order]


def record_lengths(data: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """The record lengths (the 8-byte field after the opcode) of the records at ``offsets``."""
    idx = offsets[:, None] + 1 + np.arange(8)
    return np.ascontiguousarray(data[idx]).view("<u8").ravel().astype(np.int64)


def _walk(data: np.ndarray) -> dict:
    """{channel id: (log times, offsets)} of a chunk's records, walked one by one."""
    buf, pos, out = data.tobytes(), 0, {}
    while pos + _HEAD <= len(buf):
        op, n, cid, _, t = struct.unpack_from("<BQHIQ", buf, pos)
        if op == _OP_MESSAGE:
            out.setdefault(cid, ([], []))
            out[cid][0].append(t)
            out[cid][1].append(pos)
        pos += 9 + n
    return {c: (np.array(t, np.int64), np.array(o, np.int64)) for c, (t, o) in out.items()}


def _chunk(buf, pos) -> _Chunk:
    _, _, size, crc = struct.unpack_from("<QQQI", buf, pos)
    compression, pos = _str(buf, pos + 28)
    (n,) = struct.unpack_from("<Q", buf, pos)
    raw = bytes(buf[pos + 8 : pos + 8 + n])
    if compression == "zstd":
        import zstandard  # the MCAP files' compressor: loaded with the reader

        try:
            raw = zstandard.ZstdDecompressor().decompress(raw, max_output_size=size)
        except zstandard.ZstdError as err:
            raise ValueError(f"a damaged chunk ({err})") from err
    elif compression:
        raise ValueError(f"chunk compression {compression!r}")
    if len(raw) != size or (crc and zlib.crc32(raw) != crc):
        raise ValueError("chunk CRC or size mismatch")
    return _Chunk(data=np.frombuffer(raw, np.uint8))


def read_mcap(path) -> McapContents:
    """The metadata, channels and messages of the MCAP file ``path`` (see the module notes);
    raises ``ValueError`` when it does not start with the MCAP magic."""
    with open(path, "rb") as f:
        buf = memoryview(f.read())
    if bytes(buf[: len(MAGIC)]) != MAGIC:
        raise ValueError(f"not an MCAP file: it starts with {bytes(buf[:8])!r}")
    schemas, channels, meta, chunks = {}, {}, {}, []
    pos, complete, size = len(MAGIC), False, len(buf)
    while pos + 9 <= size:
        op, n = struct.unpack_from("<BQ", buf, pos)
        body, end = pos + 9, pos + 9 + n
        if end > size:
            break
        try:
            if chunks and not chunks[-1].indexed and op != _OP_INDEX:
                chunks[-1].indexed = True  # a record after the chunk's indexes: they are whole
            if op == _OP_SCHEMA:
                (sid,) = struct.unpack_from("<H", buf, body)
                name, p = _str(buf, body + 2)
                schemas[sid] = (name, _str(buf, p)[0])
            elif op == _OP_CHANNEL:
                cid, sid = struct.unpack_from("<HH", buf, body)
                topic, p = _str(buf, body + 4)
                channels[topic] = (cid, *schemas.get(sid, ("", "")), _str(buf, p)[0])
            elif op == _OP_CHUNK:
                chunks.append(_chunk(buf, body))
            elif op == _OP_INDEX:
                cid, m = struct.unpack_from("<HI", buf, body)
                pairs = np.frombuffer(buf, "<u8", count=2 * (m // 16), offset=body + 6).reshape(-1, 2)
                chunks[-1].index[cid] = (pairs[:, 0].astype(np.int64), pairs[:, 1].astype(np.int64))
            elif op == _OP_META:
                name, p = _str(buf, body)
                meta[name] = _map(buf, p)[0]
            elif op == _OP_DATA_END:  # whole when the summary and footer follow in full
                complete = size >= 2 * len(MAGIC) + 9 and bytes(buf[-len(MAGIC) :]) == MAGIC
                break
        except (ValueError, struct.error, IndexError):
            break
        pos = end
    for c in chunks:
        if not c.indexed:
            c.index = _walk(c.data)
    return McapContents(metadata=meta, channels=channels, complete=complete, chunks=tuple(chunks))
