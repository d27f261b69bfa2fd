"""The checks of an env's actions, shared by TrimTab-v0 and RideControl-v0 (issue 20's refusals).

An action is taken when it is an array of real numbers of the action space's shape with every
entry finite; finite values outside [-1, 1] pass (the cores clip them). Anything else is refused
by the env's own ``refuse(x, a, space, name)``, which names its action entries; ``want(space)``
says what was expected. The batch check tests the whole batch at once: a NaN or ±inf makes the
sum non-finite, and a finite batch's sum is finite unless it overflows (values near the float's
limit), which the exact test then clears — half ``np.isfinite(a).all()``'s cost.
"""

from __future__ import annotations

import math

import numpy as np

from seakeep.errors import InputError

#: dtype kinds of an action: bool, signed and unsigned integers, floats (as Box.contains casts them)
REAL = frozenset("biuf")

__all__ = ["REAL", "as_array", "checked_action", "checked_actions", "show"]


def checked_action(action, space, *, refuse, want) -> list:
    """The single env's action as a list of Python floats (ints, bools), or ``refuse``'s error."""
    a = action if type(action) is np.ndarray else as_array(action, space, "action", want)
    if a.shape != space.shape or a.dtype.kind not in REAL:
        refuse(action, a, space, "action")
    vals = a.tolist()
    for v in vals:
        if not math.isfinite(v):
            refuse(action, a, space, "action")
    return vals


def checked_actions(actions, space, *, refuse, want) -> np.ndarray:
    """The vector env's actions as an array of ``space.shape``, or ``refuse``'s error."""
    a = actions if type(actions) is np.ndarray else as_array(actions, space, "actions", want)
    if a.shape != space.shape or a.dtype.kind not in REAL or not math.isfinite(a.sum()):
        if a.shape != space.shape or a.dtype.kind not in REAL or not np.isfinite(a).all():
            refuse(actions, a, space, "actions")
    return a


def as_array(x, space, name, want) -> np.ndarray:
    """``x`` as a numpy array, or :class:`InputError` for what numpy cannot make one of."""
    try:
        return np.asarray(x)
    except (TypeError, ValueError) as exc:  # ragged nested sequences, objects numpy refuses
        raise InputError(
            f"{name} must be an array of real numbers; got {show(x)}, which numpy cannot make an array "
            f"of ({exc}); {want(space)}. Pass a numpy float array of shape {space.shape}."
        ) from None


def show(x, a=None) -> str:
    """What was received, briefly (``a``: its array, for the shape)."""
    if isinstance(x, np.ndarray):
        body = np.array2string(x, threshold=8, edgeitems=2, separator=", ", max_line_width=200)
        return f"an array of shape {x.shape} and dtype {x.dtype}: {body.replace(chr(10), '')}"
    text = repr(x)
    shape = "" if a is None else f" (shape {a.shape}, dtype {a.dtype})"
    return f"{type(x).__name__} {text if len(text) <= 60 else text[:57] + '...'}{shape}"
