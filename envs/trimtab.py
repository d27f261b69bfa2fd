"""``seakeep/TrimTab-v0``: trim-tab ride control of the built-in fast vessel in head seas.

The env is a thin adapter over the simulator's batched step API
(:class:`seakeep.sim.batch.BatchSimulator`); the single env and the vector env
(:mod:`seakeep.envs.vector`) share one core (:class:`~seakeep.envs.core.RideCore`), so that
copy i of a vector env is the single env with the same seed, step for step.
"""

from __future__ import annotations

import gymnasium as gym

from seakeep.envs.core import HEADINGS_DEG, RideCore, default_env_vessel
from seakeep.envs.render import side_view
from seakeep.errors import InputError

__all__ = ["TrimTabEnv", "RideCore", "default_env_vessel", "HEADINGS_DEG"]


class TrimTabEnv(gym.Env):
    """Trim-tab ride control of a 40 m fast craft in head seas (``seakeep/TrimTab-v0``).

    The vessel is seakeep's built-in craft (the seed paper's model × 20) at Fn 0.57 (11.3 m/s),
    heave and pitch with linear 2.5D radiation and STF excitation, Cummins equation with the
    radiation memory, a pair of Savitsky–Brown trim tabs (0 … 15°, 20°/s, 0.1 s servo lag).
    Each step is ``dt`` = 0.05 s of simulated time (20 Hz control).

    Action space
    ------------
    ``Box(-1, 1, (2,), float32)``: port and starboard tab commands. a ↦ δ_cmd = 7.5° + a·7.5°
    (0 … 15°, the bias half the range); the servo's lag and rate limit act on the command.

    Observation space
    -----------------
    ``Box(float32)``, 8 (+ 2 with ``lateral``, + len(preview)) values:

    =====  ========================================  ==========  ==================
    index  observation                               unit        bound
    =====  ========================================  ==========  ==================
    0      heave (up positive)                       m           ±20
    1      pitch (bow down positive)                 rad         ±π/2
    2      heave rate                                m/s         ±50
    3      pitch rate                                rad/s       ±10
    4      vertical acceleration at the bow (16 m)   m/s²        ±200
    5      vertical acceleration at the passenger    m/s²        ±200
    6, 7   port, starboard tab deflection            rad         0 … 0.262
    8, 9   roll, roll rate (``lateral=True`` only)    rad, rad/s  ±π/2, ±10
    …      wave elevation at ``preview`` x [m]       m           ±50
    =====  ========================================  ==========  ==================

    Reward
    ------
    r = −a_w² − ``rate_penalty`` Σ (δ̇ / δ̇_max)², with a_w the ISO 2631-1 Wf-weighted vertical
    acceleration at the passenger point [m/s²] (an online filter) and δ̇ the tab rates. ``info``
    holds ``accel_term``, ``rate_term``, ``a_w``, the running ``msi`` [%] at the passenger point
    (O'Hanlon & McCauley, 2 h) and the episode's sea (``hs``, ``tp``, ``heading`` [deg]).

    Starting state and episode
    --------------------------
    At rest in calm-water trim, tabs at 0. ``reset`` draws Hs ∈ ``hs_range`` [m] (1.5 … 3),
    Tp ∈ ``tp_range`` [s] (10 … 12), heading ∈ ``heading_range_deg`` (165 … 195°) and a JONSWAP
    realization (γ 3.3, ``n_components`` = 100) from ``self.np_random``; ``options={"hs": …,
    "tp": …, "heading": …}`` fixes them. ``terminated`` on physical failure only (|pitch| >
    ``max_pitch_deg`` = 20°, or a non-finite state); truncation at 2400 steps (120 s) by the
    registration.

    Arguments
    ---------
    ``fn`` (0.57), ``theory`` ("2.5d-linear" or "stf"), ``lateral`` (all five DOFs — sway, roll
    and yaw with the 8 s course keeping, roll observed, |roll| > 30° terminates; the tabs'
    differential deflection acts on roll), ``dt``, the ranges above, ``preview``
    (x positions [m] of wave-elevation preview, e.g. ``(20.0, 30.0)`` ahead of the origin),
    ``passenger`` ((10, 0) m: the forward cabin), ``rate_penalty`` (0.01), ``render_mode``
    ("rgb_array": a side view of hull, waves and tabs, drawn without a GUI), ``vessel`` (a
    ready :class:`~seakeep.sim.VesselModel`).

    Version History
    ---------------
    * v0: initial version.

    Examples
    --------
    >>> import gymnasium as gym
    >>> import numpy as np
    >>> import seakeep.envs
    >>> env = gym.make("seakeep/TrimTab-v0")
    >>> obs, info = env.reset(seed=0, options={"hs": 2.0, "tp": 11.0, "heading": 180.0})
    >>> obs.shape, obs.dtype, info["hs"]
    ((8,), dtype('float32'), 2.0)
    >>> obs, reward, terminated, truncated, info = env.step(np.zeros(2, np.float32))
    >>> sorted(info)
    ['a_w', 'accel_term', 'heading', 'hs', 'msi', 'rate_term', 'tp']
    >>> bool(reward <= 0.0), terminated, truncated
    (True, False, False)
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(self, *, render_mode=None, **kwargs):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise InputError(
                f"render_mode must be one of {self.metadata['render_modes']} or None; got {render_mode!r}."
            )
        self.core = RideCore(1, **kwargs)
        self.observation_space = self.core.observation_space
        self.action_space = self.core.action_space
        self.render_mode = render_mode
        self.metadata = dict(self.metadata, render_fps=int(round(1.0 / self.core.dt)))

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.core.draw(0, self.np_random, options)
        self.core.reset([0])
        return self.core.observe_one(), {**self.core.seas[0], "msi": 0.0}

    def step(self, action):
        reward, terminated, info = self.core.step_one(action)
        info.update(self.core.seas[0])
        return self.core.observe_one(), reward, terminated, False, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return side_view(self.core, 0)
