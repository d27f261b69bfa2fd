"""The wave excitation of a vessel at any frequencies and directions, interpolated from its hydro
dataset (:meth:`seakeep.sim.VesselModel.excitation`)."""

from __future__ import annotations

import math

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError

xr = lazy.module("xarray")
interpolate = lazy.module("scipy.interpolate")

__all__ = ["excitation_at"]


def excitation_at(hydro: xr.Dataset, omega, direction) -> np.ndarray:
    """X(ω, β) (N, n) per unit wave amplitude from the hydro dataset's ``excitation_force``,
    interpolated linearly (real and imaginary parts) in ω [rad/s] and β [rad] (periodic in β when
    the headings close the circle); e^{+iω_e t}, phase at the origin.

    Raises
    ------
    InputError
        Frequencies outside the data's, or directions outside the headings (with the fix).
    """
    x = hydro["excitation_force"]
    wq = np.asarray(omega, float).reshape(-1)
    bq = np.broadcast_to(np.asarray(direction, float), wq.shape)
    ww = x["wave_omega"].values
    bb = x["wave_direction"].values
    if wq.min() < ww[0] * (1 - 1e-9) or wq.max() > ww[-1] * (1 + 1e-9):
        raise InputError(
            f"wave frequencies {wq.min():.4g}-{wq.max():.4g} rad/s outside the excitation data "
            f"{ww[0]:.4g}-{ww[-1]:.4g} rad/s; build the vessel with a wider wave_omega."
        )
    vals = x.values  # (Ω, D, n)
    if bb.size == 1:
        if not np.allclose(np.angle(np.exp(1j * (bq - bb[0]))), 0.0, atol=1e-9):
            raise InputError(
                f"the excitation is known at β = {bb[0]:.4g} rad only; got directions "
                f"{np.unique(bq)}; build the vessel with headings that cover them."
            )
        per = vals[:, 0, :]
        return np.stack(
            [
                np.interp(wq, ww, per[:, k].real) + 1j * np.interp(wq, ww, per[:, k].imag)
                for k in range(per.shape[1])
            ],
            axis=1,
        )
    # directions onto the grid's turn [bb0, bb0 + 2π); periodic when the grid closes the circle
    bq = bb[0] + np.mod(bq - bb[0], 2 * math.pi)
    closes = bb[-1] - bb[0] >= 2 * math.pi - 1e-9
    if closes:
        bq = np.where(bq > bb[-1], bq - 2 * math.pi, bq)
    elif bq.max() > bb[-1] + 1e-9:
        raise InputError(
            f"wave directions up to {math.degrees(float(bq.max())):.4g} deg (taken onto "
            f"[{math.degrees(bb[0]):.4g}, {math.degrees(bb[0]) + 360:.4g}) deg) lie outside the "
            f"excitation headings {np.round(np.degrees(bb), 4).tolist()} deg; build the vessel with "
            "headings that cover the sea's spread."
        )
    bq = np.clip(bq, bb[0], bb[-1])
    out = np.zeros((wq.size, vals.shape[2]), complex)
    for k in range(vals.shape[2]):
        for part, f in ((1.0, np.real), (1j, np.imag)):
            itp = interpolate.RegularGridInterpolator((ww, bb), f(vals[:, :, k]), bounds_error=True)
            out[:, k] += part * itp(np.stack([wq, bq], axis=1))
    return out
