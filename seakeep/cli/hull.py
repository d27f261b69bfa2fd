"""``seakeep hull``: a hull's main particulars and hydrostatics, as a table or JSON.

The hull ``file`` may be any format :meth:`Hull.from_file <seakeep.hydro.Hull.from_file>` reads
(chosen by its name). The library's warnings about the hull (a negative GM, a mass that does not
balance the displacement) are printed to stderr as ``seakeep hull: warning: ...`` and listed under
``"warnings"`` in the JSON.
"""

from __future__ import annotations

import json
import math
import sys
import warnings

from seakeep.cli.common import check_outputs, fmt, hull_from_args
from seakeep.errors import SeakeepWarning
from seakeep.hydro import hydrostatics
from seakeep.hydro.plot import plot_hull

__all__ = ["run", "report", "print_report"]

_UNITS = {
    "length": "m",
    "beam": "m",
    "draft": "m",
    "transom_area": "m^2",
    "rho": "kg/m^3",
    "g": "m/s^2",
    "heave": "m",
    "pitch": "rad (positive bow down)",
    "displacement_volume": "m^3",
    "displacement_mass": "kg",
    "center_of_buoyancy": "m (vessel frame x fwd, y port, z up)",
    "waterplane_area": "m^2",
    "center_of_flotation": "m",
    "bm_t": "m",
    "bm_l": "m",
    "gm_t": "m",
    "gm_l": "m",
    "mass": "kg",
    "center_of_gravity": "m",
    "radii_of_gyration": "m",
    "stiffness": "6x6 Surge..Yaw: N/m, N, N m/rad",
}


def run(args) -> int:
    check_outputs(args)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SeakeepWarning)
        hull, mass = hull_from_args(args)
        rep = report(hull, mass, rho=args.rho, g=args.g, heave=args.heave, pitch=math.radians(args.pitch_deg))
    rep["warnings"] = _told(caught)
    if args.json:
        json.dump(rep, sys.stdout, indent=2)
        print()
    else:
        print_report(rep)
    if args.plot:
        out = plot_hull(hull, args.plot, heave=args.heave, pitch=math.radians(args.pitch_deg))
        print(f"wrote {out}", file=sys.stderr if args.json else sys.stdout)
    return 0


def _told(caught) -> list:
    """Print seakeep's warnings as one line each on stderr (others are re-issued); their messages."""
    told = []
    for w in caught:
        if issubclass(w.category, SeakeepWarning):
            print(f"seakeep hull: warning: {w.message}", file=sys.stderr)
            told.append(str(w.message))
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    return told


def _listed(v):
    return None if v is None else v.tolist()


def report(hull, mass, *, rho: float, g: float, heave: float, pitch: float) -> dict:
    """Particulars and hydrostatics of ``hull`` at an attitude, as a JSON-ready dict (SI, with units)."""
    hs = hydrostatics(hull, rho=rho, g=g, mass_properties=mass, heave=heave, pitch=pitch)
    p = hull.particulars
    out = {"name": hull.name}
    out.update(
        {
            k: p[k]
            for k in (
                "length",
                "beam",
                "draft",
                "block_coefficient",
                "midship_coefficient",
                "prismatic_coefficient",
                "waterplane_coefficient",
                "transom",
                "transom_area",
                "stations",
            )
        }
    )
    out.update(
        rho=hs.rho,
        g=hs.g,
        heave=hs.heave,
        pitch=hs.pitch,
        displacement_volume=hs.displacement_volume,
        displacement_mass=hs.displacement_mass,
        center_of_buoyancy=_listed(hs.center_of_buoyancy),
        waterplane_area=hs.waterplane_area,
        center_of_flotation=_listed(hs.center_of_flotation),
        bm_t=hs.bm_t,
        bm_l=hs.bm_l,
        gm_t=hs.gm_t,
        gm_l=hs.gm_l,
        mass=None if mass is None else mass.mass,
        center_of_gravity=None if mass is None else mass.center_of_gravity.tolist(),
        radii_of_gyration=None if mass is None else mass.radii_of_gyration.tolist(),
        stiffness=hs.stiffness.tolist(),
        units=_UNITS,
    )
    return out


def print_report(rep: dict, file=None) -> None:
    """The :func:`report` as an aligned table, on ``file`` (default: the current ``sys.stdout``)."""
    file = sys.stdout if file is None else file
    print(rep["name"], file=file)
    rows = [
        ("waterline length L", rep["length"], "m"),
        ("waterline beam B", rep["beam"], "m"),
        ("draft T", rep["draft"], "m"),
        ("block coefficient C_B", rep["block_coefficient"], "-"),
        ("midship coefficient C_M", rep["midship_coefficient"], "-"),
        ("prismatic coefficient C_P", rep["prismatic_coefficient"], "-"),
        ("waterplane coefficient C_WP", rep["waterplane_coefficient"], "-"),
        ("transom stern", rep["transom"], ""),
        ("immersed transom area", rep["transom_area"], "m^2"),
        ("stations", rep["stations"], ""),
        ("attitude: heave, pitch", (rep["heave"], rep["pitch"]), "m, rad (bow down)"),
        ("displacement volume", rep["displacement_volume"], "m^3"),
        ("displacement (rho V)", rep["displacement_mass"], "kg"),
        ("centre of buoyancy", rep["center_of_buoyancy"], "m"),
        ("waterplane area A_wp", rep["waterplane_area"], "m^2"),
        ("centre of flotation", rep["center_of_flotation"], "m"),
        ("BM_T, BM_L", (rep["bm_t"], rep["bm_l"]), "m"),
        ("mass", rep["mass"], "kg"),
        ("centre of gravity", rep["center_of_gravity"], "m"),
        ("radii of gyration", rep["radii_of_gyration"], "m"),
        ("GM_T, GM_L", (rep["gm_t"], rep["gm_l"]), "m"),
    ]
    c = rep["stiffness"]
    rows += [
        ("C33", c[2][2], "N/m"),
        ("C35 = C53", c[2][4], "N"),
        ("C44", c[3][3], "N m/rad"),
        ("C55", c[4][4], "N m/rad"),
        ("C46", c[3][5], "N m/rad"),
    ]
    w = max(len(r[0]) for r in rows)
    vw = max(len(fmt(r[1])) for r in rows)
    print(f"{'quantity':<{w}}  {'value':>{vw}}  unit", file=file)
    print(f"{'-' * w}  {'-' * vw}  ----", file=file)
    for name, val, unit in rows:
        print(f"{name:<{w}}  {fmt(val):>{vw}}  {unit}", file=file)
    if rep["mass"] is None:
        print("(GM and the gravity terms of C44, C55 need the mass: pass --vcg Z.)", file=file)
