"""rerun sink: a run as an .rrd recording (or streamed to a viewer) that opens with a useful layout.

Entities (timeline ``time``, ns of simulated time; units in each series' legend name):

- ``motions/{position,velocity,acceleration,force}`` — a series per DOF [m, rad, …];
- ``waves/elevation`` — η at the vessel-frame origin [m];
- ``actuators/deflection``, ``controller/command`` — a series per actuator input [rad];
- ``comfort/vertical_acceleration`` — a series per point [m/s²]; ``reward`` (an env's runs);
- ``world/vessel`` — the pose (heave as z, roll/pitch/yaw as a quaternion), with the hull mesh
  ``world/vessel/hull`` under it; ``world/waves`` — a 60 m × 30 m patch of the wave surface
  around the vessel at 4 Hz (vessel-frame x forward, z up);
- ``config`` — the run's configuration (JSON) and ``summary`` — MSI and MSDV (Markdown).

All time series go in with ``send_columns`` (a call per entity per ``send_seconds`` of samples,
not per sample). The
default blueprint puts the 3D view beside grouped plots. The file gets its footer when the
recording is disconnected (:meth:`RerunRecorder.close`), also after an exception.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from seakeep.errors import InputError
from seakeep.sim.recorders.base import Recorder, RunHeader
from seakeep.sim.recorders.mcap import quaternion

__all__ = ["RerunRecorder"]

_UNITS = {"Surge": "m", "Sway": "m", "Heave": "m", "Roll": "rad", "Pitch": "rad", "Yaw": "rad"}
_DERIV = {"position": "", "velocity": "/s", "acceleration": "/s^2"}
#: wave patch: (x, y) extent [m] in the vessel frame, vertices per side, frames per second
PATCH = {"x": (-30.0, 30.0), "y": (-15.0, 15.0), "n": (33, 17), "rate": 4.0}


def _series_name(group: str, dof: str) -> str:
    if group == "force":
        return f"{dof} [{'N' if _UNITS.get(dof) == 'm' else 'N m'}]"
    return f"{dof} [{_UNITS.get(dof, '')}{_DERIV[group]}]"


#: entity → the block column it plots
_ENTITY_COLUMN = {
    "motions/position": "position",
    "motions/velocity": "velocity",
    "motions/acceleration": "acceleration",
    "motions/force": "force",
    "waves/elevation": "wave_elevation",
    "actuators/deflection": "actuator",
    "controller/command": "command",
    "comfort/vertical_acceleration": "vertical_acceleration",
    "reward": "reward",
}


def _series(header: RunHeader) -> dict:
    """{entity: the names (with units) of its series} of a run: one entity per group, a series
    per DOF, actuator input, point or reward term."""
    out = {f"motions/{g}": tuple(_series_name(g, d) for d in header.dofs) for g in _DERIV}
    out["motions/force"] = tuple(_series_name("force", d) for d in header.dofs)
    out["waves/elevation"] = ("elevation [m]",)
    if header.actuator_inputs:
        out["actuators/deflection"] = tuple(f"{a} deflection [rad]" for a in header.actuator_inputs)
        out["controller/command"] = tuple(f"{a} command [rad]" for a in header.actuator_inputs)
    out["comfort/vertical_acceleration"] = tuple(f"{p} [m/s^2]" for p in header.points)
    if header.reward_terms:
        out["reward"] = tuple(header.reward_terms)
    return out


def blueprint(header: RunHeader):
    """The default layout: the 3D view (hull on the waves) beside grouped time-series views."""
    import rerun.blueprint as rrb

    plots = [
        rrb.TimeSeriesView(name="Position", origin="/motions/position"),
        rrb.TimeSeriesView(name="Acceleration", origin="/motions/acceleration"),
        rrb.TimeSeriesView(name="Waves and comfort", origin="/", contents=["+ /waves/**", "+ /comfort/**"]),
    ]
    if header.actuator_inputs:
        plots.append(
            rrb.TimeSeriesView(name="Trim tabs", origin="/", contents=["+ /actuators/**", "+ /controller/**"])
        )
    if header.reward_terms:
        plots.append(rrb.TimeSeriesView(name="Reward", origin="/reward"))
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial3DView(name="Vessel", origin="/world"),
                rrb.TextDocumentView(name="Run", origin="/summary"),
                row_shares=[4, 1],
            ),
            rrb.Vertical(*plots),
            column_shares=[3, 2],
        ),
        rrb.TimePanel(state="collapsed"),
    )


class RerunRecorder(Recorder):
    """Log a run to rerun.

    Parameters
    ----------
    path
        The .rrd file to write; None to stream instead (``connect`` or ``spawn``).
    connect
        URL of a running viewer to stream to (e.g. ``"rerun+http://127.0.0.1:9876/proxy"``).
    spawn
        Start a viewer and stream to it.
    waves
        Log the wave-surface patch (default True when the sea is known).
    send_seconds
        Simulated time [s] of samples held before they are handed to rerun (default 10 s): fewer,
        larger ``send_columns`` calls; memory bounded by this span.

    Notes
    -----
    Each block is handed to rerun as it comes (``send_columns``); rerun encodes and writes it on
    its own threads, so memory stays bounded and a file holds the run up to its last flush. A
    run killed with SIGKILL leaves a file without its footer: rerun reads every complete chunk
    of it (``tests/sim/test_log_faults.py``), but ``rerun rrd verify`` refuses it — use the MCAP
    log when a run must survive a kill.
    """

    def __init__(
        self,
        path=None,
        *,
        connect: str | None = None,
        spawn: bool = False,
        waves: bool = True,
        send_seconds: float = 10.0,
    ):
        if path is None and connect is None and not spawn:
            raise InputError(
                "RerunRecorder needs a path to write, a viewer URL to connect to, or spawn=True."
            )
        self.path = None if path is None else Path(path)
        self.connect, self.spawn, self.waves = connect, bool(spawn), bool(waves)
        self.send_seconds = float(send_seconds)
        self._rec = None
        self._next_wave = 0.0
        self._held, self._held_n, self._patch = [], 0, None

    def start(self, header: RunHeader) -> None:
        import rerun as rr

        self._header = header
        import uuid

        self._next_wave, self._held, self._held_n, self._patch = 0.0, [], 0, None
        self._entities = _series(header)
        rec = rr.RecordingStream("seakeep", recording_id=f"seakeep-{uuid.uuid4()}")
        bp = blueprint(header)
        if self.path is not None:
            rec.save(str(self.path), default_blueprint=bp)
        elif self.connect is not None:
            rec.connect_grpc(self.connect, default_blueprint=bp)
        else:
            rec.spawn(default_blueprint=bp)
        self._rec = rec
        rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        if header.mesh is not None:
            v, tri = header.mesh
            rec.log(
                "world/vessel/hull",
                rr.Mesh3D(
                    vertex_positions=np.asarray(v, np.float32),
                    triangle_indices=np.asarray(tri, np.uint32),
                    albedo_factor=[217, 89, 51, 255],
                ),
                static=True,
            )
        for entity, names in _series(header).items():
            rec.log(entity, rr.SeriesLines(names=list(names)), static=True)
        rec.log("config", rr.TextDocument(json.dumps(header.config, indent=2, default=str)), static=True)
        if self.waves and header.wave_field is not None:  # the patch of sea around the vessel
            (x0, x1), (y0, y1), (nx, ny) = PATCH["x"], PATCH["y"], PATCH["n"]
            gx, gy = np.meshgrid(np.linspace(x0, x1, nx), np.linspace(y0, y1, ny), indexing="ij")
            self._grid = (gx.ravel(), gy.ravel())
            self._patch = header.wave_field(*self._grid)
            i = np.arange(nx - 1)[:, None] * ny + np.arange(ny - 1)[None, :]
            i = i.ravel()
            tri = np.concatenate([np.stack([i, i + ny, i + ny + 1], 1), np.stack([i, i + ny + 1, i + 1], 1)])
            rec.log(
                "world/waves",
                rr.Mesh3D.from_fields(
                    triangle_indices=tri.astype(np.uint32), albedo_factor=[40, 90, 200, 160]
                ),
                static=True,
            )

    def write(self, block: dict) -> None:
        """Hold the block; hand what is held to rerun once it spans ``send_seconds``."""
        self._held.append(block)
        self._held_n += len(block["time"])
        if self._held_n * self._header.dt >= self.send_seconds:
            self._send()

    def _send(self) -> None:
        import rerun as rr

        if not self._held:
            return
        held, self._held, self._held_n = self._held, [], 0
        block = {k: np.concatenate([np.asarray(b[k], float) for b in held]) for k in held[0]}
        rec, h = self._rec, self._header
        t = block["time"]
        ns = np.rint(t * 1e9).astype(np.int64)
        tcol = [rr.TimeColumn("time", duration=ns.astype("timedelta64[ns]"))]
        for entity, column in _ENTITY_COLUMN.items():
            if entity in self._entities:
                x = block[column].reshape(t.size, -1)
                rec.send_columns(entity, indexes=tcol, columns=rr.Scalars.columns(scalars=x))
        x = block["position"]
        get = {d: x[:, h.dofs.index(d)] if d in h.dofs else np.zeros(t.size) for d in _UNITS}
        trans = np.column_stack([get["Surge"], get["Sway"], get["Heave"]])
        quat = np.column_stack(quaternion(get["Roll"], get["Pitch"], get["Yaw"]))
        rec.send_columns(
            "world/vessel", indexes=tcol, columns=rr.Transform3D.columns(translation=trans, quaternion=quat)
        )
        if self._patch is not None:
            step = 1.0 / PATCH["rate"]
            tw = np.arange(max(self._next_wave, t[0]), t[-1] + 1e-9, step)
            if tw.size:
                self._next_wave = tw[-1] + step
                gx, gy = self._grid
                eta = self._patch(tw)  # (F, V)
                verts = np.stack(
                    [np.broadcast_to(gx, eta.shape), np.broadcast_to(gy, eta.shape), eta], axis=-1
                )
                wns = np.rint(tw * 1e9).astype(np.int64)
                rec.send_columns(
                    "world/waves",
                    indexes=[rr.TimeColumn("time", duration=wns.astype("timedelta64[ns]"))],
                    columns=rr.Mesh3D.columns(
                        vertex_positions=verts.reshape(-1, 3).astype(np.float32)
                    ).partition([gx.size] * tw.size),
                )

    def finish(self, summary: dict) -> None:
        import rerun as rr

        self._send()
        lines = ["| point | MSI [%] | MSDV [m/s^1.5] |", "|---|---|---|"]
        for p, a, b in zip(self._header.points, np.ravel(summary["msi"]), np.ravel(summary["msdv"])):
            lines.append(f"| {p} | {float(a):.3g} | {float(b):.3g} |")
        a = self._header.attrs
        text = (
            f"**seakeep run** — {a.get('radiation_theory', '')} radiation, "
            f"U = {a.get('forward_speed', 0):.4g} m/s, dt = {self._header.dt:g} s, "
            f"seed {a.get('seed', -1)}\n\n" + "\n".join(lines)
        )
        self._rec.log("summary", rr.TextDocument(text, media_type=rr.MediaType.MARKDOWN), static=True)

    def close(self) -> None:
        if self._rec is not None:
            try:
                self._send()  # a run that stopped early keeps what it computed
            finally:
                self._rec.disconnect()  # flushes and writes the footer
                self._rec = None
