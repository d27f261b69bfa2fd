"""STF at speed from zero-speed kernels: the exact factorisation and the model built on it.

Oracles: the STF operator of seakeep.hydro.strip (the factorisation must reproduce it to
round-off, transom terms included), the model's own limits (its static stiffness is the A∞ one,
its response above the fade is STF's), and the refusal of data it cannot use.
"""

import math

import numpy as np
import pytest

from seakeep.errors import InputError
from seakeep.hydro import Hull, solve
from seakeep.hydro.strip import speed_coupling
from seakeep.retardation import stf_at_speed, strip_speed_model
from seakeep.retardation.speed import FADE

DOFS = ("Sway", "Heave", "Roll", "Pitch", "Yaw")


@pytest.fixture(scope="module")
def model_hull():
    hull = Hull.default()  # the seed's 2 m model
    u = 0.57 * math.sqrt(9.81 * hull.length)
    w = np.geomspace(0.3, 6.0, 40) * math.sqrt(9.81 / hull.length)
    rest = solve(hull, forward_speed=0.0, omega=w, theory="stf", dofs=DOFS, keep_sections=True)
    return hull, u, w, rest


def test_stf_at_speed_is_the_zero_speed_impedance_between_speed_operators(model_hull):
    """T = −(iω + UQ) 𝓜⁰ (iω + UL) − U 𝓔 (iω + UL) is STF, all 25 entries, transom terms in."""
    hull, u, w, rest = model_hull
    ref = solve(hull, forward_speed=u, omega=w, theory="stf", dofs=DOFS)
    a, b = stf_at_speed(rest, forward_speed=u)
    for got, want in ((a, ref["added_mass"].values), (b, ref["radiation_damping"].values)):
        assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()
    # the transom matters: without its term the heave-pitch damping is off by much more
    assert (
        np.abs(b[:, 1, 3] - ref["radiation_damping"].values[:, 1, 3]).max() < 1e-9 * np.abs(b[:, 1, 3]).max()
    )


def test_speed_model_is_stf_above_the_fade_and_statically_the_infinite_frequency_one(model_hull):
    """Heave and pitch: the model's impedance −ω²A + iωB against STF's at speed, entry by entry
    relative to its own value, is within 0.25 ω₁/ω from 2 ω₁ up — the fade's error (FADE ω₁ on
    the U² terms) falling like 1/ω, 1 % at 10 ω₁; its static stiffness, C∞ − C A⁻¹ E, is
    C∞ = U²(Q A∞⁰ + 𝓔∞) L (the memory adds none at ω = 0); B∞ is U(A∞⁰L + QA∞⁰ + 𝓔∞); the
    memory is stable."""
    hull, u, w, rest = model_hull
    hp = rest.sel(influenced_dof=["Heave", "Pitch"], radiating_dof=["Heave", "Pitch"])
    model = strip_speed_model(hp, forward_speed=u, tol=0.9999, max_order=40)
    a_ref, b_ref = stf_at_speed(hp, forward_speed=u)
    a_m, b_m = model.frequency_response(w)
    ww = w[:, None, None]
    z_ref, z_m = -(ww**2) * a_ref + 1j * ww * b_ref, -(ww**2) * a_m + 1j * ww * b_m
    err = np.abs(z_m - z_ref) / np.abs(z_ref)
    above = w >= 2 * w[0]
    assert np.all(err[above] <= 0.25 * (w[0] / w[above])[:, None, None]), err[above].max(axis=(1, 2))
    assert err[0].max() > 0.05  # at ω₁ the fade shows: the check above is not vacuous
    mem = model.memory
    static_memory = -mem.C @ np.linalg.solve(mem.A, mem.E)
    assert np.abs(static_memory).max() < 1e-9 * np.abs(model.stiffness_inf).max()
    lm, qm = speed_coupling(("Heave", "Pitch"))
    ends = model.damping_inf / u - (model.added_mass_inf @ lm + qm @ model.added_mass_inf)  # 𝓔∞
    np.testing.assert_allclose(
        model.stiffness_inf,
        u * u * (qm @ model.added_mass_inf + ends) @ lm,
        atol=1e-9 * np.abs(model.stiffness_inf).max(),
    )
    assert ends[0, 0] > 0  # the transom's heave added mass at infinite frequency
    assert np.linalg.eigvals(mem.A).real.max() < 0
    assert 0 < FADE < 1


def test_speed_model_refuses_what_it_cannot_use(model_hull):
    hull, u, w, rest = model_hull
    with pytest.raises(InputError, match="at rest"):
        strip_speed_model(solve(hull, forward_speed=u, omega=w, theory="stf", dofs=DOFS), forward_speed=u)
    with pytest.raises(InputError, match="keep_sections"):
        strip_speed_model(solve(hull, forward_speed=0.0, omega=w, theory="stf", dofs=DOFS), forward_speed=u)
    with pytest.raises(InputError, match="Heave"):
        speed_coupling(("Pitch",))
    with pytest.raises(InputError, match="Sway"):
        speed_coupling(("Heave", "Yaw"))
