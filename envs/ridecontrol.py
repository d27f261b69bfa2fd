"""``seakeep/RideControl-v0``: ride control of the built-in fast vessel in five DOFs, seas from any
heading, with trim tabs, a bow T-foil and a rudder (under the heading autopilot, or the agent's).

The single env and the vector env (:mod:`seakeep.envs.ridevector`) share one core
(:class:`~seakeep.envs.ridecore.RideControlCore`), so that copy i of a vector env is the single
env with the same seed, step for step.
"""

from __future__ import annotations

import numpy as np

from seakeep.envs.actions import REAL, checked_action, checked_actions
from seakeep.envs.ridecore import RIDECONTROL_OBSERVATION, RideControlCore, ride_control_vessel
from seakeep.envs.single import CoreEnv
from seakeep.errors import DimensionError, InputError

__all__ = [
    "RideControlEnv",
    "RIDECONTROL_OBSERVATION",
    "ride_control_vessel",
    "check_ride_action",
    "check_ride_actions",
]

#: the action's entries, in order (the 4th with rudder="agent" only)
ACTION_NAMES = ("tab_port", "tab_starboard", "t_foil", "rudder")


class RideControlEnv(CoreEnv):
    """Ride control of a 40 m fast craft in five DOFs in seas from any heading
    (``seakeep/RideControl-v0``).

    The vessel is seakeep's built-in craft (:func:`~seakeep.envs.ride_control_vessel`) at Fn 0.57
    (11.3 m/s): sway, heave, roll, pitch and yaw with linear 2.5D radiation and STF excitation
    every 15° of heading, the Cummins equation with the radiation memory; a pair of trim tabs
    (0 … 15°, 20°/s, 0.1 s lag), a bow T-foil's flap (±15°, 20°/s, 0.1 s; positive trailing edge
    down, lift up) and twin rudders (±35°, 15°/s, 0.15 s; positive to port, bow to port) under
    the vessel's PID heading autopilot (``rudder="autopilot"``) or the agent's command
    (``rudder="agent"``). Each step is ``dt`` = 0.05 s (20 Hz control).

    Action space
    ------------
    ``Box(-1, 1, (3,), float32)`` (``(4,)`` with ``rudder="agent"``): port tab, starboard tab,
    T-foil (, rudder). Tabs a ↦ δ_cmd = 7.5° + a·7.5° (the bias half the range, as TrimTab-v0);
    T-foil a ↦ a·15°; rudder a ↦ a·35°. The servos' lag and rate limit act on the commands.
    Finite values outside [-1, 1] are clipped; NaN, ±inf, non-numbers and any other shape
    (:class:`~seakeep.errors.DimensionError`) are refused with :class:`~seakeep.errors.InputError`
    before anything is stepped.

    Observation space
    -----------------
    ``Box(float32)``, 15 values (:data:`RIDECONTROL_OBSERVATION`, linearize's output names):

    =====  ===================================================  =======  ============
    index  observation                                          unit     bound
    =====  ===================================================  =======  ============
    0      heave (up positive)                                  m        ±20
    1      pitch (bow down positive)                            rad      ±π/2
    2      roll (starboard down positive)                       rad      ±π/2
    3      yaw (bow to port positive; 0 the course)             rad      ±π
    4-7    heave, pitch, roll, yaw rates                        m/s,     ±50, ±10,
                                                                rad/s    ±10, ±10
    8      vertical acceleration at the bow (16, 0) m           m/s²     ±200
    9      vertical acceleration at the passenger (10, 0) m     m/s²     ±200
    10     lateral specific force at the passenger (10, 0, 3)   m/s²     ±200
           m: ẍ₂ + x ẍ₆ − z ẍ₄ + g x₄ (to port positive)
    11, 12 port, starboard tab deflection                       rad      0 … 0.262
    13     T-foil flap deflection                               rad      ±0.262
    14     rudder deflection                                    rad      ±0.611
    =====  ===================================================  =======  ============

    Reward
    ------
    r = −a_w² − a_wd² − ``rate_penalty`` Σ (δ̇ᵢ / δ̇ᵢ,max)², with a_w the ISO 2631-1 Wf-weighted
    (motion sickness) vertical acceleration and a_wd the Wd-weighted (horizontal) lateral
    specific force at the passenger [m/s²] (online filters; ISO 2631-1:1997 §6, Annex A), and the
    sum over the inputs the agent commands (the tabs and the T-foil, and the rudder with
    ``rudder="agent"``; the autopilot's rudder is not penalised). ``info`` holds
    ``accel_term`` (−a_w²), ``lateral_term`` (−a_wd²), ``rate_term``, ``a_w``, ``a_wd``, the running
    ``msi`` [%] of the vertical acceleration at the passenger (O'Hanlon & McCauley, 2 h), ``roll``
    [rad] and the episode's sea (``hs``, ``tp``, ``heading`` [deg]).

    Starting state and episode
    --------------------------
    At rest on course, tabs at 0, foil and rudder at 0. ``reset`` draws Hs ∈ ``hs_range`` [m]
    (1.5 … 3), Tp ∈ ``tp_range`` [s] (10 … 12: the vessel's wave band, 0.198-1.88 rad/s, holds
    more than 99 % of a JONSWAP sea's variance from Tp ≈ 9.8 s up; a shorter fixed Tp warns with
    :class:`~seakeep.errors.SeakeepWarning`), heading β ∈
    ``heading_range_deg`` (0 … 360°; β the direction the waves travel towards: 180 head seas,
    90 beam seas from starboard, 0 following) and a long-crested JONSWAP realization (γ 3.3,
    ``n_components`` = 100) from ``self.np_random``; ``options={"hs": …, "tp": …, "heading": …}``
    fixes them (other keys, non-finite values, hs or tp ≤ 0 or a heading outside 0 … 360 are
    refused). ``terminated`` on physical failure only: |pitch| > ``max_pitch_deg`` = 20°,
    |roll| > ``max_roll_deg`` = 30°, |yaw| > ``max_yaw_deg`` = 45° (course lost), or a non-finite
    state; truncation at 2400 steps (120 s) by the registration. ``step`` after ``terminated``
    (or before the first ``reset``) raises :class:`gymnasium.error.ResetNeeded`.

    Arguments
    ---------
    ``fn`` (0.57), ``theory`` ("2.5d-linear" or "stf"), ``rudder`` ("autopilot" or "agent"),
    ``dt``, the ranges and limits above, ``passenger`` ((10, 0, 3) m), ``bow`` ((16, 0) m),
    ``rate_penalty`` (0.01), ``render_mode`` ("rgb_array": the side view of TrimTab-v0),
    ``vessel`` (a ready :class:`~seakeep.sim.VesselModel` with the same DOFs and inputs).

    Version History
    ---------------
    * v0: initial version.

    Examples
    --------
    >>> import gymnasium as gym
    >>> import numpy as np
    >>> import seakeep.envs
    >>> env = gym.make("seakeep/RideControl-v0")
    >>> obs, info = env.reset(seed=0, options={"hs": 2.0, "tp": 11.0, "heading": 90.0})
    >>> obs.shape, obs.dtype, env.action_space.shape
    ((15,), dtype('float32'), (3,))
    >>> obs, reward, terminated, truncated, info = env.step(np.zeros(3, np.float32))
    >>> sorted(info)  # doctest: +NORMALIZE_WHITESPACE
    ['a_w', 'a_wd', 'accel_term', 'heading', 'hs', 'lateral_term', 'msi', 'rate_term', 'roll', 'tp']
    """

    core_class = RideControlCore
    limits = "pitch, roll or yaw past its limit"
    check = staticmethod(lambda action, space: check_ride_action(action, space))


