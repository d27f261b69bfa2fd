"""seakeep/TrimTab-v0 refuses what is not an action (issue 20): wrong shapes, non-numbers, NaN
or ±inf — in the single env and, the whole batch at once, in the vector env — and a step after
the episode ended; valid actions step exactly as before the checks (bit for bit), out-of-bounds
ones clipped."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.error import ResetNeeded

import seakeep.envs  # noqa: F401  (registers the env)
from seakeep.envs import TrimTabEnv, TrimTabVectorEnv
from seakeep.errors import DimensionError, InputError

BOX = "Box(-1.0, 1.0, (2,), float32)"
SEA = {"hs": 2.0, "tp": 11.0, "heading": 180.0}


@pytest.fixture(scope="module")
def pair():
    """Two single envs: one stepped through the checks, its twin the reference."""
    return TrimTabEnv(), TrimTabEnv()


@pytest.fixture(scope="module")
def vpair():
    return TrimTabVectorEnv(4, max_episode_steps=1000), TrimTabVectorEnv(4, max_episode_steps=1000)


def _same_step(got, want):
    """Two step results (obs, reward, terminated, truncated, info) identical bit for bit."""
    assert got[0].dtype == want[0].dtype and got[0].tobytes() == want[0].tobytes()
    assert np.asarray(got[1]).tobytes() == np.asarray(want[1]).tobytes()
    assert np.array_equal(got[2], want[2]) and np.array_equal(got[3], want[3])
    assert got[4].keys() == want[4].keys()
    for k in got[4]:
        assert np.asarray(got[4][k]).tobytes() == np.asarray(want[4][k]).tobytes(), k


def _unchecked_step(env, action):
    """TrimTabEnv.step as it was before issue 20: the core's step with no check."""
    reward, terminated, info = env.core.step_one(action)
    info.update(env.core.seas[0])
    return env.core.observe_one(), reward, terminated, False, info


BAD = [
    pytest.param(np.array([np.nan, 0.1], np.float32), InputError, ["nan", "finite", "action[0]"], id="nan"),
    pytest.param([0.2, float("inf")], InputError, ["inf", "finite", "action[1]"], id="inf-list"),
    pytest.param(np.array([0.1, -np.inf]), InputError, ["-inf", "finite"], id="-inf"),
    pytest.param(np.zeros(3, np.float32), DimensionError, ["shape (2,)", "shape (3,)"], id="shape-3"),
    pytest.param(np.zeros((1, 2)), DimensionError, ["shape (2,)", "shape (1, 2)"], id="shape-1x2"),
    pytest.param(0.5, DimensionError, ["shape ()", "not broadcast", "np.full((2,)"], id="scalar"),
    pytest.param(np.float32(0.5), DimensionError, ["shape ()", "np.full((2,)"], id="np-scalar"),
    pytest.param(None, InputError, ["real numbers", "NoneType", "np.zeros((2,)"], id="none"),
    pytest.param("up", InputError, ["real numbers", "'up'", "np.zeros((2,)"], id="string"),
    pytest.param([1j, 0.0], InputError, ["real numbers", "complex"], id="complex"),
    pytest.param([0.1, None], InputError, ["real numbers", "object"], id="object"),
    pytest.param([[0.1], [0.1, 0.2]], InputError, ["numpy cannot make an array"], id="ragged"),
]


@pytest.mark.parametrize("action, error, words", BAD)
def test_bad_actions_are_refused_saying_what_came_what_is_expected_and_how_to_fix(pair, action, error, words):
    env, _ = pair
    env.reset(seed=0, options=SEA)
    with pytest.raises(error) as info:
        env.step(action)
    msg = str(info.value)
    assert type(info.value) is error and isinstance(info.value, ValueError)  # seakeep's are ValueErrors
    for w in words + [BOX, "clipped"]:
        assert w in msg, (w, msg)
    assert "Fix" in msg or "Pass" in msg or "pass" in msg, msg


