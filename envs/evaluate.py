"""Controllers and any policy against passive tabs on seeded episodes: ``seakeep env evaluate``.

:func:`evaluate` runs each controller on the same ``episodes`` (seeds ``seed`` … ``seed +
episodes − 1``, the same drawn seas) of ``seakeep/TrimTab-v0`` and reports per controller the
passenger's MSI (mean ± standard deviation over the episodes, and its change against passive),
the RMS vertical accelerations at the passenger point and the bow, and the tabs' use (mean
|δ − δ_bias| and RMS rate).

A controller is a registered name (:data:`~seakeep.envs.controllers.CONTROLLERS`: "passive",
"pid", "lqr", "mpc"), any callable policy ``obs -> action`` (an array of shape (2,) in [−1, 1];
its ``reset()``, if it has one, is called at the start of each episode), or a string
``"module:attr"`` naming such a callable: ``attr`` (dotted for a nested attribute) of the module
imported with :func:`importlib.import_module` is the policy itself, used as it is — not a
factory called first (so ``"module:attr"`` is the same as passing ``module.attr``). To evaluate
a policy that must be built (weights loaded), make ``attr`` an instance that loads them when
created or on its first call.
"""

from __future__ import annotations

import importlib
import math
import time
from collections.abc import Mapping

import numpy as np

from seakeep.envs.controllers import CONTROLLERS
from seakeep.envs.trimtab import TrimTabEnv
from seakeep.errors import InputError

__all__ = ["evaluate", "format_table", "run_episode", "resolve_policy"]


def run_episode(env, ctl, seed, options, steps) -> dict:
    """One seeded episode of ``env`` (a TrimTab-v0) under the controller ``ctl`` (called on each
    observation; its ``reset()``, if it has one, at the start).

    Returns a dict: ``msi`` [%] at the passenger point (the env's running value at the end),
    ``rms_passenger`` and ``rms_bow`` vertical accelerations [m/s²], ``tab_use_deg`` (the mean
    deflection from the bias), ``tab_rate_deg_s`` (the RMS tab rate) and ``sea`` (the sea drawn).
    """
    obs, info = env.reset(seed=seed, options=options)
    if callable(getattr(ctl, "reset", None)):
        ctl.reset()
    a_p, a_b, dev, rates = [], [], [], []
    prev = obs[6:8].astype(float)
    bias = env.core.bias
    for _ in range(steps):
        obs, _, term, _, info = env.step(ctl(obs))
        a_p.append(float(obs[5]))
        a_b.append(float(obs[4]))
        d = obs[6:8].astype(float)
        dev.append(np.abs(d - bias).mean())
        rates.append(np.abs(d - prev).mean() / env.core.dt)
        prev = d
        if term:
            break
    return {
        "msi": info["msi"],
        "rms_passenger": float(np.sqrt(np.mean(np.square(a_p)))),
        "rms_bow": float(np.sqrt(np.mean(np.square(a_b)))),
        "tab_use_deg": math.degrees(float(np.mean(dev))),
        "tab_rate_deg_s": math.degrees(float(np.sqrt(np.mean(np.square(rates))))),
        "sea": dict(env.core.seas[0]),
    }


def evaluate(
    controllers=("passive", "pid", "lqr", "mpc"),
    *,
    episodes: int = 20,
    seed: int = 0,
    steps: int = 2400,
    options=None,
    env=None,
    progress: bool = False,
) -> dict:
    """Each controller or policy on the same seeded episodes of ``seakeep/TrimTab-v0``.

    Parameters
    ----------
    controllers : sequence or mapping
        Entries: registered names ("passive", "pid", "lqr", "mpc"), callables ``obs -> action``
        (a policy; its ``reset()``, if any, called at each episode's start) or ``"module:attr"``
        strings naming one (:func:`resolve_policy`); or a mapping {name: entry} to name them.
    episodes, seed, steps
        Episode k (0 … ``episodes`` − 1) is seeded ``seed + k`` (the same sea for every
        controller) and lasts ``steps`` steps of 0.05 s (2400: 120 s) unless it terminates.
    options
        The env's reset options (``hs``, ``tp``, ``heading`` to fix the sea).
    env
        The env (a :class:`~seakeep.envs.TrimTabEnv`; default one built here).
    progress
        A tqdm progress bar per controller.

    Returns
    -------
    dict
        {name: {"msi": (episodes,) [%], "rms_passenger", "rms_bow" [m/s²], "tab_use_deg",
        "tab_rate_deg_s" (means over the episodes), "seeds", "seas", "wall_s", "solve_ms" (MPC)}},
        keyed by the registered name, the ``"module:attr"`` string, the mapping's key, or a
        callable's ``name`` attribute (else its ``__name__``, else its class's name).
    """
    named = _named_entries(controllers)
    env = TrimTabEnv() if env is None else env
    v = env.core.vessel
    out = {}
    seeds = list(range(int(seed), int(seed) + int(episodes)))
    from tqdm.auto import tqdm  # here: the tqdm package alone takes ~60 ms to import

    for name, entry in named.items():
        ctl = CONTROLLERS[entry](v) if isinstance(entry, str) else entry
        t0 = time.perf_counter()
        eps = []
        for s in tqdm(seeds, desc=name, disable=not progress):
            try:
                eps.append(run_episode(env, ctl, s, options, int(steps)))
            except InputError as exc:
                raise InputError(f"controller {name!r} on the episode seeded {s}: {exc}") from exc
        res = {
            "msi": np.array([e["msi"] for e in eps]),
            "seeds": seeds,
            "wall_s": time.perf_counter() - t0,
            "seas": [e["sea"] for e in eps],
        }
        for k in ("rms_passenger", "rms_bow", "tab_use_deg", "tab_rate_deg_s"):
            res[k] = float(np.mean([e[k] for e in eps]))
        if getattr(ctl, "solve_times", None):
            res["solve_ms"] = (
                1e3 * float(np.median(ctl.solve_times)),
                1e3 * float(np.percentile(ctl.solve_times, 99)),
            )
        out[name] = res
    return out


