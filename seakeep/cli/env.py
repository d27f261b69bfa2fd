"""``seakeep env evaluate``: the reference controllers against passive tabs on seeded episodes."""

from __future__ import annotations

import json
from pathlib import Path

from seakeep.cli.common import check_outputs
from seakeep.envs.evaluate import evaluate, format_table
from seakeep.errors import InputError

__all__ = ["run_evaluate"]


def run_evaluate(args) -> int:
    check_outputs(args)
    names = ["passive"] + (args.controller or ["pid", "lqr", "mpc"])
    if args.episodes < 1 or args.steps < 8:
        raise InputError(f"--episodes must be >= 1 and --steps >= 8; got {args.episodes}, {args.steps}.")
    res = evaluate(names, episodes=args.episodes, seed=args.seed, steps=args.steps, progress=True)
    print(
        f"seakeep/TrimTab-v0: {args.episodes} episodes of {args.steps * 0.05:g} s, seeds {args.seed}-"
        f"{args.seed + args.episodes - 1} (Hs 1.5-3 m, Tp 10-12 s, heading 165-195 deg drawn per seed), "
        "MSI at the passenger point (10 m forward of the origin)"
    )
    print(format_table(res))
    if args.json:
        Path(args.json).write_text(
            json.dumps({k: {**v, "msi": v["msi"].tolist()} for k, v in res.items()}, indent=2)
        )
        print(f"wrote {args.json}")
    return 0
