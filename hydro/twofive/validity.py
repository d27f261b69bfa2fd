"""Where the 2.5D theory applies: τ = ωU/g > 1/4 (no upstream influence) and Fn ≥ 0.5 (no
transverse waves); masks, warnings and the longest wave a march's free surface must hold."""

from __future__ import annotations

import math
import warnings

import numpy as np

from seakeep.errors import ValidityWarning

__all__ = ["TAU_MIN", "FN_MIN", "froude_validity", "validity", "tau_valid", "longest_valid_wave"]

#: The theory has no upstream influence: it needs τ = ωU/g > 1/4.
TAU_MIN = 0.25
#: The theory neglects the transverse waves: the seed (§3) finds its steady flow in good agreement
#: with Michell's integral "at high Froude number (greater than ca. 0.5)" and in large
#: disagreement below; Fn = U/√(gL) below this is flagged.
FN_MIN = 0.5


def froude_validity(hull, forward_speed: float, g: float) -> tuple[float, bool]:
    """The Froude number U/√(g L) (L the waterline length) and whether it is in the 2.5D theory's
    range, Fn ≥ :data:`FN_MIN`; warns with :class:`~seakeep.errors.ValidityWarning` when not.
    ``hull`` is a :class:`~seakeep.hydro.Hull` (its waterline length is read)."""
    length = float(hull.length)
    fn = float(forward_speed) / math.sqrt(g * length) if length > 0 else math.inf
    ok = fn >= FN_MIN
    if not ok:
        warnings.warn(
            f"Froude number {fn:.3g} (U = {forward_speed:.4g} m/s, L = {length:.4g} m) is below {FN_MIN}: "
            "the 2.5D theory neglects the transverse waves and disagrees with Michell's integral there "
            "(Faltinsen & Zhao 1991, §3); use a strip theory ('stf') at this speed. "
            "The dataset records it in attrs 'froude_number' and 'froude_number_valid'.",
            ValidityWarning,
            stacklevel=3,
        )
    return fn, ok


def tau_valid(omega, forward_speed, g) -> np.ndarray:
    """The mask τ = ωU/g > :data:`TAU_MIN` of the frequencies where the theory applies."""
    return np.asarray(omega) * forward_speed / g > TAU_MIN


def longest_valid_wave(omega, forward_speed, g) -> float:
    """The deep-water wavelength 2πg/ω² [m] of the lowest valid frequency (of the lowest of all
    when none is valid): the surface of a march must be wide enough for it."""
    w = np.asarray(omega, dtype=float)
    valid = tau_valid(w, forward_speed, g)
    wl = w[valid] if valid.any() else w
    return 2 * math.pi * g / wl.min() ** 2


def validity(omega, forward_speed, g):
    """Mask τ = ωU/g > 1/4 and warn about the frequencies outside it."""
    tau = np.asarray(omega) * forward_speed / g
    mask = tau_valid(omega, forward_speed, g)
    if not mask.all():
        warnings.warn(
            f"{int((~mask).sum())} of {mask.size} frequencies have tau = omega U / g <= {TAU_MIN} "
            f"(lowest tau {tau.min():.3g}): the 2.5D theory has no upstream influence and does not apply "
            "there; they are flagged invalid in the dataset's 'valid' mask.",
            ValidityWarning,
            stacklevel=3,
        )
    return mask
