"""Small array helpers shared by every part (the floor of the package)."""

from __future__ import annotations

import numpy as np

__all__ = ["readonly"]


def readonly(a, dtype=float) -> np.ndarray:
    """A new array copy of ``a`` (as ``dtype``) that cannot be written to.

    The data objects of seakeep are frozen: their arrays are copies marked read-only, so that a
    result cannot change after it was computed (DESIGN.md: no in-place mutation).

    Examples
    --------
    >>> a = readonly([1, 2])
    >>> a.flags.writeable
    False
    """
    out = np.array(a, dtype=dtype)
    out.flags.writeable = False
    return out
