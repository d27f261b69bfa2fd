"""``seakeep env evaluate``: the reference controllers and any policy against passive tabs on seeded
episodes.

``--controller NAME`` (repeatable) names registered controllers; ``--policy MODULE:ATTR``
(repeatable) names a callable ``obs -> action`` in an importable module
(:func:`seakeep.envs.evaluate.resolve_policy`: the attribute is the policy itself; put its
directory on PYTHONPATH). Passive tabs always run first, as the baseline; without
``--controller`` the default controllers (pid, lqr, mpc) run too, unless ``--policy`` is given
(then only passive and the policies, plus any ``--controller`` named).
"""

from __future__ import annotations

import json
from pathlib import Path

from seakeep.cli.common import check_outputs
from seakeep.envs.evaluate import evaluate, format_table
from seakeep.errors import InputError

__all__ = ["run_evaluate"]


def run_evaluate(args) -> int:
    check_outputs(args)
    policies = list(getattr(args, "policy", None) or [])  # the parser's --policy MODULE:ATTR
    for spec in policies:
        if ":" not in spec:
            raise InputError(
                f"--policy takes MODULE:ATTR (a callable obs -> action, e.g. mypolicies:act); got {spec!r}. "
                "Registered controllers go to --controller."
            )
    names = ["passive"] + (args.controller or ([] if policies else ["pid", "lqr", "mpc"])) + policies
    names = list(dict.fromkeys(names))  # each once, in order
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