def test_the_wrapped_env_refuses_too_and_the_scalar_is_not_broadcast():
    """Through gym.make (PassiveEnvChecker, OrderEnforcing, TimeLimit) the env's own error
    surfaces, on the first step (the checker's) and later; gymnasium's Box envs take no scalar
    for their (1,) spaces either, so a scalar is no (2,) action here."""
    env = gym.make("seakeep/TrimTab-v0")
    env.reset(seed=0)
    with pytest.raises(InputError, match="finite"):
        env.step(np.array([np.nan, 0.0], np.float32))
    env.step(np.zeros(2, np.float32))
    with pytest.raises(DimensionError, match=r"shape \(\)"):
        env.step(0.0)
    with pytest.raises(DimensionError, match=r"shape \(3,\)"):
        env.step(np.zeros(3, np.float32))


def test_a_refused_action_leaves_the_env_unstepped(pair):
    """Refused actions between valid steps change nothing: the env goes on as its twin that
    never saw them, bit for bit."""
    env, twin = pair
    env.reset(seed=3)
    twin.reset(seed=3)
    rng = np.random.default_rng(3)
    for k in range(30):
        a = rng.uniform(-1, 1, 2).astype(np.float32)
        if k % 3 == 1:
            for bad in (np.array([a[0], np.nan], np.float32), a[:1], None, "a", float(a[0])):
                with pytest.raises(InputError):
                    env.step(bad)
        _same_step(env.step(a), twin.step(a))


def test_valid_actions_step_exactly_as_the_unchecked_step(pair):
    """Every kind of valid action — float32 and float64 arrays, lists, tuples, ints, bools,
    values outside [-1, 1] — steps bit for bit as the step before the checks (the core's step
    on the raw action), on two envs with the same seed."""
    env, twin = pair
    env.reset(seed=5)
    twin.reset(seed=5)
    rng = np.random.default_rng(5)
    for k in range(60):
        a = rng.uniform(-1.4, 1.4, 2)
        kinds = (
            a.astype(np.float32),
            a,
            a.tolist(),
            tuple(a.astype(np.float32).tolist()),
            np.round(a).astype(np.int64),
            a > 0,
            np.float16(a),
        )
        act = kinds[k % len(kinds)]
        _same_step(env.step(act), _unchecked_step(twin, act))


def test_finite_actions_outside_the_box_are_clipped_to_it(pair):
    """Documented: finite values outside [-1, 1] act as the nearest bound."""
    env, twin = pair
    env.reset(seed=6)
    twin.reset(seed=6)
    for a, clipped in (([1.7, -3.0], [1.0, -1.0]), ([-1e30, 2.0], [-1.0, 1.0]), ([0.25, 1.5], [0.25, 1.0])):
        _same_step(env.step(np.array(a)), twin.step(np.array(clipped, np.float32)))
    assert "clipped" in TrimTabEnv.__doc__


def _terminate(env):
    """Make the craft's state non-finite: the next step terminates it."""
    env.unwrapped.core.sim.z[0, :] = np.inf
    with np.errstate(all="ignore"):
        return env.step(np.zeros(2, np.float32))


def test_step_after_termination_or_before_reset_is_refused():
    env = TrimTabEnv()
    with pytest.raises(ResetNeeded, match=r"before the first reset\(\); call reset\(\) first"):
        env.step(np.zeros(2, np.float32))
    env.reset(seed=1)
    env.step(np.zeros(2, np.float32))
    _, _, terminated, _, _ = _terminate(env)
    assert terminated
    for _ in range(2):
        with pytest.raises(ResetNeeded, match=r"after the episode terminated .* call reset\(\) first"):
            env.step(np.zeros(2, np.float32))
    obs, _ = env.reset(seed=1)
    assert np.all(np.isfinite(obs))
    assert env.step(np.zeros(2, np.float32))[2] is False
    wrapped = gym.make("seakeep/TrimTab-v0")  # the same through gymnasium's wrappers
    wrapped.reset(seed=1)
    assert _terminate(wrapped)[2]
    with pytest.raises(ResetNeeded, match=r"call reset\(\) first"):
        wrapped.step(np.zeros(2, np.float32))


def test_rerun_logging_refuses_a_step_once_the_episode_is_closed(tmp_path):
    """RerunLogging closes its episode on truncation (here a 3-step TimeLimit): a further step
    raises ResetNeeded (it was an AttributeError), a refused action writes no row."""
    import os

    from seakeep.envs.wrappers import RerunLogging

    os.environ.setdefault("CI", "true")
    env = RerunLogging(gym.wrappers.TimeLimit(TrimTabEnv(), max_episode_steps=3), tmp_path)
    with pytest.raises(ResetNeeded, match=r"call reset\(\) first"):
        env.step(np.zeros(2, np.float32))
    env.reset(seed=0)
    with pytest.raises(InputError, match="finite"):
        env.step(np.array([np.nan, 0.0]))
    truncated = [env.step(np.zeros(2, np.float32))[3] for _ in range(3)]
    assert truncated == [False, False, True]
    with pytest.raises(ResetNeeded, match=r"call reset\(\) first"):
        env.step(np.zeros(2, np.float32))
    env.close()


