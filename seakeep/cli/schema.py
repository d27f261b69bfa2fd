"""The schema of a ``seakeep simulate`` configuration file: its tables and keys, their kinds,
meanings, examples and defaults, written once. :mod:`seakeep.cli.config` checks a file against
it; :func:`schema_table` lays it out as the table ``seakeep simulate --help`` shows.

Light on purpose (the standard library and :mod:`seakeep.conventions`): the parser imports it to
build ``--help`` without loading the science.
"""

from __future__ import annotations

import textwrap

from seakeep.conventions import DOF_NAMES

__all__ = [
    "SPEC",
    "DEFAULTS",
    "TABLE_NOTES",
    "KIND_TEXT",
    "MAX_SEED",
    "EXAMPLE",
    "schema_table",
    "default_text",
]

#: The largest seed: numpy's ``default_rng`` takes any integer ≥ 0, but the run's file keeps
#: ``seed`` as a 32-bit integer attribute (as the NetCDF-3 files of earlier versions had to).
MAX_SEED = 2**31 - 1

#: The example configuration in the source tree (every table, the values it shows are the defaults).
EXAMPLE = "examples/run.toml"

#: table -> key -> (kind, meaning, example value)
SPEC = {
    "vessel": {
        "fn": ("positive", "the length Froude number", "0.57"),
        "speed": ("positive", "the forward speed [m/s]", "10.0"),
        "speed_kn": ("positive", "the forward speed [knots]", "20.0"),
        "theory": ("text", 'the radiation theory: "2.5d-linear", "stf" or "strip"', '"2.5d-linear"'),
        "dofs": ("dofs", f"the DOFs to simulate, of {', '.join(DOF_NAMES)}", '["Heave", "Pitch"]'),
        "hull": (
            "text",
            "a hull file (TOML offsets, STL/OBJ/GDF mesh, CSV or PDSTRIP), relative to the config's folder",
            '"hull.toml"',
        ),
        "vcg": ("number", "the height of G above the waterline [m]", "0.3"),
        "course_keeping": ("positive", "the period of the course keeping in sway and yaw [s]", "20.0"),
    },
    "sea": {
        "kind": ("text", 'the sea: "jonswap", "pierson_moskowitz" or "regular"', '"jonswap"'),
        "hs": ("positive", "the significant wave height [m]", "2.0"),
        "tp": ("positive", "the peak period [s]", "10.0"),
        "gamma": ("gamma", "the JONSWAP peak enhancement", "3.3"),
        "direction_deg": ("number", "the wave direction [deg], 180 = head seas", "180.0"),
        "spreading": ("positive", "the cos-2s spreading exponent", "10.0"),
        "amplitude": ("positive", "the amplitude of a regular wave [m]", "0.5"),
        "omega": ("positive", "the frequency of a regular wave [rad/s]", "1.0"),
    },
    "run": {
        "duration": ("positive", "the duration [s]", "600.0"),
        "dt": ("positive", "the time step [s]", "0.05"),
        "seed": ("seed", f"the sea's random seed (at most 2**31 - 1 = {MAX_SEED})", "1"),
        "n_components": ("count", "the number of wave components", "200"),
    },
    "controller": {
        "kind": ("text", '"none" (actuators at rest) or "fixed"', '"fixed"'),
        "deflection_deg": ("number", "the deflection every actuator input is held at [deg]", "5.0"),
    },
    "outputs": {
        "points": ("points", "points {name = [x, y]} [m] for the accelerations", "{ bow = [16.0, 0.0] }"),
        "variables": ("names", "the run's variables to write", '["position", "vertical_acceleration"]'),
    },
}

#: table -> key -> the value a key left out takes (the keys not here have none: required, or unset)
DEFAULTS = {
    "vessel": {"theory": "2.5d-linear", "dofs": ("Heave", "Pitch")},
    "sea": {"kind": "jonswap", "gamma": 3.3, "direction_deg": 180.0},
    "run": {"duration": 600.0, "dt": 0.05, "seed": 1, "n_components": 200},
    "controller": {"kind": "none", "deflection_deg": 0.0},
}

#: table -> key -> what the help says in the default column for a key without a default value
_NO_DEFAULT = {
    "vessel": {
        "fn": "one speed",
        "speed": "one speed",
        "speed_kn": "one speed",
        "hull": "built-in 40 m",
        "vcg": "with hull",
        "course_keeping": "none",
    },
    "sea": {
        "hs": "required*",
        "tp": "required*",
        "spreading": "long-crested",
        "amplitude": "required**",
        "omega": "required**",
    },
    "outputs": {"points": "bow, origin", "variables": "all"},
}

#: table -> the note printed on its heading line
TABLE_NOTES = {
    "vessel": "required; exactly one of fn, speed, speed_kn",
    "sea": 'required; * kind "jonswap" / "pierson_moskowitz", ** kind "regular"',
    "run": "optional",
    "controller": "optional",
    "outputs": "optional",
}

#: kind -> the short text the help shows for it
KIND_TEXT = {
    "number": "number",
    "positive": "number > 0",
    "count": "integer >= 1",
    "text": "string",
    "names": "list of names",
    "gamma": "number >= 1",
    "seed": "integer >= 0",
    "dofs": "list of DOFs",
    "points": "table of [x, y]",
}


def _shown(value) -> str:
    """A default as TOML writes it."""
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, tuple):
        return ", ".join(str(v) for v in value)
    return f"{value:g}" if isinstance(value, float) else str(value)


def default_text(table: str, key: str) -> str:
    """The default column of ``[table] key``: its value as TOML writes it, or what stands in."""
    if key in DEFAULTS.get(table, {}):
        return _shown(DEFAULTS[table][key])
    return _NO_DEFAULT.get(table, {}).get(key, "-")


def schema_table(*, width: int = 100) -> str:
    """The configuration's tables and keys as a text table (one block per TOML table, one row per
    key: key, type, default, meaning — the meaning wrapped to ``width`` characters)."""
    key_w = max(len(k) for keys in SPEC.values() for k in keys)
    type_w = max(len(KIND_TEXT[spec[0]]) for keys in SPEC.values() for spec in keys.values())
    def_w = max(len(default_text(t, k)) for t, keys in SPEC.items() for k in keys)
    lead = 2 + key_w + 2 + type_w + 2 + def_w + 2
    head = f"  {'key':<{key_w}}  {'type':<{type_w}}  {'default':<{def_w}}  meaning"
    lines = [head, "  " + "-" * (width - 2)]
    for table, keys in SPEC.items():
        lines.append(f"[{table}]  ({TABLE_NOTES[table]})")
        for key, (kind, meaning, _) in keys.items():
            wrapped = textwrap.wrap(meaning, width=max(20, width - lead)) or [""]
            cells = f"  {key:<{key_w}}  {KIND_TEXT[kind]:<{type_w}}  {default_text(table, key):<{def_w}}  "
            lines.append(cells + wrapped[0])
            lines.extend(" " * lead + more for more in wrapped[1:])
    return "\n".join(lines)
