"""The batched step API equals the single one, copy by copy."""

import math

import numpy as np
import pytest

from seakeep.sim import Sea, Simulator, default_vessel
from seakeep.sim.batch import BatchSimulator
from seakeep.sim.waves import realize

U = 0.57 * math.sqrt(9.81 * 40.0)


def test_batch_steps_are_single_steps():
    """Three copies in three seas with different tab commands, one reset mid-way: positions,
    velocities, accelerations, forces and tab states equal Simulator's to 1e-12 of their scale."""
    v = default_vessel(forward_speed=U)
    seas = [Sea.jonswap(hs=h, tp=t) for h, t in ((1.5, 10.0), (2.5, 10.5), (3.0, 11.0))]
    rzs = [realize(v, s, rng=None, seed=i, n_components=120) for i, s in enumerate(seas)]
    batch = BatchSimulator(v, 0.05, 3, n_components=120)
    singles = [Simulator(v, rz, 0.05) for rz in rzs]
    for i, rz in enumerate(rzs):
        batch.set_waves(i, rz)
    batch.reset(np.ones(3, bool))
    rng = np.random.default_rng(0)
    for k in range(400):
        cmd = np.radians(rng.uniform(0, 15, size=(3, 2)))
        if k == 250:  # copy 1 starts again
            batch.reset([1])
            singles[1].reset()
        batch.step(cmd)
        for i, s in enumerate(singles):
            st = s.step([cmd[i]])
            for name, got in (
                ("position", batch.position[i]),
                ("velocity", batch.velocity[i]),
                ("acceleration", batch.acceleration[i]),
                ("force", batch.force[i]),
            ):
                np.testing.assert_allclose(
                    got,
                    st[name],
                    rtol=0,
                    atol=1e-12 * (np.abs(st[name]).max() + 1e-30),
                    err_msg=f"{name} copy {i} step {k}",
                )
            np.testing.assert_allclose(batch.act[i], st["actuators"][0], rtol=0, atol=1e-15)
            assert batch.time[i] == pytest.approx(st["time"], abs=1e-12)
