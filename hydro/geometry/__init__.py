"""seakeep.hydro.geometry — the hull and what geometry alone gives.

Modules, each building only on those above it:

section
    :class:`Section` (a half-section contour), :class:`WettedSection`, contour checks.
wetted
    :class:`WettedHull` (the hull clipped at a waterline) and its integrals; main particulars.
forms
    Form constructors (Wigley, Journée's Wigley I–IV, prismatic, flat plate, the default vessel).
hullfile
    The TOML offsets file (``docs/hull_format.md``).
offsets_formats
    Offsets in other formats: a CSV table of points, PDSTRIP's geometry file.
meshfile
    Stations sliced from a surface mesh: STL, OBJ (through trimesh), WAMIT's GDF.
hullio
    One entry to every hull file format, chosen by the file's name (``Hull.from_file``).
hull
    :class:`Hull`: the frozen, validated hull with its constructors, attitudes and transforms.
hydrostatics
    Displacement, centres, waterplane, metacentres and the restoring matrix.
mass
    :class:`MassProperties` and those of the built-in fast vessel.
"""

from seakeep.hydro.geometry.hull import Hull
from seakeep.hydro.geometry.hullio import read_hull_file, write_hull_file
from seakeep.hydro.geometry.hydrostatics import Hydrostatics, hydrostatics
from seakeep.hydro.geometry.mass import MassProperties, default_mass_properties
from seakeep.hydro.geometry.section import HullOffsets, Section, WettedSection
from seakeep.hydro.geometry.wetted import WettedHull

__all__ = [
    "Hull",
    "read_hull_file",
    "write_hull_file",
    "Section",
    "WettedSection",
    "WettedHull",
    "HullOffsets",
    "Hydrostatics",
    "hydrostatics",
    "MassProperties",
    "default_mass_properties",
]
