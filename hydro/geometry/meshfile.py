"""Hull stations sliced from a surface mesh: STL, OBJ (read by trimesh) and WAMIT's GDF.

The mesh is read in the vessel frame (``docs/conventions.md``): x forward along the hull, y to
port, z up, z = 0 the design waterline, lengths in metres unless ``units`` says otherwise. It is
checked to be in that frame before it is sliced:

- the hull is longest along x (a mesh with y or z up along its length is in another frame);
- it is symmetric about the centreline y = 0 (the two sides reach within 1 % of the breadth,
  :data:`SYMMETRY_TOLERANCE`; a GDF file with ISY = 1 holds one side and is mirrored);
- part of it lies below the waterline z = 0 and part at or above it (``waterline`` moves a mesh
  measured from its keel).

It is cut by ``n_stations`` planes x = const, evenly spaced from the aftmost to the foremost
point of the mesh:

- the two end planes are moved inwards by 10⁻⁵ of the length, so that they cut a transom face
  or a stem edge instead of lying in them; an end cut narrower than 0.1 % of the half-beam is a
  pointed end (a stem, a closed stern), and its station a line on the centreline, not a transom;
- a plane passing within 10⁻⁶ of the length of a vertex is moved by a few 10⁻⁶ of the length,
  clear of the float32 rounding of STL files;
- faces of no area, and faces given twice (a sheet enclosing nothing), are left out.

Each cut must be one contour: closed (a mesh closed by its deck) or open with both ends at or
above the waterline (a mesh of the wetted surface only, as WAMIT's and Capytaine's meshes are,
open along the waterline). Its port half, from the lowest point on the centreline (the keel) to
where it first reaches its highest point (the deck edge), is the station's half-section; the
deck height is that highest point.

GDF (WAMIT low-order geometry file)::

    title line
    ULEN GRAV        characteristic length (unused) and gravity in the file's units
    ISX  ISY         1: the plane x = 0 (ISX) or y = 0 (ISY) is a plane of symmetry, only one
                     half is given and it is mirrored
    NPAN             number of panels
    x y z            4 vertices per panel (any number per line), 4 * NPAN in all; a triangle
                     repeats a vertex

GRAV ≈ 32.17 (ft/s²) means the file is in feet (and is read so when ``units`` is not given).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from seakeep import lazy
from seakeep.errors import HullFileError, InputError, check_option
from seakeep.hydro.geometry.hullfile import UNITS
from seakeep.hydro.geometry.offsets_formats import checked_path, numbers
from seakeep.hydro.geometry.section import HullOffsets, Section

trimesh = lazy.module("trimesh")

__all__ = ["read_mesh", "read_gdf", "MESH_SUFFIXES", "SYMMETRY_TOLERANCE"]

#: File name endings read as meshes.
MESH_SUFFIXES = (".stl", ".obj", ".gdf")
#: The largest |y_max + y_min| / (y_max − y_min) of a mesh taken as symmetric about y = 0.
SYMMETRY_TOLERANCE = 0.01
#: Gravity [in the file's units/s²] by which a GDF file names its length unit.
_GDF_GRAVITY = {"m": 9.80665, "ft": 32.174}
_END_NUDGE = 1e-5
_CLEARANCE = 1e-6
#: An end cut at most this fraction of the half-beam wide is a pointed end (a line on the centreline).
_POINTED = 1e-3


def read_mesh(path, *, n_stations: int = 41, units: str | None = None, waterline: float = 0.0) -> HullOffsets:
    """Slice a hull mesh (STL, OBJ or GDF, by the file's extension) into stations.

    Parameters
    ----------
    path
        The mesh file.
    n_stations
        Number of stations (≥ 3), evenly spaced over the mesh's length.
    units
        Length unit of the file, one of ``"m"``, ``"cm"``, ``"mm"``, ``"ft"``; default metres
        (for a GDF file: feet when its GRAV is that of feet, 32.17).
    waterline
        z of the design waterline in the file's frame and units (e.g. the draft, for a mesh
        measured up from the keel); the mesh is moved down by it.

    Returns
    -------
    HullOffsets
        Stations in the vessel frame [m]; :meth:`Hull.from_mesh <seakeep.hydro.Hull.from_mesh>`
        checks them as a hull.

    Raises
    ------
    FileNotFoundError
        When there is no such file.
    HullFileError
        For a file that is not a mesh of that format, a mesh in another frame (see the module
        docstring), or one whose cuts are not single contours (a mesh with holes below the
        waterline, several bodies, garbage).

    Notes
    -----
    The stations are not checked as half-sections here: :class:`~seakeep.hydro.Hull` does (a
    contour whose z falls, e.g. at a bulb, is a :class:`~seakeep.errors.HullGeometryError` naming
    the station).
    """
    if isinstance(n_stations, bool) or not isinstance(n_stations, (int, np.integer)) or n_stations < 3:
        raise InputError(f"n_stations must be an integer >= 3; got {n_stations!r}.")
    if isinstance(waterline, bool) or not (isinstance(waterline, (int, float)) and math.isfinite(waterline)):
        raise InputError(f"waterline must be a finite z [file units]; got {waterline!r}.")
    if units is not None:
        check_option("units", units, tuple(UNITS))
    path = checked_path(path, "mesh")
    suffix = path.suffix.lower()
    if suffix not in MESH_SUFFIXES:
        raise HullFileError(
            f"{path}: a mesh file ends in {', '.join(MESH_SUFFIXES)}; got {suffix or 'no extension'!r}."
        )
    if suffix == ".gdf":
        vertices, faces, units = _gdf_mesh(path, units)
    else:
        vertices, faces = _trimesh_file(path, suffix)
    scale = UNITS[units or "m"]
    vertices = vertices * scale - np.array([0.0, 0.0, waterline * scale])
    mesh = trimesh.Trimesh(vertices=vertices, faces=faces, process=True)  # shared vertices merged
    mesh.update_faces(mesh.nondegenerate_faces())  # faces of no area (a GDF triangle's repeated vertex)
    _, pair, count = np.unique(np.sort(mesh.faces, axis=1), axis=0, return_inverse=True, return_counts=True)
    mesh.update_faces(count[pair.ravel()] == 1)  # a face given twice (both ways) is a sheet enclosing nothing
    _check_frame(str(path), mesh)
    return HullOffsets(sections=_slice(str(path), mesh, int(n_stations)), name=path.stem)


def _trimesh_file(path: Path, suffix: str):
    """(vertices, triangles) of an STL or OBJ file, read by trimesh."""
    try:
        mesh = trimesh.load_mesh(str(path), file_type=suffix[1:], process=False)
        vertices = np.asarray(mesh.vertices, dtype=float)
        faces = np.asarray(mesh.faces, dtype=np.int64)
    except Exception as err:  # trimesh raises what its parsers meet (IndexError, ValueError, ...)
        raise HullFileError(
            f"{path} is not a readable {suffix[1:].upper()} mesh ({type(err).__name__}: {str(err)[:120]})."
        ) from None
    _check_arrays(str(path), vertices, faces)
    return vertices, faces


def _check_arrays(where: str, vertices: np.ndarray, faces: np.ndarray) -> None:
    if faces.size == 0 or vertices.ndim != 2 or vertices.shape[1] != 3:
        raise HullFileError(f"{where} holds no triangles; expected a surface mesh of the hull.")
    if not np.all(np.isfinite(vertices)):
        raise HullFileError(f"{where} has non-finite vertex coordinates (NaN or inf); fix the mesh.")


def read_gdf(path):
    """Read a WAMIT low-order GDF file (format in the module docstring).

    Returns
    -------
    panels : numpy.ndarray
        (NPAN, 4, 3) vertices of the panels, in the file's units, not mirrored.
    isx, isy : int
        The symmetry flags (1: mirror about x = 0, resp. y = 0).
    gravity : float
        GRAV, in the file's units.
    """
    path = checked_path(path, "GDF mesh")
    lines = path.read_bytes().decode("utf-8", errors="replace").splitlines()
    if len(lines) < 5:
        raise HullFileError(
            f"{path}: a GDF file has a title line, 'ULEN GRAV', 'ISX ISY', 'NPAN' and the panels' vertices; "
            f"got {len(lines)} line(s)."
        )
    _, grav = numbers(f"{path} line 2 (ULEN GRAV)", lines[1], 2)
    isx, isy = numbers(f"{path} line 3 (ISX ISY)", lines[2], 2)
    (npan,) = numbers(f"{path} line 4 (NPAN)", lines[3], 1)
    for name, flag in (("ISX", isx), ("ISY", isy)):
        if flag not in (0, 1):
            raise HullFileError(
                f"{path} line 3: {name} = {flag:g}; expected 0 or 1 (1: mirror the half given)."
            )
    if npan != int(npan) or npan < 1:
        raise HullFileError(f"{path} line 4: NPAN = {npan:g}; expected a whole number of panels >= 1.")
    values = numbers(f"{path} lines 5-", " ".join(lines[4:]), None)
    need = 12 * int(npan)
    if values.size < need:
        raise HullFileError(
            f"{path}: NPAN = {int(npan)} panels need {need} vertex coordinates (4 vertices of x, y, z each); "
            f"found {values.size}: the file is truncated or NPAN is wrong."
        )
    return values[:need].reshape(-1, 4, 3), int(isx), int(isy), float(grav)


def _gdf_mesh(path: Path, units: str | None):
    """(vertices, triangles, units) of a GDF file, mirrored as its ISX, ISY say."""
    panels, isx, isy, grav = read_gdf(path)
    named = [u for u, g in _GDF_GRAVITY.items() if abs(grav - g) <= 0.01 * g]
    if units is None:
        units = named[0] if named else "m"
    elif named and units in _GDF_GRAVITY and named[0] != units:
        raise HullFileError(
            f"{path}: GRAV = {grav:g} is gravity in {named[0]}/s^2 but units = {units!r} was given; "
            f"give units={named[0]!r}, or fix GRAV."
        )
    for flag, axis in ((isx, 0), (isy, 1)):
        if flag:
            mirror = panels.copy()
            mirror[..., axis] *= -1.0
            panels = np.concatenate([panels, mirror[:, ::-1]])  # reversed: the mirror keeps the winding
    tri = np.array([[0, 1, 2], [0, 2, 3]])
    faces = (np.arange(panels.shape[0])[:, None, None] * 4 + tri).reshape(-1, 3)
    vertices = panels.reshape(-1, 3)
    _check_arrays(str(path), vertices, faces)
    return vertices, faces, units


def _check_frame(where: str, mesh) -> None:
    """Refuse a mesh that is not in the vessel frame (module docstring)."""
    if len(mesh.faces) == 0:
        raise HullFileError(f"{where}: the mesh has no triangles of non-zero area; expected a hull surface.")
    lo, hi = mesh.bounds
    ext = hi - lo
    frame = (
        f"the mesh spans x = {lo[0]:.4g} .. {hi[0]:.4g}, y = {lo[1]:.4g} .. {hi[1]:.4g}, "
        f"z = {lo[2]:.4g} .. {hi[2]:.4g} m"
    )
    if not (ext[0] > 0 and ext[0] >= ext[1] and ext[0] >= ext[2]):
        raise HullFileError(
            f"{where}: {frame}; a hull mesh is read in the vessel frame, x forward along the hull (its "
            "longest extent), y to port, z up: turn the mesh into that frame first."
        )
    if abs(hi[1] + lo[1]) > SYMMETRY_TOLERANCE * ext[1]:
        raise HullFileError(
            f"{where}: {frame}, not symmetric about the centreline y = 0 (the sides differ by more than "
            f"{100 * SYMMETRY_TOLERANCE:g} % of the breadth); seakeep hulls are port-starboard symmetric: "
            "centre the mesh on y = 0, or mirror a half mesh (a GDF file with ISY = 1 is mirrored)."
        )
    tol = 1e-9 * float(ext.max())
    if not (lo[2] < -tol and hi[2] >= -tol):
        where_is = "below" if hi[2] < -tol else "above"
        raise HullFileError(
            f"{where}: {frame}, all of it {where_is} the waterline z = 0; z must be up from the design "
            "waterline: give the waterline's z in the mesh (waterline=, e.g. the draft for a mesh "
            "measured from the keel)."
        )


def _slice(where: str, mesh, n: int) -> tuple:
    """The stations of a checked mesh, cut at n evenly spaced planes x = const."""
    lo, hi = mesh.bounds
    length = float(hi[0] - lo[0])
    xs = np.linspace(lo[0], hi[0], n)
    xs[0] += _END_NUDGE * length
    xs[-1] -= _END_NUDGE * length
    vx = np.unique(mesh.vertices[:, 0])
    half_beam = float(np.abs(mesh.vertices[:, 1]).max())
    tol = 1e-9 * float((hi - lo).max())
    sections = []
    for i, x in enumerate(xs):
        x = _clear_of_vertices(float(x), vx, _CLEARANCE * length, 1 if i == 0 else -1 if i == n - 1 else 0)
        label = f"{where} station {i} (x = {x:.6g} m)"
        segments = trimesh.intersections.mesh_plane(mesh, [1.0, 0.0, 0.0], [x, 0.0, 0.0])
        loops = _contours(label, np.asarray(segments, dtype=float).reshape(-1, 2, 3)[:, :, 1:], tol)
        if len(loops) != 1:
            raise HullFileError(
                f"{label}: the plane x = {x:.6g} m cuts the mesh in {len(loops)} contours; expected one: "
                "a hull mesh is one body (not several hulls, appendages or loose parts) without holes."
            )
        y, z = _half_contour(label, loops[0], tol)
        if i in (0, n - 1) and y.max() <= _POINTED * half_beam:  # a stem or closed stern, not a transom
            y, z = np.zeros(2), np.array([z[0], z.max()])
        sections.append(Section(x=x, y=y, z=z, deck=float(z.max())))
    return tuple(sections)


def _clear_of_vertices(x: float, vx: np.ndarray, clear: float, direction: int) -> float:
    """x, or the nearest of x ± 2k·clear (k ≤ 50; only towards +direction when it is not 0) at least
    ``clear`` from every vertex's x (sorted ``vx``): a plane within the rounding of a vertex (STL
    stores float32) cuts its faces into slivers whose ends cannot be told apart."""
    steps = [0] + [k * d for k in range(1, 51) for d in ((1, -1) if direction == 0 else (direction,))]
    for k in steps:
        c = x + 2 * k * clear
        j = int(np.searchsorted(vx, c))
        near = min(abs(vx[j - 1] - c) if j else np.inf, abs(vx[j] - c) if j < vx.size else np.inf)
        if near >= clear:
            return c
    return x


def _contours(label: str, seg: np.ndarray, tol: float) -> list:
    """The polylines (points, closed) that (s, 2, 2) segments in the (y, z) plane chain into; ends
    closer than ``tol`` are one point. HullFileError where the cut branches (a non-manifold mesh)."""
    if seg.size == 0:
        return []
    _, node = np.unique(np.round(seg.reshape(-1, 2) / tol), axis=0, return_inverse=True)
    ends = node.reshape(-1, 2)
    ends = ends[ends[:, 0] != ends[:, 1]]
    _, keep = np.unique(np.sort(ends, axis=1), axis=0, return_index=True)
    ends = ends[np.sort(keep)]  # each edge once (faces in the plane give theirs twice)
    point = np.zeros((int(node.max()) + 1, 2))
    point[node] = seg.reshape(-1, 2)
    links = {}
    for a, b in ends:
        links.setdefault(int(a), []).append(int(b))
        links.setdefault(int(b), []).append(int(a))
    fork = [n for n, nb in links.items() if len(nb) > 2]
    if fork:
        y, z = point[fork[0]]
        raise HullFileError(
            f"{label}: the cut branches at (y = {y:.6g}, z = {z:.6g}) m, where more than two faces of the "
            "mesh meet along an edge; a hull mesh is a surface without such edges (repair the mesh)."
        )
    out, seen = [], set()
    for start in sorted(links, key=lambda n: len(links[n])):  # open ends (one link) first
        if start in seen:
            continue
        chain, prev = [start], None
        seen.add(start)
        while True:
            nxt = [n for n in links[chain[-1]] if n != prev and (n not in seen or n == start)]
            if not nxt or nxt[0] == start:
                break
            prev = chain[-1]
            chain.append(nxt[0])
            seen.add(nxt[0])
        closed = len(chain) > 2 and start in links[chain[-1]]
        out.append((point[chain], closed))
    return out


def _half_contour(label: str, loop, tol: float):
    """The port half (y, z) of one cut, keel to deck edge (module docstring)."""
    pts, closed = loop
    if not closed and min(pts[0, 1], pts[-1, 1]) < -tol:
        end = pts[0] if pts[0, 1] < pts[-1, 1] else pts[-1]
        raise HullFileError(
            f"{label}: the mesh is not closed: its cut ends at (y = {end[0]:.6g}, z = {end[1]:.6g}) m, "
            "below the waterline; close the hole, or give the whole hull (a half mesh, open along the "
            "centreline, is read as a GDF file with ISY = 1)."
        )
    pts = _with_centreline_crossings(pts, closed, tol)
    on = np.flatnonzero(np.abs(pts[:, 0]) <= tol)
    if on.size == 0:
        raise HullFileError(
            f"{label}: the cut does not reach the centreline y = 0 (y = {pts[:, 0].min():.6g} .. "
            f"{pts[:, 0].max():.6g} m); a hull mesh is one body across the centreline."
        )
    k = int(on[np.argmin(pts[on, 1])])  # the keel: the lowest point on the centreline
    ahead = np.concatenate([pts[k:], pts[: k + 1]]) if closed else pts[k:]
    behind = np.concatenate([pts[k::-1], pts[:k:-1]]) if closed else pts[k::-1]
    run = next((b for b in (ahead, behind) if _goes_to_port(b, tol)), None)
    if run is None:
        return np.zeros(2), np.array([pts[k, 1], pts[:, 1].max()])  # a stem: a line on the centreline
    stop = np.flatnonzero(run[:, 0] < -tol)
    run = run[: stop[0]] if stop.size else run
    top = run[:, 1].max()
    run = run[: int(np.flatnonzero(run[:, 1] >= top - tol)[0]) + 1]  # to the deck edge
    keep = np.concatenate([[True], np.hypot(*np.diff(run, axis=0).T) > tol])
    run = run[keep]
    y = np.maximum(run[:, 0], 0.0)
    y[0] = 0.0
    return y, run[:, 1].copy()


def _goes_to_port(run: np.ndarray, tol: float) -> bool:
    off = np.flatnonzero(np.abs(run[:, 0]) > tol)
    return bool(off.size) and run[off[0], 0] > 0


def _with_centreline_crossings(pts: np.ndarray, closed: bool, tol: float) -> np.ndarray:
    """The polyline with a point inserted on y = 0 wherever a segment crosses it."""
    nxt = np.roll(pts, -1, axis=0) if closed else pts[1:]
    cur = pts if closed else pts[:-1]
    cross = (cur[:, 0] * nxt[:, 0] < 0) & (np.abs(cur[:, 0]) > tol) & (np.abs(nxt[:, 0]) > tol)
    out = []
    for j in range(len(cur)):
        out.append(cur[j])
        if cross[j]:
            t = cur[j, 0] / (cur[j, 0] - nxt[j, 0])
            out.append(np.array([0.0, cur[j, 1] + t * (nxt[j, 1] - cur[j, 1])]))
    if not closed:
        out.append(pts[-1])
    return np.array(out)
