"""The steady–unsteady interaction march (hydro/twofive/interaction_march.py, issue 18 item 2).

Oracles:
- with φs := 0 the march is the linear 2.5D radiation march (identity of the formulation);
- the exact translation identity of the linear steady flow: Φ = −φs_y, ζ = −ζs_y solves sway at
  ω = 0 with ψ2 = 0 on the hull, so ψ2 → 0 like ω and the interaction adds no stiffness in sway;
- the quasi-steady limit: at ω → 0 heave and pitch tend to K = −∂F/∂η of the linear steady solver
  (finite differences of solve_steady over the attitude), in total and per metre;
- causality: Kramers–Kronig on A and B;
- a prismatic hull has φs = 0, so the interaction changes nothing.
"""

import math

import numpy as np
import pytest
import xarray as xr

from seakeep.errors import InputError
from seakeep.hydro import Hull
from seakeep.hydro.causality import kramers_kronig_residual
from seakeep.hydro.geometry.section import Section
from seakeep.hydro.twofive.grid import MarchSettings
from seakeep.hydro.twofive.interaction_march import interaction_coefficients, march_interaction
from seakeep.hydro.twofive.radiation import march_radiation, radiation_coefficients
from seakeep.hydro.twofive.steady import solve_steady

RHO, G = 1025.0, 9.81


def _wall_sided(length=2.0, beam=0.2, draft=0.1, n=41):
    """Rectangular sections of draft T and half-beam b(x) = B/2 (1 − (2x/L)²): wall-sided, with
    U·n1 ≠ 0 everywhere but amidships; waterplane area (2/3) B L."""
    secs = []
    for x in np.linspace(-length / 2, length / 2, n):
        b = 0.5 * beam * (1 - (2 * x / length) ** 2)
        if b < 1e-12:
            secs.append(Section(x=x, y=np.array([0.0, 0.0]), z=np.array([-draft, draft])))
        else:
            secs.append(Section(x=x, y=np.array([0.0, b, b, b]), z=np.array([-draft, -draft, 0.0, draft])))
    return Hull(sections=tuple(secs), name="wall-sided parabolic rectangle")


def test_interaction_off_is_the_linear_march():
    """φs := 0: A and B of all five DOFs equal march_radiation's on the same grid (the march
    carries the physical modes, the linear one the basis solutions: rounding only, ~3e-15)."""
    hull = Hull.wigley(length=2.0, beam=0.2, draft=0.125)
    u, w = math.sqrt(G * 2.0), np.array([4.0, 8.0])
    st = MarchSettings(n_body=12, fs_width=3.0, fs_panel_max=0.05, dx=0.04)
    ref = radiation_coefficients(march_radiation(hull, w, forward_speed=u, settings=st))
    got = interaction_coefficients(
        march_interaction(hull, w, forward_speed=u, settings=st, interaction=False)
    )
    for a, b in ((ref.added_mass, got.added_mass), (ref.radiation_damping, got.radiation_damping)):
        assert np.abs(a - b).max() <= 1e-10 * np.abs(a).max()


def _sway(hull, length, fn, wf, n_body, carry="psi"):
    u = fn * math.sqrt(G * length)
    w = np.array([wf * math.sqrt(G / length)])
    st = MarchSettings(n_body=n_body)
    on = march_interaction(hull, w, forward_speed=u, settings=st, symmetric=False, carry=carry)
    off = march_interaction(hull, w, forward_speed=u, settings=st, symmetric=False, interaction=False)
    ratio = on.psi_hull[:, 0, 0] / on.particular_hull[:, 0]
    d_t22 = w[0] ** 2 * (
        interaction_coefficients(on, dofs=("Sway",)).added_mass[0, 0, 0]
        - interaction_coefficients(off, dofs=("Sway",)).added_mass[0, 0, 0]
    )
    return ratio, d_t22


