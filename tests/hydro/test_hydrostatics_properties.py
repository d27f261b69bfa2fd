"""Hydrostatics by properties: invariance under station spacing, the stiffness as the derivative
of the hydrostatic force and moment, the steady-waterline definition, frozen objects, file
round trip, the rigid-body mass matrix from kinetic energy, and the balance warnings."""

import dataclasses
import math
import warnings

import numpy as np
import pytest

from seakeep.errors import MassBalanceWarning, StabilityWarning
from seakeep.hydro import Hull, MassProperties, default_mass_properties, hydrostatics

RHO, G = 1025.0, 9.81


@pytest.mark.parametrize(
    "make",
    [
        lambda n: Hull.default(n_stations=n),
        lambda n: Hull.journee_wigley(1, n_stations=n),
    ],
)
def test_hydrostatics_invariant_under_station_spacing(make):
    ref = hydrostatics(make(161), mass_properties=None)
    for n in (21, 41, 81):
        hs = hydrostatics(make(n))
        # Simpson's rule converges as h^4: with 21 stations the hull is already within 1e-4
        assert hs.displacement_volume == pytest.approx(ref.displacement_volume, rel=1e-4)
        assert hs.waterplane_area == pytest.approx(ref.waterplane_area, rel=1e-4)
        assert hs.center_of_buoyancy[2] == pytest.approx(ref.center_of_buoyancy[2], rel=1e-4)
        np.testing.assert_allclose(
            hs.stiffness, ref.stiffness, rtol=0, atol=2e-4 * np.abs(ref.stiffness).max()
        )


def _force_and_moment(hull, mp, heave, pitch):
    """Hydrostatic + gravity heave force and pitch moment about the origin, at an attitude."""
    hs = hydrostatics(hull, rho=RHO, g=G, heave=heave, pitch=pitch)
    buoy = RHO * G * hs.displacement_volume
    xb = hs.center_of_buoyancy[0]
    xg_h, _, zg_h = mp.center_of_gravity
    xg = xg_h * math.cos(pitch) + zg_h * math.sin(pitch)  # G moves with the hull
    f3 = buoy - mp.mass * G
    m5 = -xb * buoy + xg * mp.mass * G  # moment about +y of vertical forces at x: -x F_z
    return f3, m5


@pytest.mark.parametrize("make", [lambda: Hull.default(), lambda: Hull.journee_wigley(3)])
def test_stiffness_is_minus_the_derivative_of_force_and_moment(make):
    """C_kj = -dF_k/d eta_j of the exact (nonlinear) hydrostatic force at the waterline."""
    hull = make()
    mp = MassProperties.from_displacement(hull, vcg=0.4 * hull.draft, rho=RHO)
    with warnings.catch_warnings():  # Wigley III is narrow: G at 0.4 T is above its metacentre
        warnings.simplefilter("ignore", StabilityWarning)
        c = hydrostatics(hull, rho=RHO, g=G, mass_properties=mp).stiffness
    dh, dp = 1e-6 * hull.draft, 1e-6
    f3p, m5p = _force_and_moment(hull, mp, dh, 0.0)
    f3m, m5m = _force_and_moment(hull, mp, -dh, 0.0)
    assert -(f3p - f3m) / (2 * dh) == pytest.approx(c[2, 2], rel=1e-4)
    assert -(m5p - m5m) / (2 * dh) == pytest.approx(c[4, 2], rel=1e-3, abs=1e-6 * c[2, 2] * hull.length)
    f3p, m5p = _force_and_moment(hull, mp, 0.0, dp)
    f3m, m5m = _force_and_moment(hull, mp, 0.0, -dp)
    assert -(f3p - f3m) / (2 * dp) == pytest.approx(c[2, 4], rel=1e-3, abs=1e-6 * c[2, 2] * hull.length)
    assert -(m5p - m5m) / (2 * dp) == pytest.approx(c[4, 4], rel=1e-4)


def test_uniform_waterline_elevation_equals_sinkage():
    hull = Hull.default()
    x = hull.x
    for d in (-0.01, 0.005):
        a = hydrostatics(hull, waterline=(x, np.full_like(x, d)))
        b = hydrostatics(hull, heave=-d)
        assert a.displacement_volume == pytest.approx(b.displacement_volume, rel=1e-14)
        assert a.waterplane_area == pytest.approx(b.waterplane_area, rel=1e-14)


def test_steady_waterline_definition_on_a_box():
    """The paper's (2.21): A_wp, V and z_B below the steady wave elevation along the ship."""
    L, B, T, n = 2.0, 0.5, 0.2, 101
    hull = Hull.prismatic(section="rectangle", beam=B, draft=T, length=L, n_stations=n, freeboard=0.2)
    x = hull.x
    zeta = 0.05 * (1 - (2 * x / L) ** 2)  # a bow-to-stern wave crest, quadratic: Simpson-exact
    hs = hydrostatics(hull, rho=RHO, g=G, waterline=(x, zeta))
    vol = B * (T * L + 0.05 * 2 / 3 * L)
    assert hs.displacement_volume == pytest.approx(vol, rel=1e-12)
    assert hs.waterplane_area == pytest.approx(B * L, rel=1e-12)  # wall-sided: the same A_wp
    # z_B = int (B/2)(zeta^2 - T^2) dx / V; int zeta^2 dx = 0.05^2 * 8L/15
    zb = 0.5 * B * (0.05**2 * 8 * L / 15 - T * T * L) / vol
    assert hs.center_of_buoyancy[2] == pytest.approx(zb, rel=1e-7)
    assert hs.stiffness[2, 2] == pytest.approx(RHO * G * B * L, rel=1e-12)


