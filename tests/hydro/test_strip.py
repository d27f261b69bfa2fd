"""Strip theories: the STF table with transom terms, the no-transom speed structure, zero-speed
symmetry, long-wave limits of excitation and RAOs, and heading symmetry."""

import math

import numpy as np
import pytest
from scipy.integrate import simpson

from seakeep.hydro import Hull, default_mass_properties, hydrostatics, rao, solve
from seakeep.hydro.section2d.solver import solve_sections
from seakeep.hydro.strip import DOFS, strip_radiation

RHO, G = 1025.0, 9.81


@pytest.fixture(scope="module")
def default_sections():
    hull = Hull.default(n_stations=21)
    wet = hull.calm
    x = wet.x
    w = np.linspace(2.0, 20.0, 7)
    sol = solve_sections([(s.y, s.z) for s in wet.sections], w, n_panels=16)
    return x, w, sol


def _stf_table(x, w, sol, u):
    """STF (1970) eqs. (7)-(14), with transom terms, coded from the published formulas (frame:
    x forward, y port, z up, pitch bow down; x_A the aft end, a^A, b^A its section values)."""
    ia = 0  # the aftmost station (the transom)
    xa = x[ia]
    out = {}
    for (k, j), (pk, pj) in {
        ("Heave", "Heave"): (1, 1),
        ("Sway", "Sway"): (0, 0),
        ("Sway", "Roll"): (0, 2),
        ("Roll", "Sway"): (2, 0),
        ("Roll", "Roll"): (2, 2),
    }.items():
        a = sol.added_mass[:, :, pk, pj].T  # (W, S)
        b = sol.damping[:, :, pk, pj].T
        a0, b0 = simpson(a, x=x, axis=-1), simpson(b, x=x, axis=-1)
        xa0, xb0 = simpson(x * a, x=x, axis=-1), simpson(x * b, x=x, axis=-1)
        x2a, x2b = simpson(x * x * a, x=x, axis=-1), simpson(x * x * b, x=x, axis=-1)
        aa, ba = a[:, ia], b[:, ia]
        r = u / w**2
        out[(k, j)] = (a0 - r * ba, b0 + u * aa)
        if (k, j) == ("Heave", "Heave"):
            out[("Heave", "Pitch")] = (
                -xa0 - r * b0 + r * xa * ba - r * u * aa,
                -xb0 + u * a0 - u * xa * aa - r * u * ba,
            )
            out[("Pitch", "Heave")] = (-xa0 + r * b0 + r * xa * ba, -xb0 - u * a0 - u * xa * aa)
            out[("Pitch", "Pitch")] = (
                x2a + r * u * a0 - r * xa**2 * ba + r * u * xa * aa,
                x2b + r * u * b0 + u * xa**2 * aa + r * u * xa * ba,
            )
        if (k, j) == ("Sway", "Sway"):
            out[("Sway", "Yaw")] = (
                xa0 + r * b0 - r * xa * ba + r * u * aa,
                xb0 - u * a0 + u * xa * aa + r * u * ba,
            )
            out[("Yaw", "Sway")] = (xa0 - r * b0 - r * xa * ba, xb0 + u * a0 + u * xa * aa)
            out[("Yaw", "Yaw")] = (
                x2a + r * u * a0 - r * xa**2 * ba + r * u * xa * aa,
                x2b + r * u * b0 + u * xa**2 * aa + r * u * xa * ba,
            )
        if (k, j) == ("Roll", "Sway"):  # A46 uses the 2D a42 (roll force of sway motion) ...
            out[("Roll", "Yaw")] = (
                xa0 + r * b0 - r * xa * ba + r * u * aa,
                xb0 - u * a0 + u * xa * aa + r * u * ba,
            )
        if (k, j) == ("Sway", "Roll"):  # ... and A64 the 2D a24 (STF write a24 for both: a24 = a42)
            out[("Yaw", "Roll")] = (xa0 - r * b0 - r * xa * ba, xb0 + u * a0 + u * xa * aa)
    return out


