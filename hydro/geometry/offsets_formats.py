"""Offsets in other formats: a CSV table of points, and PDSTRIP's geometry file.

CSV offsets table (``.csv``), one row per offset point::

    # comment lines start with '#'
    x [m], y [m], z [m]          header: x, y, z, each with an optional unit in brackets
    -20.0, 0.0, -1.0             (m, cm, mm or ft; the same for all three)
    -20.0, 1.5, -0.9
    -20.0, 2.5, 3.0
    -10.0, 0.0, -1.2             ...

Vessel frame: x forward, y ≥ 0 to port (half-breadths), z up from the design waterline. The
rows of one station (one x) come together, from the keel (y = 0) to the deck edge; the stations
from the smallest x to the largest. The deck of a station is its highest point.

PDSTRIP geometry file (PDSTRIP, the strip-theory code of Söding and Bertram, reads it under the
name given in its input file ``pdstrip.inp``; seakeep reads files named ``*geomet.out``, as in
PDSTRIP's examples, or ``*.pdstrip``), read as Fortran list-directed records::

    nse  sym  tg                 number of sections, symmetric (T/F), reference draft [m]
    x  nof  ngap  gap(1:ngap)    per section: position, number of points, gaps
    yof(1:nof)  zof(1:nof)       the points' y then z (over as many lines as needed)

Metres, x forward, y to port, z up; PDSTRIP's sections hold the wetted part only, from the keel
on the centreline up to the still waterline, whose height ``zwl`` is in ``pdstrip.inp``, not
here: the reader takes it from the sections (they all end at it, within PDSTRIP's 1 mm) unless
``waterline`` is given. seakeep reads symmetric files (``sym`` true) without gaps.
"""

from __future__ import annotations

import csv
import math
import re
from pathlib import Path

import numpy as np

from seakeep.errors import HullFileError, InputError
from seakeep.hydro.geometry import hullfile
from seakeep.hydro.geometry.section import HullOffsets, Section, validate_contour

__all__ = [
    "checked_path",
    "numbers",
    "read_csv_offsets",
    "write_csv_offsets",
    "read_pdstrip",
    "write_pdstrip",
    "is_pdstrip_name",
    "PDSTRIP_WATERLINE_TOLERANCE",
]

#: How far [m] a PDSTRIP section may end from the waterline (PDSTRIP's own check).
PDSTRIP_WATERLINE_TOLERANCE = 1e-3
#: A PDSTRIP section ending closer than this [m] to the centreline is fully submerged (PDSTRIP's rule).
_SUBMERGED_Y = 1e-3
_HEADER = re.compile(r"^([xyz])\s*(?:\[\s*([a-z]+)\s*\])?$")
_LOGICAL = {"t": True, ".true.": True, "true": True, "f": False, ".false.": False, "false": False}


def checked_path(path, what: str) -> Path:
    """``path`` as an existing file of at most :data:`~seakeep.hydro.geometry.hullfile.MAX_FILE_BYTES`,
    else FileNotFoundError or :class:`~seakeep.errors.HullFileError` (``what`` names the kind of file)."""
    path = Path(path)
    if path.is_dir():
        raise HullFileError(f"{path} is a directory, not a {what} file; give the path of the file.")
    size = path.stat().st_size  # FileNotFoundError for a missing file
    if size > hullfile.MAX_FILE_BYTES:
        raise HullFileError(
            f"{path} is {size / 2**20:.1f} MiB; hull files are read up to "
            f"{hullfile.MAX_FILE_BYTES / 2**20:g} MiB: give a coarser {what}."
        )
    return path


def _float(where: str, token: str) -> float:
    try:
        value = float(token.replace("D", "e").replace("d", "e"))  # Fortran's 1.0D+00
    except ValueError:
        raise HullFileError(f"{where}: {token[:40]!r} is not a number.") from None
    if not math.isfinite(value):
        raise HullFileError(f"{where}: {token!r} is not a finite number; give every value as a number.")
    return value


def numbers(where: str, text: str, count: int | None) -> np.ndarray:
    """The first ``count`` numbers (all, for None) of a text, separated by blanks or commas;
    HullFileError naming ``where`` for fewer, or for a token that is not a finite number."""
    tokens = text.replace(",", " ").split()
    if count is not None:
        if len(tokens) < count:
            raise HullFileError(f"{where}: expected {count} number(s); got {text.strip()[:60]!r}.")
        tokens = tokens[:count]
    return np.array([_float(where, t) for t in tokens], dtype=float)


