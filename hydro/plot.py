"""Plots of a hull (body plan, waterplane, profile) and of a hydro dataset (matplotlib, no GUI needed)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from seakeep.hydro.geometry import Hull

__all__ = ["plot_hull", "plot_hydro"]


def plot_hull(hull: Hull, path, *, heave: float = 0.0, pitch: float = 0.0, title: str | None = None) -> Path:
    """Draw the body plan, the waterplane and the profile of ``hull`` into an image file.

    Body plan: sections aft of the centre of the station range on the left (−y), forward on the
    right (+y), the design waterline dashed. Waterplane: waterline half-breadths ±b(x) at the
    given attitude. Profile: keel line, deck line and the waterline.

    Parameters
    ----------
    hull
        The hull.
    path
        Output file (PNG, SVG or PDF by its suffix).
    heave, pitch
        Attitude for the waterline [m, up] and [rad, bow down].
    title
        Figure title (default: the hull's name).

    Returns
    -------
    pathlib.Path
        The file written.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    x = hull.x
    mid = 0.5 * (x[0] + x[-1])
    w = hull.wetted(heave=heave, pitch=pitch)
    fig = plt.figure(figsize=(12, 6), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=[1.0, 1.4])
    ax_body = fig.add_subplot(grid[:, 0])
    ax_plan = fig.add_subplot(grid[0, 1])
    ax_prof = fig.add_subplot(grid[1, 1], sharex=ax_plan)

    for s in hull.sections:
        side = -1.0 if s.x < mid else 1.0
        ax_body.plot(side * s.y, s.z, color="tab:blue" if side > 0 else "tab:red", lw=0.8)
    ymax = max(float(s.y.max()) for s in hull.sections)
    ax_body.axhline(0.0, color="k", ls="--", lw=0.8)
    ax_body.axvline(0.0, color="k", lw=0.5)
    ax_body.set_aspect("equal")
    ax_body.set_xlim(-1.1 * ymax - 1e-9, 1.1 * ymax + 1e-9)
    ax_body.set_xlabel("y [m]  (left: aft half, right: forward half)")
    ax_body.set_ylabel("z [m]")
    ax_body.set_title("body plan")

    b = w.half_breadth
    ax_plan.fill_between(x, -b, b, color="tab:blue", alpha=0.25, lw=0)
    ax_plan.plot(x, b, "tab:blue", x, -b, "tab:blue")
    ax_plan.plot(x, np.zeros_like(x), "k", lw=0.5)
    ax_plan.set_ylabel("y [m]")
    ax_plan.set_title("waterplane (half-breadths at the waterline)")

    keel = np.array([s.z[0] for s in hull.sections])
    deck = np.array([s.deck for s in hull.sections])
    ax_prof.plot(x, keel, "k", label="keel")
    ax_prof.plot(x, deck, "0.5", label="deck")
    ax_prof.plot(x, w.waterline_z, "tab:blue", ls="--", label="waterline (hull frame)")
    for xi, k, d in zip(x, keel, deck):
        ax_prof.plot([xi, xi], [k, d], color="0.85", lw=0.5, zorder=0)
    ax_prof.set_xlabel("x [m]  (vessel frame, bow to the right)")
    ax_prof.set_ylabel("z [m]")
    ax_prof.set_title("profile")
    ax_prof.legend(loc="best", fontsize="small")
    fig.suptitle(title or hull.name)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_hydro(ds, path, *, rao=None, title: str | None = None):
    """Draw A(ω), B(ω) (diagonal and heave–pitch coupling), |X|(ω) per heading and, when given,
    the RAOs of heave and pitch, into an image file.

    Parameters
    ----------
    ds
        Hydro dataset (``seakeep.hydro.solve``).
    path
        Output image file.
    rao
        Optional RAO DataArray (``seakeep.hydro.rao``) to draw.
    title
        Figure title (default: theory and speed).

    Returns
    -------
    pathlib.Path
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    has_x = "excitation_force" in ds
    ncols = 2 + int(has_x) + int(rao is not None)
    fig, axes = plt.subplots(1, ncols, figsize=(4.6 * ncols, 4.2), layout="constrained")
    dofs = [str(d) for d in ds["influenced_dof"].values]
    for ax, var, label in ((axes[0], "added_mass", "added mass"), (axes[1], "radiation_damping", "damping")):
        _plot_radiation(ax, ds, var, label, dofs)
    if has_x:
        _plot_excitation(axes[2], ds, dofs)
    if rao is not None:
        _plot_rao(axes[-1], rao, float(ds.coords["g"]), dofs)
    fig.suptitle(title or f"{ds.attrs.get('theory', '')}, U = {float(ds.coords['forward_speed']):.3g} m/s")
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


_UNITS = {"Sway": "kg", "Heave": "kg", "Roll": "kg m²", "Pitch": "kg m²", "Yaw": "kg m²"}


def _plot_radiation(ax, ds, var: str, label: str, dofs) -> None:
    w = ds["omega"].values
    for d in dofs:
        unit = _UNITS[d] + ("" if var == "added_mass" else "/s")
        ax.plot(w, ds[var].sel(influenced_dof=d, radiating_dof=d).values, label=f"{d}-{d} [{unit}]")
    if "Heave" in dofs and "Pitch" in dofs:
        for a, b, ls in (("Heave", "Pitch", "--"), ("Pitch", "Heave", ":")):
            ax.plot(
                w, ds[var].sel(influenced_dof=a, radiating_dof=b).values, "k", ls=ls, lw=1, label=f"{a}-{b}"
            )
    ax.set_yscale("symlog", linthresh=1e-3 * float(abs(ds[var]).max() or 1.0))
    ax.set_xlabel("encounter frequency ω [rad/s]")
    ax.set_title(label)
    ax.legend(fontsize="x-small")


def _plot_excitation(ax, ds, dofs) -> None:
    for b in ds["wave_direction"].values:
        for d in ("Heave", "Pitch"):
            if d in dofs:
                ax.plot(
                    ds["wave_omega"].values,
                    np.abs(ds["excitation_force"].sel(wave_direction=b, influenced_dof=d).values),
                    label=f"|X_{d}| β={math.degrees(float(b)):.0f}°",
                )
    ax.set_yscale("log")
    ax.set_xlabel("wave frequency ω₀ [rad/s]")
    ax.set_title("excitation per m of wave [N, N m]")
    ax.legend(fontsize="x-small")


def _plot_rao(ax, rao, g: float, dofs) -> None:
    w0 = rao["wave_omega"].values
    for b in rao["wave_direction"].values:
        deg = math.degrees(float(b))
        if "Heave" in dofs:
            ax.plot(
                w0, np.abs(rao.sel(wave_direction=b, dof="Heave").values), label=f"heave [m/m] β={deg:.0f}°"
            )
        if "Pitch" in dofs:
            ax.plot(
                w0,
                np.abs(rao.sel(wave_direction=b, dof="Pitch").values) / (w0**2 / g),
                "--",
                label=f"pitch / k [rad/rad] β={deg:.0f}°",
            )
    ax.set_xlabel("wave frequency ω₀ [rad/s]")
    ax.set_title("RAOs")
    ax.legend(fontsize="x-small")