def test_flared_bow_gains_waterplane_under_a_bow_wave():
    hull = Hull.default()
    x = hull.x
    bow_wave = np.where(x > 0, 0.3 * hull.draft * np.sin(np.pi * np.clip(x / x.max(), 0, 1)), 0.0)
    calm = hydrostatics(hull)
    wave = hydrostatics(hull, waterline=(x, bow_wave))
    assert wave.waterplane_area > calm.waterplane_area
    assert wave.displacement_volume > calm.displacement_volume


def test_frozen_objects_and_no_mutation():
    hull = Hull.default()
    with pytest.raises(dataclasses.FrozenInstanceError):
        hull.name = "x"
    with pytest.raises(ValueError):
        hull.sections[3].y[0] = 1.0  # read-only arrays
    hs = hydrostatics(hull)
    with pytest.raises(ValueError):
        hs.stiffness[2, 2] = 0.0
    moved = hull.shifted(dx=1.0)
    assert moved.x[0] == pytest.approx(hull.x[0] + 1.0)
    assert hydrostatics(moved).displacement_volume == pytest.approx(hs.displacement_volume, rel=1e-14)
    assert hull.x[0] == Hull.default().x[0]  # the original is unchanged


def test_hull_file_round_trip(tmp_path):
    hull = Hull.default()
    path = tmp_path / "default.toml"
    hull.to_file(path)
    back = Hull.from_file(path)
    assert back.name == hull.name and len(back.sections) == len(hull.sections)
    for a, b in zip(hull.sections, back.sections):
        assert a.x == b.x and a.deck == b.deck
        np.testing.assert_array_equal(a.y, b.y)
        np.testing.assert_array_equal(a.z, b.z)


def test_hull_file_units_direction_and_baseline(tmp_path):
    """A box given in mm, x positive aft, z from the baseline, is the same box."""
    L, B, T = 2000.0, 400.0, 150.0  # mm
    stations = "\n".join(
        f"[[station]]\nx = {x}\npoints = [[0.0, 0.0], [{B / 2}, 0.0], [{B / 2}, {2 * T}]]\n"
        for x in np.linspace(-L / 2, L / 2, 5)
    )
    path = tmp_path / "box.toml"
    path.write_text(
        'format = "seakeep-hull"\nversion = 1\n[hull]\nname = "box"\nunits = "mm"\n'
        f'x_positive = "aft"\nz_reference = "baseline"\ndraft = {T}\ntransom = true\n' + stations
    )
    hull = Hull.from_file(path)
    ref = Hull.prismatic(section="rectangle", beam=B / 1000, draft=T / 1000, length=L / 1000)
    assert hull.length == pytest.approx(ref.length) and hull.draft == pytest.approx(ref.draft)
    assert hydrostatics(hull).displacement_volume == pytest.approx(
        hydrostatics(ref).displacement_volume, rel=1e-12
    )


def test_mass_matrix_from_kinetic_energy():
    """1/2 nu^T M nu equals 1/2 m |v_G|^2 + 1/2 w^T I_G w for any twist nu = (v, w) at the origin."""
    rng = np.random.default_rng(7)
    inertia = np.array([[2.0, 0.1, 0.0], [0.1, 5.0, 0.2], [0.0, 0.2, 6.0]])
    mp = MassProperties(mass=3.0, center_of_gravity=(0.2, -0.1, 0.4), inertia=inertia)
    m6 = mp.mass_matrix
    np.testing.assert_allclose(m6, m6.T, atol=1e-14)
    for _ in range(5):
        v, w = rng.normal(size=3), rng.normal(size=3)
        vg = v + np.cross(w, mp.center_of_gravity)
        energy = 0.5 * mp.mass * vg @ vg + 0.5 * w @ inertia @ w
        nu = np.concatenate([v, w])
        assert 0.5 * nu @ m6 @ nu == pytest.approx(energy, rel=1e-12)


def test_default_mass_properties_float_the_default_vessel_without_warning():
    mp = default_mass_properties()
    hs = hydrostatics(Hull.default(), mass_properties=mp)  # pytest turns SeakeepWarnings into errors
    assert mp.mass == pytest.approx(RHO * hs.displacement_volume)
    assert hs.gm_t > 0 and hs.gm_l > 0


def test_mass_and_trim_imbalance_warn_with_their_threshold():
    hull = Hull.default()
    mp = default_mass_properties()
    heavy = MassProperties(
        mass=1.05 * mp.mass, center_of_gravity=mp.center_of_gravity, radii_of_gyration=mp.radii_of_gyration
    )
    with pytest.warns(MassBalanceWarning, match=r"differ by 5\.00 % \(threshold 1 %\)"):
        hydrostatics(hull, mass_properties=heavy)
    aft = MassProperties(
        mass=mp.mass,
        center_of_gravity=(-0.05, 0.0, mp.center_of_gravity[2]),
        radii_of_gyration=mp.radii_of_gyration,
    )
    with pytest.warns(MassBalanceWarning, match=r"threshold 0\.5 %"):
        hs = hydrostatics(hull, mass_properties=aft)
    # an aft G gives the yaw-roll term of an unbalanced body, m g x_G
    assert hs.stiffness[3, 5] == pytest.approx(-0.05 * mp.mass * G, rel=1e-9)
