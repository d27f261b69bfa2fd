"""The TOML configuration of ``seakeep simulate``, read into frozen config objects.

The tables and keys, their kinds, meanings and defaults are written once, in
:mod:`seakeep.cli.schema` (``seakeep simulate --help`` shows them as a table; examples/run.toml
is a complete file). In short ([vessel] with one speed and [sea] are required, the rest optional):

[vessel]
    ``fn`` | ``speed`` [m/s] | ``speed_kn`` (exactly one), ``theory`` ("2.5d-linear"), ``dofs``
    (["Heave", "Pitch"]), ``hull`` (an offsets file, relative to the config's folder) with ``vcg``
    [m], ``course_keeping`` [s].
[sea]
    ``kind`` ("jonswap", "pierson_moskowitz" or "regular"), ``hs`` [m] and ``tp`` [s] (required),
    ``gamma`` (jonswap only), ``direction_deg`` (180 = head seas), ``spreading`` (the cos-2s
    exponent; the vessel is then built with headings spanning the spread); a regular sea:
    ``amplitude`` [m] and ``omega`` [rad/s] (required), ``direction_deg``.
[run]
    ``duration`` (600 s), ``dt`` (0.05 s), ``seed`` (1; an integer 0 ≤ seed ≤ 2**31 − 1),
    ``n_components`` (200).
[controller]
    ``kind`` ("none" or "fixed"), ``deflection_deg`` (kind "fixed": every actuator input held there).
[outputs]
    ``points`` = {name = [x, y]} [m], ``variables`` (the run's variables to write).

Types are checked, not coerced: a boolean is not a number, 3.5 is not an integer. Every problem
of a file (a missing table or key, a wrong type, a value out of range, a key that the chosen kind
does not use) is named in one :class:`~seakeep.errors.InputError`.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

from seakeep.cli.common import check_input_file
from seakeep.cli.schema import DEFAULTS, EXAMPLE, MAX_SEED, SPEC
from seakeep.cli.tomlcheck import (
    BASE_KINDS,
    TableReader,
    distinct_strings,
    is_int,
    is_number,
    is_point,
    shown,
    type_name,
)
from seakeep.conventions import DOF_NAMES, froude_speed, knots_to_mps
from seakeep.errors import InputError

__all__ = [
    "SimulationConfig",
    "VesselConfig",
    "SeaConfig",
    "RunConfig",
    "ControllerConfig",
    "OutputsConfig",
    "MAX_SEED",
]

KEYS = {table: set(keys) for table, keys in SPEC.items()}
SPEED_KEYS = ("fn", "speed", "speed_kn")
SEA_KINDS = ("regular", "jonswap", "pierson_moskowitz")
#: the [sea] keys each kind uses
SEA_KEYS = {
    "regular": {"kind", "amplitude", "omega", "direction_deg"},
    "jonswap": {"kind", "hs", "tp", "gamma", "direction_deg", "spreading"},
    "pierson_moskowitz": {"kind", "hs", "tp", "direction_deg", "spreading"},
}
CONTROLLER_KINDS = ("none", "fixed")


#: kind -> (test, what it expects): the common kinds and this file's own
KINDS = {
    **BASE_KINDS,
    "gamma": (lambda v: is_number(v) and v >= 1, "a number >= 1 (1 is Pierson-Moskowitz)"),
    "seed": (
        lambda v: is_int(v) and 0 <= v <= MAX_SEED,
        f"an integer 0 <= seed <= {MAX_SEED} (numpy's default_rng takes seeds >= 0; the run's file "
        "keeps the seed as a 32-bit integer attribute)",
    ),
    "dofs": (
        lambda v: distinct_strings(v) and set(v) <= set(DOF_NAMES),
        f"a non-empty list of distinct DOF names ({', '.join(DOF_NAMES)})",
    ),
    "points": (
        lambda v: isinstance(v, dict) and len(v) > 0 and all(is_point(p) for p in v.values()),
        "a non-empty table of name = [x, y] (numbers)",
    ),
}


@dataclass(frozen=True)
class VesselConfig:
    """[vessel]: the speed as given (``speed_key`` one of "fn", "speed", "speed_kn"), the theory,
    the DOFs, an optional hull file with the height of G, and the course-keeping period [s]."""

    speed_key: str
    speed_value: float
    theory: str = "2.5d-linear"
    dofs: tuple = ("Heave", "Pitch")
    hull: Path | None = None
    vcg: float | None = None
    course_keeping: float | None = None

    def forward_speed(self, length: float) -> float:
        """U [m/s] on a hull of waterline length ``length`` [m] (which a Froude number needs)."""
        if self.speed_key == "fn":
            return froude_speed(self.speed_value, length)
        if self.speed_key == "speed_kn":
            return float(knots_to_mps(self.speed_value))
        return self.speed_value


@dataclass(frozen=True)
class SeaConfig:
    """[sea]: a regular sea (amplitude [m], omega [rad/s]) or a spectrum (hs [m], tp [s], gamma,
    spreading), travelling towards ``direction`` [rad]."""

    kind: str
    direction: float
    hs: float | None = None
    tp: float | None = None
    gamma: float | None = None
    spreading: float | None = None
    amplitude: float | None = None
    omega: float | None = None


@dataclass(frozen=True)
class RunConfig:
    """[run]: duration [s], time step [s], seed (0 ≤ seed ≤ :data:`MAX_SEED`) and number of wave
    components."""

    duration: float = 600.0
    dt: float = 0.05
    seed: int = 1
    n_components: int = 200


@dataclass(frozen=True)
class ControllerConfig:
    """[controller]: "none" (actuators at rest) or "fixed" (every input held at ``deflection`` [rad])."""

    kind: str = "none"
    deflection: float = 0.0


@dataclass(frozen=True)
class OutputsConfig:
    """[outputs]: points {name: (x, y)} [m] for the accelerations, and the variables to write."""

    points: dict | None = None
    variables: tuple | None = None


@dataclass(frozen=True)
class SimulationConfig:
    """A ``seakeep simulate`` configuration file, checked (unknown tables and keys refused)."""

    path: Path
    vessel: VesselConfig
    sea: SeaConfig
    run: RunConfig
    controller: ControllerConfig
    outputs: OutputsConfig

    @classmethod
    def from_toml(cls, path) -> "SimulationConfig":
        """Read and check a configuration file; raises :class:`~seakeep.errors.InputError` naming
        every problem it has."""
        path = check_input_file(
            path,
            "the configuration",
            f"a TOML file; seakeep simulate --help lists its tables, {EXAMPLE} is one",
        )
        cfg = _parse(path)
        _check_keys(path, cfg)
        r = TableReader(cfg, SPEC, KINDS)
        parts = dict(
            vessel=_vessel(path, r),
            sea=_sea(r),
            run=_run(r),
            controller=_controller(r),
            outputs=_outputs(r),
        )
        if r.problems:
            n = len(r.problems)
            raise InputError(f"{path}: {n} problem{'s' if n > 1 else ''}: " + "; ".join(r.problems) + ".")
        return cls(path=path, **parts)


def _parse(path: Path) -> dict:
    data = path.read_bytes()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise InputError(
            f"{path}: not a text file (byte {data[err.start]:#04x} at offset {err.start} is not UTF-8); "
            "give the TOML configuration (UTF-8 text; seakeep simulate --help lists its tables)."
        ) from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise InputError(f"{path}: not valid TOML ({err}).") from None


def _check_keys(path, cfg) -> None:
    extra = set(cfg) - set(KEYS)
    if extra:
        raise InputError(f"{path}: unknown table(s) {sorted(extra)}; allowed: {sorted(KEYS)}.")
    for table, keys in KEYS.items():
        if table in cfg and not isinstance(cfg[table], dict):
            raise InputError(
                f"{path}: {table} = {shown(cfg[table])} ({type_name(cfg[table])}) is not a table; "
                f"write it as a table [{table}] with keys {sorted(keys)}."
            )
        extra = set(cfg.get(table, {})) - keys
        if extra:
            raise InputError(f"{path}: unknown key(s) {sorted(extra)} in [{table}]; allowed: {sorted(keys)}.")


def _vessel(path: Path, r: TableReader) -> VesselConfig | None:
    ves = r.table("vessel")
    given = [k for k in SPEED_KEYS if k in ves]
    if "vessel" not in r.cfg:
        r.problems.append(
            "missing table [vessel]; add it with one speed, e.g. [vessel] with fn = 0.57 (or speed [m/s], "
            "speed_kn)"
        )
    elif len(given) != 1:
        r.problems.append(
            f"[vessel] gives {'no speed' if not given else ' and '.join(given)}; give exactly one of fn, "
            "speed [m/s], speed_kn (e.g. fn = 0.57)"
        )
    speeds = {k: r.get("vessel", k) for k in given}
    hull = r.get("vessel", "hull")
    if "hull" in ves and "vcg" not in ves:
        r.problems.append("[vessel] hull needs vcg, the height of G above the waterline [m] (e.g. vcg = 0.3)")
    if "hull" not in ves:
        r.unused("vessel", ("vcg",), "without a hull file (the built-in vessel has its own mass)")
    if hull is not None:
        hull = path.parent / hull
        if not hull.is_file():
            why = "is a folder" if hull.is_dir() else "does not exist"
            r.problems.append(
                f"[vessel] hull = {shown(ves['hull'])}: {hull} {why}; give a hull offsets file "
                "(a path relative to the config's folder)"
            )
    common = dict(
        theory=r.get("vessel", "theory", DEFAULTS["vessel"]["theory"]),
        dofs=tuple(r.get("vessel", "dofs", DEFAULTS["vessel"]["dofs"])),
        hull=hull,
        vcg=r.get("vessel", "vcg"),
        course_keeping=r.get("vessel", "course_keeping"),
    )
    if len(given) != 1 or speeds[given[0]] is None:
        return None
    return VesselConfig(speed_key=given[0], speed_value=float(speeds[given[0]]), **common)


def _sea(r: TableReader) -> SeaConfig | None:
    kind = r.get("sea", "kind", DEFAULTS["sea"]["kind"])
    if kind not in SEA_KINDS:
        r.problems.append(f"[sea] kind = {shown(kind)} is not one of {', '.join(SEA_KINDS)}")
        return None
    needed = ("amplitude", "omega") if kind == "regular" else ("hs", "tp")
    r.require("sea", needed)
    r.unused("sea", set(SPEC["sea"]) - SEA_KEYS[kind], f'with kind = "{kind}"')
    values = {k: r.get("sea", k) for k in SEA_KEYS[kind] - {"kind", "direction_deg"}}
    direction = math.radians(r.get("sea", "direction_deg", DEFAULTS["sea"]["direction_deg"]))
    if any(values[k] is None for k in needed):
        return None
    if kind == "jonswap" and values["gamma"] is None:
        values["gamma"] = DEFAULTS["sea"]["gamma"]
    return SeaConfig(
        kind=kind, direction=direction, **{k: None if v is None else float(v) for k, v in values.items()}
    )


def _run(r: TableReader) -> RunConfig:
    run = DEFAULTS["run"]
    duration = r.get("run", "duration", run["duration"])
    dt = r.get("run", "dt", run["dt"])
    if dt > duration:
        r.problems.append(f"[run] dt = {dt} s is longer than duration = {duration} s; give dt <= duration")
    return RunConfig(
        duration=float(duration),
        dt=float(dt),
        seed=r.get("run", "seed", run["seed"]),
        n_components=r.get("run", "n_components", run["n_components"]),
    )


def _controller(r: TableReader) -> ControllerConfig:
    kind = r.get("controller", "kind", DEFAULTS["controller"]["kind"])
    if kind not in CONTROLLER_KINDS:
        r.problems.append(f'[controller] kind = {shown(kind)} is not "none" or "fixed"; give one of them')
        kind = None
    elif kind == "none":
        r.unused(
            "controller", ("deflection_deg",), 'with kind = "none" (it is the deflection of kind = "fixed")'
        )
    deflection = math.radians(r.get("controller", "deflection_deg", DEFAULTS["controller"]["deflection_deg"]))
    return ControllerConfig(kind=kind or "none", deflection=deflection)


def _outputs(r: TableReader) -> OutputsConfig:
    points = r.get("outputs", "points")
    variables = r.get("outputs", "variables")
    return OutputsConfig(
        points=None if points is None else {str(k): (float(v[0]), float(v[1])) for k, v in points.items()},
        variables=None if variables is None else tuple(variables),
    )