# ----------------------------------------------------------------------------- CSV
def read_csv_offsets(path) -> HullOffsets:
    """Read a CSV offsets table (format in the module docstring); rows are counted from 1."""
    path = checked_path(path, "CSV offsets")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as err:
        raise HullFileError(f"{path} is not a text (UTF-8) CSV file: {err}.") from None
    rows = [
        (n, r)
        for n, r in enumerate(csv.reader(text.splitlines()), 1)
        if r and not r[0].lstrip().startswith("#")
    ]
    rows = [(n, r) for n, r in rows if any(c.strip() for c in r)]
    if not rows:
        raise HullFileError(f"{path} has no rows; expected a header x, y, z and a row per offset point.")
    scale = _csv_units(f"{path} line {rows[0][0]}", rows[0][1])
    stations, order = {}, []
    for n, row in rows[1:]:
        where = f"{path} line {n}"
        if len(row) != 3:
            raise HullFileError(f"{where}: {len(row)} values; expected 3 (x, y, z) per row.")
        x, y, z = (_float(f"{where} column {c}", v.strip()) for c, v in zip("xyz", row))
        if order and x != order[-1]:
            if x in stations:
                raise HullFileError(
                    f"{where}: x = {x:g} comes again after other stations; give each station's points "
                    "together, stations from the smallest x to the largest."
                )
            if x < order[-1]:
                raise HullFileError(
                    f"{where}: x = {x:g} is smaller than the previous station's {order[-1]:g}; list the "
                    "stations from the smallest x to the largest (x forward)."
                )
        if x not in stations:
            stations[x] = []
            order.append(x)
        stations[x].append((y * scale, z * scale))
    if len(order) < 2:
        raise HullFileError(f"{path}: needs at least 2 stations (values of x); found {len(order)}.")
    return HullOffsets(
        sections=_sections([(x * scale, np.array(stations[x])) for x in order]), name=path.stem
    )


def _csv_units(where: str, header: list) -> float:
    cells = [c.strip().lower() for c in header]
    got = [_HEADER.match(c) for c in cells]
    if len(cells) != 3 or not all(got) or [m.group(1) for m in got] != ["x", "y", "z"]:
        raise HullFileError(
            f"{where}: header {','.join(header)[:60]!r}; expected the columns x, y, z (optionally with a "
            "unit, e.g. 'x [mm], y [mm], z [mm]')."
        )
    units = {m.group(2) or "m" for m in got}
    if len(units) != 1 or not units <= set(hullfile.UNITS):
        raise HullFileError(
            f"{where}: units {sorted(units)}; expected one unit for x, y and z, one of "
            f"{', '.join(hullfile.UNITS)}."
        )
    return hullfile.UNITS[units.pop()]


def _sections(stations) -> tuple:
    """Checked :class:`Section` objects of (x, (n, 2) [y, z]) pairs; the deck is the highest point."""
    out = []
    for k, (x, pts) in enumerate(stations):
        y, z = pts[:, 0], pts[:, 1]
        validate_contour(k, x, y, z, float(z.max()))
        out.append(Section(x=x, y=y, z=z, deck=float(z.max())))
    return tuple(out)


def write_csv_offsets(hull, path) -> None:
    """Write a hull as a CSV offsets table (metres; the deck of each station is its highest point)."""
    lines = ["# " + hull.name.replace("\n", " "), "x [m],y [m],z [m]"]
    for s in hull.sections:
        lines += [f"{s.x!r},{float(y)!r},{float(z)!r}" for y, z in zip(s.y, s.z)]
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")


# ----------------------------------------------------------------------------- PDSTRIP
def is_pdstrip_name(path) -> bool:
    """True for the names seakeep reads as PDSTRIP geometry files: ``*geomet.out``, ``*.pdstrip``."""
    name = Path(path).name.lower()
    return name.endswith("geomet.out") or name.endswith(".pdstrip")


class _Records:
    """Fortran list-directed reading: each read starts on a new line, takes as many lines as it
    needs, and ignores the rest of its last line."""

    def __init__(self, where: str, text: str):
        self.where = where
        self.lines = [ln.replace(",", " ").split() for ln in text.splitlines()]
        self.at = 0

    def read(self, n: int, what: str) -> list:
        out = []
        while len(out) < n:
            if self.at >= len(self.lines):
                raise HullFileError(
                    f"{self.where}: the file ends while reading {what} ({len(out)} of {n} values read); "
                    "the file is truncated or a count in it is wrong."
                )
            out += self.lines[self.at]
            self.at += 1
        return out[:n]


