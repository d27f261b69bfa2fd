"""The seakeep hull offsets file: TOML, one table per station (format in ``docs/hull_format.md``).

Example::

    format = "seakeep-hull"
    version = 1

    [hull]
    name = "my fast ship"
    units = "m"                # "m", "cm", "mm" or "ft"
    x_positive = "forward"     # or "aft": the direction in which the file's x grows
    z_reference = "waterline"  # or "baseline": z measured up from the keel baseline
    # draft = 1.25             # design draft above the baseline; required with "baseline"
    transom = true             # optional cross-check: the aftmost station is a transom

    [[station]]
    x = -20.0                  # stations strictly monotonic in the file's x
    deck = 3.0                 # optional: deck height at this station (default: highest point)
    points = [[0.0, -1.0], [1.5, -0.9], [2.4, 0.0], [2.5, 3.0]]   # [y, z] from keel to deck

Stations are counted from 0 in file order in error messages.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from seakeep.errors import HullFileError
from seakeep.hydro.geometry.section import HullOffsets, Section, validate_contour

__all__ = ["read_offsets", "write_hull", "FORMAT", "VERSION", "UNITS", "MAX_FILE_BYTES"]

FORMAT = "seakeep-hull"
VERSION = 1
#: Length units accepted in a hull file, with their size in metres.
UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048}

#: The largest hull file read [bytes]: TOML parsing alone takes about half a second per MB.
MAX_FILE_BYTES = 128 * 2**20

_TOP_KEYS = {"format", "version", "hull", "station"}
_HULL_KEYS = {"name", "units", "x_positive", "z_reference", "draft", "transom"}
_STATION_KEYS = {"x", "deck", "points"}


def _choice(where: str, key: str, value, allowed) -> str:
    if value not in allowed:
        raise HullFileError(
            f"{where}: {key} = {value!r} is not allowed; expected one of {', '.join(map(repr, allowed))}."
        )
    return value


def _number(where: str, key: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise HullFileError(f"{where}: {key} must be a number; got {value!r}.")
    if not math.isfinite(value):
        raise HullFileError(f"{where}: {key} = {value} is not finite; give a number.")
    return float(value)


def _unknown(where: str, got: set, allowed: set) -> None:
    extra = sorted(got - allowed)
    if extra:
        raise HullFileError(
            f"{where}: unknown key(s) {', '.join(extra)}; allowed keys are {', '.join(sorted(allowed))}."
        )


def read_offsets(path) -> HullOffsets:
    """Read a hull's stations from a TOML offsets file (``Hull.from_file`` checks them as a hull).

    Raises
    ------
    FileNotFoundError
        When there is no such file.
    HullFileError
        For a directory, a file over :data:`MAX_FILE_BYTES`, a file that is not TOML or does not
        follow the format (names the key, station and point; booleans and strings are not numbers).
    HullGeometryError
        For offsets that do not make a valid hull (names the station and the point).
    """
    path = Path(path)
    doc = _toml(path)
    where = str(path)
    hull = _header(where, doc)
    units = _choice(f"{where} [hull]", "units", hull.get("units", "m"), tuple(UNITS))
    xpos = _choice(f"{where} [hull]", "x_positive", hull.get("x_positive", "forward"), ("forward", "aft"))
    frame = _FileFrame(
        scale=UNITS[units],
        units=units,
        sign=1.0 if xpos == "forward" else -1.0,
        dz=_baseline_shift(where, hull, units),
    )
    sections = _stations(where, doc.get("station"), frame)
    if xpos == "aft":
        sections.reverse()
    _check_transom(where, hull, sections)
    return HullOffsets(sections=tuple(sections), name=str(hull.get("name", path.stem)))


@dataclass(frozen=True)
class _FileFrame:
    """How a file's numbers become vessel-frame metres: x_m = sign · scale · x, z_m = scale · z + dz."""

    scale: float
    units: str
    sign: float
    dz: float


def _toml(path: Path) -> dict:
    if path.is_dir():
        raise HullFileError(
            f"{path} is a directory, not a hull offsets file; give the path of the .toml file in it "
            "(e.g. seakeep-demo/hull.toml)."
        )
    size = path.stat().st_size
    if size > MAX_FILE_BYTES:
        raise HullFileError(
            f"{path} is {size / 2**20:.1f} MiB; hull files are read up to {MAX_FILE_BYTES / 2**20:g} MiB "
            "(TOML parsing takes about half a second per MB): resample the stations to fewer points "
            "(a few hundred per station describe any hull)."
        )
    raw = path.read_bytes()
    try:
        return tomllib.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as err:
        raise HullFileError(f"{path} is not a TOML hull offsets file: {err}.") from None


def _header(where: str, doc: dict) -> dict:
    """Check the top-level keys, format and version; return the [hull] table."""
    _unknown(where, set(doc), _TOP_KEYS)
    if doc.get("format") != FORMAT:
        raise HullFileError(
            f"{where}: format = {doc.get('format')!r}; expected format = {FORMAT!r} at the top of the file."
        )
    if doc.get("version") != VERSION:
        raise HullFileError(
            f"{where}: version = {doc.get('version')!r}; this seakeep reads version {VERSION}."
        )
    hull = doc.get("hull", {})
    if not isinstance(hull, dict):
        raise HullFileError(f"{where}: [hull] must be a table.")
    _unknown(f"{where} [hull]", set(hull), _HULL_KEYS)
    return hull


