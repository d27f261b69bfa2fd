"""The TOML configuration of ``seakeep simulate``, read into frozen config objects.

Tables and keys (all optional but one speed):

[vessel]
    ``fn`` | ``speed`` [m/s] | ``speed_kn`` (exactly one), ``theory`` ("2.5d-linear"), ``dofs``
    (["Heave", "Pitch"]), ``hull`` (an offsets file, relative to the config's folder) with ``vcg``
    [m], ``course_keeping``.
[sea]
    ``kind`` ("jonswap", "pierson_moskowitz" or "regular"), ``hs`` [m], ``tp`` [s], ``gamma``,
    ``direction_deg`` (180 = head seas), ``spreading``; a regular sea: ``amplitude`` [m], ``omega``
    [rad/s].
[run]
    ``duration`` (600 s), ``dt`` (0.05 s), ``seed`` (1), ``n_components`` (200).
[controller]
    ``kind`` ("none" or "fixed"), ``deflection_deg`` (every actuator input held there).
[outputs]
    ``points`` = {name = [x, y]} [m], ``variables`` (the run's variables to write).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

from seakeep.conventions import froude_speed, knots_to_mps
from seakeep.errors import InputError

__all__ = ["SimulationConfig", "VesselConfig", "SeaConfig", "RunConfig", "ControllerConfig", "OutputsConfig"]

KEYS = {
    "vessel": {"fn", "speed", "speed_kn", "theory", "dofs", "hull", "vcg", "course_keeping"},
    "sea": {"kind", "hs", "tp", "gamma", "direction_deg", "spreading", "amplitude", "omega"},
    "run": {"duration", "dt", "seed", "n_components"},
    "controller": {"kind", "deflection_deg"},
    "outputs": {"points", "variables"},
}
SEA_KINDS = ("regular", "jonswap", "pierson_moskowitz")
CONTROLLER_KINDS = ("none", "fixed")


@dataclass(frozen=True)
class VesselConfig:
    """[vessel]: the speed as given (``speed_key`` one of "fn", "speed", "speed_kn"), the theory,
    the DOFs, an optional hull file with the height of G, and the course-keeping stiffness."""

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
    spreading: object = None
    amplitude: float | None = None
    omega: float | None = None


@dataclass(frozen=True)
class RunConfig:
    """[run]: duration [s], time step [s], seed and number of wave components."""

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
        path = Path(path)
        try:
            cfg = tomllib.loads(path.read_text())
        except tomllib.TOMLDecodeError as err:
            raise InputError(f"{path}: not valid TOML ({err}).") from None
        _check_keys(path, cfg)
        return cls(
            path=path,
            vessel=_vessel(path, cfg.get("vessel", {})),
            sea=_sea(path, cfg.get("sea", {})),
            run=_run(cfg.get("run", {})),
            controller=_controller(path, cfg.get("controller", {})),
            outputs=_outputs(cfg.get("outputs", {})),
        )


def _check_keys(path, cfg) -> None:
    for table, keys in KEYS.items():
        extra = set(cfg.get(table, {})) - keys
        if extra:
            raise InputError(f"{path}: unknown key(s) {sorted(extra)} in [{table}]; allowed: {sorted(keys)}.")
    extra = set(cfg) - set(KEYS)
    if extra:
        raise InputError(f"{path}: unknown table(s) {sorted(extra)}; allowed: {sorted(KEYS)}.")


def _vessel(path, ves) -> VesselConfig:
    given = [k for k in ("fn", "speed", "speed_kn") if k in ves]
    if len(given) != 1:
        raise InputError(f"{path}: give exactly one of fn, speed [m/s], speed_kn in [vessel]; got {given}.")
    hull = None
    if "hull" in ves:  # an offsets file (docs/hull_format.md), relative to the config's folder
        hull = path.parent / ves["hull"]
        if "vcg" not in ves:
            raise InputError(f"{path}: a [vessel] hull needs vcg, the height of G above the waterline [m].")
    return VesselConfig(
        speed_key=given[0],
        speed_value=float(ves[given[0]]),
        theory=ves.get("theory", "2.5d-linear"),
        dofs=tuple(ves.get("dofs", ("Heave", "Pitch"))),
        hull=hull,
        vcg=float(ves["vcg"]) if "vcg" in ves else None,
        course_keeping=ves.get("course_keeping"),
    )


def _sea(path, sea) -> SeaConfig:
    kind = sea.get("kind", "jonswap")
    if kind not in SEA_KINDS:
        raise InputError(f"{path}: [sea] kind must be regular, jonswap or pierson_moskowitz; got {kind!r}.")
    direction = math.radians(float(sea.get("direction_deg", 180.0)))
    if kind == "regular":
        return SeaConfig(
            kind=kind, direction=direction, amplitude=float(sea["amplitude"]), omega=float(sea["omega"])
        )
    return SeaConfig(
        kind=kind,
        direction=direction,
        hs=float(sea["hs"]),
        tp=float(sea["tp"]),
        gamma=float(sea.get("gamma", 3.3 if kind == "jonswap" else 1.0)),
        spreading=sea.get("spreading"),
    )


def _run(run) -> RunConfig:
    return RunConfig(
        duration=float(run.get("duration", 600.0)),
        dt=float(run.get("dt", 0.05)),
        seed=int(run.get("seed", 1)),
        n_components=int(run.get("n_components", 200)),
    )


def _controller(path, ctl) -> ControllerConfig:
    kind = ctl.get("kind", "none")
    if kind not in CONTROLLER_KINDS:
        raise InputError(f"{path}: [controller] kind must be 'none' or 'fixed'; got {kind!r}.")
    return ControllerConfig(kind=kind, deflection=math.radians(float(ctl.get("deflection_deg", 0.0))))


def _outputs(out) -> OutputsConfig:
    points = None
    if "points" in out:
        points = {str(k): (float(v[0]), float(v[1])) for k, v in out["points"].items()}
    return OutputsConfig(points=points, variables=tuple(out["variables"]) if "variables" in out else None)
