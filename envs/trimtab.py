"""``seakeep/TrimTab-v0``: trim-tab ride control of the built-in fast vessel in head seas.

The env is a thin adapter over the simulator's batched step API
(:class:`seakeep.sim.batch.BatchSimulator`); the single env and the vector env
(:mod:`seakeep.envs.vector`) share one core (:class:`~seakeep.envs.core.RideCore`), so that
copy i of a vector env is the single env with the same seed, step for step.
"""

from __future__ import annotations

import numpy as np

from seakeep.envs.actions import REAL, checked_action, checked_actions, show
from seakeep.envs.core import HEADINGS_DEG, RideCore, default_env_vessel
from seakeep.envs.single import CoreEnv
from seakeep.errors import DimensionError, InputError

__all__ = ["TrimTabEnv", "RideCore", "default_env_vessel", "check_action", "check_actions", "HEADINGS_DEG"]


class TrimTabEnv(CoreEnv):
    """Trim-tab ride control of a 40 m fast craft in head seas (``seakeep/TrimTab-v0``).

    The vessel is seakeep's built-in craft (the seed paper's model × 20) at Fn 0.57 (11.3 m/s),
    heave and pitch with linear 2.5D radiation and STF excitation, Cummins equation with the
    radiation memory, a pair of Savitsky–Brown trim tabs (0 … 15°, 20°/s, 0.1 s servo lag).
    Each step is ``dt`` = 0.05 s of simulated time (20 Hz control).

    Action space
    ------------
    ``Box(-1, 1, (2,), float32)``: port and starboard tab commands. a ↦ δ_cmd = 7.5° + a·7.5°
    (0 … 15°, the bias half the range); the servo's lag and rate limit act on the command.
    Any real dtype and array-like is taken (float32 or float64, a list, ints). Finite values
    outside [-1, 1] are clipped to it (as gymnasium's LunarLander and BipedalWalker do), without
    a warning; refused, before anything is stepped, with :class:`~seakeep.errors.InputError`:
    NaN or ±inf, non-numbers (None, strings, objects), and with its subclass
    :class:`~seakeep.errors.DimensionError` any shape but (2,) — a scalar included (not
    broadcast; gymnasium's Pendulum and MountainCarContinuous do not take one either).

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
    registration. ``step`` after ``terminated`` (or before the first ``reset``) raises
    :class:`gymnasium.error.ResetNeeded`, the error of gymnasium's ``OrderEnforcing``: call
    ``reset()`` first. (After a truncation gymnasium's ``TimeLimit`` steps on, as for every env.)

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

    core_class = RideCore
    limits = "pitch or roll past its limit"
    check = staticmethod(lambda action, space: check_action(action, space))


# -- the actions the envs take (issue 20) ------------------------------------------------------
def check_action(action, space) -> tuple:
    """The single env's action as two floats (port, starboard), or :class:`InputError`.

    Refused: anything that is not an array of real numbers of shape (2,) — a scalar
    (not broadcast: gymnasium's own Box envs do not take one either), None, a string, shape (3,)
    — (:class:`DimensionError` for a wrong shape) and NaN or ±inf. Finite values outside
    [-1, 1] pass: :meth:`RideCore.command` clips them. ``space`` (the env's action space) is
    named in the messages (:func:`seakeep.envs.actions.checked_action`).
    """
    a0, a1 = checked_action(action, space, refuse=_refuse, want=_want)
    return a0, a1


def check_actions(actions, space) -> np.ndarray:
    """The vector env's actions as an array of ``space.shape`` (num_envs, 2), or
    :class:`InputError` (:class:`DimensionError` for a wrong shape) naming the copies whose
    row is NaN or ±inf — checked on the whole batch at once. Out-of-bounds values pass (clipped)."""
    return checked_actions(actions, space, refuse=_refuse, want=_want)


def _want(space) -> str:
    return (
        f"expected an element of {space}: {space.shape[-1]} finite real numbers (port, starboard) per "
        f"{'copy' if len(space.shape) > 1 else 'step'} in [-1, 1] (finite values outside are clipped)"
    )


def _refuse(x, a: np.ndarray, space, name: str):
    """Raise the error that says what is wrong with ``x`` (``a`` its array)."""
    want = _want(space)
    example = f"np.zeros({space.shape}, np.float32)"
    if a.dtype.kind not in REAL:
        raise InputError(
            f"{name} must be real numbers; got {show(x, a)}; {want}. "
            f"Pass a numpy float array of shape {space.shape}, e.g. {example}."
        )
    if a.shape != space.shape:
        fix = (
            f"A scalar is not broadcast: pass np.full({space.shape}, value)."
            if a.ndim == 0
            else f"Pass an array of shape {space.shape}, e.g. {example}."
        )
        raise DimensionError(f"{name} must have shape {space.shape}; got {show(x, a)}; {want}. {fix}")
    bad = ~np.isfinite(a)
    if a.ndim > 1:
        rows = np.flatnonzero(bad.any(axis=1))
        listed = ", ".join(str(i) for i in rows[:10]) + (", ..." if rows.size > 10 else "")
        which = f"copy {listed}" if rows.size == 1 else f"{rows.size} copies ({listed})"
        raise InputError(
            f"{name} of {which} are not finite (NaN or inf): copy {rows[0]} has {a[rows[0]].tolist()}; "
            f"{want}. Fix the policy's output for "
            f"{'that copy' if rows.size == 1 else 'those copies'} (the batch was refused: no copy stepped)."
        )
    where = ", ".join(f"{name}[{i}] = {a[i]}" for i in np.flatnonzero(bad))
    raise InputError(
        f"{name} must be finite; got {show(x, a)} ({where}); {want}. Fix the policy's output "
        "(the env was not stepped)."
    )
