"""Chapman's surface-piercing flat plate in the linear 2.5D theory: the zero-thickness cross-plane
problem, its high-speed (slender-wing) limits and the trailing vortex sheet.

Oracles:
- the impulsive (φ = 0 on the free surface) sway added mass of a vertical plate of draft T,
  2ρT²/π (the plate and its image moving oppositely; equal to the thin-ellipse value, which
  does not depend on the ellipse's thickness — checked with the thick-body solver below);
- the slender-wing limit U → ∞ at fixed ω, where gravity has no time to act during the passage
  and every section is the impulsive one: A22 = m L, B22 = U m(trailing edge) (Jones's lift of a
  low-aspect-ratio wing, here with the φ = 0 image of a fast free surface), A66 = m L³/12 +
  U² m L/(2ω²) (the Munk moment), B26 = −(3/2) U m L, with m = 2ρT²/π — derived in
  docs/validation.md §4 from the pressure −ρ(iω − U∂x)Φ with the leading-edge jump;
- with a trailing edge whose draft shrinks aft, the vortex sheet keeps the lift of the largest
  span: B22 → U m(T_max), not U m(T_TE) (Jones: the part of a slender wing aft of its widest
  section carries no lift when the Kutta condition holds);
- the thick-body cross-plane solver on a thin semi-ellipse (another code path) for the plate at
  finite frequency and speed.
"""

import math

import numpy as np
import pytest

from seakeep.hydro import Hull, Section
from seakeep.hydro.twofive.cross import ThinSection
from seakeep.hydro.twofive.grid import MarchSettings
from seakeep.hydro.twofive.radiation import march_radiation, radiation_coefficients

RHO = 1025.0


def _impulsive(draft):
    return 2 * RHO * draft**2 / math.pi


@pytest.mark.parametrize("n", [8, 16, 32])
def test_thin_section_impulsive_limit(n):
    """Φ = 0 on the surface: a22 = 2ρT²/π; with θ-midpoint collocation within 5e-5 from 8 panels."""
    draft = 0.7
    h0 = ThinSection.build(draft, n, [0.0, 1.0]).body_length[-1]
    fs = np.concatenate([[0.0], np.cumsum(h0 * 1.08 ** np.arange(400))])
    fs = fs[fs < 300 * draft]
    cs = ThinSection.build(draft, n, fs)
    phi, _ = cs.solve(np.ones((n, 1)), np.zeros((fs.size - 1, 1)))
    a = -2 * RHO * np.sum(phi[:, 0] * cs.body_length)
    assert a == pytest.approx(_impulsive(draft), rel=5e-5)


def test_thin_section_rejects_bad_input():
    with pytest.raises(ValueError, match="draft > 0"):
        ThinSection.build(0.0, 8, [0.0, 1.0])
    with pytest.raises(ValueError, match="increase from y = 0"):
        ThinSection.build(1.0, 8, [0.1, 1.0])


@pytest.fixture(scope="module")
def fast_plate():
    length, draft, u = 1.0, 0.1, 200.0
    w = np.array([10.0, 20.0])
    hull = Hull.flat_plate(length=length, draft=draft)
    res = march_radiation(hull, w, forward_speed=u)
    rc = radiation_coefficients(res)
    am, bm = rc.added_mass, rc.radiation_damping
    return dict(length=length, m=_impulsive(draft), u=u, w=w, am=am, bm=bm, res=res)


def test_plate_at_high_speed_is_the_slender_wing(fast_plate):
    p = fast_plate
    m, length, u, w = p["m"], p["length"], p["u"], p["w"]
    am, bm = p["am"], p["bm"]  # DOFs Sway, Heave, Roll, Pitch, Yaw
    np.testing.assert_allclose(am[:, 0, 0], m * length, rtol=2e-3)
    np.testing.assert_allclose(bm[:, 0, 0], u * m, rtol=5e-3)
    np.testing.assert_allclose(am[:, 4, 4], m * length**3 / 12 + u**2 * m * length / (2 * w**2), rtol=5e-3)
    np.testing.assert_allclose(bm[:, 0, 4], -1.5 * u * m * length, rtol=5e-3)


