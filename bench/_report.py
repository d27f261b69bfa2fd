"""Shared output of the benchmarks: a JSON file in bench/results/ and the same JSON on stdout."""

from __future__ import annotations

import json
import os
import platform
import sys
from pathlib import Path


def write(name: str, payload: dict) -> Path:
    """Add the machine context to ``payload``, write ``bench/results/<name>.json`` and print it."""
    out = {
        "benchmark": name,
        **payload,
        "threads": {k: os.environ.get(k) for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS")},
        "python": sys.version.split()[0],
        "machine": platform.machine(),
    }
    path = Path(__file__).with_name("results") / f"{name}.json"
    path.parent.mkdir(exist_ok=True)
    path.write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out))
    return path
