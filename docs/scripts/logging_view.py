"""The picture of the rerun 3D view in docs/validation.md §7, drawn from an .rrd file's own data.

The rerun viewer needs a GPU (or a software Vulkan driver) to render headless; this draws the
same content with matplotlib instead, read back from the recording with rerun's reader: the hull
mesh on its logged pose and the logged wave patch at one instant, beside the heave and pitch
series. Usage: ``python3 docs/scripts/logging_view.py [RUN.rrd [TIME_S]]`` (without a file it
simulates 60 s of the built-in vessel in a JONSWAP sea first).
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
from pathlib import Path

import numpy as np


def _component(path, entity, component, static=False):
    """(times [ns] or None, rows) of one component of one entity, over all its chunks."""
    from rerun.chunk import RrdReader

    times, rows = [], []
    for ch in (
        RrdReader(str(path)).store().stream().filter(content=entity, components=component, is_static=static)
    ):
        rb = ch.to_record_batch()
        col = rb.column(component)
        offs = col.offsets.to_numpy()
        inner = col.flatten()
        width = getattr(inner.type, "list_size", 1)
        vals = (inner.flatten() if width > 1 else inner).to_numpy(zero_copy_only=False).reshape(-1, width)
        rows += [vals[offs[i] : offs[i + 1]] for i in range(len(offs) - 1)]
        if not static:
            times.append(rb.column("time").cast("int64").to_numpy())
    if not static:
        order = np.argsort(np.concatenate(times), kind="stable")
        return np.concatenate(times)[order], [rows[i] for i in order]
    return None, rows


def _rotation(q):
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def draw(rrd, out, at: float) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    _, hv = _component(rrd, "/world/vessel/hull", "Mesh3D:vertex_positions", static=True)
    _, ht = _component(rrd, "/world/vessel/hull", "Mesh3D:triangle_indices", static=True)
    tt, tr = _component(rrd, "/world/vessel", "Transform3D:translation")
    _, qq = _component(rrd, "/world/vessel", "Transform3D:quaternion")
    wt, wv = _component(rrd, "/world/waves", "Mesh3D:vertex_positions")
    _, wtri = _component(rrd, "/world/waves", "Mesh3D:triangle_indices", static=True)
    th, pos = _component(rrd, "/motions/position", "Scalars:scalars")  # a series per DOF: Heave, Pitch
    pos = np.asarray([np.ravel(p) for p in pos], float)
    heave, pitch = pos[:, :1], pos[:, 1:2]
    k = int(np.searchsorted(tt, at * 1e9, side="right")) - 1  # the latest sample at `at`, as the viewer shows
    hull = np.asarray(hv[0], float) @ _rotation(qq[k][0]).T + tr[k][0]
    kw = int(np.searchsorted(wt, at * 1e9, side="right")) - 1
    wave = np.asarray(wv[kw], float)
    fig = plt.figure(figsize=(12, 5))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ax.plot_trisurf(
        wave[:, 0],
        wave[:, 1],
        wave[:, 2],
        triangles=np.asarray(wtri[0]),
        color="tab:blue",
        alpha=0.55,
        linewidth=0,
    )
    ax.plot_trisurf(
        hull[:, 0], hull[:, 1], hull[:, 2], triangles=np.asarray(ht[0]), color="tab:orange", linewidth=0
    )
    ax.set_box_aspect((60, 30, 12))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.view_init(elev=18, azim=-60)
    ax.set_title(f"world/vessel and world/waves at t = {at:.1f} s (from the .rrd)")
    ax2 = fig.add_subplot(2, 2, 2)
    ax2.plot(th / 1e9, np.concatenate(heave).ravel())
    ax2.axvline(at, color="k", lw=0.8)
    ax2.set_ylabel("Heave [m]")
    ax3 = fig.add_subplot(2, 2, 4, sharex=ax2)
    ax3.plot(th / 1e9, np.degrees(np.concatenate(pitch).ravel()))
    ax3.axvline(at, color="k", lw=0.8)
    ax3.set_ylabel("Pitch [deg]")
    ax3.set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)
    return Path(out)


def main() -> int:
    os.environ.setdefault("CI", "true")
    out = Path(__file__).resolve().parents[1] / "figures" / "logging_3d_view.png"
    if len(sys.argv) > 1:
        rrd, at = Path(sys.argv[1]), float(sys.argv[2]) if len(sys.argv) > 2 else 30.0
    else:
        from seakeep.sim import RerunRecorder, Sea, default_vessel, simulate

        rrd, at = Path(tempfile.mkdtemp()) / "view.rrd", 42.0
        vessel = default_vessel(forward_speed=0.57 * math.sqrt(9.81 * 40.0))
        simulate(
            vessel,
            Sea.jonswap(hs=2.5, tp=10.0),
            duration=60.0,
            dt=0.05,
            seed=1,
            recorders=[RerunRecorder(rrd)],
        )
    print(f"wrote {draw(rrd, out, at)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