@pytest.mark.parametrize("n_body", [12, 24])
def test_translation_identity_wall_sided(n_body):
    """Sway of the wall-sided hull at Fn 1: ψ2 on the hull is the linear part iωΦ[n2] only, so its
    rms over the contour falls like ω (ω √(L/g) = 0.02 → 0.005: max ψ2/Φ_p2 3.2 % → 0.80 %, ratio
    4.0), and ω² ΔA22 (the stiffness the interaction would add) is ~1e-5 of C33 = ρ g A_wp."""
    hull = _wall_sided()
    c33 = RHO * G * 0.2 * 2.0 * 2 / 3
    r_hi, dt_hi = _sway(hull, 2.0, 1.0, 0.02, n_body)
    r_lo, dt_lo = _sway(hull, 2.0, 1.0, 0.005, n_body)
    assert r_lo.max() < 0.01
    assert r_hi.max() / r_lo.max() == pytest.approx(4.0, rel=0.05)  # linear in ω: no ω⁰ residual
    assert abs(dt_hi) < 1e-3 * c33 and abs(dt_lo) < 1e-3 * c33


def test_translation_identity_needs_the_psi_carry():
    """Carrying Φ itself (as the linear march does) over the moving waterline breaks the identity
    by the commutator of the y-derivative with the interpolation: where the hull narrows aft
    ψ2 reaches 36 % of Φ_p2 at 12 panels whatever ω (an O(1) residual, not O(ω))."""
    r, _ = _sway(_wall_sided(), 2.0, 1.0, 0.005, 12, carry="phi")
    assert r.max() > 0.2


@pytest.mark.parametrize(
    "hull, fn, tol",
    [(Hull.wigley(length=2.0, beam=0.2, draft=0.125), 1.0, 0.02), (Hull.default(), 1.14, 0.01)],
    ids=["wigley", "default-vessel"],
)
def test_translation_identity_curved_hulls(hull, fn, tol):
    """Wigley at Fn 1 and the flared default vessel at Fn 1.14 (ω √(L/g) = 0.005, 24 panels):
    max ψ2/Φ_p2 1.8 % and 0.73 %, equal to the linear march's own O(ω) potential; ω² ΔA22 within
    1e-5 C33 — the flare does not break the identity, whose steady flow is linear on z = 0."""
    r, dt = _sway(hull, 2.0, fn, 0.005, 24)
    c33 = RHO * G * np.trapezoid(2 * np.array([s.half_breadth for s in hull.calm.sections]), hull.calm.x)
    assert r.max() < tol
    assert abs(dt) < 1e-3 * c33


WIGLEY = dict(length=2.0, beam=0.2, draft=0.125)
#: The Wigley's x stations for the sectional comparison [m] (spacing 0.05 m).
XS = np.linspace(-0.95, 0.95, 39)


@pytest.fixture(scope="module")
def wigley_steady_derivative():
    """−∂(F3, M5)/∂(η3, η5) and −∂f3/∂η per metre at XS of solve_steady for the Wigley at Fn 1
    (n_body 24; central differences over ±T/30 and ±0.25°, as quasi_steady's stencil, whose
    least-squares slope gives the same K within 0.1: [[−268.6 ± 7.5, 362.1 ± 1.0],
    [−13.2 ± 6.1, −285.3 ± 0.3]], the ± its standard error)."""
    hull = Hull.wigley(**WIGLEY)
    u = math.sqrt(G * 2.0)
    k, sec = np.zeros((2, 2)), []
    for j, (key, step) in enumerate((("heave", 0.125 / 30), ("pitch", math.radians(0.25)))):
        f = [solve_steady(hull, forward_speed=u, **{key: s}) for s in (step, -step)]
        k[:, j] = -np.array(
            [f[0].vertical_force - f[1].vertical_force, f[0].pitch_moment - f[1].pitch_moment]
        )
        k[:, j] /= 2 * step
        f3 = [np.interp(XS, *fi.vertical_force_per_length) for fi in f]
        sec.append(-(f3[0] - f3[1]) / (2 * step))
    return k, np.array(sec)


