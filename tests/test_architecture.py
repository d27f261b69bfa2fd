"""The architecture holds (DESIGN.md §Layout, issue 15), read from the source with the ast module.

- Layers: the parts only import downward, ``cli -> envs -> sim -> retardation -> hydro -> seakeep``
  (root); the root package imports no part except its command line ``seakeep/cli/``, the roof.
- No import cycle between modules (imports needed for annotations only, under
  ``if TYPE_CHECKING:``, are not imports at run time and are left out).
- No module imports another module's private name (``from m import _x``) or reaches into one
  (``m._x`` for an imported module ``m``).
- No ``seakeep`` import inside a function outside the CLI (whose commands are imported when run).
- Sizes: no module over 400 lines, no function over 80 lines of code (its docstring not counted)
  or a McCabe complexity over 15 (ruff's C901, checked by ``test_the_linter_is_clean``).
"""

import ast
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# folder -> (import name, rank); a part may import parts of lower rank only
PARTS = {
    "seakeep": ("seakeep", 0),
    "hydro": ("seakeep.hydro", 1),
    "retardation": ("seakeep.retardation", 2),
    "sim": ("seakeep.sim", 3),
    "envs": ("seakeep.envs", 4),
}
CLI = ("seakeep.cli", 5)
RANK = {name: rank for name, rank in PARTS.values()} | {CLI[0]: CLI[1]}
MAX_MODULE_LINES = 400
MAX_FUNCTION_LINES = 80


