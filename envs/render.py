"""The env's ``rgb_array`` frame: a side view of hull, waves and tabs, drawn without a GUI."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["side_view"]


def side_view(core, i: int, *, width: int = 640, height: int = 320) -> np.ndarray:
    """RGB (height, width, 3) uint8 of copy ``i``: the hull's profile (keel and deck lines,
    heaved and pitched), the wave elevation along the centreline and the tab deflections
    (drawn 10× enlarged), in the vessel frame, x forward to the right."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    v, s = core.vessel, core.sim
    heave, pitch = float(s.position[i, v.dofs.index("Heave")]), float(s.position[i, v.dofs.index("Pitch")])
    fig = Figure(figsize=(width / 80, height / 80), dpi=80)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes([0.06, 0.12, 0.92, 0.8])
    x = np.linspace(-0.75 * v.length, 0.75 * v.length, 200)
    rz = core.realizations[i]
    eta = rz.elevation(s.time[i], x, 0.0) if rz is not None else np.zeros_like(x)
    ax.fill_between(x, eta, -6.0, color="#3a78c2", alpha=0.5, lw=0)
    if v.hull is not None:
        xs = v.hull.x
        keel = np.array([sec.keel_z for sec in v.hull.sections])
        deck = np.array([sec.deck for sec in v.hull.sections])
        prof = np.concatenate([np.stack([xs, keel], 1), np.stack([xs, deck], 1)[::-1]])
        z = heave + prof[:, 1] - prof[:, 0] * math.sin(pitch)  # pitch positive bow down
        xr = prof[:, 0] * math.cos(pitch)
        ax.fill(xr, z, color="#d9592f", lw=1, ec="k")
        tabs = core.tabs
        for k, colour in enumerate(("#222222", "#777777")):
            d = float(s.act[i, k]) * 10
            x0 = tabs.x_transom
            z0 = heave + keel[0] - x0 * math.sin(pitch)
            ax.plot(
                [x0, x0 - 4 * tabs.chord * math.cos(d)],
                [z0, z0 - 4 * tabs.chord * math.sin(d)],
                color=colour,
                lw=3,
            )
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(-6.0, 6.0)
    ax.set_aspect("equal")
    ax.set_title(
        f"t = {s.time[i]:.2f} s  heave {heave:+.2f} m  pitch {math.degrees(pitch):+.1f}°  "
        f"tabs {math.degrees(s.act[i, 0]):.1f}° / {math.degrees(s.act[i, 1]):.1f}°",
        fontsize=9,
    )
    ax.set_xlabel("x [m]", fontsize=8)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()