@pytest.mark.parametrize("u", [0.0, 2.5])
def test_stf_reproduces_the_published_table_with_transom_terms(default_sections, u):
    x, w, sol = default_sections
    res = strip_radiation(x, sol, w, forward_speed=u, theory="stf")
    table = _stf_table(x, w, sol, u)
    for (k, j), (a_ref, b_ref) in table.items():
        ik, ij = DOFS.index(k), DOFS.index(j)
        scale_a = np.abs(res.added_mass[:, ik, ik] * res.added_mass[:, ij, ij]) ** 0.5
        scale_b = np.abs(res.damping[:, ik, ik] * res.damping[:, ij, ij]) ** 0.5
        np.testing.assert_allclose(
            res.added_mass[:, ik, ij], a_ref, rtol=1e-9, atol=1e-12 * scale_a.max(), err_msg=f"A{k}{j}"
        )
        np.testing.assert_allclose(
            res.damping[:, ik, ij], b_ref, rtol=1e-9, atol=1e-12 * scale_b.max(), err_msg=f"B{k}{j}"
        )


def test_ordinary_strip_method_has_no_speed_terms_on_the_damping_part(default_sections):
    x, w, sol = default_sections
    u = 2.5
    stf = strip_radiation(x, sol, w, forward_speed=u, theory="stf")
    osm = strip_radiation(x, sol, w, forward_speed=u, theory="strip")
    a = sol.added_mass[:, :, 1, 1].T
    b = sol.damping[:, :, 1, 1].T
    h = DOFS.index("Heave")
    np.testing.assert_allclose(osm.added_mass[:, h, h], simpson(a, x=x, axis=-1), rtol=1e-10)
    np.testing.assert_allclose(osm.damping[:, h, h], simpson(b, x=x, axis=-1) + u * a[:, 0], rtol=1e-10)
    np.testing.assert_allclose(osm.damping[:, h, h], stf.damping[:, h, h], rtol=1e-10)
    zero = [strip_radiation(x, sol, w, forward_speed=0.0, theory=t) for t in ("stf", "strip")]
    np.testing.assert_allclose(zero[0].added_mass, zero[1].added_mass, rtol=1e-10, atol=1e-9)


def test_without_transom_b35_and_b53_tend_to_plus_minus_u_a33():
    """No transom: B35 = −∫x b33 + U A33⁰ and B53 = −∫x b33 − U A33⁰; at high frequency b33 → 0."""
    hull = Hull.wigley(length=2.0, beam=0.2, draft=0.125, n_stations=21)
    u = 2.0
    w = np.array([25.0, 30.0])
    ds = solve(hull, forward_speed=u, omega=w, n_panels=16)
    a33 = ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    b35 = ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Pitch").values
    b53 = ds.radiation_damping.sel(influenced_dof="Pitch", radiating_dof="Heave").values
    np.testing.assert_allclose(b35, u * a33, rtol=1e-9)  # fore-aft symmetric hull: ∫x b33 = 0
    np.testing.assert_allclose(b53, -u * a33, rtol=1e-9)
    assert not hull.transom


def test_zero_speed_matrices_are_symmetric():
    """At U = 0, A and B are symmetric: exactly in the vertical plane (one 2D potential per
    section), and to the 2D solver's sway-roll reciprocity (2 % of sqrt(A_ii A_jj), see
    test_section2d) where roll couples."""
    ds = solve(Hull.default(n_stations=21), forward_speed=0.0, omega=np.linspace(2, 20, 5), n_panels=16)
    for v in ("added_mass", "radiation_damping"):
        m = ds[v].values
        hp = ds[v].sel(influenced_dof=["Heave", "Pitch"], radiating_dof=["Heave", "Pitch"]).values
        np.testing.assert_allclose(hp, np.swapaxes(hp, 1, 2), rtol=1e-12, atol=1e-12 * np.abs(hp).max())
        d = np.abs(np.diagonal(m, axis1=1, axis2=2))
        scale = np.sqrt(d[:, :, None] * d[:, None, :])
        assert np.all(np.abs(m - np.swapaxes(m, 1, 2)) <= 0.02 * scale + 1e-12 * np.abs(m).max())


