"""Checks of :func:`seakeep.hydro.solve`'s inputs: frequencies, headings and physical constants,
refused before any work with a message that says what was received and what is expected."""

from __future__ import annotations

import math

import numpy as np

from seakeep.errors import InputError

__all__ = ["check_gravity", "check_positive", "frequencies", "headings"]


def frequencies(name, values) -> np.ndarray:
    w = np.atleast_1d(np.asarray(values, dtype=float))
    if w.ndim != 1 or w.size == 0:
        raise InputError(f"{name} must be a 1-D array of frequencies [rad/s]; got shape {w.shape}.")
    if not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise InputError(f"{name} must be finite and > 0 rad/s; got min {w.min()!r}.")
    if np.any(np.diff(w) <= 0):
        raise InputError(f"{name} must be strictly increasing (sorted, no duplicates).")
    return w


def check_positive(name: str, value, expected: str) -> None:
    """Refuse a physical constant that is not a finite number > 0 (a bool is not a number)."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        v = math.nan
    if isinstance(value, bool) or not (math.isfinite(v) and v > 0):
        raise InputError(f"{name} = {value!r}; expected {expected}.")


def check_gravity(g) -> None:
    check_positive(
        "g",
        g,
        "the acceleration of gravity, a finite number > 0 m/s² (9.81 on Earth): the waves and the "
        "encounter frequencies depend on it",
    )


def headings(wave_direction) -> np.ndarray:
    """Wave directions β [rad] as a 1-D array, refusing non-finite ones and |β| > 2π (degrees)."""
    beta = np.atleast_1d(np.asarray(wave_direction, dtype=float))
    if not np.all(np.isfinite(beta)):
        raise InputError(f"wave_direction must be finite [rad]; got {beta.tolist()!r}.")
    if beta.size and np.abs(beta).max() > 2 * math.pi:
        bad = float(beta[np.argmax(np.abs(beta))])
        raise InputError(
            f"wave_direction = {bad:g} is beyond ±2π rad: headings are in radians (π = head seas); "
            f"convert degrees with math.radians or numpy.radians ({bad:g} deg = "
            f"{math.radians(bad):.6g} rad)."
        )
    return beta