def test_plate_has_no_symmetric_problem_and_starts_impulsively(fast_plate):
    """A plate does not disturb a flow symmetric about it: heave and pitch are zero, and so is
    their coupling with the lateral modes; the first station is the impulsive section."""
    am, bm, res = fast_plate["am"], fast_plate["bm"], fast_plate["res"]
    assert np.all(am[:, [1, 3]] == 0) and np.all(am[:, :, [1, 3]] == 0)
    assert np.all(bm[:, [1, 3]] == 0) and np.all(bm[:, :, [1, 3]] == 0)
    np.testing.assert_allclose(-res.h_anti[0, :, 0, 0].real, fast_plate["m"], rtol=1e-4)


def test_vortex_sheet_keeps_the_lift_of_the_largest_span():
    """Draft T forward of midships, shrinking linearly to 0.4 T at the trailing edge: with the
    sheet B22 → U m(T) (here within 3 %, the sheet's discretisation); without it the theory
    would give U m(0.4 T) = 0.16 U m(T)."""
    length, draft, u = 1.0, 0.1, 200.0
    xs = np.linspace(-length / 2, length / 2, 41)
    drafts = np.where(xs > 0, draft, draft * (1 - 0.6 * (-xs / (length / 2))))
    hull = Hull(
        sections=tuple(Section(x=x, y=[0.0, 0.0], z=[-d, draft], deck=draft) for x, d in zip(xs, drafts)),
        name="plate with a raked trailing edge",
    )
    for n in (24, 48):
        res = march_radiation(hull, [10.0], forward_speed=u, settings=MarchSettings(n_body=n))
        bm = radiation_coefficients(res).radiation_damping
        assert bm[0, 0, 0] == pytest.approx(u * _impulsive(draft), rel=0.03), n
        # the plate's own sectional integral falls with its draft, but more slowly than the
        # local impulsive value: the sheet below it holds the jump of the wider span
        h = -res.h_anti[:, 0, 0, 0].real
        aft = res.x < -0.1
        local = _impulsive(np.interp(res.x[aft], xs, drafts))
        assert np.all(h[aft] > 1.2 * local)


def test_plate_matches_a_thin_ellipse_of_the_thick_body_solver():
    """Prismatic plate against a prismatic semi-ellipse of half-beam 0.02 T (thick-body
    cross-plane solver), U = 5 m/s, ω²T/g = 0.5 and 1, far aft (ωt = 30 … 45): sway and roll
    sectional added mass and damping within 2.5 % (the ellipse's thickness accounts for it:
    at 0.04 T the differences are up to 3.5 %)."""
    draft, u = 1.0, 5.0
    w = np.sqrt(np.array([0.5, 1.0]) * 9.81 / draft)
    length = u * 46 / w.min()
    plate = Hull.flat_plate(length=length, draft=draft, n_stations=3)
    ellipse = Hull.prismatic(
        section="lewis",
        sigma=math.pi / 4,
        beam=0.04 * draft,
        draft=draft,
        length=length,
        n_stations=3,
        n_points=400,
    )
    out = []
    for hull, st in (
        (plate, MarchSettings(n_body=24)),
        (ellipse, MarchSettings(n_body=48, fs_panel_min=draft / 48)),
    ):
        res = march_radiation(hull, w, forward_speed=u, settings=st, symmetric=False)
        rc = radiation_coefficients(res, dofs=("Sway", "Roll"))
        sam, sbm, x = rc.section_added_mass, rc.section_radiation_damping, rc.x
        t = (x.max() - x) / u
        vals = []
        for j, wj in enumerate(w):
            sel = (wj * t >= 30) & (wj * t <= 45)
            vals.append(
                [
                    sam[sel, j, 0, 0].mean(),
                    sbm[sel, j, 0, 0].mean(),
                    sam[sel, j, 1, 1].mean(),
                    sbm[sel, j, 1, 1].mean(),
                ]
            )
        out.append(np.array(vals))
    np.testing.assert_allclose(out[0], out[1], rtol=0.025)