def _count(where: str, token: str, minimum: int) -> int:
    v = _float(where, token)
    if v != int(v) or v < minimum:
        raise HullFileError(f"{where}: {token!r}; expected a whole number >= {minimum}.")
    return int(v)


def read_pdstrip(path, *, waterline: float | None = None) -> HullOffsets:
    """Read a PDSTRIP geometry file (format in the module docstring).

    Parameters
    ----------
    path
        The file.
    waterline
        z of the still waterline in the file [m] (PDSTRIP's ``zwl``); by default the common end
        height of the sections that reach the surface (their last y ≥ 1 mm, PDSTRIP's rule).
    """
    path = checked_path(path, "PDSTRIP geometry")
    rec = _Records(str(path), path.read_bytes().decode("utf-8", errors="replace"))
    head = rec.read(3, "nse sym tg")
    nse = _count(f"{path} line 1 (nse)", head[0], 2)
    sym = _LOGICAL.get(head[1].lower())
    if sym is None:
        raise HullFileError(f"{path} line 1: sym = {head[1]!r}; expected T or F.")
    if not sym:
        raise HullFileError(
            f"{path} line 1: sym = F (sections given all round); seakeep reads symmetric PDSTRIP files "
            "(sym = T), whose sections run from the keel on the centreline up the port side."
        )
    stations = []
    for k in range(nse):
        w = f"{path} section {k}"
        x_tok, nof_tok, ngap_tok = rec.read(3, f"section {k}'s x, nof, ngap")
        x = _float(f"{w} x", x_tok)
        nof = _count(f"{w} nof", nof_tok, 2)
        if _count(f"{w} ngap", ngap_tok, 0):
            raise HullFileError(f"{w}: ngap = {ngap_tok}; seakeep reads sections without gaps (ngap = 0).")
        vals = [_float(f"{w} offsets", t) for t in rec.read(2 * nof, f"section {k}'s {nof} y and z")]
        stations.append((x, np.column_stack([vals[:nof], vals[nof:]])))
    zwl = _pdstrip_waterline(str(path), stations) if waterline is None else float(waterline)
    if not math.isfinite(zwl):
        raise InputError(f"waterline must be a finite z [m]; got {waterline!r}.")
    out = []
    for k, (x, pts) in enumerate(stations):
        y, z = pts[:, 0], pts[:, 1] - zwl
        deck = max(float(z.max()), 0.0)  # the sections end at the waterline: the deck is there
        validate_contour(k, x, y, z, deck)
        out.append(Section(x=x, y=y, z=z, deck=deck))
    return HullOffsets(sections=tuple(out), name=path.stem)


def _pdstrip_waterline(where: str, stations) -> float:
    ends = np.array([pts[-1] for _, pts in stations])
    piercing = ends[np.abs(ends[:, 0]) >= _SUBMERGED_Y, 1]
    if piercing.size == 0:
        raise HullFileError(
            f"{where}: no section reaches the waterline (every last point is on the centreline); "
            "give the waterline height zwl of pdstrip.inp (waterline=)."
        )
    zwl = float(np.median(piercing))
    off = np.flatnonzero(np.abs(piercing - zwl) > PDSTRIP_WATERLINE_TOLERANCE)
    if off.size:
        raise HullFileError(
            f"{where}: the sections end at z = {piercing.min():.6g} .. {piercing.max():.6g} m; PDSTRIP "
            f"sections end at the still waterline (within {PDSTRIP_WATERLINE_TOLERANCE:g} m): end them "
            "there, or give its height zwl of pdstrip.inp (waterline=)."
        )
    return zwl


def write_pdstrip(hull, path) -> None:
    """Write a hull's wetted sections at its calm waterline as a PDSTRIP geometry file (z from the
    waterline, so ``zwl = 0`` in ``pdstrip.inp``; ``tg`` the draft; dry stations left out)."""
    wet = [s for s in hull.calm.sections if not s.dry]
    if len(wet) < 2:
        raise InputError(f"hull {hull.name!r} has {len(wet)} wetted station(s); PDSTRIP needs 2 or more.")
    lines = [f"{len(wet)} T {hull.draft!r}"]
    for s in wet:
        lines += [
            f"{s.x!r} {s.y.size} 0",
            " ".join(map(repr, map(float, s.y))),
            " ".join(map(repr, map(float, s.z))),
        ]
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")
