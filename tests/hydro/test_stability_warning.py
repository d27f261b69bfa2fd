"""A negative metacentric height warns (StabilityWarning), where GM is computed, with its value.

Oracle: Journée's Wigley III, 2y/B = (1 − ζ²)(1 − ξ²)(1 + 0.2ξ²), separable, so z_B = −3T/8 and
BM_T = (2/3) ∫ b³ dx / ∇ with b = (B/2)(1 − ξ²)(1 + 0.2ξ²), ∇ = B (L/2) T I₁ (2/3): closed forms
from exact polynomial integrals.
"""

import warnings

import pytest
from numpy.polynomial import polynomial as P

from seakeep.errors import SeakeepWarning, StabilityWarning
from seakeep.hydro import Hull, MassProperties, hydrostatics

L, B, T = 3.0, 0.3, 0.1875


def _integral(coefficients) -> float:
    """∫ over [−1, 1] of the polynomial in ξ with these coefficients (lowest first)."""
    anti = P.polyint(coefficients)
    return float(P.polyval(1.0, anti) - P.polyval(-1.0, anti))


def closed_form_gm_t(zg: float) -> float:
    shape = P.polymul([1, 0, -1], [1, 0, 0.2])  # (1 - ξ²)(1 + 0.2 ξ²)
    volume = B * L / 2 * T * _integral(shape) * 2 / 3
    inertia = 2 / 3 * (B / 2) ** 3 * L / 2 * _integral(P.polypow(shape, 3))
    return -3 * T / 8 + inertia / volume - zg


@pytest.fixture(scope="module")
def hull():
    return Hull.journee_wigley(3)


def test_a_negative_gm_t_warns_with_its_value_and_the_fix(hull):
    mp = MassProperties.from_displacement(hull, vcg=0.05)
    with pytest.warns(
        StabilityWarning, match=r"GM_T = -0\.078 m < 0 \(threshold 0\).*unstable in roll"
    ) as rec:
        hs = hydrostatics(hull, mass_properties=mp)
    assert len(rec) == 1  # GM_L is positive: no warning for it
    assert hs.gm_t == pytest.approx(closed_form_gm_t(0.05), rel=2e-3)
    assert f"{hs.gm_t:.3g}" in str(rec[0].message) and "lower the centre of gravity (vcg) below z" in str(
        rec[0].message
    )
    assert issubclass(StabilityWarning, SeakeepWarning)


def test_both_metacentric_heights_negative_warn_twice(hull):
    mp = MassProperties.from_displacement(hull, vcg=5.0)  # G above the longitudinal metacentre too
    with pytest.warns(StabilityWarning) as rec:
        hs = hydrostatics(hull, mass_properties=mp)
    assert hs.gm_t < 0 and hs.gm_l < 0
    assert [str(w.message).split(" = ")[0] for w in rec] == ["GM_T", "GM_L"]
    assert "unstable in pitch and would trim over" in str(rec[1].message)


def test_a_positive_gm_does_not_warn(hull):
    zg = -0.05
    mp = MassProperties.from_displacement(hull, vcg=zg)
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        hs = hydrostatics(hull, mass_properties=mp)
    assert hs.gm_t == pytest.approx(closed_form_gm_t(zg), rel=2e-3) and hs.gm_t > 0
    assert not [w for w in rec if issubclass(w.category, StabilityWarning)]
