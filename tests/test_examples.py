"""The Examples sections of the public entry points run as written (doctest).

Each module listed holds a numpydoc **Examples** section on a public entry point (``solve``,
``solve_steady``, ``march_radiation``, ``hydro_dataset``, ``fit_radiation``, ``simulate``,
``Simulator``, the env); a failure means the documentation shows code that no longer works or
no longer prints what it says.
"""

import doctest
import importlib

import pytest

MODULES = [
    "seakeep.arrays",
    "seakeep.hydro.dataset",
    "seakeep.hydro.solve",
    "seakeep.hydro.twofive.radiation",
    "seakeep.hydro.twofive.steady",
    "seakeep.retardation.fit",
    "seakeep.sim.simulate",
    "seakeep.sim.integrate",
    "seakeep.envs.trimtab",
]


@pytest.mark.parametrize("name", MODULES)
def test_examples_run_as_documented(name):
    module = importlib.import_module(name)
    res = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE, verbose=False)
    assert res.attempted > 0, f"{name} has no Examples to run"
    assert res.failed == 0, f"{res.failed} of {res.attempted} examples in {name} fail (run them with doctest)"