def _low_frequency_limit(n_body, **kw):
    """lim(−ω²A + iωB) of heave and pitch (2, 2) and the sectional −ω²a3j (X, 2) at ω√(L/g) = 0.02."""
    hull, u = Hull.wigley(**WIGLEY), math.sqrt(G * 2.0)
    w = np.array([0.02 * math.sqrt(G / 2.0)])
    st = MarchSettings(n_body=n_body, **kw)
    res = march_interaction(hull, w, forward_speed=u, settings=st, antisymmetric=False)
    rc = interaction_coefficients(res, dofs=("Heave", "Pitch"))
    k = -(w[0] ** 2) * rc.added_mass[0] + 1j * w[0] * rc.radiation_damping[0]
    local = -(w[0] ** 2) * rc.section_added_mass[:, 0, 0, :]
    return k, np.stack([np.interp(XS, rc.x, local[:, j]) for j in range(2)])


def test_quasi_steady_limit_wigley(wigley_steady_derivative):
    """The issue's criterion: at ω → 0 (ω√(L/g) = 0.02) heave and pitch of the interaction march
    tend to the steady solver's K = −∂F/∂η. Wigley L 2 m, B 0.2 m, T 0.125 m, Fn 1, n_body 24,
    the consistent force (Λ, no ½ρ|∇φs|²): [[−266.6, 367.8], [−2.5, −285.3]] against
    [[−268.5, 361.9], [−13.2, −285.4]] — K33 0.7 %, K35 1.6 %, K55 0.04 %; K53 (−13.2 ± 6.1
    itself) within 3.8 % of |K55|; iωB ≤ 1.4 % of |K33|. Before ∂Φ_p/∂z came from Φ_p's own
    panel problem (D²φs instead) it was [[−298, 478], [54, −179]]. Sectionally (integrals over
    the afterbody x < −0.2 m, midships, forebody x > 0.2 m): pitch −79.5 / 56.9 / 369.4 against
    −83.1 / 56.8 / 367.3; heave −99.5 / −29.9 / −128.6 against −111.0 / −22.5 / −122.0 — the aft
    heave 10 % low, the fore 5 % high (the reference's own aft profile moves by ~20 % with its
    panels: peak −297, −362, −354 N/m² at n_body 12, 24, 48). The aft oscillation of the D²
    form (thousands of N/m²) is gone: the aft heave within 12 % of max |ref| point by point."""
    ref, sec_ref = wigley_steady_derivative
    k, sec = _low_frequency_limit(24)
    for i, j in ((0, 0), (0, 1), (1, 1)):
        assert k.real[i, j] == pytest.approx(ref[i, j], rel=0.02)
    assert abs(k.real[1, 0] - ref[1, 0]) < 0.05 * abs(ref[1, 1])
    assert np.abs(k.imag).max() < 0.02 * abs(ref[0, 0])
    parts = [XS < -0.2, XS > 0.2]
    for j, tol in ((0, 0.12), (1, 0.06)):
        for m in parts:
            assert np.trapezoid(sec[j][m], XS[m]) == pytest.approx(
                np.trapezoid(sec_ref[j][m], XS[m]), rel=tol
            )
    aft = (XS > -0.9) & (XS < -0.2)
    assert np.abs(sec[0][aft] - sec_ref[0][aft]).max() < 0.12 * np.abs(sec_ref[0][aft]).max()


def test_quasi_steady_limit_convergence(wigley_steady_derivative):
    """n_body 12 / 24 / 48 (the first surface panel halves with it): K33 −269.4 / −266.6 / −249.4,
    K35 365.3 / 367.8 / 374.1, K53 −3.1 / −2.5 / 7.9, K55 −289.2 / −285.3 / −279.9 N/m, N, N m.
    The steady solver at the same n_body: K33 −273.2 / −268.6 / −263.3, K35 356.5 / 362.1 /
    368.4, K55 −289.8 / −285.3 / −281.0 — both drift with the first surface panel (at n_body 24
    with it 0.008 … 0.0015 m the march's K33 is −274, −267, −260, −255, −249; the steady solver's
    −269 → −264 for 0.0042 → 0.0021 m), the march's heave about twice as fast. Asserted against
    the n_body-24 reference at n_body 12 and 48: K55 within 2.5 %, K35 3.5 %, K33 2 % at 12 and
    8 % at 48 (what is reached: the heave column is not converged in the waterline panel size).
    """
    ref, _ = wigley_steady_derivative
    for n_body, tol33 in ((12, 0.02), (48, 0.08)):
        k, _ = _low_frequency_limit(n_body)
        assert k.real[0, 0] == pytest.approx(ref[0, 0], rel=tol33), n_body
        assert k.real[0, 1] == pytest.approx(ref[0, 1], rel=0.035), n_body
        assert k.real[1, 1] == pytest.approx(ref[1, 1], rel=0.025), n_body


