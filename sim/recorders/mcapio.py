"""A fast MCAP writer for column blocks (the MCAP format, version 0: https://mcap.dev/spec).

Why not the ``mcap`` package's ``Writer``: it builds every record in Python, ~35 µs a message,
so a 600 s run at 100 Hz with five topics (300 000 messages) took 7.5 s to log against 1.5 s to
simulate. Here a block of messages is packed at once — the 31-byte message headers as one numpy
structured array, the JSON payloads by string templates over the floats' ``repr`` — and chunks
are compressed with zstd, each followed by its message indexes; the summary (schemas, channels,
statistics, chunk and metadata indexes, summary offsets) is written on :meth:`McapFile.close`.
Reading stays with the ``mcap`` package (:mod:`seakeep.sim.replay`), and the files are checked
by three independent readers in the tests (mcap's, ``@mcap/core``'s, rerun's).

Layout: magic, Header, the Schema and Channel records, Metadata (the run's header), then
Chunks (each holding only Message records) with their MessageIndex records, Metadata (the
summary), DataEnd, the summary section, Footer, magic. A file cut anywhere keeps every chunk
before the cut readable by a non-seeking reader.
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

__all__ = ["McapFile", "MAGIC"]

MAGIC = b"\x89MCAP0\r\n"

_OP = {
    "header": 0x01,
    "footer": 0x02,
    "schema": 0x03,
    "channel": 0x04,
    "message": 0x05,
    "chunk": 0x06,
    "message_index": 0x07,
    "chunk_index": 0x08,
    "statistics": 0x0B,
    "metadata": 0x0C,
    "metadata_index": 0x0D,
    "summary_offset": 0x0E,
    "data_end": 0x0F,
}

#: a Message record's fixed part: opcode, record length, channel id, sequence, log and publish time
_MSG = np.dtype([("op", "u1"), ("len", "<u8"), ("ch", "<u2"), ("seq", "<u4"), ("log", "<u8"), ("pub", "<u8")])


def _str(s: str) -> bytes:
    b = s.encode()
    return struct.pack("<I", len(b)) + b


def _map(d: dict) -> bytes:
    body = b"".join(_str(k) + _str(v) for k, v in d.items())
    return struct.pack("<I", len(body)) + body


def _record(op: str, body: bytes) -> bytes:
    return struct.pack("<BQ", _OP[op], len(body)) + body


class McapFile:
    """An MCAP file written chunk by chunk.

    Parameters
    ----------
    path
        The file (created or truncated).
    library
        The Header's library string.
    chunk_size
        Uncompressed bytes of messages per chunk; each full chunk is compressed, written and
        flushed to the OS at once.
    level
        zstd compression level.
    """

    def __init__(self, path, *, library: str, chunk_size: int = 1 << 20, level: int = 1):
        import zstandard  # the compressor, loaded when a file is written

        self._path = Path(path).resolve()  # the summary CRC reads the file back: not relative to a later cwd
        self._f = open(self._path, "wb")
        self._zstd = zstandard.ZstdCompressor(level=level)
        self._chunk_size = int(chunk_size)
        self._pos = 0
        self._schemas: list[bytes] = []
        self._channels: list[bytes] = []
        self._chunk_index: list[bytes] = []
        self._meta_index: list[bytes] = []
        self._counts: dict[int, int] = {}
        self._seq: dict[int, int] = {}
        self._t0, self._t1 = None, None
        self._pending: list[
            tuple
        ] = []  # (channel ids (k,), log times (k,), record bytes, record lengths (k,))
        self._pending_bytes = 0
        self._write(MAGIC + _record("header", _str("") + _str(library)))

    def _write(self, b: bytes) -> None:
        self._f.write(b)
        self._pos += len(b)

    # -- schemas, channels, metadata -----------------------------------------------------
    def schema(self, name: str, data: bytes, *, encoding: str = "jsonschema") -> int:
        sid = len(self._schemas) + 1
        rec = _record(
            "schema",
            struct.pack("<H", sid) + _str(name) + _str(encoding) + struct.pack("<I", len(data)) + data,
        )
        self._schemas.append(rec)
        self._write(rec)
        return sid

    def channel(self, topic: str, schema_id: int, *, encoding: str = "json") -> int:
        cid = len(self._channels) + 1
        rec = _record("channel", struct.pack("<HH", cid, schema_id) + _str(topic) + _str(encoding) + _map({}))
        self._channels.append(rec)
        self._counts[cid] = 0
        self._seq[cid] = 0
        self._write(rec)
        return cid

    def metadata(self, name: str, data: dict) -> None:
        """A Metadata record ({str: str}), written at once (outside chunks)."""
        self._flush_chunk()
        rec = _record("metadata", _str(name) + _map(data))
        self._meta_index.append(
            _record("metadata_index", struct.pack("<QQ", self._pos, len(rec)) + _str(name))
        )
        self._write(rec)
        self._f.flush()

    # -- messages -------------------------------------------------------------------------
    def messages(self, channel_ids, log_times, payloads) -> None:
        """Messages in the given order: ``channel_ids`` (k,), ``log_times`` (k,) [ns] (also the
        publish times), ``payloads`` k byte strings."""
        ch = np.asarray(channel_ids, np.uint16)
        lt = np.asarray(log_times, np.uint64)
        k = ch.size
        lengths = np.fromiter(map(len, payloads), np.int64, count=k)
        hdr = np.empty(k, _MSG)
        hdr["op"] = _OP["message"]
        hdr["len"] = lengths + 22
        hdr["ch"] = ch
        seq = np.empty(k, np.uint32)
        for c in np.unique(ch):
            sel = ch == c
            n = int(sel.sum())
            seq[sel] = np.arange(self._seq[int(c)], self._seq[int(c)] + n, dtype=np.uint32)
            self._seq[int(c)] += n
            self._counts[int(c)] += n
        hdr["seq"] = seq
        hdr["log"] = lt
        hdr["pub"] = lt
        hb = hdr.tobytes()
        size = _MSG.itemsize
        rec_len = lengths + size
        # cut the batch where the open chunk fills up: a chunk ends with the message that fills it
        csum = np.cumsum(rec_len)
        start = 0
        while start < k:
            base = int(csum[start - 1]) if start else 0
            room = self._chunk_size - self._pending_bytes
            stop = min(int(np.searchsorted(csum, base + room, side="left")) + 1, k)
            body = b"".join([hb[i * size : (i + 1) * size] + payloads[i] for i in range(start, stop)])
            self._pending.append((ch[start:stop], lt[start:stop], body, rec_len[start:stop]))
            self._pending_bytes += len(body)
            if self._pending_bytes >= self._chunk_size:
                self._flush_chunk()
            start = stop

    def _flush_chunk(self) -> None:
        if not self._pending:
            return
        ch = np.concatenate([p[0] for p in self._pending])
        lt = np.concatenate([p[1] for p in self._pending])
        records = b"".join(p[2] for p in self._pending)
        lengths = np.concatenate([p[3] for p in self._pending])
        self._pending, self._pending_bytes = [], 0
        offsets = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.uint64)
        t0, t1 = int(lt.min()), int(lt.max())
        self._t0 = t0 if self._t0 is None else min(self._t0, t0)
        self._t1 = t1 if self._t1 is None else max(self._t1, t1)
        comp = self._zstd.compress(records)
        chunk = _record(
            "chunk",
            struct.pack("<QQQI", t0, t1, len(records), zlib.crc32(records))
            + _str("zstd")
            + struct.pack("<Q", len(comp))
            + comp,
        )
        chunk_start = self._pos
        self._write(chunk)
        index_start = self._pos
        index_offsets = {}
        for c in np.unique(ch):
            sel = ch == c
            pairs = np.empty((int(sel.sum()), 2), np.uint64)
            pairs[:, 0] = lt[sel]
            pairs[:, 1] = offsets[sel]
            body = pairs.astype("<u8").tobytes()
            index_offsets[int(c)] = self._pos
            self._write(_record("message_index", struct.pack("<HI", int(c), len(body)) + body))
        offs = b"".join(struct.pack("<HQ", c, o) for c, o in index_offsets.items())
        self._chunk_index.append(
            _record(
                "chunk_index",
                struct.pack("<QQQQ", t0, t1, chunk_start, len(chunk))
                + struct.pack("<I", len(offs))
                + offs
                + struct.pack("<Q", self._pos - index_start)
                + _str("zstd")
                + struct.pack("<QQ", len(comp), len(records)),
            )
        )
        self._f.flush()

    # -- the end ----------------------------------------------------------------------------
    def close(self) -> None:
        """Write the last chunk, DataEnd, the summary and the footer; close the file."""
        if self._f.closed:
            return
        try:
            self._flush_chunk()
            self._write(_record("data_end", struct.pack("<I", 0)))
            summary_start = self._pos
            groups = []

            def group(op, recs):
                if recs:
                    start = self._pos
                    for r in recs:
                        self._write(r)
                    groups.append((op, start, self._pos - start))

            group("schema", self._schemas)
            group("channel", self._channels)
            counts = b"".join(struct.pack("<HQ", c, n) for c, n in self._counts.items())
            stats = _record(
                "statistics",
                struct.pack(
                    "<QHIIII",
                    sum(self._counts.values()),
                    len(self._schemas),
                    len(self._channels),
                    0,
                    len(self._meta_index),
                    len(self._chunk_index),
                )
                + struct.pack("<QQ", self._t0 or 0, self._t1 or 0)
                + struct.pack("<I", len(counts))
                + counts,
            )
            group("statistics", [stats])
            group("chunk_index", self._chunk_index)
            group("metadata_index", self._meta_index)
            offset_start = self._pos
            for op, start, length in groups:
                self._write(_record("summary_offset", struct.pack("<BQQ", _OP[op], start, length)))
            footer_head = struct.pack("<BQQQ", _OP["footer"], 20, summary_start, offset_start)
            # the summary CRC covers the summary section and the footer up to its own field
            self._f.flush()
            with open(self._path, "rb") as r:
                r.seek(summary_start)
                crc = zlib.crc32(r.read() + footer_head)
            self._write(footer_head + struct.pack("<I", crc) + MAGIC)
        finally:
            self._f.close()