def _baseline_shift(where: str, hull: dict, units: str) -> float:
    """The shift [m] from the file's z to z from the waterline (−draft for a baseline reference)."""
    zref = _choice(
        f"{where} [hull]", "z_reference", hull.get("z_reference", "waterline"), ("waterline", "baseline")
    )
    if zref == "waterline":
        if "draft" in hull:
            raise HullFileError(
                f"{where} [hull]: draft is only read with z_reference = 'baseline' (z is from the waterline)."
            )
        return 0.0
    if "draft" not in hull:
        raise HullFileError(
            f"{where} [hull]: z_reference = 'baseline' needs draft = <design draft above the baseline>."
        )
    draft = _number(f"{where} [hull]", "draft", hull["draft"])
    if draft <= 0:
        raise HullFileError(
            f"{where} [hull]: draft = {draft:g} {units} is negative or zero; the design waterline must lie "
            "above the baseline (give the draft as a positive height)."
        )
    return -draft * UNITS[units]


def _stations(where: str, stations, frame: _FileFrame) -> list:
    """The [[station]] tables as checked :class:`Section` objects, in file order."""
    if not isinstance(stations, list) or len(stations) < 2:
        raise HullFileError(
            f"{where}: needs at least 2 [[station]] tables; found {0 if stations is None else len(stations)}."
        )
    sections = []
    prev = None
    for k, st in enumerate(stations):
        w = f"{where} station {k}"
        xf = _station_x(w, st)
        if prev is not None and not xf > prev:
            raise HullFileError(
                f"{w}: x = {xf:g} {frame.units} does not increase from the previous station's "
                f"{prev:g} {frame.units}; stations must be strictly monotonic: list them from the "
                "smallest x to the largest, each once."
            )
        prev = xf
        arr = _points(w, st["points"])
        y, z = arr[:, 0] * frame.scale, arr[:, 1] * frame.scale + frame.dz
        deck = (
            (_number(w, "deck", st["deck"]) * frame.scale + frame.dz)
            if "deck" in st
            else (float(np.nanmax(z)) if z.size else math.nan)
        )
        x = xf * frame.scale * frame.sign
        validate_contour(k, x, y, z, deck)
        sections.append(Section(x=x, y=y, z=z, deck=deck))
    return sections


def _station_x(w: str, st) -> float:
    if not isinstance(st, dict):
        raise HullFileError(f"{w}: must be a table with x and points.")
    _unknown(w, set(st), _STATION_KEYS)
    for key in ("x", "points"):
        if key not in st:
            raise HullFileError(f"{w}: missing key {key!r}.")
    return _number(w, "x", st["x"])


def _points(w: str, pts) -> np.ndarray:
    """The (n, 2) [y, z] array of a station's points, each number checked by type: TOML's
    ``true`` would otherwise be read as 1 and a string "0.5" as 0.5."""
    if not isinstance(pts, list) or not pts:
        raise HullFileError(
            f"{w}: points = {_toml_repr(pts)}; expected a non-empty list of [y, z] pairs of numbers, "
            "e.g. points = [[0.0, -1.0], [1.5, -0.9]]."
        )
    for j, pt in enumerate(pts):
        if not (isinstance(pt, list) and len(pt) == 2):
            raise HullFileError(
                f"{w} point {j} is {_toml_repr(pt)}; points must be [y, z] pairs of numbers, "
                "e.g. [1.5, -0.9]: give each point as two numbers in brackets."
            )
        for name, v in zip("yz", pt):
            if type(v) not in (int, float):  # bool is a subclass of int: refused by the exact type
                kind = "a boolean" if isinstance(v, bool) else f"a {type(v).__name__}"
                raise HullFileError(
                    f"{w} point {j} has {name} = {_toml_repr(v)}, {kind}; points must be [y, z] pairs of "
                    "numbers (booleans and strings are not read as numbers): write the offset as a "
                    "number in the file's units, e.g. 1.0."
                )
    return np.array(pts, dtype=float)


def _toml_repr(v) -> str:
    """A value as the file spells it (true/false, quoted strings), shortened for a message."""
    text = str(v).lower() if isinstance(v, bool) else repr(v)
    return text if len(text) <= 60 else text[:57] + "..."


def _check_transom(where: str, hull: dict, sections: list) -> None:
    """The optional ``transom`` flag against the aftmost station (a transom has breadth)."""
    if "transom" not in hull:
        return
    declared = hull["transom"]
    if not isinstance(declared, bool):
        raise HullFileError(f"{where} [hull]: transom must be true or false; got {declared!r}.")
    aft = sections[0]
    if declared != (not aft.degenerate):
        raise HullFileError(
            f"{where} [hull]: transom = {str(declared).lower()} but the aftmost station (x = {aft.x:g} m) "
            + ("has no breadth (the stern closes)" if declared else f"has breadth up to {aft.y.max():g} m")
            + "; fix the flag or the aftmost station."
        )


def _f(v: float) -> str:
    return repr(float(v))


def write_hull(hull, path) -> None:
    """Write a :class:`~seakeep.hydro.Hull` as a TOML offsets file (metres, x forward, z from the
    waterline)."""
    lines = [
        f'format = "{FORMAT}"',
        f"version = {VERSION}",
        "",
        "[hull]",
        f"name = {_toml_string(hull.name)}",
        'units = "m"',
        'x_positive = "forward"',
        'z_reference = "waterline"',
        f"transom = {str(hull.transom).lower()}",
    ]
    for s in hull.sections:
        pts = ", ".join(f"[{_f(y)}, {_f(z)}]" for y, z in zip(s.y, s.z))
        lines += ["", "[[station]]", f"x = {_f(s.x)}", f"deck = {_f(s.deck)}", f"points = [{pts}]"]
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")


def _toml_string(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'
