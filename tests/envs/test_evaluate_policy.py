"""``seakeep.envs.evaluate`` takes any policy: a callable obs -> action, a "module:attr" string, or a
registered name, on the same seeded protocol.

Oracle: a callable that is the registered controller by another road (passive reimplemented as a
function returning 0; a PitchRatePID instance handed in; the same function named by
"module:attr") gives the registered controller's MSI per episode — the same seeds, the same seas
drawn (compared exactly), the same actions. The MSI to 1e-12 relative, not exactly: the
simulator's step itself repeats only to ~1e-14 from run to run of one seeded episode (the
rounding of its matrix products varies, e.g. 5.763326392580371 then ...397 for one seed).
"""

import argparse
import sys

import numpy as np
import pytest

from seakeep.cli.env import run_evaluate
from seakeep.envs import TrimTabEnv
from seakeep.envs.controllers import PitchRatePID
from seakeep.envs.evaluate import evaluate, resolve_policy
from seakeep.errors import InputError

EPISODES, STEPS, SEED = 3, 120, 5
MODULE = """
import numpy as np

calls = []

def hold(obs):
    return np.zeros(2, np.float32)

class Counting:
    name = "counting"
    def __init__(self):
        self.resets = 0
    def reset(self):
        self.resets += 1
    def __call__(self, obs):
        return np.zeros(2)

counting = Counting()
pi = 3.14
"""


@pytest.fixture(scope="module")
def env():
    return TrimTabEnv()


@pytest.fixture
def policies(tmp_path, monkeypatch):
    (tmp_path / "rl_test_policies.py").write_text(MODULE)
    monkeypatch.syspath_prepend(str(tmp_path))
    yield
    sys.modules.pop("rl_test_policies", None)


def test_callables_and_module_attr_policies_match_the_registered_controllers(env, policies):
    """passive as a function, as "module:attr", and a PitchRatePID instance under a mapping's name:
    the registered controllers' MSI per episode, exactly; reset() is called once an episode."""

    def passive_again(obs):
        return np.zeros(2, np.float32)

    pid = PitchRatePID(env.core.vessel)
    kw = dict(episodes=EPISODES, seed=SEED, steps=STEPS, env=env)
    ref = evaluate(("passive", "pid"), **kw)
    res = evaluate([passive_again, "rl_test_policies:hold", "rl_test_policies:counting"], **kw)
    mine = evaluate({"my pid": pid}, **kw)
    assert list(res) == ["passive_again", "rl_test_policies:hold", "rl_test_policies:counting"]
    for name in res:
        np.testing.assert_allclose(res[name]["msi"], ref["passive"]["msi"], rtol=1e-12, atol=0, err_msg=name)
        assert res[name]["seas"] == ref["passive"]["seas"] and res[name]["seeds"] == [5, 6, 7]
    np.testing.assert_allclose(mine["my pid"]["msi"], ref["pid"]["msi"], rtol=1e-12, atol=0)
    assert mine["my pid"]["tab_use_deg"] == pytest.approx(ref["pid"]["tab_use_deg"], rel=1e-12)
    assert ref["pid"]["tab_use_deg"] > 0.1 and np.all(ref["pid"]["msi"] < ref["passive"]["msi"])  # it acted
    assert sys.modules["rl_test_policies"].counting.resets == EPISODES
    assert np.all(ref["passive"]["msi"] > 0)


def test_the_command_line_evaluates_a_module_attr_policy(env, policies, capsys, tmp_path):
    """``seakeep env evaluate --policy module:attr``: passive and the policy only, the policy's row
    equal to passive's (a function returning 0)."""
    args = argparse.Namespace(
        policy=["rl_test_policies:hold"], controller=None, episodes=2, steps=40, seed=0, json=None
    )
    assert run_evaluate(args) == 0
    rows = [line for line in capsys.readouterr().out.splitlines() if line.startswith("| ")][1:]
    assert [r.split("|")[1].strip() for r in rows] == ["passive", "rl_test_policies:hold"]
    assert rows[0].split("|")[2] == rows[1].split("|")[2]  # the same MSI, to the table's 2 decimals
    args.policy = ["hold"]
    with pytest.raises(InputError, match="--policy takes MODULE:ATTR .* got 'hold'"):
        run_evaluate(args)


@pytest.mark.parametrize(
    "spec, message",
    [
        ("no_such_module_rl_xyz:act", "cannot import module 'no_such_module_rl_xyz'.*PYTHONPATH"),
        ("rl_test_policies:nope", "has no attribute 'nope'.*'counting', 'hold'"),
        ("rl_test_policies:pi", "is a float, not callable"),
        (":act", "must be given as 'module:attr'"),
        ("rl_test_policies:", "must be given as 'module:attr'"),
    ],
)
def test_bad_module_attr_specs_are_refused_saying_what_failed(policies, spec, message):
    with pytest.raises(InputError, match=message):
        resolve_policy(spec)


def test_bad_entries_are_refused_before_any_episode(env, policies):
    def nan_policy(obs):
        return np.full(2, np.nan)

    kw = dict(episodes=1, steps=10, env=env)
    with pytest.raises(InputError, match=r"unknown controller 'lqg'; choose from \['lqr', 'mpc'"):
        evaluate(["lqg"], **kw)
    with pytest.raises(InputError, match="must be a registered name .* got int 42"):
        evaluate([42], **kw)
    with pytest.raises(InputError, match="both named 'hold'"):
        evaluate([resolve_policy("rl_test_policies:hold")] * 2, **kw)
    with pytest.raises(InputError, match="'nan_policy' on the episode seeded 0: action must be finite"):
        evaluate([nan_policy], **kw)
