"""Train a ride-control policy on the vector env with the cross-entropy method (numpy only).

A linear policy a = tanh(W o/σ + b) on the observation o of ``seakeep/TrimTab-v0`` (scaled by
fixed σ) is searched by CEM: each iteration draws ``--population`` parameter vectors from a
Gaussian, runs every one on the same ``--seeds`` seas for ``--steps`` steps — all of them at
once, as copies of one vector env (``gymnasium.make_vec(..., vectorization_mode=
"vector_entry_point")``, population × seeds copies) — and refits the Gaussian to the best
``--elite``. The return is the env's reward (minus the Wf-weighted passenger acceleration² and
the tab-rate penalty). At the end the policy is evaluated on the 20 seeded episodes of
``seakeep env evaluate`` beside passive tabs and the LQR:

    python3 examples/cem_policy.py                    # ~3 minutes on 2 cores
    python3 examples/cem_policy.py --iterations 2 --population 8 --steps 100 --episodes 2   # a quick look
"""

from __future__ import annotations

import argparse
import math

import gymnasium as gym
import numpy as np

import seakeep.envs  # registers seakeep/TrimTab-v0

#: observation scales: heave, pitch, their rates, bow and passenger accelerations, tabs (about the bias)
SCALE = np.array([0.5, 0.03, 0.5, 0.05, 2.0, 2.0, 0.13, 0.13])


class LinearPolicy:
    """a = tanh(W (o − o₀)/σ + b): ``theta`` = (W (2×8), b (2)) flattened."""

    name = "cem"

    def __init__(self, theta, bias_deflection=math.radians(7.5)):
        theta = np.asarray(theta, float)
        self.w, self.b = theta[:16].reshape(2, 8), theta[16:18]
        self.o0 = np.array([0, 0, 0, 0, 0, 0, bias_deflection, bias_deflection])

    def reset(self):
        pass

    def __call__(self, obs):
        return np.tanh(self.w @ ((np.asarray(obs, float)[:8] - self.o0) / SCALE) + self.b).astype(np.float32)


def batched_returns(thetas, seeds, steps):
    """Returns (P,) of every parameter vector over the same seeds, all copies stepped at once."""
    p, s = len(thetas), len(seeds)
    venv = gym.make_vec(
        "seakeep/TrimTab-v0",
        num_envs=p * s,
        vectorization_mode="vector_entry_point",
        max_episode_steps=steps + 1,
    )
    obs, _ = venv.reset(seed=[int(x) for x in np.tile(seeds, p)])
    w = np.repeat(np.stack([t[:16].reshape(2, 8) for t in thetas]), s, axis=0)
    b = np.repeat(np.stack([t[16:18] for t in thetas]), s, axis=0)
    o0 = LinearPolicy(thetas[0]).o0
    total = np.zeros(p * s)
    alive = np.ones(p * s, bool)
    for _ in range(steps):
        act = np.tanh(np.einsum("nij,nj->ni", w, (obs[:, :8] - o0) / SCALE) + b).astype(np.float32)
        obs, r, term, trunc, _ = venv.step(act)
        total += np.where(alive, r, 0.0)
        alive &= ~term
        total[~alive] -= 10.0  # a failed episode is worse than any that lasted
    return total.reshape(p, s).mean(axis=1)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--iterations", type=int, default=12)
    ap.add_argument("--population", type=int, default=32)
    ap.add_argument("--elite", type=int, default=6)
    ap.add_argument("--seeds", type=int, default=4, help="seas per candidate (seeds 1000 …)")
    ap.add_argument("--steps", type=int, default=600, help="steps of 0.05 s per training episode")
    ap.add_argument("--episodes", type=int, default=20, help="evaluation episodes (seeds 0 …)")
    args = ap.parse_args(argv)
    rng = np.random.default_rng(0)
    mean, std = np.zeros(18), np.full(18, 0.5)
    seeds = np.arange(1000, 1000 + args.seeds)
    for it in range(args.iterations):
        thetas = mean + std * rng.standard_normal((args.population, 18))
        ret = batched_returns(thetas, seeds, args.steps)
        elite = thetas[np.argsort(ret)[-args.elite :]]
        mean, std = elite.mean(axis=0), elite.std(axis=0) + 0.02
        print(f"iteration {it + 1:2d}: return best {ret.max():8.2f}, mean {ret.mean():8.2f}")
    # any callable obs -> action is evaluated on the seeded protocol of `seakeep env evaluate`
    results = seakeep.envs.evaluate(
        {"passive": "passive", "lqr": "lqr", "cem": LinearPolicy(mean)}, episodes=args.episodes
    )
    print(seakeep.envs.format_table(results))
    np.save("cem_policy.npy", mean)
    print("wrote cem_policy.npy (the policy's parameters)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
