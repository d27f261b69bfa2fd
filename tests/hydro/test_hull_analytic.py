"""Hull geometry and hydrostatics against closed forms and published particulars.

Tolerances come from the discretisation, stated per test: a section contour is a polyline
(the trapezoidal rule in z, relative area error h^2/4 for the Wigley parabola with spacing h in
zeta), integrals along the hull use Simpson's rule (exact for cubics).
"""

import math

import numpy as np
import pytest

from seakeep.errors import StabilityWarning
from seakeep.hydro import Hull, MassProperties, hydrostatics

RHO, G = 1025.0, 9.81


# ----------------------------------------------------------------------------- Wigley
@pytest.fixture(scope="module")
def wigley():
    L, B, T, n = 2.5, 0.25, 0.15625, 201
    return Hull.wigley(length=L, beam=B, draft=T, n_points=n, n_stations=41), (L, B, T, 1.0 / (n - 1))


def test_wigley_volume_waterplane_and_centres(wigley):
    hull, (L, B, T, h) = wigley
    hs = hydrostatics(hull, rho=RHO, g=G)
    poly = h * h / 4  # polyline (trapezoid) relative area error of the parabola in zeta
    assert hs.displacement_volume == pytest.approx(4 / 9 * L * B * T, rel=1.01 * poly)
    assert hs.displacement_volume < 4 / 9 * L * B * T  # an inscribed polyline loses area
    assert hs.waterplane_area == pytest.approx(2 / 3 * L * B, rel=1e-12)  # b(x) quadratic: Simpson exact
    assert hs.center_of_buoyancy[0] == pytest.approx(0.0, abs=1e-12 * L)
    assert hs.center_of_buoyancy[2] == pytest.approx(-3 / 8 * T, rel=2 * poly)
    assert hull.block_coefficient == pytest.approx(4 / 9, rel=1.01 * poly)


def test_wigley_restoring_closed_forms(wigley):
    hull, (L, B, T, h) = wigley
    vol = 4 / 9 * L * B * T
    zg = 0.3 * T
    mp = MassProperties.from_displacement(hull, vcg=zg, rho=RHO)
    with pytest.warns(StabilityWarning, match=r"GM_T = -0\.0712 m < 0"):  # G above the metacentre
        hs = hydrostatics(hull, rho=RHO, g=G, mass_properties=mp)
    c = hs.stiffness
    rg = RHO * G
    poly = h * h / 4
    ixx = L**3 * B / 30  # int x^2 dA, dA = B (1 - xi^2) dx
    iyy = 4 * L * B**3 / 105  # int y^2 dA = int (2/3) b^3 dx
    zb = -3 / 8 * T
    assert c[2, 2] == pytest.approx(rg * 2 / 3 * L * B, rel=1e-12)
    assert c[2, 4] == pytest.approx(0.0, abs=1e-9 * c[2, 2] * L)
    assert c[4, 4] == pytest.approx(rg * ixx + rg * vol * zb - mp.mass * G * zg, rel=1e-5 + 2 * poly)
    assert c[3, 3] == pytest.approx(rg * iyy + rg * vol * zb - mp.mass * G * zg, rel=1e-4)
    assert hs.bm_t == pytest.approx(iyy / vol, rel=1e-4)
    assert hs.gm_t == pytest.approx(zb + iyy / vol - zg, rel=1e-4)
    # only the heave-pitch and diagonal roll/pitch terms are non-zero for a balanced symmetric hull
    mask = np.zeros((6, 6), bool)
    mask[2, 2] = mask[3, 3] = mask[4, 4] = mask[2, 4] = mask[4, 2] = True
    assert np.all(np.abs(c[~mask]) <= 1e-9 * c[2, 2] * L)
    np.testing.assert_allclose(c, c.T, atol=1e-9 * c[2, 2] * L)


# ----------------------------------------------------------------------------- box and prismatic
def test_box_closed_forms_are_exact():
    L, B, T, zg = 4.0, 1.2, 0.5, 0.1
    hull = Hull.prismatic(section="rectangle", beam=B, draft=T, length=L)
    mp = MassProperties(mass=RHO * L * B * T, center_of_gravity=(0, 0, zg), radii_of_gyration=(0.4, 1.0, 1.0))
    with pytest.warns(StabilityWarning, match=r"GM_T = -0\.11 m < 0"):  # B^2/12T - T/2 - z_G = -0.11 m
        hs = hydrostatics(hull, rho=RHO, g=G, mass_properties=mp)
    rg = RHO * G
    vol = L * B * T
    assert hs.displacement_volume == pytest.approx(vol, rel=1e-14)
    assert hs.waterplane_area == pytest.approx(L * B, rel=1e-14)
    np.testing.assert_allclose(hs.center_of_buoyancy, [0, 0, -T / 2], atol=1e-14)
    assert hs.stiffness[2, 2] == pytest.approx(rg * L * B, rel=1e-14)
    assert hs.stiffness[3, 3] == pytest.approx(
        rg * L * B**3 / 12 - rg * vol * T / 2 - mp.mass * G * zg, rel=1e-12
    )
    assert hs.stiffness[4, 4] == pytest.approx(
        rg * B * L**3 / 12 - rg * vol * T / 2 - mp.mass * G * zg, rel=1e-12
    )
    assert hs.gm_t == pytest.approx(-T / 2 + B**2 / (12 * T) - zg, rel=1e-12)
    assert hs.gm_l == pytest.approx(-T / 2 + L**2 / (12 * T) - zg, rel=1e-12)
    # C44 = rho g V GM_T when the mass equals the displacement
    assert hs.stiffness[3, 3] == pytest.approx(rg * vol * hs.gm_t, rel=1e-12)


