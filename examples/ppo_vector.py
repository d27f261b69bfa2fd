"""Train PPO (stable-baselines3) on the native vector env, then evaluate it beside passive tabs and the LQR.

The deep-RL counterpart of ``examples/cem_policy.py``. ``TrimTabVectorEnv`` in gymnasium's
SAME_STEP autoreset mode is handed to stable-baselines3 through a thin adapter
(:func:`sb3_vec_env`: SB3's ``VecEnv`` API — ``step_async``/``step_wait``, autoreset with
``infos[i]["terminal_observation"]`` and ``"TimeLimit.truncated"`` for bootstrapping truncated
episodes), with the observation scaled by fixed σ (:func:`scale_obs`, as the CEM example's).
PPO's MLP policy (2 × 64 tanh) is trained on ``--envs`` copies with ``--episode-steps`` step
episodes on training seas (seeds 1000 …, not the evaluation's), rewards normalised by SB3's
``VecNormalize``. The saved policy (``ppo_trimtab.zip``, SB3's own format) is then run
deterministically by :func:`seakeep.envs.evaluate` on the protocol of ``seakeep env evaluate``
(20 episodes, seeds 0 … 19, 2400 steps of 0.05 s) beside passive tabs and the LQR. Needs the
``rl`` extra (stable-baselines3, torch)::

    pip install -e ".[rl]"
    python3 examples/ppo_vector.py                       # 2 M steps, then the 20-episode evaluation
    python3 examples/ppo_vector.py --timesteps 20000 --episodes 2 --steps 200   # a quick look

Measured (2 M steps, 32 copies, 600-step training episodes, one torch thread, the machine's two
cores shared with other jobs): training 1691 s (1187 steps/s), evaluation 158 s; passenger MSI
22.32 ± 6.80 % against passive 24.73 ± 6.79 % (−9.8 %; paired −10.5 ± 3.2 %, 20/20 episodes
better) and the LQR's 20.61 ± 6.99 % (−16.7 %) on the same seeds.

The saved policy is also a ``module:attr`` policy for the command line (loaded on first use)::

    PYTHONPATH=examples seakeep env evaluate --policy ppo_vector:policy --controller lqr

The adapter's step (:func:`sb3_step`) needs neither torch nor SB3 (``tests/test_examples.py``
checks it against single envs); only :func:`sb3_vec_env`, :func:`train` and
:class:`SavedPPO` import them.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode

from seakeep.envs import TrimTabVectorEnv, evaluate, format_table
from seakeep.errors import InputError

#: observation scales: heave, pitch, their rates, bow and passenger accelerations, tabs (about the bias)
SCALE = np.array([0.5, 0.03, 0.5, 0.05, 2.0, 2.0, 0.13, 0.13], np.float32)
#: the observation's offset: tabs at the bias (7.5°)
OFFSET = np.array([0, 0, 0, 0, 0, 0, math.radians(7.5), math.radians(7.5)], np.float32)
MODEL = "ppo_trimtab.zip"


def scale_obs(obs) -> np.ndarray:
    """The env's observation (…, 8) as the policy sees it: (o − o₀)/σ, float32."""
    return ((np.asarray(obs, np.float32) - OFFSET) / SCALE).astype(np.float32)


def sb3_step(obs, rewards, terminated, truncated, infos) -> tuple:
    """A SAME_STEP vector-env step as SB3's ``step_wait`` returns it: (scaled obs, rewards float32,
    dones, a list of per-copy info dicts). A copy that ended has its new episode's first obs in
    ``obs`` and, in its info, ``terminal_observation`` (its last obs, scaled) and
    ``"TimeLimit.truncated"`` (truncated and not terminated: SB3 bootstraps the value there)."""
    dones = np.asarray(terminated) | np.asarray(truncated)
    out = [{"TimeLimit.truncated": bool(truncated[i] and not terminated[i])} for i in range(len(dones))]
    for i in np.flatnonzero(dones):
        out[i]["terminal_observation"] = scale_obs(infos["final_obs"][i])
        out[i]["msi"] = float(infos["final_info"]["msi"][i])
    return scale_obs(obs), np.asarray(rewards, np.float32), dones, out


def sb3_vec_env(venv: TrimTabVectorEnv, *, seed: int):
    """``venv`` (SAME_STEP) as a stable-baselines3 ``VecEnv``; copy i seeded ``seed + i`` at the
    first reset (later resets go on with each copy's generator unless SB3's ``seed()`` is called)."""
    from stable_baselines3.common.vec_env import VecEnv

    if venv.autoreset_mode != AutoresetMode.SAME_STEP:
        raise InputError(
            f"the SB3 adapter needs a vector env with autoreset_mode SAME_STEP; got {venv.autoreset_mode}. "
            "Build it with TrimTabVectorEnv(n, autoreset_mode=AutoresetMode.SAME_STEP)."
        )

    class TrimTabSB3VecEnv(VecEnv):
        render_mode = None

        def __init__(self):
            self.venv, self._actions, self._first = venv, None, int(seed)
            low, high = (
                scale_obs(venv.single_observation_space.low),
                scale_obs(venv.single_observation_space.high),
            )
            super().__init__(venv.num_envs, spaces.Box(low, high, dtype=np.float32), venv.single_action_space)

        def reset(self):
            given = [s for s in self._seeds if s is not None]
            seeds = self._seeds if given else (self._first if self._first is not None else None)
            obs, _ = self.venv.reset(seed=seeds)
            self._first = None
            self._reset_seeds()
            return scale_obs(obs)

        def step_async(self, actions):
            self._actions = np.asarray(actions, np.float32)

        def step_wait(self):
            return sb3_step(*self.venv.step(self._actions))

        def close(self):
            pass

        def get_attr(self, attr_name, indices=None):
            return [getattr(self, attr_name)] * len(self._get_indices(indices))

        def set_attr(self, attr_name, value, indices=None):
            setattr(self, attr_name, value)

        def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
            raise NotImplementedError("the copies are one batched simulator: call venv's methods")

        def env_is_wrapped(self, wrapper_class, indices=None):
            return [False] * len(self._get_indices(indices))

    return TrimTabSB3VecEnv()


