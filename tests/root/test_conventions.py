"""Conventions: frame transforms derived from geometry, phasor sign, dispersion, encounter frequency.

Oracles: rigid-body kinematics (a small rotation moves a point by ω × r in any frame), closed
forms of linear wave theory, and involution/round-trip properties.
"""

import math

import numpy as np
import pytest

from seakeep import conventions as cv
from seakeep.errors import DimensionError, InputError

RNG = np.random.default_rng(1991)


def _dof_vector_from_rotation(rot: np.ndarray) -> np.ndarray:
    """How a proper rotation R of the axes acts on a DOF vector (translations and rotation
    angles are both vectors under a proper rotation)."""
    return np.diag(np.concatenate([np.diag(rot), np.diag(rot)]))


def test_dof_names_and_order():
    assert cv.DOF_NAMES == ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
    assert [cv.dof_index(n) for n in cv.DOF_NAMES] == list(range(6))
    assert cv.dof_index("pitch") == 4
    assert cv.DOF_UNITS["Pitch"] == "rad" and cv.DOF_UNITS["Heave"] == "m"


@pytest.mark.parametrize(
    "rot, transform",
    [
        (
            np.diag([-1.0, -1.0, 1.0]),
            cv.PAPER_TO_VESSEL,
        ),  # half a turn about z: x aft, y stbd -> x fwd, y port
        (np.diag([1.0, -1.0, -1.0]), cv.VESSEL_TO_NED),  # half a turn about x: z up -> z down
    ],
)
def test_dof_transform_is_the_rotation_of_the_axes(rot, transform):
    # The DOF transform must be what geometry says: a proper rotation of the axes.
    assert np.isclose(np.linalg.det(rot), 1.0)
    np.testing.assert_array_equal(transform, _dof_vector_from_rotation(rot))
    # Kinematics in both frames: a small rotation w about the origin moves point r by w x r.
    for _ in range(5):
        w, r = RNG.normal(size=3), RNG.normal(size=3)
        d = np.cross(w, r)
        w2, r2, d2 = rot @ w, rot @ r, rot @ d
        np.testing.assert_allclose(np.cross(w2, r2), d2, atol=1e-14)
        # and the DOF transform maps (translation d, rotation w) to (d2, w2)
        np.testing.assert_allclose(transform @ np.concatenate([d, w]), np.concatenate([d2, w2]), atol=1e-14)


def test_paper_and_ned_round_trips_and_matrices():
    v = RNG.normal(size=6)
    m = RNG.normal(size=(6, 6))
    np.testing.assert_array_equal(cv.vessel_to_paper(cv.paper_to_vessel(v)), v)
    np.testing.assert_array_equal(cv.ned_to_vessel(cv.vessel_to_ned(m)), m)
    t = cv.PAPER_TO_VESSEL
    np.testing.assert_allclose(cv.paper_to_vessel(m), t @ m @ t)
    # a stack of matrices over frequency, DOF axes named
    stack = RNG.normal(size=(7, 6, 6))
    np.testing.assert_allclose(cv.paper_to_vessel(stack, axes=(1, 2)), t @ stack @ t)
    # a subset of DOFs: heave keeps its sign, pitch flips
    hp = cv.paper_to_vessel(np.array([[1.0, 2.0], [3.0, 4.0]]), dofs=["Heave", "Pitch"])
    np.testing.assert_array_equal(hp, [[1.0, -2.0], [-3.0, 4.0]])
    # inputs are not modified
    m0 = m.copy()
    cv.paper_to_vessel(m)
    np.testing.assert_array_equal(m, m0)


def test_dof_transform_shape_error_says_what_was_expected():
    with pytest.raises(DimensionError, match="expected 2"):
        cv.paper_to_vessel(np.ones(6), dofs=["Heave", "Pitch"])
    with pytest.raises(InputError, match="not a DOF name"):
        cv.dof_index("Bob")


def test_point_transform_and_pitch_sign():
    p = np.array([1.0, 2.0, 3.0])
    np.testing.assert_array_equal(cv.paper_to_vessel_point(cv.paper_to_vessel_point(p)), p)
    # Positive vessel pitch is a right-handed rotation about +y (port): the bow (x > 0) goes down.
    theta = 0.01
    c, s = math.cos(theta), math.sin(theta)
    rot_y = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    bow = np.array([10.0, 0.0, 0.0])
    assert (rot_y @ bow)[2] < 0
    assert cv.trim_bow_up(theta) < 0  # bow down is negative bow-up trim
    assert cv.trim_bow_up(cv.trim_bow_up(0.3)) == 0.3
    np.testing.assert_array_equal(cv.trim_bow_up(np.array([0.1, -0.2])), [-0.1, 0.2])
    # Positive roll (right-handed about +x fwd) puts starboard (y < 0) down.
    rot_x = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    assert (rot_x @ np.array([0.0, -1.0, 0.0]))[2] < 0


