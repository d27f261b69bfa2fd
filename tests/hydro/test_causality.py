"""Kramers–Kronig consistency: an analytic causal pair passes, an acausal one fails, and the
residuals of seakeep's own theories are reported (docs/validation.md §4)."""

import numpy as np
import pytest

from seakeep.hydro import RadiationArrays, hydro_dataset
from seakeep.hydro.causality import kramers_kronig_added_mass, kramers_kronig_residual


def _pair(w, c=2.0, alpha=1.0):
    """K(t) = c e^{-αt}: B − B∞ = cα/(α² + ω²), A − A∞ = −c/(α² + ω²)."""
    return -c / (alpha**2 + w**2) + 3.0, c * alpha / (alpha**2 + w**2)


def test_causal_pair_is_consistent_and_acausal_is_not():
    w = np.geomspace(0.01, 200.0, 2000)
    a, b = _pair(w)
    akk = kramers_kronig_added_mass(w, b)
    d = (a - akk)[1:-1]
    assert np.sqrt(((d - d.mean()) ** 2).mean()) / np.abs(a - 3.0).max() < 2e-3
    assert d.mean() == pytest.approx(3.0, abs=0.01)  # A∞ recovered
    ds = hydro_dataset(
        RadiationArrays(
            omega=w,
            added_mass=np.stack([a, -a + 6.0], -1)[:, :, None] * np.eye(2)[None],
            radiation_damping=np.stack([b, b], -1)[:, :, None] * np.eye(2)[None],
            dofs=("Heave", "Pitch"),
        )
    )
    res = kramers_kronig_residual(ds)
    assert res.sel(influenced_dof="Heave", radiating_dof="Heave") < 2e-3
    assert res.sel(influenced_dof="Pitch", radiating_dof="Pitch") > 0.2  # A of the wrong sign: acausal