def test_kramers_kronig_of_the_interaction_march():
    """The march is causal and dissipative however the interaction enters: heave and pitch A, B of the default
    vessel at Fn 1.14 over 40 frequencies (1.5–60 rad/s) satisfy Kramers–Kronig to 3e-4 of each
    entry's largest |A| (the linear theory's own solve: 4e-3 and 2.4e-2), tested < 1 %. (Its
    values are not converged: at ω → 0 the flared hull gives K33 −1118 / −1256 / −1307 N/m at
    n_body 12 / 24 / 48 against the steady solver's −222 … −247.)"""
    hull = Hull.default()
    u = 1.14 * math.sqrt(G * 2.0)
    w = np.geomspace(1.5, 60.0, 40)
    rc = interaction_coefficients(
        march_interaction(hull, w, forward_speed=u, antisymmetric=False), dofs=("Heave", "Pitch")
    )
    dims = ("omega", "influenced_dof", "radiating_dof")
    ds = xr.Dataset(
        {"added_mass": (dims, rc.added_mass), "radiation_damping": (dims, rc.radiation_damping)},
        coords={"omega": w, "influenced_dof": ["Heave", "Pitch"], "radiating_dof": ["Heave", "Pitch"]},
    )
    assert float(kramers_kronig_residual(ds).max()) < 0.01
    # the diagonal damping stays positive, in the antisymmetric modes too (measured: B33 ≥ 143,
    # B55 ≥ 54, B22 ≥ 36, B44 ≥ 0.22, B66 ≥ 18.6 over the 40 frequencies)
    anti = interaction_coefficients(
        march_interaction(hull, w, forward_speed=u, symmetric=False), dofs=("Sway", "Roll", "Yaw")
    )
    for b in (rc.radiation_damping, anti.radiation_damping):
        assert np.all(np.diagonal(b, axis1=1, axis2=2) > 0)


def test_prismatic_hull_has_no_interaction():
    """A rectangular prism: U·n1 = 0, φs = 0, so the interaction march equals the linear one."""
    hull = Hull.prismatic(section="rectangle", beam=0.2, draft=0.1, length=1.0)
    w = np.array([6.0, 12.0])
    st = MarchSettings(n_body=12)
    on = interaction_coefficients(march_interaction(hull, w, forward_speed=3.0, settings=st))
    off = interaction_coefficients(
        march_interaction(hull, w, forward_speed=3.0, settings=st, interaction=False)
    )
    for a, b in ((on.added_mass, off.added_mass), (on.radiation_damping, off.radiation_damping)):
        assert np.abs(a - b).max() <= 1e-4 * np.abs(b).max()


def test_refusals():
    """Speed, frequencies and the carry option are checked; a plate has no steady flow."""
    hull = Hull.wigley(length=2.0, beam=0.2, draft=0.125)
    with pytest.raises(InputError, match="forward_speed"):
        march_interaction(hull, [1.0], forward_speed=0.0)
    with pytest.raises(InputError, match="omega"):
        march_interaction(hull, [-1.0], forward_speed=4.0)
    with pytest.raises(InputError):
        march_interaction(hull, [1.0], forward_speed=4.0, carry="zeta")
    with pytest.raises(InputError, match="zero thickness"):
        march_interaction(Hull.flat_plate(length=1.0, draft=0.1), [1.0], forward_speed=4.0)
