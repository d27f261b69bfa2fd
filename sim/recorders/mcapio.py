"""A fast MCAP writer for column blocks (the MCAP format, version 0: https://mcap.dev/spec).

Why not the ``mcap`` package's ``Writer`` (~35 µs a message, built in Python) or the Foxglove
SDK's (~8 µs a message, one Python call each; ``bench/logging_speed.py``): a 600 s run at 100 Hz
has 420 000 messages, and its open-loop simulation takes 0.1 s. Here a block of samples is packed
at once — the 31-byte message headers as one numpy structured array, the protobuf payloads as
rows of bytes (:mod:`seakeep.sim.recorders.protowire`), all interleaved sample by sample with one
fancy assignment — and chunks are compressed with zstd by a writer thread, each followed by its
message indexes; the summary (schemas, channels, statistics, chunk and metadata indexes, summary
offsets) is written on :meth:`McapFile.close`.
Reading stays with the ``mcap`` package (:mod:`seakeep.sim.replay`), and the files are checked
by three independent readers in the tests (mcap's, ``@mcap/core``'s, rerun's).

Layout: magic, Header, the Schema and Channel records, Metadata (the run's header), then
Chunks (each holding only Message records) with their MessageIndex records, Metadata (the
summary), DataEnd, the summary section, Footer, magic. A file cut anywhere keeps every chunk
before the cut readable by a non-seeking reader.
"""

from __future__ import annotations

