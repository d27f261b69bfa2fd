"""The one error hierarchy of seakeep.

Every class also subclasses the built-in exception it means, so ``except ValueError`` keeps
working for callers that do not know seakeep. Messages say what was received, what was
expected and how to fix it, with the numbers.

Warnings are ``warnings.warn`` categories (never ``logging``), so ``pytest.warns`` and
``warnings.filterwarnings`` see them.

Hierarchy
---------
::

    SeakeepError
    ├── InputError (ValueError)             bad argument values
    │   ├── DimensionError                  wrong shape or length ("expected X, got Y")
    │   ├── UnknownOptionError              an option string outside the allowed set
    │   ├── HullGeometryError               invalid hull geometry (names station and point)
    │   ├── HullFileError                   unreadable or malformed hull offsets file
    │   ├── LogFileError                    a run log that is not MCAP or not a seakeep run
    │   └── UnstableModelError              a vessel model whose free motions grow
    └── ComputationError (RuntimeError)     a numerical method failed (did not converge, ...)
        └── DivergenceError                 a run whose motions left physical bounds

    SeakeepWarning (UserWarning)
    ├── MassBalanceWarning                  mass and displacement (or LCG and LCB) disagree
    ├── StabilityWarning                    a negative metacentric height (the hull would capsize)
    └── ValidityWarning                     a result outside the stated validity of a theory
"""

from __future__ import annotations

from collections.abc import Iterable

__all__ = [
    "SeakeepError",
    "InputError",
    "LogFileError",
    "DimensionError",
    "UnknownOptionError",
    "HullGeometryError",
    "HullFileError",
    "ComputationError",
    "UnstableModelError",
    "DivergenceError",
    "SeakeepWarning",
    "MassBalanceWarning",
    "StabilityWarning",
    "ValidityWarning",
    "check_option",
]


class SeakeepError(Exception):
    """Base class of every error raised by seakeep on purpose."""


class InputError(SeakeepError, ValueError):
    """An argument has a value seakeep cannot use."""


class DimensionError(InputError):
    """An array has the wrong shape or length."""


class UnknownOptionError(InputError):
    """An option string is not one of the allowed values."""


class HullGeometryError(InputError):
    """Hull geometry that is not a valid hull (the message names the station and the point)."""


class HullFileError(InputError):
    """A hull offsets file that cannot be read or does not follow the documented format."""


class LogFileError(InputError):
    """A run log that cannot be read: not MCAP, or not a seakeep run (truncated files are read up
    to their last complete chunk, with a warning, not refused)."""


class UnstableModelError(InputError):
    """A vessel model whose free motions grow (refused by a simulation unless allowed)."""


class ComputationError(SeakeepError, RuntimeError):
    """A numerical method failed on valid input (no convergence, singular system, ...)."""


class DivergenceError(ComputationError):
    """A simulation whose motions left physical bounds (the message names the DOF and time)."""


class SeakeepWarning(UserWarning):
    """Base class of seakeep's warnings: suspicious but legal input or results."""


class MassBalanceWarning(SeakeepWarning):
    """The given mass properties do not balance the displacement of the hull."""


class StabilityWarning(SeakeepWarning):
    """A negative metacentric height GM: the hull is unstable in roll or pitch at the given loading
    (its centre of gravity lies above the metacentre) and would heel or trim over."""


class ValidityWarning(SeakeepWarning):
    """A result lies outside the stated range of validity of the theory that produced it."""


def check_option(name: str, value: object, allowed: Iterable[str]) -> str:
    """Return ``value`` if it is one of ``allowed``, else raise :class:`UnknownOptionError`.

    Parameters
    ----------
    name
        Name of the option, used in the message.
    value
        The value received.
    allowed
        The allowed option strings.

    Raises
    ------
    UnknownOptionError
        Listing the allowed values.
    """
    allowed = tuple(allowed)
    if not isinstance(value, str) or value not in allowed:
        choices = ", ".join(repr(a) for a in allowed)
        raise UnknownOptionError(f"{name}={value!r} is not an option; expected one of {choices}.")
    return value
