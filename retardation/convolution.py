"""The direct convolution of the radiation memory: the slow, exact reference for the state-space model."""

from __future__ import annotations

import numpy as np

from seakeep.errors import DimensionError, InputError

__all__ = ["convolve_memory"]


def convolve_memory(kernel, velocity, dt: float) -> np.ndarray:
    """μ(t_n) = ∫₀^{t_n} K(t_n − τ) ẋ(τ) dτ by the trapezoidal rule on a uniform grid.

    Parameters
    ----------
    kernel
        (T, n, n) K at t = 0, dt, 2 dt, ... (e.g. :func:`seakeep.retardation.impulse_response`
        on that grid); beyond its last time K is taken as zero.
    velocity
        (N, n) ẋ at t = 0, dt, ..., ẋ(0) the value at the start (the motion starts from rest
        before it).
    dt
        Step [s] > 0.

    Returns
    -------
    numpy.ndarray
        (N, n) memory force μ; the radiation force on the hull is −μ. Cost O(N · T · n²).
    """
    k = np.asarray(kernel, float)
    v = np.asarray(velocity, float)
    if k.ndim != 3 or v.ndim != 2 or k.shape[1] != v.shape[1] or k.shape[2] != v.shape[1]:
        raise DimensionError(
            f"kernel (T, n, n) and velocity (N, n) must share n; got {k.shape} and {v.shape}."
        )
    if not (dt > 0 and np.isfinite(dt)):
        raise InputError(f"dt must be > 0 s; got {dt!r}.")
    nt = k.shape[0]
    out = np.zeros_like(v)
    for i in range(v.shape[0]):
        m = min(i + 1, nt)
        kk = k[:m]  # K(0), K(dt), ... against ẋ(t_i), ẋ(t_i − dt), ...
        vv = v[i::-1][:m]
        wts = np.ones(m)
        wts[0] = 0.5
        if m == i + 1:
            wts[-1] = 0.5 if m > 1 else 0.0
        out[i] = dt * np.einsum("t,tij,tj->i", wts, kk, vv)
    return out
