"""One entry to the hull file formats, chosen by the file's name (``docs/hull_format.md``).

========================  ==========================================  ========  =======
name                      format                                      read      written
========================  ==========================================  ========  =======
``*.toml``                seakeep offsets file (:mod:`.hullfile`)      yes       yes
``*.stl``, ``*.obj``,     surface mesh, sliced into stations           yes       no
``*.gdf``                 (:mod:`.meshfile`)
``*.csv``                 CSV offsets table (:mod:`.offsets_formats`)  yes       yes
``*geomet.out``,          PDSTRIP geometry file                        yes       yes
``*.pdstrip``             (:mod:`.offsets_formats`)
========================  ==========================================  ========  =======

A folder is passed to the TOML reader, which says it is one.
"""

from __future__ import annotations

from pathlib import Path

from seakeep.errors import HullFileError
from seakeep.hydro.geometry import hullfile, meshfile, offsets_formats
from seakeep.hydro.geometry.section import HullOffsets

__all__ = ["read_hull_file", "write_hull_file", "hull_file_kind", "KINDS"]

#: The kinds of hull file, with the names that choose them.
KINDS = {
    "toml": "*.toml (seakeep offsets)",
    "mesh": "*.stl, *.obj, *.gdf (surface mesh)",
    "csv": "*.csv (offsets table)",
    "pdstrip": "*geomet.out, *.pdstrip (PDSTRIP geometry)",
}


def hull_file_kind(path) -> str:
    """The kind of hull file a name says (a key of :data:`KINDS`), else HullFileError listing them."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".toml" or path.is_dir():
        return "toml"
    if offsets_formats.is_pdstrip_name(path):
        return "pdstrip"
    if suffix in meshfile.MESH_SUFFIXES:
        return "mesh"
    if suffix == ".csv":
        return "csv"
    raise HullFileError(
        f"{path}: seakeep does not know a hull file ending in {suffix or '(no extension)'!r}; the name "
        f"chooses the format: {'; '.join(KINDS.values())}. Rename the file if it is one of these."
    )


def read_hull_file(path) -> HullOffsets:
    """The stations of a hull file of any kind (the readers' defaults: meshes in metres, in the
    vessel frame, cut into 41 stations)."""
    kind = hull_file_kind(path)
    if kind == "toml":
        return hullfile.read_offsets(path)
    if kind == "mesh":
        return meshfile.read_mesh(path)
    if kind == "csv":
        return offsets_formats.read_csv_offsets(path)
    return offsets_formats.read_pdstrip(path)


def write_hull_file(hull, path) -> None:
    """Write a hull in the format its name says (TOML, CSV or PDSTRIP; meshes are not written)."""
    kind = hull_file_kind(path)
    if kind == "mesh":
        raise HullFileError(
            f"{path}: seakeep writes hulls as offsets (.toml, .csv, PDSTRIP), not meshes; for a mesh to "
            "draw, use Hull.mesh() and a mesh library (e.g. trimesh.Trimesh(*hull.mesh()).export(path))."
        )
    writers = {
        "toml": hullfile.write_hull,
        "csv": offsets_formats.write_csv_offsets,
        "pdstrip": offsets_formats.write_pdstrip,
    }
    writers[kind](hull, path)