def _module_name(folder: str, path: Path) -> str:
    parts = list(path.relative_to(ROOT / folder).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join([PARTS[folder][0]] + parts)


def _modules():
    """(module name, path) of every module of the package."""
    for folder in PARTS:
        for path in sorted((ROOT / folder).rglob("*.py")):
            yield _module_name(folder, path), path


MODULES = dict(_modules())


def _part(name: str) -> str:
    """The part (rank key) a module belongs to."""
    bits = name.split(".")
    if len(bits) > 1 and bits[1] in {"hydro", "retardation", "sim", "envs", "cli"}:
        return ".".join(bits[:2])
    return "seakeep"


def _rank(module: str) -> int:
    """``python -m seakeep`` (seakeep/__main__.py) runs the command line: it ranks with it."""
    return CLI[1] if module == "seakeep.__main__" else RANK[_part(module)]


def _type_checking_nodes(tree) -> set:
    """ids of the nodes under ``if TYPE_CHECKING:`` blocks."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            for sub in node.body:
                out.update(id(n) for n in ast.walk(sub))
    return out


def _imports(path: Path, module: str):
    """(line, imported module, names, inside a function, typing only) of every seakeep import."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    typing_only = _type_checking_nodes(tree)
    in_function = set()
    for fn in ast.walk(tree):
        if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            in_function.update(id(n) for n in ast.walk(fn))
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            targets = [(a.name, ()) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative import: resolve against the file's package
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            targets = [(target, tuple(a.name for a in node.names))]
        else:
            continue
        for target, names in targets:
            if target == "seakeep" or target.startswith("seakeep."):
                yield node.lineno, target, names, id(node) in in_function, id(node) in typing_only


def _resolve(target: str, names) -> list:
    """The modules an import statement depends on: ``from pkg import mod`` the module ``pkg.mod``
    (the parent packages run first for any import, and are not counted as edges), ``from pkg import
    name`` the package's ``__init__``."""
    subs = [f"{target}.{n}" for n in names if f"{target}.{n}" in MODULES]
    plain = [n for n in names if f"{target}.{n}" not in MODULES]
    return subs + ([target] if plain or not names else [])


def test_every_part_exists():
    for folder in PARTS:
        assert (ROOT / folder / "__init__.py").is_file(), folder
    assert (ROOT / "seakeep" / "cli" / "__init__.py").is_file()


@pytest.mark.parametrize("module", sorted(MODULES), ids=str)
def test_imports_point_downward(module):
    path = MODULES[module]
    for line, target, _, _, _ in _imports(path, module):
        assert RANK[_part(target)] <= _rank(module), (
            f"{path.relative_to(ROOT)}:{line} imports {target} (rank {RANK[_part(target)]}) from {module} "
            f"(rank {_rank(module)}); parts may only import downward: "
            "cli -> envs -> sim -> retardation -> hydro -> seakeep."
        )


def test_the_checker_catches_an_upward_import(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("from seakeep.sim import simulate\nimport seakeep.hydro.geometry.hull\nfrom . import x\n")
    found = [_part(t) for _, t, _, _, _ in _imports(bad, "seakeep.hydro.bad")]
    assert found == ["seakeep.sim", "seakeep.hydro", "seakeep.hydro"]


def _graph() -> dict:
    graph = {}
    for module, path in MODULES.items():
        deps = set()
        for _, target, names, _, typing_only in _imports(path, module):
            if not typing_only:
                deps.update(m for m in _resolve(target, names) if m in MODULES and m != module)
        graph[module] = deps
    return graph


def _cycles(graph: dict) -> list:
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return out


def test_no_import_cycle_between_modules():
    """A package's ``__init__`` re-exporting its modules is an edge like any other: a cycle through
    it (a module importing its own package's ``__init__``) is reported too."""
    assert _cycles(_graph()) == []


def test_the_cycle_checker_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_no_private_name_crosses_a_module():
    bad = []
    for module, path in MODULES.items():
        for line, target, names, _, _ in _imports(path, module):
            bad += [
                f"{path.relative_to(ROOT)}:{line} imports {target}.{n}"
                for n in names
                if n.startswith("_") and not n.startswith("__")
            ]
        tree = ast.parse(path.read_text(encoding="utf-8"))
        aliases = {
            a.asname or a.name.split(".")[0]
            for node in ast.walk(tree)
            if isinstance(node, ast.Import)
            for a in node.names
            if a.name.startswith("seakeep")
        }
        aliases |= {
            a.asname or a.name
            for node in ast.walk(tree)
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("seakeep")
            for a in node.names
            if f"{node.module}.{a.name}" in MODULES
        }
        for node in ast.walk(tree):
            if (
                isinstance(node, ast.Attribute)
                and isinstance(node.value, ast.Name)
                and node.value.id in aliases
                and node.attr.startswith("_")
                and not node.attr.startswith("__")
            ):
                bad.append(f"{path.relative_to(ROOT)}:{node.lineno} reaches {node.value.id}.{node.attr}")
    assert bad == [], "private names are the owning module's: make them public there\n" + "\n".join(bad)


def test_no_seakeep_import_inside_a_function_outside_the_cli():
    bad = [
        f"{path.relative_to(ROOT)}:{line} imports {target} inside a function"
        for module, path in MODULES.items()
        if _part(module) != "seakeep.cli"
        for line, target, _, inside, _ in _imports(path, module)
        if inside
    ]
    assert bad == [], "imports go at the top of modules:\n" + "\n".join(bad)


def _code_lines(fn) -> int:
    n = fn.end_lineno - fn.lineno + 1
    first = fn.body[0]
    if (
        isinstance(first, ast.Expr)
        and isinstance(first.value, ast.Constant)
        and isinstance(first.value.value, str)
    ):
        n -= first.end_lineno - first.lineno + 1
    return n


def test_modules_and_functions_are_short():
    long_modules = [
        f"{p.relative_to(ROOT)}: {n} lines"
        for p in MODULES.values()
        if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_MODULE_LINES
    ]
    long_functions = []
    for path in MODULES.values():
        for fn in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (
                isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef))
                and _code_lines(fn) > MAX_FUNCTION_LINES
            ):
                long_functions.append(
                    f"{path.relative_to(ROOT)}:{fn.lineno} {fn.name}: {_code_lines(fn)} lines"
                )
    assert long_modules == [], f"modules over {MAX_MODULE_LINES} lines: split by subject\n" + "\n".join(
        long_modules
    )
    assert long_functions == [], (
        f"functions over {MAX_FUNCTION_LINES} lines of code: split into named steps\n"
        + "\n".join(long_functions)
    )


def test_every_package_is_installed():
    """pyproject.toml lists every package folder (setuptools installs only those: a sub-package
    left out works in an editable install and is missing from a wheel)."""

    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {m for m, p in MODULES.items() if p.name == "__init__.py"}
    missing, extra = sorted(found - listed), sorted(listed - found)
    assert found == listed, f"packages missing from pyproject: {missing}; listed but absent: {extra}"


def test_the_linter_is_clean():
    """ruff (the test extra) with the project's settings: pycodestyle, pyflakes, import order and
    McCabe complexity ≤ 15 (pyproject.toml [tool.ruff])."""
    res = subprocess.run(
        [sys.executable, "-m", "ruff", "check", "--no-cache", str(ROOT)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )
    assert res.returncode == 0, res.stdout + res.stderr


def test_nothing_named_hydro_sim_or_envs_is_installed_at_top_level(tmp_path):
    """In a fresh interpreter outside the source tree only ``seakeep`` and its parts import."""
    code = (
        "import importlib.util, seakeep.hydro, seakeep.retardation, seakeep.sim, seakeep.envs, seakeep.cli\n"
        "print([n for n in ('hydro', 'retardation', 'sim', 'envs', 'cli') if importlib.util.find_spec(n)])"
    )
    res = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, timeout=60
    )
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "[]"
