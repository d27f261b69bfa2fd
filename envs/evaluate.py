"""Controllers against passive tabs on seeded episodes: ``seakeep env evaluate``.

:func:`evaluate` runs each controller on the same ``episodes`` (seeds ``seed`` … ``seed +
episodes − 1``, the same drawn seas) of ``seakeep/TrimTab-v0`` and reports per controller the
passenger's MSI (mean ± standard deviation over the episodes, and its change against passive),
the RMS vertical accelerations at the passenger point and the bow, and the tabs' use (mean
|δ − δ_bias| and RMS rate).
"""

from __future__ import annotations

import math
import time

import numpy as np

from seakeep.envs.controllers import CONTROLLERS
from seakeep.envs.trimtab import TrimTabEnv
from seakeep.errors import InputError

__all__ = ["evaluate", "format_table", "run_episode"]


def run_episode(env, ctl, seed, options, steps) -> dict:
    """One seeded episode of ``env`` (a TrimTab-v0) under the controller ``ctl`` (called on each
    observation; ``reset()`` at the start).

    Returns a dict: ``msi`` [%] at the passenger point (the env's running value at the end),
    ``rms_passenger`` and ``rms_bow`` vertical accelerations [m/s²], ``tab_use_deg`` (the mean
    deflection from the bias), ``tab_rate_deg_s`` (the RMS tab rate) and ``sea`` (the sea drawn).
    """
    obs, info = env.reset(seed=seed, options=options)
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
    """{name: {"msi": (episodes,), "rms_passenger", "rms_bow", "tab_use_deg", "tab_rate_deg_s": means,
    "seeds", "solve_ms" (MPC)}} on ``episodes`` seeded episodes of ``steps`` steps each."""
    for name in controllers:
        if name not in CONTROLLERS:
            raise InputError(f"unknown controller {name!r}; choose from {sorted(CONTROLLERS)}.")
    env = TrimTabEnv() if env is None else env
    v = env.core.vessel
    out = {}
    seeds = list(range(int(seed), int(seed) + int(episodes)))
    from tqdm.auto import tqdm  # here: the tqdm package alone takes ~60 ms to import

    for name in controllers:
        ctl = CONTROLLERS[name](v)
        t0 = time.perf_counter()
        eps = [
            run_episode(env, ctl, s, options, int(steps))
            for s in tqdm(seeds, desc=name, disable=not progress)
        ]
        res = {
            "msi": np.array([e["msi"] for e in eps]),
            "seeds": seeds,
            "wall_s": time.perf_counter() - t0,
            "seas": [e["sea"] for e in eps],
        }
        for k in ("rms_passenger", "rms_bow", "tab_use_deg", "tab_rate_deg_s"):
            res[k] = float(np.mean([e[k] for e in eps]))
        if hasattr(ctl, "solve_times") and ctl.solve_times:
            res["solve_ms"] = (
                1e3 * float(np.median(ctl.solve_times)),
                1e3 * float(np.percentile(ctl.solve_times, 99)),
            )
        out[name] = res
    return out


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