class SavedPPO:
    """The trained policy as :func:`seakeep.envs.evaluate` takes it: ``obs -> action``,
    deterministic (the Gaussian's mean), loaded from ``path`` on the first call."""

    name = "ppo"

    def __init__(self, path=MODEL):
        self.path, self.model = Path(path), None

    def __call__(self, obs):
        if self.model is None:
            import torch
            from stable_baselines3 import PPO

            torch.set_num_threads(1)
            self.model = PPO.load(self.path, device="cpu")
        action, _ = self.model.predict(scale_obs(obs), deterministic=True)
        return action


#: ``seakeep env evaluate --policy ppo_vector:policy`` (with examples/ on PYTHONPATH)
policy = SavedPPO()


def train(args) -> float:
    """Train and save PPO; returns the wall time [s]."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    torch.set_num_threads(1)

    class Progress(BaseCallback):
        def __init__(self):
            super().__init__()
            self.t0, self.next = time.perf_counter(), 0

        def _on_step(self):
            return True

        def _on_rollout_end(self):
            if self.num_timesteps >= self.next:
                eps = list(self.model.ep_info_buffer)
                mean = np.mean([e["r"] for e in eps]) if eps else float("nan")
                wall = time.perf_counter() - self.t0
                print(f"{self.num_timesteps:9d} steps  {wall:7.0f} s  episode return {mean:9.2f}", flush=True)
                self.next += args.timesteps // 20

    venv = TrimTabVectorEnv(
        args.envs, max_episode_steps=args.episode_steps, autoreset_mode=AutoresetMode.SAME_STEP
    )
    env = VecNormalize(
        VecMonitor(sb3_vec_env(venv, seed=1000)), norm_obs=False, norm_reward=True, gamma=args.gamma
    )
    model = PPO(
        "MlpPolicy",
        env,
        n_steps=args.n_steps,
        batch_size=args.batch_size,
        n_epochs=10,
        learning_rate=3e-4,
        gamma=args.gamma,
        gae_lambda=0.95,
        clip_range=0.2,
        ent_coef=0.0,
        policy_kwargs=dict(
            net_arch=dict(pi=[64, 64], vf=[64, 64]), activation_fn=torch.nn.Tanh, log_std_init=-1.0
        ),
        seed=0,
        device="cpu",
    )
    t0 = time.perf_counter()
    model.learn(total_timesteps=args.timesteps, callback=Progress())
    wall = time.perf_counter() - t0
    model.save(args.model)
    print(
        f"trained {model.num_timesteps} steps in {wall:.0f} s ({model.num_timesteps / wall:.0f} steps/s); "
        f"wrote {args.model}"
    )
    return wall


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timesteps", type=int, default=2_000_000, help="PPO training steps (all copies)")
    ap.add_argument("--envs", type=int, default=32, help="copies of the vector env")
    ap.add_argument("--episode-steps", type=int, default=600, help="steps of 0.05 s per training episode")
    ap.add_argument("--n-steps", type=int, default=256, help="rollout steps per copy between updates")
    ap.add_argument("--batch-size", type=int, default=1024)
    ap.add_argument("--gamma", type=float, default=0.98)
    ap.add_argument("--model", default=MODEL, help="where the trained policy is saved")
    ap.add_argument("--episodes", type=int, default=20, help="evaluation episodes (seeds 0 …)")
    ap.add_argument("--steps", type=int, default=2400, help="steps per evaluation episode")
    ap.add_argument("--skip-training", action="store_true", help="evaluate the saved --model only")
    args = ap.parse_args(argv)
    if not args.skip_training:
        train(args)
    t0 = time.perf_counter()
    res = evaluate(
        {"passive": "passive", "lqr": "lqr", "ppo": SavedPPO(args.model)},
        episodes=args.episodes,
        steps=args.steps,
    )
    print(f"evaluated in {time.perf_counter() - t0:.0f} s")
    print(format_table(res))
    ppo, base = res["ppo"]["msi"], res["passive"]["msi"]
    change = (ppo / base - 1.0) * 100.0
    spread = change.std(ddof=1) if change.size > 1 else 0.0
    print(
        f"paired change per episode: {change.mean():+.1f} ± {spread:.1f} % "
        f"({int((change < 0).sum())}/{change.size} better)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
