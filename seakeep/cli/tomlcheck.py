"""Reading TOML tables with checked types: a value is checked, never coerced (a boolean is not a
number, 3.5 is not an integer), and every problem of a file is collected, so that one error names
them all. Used by :mod:`seakeep.cli.config`."""

from __future__ import annotations

import math

__all__ = [
    "TableReader",
    "BASE_KINDS",
    "is_int",
    "is_number",
    "is_point",
    "distinct_strings",
    "shown",
    "type_name",
]


def is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def is_number(v) -> bool:
    return is_int(v) or (isinstance(v, float) and math.isfinite(v))


def is_point(v) -> bool:
    return isinstance(v, list) and len(v) == 2 and all(is_number(c) for c in v)


def distinct_strings(v) -> bool:
    return isinstance(v, list) and len(v) > 0 and all(isinstance(s, str) for s in v) and len(set(v)) == len(v)


#: kind -> (test, what it expects), for :class:`TableReader`
BASE_KINDS = {
    "number": (is_number, "a finite number"),
    "positive": (lambda v: is_number(v) and v > 0, "a number > 0"),
    "count": (lambda v: is_int(v) and v >= 1, "an integer >= 1"),
    "text": (lambda v: isinstance(v, str), "a string"),
    "names": (distinct_strings, "a non-empty list of distinct strings"),
}


def shown(v) -> str:
    """A value as TOML writes it (shortened)."""
    if isinstance(v, bool):
        s = "true" if v else "false"
    elif isinstance(v, str):
        s = '"' + v.replace('"', '\\"') + '"'
    elif isinstance(v, list):
        s = "[" + ", ".join(shown(a) for a in v) + "]"
    elif isinstance(v, dict):
        s = "{ " + ", ".join(f"{k} = {shown(a)}" for k, a in v.items()) + " }"
    else:
        s = str(v)
    return s if len(s) <= 60 else s[:57] + "..."


def type_name(v) -> str:
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, float) and not math.isfinite(v):
        return "not finite"
    names = {int: "an integer", float: "a float", str: "a string", list: "an array", dict: "a table"}
    return next((n for t, n in names.items() if isinstance(v, t)), f"a {type(v).__name__}")


class TableReader:
    """Reads the tables of a parsed TOML file, checking each value's kind; collects every problem
    in ``problems`` (to be raised as one error).

    ``spec`` maps table -> key -> (kind, meaning, example value); ``kinds`` maps a kind to (test,
    what it expects), e.g. :data:`BASE_KINDS`.
    """

    def __init__(self, cfg: dict, spec: dict, kinds: dict):
        self.cfg = cfg
        self.spec = spec
        self.kinds = kinds
        self.problems: list[str] = []

    def table(self, name: str) -> dict:
        t = self.cfg.get(name, {})
        return t if isinstance(t, dict) else {}

    def get(self, table: str, key: str, default=None):
        """The value of ``key`` in [table] if given and of its kind; else ``default`` (a problem
        is noted when a value was given but is not of its kind)."""
        values = self.table(table)
        if key not in values:
            return default
        v = values[key]
        kind, meaning, example = self.spec[table][key]
        test, expected = self.kinds[kind]
        if not test(v):
            self.problems.append(
                f"[{table}] {key} = {shown(v)} ({type_name(v)}) is not {expected}: {key} is {meaning}; "
                f"write e.g. {key} = {example}"
            )
            return default
        return v

    def require(self, table: str, keys) -> None:
        """Note the keys of ``keys`` missing from [table] (the table itself, when it is missing)."""
        if table not in self.cfg:
            example = " and ".join(f"{k} = {self.spec[table][k][2]}" for k in keys)
            self.problems.append(f"missing table [{table}]; add it, e.g. [{table}] with {example}")
            return
        missing = [k for k in keys if k not in self.table(table)]
        if missing:
            self.problems.append(
                f"[{table}] is missing {', '.join(missing)} ("
                + "; ".join(f"{self.spec[table][k][1]}, e.g. {k} = {self.spec[table][k][2]}" for k in missing)
                + ")"
            )

    def unused(self, table: str, keys, when: str) -> None:
        """Note the keys of [table] that are given but not used (``when``, e.g. 'with kind =
        "regular"')."""
        extra = sorted(set(self.table(table)) & set(keys))
        if extra:
            one = len(extra) == 1
            self.problems.append(
                f"[{table}] {', '.join(extra)} {'is' if one else 'are'} not used {when}; "
                f"remove {'it' if one else 'them'}"
            )