def test_vector_env_refuses_a_batch_with_one_nan_row_naming_the_copy(vpair):
    """One NaN row in four: the batch is refused before any copy steps (time stays), the
    message names copy 2 and its row; afterwards the env steps on as its twin."""
    venv, twin = vpair
    venv.reset(seed=20)
    twin.reset(seed=20)
    rng = np.random.default_rng(20)
    for k in range(12):
        a = rng.uniform(-1, 1, (4, 2)).astype(np.float32)
        if k == 5:
            bad = a.copy()
            bad[2, 1] = np.nan
            t = venv.core.sim.time.copy()
            with pytest.raises(InputError) as info:
                venv.step(bad)
            msg = str(info.value)
            for w in ("copy 2", "nan", "not finite", "Box(-1.0, 1.0, (4, 2), float32)", "no copy stepped"):
                assert w in msg, (w, msg)
            assert np.array_equal(venv.core.sim.time, t)
            bad[0, 0] = np.inf
            with pytest.raises(InputError, match=r"2 copies \(0, 2\)"):
                venv.step(bad)
        _same_step(venv.step(a), twin.step(a))


VBAD = [
    pytest.param(np.zeros(8), DimensionError, ["shape (4, 2)", "shape (8,)"], id="flat"),
    pytest.param(np.zeros((3, 2)), DimensionError, ["shape (3, 2)"], id="too-few-copies"),
    pytest.param(np.zeros((4, 3)), DimensionError, ["shape (4, 3)"], id="three-per-copy"),
    pytest.param(0.3, DimensionError, ["shape ()", "np.full((4, 2)"], id="scalar"),
    pytest.param(None, InputError, ["real numbers", "NoneType"], id="none"),
    pytest.param([["a", "b"]] * 4, InputError, ["real numbers", "<U1"], id="strings"),
]


@pytest.mark.parametrize("actions, error, words", VBAD)
def test_vector_env_refuses_batches_of_the_wrong_shape_or_kind(vpair, actions, error, words):
    venv, _ = vpair
    venv.reset(seed=0)
    with pytest.raises(error) as info:
        venv.step(actions)
    for w in words + ["Box(-1.0, 1.0, (4, 2), float32)"]:
        assert w in str(info.value), (w, str(info.value))


def test_vector_env_valid_batches_step_as_before_and_a_nan_row_is_refused_at_autoreset(vpair):
    """float32, float64 and list batches step bit for bit as the core's step on the raw batch
    (the step before the checks, no copy ending); a copy that ended autoresets on the next step
    (no error, as gymnasium's NEXT_STEP), and a NaN in its row there is refused all the same."""
    venv, twin = vpair
    venv.reset(seed=30)
    twin.reset(seed=30)
    rng = np.random.default_rng(30)
    for k in range(9):
        a = rng.uniform(-1.3, 1.3, (4, 2))
        act = (a.astype(np.float32), a, a.tolist())[k % 3]
        obs, reward, terminated, truncated, _ = venv.step(act)
        r_want, t_want, _ = twin.core.step(np.asarray(act, float).reshape(4, 2))
        assert obs.tobytes() == twin.core.observe().tobytes() and reward.tobytes() == r_want.tobytes()
        assert np.array_equal(terminated, t_want) and not truncated.any()
    venv.core.sim.z[1, :] = np.inf
    with np.errstate(all="ignore"):
        assert venv.step(np.zeros((4, 2)))[2].tolist() == [False, True, False, False]
    bad = np.zeros((4, 2))
    bad[1] = np.nan  # the row of the copy that resets now: its action would be ignored, still refused
    with pytest.raises(InputError, match="copy 1"):
        venv.step(bad)
    obs, reward, terminated, _, _ = venv.step(np.zeros((4, 2)))  # the autoreset
    assert reward[1] == 0.0 and not terminated.any() and np.all(np.isfinite(obs))
