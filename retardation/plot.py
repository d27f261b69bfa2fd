"""Plots of a radiation fit: data against model for A(ω), B(ω) and K(t), entry by entry."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from seakeep import lazy
from seakeep.retardation.impulse import default_time_grid, impulse_response
from seakeep.retardation.report import format_r2

xr = lazy.module("xarray")

__all__ = ["plot_fit"]


def plot_fit(ds: xr.Dataset, model, path, *, entries=None, title: str | None = None) -> Path:
    """Draw the dataset's A(ω), B(ω) and K(t) beside the model's, one column per entry.

    Parameters
    ----------
    ds
        The hydro dataset the model was fitted to.
    model
        :class:`~seakeep.retardation.RadiationModel`.
    path
        Output image file.
    entries
        (k, j) DOF-name pairs to draw (default: the diagonal).
    title
        Figure title.
    """
    import matplotlib  # imported here so that the backend is chosen only when drawing

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import ticker

    dofs = list(model.dofs)
    entries = [(d, d) for d in dofs] if entries is None else list(entries)
    w = ds["omega"].values
    valid = ds["valid"].values if "valid" in ds else np.ones(w.size, bool)
    wf = np.geomspace(w[0], w[-1], 300)
    a_m, b_m = model.frequency_response(wf)
    t = default_time_grid(w)
    t = t[t <= 6.0 / w[0]]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        k_d = impulse_response(ds, t).values
    k_m = model.memory.impulse(t)
    fig, axes = plt.subplots(
        3, len(entries), figsize=(3.4 * len(entries), 8), layout="constrained", squeeze=False
    )
    for c, (ki, kj) in enumerate(entries):
        i, j = dofs.index(ki), dofs.index(kj)
        rows = (
            (ds["added_mass"].values[:, i, j], a_m[:, i, j], "A", model.report.r2_added_mass[i, j]),
            (ds["radiation_damping"].values[:, i, j], b_m[:, i, j], "B", model.report.r2_damping[i, j]),
        )
        for r, (data, fit, lab, r2) in enumerate(rows):
            ax = axes[r, c]
            ax.plot(w[valid], data[valid], "ko", ms=3, label="data")
            if not valid.all():
                ax.plot(w[~valid], data[~valid], "o", mfc="none", mec="0.6", ms=3, label="data (masked)")
            ax.plot(wf, fit, "r-", lw=1.2, label="state-space model")
            _log_frequency_axis(ax, ticker)
            ax.set_title(f"{lab} {ki}-{kj}  R² {format_r2(r2)}", fontsize="small")
            ax.set_xlabel("ω [rad/s]")
        ax = axes[2, c]
        ax.plot(t, k_d[:, i, j], "k-", lw=1, label="K(t) of the data")
        ax.plot(t, k_m[:, i, j], "r--", lw=1, label="C e^{At} B")
        ax.set_title(f"K {ki}-{kj}  R² {format_r2(model.report.impulse_r2[i, j])}", fontsize="small")
        ax.set_xlabel("t [s]")
    axes[0, 0].legend(fontsize="x-small")
    axes[2, 0].legend(fontsize="x-small")
    fig.suptitle(
        title
        or f"radiation fit: {model.report.n_poles} poles, order {model.report.order}, "
        f"U = {model.forward_speed:.3g} m/s"
    )
    path = Path(path)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def _log_frequency_axis(ax, ticker) -> None:
    """A log ω axis labelled in plain numbers at 1, 2 and 5 per decade, the minor ticks
    unlabelled (matplotlib labels them all on a band of less than a decade, and they overlap)."""
    ax.set_xscale("log")
    ax.xaxis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(ticker.NullFormatter())
