"""Checks of :func:`seakeep.hydro.solve`'s inputs: frequencies, headings and physical constants,
refused before any work with a message that says what was received and what is expected."""

from __future__ import annotations

import math

import numpy as np

from seakeep.errors import InputError, check_option
from seakeep.hydro.twofive.quasi_steady import WALL_SIDED_DEG, waterline_corners

__all__ = ["check_gravity", "check_interaction", "check_positive", "frequencies", "headings"]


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


def check_interaction(interaction, steady_theory, *, theory, forward_speed, hull, dofs) -> None:
    """Refuse an interaction option that has no meaning or is not verified for this case."""
    if interaction is None:
        return
    check_option("interaction", interaction, ("quasi-steady", "march"))
    check_option("steady_theory", steady_theory, ("linear", "nonlinear"))
    if theory != "2.5d-linear" or forward_speed <= 0:
        raise InputError(
            f"interaction={interaction!r} is of the 2.5D theory at speed; got theory={theory!r} at "
            f"{forward_speed:g} m/s: use theory='2.5d-linear' and forward_speed > 0."
        )
    if interaction != "march":
        return
    if steady_theory != "linear":
        raise InputError(
            "interaction='march' pairs the linear steady flow with the linear surface conditions; the "
            "nonlinear pairing is not done: use steady_theory='linear', or interaction='quasi-steady'."
        )
    if "Roll" in dofs:
        raise InputError(
            "interaction='march' is not verified in roll (its particular solution's surface flux is "
            "still differenced); leave 'Roll' out of dofs or use interaction='quasi-steady'."
        )
    x, alpha, _ = waterline_corners(hull)
    bad = np.isfinite(alpha) & (alpha > math.radians(WALL_SIDED_DEG))
    if bad.any():
        k = int(np.flatnonzero(bad)[np.argmax(alpha[bad])])
        raise InputError(
            f"interaction='march' does not converge where the hull is flared at its waterline: {hull.name!r} "
            f"is at {int(bad.sum())} of {int(np.isfinite(alpha).sum())} stations (fluid angle up to "
            f"{math.degrees(alpha[k]):.1f} deg at x = {x[k]:.4g} m; wall-sided is 90, the steady flow's "
            "second derivatives are then not integrable there: docs/validation.md §4); use "
            "interaction='quasi-steady'."
        )