@pytest.mark.parametrize(
    "make",
    [
        lambda n: Hull.wigley(length=2.0, beam=0.2, draft=0.125, n_stations=n),
        lambda n: Hull.default(n_stations=n),
    ],
    ids=["wigley", "default (transom)"],
)
def test_sectional_distributions_integrate_to_the_totals(make):
    """The sectional distributions are the local pressure force per metre, w(iωH − U dH/dx); they
    integrate to the totals, transom terms included. The x-derivative is a second-order
    difference inside and one-sided at the ends (first order there, at a transom), so the
    mismatch falls at least 1.8x when the stations double, and is below 1 % of each matrix's
    largest entry with 41 stations."""
    err = []
    for n in (21, 41):
        ds = solve(make(n), forward_speed=1.5, omega=np.linspace(3, 15, 4), keep_sections=True, n_panels=16)
        e = 0.0
        for total, sec in (
            ("added_mass", "section_added_mass"),
            ("radiation_damping", "section_radiation_damping"),
        ):
            integ = simpson(ds[sec].values, x=ds["x"].values, axis=0)
            ref = ds[total].values
            e = max(e, np.abs(integ - ref).max() / np.abs(ref).max())
        err.append(e)
    assert ds[sec].dims == ("x", "omega", "influenced_dof", "radiating_dof")
    assert err[1] < 0.01 and (err[1] < err[0] / 1.8 or err[1] < 1e-9), err


@pytest.fixture(scope="module")
def head_sea_default():
    hull = Hull.default(n_stations=21)
    w0 = np.geomspace(0.05, 8.0, 24)
    u = 0.57 * math.sqrt(G * hull.length)
    out = {}
    for speed in (0.0, u):
        out[speed] = solve(
            hull,
            forward_speed=speed,
            omega=np.geomspace(0.05, 30.0, 40),
            wave_omega=w0,
            wave_direction=[math.pi, 0.75 * math.pi, 0.5 * math.pi, 0.25 * math.pi],
            n_panels=16,
        )
    return hull, out


def test_long_wave_excitation_is_the_hydrostatic_force_of_the_tilted_surface(head_sea_default):
    """λ → ∞: F → C (1, −ik) in heave and pitch (the wave lifts and tilts the hull statically),
    the diffraction part vanishing. At U = 0 to 0.1 % at λ/L ≈ 10⁴; with speed the diffraction's
    speed terms (∝ U ω ln ω, through the 2D heave potential's logarithm) die out more slowly:
    there the error must fall as ω → 0 at least like ω^0.7 (ω ln ω over the band) — it is 0.3 %
    in heave and 14 % of the small pitch moment C53 at λ/L ≈ 10⁴."""
    hull, data = head_sea_default
    for speed, ds in data.items():
        c = ds.hydrostatic_stiffness.sel(
            influenced_dof=["Heave", "Pitch"], radiating_dof=["Heave", "Pitch"]
        ).values
        sub = ds.sel(wave_direction=math.pi, wave_omega=ds.wave_omega[:4])
        k = sub.wave_omega.values**2 / G
        ref = c @ np.array([np.ones_like(k), -1j * k])
        f = sub.excitation_force.sel(influenced_dof=["Heave", "Pitch"]).values.T
        err = np.abs(f - ref) / np.abs(ref)
        if speed == 0.0:
            assert np.all(err[:, :3] < 1e-3), err
        else:
            ratio = sub.wave_omega.values[3] / sub.wave_omega.values[0]
            assert np.all(np.diff(err, axis=1) > 0) and np.all(err[:, 0] < err[:, 3] / ratio**0.7), err


