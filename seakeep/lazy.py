"""Lazy imports of heavy third-party modules (xarray, the scipy sub-packages, ...).

``import seakeep.envs`` should not pay for xarray, pandas or ``scipy.integrate`` before a function
that needs them runs. A library module therefore binds such a module at its top with::

    from seakeep import lazy

    xr = lazy.module("xarray")
    integrate = lazy.module("scipy.integrate")

and uses it as usual (``xr.Dataset(...)``, ``integrate.simpson(...)``): the module's code runs at
the first attribute access. With ``from __future__ import annotations`` an annotation such as
``-> xr.Dataset`` is a string and does not load the module.

The mechanism is the standard library's (:class:`importlib.util.LazyLoader`, the "Implementing
lazy imports" recipe of the :mod:`importlib` documentation).
"""

from __future__ import annotations

import importlib.util
import sys
import types

__all__ = ["module"]


def module(name: str) -> types.ModuleType:
    """The module ``name``, imported now if it is already loaded, else on its first use.

    Parameters
    ----------
    name : str
        Absolute module name, e.g. ``"xarray"`` or ``"scipy.integrate"``.

    Returns
    -------
    types.ModuleType
        ``sys.modules[name]`` if the module is already imported; otherwise a module registered in
        ``sys.modules`` (and as the attribute of its parent package) whose code runs at the first
        access to any of its attributes, after which it is the ordinary module.

    Raises
    ------
    ImportError
        (:class:`ModuleNotFoundError`) now, at this call, if the module (or its parent package) is
        not installed.

    Notes
    -----
    Only the module itself is deferred: finding a sub-module (``"scipy.integrate"``) imports its
    parent packages (``scipy``) at once, as any import does; a parent package should be cheap.
    An ``import name`` statement elsewhere, after this call, loads the module at that statement.

    Before Python 3.12.3 the first attribute access is not thread-safe: a second thread touching
    the module while a first one runs its code can see a half-initialised module. Touch the module
    once before handing work that needs it to threads started at the same moment.

    Examples
    --------
    >>> from seakeep import lazy
    >>> fractions = lazy.module("fractions")
    >>> fractions.Fraction(1, 3) + fractions.Fraction(1, 6)
    Fraction(1, 2)
    """
    if name in sys.modules:
        return sys.modules[name]
    try:
        spec = importlib.util.find_spec(name)
    except ModuleNotFoundError as err:  # a parent package is missing
        raise ModuleNotFoundError(
            f"seakeep needs the module {name!r}, which cannot be imported ({err}); "
            "install the package that provides it (see seakeep's dependencies in pyproject.toml)",
            name=name,
        ) from err
    if spec is None:
        raise ModuleNotFoundError(
            f"seakeep needs the module {name!r}, which is not installed; "
            "install the package that provides it (see seakeep's dependencies in pyproject.toml)",
            name=name,
        )
    loader = importlib.util.LazyLoader(spec.loader)
    spec.loader = loader
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    loader.exec_module(mod)  # registers the deferred load; the module's code has not run yet
    parent, _, child = name.rpartition(".")
    if parent:  # as the import system does: ``import scipy.integrate`` then ``scipy.integrate``
        setattr(sys.modules[parent], child, mod)
    return mod
