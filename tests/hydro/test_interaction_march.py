"""The steady–unsteady interaction march (hydro/twofive/interaction_march.py, issue 18 item 2).

Oracles:
- with φs := 0 the march is the linear 2.5D radiation march (identity of the formulation);
- the exact translation identity of the linear steady flow: Φ = −φs_y, ζ = −ζs_y solves sway at
  ω = 0 with ψ2 = 0 on the hull, so ψ2 → 0 like ω and the interaction adds no stiffness in sway;
- the quasi-steady limit: at ω → 0 the heave and pitch forces per metre are −∂f3/∂η of the linear
  steady solver (finite differences of solve_steady over the attitude), in the forebody;
- a prismatic hull has φs = 0, so the interaction changes nothing.
"""

import math

import numpy as np
import pytest

from seakeep.errors import InputError
from seakeep.hydro import Hull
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


def test_quasi_steady_limit_in_the_forebody():
    """Wigley at Fn 1, ω √(L/g) = 0.02, 12 panels, pressure at fixed points without the quadratic
    term (the linear steady solver's pressure): the sectional −ω² a3j equals −∂f3/∂η_j of
    solve_steady (central differences, ±T/30, ±0.25°) over the forebody 0.3 ≤ x ≤ 0.8 m within
    12 % in heave (0.6–9.8 %, the worst at x = 0.5 m where the reference itself is uneven:
    −201, −199, −214 N/m² at 0.4, 0.5, 0.6 m) and 3 % in pitch (0.5–2.3 %). Aft of midships,
    where the waterline recedes and the symmetric modes carry Φ, not ψ, the sectional values
    scatter (the totals are not within 2 %: docs/validation.md)."""
    hull, length = Hull.wigley(length=2.0, beam=0.2, draft=0.125), 2.0
    u = math.sqrt(G * length)
    w = np.array([0.02 * math.sqrt(G / length)])
    res = march_interaction(hull, w, forward_speed=u, settings=MarchSettings(n_body=12), antisymmetric=False)
    rc = interaction_coefficients(res, dofs=("Heave", "Pitch"), convective=False, fixed_points=True)
    local = -(w[0] ** 2) * rc.section_added_mass[:, 0, 0, :]
    xs = np.linspace(0.3, 0.8, 6)
    for j, (key, step, tol) in enumerate((("heave", 0.125 / 30, 0.12), ("pitch", math.radians(0.25), 0.03))):
        f = [solve_steady(hull, forward_speed=u, **{key: s}).vertical_force_per_length for s in (step, -step)]
        ref = -(np.interp(xs, *f[0]) - np.interp(xs, *f[1])) / (2 * step)
        assert np.interp(xs, rc.x, local[:, j]) == pytest.approx(ref, rel=tol), key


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
