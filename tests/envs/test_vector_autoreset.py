"""The native vector env under each of gymnasium's autoreset modes is three single envs stepped by
hand under that mode's documented rule (https://farama.org/Vector-Autoreset-Mode; gymnasium 1.x's
``SyncVectorEnv``), step for step; and it equals gymnasium's own ``SyncVectorEnv`` of single envs.

Oracle: copy i seeded ``seed + i`` is the single env seeded so (one core). Observations and flags
are compared exactly; rewards to 1e-12 relative — the single env's float path (``step_one``)
sums the tab-rate term in another order than the batched step, a rounding difference (~1e-14).
"""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.error import ResetNeeded
from gymnasium.vector import AutoresetMode, SyncVectorEnv

from seakeep.envs import TrimTabEnv, TrimTabVectorEnv
from seakeep.errors import InputError

N, SEED, HORIZON, STEPS = 3, 11, 30, 75
#: a pitch limit [deg] so low that some episodes terminate before their truncation at HORIZON
PITCH = 2.0


@pytest.fixture(scope="module")
def vessel():
    return TrimTabEnv().core.vessel


def _single(vessel):
    return gym.wrappers.TimeLimit(TrimTabEnv(vessel=vessel, max_pitch_deg=PITCH), max_episode_steps=HORIZON)


def _actions():
    return np.random.default_rng(3).uniform(-1.3, 1.3, (STEPS, N, 2)).astype(np.float32)


def _same(vout, want, k):
    vobs, vrew, vterm, vtrunc = vout
    for i, (o, r, term, trunc) in enumerate(want):
        np.testing.assert_array_equal(vobs[i], o, err_msg=f"obs of copy {i} at step {k}")
        assert vrew[i] == pytest.approx(r, rel=1e-12, abs=1e-15), (i, k)
        assert (bool(vterm[i]), bool(vtrunc[i])) == (term, trunc), (i, k)