def test_long_wave_raos_follow_the_wave(head_sea_default):
    """Heave RAO → 1 and pitch RAO → the wave slope −ik in long head waves. The slender-body
    Froude–Krylov moment lacks the horizontal-pressure term that a free surge would balance,
    so pitch differs from the slope by the ratio of G's lever to the metacentric radius,
    (z_G − z_B)/BM_L; the tolerance is 1.5 times that ratio. With speed the limit is approached
    as the excitation's (previous test): within 2 % at λ/L ≈ 4000."""
    hull, data = head_sea_default
    mp = default_mass_properties()
    hs = hydrostatics(hull, mass_properties=mp)
    lever = (mp.center_of_gravity[2] - hs.center_of_buoyancy[2]) / hs.bm_l
    for speed, ds in data.items():
        w0 = ds.wave_omega.values[2:5]
        r = rao(ds, mp, wave_omega=w0, wave_direction=math.pi)
        k = w0**2 / G
        tol = 2e-3 if speed == 0.0 else 2e-2
        np.testing.assert_allclose(r.sel(dof="Heave").values[:, 0], 1.0, atol=tol)
        np.testing.assert_allclose(r.sel(dof="Pitch").values[:, 0] / (-1j * k), 1.0, atol=1.5 * lever + tol)
        assert r.dims == ("wave_omega", "wave_direction", "dof")


def test_port_and_starboard_headings_mirror_each_other(head_sea_default):
    """β and −β: vertical-plane forces equal, lateral (sway, roll, yaw) forces opposite."""
    hull = Hull.default(n_stations=21)
    ds = solve(
        hull,
        forward_speed=2.0,
        omega=np.linspace(1, 30, 8),
        wave_omega=np.linspace(1, 8, 5),
        wave_direction=[0.75 * math.pi, -0.75 * math.pi],
        n_panels=16,
    )
    f = ds.excitation_force.values
    for i, d in enumerate(ds.influenced_dof.values):
        sign = 1 if d in ("Heave", "Pitch") else -1
        np.testing.assert_allclose(f[:, 1, i], sign * f[:, 0, i], rtol=1e-9, atol=1e-12 * np.abs(f).max())


@pytest.mark.parametrize("dof, m", [("Heave", 1), ("Sway", 0)])
def test_beam_sea_section_loads_satisfy_haskind(dof, m):
    """2D, zero speed, beam seas: a symmetric section's exciting force per metre of wave is
    |X_j| = ρ g A_j / K (Haskind–Newman in 2D; A_j the radiated wave amplitude per unit motion),
    independently of how it splits into Froude–Krylov and diffraction."""
    r = 0.5
    hull = Hull.prismatic(section="semicircle", beam=2 * r, draft=r, length=1.0, n_stations=3, n_points=200)
    w0 = np.sqrt(np.array([0.2, 0.5, 1.0, 2.0]) * G / r)
    ds = solve(
        hull,
        forward_speed=0.0,
        omega=w0,
        wave_omega=w0,
        wave_direction=[math.pi / 2],
        keep_sections=True,
        n_panels=48,
    )
    f = (
        (ds.section_Froude_Krylov_force + ds.section_diffraction_force)
        .sel(influenced_dof=dof)
        .values[1, :, 0]
    )
    sol = solve_sections([(s.y, s.z) for s in hull.calm.sections[1:2]], w0, n_panels=48)
    k = w0**2 / G
    np.testing.assert_allclose(np.abs(f), RHO * G * sol.wave_amplitude_ratio[0, :, m] / k, rtol=0.01)


def test_point_motion_and_acceleration_follow_rigid_body_kinematics(head_sea_default):
    """z_p = η3 + y η4 − x η5 (pitch bow down lowers the bow), a_p = −ω_e² z_p."""
    from seakeep.hydro import point_acceleration, point_motion

    _, data = head_sea_default
    ds = list(data.values())[1]
    r = rao(ds, default_mass_properties(), wave_direction=0.75 * math.pi)
    bow = (0.9, 0.1, 0.0)
    z = point_motion(r, bow)
    np.testing.assert_allclose(z, r.sel(dof="Heave") + 0.1 * r.sel(dof="Roll") - 0.9 * r.sel(dof="Pitch"))
    np.testing.assert_allclose(point_motion(r, (0, 0, 0)), r.sel(dof="Heave"))
    a = point_acceleration(r, bow)
    np.testing.assert_allclose(a, -(r.encounter_omega.values**2) * z.values)