def test_semicircle_prismatic_is_the_inscribed_polygon():
    R, L, n = 0.5, 3.0, 65
    hull = Hull.prismatic(section="semicircle", beam=2 * R, draft=R, length=L, n_points=n)
    hs = hydrostatics(hull)
    sides = 4 * (n - 1)  # sides of the inscribed polygon over the full circle
    exact_polygon = 0.5 * sides * R * R * math.sin(2 * math.pi / sides) / 2 * L
    assert hs.displacement_volume == pytest.approx(exact_polygon, rel=1e-12)
    assert hs.displacement_volume == pytest.approx(
        math.pi * R * R / 2 * L, rel=(2 * math.pi / sides) ** 2 / 6 * 1.01
    )
    assert hs.waterplane_area == pytest.approx(2 * R * L, rel=1e-14)


@pytest.mark.parametrize("h0, sigma", [(1.0, math.pi / 4), (1.5, 0.8), (0.8, 0.7), (2.0, 0.9)])
def test_lewis_section_has_its_beam_draft_and_area(h0, sigma):
    T = 0.4
    B = 2 * h0 * T
    hull = Hull.prismatic(section="lewis", beam=B, draft=T, length=1.0, sigma=sigma, n_points=801)
    assert hull.beam == pytest.approx(B, rel=1e-12)
    assert hull.draft == pytest.approx(T, rel=1e-12)
    area = hydrostatics(hull).displacement_volume  # per metre
    assert area == pytest.approx(sigma * B * T, rel=1e-5)


def test_lewis_semicircle_coefficients():
    from seakeep.hydro.geometry.forms import lewis_coefficients

    m, a1, a3 = lewis_coefficients(beam=2.0, draft=1.0, sigma=math.pi / 4)
    assert (m, a1, a3) == pytest.approx((1.0, 0.0, 0.0), abs=1e-14)


def test_flat_plate_has_no_volume_or_waterplane():
    hull = Hull.flat_plate(length=2.0, draft=0.3)
    hs = hydrostatics(hull)
    assert hs.displacement_volume == 0.0 and hs.waterplane_area == 0.0
    assert hs.center_of_buoyancy is None and hs.bm_t is None
    np.testing.assert_array_equal(hs.stiffness, np.zeros((6, 6)))
    assert not hull.transom


# ----------------------------------------------------------------------------- published particulars
@pytest.mark.parametrize("n, volume", [(1, 0.0946), (2, 0.1892), (3, 0.0780), (4, 0.1560)])
def test_journee_wigley_displacements(n, volume):
    """Journée (1992), report 909, Table 1: displacement volumes to 4 significant figures."""
    hull = Hull.journee_wigley(n)
    assert hull.length == 3.0 and hull.draft == 0.1875
    # published to 4 digits: half a unit in the last digit, plus the polyline error (41 points)
    assert hydrostatics(hull).displacement_volume == pytest.approx(volume, abs=0.5e-4 + 2e-4 * volume)


def test_default_vessel_matches_seed_table_1():
    """Faltinsen & Zhao (1991) Table 1 (Keuning's model): L 2.00 m, B 0.25 m, T 0.0624 m, C_B 0.396."""
    hull = Hull.default()
    p = hull.particulars
    for key, value in (("length", 2.00), ("beam", 0.25), ("draft", 0.0624), ("block_coefficient", 0.396)):
        assert p[key] == pytest.approx(value, rel=0.01), key
    assert hull.transom and p["transom_area"] > 0
    # the origin is above the centre of buoyancy
    assert hydrostatics(hull).center_of_buoyancy[0] == pytest.approx(0.0, abs=1e-12)


def test_default_vessel_is_flared_forward_and_wall_sided_aft():
    hull = Hull.default()
    T = hull.draft

    def breadth_at(section, z):
        return float(np.interp(z, section.z, section.y))

    fwd = [s for s in hull.sections if 0.3 < s.x < 0.9]
    aft = hull.sections[:5]
    for s in fwd:  # breadth grows above the waterline: not wall-sided
        assert breadth_at(s, 0.5 * T) > breadth_at(s, 0.0) * 1.1
    for s in aft:  # vertical side at the waterline
        assert breadth_at(s, 0.5 * T) == pytest.approx(breadth_at(s, 0.0), rel=1e-12)


def test_default_vessel_froude_scaling():
    s = 20.0
    model, ship = Hull.default(), Hull.default(scale=s)
    assert ship.length == pytest.approx(40.0)
    assert hydrostatics(ship).displacement_volume == pytest.approx(
        hydrostatics(model).displacement_volume * s**3, rel=1e-12
    )
    assert ship.block_coefficient == pytest.approx(model.block_coefficient, rel=1e-12)
