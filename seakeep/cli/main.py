"""The entry point of the ``seakeep`` command line."""

from __future__ import annotations

import importlib
import sys

from seakeep.cli.parser import build_parser
from seakeep.errors import SeakeepError

__all__ = ["main"]


def main(argv=None) -> int:
    """Run the command line; returns the exit code (2 for an error in the input, with one line).

    The command's module (``seakeep.cli.<command>``) is imported only now, so that the parser and
    ``--help`` stay quick.
    """
    args = build_parser().parse_args(argv)
    command = getattr(importlib.import_module(args.command_module), args.command_function)
    try:
        return command(args)
    except (SeakeepError, FileNotFoundError) as err:
        print(f"seakeep {args.command}: error: {err}", file=sys.stderr)
        return 2