def resolve_policy(spec: str):
    """The callable that ``"module:attr"`` names (``attr`` may be dotted), used as it is, or
    :class:`InputError` saying which part failed (the import, the attribute, not callable)."""
    module_name, sep, attr = str(spec).partition(":")
    if not sep or not module_name or not attr:
        raise InputError(
            f"a policy must be given as 'module:attr' (e.g. 'mypolicies:act'); got {spec!r}. "
            f"Registered controllers are named alone: {sorted(CONTROLLERS)}."
        )
    try:
        obj = importlib.import_module(module_name)
    except ImportError as exc:
        raise InputError(
            f"policy {spec!r}: cannot import module {module_name!r} ({exc}); expected an importable "
            "module: install it, or put its directory on sys.path (PYTHONPATH=dir)."
        ) from exc
    for part in attr.split("."):
        if not hasattr(obj, part):
            public = sorted(n for n in dir(obj) if not n.startswith("_"))[:20]
            raise InputError(
                f"policy {spec!r}: {getattr(obj, '__name__', type(obj).__name__)!r} has no attribute "
                f"{part!r}; its public names include {public}."
            )
        obj = getattr(obj, part)
    if not callable(obj):
        raise InputError(
            f"policy {spec!r} is a {type(obj).__name__}, not callable; expected a callable obs -> action "
            "(a function, or an object with __call__ and optionally reset())."
        )
    return obj


def _named_entries(controllers) -> dict:
    """{readable name: registered name (str) or callable} of :func:`evaluate`'s entries, or
    InputError for an unknown name, a bad "module:attr", a non-callable or two equal names."""
    if isinstance(controllers, Mapping):
        items = list(controllers.items())
    else:
        items = [(None, c) for c in controllers]
    out = {}
    for key, entry in items:
        if isinstance(entry, str) and ":" not in entry:
            if entry not in CONTROLLERS:
                raise InputError(
                    f"unknown controller {entry!r}; choose from {sorted(CONTROLLERS)}, or name a policy "
                    "as 'module:attr' (a callable obs -> action)."
                )
            name, value = entry, entry
        elif isinstance(entry, str):
            name, value = entry, resolve_policy(entry)
        elif callable(entry):
            name, value = _policy_name(entry), entry
        else:
            raise InputError(
                f"a controller must be a registered name {sorted(CONTROLLERS)}, a 'module:attr' string or "
                f"a callable obs -> action; got {type(entry).__name__} {entry!r}."
            )
        name = name if key is None else str(key)
        if name in out:
            raise InputError(
                f"two controllers are both named {name!r}; pass a mapping {{name: policy}} to name "
                "them apart."
            )
        out[name] = value
    return out


def _policy_name(policy) -> str:
    name = getattr(policy, "name", None)
    if isinstance(name, str) and name:
        return name
    return getattr(policy, "__name__", None) or type(policy).__name__


def format_table(results) -> str:
    """The evaluation as a Markdown table (MSI mean ± s.d. over the episodes, change against passive)."""
    base = results.get("passive")
    lines = [
        "| controller | MSI [%] | vs passive | RMS a passenger [m/s²] | RMS a bow [m/s²] | tab use [°] | "
        "tab rate RMS [°/s] | QP solve median / p99 [ms] |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, r in results.items():
        rel = (
            "—"
            if base is None or name == "passive"
            else f"{(r['msi'].mean() / base['msi'].mean() - 1) * 100:+.1f} %"
        )
        solve = "—" if "solve_ms" not in r else f"{r['solve_ms'][0]:.2f} / {r['solve_ms'][1]:.2f}"
        lines.append(
            f"| {name} | {r['msi'].mean():.2f} ± {r['msi'].std(ddof=1) if r['msi'].size > 1 else 0:.2f} | "
            f"{rel} | {r['rms_passenger']:.3f} | {r['rms_bow']:.3f} | {r['tab_use_deg']:.2f} | "
            f"{r['tab_rate_deg_s']:.2f} | {solve} |"
        )
    return "\n".join(lines)