# -- the actions (the checks of TrimTab-v0's for 3 or 4 named entries) -------------------------
def check_ride_action(action, space) -> list:
    """The single env's action as a list of floats (``space.shape`` (3,) or (4,)), or
    :class:`InputError` (:class:`DimensionError` for a wrong shape, a scalar included) for
    non-numbers, NaN or ±inf. Finite values outside [-1, 1] pass (the core clips them)."""
    return checked_action(action, space, refuse=_refuse, want=_want)


def check_ride_actions(actions, space) -> np.ndarray:
    """The vector env's actions as an array of ``space.shape`` (num_envs, 3 or 4), or
    :class:`InputError` naming the copies whose row is NaN or ±inf (the batch checked at once)."""
    return checked_actions(actions, space, refuse=_refuse, want=_want)


def _want(space) -> str:
    k = space.shape[-1]
    return (
        f"expected an element of {space}: {k} finite real numbers ({', '.join(ACTION_NAMES[:k])}) per "
        f"{'copy' if len(space.shape) > 1 else 'step'} in [-1, 1] (finite values outside are clipped)"
    )


def _refuse(x, a: np.ndarray, space, name: str):
    """Raise the error that says what is wrong with ``x`` (``a`` its array)."""
    want, shape = _want(space), space.shape
    got = f"an array of shape {a.shape} and dtype {a.dtype}"
    if a.dtype.kind not in REAL:
        raise InputError(f"{name} must be real numbers; got {got} ({x!r:.60}); {want}.")
    if a.shape != shape:
        fix = f"pass np.full({shape}, value)" if a.ndim == 0 else f"pass an array of shape {shape}"
        hint = (
            " (rudder='agent' adds the rudder as a 4th entry)"
            if shape[-1] == 3 and a.shape[-1:] == (4,)
            else ""
        )
        raise DimensionError(f"{name} must have shape {shape}; got {got}{hint}; {want}: {fix}.")
    bad = ~np.isfinite(a)
    if a.ndim > 1:
        rows = np.flatnonzero(bad.any(axis=1))
        listed = ", ".join(str(i) for i in rows[:10]) + (", ..." if rows.size > 10 else "")
        raise InputError(
            f"{name} of copies [{listed}] are not finite (NaN or inf): copy {rows[0]} has "
            f"{a[rows[0]].tolist()}; {want}. Fix the policy's output (the batch was refused: no copy "
            "stepped)."
        )
    where = ", ".join(f"{name}[{i}] ({ACTION_NAMES[i]}) = {a[i]}" for i in np.flatnonzero(bad))
    raise InputError(f"{name} must be finite; got {where}; {want}. Fix the policy's output (not stepped).")
