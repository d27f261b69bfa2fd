"""Wrappers of the ride-control env: :class:`RerunLogging` records each episode for the viewer."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import gymnasium as gym
from gymnasium.error import ResetNeeded

from seakeep.sim import McapRecorder, RerunRecorder, Sea, StepLog

__all__ = ["RerunLogging"]


class RerunLogging(gym.Wrapper):
    """Log every episode of a :class:`~seakeep.envs.TrimTabEnv` to rerun (and optionally MCAP):
    ``folder/episode_0000.rrd`` … — motions, tabs, the hull on the waves, and the reward with its
    terms (``reward/reward``, ``reward/accel_term``, ``reward/rate_term``) — through the
    simulator's recorder interface (:class:`seakeep.sim.StepLog`)."""

    TERMS = ("reward", "accel_term", "rate_term")

    def __init__(self, env, folder, *, mcap: bool = False):
        super().__init__(env)
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.mcap = bool(mcap)
        self.episode = -1
        self._log = None

    def _open(self):
        self.episode += 1
        core = self.env.unwrapped.core
        stem = self.folder / f"episode_{self.episode:04d}"
        recs = [RerunRecorder(stem.with_suffix(".rrd"))] + (
            [McapRecorder(stem.with_suffix(".mcap"))] if self.mcap else []
        )
        sea = core.seas[0]
        self._log = StepLog(
            _SimView(core),
            recs,
            points={"bow": core.bow, "passenger": core.passenger},
            sea=Sea.jonswap(hs=sea["hs"], tp=sea["tp"], direction=math.radians(sea["heading"])),
            n_components=core.n_components,
            reward_terms=self.TERMS,
        )

    def _state(self) -> dict:
        s = self.env.unwrapped.core.sim
        return {
            "time": float(s.time[0]),
            "position": s.position[0].copy(),
            "velocity": s.velocity[0].copy(),
            "acceleration": s.acceleration[0].copy(),
            "force": s.force[0].copy(),
            "actuators": [s.act[0].copy()],
        }

    def _add(self, state, action, reward=None, info=None):
        cmd = None if action is None else [self.env.unwrapped.core.command(action)[0]]
        rew = None if info is None else (reward, info["accel_term"], info["rate_term"])
        self._log.add(state, cmd, rew)

    def reset(self, **kwargs):
        self.close_episode()
        obs, info = self.env.reset(**kwargs)
        self._open()
        self._last = (None, None)  # the reward (and info) that brought the craft to the present state
        return obs, info

    def step(self, action):
        if self._log is None:  # after the episode's end (or before the first reset) nothing is logged
            raise ResetNeeded("RerunLogging.step() was called with no episode open; call reset() first.")
        # row k: state k, the command applied from it, the reward that reached it (NaN at k = 0);
        # the row is written once the env took the action (it refuses invalid ones unstepped)
        state = self._state()
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._add(state, action, *self._last)
        self._last = (reward, info)
        if terminated or truncated:
            self.close_episode()
        return obs, reward, terminated, truncated, info

    def close_episode(self):
        if self._log is not None:
            self._add(self._state(), None, *self._last)  # the last state: no command after it
            self._log.close()
            self._log = None

    def close(self):
        self.close_episode()
        super().close()


class _SimView:
    """What StepLog reads of a simulator, from the env's one-copy batch."""

    def __init__(self, core):
        self.vessel = core.vessel
        self.disc = SimpleNamespace(dt=core.dt, n_memory=core.sim.disc.n_memory)
        self.realization = core.realizations[0]
