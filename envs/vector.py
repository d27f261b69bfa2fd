"""The native vector env of ``seakeep/TrimTab-v0``: N vessels stepped as one batched linear system.

Gymnasium 1.x semantics: ``autoreset_mode`` NEXT_STEP — the step after a copy terminates or is
truncated resets that copy (its action ignored; reward 0, terminated and truncated False) and
returns its first observation. Copy i seeded with ``seed + i`` is the single env seeded so
(:mod:`seakeep.envs.trimtab`: the same core), step for step.

Stepping a copy that ended is thus its autoreset, not an error (the single env raises instead).
The actions are checked as a whole batch (:func:`~seakeep.envs.trimtab.check_actions`, one
vectorised test): a batch of another shape than (num_envs, 2), of non-numbers or with a NaN or
±inf in any row — an autoresetting copy's row too, whose action is otherwise ignored — is refused
before any copy steps, the error naming the copies; finite values outside [-1, 1] are clipped.
"""

from __future__ import annotations

import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from seakeep.envs.core import RideCore
from seakeep.envs.trimtab import TrimTabEnv, check_actions
from seakeep.errors import InputError

__all__ = ["TrimTabVectorEnv"]


class TrimTabVectorEnv(VectorEnv):
    """``num_envs`` copies of :class:`~seakeep.envs.TrimTabEnv` in one batched simulator.

    Parameters: ``num_envs``, ``max_episode_steps`` (2400, as the registration's), and the
    single env's keyword arguments. ``infos`` are dicts of arrays with Gymnasium's ``_key``
    masks: ``accel_term``, ``rate_term``, ``a_w``, ``msi``, ``hs``, ``tp``, ``heading``.
    Unlike the single env's, a step after a copy ended is no error: it autoresets the copy
    (NEXT_STEP). Actions: a (num_envs, 2) batch, checked whole — a wrong shape, non-numbers or
    a NaN or ±inf in any row (an autoresetting copy's too) are refused before any copy steps,
    naming the copies; finite values outside [-1, 1] are clipped, as in the single env below.
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int = 1, *, max_episode_steps: int = 2400, render_mode=None, **kwargs):
        if int(num_envs) < 1:
            raise InputError(f"num_envs must be >= 1; got {num_envs!r}.")
        if render_mode is not None:
            raise InputError("the vector env does not render; render a single TrimTabEnv instead.")
        self.num_envs = int(num_envs)
        self.core = RideCore(self.num_envs, **kwargs)
        self.single_observation_space = self.core.observation_space
        self.single_action_space = self.core.action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.max_episode_steps = int(max_episode_steps)
        self._steps = np.zeros(self.num_envs, int)
        self._autoreset = np.zeros(self.num_envs, bool)
        self._rngs = [seeding.np_random()[0] for _ in range(self.num_envs)]
        self.render_mode = None

    def _reset_copies(self, idx, options=None):
        for i in idx:
            self.core.draw(int(i), self._rngs[int(i)], options)
        self.core.reset(idx)
        self._steps[idx] = 0

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            seeds = (
                [seed + i for i in range(self.num_envs)]
                if isinstance(seed, (int, np.integer))
                else list(seed)
            )
            if len(seeds) != self.num_envs:
                raise InputError(f"{len(seeds)} seeds for {self.num_envs} envs.")
            self._rngs = [seeding.np_random(None if s is None else int(s))[0] for s in seeds]
        self._reset_copies(np.arange(self.num_envs), options)
        self._autoreset[:] = False
        return self.core.observe(), self._infos(np.ones(self.num_envs, bool), first=True)

    def step(self, actions):
        actions = np.asarray(check_actions(actions, self.action_space), float)
        resetting = self._autoreset.copy()
        reward, terminated, terms = self.core.step(actions)
        self._steps += 1
        if resetting.any():  # the copies that ended last step start again; their step above is discarded
            self._reset_copies(np.flatnonzero(resetting))
            reward[resetting] = 0.0
            terminated[resetting] = False
        truncated = (self._steps >= self.max_episode_steps) & ~resetting  # as TimeLimit: also when terminated
        self._autoreset = terminated | truncated
        obs = self.core.observe()
        infos = self._infos(~resetting, terms=terms, reset=resetting)
        return obs, reward, terminated, truncated, infos

    def _infos(self, mask, *, terms=None, first=False, reset=None):
        """Gymnasium's dict of arrays with ``_key`` masks: the step's terms for the copies that
        stepped (``mask``); the sea and ``msi`` = 0 of the copies just reset (as the reset's info)."""
        out = {}
        reset = np.zeros(self.num_envs, bool) if reset is None else reset
        every = np.ones(self.num_envs, bool)
        for j, k in enumerate(("hs", "tp", "heading")):
            out[k], out[f"_{k}"] = self.core.sea_table[:, j].copy(), every.copy()
        msi = np.zeros(self.num_envs) if (first or terms is None) else np.asarray(terms["msi"], float)
        out["msi"], out["_msi"] = np.where(reset, 0.0, msi), every
        for k in [] if terms is None else ["accel_term", "rate_term", "a_w"]:
            out[k] = np.where(mask, np.asarray(terms[k], float), 0.0)
            out[f"_{k}"] = mask.copy()
        return out


TrimTabVectorEnv.__doc__ += "\n\n" + (TrimTabEnv.__doc__ or "").split("Version History")[0]
