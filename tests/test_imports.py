"""Importing seakeep is cheap: no part loads a heavy third-party module before a function needs it.

The library binds xarray, the scipy sub-packages, ... through :func:`seakeep.lazy.module`, whose
module runs its code at the first attribute access. Each entry point is imported in a fresh
interpreter and the heavy modules that have actually run are listed (a property, not a timing);
a module that ``seakeep.lazy`` registered and nobody touched yet does not count.
"""

import json
import subprocess
import sys
import types

import pytest

from seakeep import lazy

HEAVY = (
    "xarray",
    "pandas",
    "scipy.integrate",
    "scipy.interpolate",
    "scipy.signal",
    "scipy.special",
    "scipy.linalg",
    "scipy.optimize",
    "matplotlib",
    "casadi",
    "mcap",
    "rerun",
    "tqdm",  # its package alone takes ~60 ms: imported inside the functions that show a bar
    "control",  # python-control: 1.4 s
    "trimesh",
    "h5netcdf",
    "h5py",
)
ENTRY_POINTS = (
    "seakeep",
    "seakeep.hydro",
    "seakeep.retardation",
    "seakeep.sim",
    "seakeep.envs",
    "seakeep.cli.main",
)

# run in a fresh interpreter: argv[1] the module to import, argv[2] the heavy names (JSON);
# prints the loaded ones (a heavy module or any of its sub-modules whose code has run)
_PROBE = """
import importlib, importlib.util, json, sys
importlib.import_module(sys.argv[1])
heavy = json.loads(sys.argv[2])
def ran(mod):  # type() does not trigger a deferred load (an attribute access would)
    return not issubclass(type(mod), importlib.util._LazyModule)
loaded = sorted(
    name for name, mod in list(sys.modules.items())
    if any(name == h or name.startswith(h + ".") for h in heavy) and mod is not None and ran(mod)
)
print(json.dumps(loaded))
"""


def _run(code: str, *args: str) -> str:
    res = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    return res.stdout


@pytest.mark.parametrize("entry_point", ENTRY_POINTS)
def test_importing_a_part_loads_no_heavy_module(entry_point):
    loaded = json.loads(_run(_PROBE, entry_point, json.dumps(HEAVY)))
    top = sorted({next(h for h in HEAVY if m == h or m.startswith(h + ".")) for m in loaded})
    assert top == [], (
        f"import {entry_point} loads {top} at import time ({len(loaded)} modules): bind them with "
        "seakeep.lazy.module(...) instead of a module-level import (python -X importtime shows who)"
    )


def test_a_lazy_module_loads_on_first_use_and_is_the_real_module():
    code = """
import importlib.util, sys, types
from seakeep import lazy
integrate = lazy.module("scipy.integrate")
assert sys.modules["scipy.integrate"] is integrate
assert issubclass(type(integrate), importlib.util._LazyModule), type(integrate)
assert "scipy.integrate._quadrature" not in sys.modules  # its code has not run
value = integrate.simpson([1.0, 1.0, 1.0], x=[0.0, 1.0, 2.0])  # first use: runs the module
assert type(integrate) is types.ModuleType
assert "scipy.integrate._quadrature" in sys.modules
import scipy
import scipy.integrate
from scipy.integrate import simpson
assert scipy.integrate is integrate and simpson is integrate.simpson
assert lazy.module("scipy.integrate") is integrate
print(value)
"""
    assert float(_run(code)) == pytest.approx(2.0)


def test_a_lazy_module_runs_its_code_once_at_the_first_attribute_access(tmp_path, monkeypatch):
    pkg = tmp_path / "seakeep_lazy_probe"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "sub.py").write_text("import builtins\nbuiltins.seakeep_lazy_probe_runs += 1\nVALUE = 42\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr("builtins.seakeep_lazy_probe_runs", 0, raising=False)
    for name in ("seakeep_lazy_probe", "seakeep_lazy_probe.sub"):
        monkeypatch.delitem(sys.modules, name, raising=False)
    import builtins

    mod = lazy.module("seakeep_lazy_probe.sub")
    assert builtins.seakeep_lazy_probe_runs == 0
    assert mod.VALUE == 42 and mod.__name__ == "seakeep_lazy_probe.sub"
    assert builtins.seakeep_lazy_probe_runs == 1
    assert mod.VALUE == 42 and builtins.seakeep_lazy_probe_runs == 1
    assert sys.modules["seakeep_lazy_probe"].sub is mod  # the parent's attribute, as an import sets it
    assert lazy.module("seakeep_lazy_probe.sub") is mod and builtins.seakeep_lazy_probe_runs == 1


def test_an_imported_module_is_returned_as_it_is():
    assert lazy.module("json") is json
    assert type(lazy.module("types")) is types.ModuleType


@pytest.mark.parametrize("name", ["no_such_module_xyz", "no_such_module_xyz.sub", "json.no_such_sub_xyz"])
def test_a_missing_module_raises_import_error_at_once(name):
    with pytest.raises(ImportError, match=name.replace(".", r"\.")):
        lazy.module(name)
    assert name not in sys.modules