@pytest.mark.parametrize("mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP, AutoresetMode.DISABLED])
def test_each_autoreset_mode_is_single_envs_stepped_by_its_rule(vessel, mode):
    """NEXT_STEP: the step after a copy ends resets it (obs its reset's, reward 0, flags False).
    SAME_STEP: a copy that ends is reset in that step (its new first obs returned; the step's
    reward and flags; final_obs/final_info hold the last obs and the step's info). DISABLED: the
    user resets ended copies with ``reset(options={"reset_mask": mask})``. Two ends per copy,
    terminations (a low pitch limit) and truncations among them."""
    venv = TrimTabVectorEnv(
        N, max_episode_steps=HORIZON, autoreset_mode=mode, vessel=vessel, max_pitch_deg=PITCH
    )
    assert venv.metadata["autoreset_mode"] is mode and TrimTabVectorEnv.metadata["autoreset_mode"] is (
        AutoresetMode.NEXT_STEP
    )
    singles = [_single(vessel) for _ in range(N)]
    vobs, _ = venv.reset(seed=SEED)
    np.testing.assert_array_equal(vobs, np.array([s.reset(seed=SEED + i)[0] for i, s in enumerate(singles)]))
    pending, ends, terminations = [False] * N, [0] * N, 0
    for k, act in enumerate(_actions()):
        vobs, vrew, vterm, vtrunc, info = venv.step(act)
        want = []
        for i, s in enumerate(singles):
            if mode == AutoresetMode.NEXT_STEP and pending[i]:
                o, r, term, trunc = s.reset()[0], 0.0, False, False
            else:
                o, r, term, trunc, sinfo = s.step(act[i])
                if mode == AutoresetMode.SAME_STEP and (term or trunc):
                    assert info["_final_obs"][i] and info["_final_info"][i]
                    np.testing.assert_array_equal(info["final_obs"][i], o)
                    assert info["final_info"]["msi"][i] == pytest.approx(sinfo["msi"], rel=1e-12)
                    o, first = s.reset()
                    assert info["hs"][i] == first["hs"] and info["msi"][i] == 0.0
            pending[i] = term or trunc
            ends[i] += pending[i]
            terminations += term
            want.append((o, r, term, trunc))
        _same((vobs, vrew, vterm, vtrunc), want, k)
        if mode == AutoresetMode.DISABLED and any(pending):
            mask = np.array(pending)
            vobs, _ = venv.reset(options={"reset_mask": mask})
            for i in np.flatnonzero(mask):
                np.testing.assert_array_equal(vobs[i], singles[i].reset()[0])
            pending = [False] * N
    assert min(ends) >= 2 and 0 < terminations < sum(ends)  # truncations too


@pytest.mark.parametrize("mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP])
def test_the_vector_env_is_gymnasiums_sync_vector_env_of_single_envs(vessel, mode):
    """Against gymnasium's own implementation of the mode: observations, rewards, flags and the
    infos' masks (and SAME_STEP's final_obs) of SyncVectorEnv over three single envs."""
    venv = gym.make_vec(
        "seakeep/TrimTab-v0",
        num_envs=N,
        vectorization_mode="vector_entry_point",
        max_episode_steps=HORIZON,
        autoreset_mode=mode,
        vessel=vessel,
        max_pitch_deg=PITCH,
    )
    sync = SyncVectorEnv(
        [lambda: _single(vessel)] * N,
        autoreset_mode=mode,
    )
    np.testing.assert_array_equal(venv.reset(seed=SEED)[0], sync.reset(seed=SEED)[0])
    for k, act in enumerate(_actions()[:65]):
        v, s = venv.step(act), sync.step(act)
        for a, b in zip(v[:4], s[:4]):
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=0, err_msg=f"step {k}")
        for key in ("_msi", "_a_w", "_final_obs", "_final_info"):
            np.testing.assert_array_equal(v[4].get(key, False), s[4].get(key, False), err_msg=f"{key} {k}")
        for i in np.flatnonzero(s[4].get("_final_obs", [])):
            np.testing.assert_array_equal(v[4]["final_obs"][i], s[4]["final_obs"][i])
            assert v[4]["final_info"]["a_w"][i] == pytest.approx(s[4]["final_info"]["a_w"][i], rel=1e-12)


def test_reset_copies_resets_only_the_chosen_copies(vessel):
    """reset_copies by indices and with per-copy seeds: the chosen copies start again as single envs
    seeded so, the others go on untouched; the same as reset(seed, options={"reset_mask": mask})."""
    venv = TrimTabVectorEnv(N, vessel=vessel, autoreset_mode="Disabled")
    other = TrimTabVectorEnv(N, vessel=vessel, autoreset_mode=AutoresetMode.DISABLED)
    venv.reset(seed=SEED)
    other.reset(seed=SEED)
    act = np.full((N, 2), 0.3, np.float32)
    for _ in range(5):
        before = venv.step(act)[0]
        other.step(act)
    obs, info = venv.reset_copies([0, 2], seed=[100, 102], options={"hs": 2.0})
    obs2, _ = other.reset(seed=100, options={"reset_mask": np.array([True, False, True]), "hs": 2.0})
    np.testing.assert_array_equal(obs, obs2)
    np.testing.assert_array_equal(obs[1], before[1])  # copy 1 untouched
    for i in (0, 2):
        single = TrimTabEnv(vessel=vessel).reset(seed=100 + i, options={"hs": 2.0})[0]
        np.testing.assert_array_equal(obs[i], single)
    assert info["_hs"].tolist() == [True, False, True] and info["hs"][0] == 2.0
    np.testing.assert_array_equal(venv.step(act)[0], other.step(act)[0])


def test_bad_autoreset_modes_and_masks_are_refused(vessel):
    with pytest.raises(InputError, match=r"autoreset_mode must be one of .*NEXT_STEP.*'sameStep'"):
        TrimTabVectorEnv(2, vessel=vessel, autoreset_mode="sameStep")
    venv = TrimTabVectorEnv(2, vessel=vessel, max_episode_steps=1, autoreset_mode="Disabled")
    venv.reset(seed=0)
    for bad, msg in [
        (np.array([1, 0]), "bool array of shape \\(2,\\)"),
        (np.array([True]), "shape \\(1,\\)"),
        (np.array([False, False]), "at least one"),
    ]:
        with pytest.raises(InputError, match=msg):
            venv.reset(options={"reset_mask": bad})
    with pytest.raises(InputError, match="indices must lie in 0 … 1; got \\[2\\]"):
        venv.reset_copies([2])
    venv.step(np.zeros((2, 2)))
    with pytest.raises(ResetNeeded, match=r"copies \[0, 1\] .* DISABLED"):
        venv.step(np.zeros((2, 2)))