def test_phasor_sign_and_capytaine_conversion():
    w, t = 1.3, np.linspace(0, 10, 101)
    # Re[-i e^{+iwt}] = sin(wt): a sine lags a cosine by 90 degrees in the e^{+iwt} convention
    np.testing.assert_allclose(cv.time_harmonic(-1j, w, t), np.sin(w * t), atol=1e-14)
    xc = 0.4 - 0.7j  # a Capytaine amplitude, signal Re[xc e^{-iwt}]
    signal = np.real(xc * np.exp(-1j * w * t))
    np.testing.assert_allclose(cv.time_harmonic(cv.from_capytaine_phasor(xc), w, t), signal, atol=1e-14)


def test_wavenumber_deep_finite_and_shallow():
    w = np.linspace(0.1, 3.0, 30)
    np.testing.assert_allclose(cv.wavenumber(w), w**2 / 9.81)
    for h in (0.5, 5.0, 50.0):
        k = cv.wavenumber(w, depth=h)
        np.testing.assert_allclose(9.81 * k * np.tanh(k * h), w**2, rtol=1e-12)
    # shallow limit k -> w / sqrt(g h) for kh << 1, deep limit for kh >> 1
    k = cv.wavenumber(0.01, depth=1.0)
    assert k == pytest.approx(0.01 / math.sqrt(9.81), rel=1e-4)
    k = cv.wavenumber(3.0, depth=1000.0)
    assert k == pytest.approx(9.0 / 9.81, rel=1e-12)
    with pytest.raises(InputError, match="omega"):
        cv.wavenumber(-1.0)
    with pytest.raises(InputError, match="depth"):
        cv.wavenumber(1.0, depth=0.0)


def test_encounter_frequency_head_following_beam():
    w = np.linspace(0.2, 3.0, 15)
    u = 10.0
    head = cv.encounter_frequency(w, u, cv.HEAD_SEAS)
    follow = cv.encounter_frequency(w, u, cv.FOLLOWING_SEAS)
    beam = cv.encounter_frequency(w, u, math.pi / 2)
    np.testing.assert_allclose(head, w + w**2 * u / 9.81)
    assert np.all(head > w)
    assert np.all(follow < w)
    np.testing.assert_allclose(beam, w, atol=1e-12)
    # signed: waves slower than the ship (w > g/U) are overtaken, omega_e < 0
    assert np.all(follow[w > 9.81 / u] < 0) and np.all(follow[w < 9.81 / u] > 0)
    # ... and zero exactly where the wave phase speed g/w equals U
    assert cv.encounter_frequency(9.81 / u, u, 0.0) == pytest.approx(0.0, abs=1e-12)
    # finite depth: waves are slower, so shorter at the same w (larger k): a larger Doppler shift
    k = cv.wavenumber(0.5, depth=2.0)
    assert k > 0.5**2 / 9.81
    assert cv.encounter_frequency(0.5, u, math.pi, depth=2.0) == pytest.approx(0.5 + k * u, rel=1e-14)


def test_knots():
    assert cv.knots_to_mps(1.0) == pytest.approx(0.514444, rel=1e-6)
    assert cv.mps_to_knots(cv.knots_to_mps(35.0)) == pytest.approx(35.0)


def test_vertical_arms_are_the_linearised_rigid_body_motion():
    """z_p = η3 + y η4 − x η5 is the first-order vertical displacement of a point under the
    rotation R = Rx(η4) Ry(η5) (right-handed about x fwd, y port, z up): checked against the
    exact rotation at angles of 1e-6 rad, where the second-order terms are 1e-12 relative."""
    from scipy.spatial.transform import Rotation

    from seakeep.conventions import vertical_arms

    p = np.array([12.0, -3.0, 1.5])
    dofs = ("Surge", "Heave", "Roll", "Pitch", "Yaw")
    eta = np.array([0.3, 0.2, 2e-6, -1e-6, 1.5e-6])
    rot = Rotation.from_euler("xyz", [eta[2], eta[3], eta[4]]).as_matrix()
    dz_exact = (rot @ p)[2] - p[2] + eta[1]
    dz = vertical_arms(p, dofs) @ eta
    assert dz == pytest.approx(dz_exact, rel=1e-5)
    assert vertical_arms(p[:2], ("Pitch", "Heave")).tolist() == [-12.0, 1.0]
    with pytest.raises(ValueError, match="not a DOF"):
        vertical_arms(p, ("Bob",))