import concurrent.futures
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
        Uncompressed bytes of messages per chunk at most.
    chunk_seconds
        Log time a chunk spans at most [s]: each chunk is compressed, written and flushed to the
        OS when it is full, so a killed run loses at most the chunk it was filling (and those
        that may wait for the writer thread).
    level
        zstd compression level.

    Notes
    -----
    The chunks are compressed and written by one writer thread (zstd releases the GIL, so this
    runs beside the simulation on a second core); every other record is written after the
    chunks handed to it.
    """

    def __init__(
        self, path, *, library: str, chunk_size: int = 1 << 20, chunk_seconds: float = 5.0, level: int = 1
    ):
        import zstandard  # the compressor, loaded when a file is written

        self._path = Path(path).resolve()  # the summary CRC reads the file back: not relative to a later cwd
        self._f = open(self._path, "wb")
        self._zstd = zstandard.ZstdCompressor(level=level)
        self._chunk_size = int(chunk_size)
        self._chunk_ns = max(1, int(round(float(chunk_seconds) * 1e9)))
        self._pool = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="mcap")
        self._jobs: list = []
        self._open_t0 = None
        self._template_key, self._template = None, None
        self._pos = 0
        self._schemas: list[bytes] = []
        self._channels: list[bytes] = []
        self._chunk_index: list[bytes] = []
        self._meta_index: list[bytes] = []
        self._counts: dict[int, int] = {}
        self._seq: dict[int, int] = {}
        self._t0, self._t1 = None, None
        self._pending: list[tuple] = []  # (record bytes, channel ids, log times, offsets) of the open chunk
        self._pending_bytes = 0
        self._write(MAGIC + _record("header", _str("") + _str(library)))

    def _write(self, b: bytes) -> None:
        self._f.write(b)
        self._pos += len(b)

    # -- schemas, channels, metadata -----------------------------------------------------
    def schema(self, name: str, data: bytes, *, encoding: str = "protobuf") -> int:
        self._drain()
        sid = len(self._schemas) + 1
        rec = _record(
            "schema",
            struct.pack("<H", sid) + _str(name) + _str(encoding) + struct.pack("<I", len(data)) + data,
        )
        self._schemas.append(rec)
        self._write(rec)
        return sid

    def channel(self, topic: str, schema_id: int, *, encoding: str = "protobuf") -> int:
        self._drain()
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
        self._drain()
        rec = _record("metadata", _str(name) + _map(data))
        self._meta_index.append(
            _record("metadata_index", struct.pack("<QQ", self._pos, len(rec)) + _str(name))
        )
        self._write(rec)
        self._f.flush()

    # -- messages -------------------------------------------------------------------------
    def messages(self, channel_ids, log_times, payloads) -> None:
        """A few messages in the given order: ``channel_ids`` (k,), ``log_times`` (k,) [ns] (also
        the publish times), ``payloads`` k byte strings (the run's hull and notes)."""
        for cid, t, data in zip(channel_ids, log_times, payloads):
            self.samples(np.array([t], np.int64), [(int(cid), np.frombuffer(data, np.uint8)[None, :])])

    def samples(self, log_times, topics) -> None:
        """k samples, a message on each topic per sample, written sample by sample (time order):
        ``log_times`` (k,) [ns] (also the publish times) and ``topics`` [(channel id, payloads
        (k, W) uint8)], one width W per topic. The records of a sample are one row of a (k, ΣW')
        array, so the block is written as that array's bytes. A chunk is closed when it spans
        ``chunk_seconds`` of log time or holds ``chunk_size`` bytes."""
        lt = np.asarray(log_times, np.int64)
        k, head = lt.size, _MSG.itemsize
        if not k:
            return
        widths = np.array([head + rows.shape[1] for _, rows in topics], np.int64)
        starts = np.concatenate([[0], np.cumsum(widths)[:-1]])
        total = int(widths.sum())
        mat, fields = self._rows_template(k, [c for c, _ in topics], widths, starts)
        view = mat.reshape(-1).view(fields)
        for j, (cid, rows) in enumerate(topics):
            view[f"s{j}"] = self._seq[cid] + np.arange(k)
            view[f"l{j}"] = lt
            view[f"p{j}"] = lt
            view[f"d{j}"] = np.ascontiguousarray(rows).view(f"V{rows.shape[1]}").reshape(k)
            self._seq[cid] += k
            self._counts[cid] += k
        ids = np.tile(np.array([c for c, _ in topics], np.uint16), k)
        rows_at = np.arange(k, dtype=np.int64) * total
        offsets = (rows_at[:, None] + starts[None, :]).ravel()
        self._append(mat.reshape(-1), ids, np.repeat(lt, len(topics)), offsets, lt, rows_at)

    def _rows_template(self, k, cids, widths, starts) -> tuple:
        """(k, ΣW) rows with the records' constant bytes (opcode, length, channel) and the
        structured dtype of their varying fields (sequence, log and publish time, payload) —
        kept for the next block of the same shape."""
        key = (k, tuple(cids), tuple(widths.tolist()))
        if self._template_key != key:
            total, head = int(widths.sum()), _MSG.itemsize
            mat = np.zeros((k, total), np.uint8)
            hdr = np.zeros(k, _MSG)
            names, formats, offsets = [], [], []
            for j, (cid, a, w) in enumerate(zip(cids, starts.tolist(), widths.tolist())):
                hdr["op"], hdr["len"], hdr["ch"] = _OP["message"], w - 9, cid
                mat[:, a : a + head] = hdr.view(np.uint8).reshape(k, head)
                names += [f"s{j}", f"l{j}", f"p{j}", f"d{j}"]
                formats += ["<u4", "<u8", "<u8", f"V{w - head}"]
                offsets += [a + 11, a + 15, a + 23, a + head]
            fields = np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": total})
            self._template_key, self._template = key, (mat, fields)
        mat, fields = self._template
        return mat.copy(), fields

    def _append(self, buf, ids, times, offsets, sample_t, sample_start) -> None:
        """Add records to the open chunk, closing chunks at sample boundaries as they fill."""
        k, a = sample_t.size, 0
        per = ids.size // k
        while a < k:
            if self._open_t0 is not None and sample_t[a] >= self._open_t0 + self._chunk_ns:
                self._flush_chunk()
            if self._open_t0 is None:
                self._open_t0 = int(sample_t[a])
            b = int(np.searchsorted(sample_t, self._open_t0 + self._chunk_ns, side="left"))
            room = self._chunk_size - self._pending_bytes
            b = max(a + 1, min(b, int(np.searchsorted(sample_start, sample_start[a] + room, side="left"))))
            b0, b1 = int(sample_start[a]), (int(sample_start[b]) if b < k else buf.size)
            m = slice(a * per, b * per)
            self._pending.append((buf[b0:b1], ids[m], times[m], offsets[m] - b0))
            self._pending_bytes += b1 - b0
            if b < k or self._pending_bytes >= self._chunk_size:
                self._flush_chunk()
            a = b

    def _flush_chunk(self) -> None:
        """Hand the open chunk to the writer thread (at most 16 waiting, each at most
        ``chunk_size``: bounded memory)."""
        if not self._pending:
            return
        pieces, self._pending, self._pending_bytes, self._open_t0 = self._pending, [], 0, None
        while len(self._jobs) >= 16:
            self._jobs.pop(0).result()
        self._jobs.append(self._pool.submit(self._write_chunk, pieces))

    def _write_chunk(self, pieces) -> None:
        sizes = [p[0].size for p in pieces]
        base = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
        ch = np.concatenate([p[1] for p in pieces])
        lt = np.concatenate([p[2] for p in pieces]).astype(np.uint64)
        offsets = np.concatenate([p[3] + b for p, b in zip(pieces, base)]).astype(np.uint64)
        records = memoryview(np.concatenate([p[0] for p in pieces]))
        t0, t1 = int(lt.min()), int(lt.max())
        self._t0 = t0 if self._t0 is None else min(self._t0, t0)
        self._t1 = t1 if self._t1 is None else max(self._t1, t1)
        comp = self._zstd.compress(records)
        head = struct.pack("<QQQI", t0, t1, len(records), zlib.crc32(records)) + _str("zstd")
        head += struct.pack("<Q", len(comp))
        chunk_start = self._pos
        self._write(struct.pack("<BQ", _OP["chunk"], len(head) + len(comp)) + head)
        self._write(comp)  # not copied into one record
        chunk_len = self._pos - chunk_start
        index_start = self._pos
        index_offsets = {}
        order = np.argsort(ch, kind="stable")
        ch_s, lt_s, off_s = ch[order], lt[order], offsets[order]
        cuts = np.flatnonzero(np.diff(ch_s)) + 1
        for sel in np.split(np.arange(ch_s.size), cuts):
            c = int(ch_s[sel[0]])
            body = np.column_stack([lt_s[sel], off_s[sel]]).astype("<u8").tobytes()
            index_offsets[c] = self._pos
            self._write(_record("message_index", struct.pack("<HI", c, len(body)) + body))
        offs = b"".join(struct.pack("<HQ", c, o) for c, o in index_offsets.items())
        self._chunk_index.append(
            _record(
                "chunk_index",
                struct.pack("<QQQQ", t0, t1, chunk_start, chunk_len)
                + struct.pack("<I", len(offs))
                + offs
                + struct.pack("<Q", self._pos - index_start)
                + _str("zstd")
                + struct.pack("<QQ", len(comp), len(records)),
            )
        )
        self._f.flush()

    def _drain(self) -> None:
        """Wait for the chunks handed to the writer thread (re-raising its errors)."""
        jobs, self._jobs = self._jobs, []
        for j in jobs:
            j.result()

    # -- the end ----------------------------------------------------------------------------
    def close(self) -> None:
        """Write the last chunk, DataEnd, the summary and the footer; close the file."""
        if self._f.closed:
            return
        try:
            self._flush_chunk()
            self._drain()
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
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._f.close()
