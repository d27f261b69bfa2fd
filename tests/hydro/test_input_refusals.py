"""Bad inputs are refused before any work, each with an error naming what was received, what was
expected and how to fix it (issue 20): hull files and hulls, ``solve`` and the 2.5D march grid."""

import importlib
import math

import numpy as np
import pytest

from seakeep.errors import HullFileError, HullGeometryError, InputError
from seakeep.hydro import Hull, Section, solve
from seakeep.hydro.geometry import hull as hull_module
from seakeep.hydro.geometry import hullfile
from seakeep.hydro.geometry.section import first_crossing, validate_contour
from seakeep.hydro.solve import radiation_omega_grid
from seakeep.hydro.twofive import MarchSettings, march_radiation

SOLVE = importlib.import_module("seakeep.hydro.solve")  # the module (seakeep.hydro.solve is the function)
HEADER = 'format = "seakeep-hull"\nversion = 1\n'


def _file(tmp_path, first=None, scale=1.0):
    """A three-station hull file, lengths × ``scale``; ``first``: the first station's points (TOML)."""
    text = HEADER
    for k, x in enumerate((0.0, 1.0, 2.0)):
        pts = [(0.0, -0.5 * scale), (0.5 * scale, -0.4 * scale), (0.5 * scale, 0.3 * scale)]
        row = first if k == 0 and first else ", ".join(f"[{y!r}, {z!r}]" for y, z in pts)
        text += f"[[station]]\nx = {x * scale!r}\npoints = [{row}]\n"
    path = tmp_path / "hull.toml"
    path.write_text(text)
    return path


# ----------------------------------------------------------------------------- hull files


@pytest.mark.parametrize(
    "point, match",
    [
        ("[true, -0.4]", r"station 0 point 1 has y = true, a boolean.*numbers.*e\.g\. 1\.0"),
        ("[0.5, false]", r"station 0 point 1 has z = false, a boolean"),
        ('["0.5", -0.4]', r"station 0 point 1 has y = '0\.5', a str.*write the offset as a number"),
        ("[0.5, -0.4, 1.0]", r"station 0 point 1 is \[0\.5, -0\.4, 1\.0\].*\[y, z\] pairs of numbers"),
    ],
)
def test_a_point_that_is_not_two_numbers_is_refused_by_type_not_coerced(tmp_path, point, match):
    path = _file(tmp_path, first=f"[0.0, -0.5], {point}, [0.5, 0.3]")
    with pytest.raises(HullFileError, match=match):
        Hull.from_file(path)


def test_absurdly_large_coordinates_are_refused_not_a_nan_volume(tmp_path):
    path = _file(tmp_path, scale=1e300)
    with pytest.raises(HullGeometryError, match=r"station 0 .* z = -5e\+299 m, beyond the 10000 m.*units"):
        Hull.from_file(path)
    with pytest.raises(HullGeometryError, match=r"beyond the 10000 m .*give the offsets in metres"):
        Hull.default().scaled(1e5)


def test_a_vanishingly_small_hull_is_refused_not_a_zero_division(tmp_path):
    path = _file(tmp_path, scale=1e-300)
    with pytest.raises(HullGeometryError, match=r"2e-300 m long .* at least 0\.001 m .*metres"):
        Hull.from_file(path)
    flat = (Section(x=0.0, y=[0.0, 1e-4], z=[0.0, 1e-4]), Section(x=1.0, y=[0.0, 1e-4], z=[0.0, 1e-4]))
    with pytest.raises(HullGeometryError, match=r"0\.0001 m high .* at least 0\.001 m"):
        Hull(sections=flat)


def _zero_division(hull):
    return 1.0 / 0.0


@pytest.mark.parametrize(
    "particulars, match",
    [
        (lambda h: {"displacement_volume": math.nan, "stations": 5}, r"\(displacement_volume = nan\)"),
        (_zero_division, r"\(a coefficient divides by zero\)"),
    ],
)
def test_non_finite_particulars_are_an_error_not_returned(monkeypatch, particulars, match):
    hull = Hull.default(n_stations=5, n_points=5)
    monkeypatch.setattr(hull_module, "main_particulars", particulars)
    with pytest.raises(HullGeometryError, match=match + r".*too large or too small.*give them in metres"):
        hull.particulars


def test_a_directory_is_a_hull_file_error(tmp_path):
    with pytest.raises(
        HullFileError, match=r"is a directory, not a hull offsets file; give the path of the \.toml"
    ):
        Hull.from_file(tmp_path)


def test_a_file_over_the_size_limit_is_refused_before_it_is_parsed(tmp_path, monkeypatch):
    path = _file(tmp_path)
    monkeypatch.setattr(hullfile, "MAX_FILE_BYTES", 64)
    with pytest.raises(
        HullFileError, match=r"hull\.toml is 0\.0 MiB; .* up to 6\.1\d*e-05 MiB.*resample the stations"
    ):
        Hull.from_file(path)


# ----------------------------------------------------------------------------- the crossing check


def _pairwise_first_crossing(py, pz):
    """The check before issue 20: every pair of segments at once (O(n²) memory), the reference."""
    p = np.column_stack([py, pz])
    a0, a1 = p[:-1], p[1:]
    n = len(a0)
    if n < 3:
        return None
    scale = max(float(np.ptp(py)), float(np.ptp(pz)), 1e-300)
    eps, tol = 1e-12 * scale * scale, 1e-12 * scale

    def orient(o, d, q):
        v = (d[..., 0] - o[..., 0]) * (q[..., 1] - o[..., 1]) - (d[..., 1] - o[..., 1]) * (
            q[..., 0] - o[..., 0]
        )
        return np.where(np.abs(v) <= eps, 0, np.sign(v))

    def within(o, d, q):
        return np.all((q >= np.minimum(o, d) - tol) & (q <= np.maximum(o, d) + tol), axis=-1)

    A0, A1, B0, B1 = a0[:, None], a1[:, None], a0[None], a1[None]
    o1, o2, o3, o4 = orient(A0, A1, B0), orient(A0, A1, B1), orient(B0, B1, A0), orient(B0, B1, A1)
    hit = ((o1 * o2 < 0) & (o3 * o4 < 0)) | (
        ((o1 == 0) & within(A0, A1, B0))
        | ((o2 == 0) & within(A0, A1, B1))
        | ((o3 == 0) & within(B0, B1, A0))
        | ((o4 == 0) & within(B0, B1, A1))
    )
    ia, ib = np.triu_indices(n, k=2)
    k = np.flatnonzero(hit[ia, ib])
    return None if k.size == 0 else (int(ia[k[0]]), int(ib[k[0]]))


def _random_polyline(rng, kind):
    n = int(rng.integers(2, 48))
    if kind == "uniform":
        return rng.random(n), rng.random(n)
    if kind == "lattice":  # many collinear overlaps, shared points, touching ends
        return rng.integers(0, 4, n).astype(float), rng.integers(0, 4, n).astype(float)
    if kind == "upwards":  # z non-decreasing with flat runs, y a random walk: hull-like, some fold
        return np.abs(np.cumsum(rng.normal(size=n))), np.sort(rng.integers(0, n, n)).astype(float)
    if kind == "noisy contour":  # a smooth section with jitter: nearly valid
        t = np.linspace(0.0, 1.0, n)
        return np.sin(3 * t) + 0.05 * rng.normal(size=n), t + 0.02 * rng.normal(size=n)
    s = 10.0 ** int(rng.integers(-8, 8))  # "scaled lattice": the tolerances are relative
    return s * rng.integers(0, 3, n).astype(float), s * np.sort(rng.integers(0, 5, n)).astype(float)


@pytest.mark.parametrize("kind", ["uniform", "lattice", "upwards", "noisy contour", "scaled lattice"])
def test_the_fast_crossing_check_agrees_with_the_pairwise_one(kind):
    """Property: on random polylines the grid-pruned check (forced with ``pairwise_below=0``) gives
    the pairwise check's verdict and its (first) pair — both the crossing and the clean cases occur."""
    rng = np.random.default_rng(20)
    verdicts = set()
    for _ in range(250):
        py, pz = _random_polyline(rng, kind)
        expected = _pairwise_first_crossing(py, pz)
        assert first_crossing(py, pz, pairwise_below=0) == expected, (kind, py.tolist(), pz.tolist())
        assert first_crossing(py, pz) == expected  # below 64 segments: every pair
        verdicts.add(expected is None)
    assert verdicts == {True, False}, f"{kind}: only one verdict drawn"


def test_a_dense_section_is_checked_and_a_fold_in_it_named():
    """20 000 points (a pairwise check needs 2·10⁸ pairs, gigabytes): valid as drawn; with one point
    moved back across its neighbours, the crossing at that point is named."""
    z = np.linspace(-1.0, 0.5, 20_000)
    y = np.sqrt(np.clip(1.0 - z**2, 0.0, None))
    y[0] = 0.0
    validate_contour(0, 0.0, y, z, 0.5)
    y[10_000] = y[9_990]
    z[10_000] = z[9_990]
    with pytest.raises(HullGeometryError, match=r"self-intersecting: segment 9989-9990 .* meets segment"):
        validate_contour(0, 0.0, y, z, 0.5)


# ----------------------------------------------------------------------------- solve


def _cli_grid(hull, u, g=9.81):
    w0 = np.linspace(1.0, 4.0, 40) * math.sqrt(g / hull.length)
    return w0, radiation_omega_grid(w0, [math.pi], u, g=g)


@pytest.fixture
def no_section_solver(monkeypatch):
    """Fail a test if the 2D sections would be solved (the refusal must come before)."""

    def boom(*args, **kwargs):
        raise AssertionError("the 2D section problems were set up")

    monkeypatch.setattr(SOLVE, "section_solutions", boom)


@pytest.mark.parametrize("u, gib", [(30.0, "8.1"), (100.0, "854")])
def test_a_grid_too_large_is_refused_with_its_estimate_before_allocating(no_section_solver, u, gib):
    hull = Hull.default()
    w0, omega = _cli_grid(hull, u)
    with pytest.raises(InputError) as err:
        solve(hull, forward_speed=u, omega=omega, wave_omega=w0, wave_direction=[math.pi])
    msg = str(err.value)
    assert f"about {gib} GiB at once" in msg
    assert "41 stations" in msg and "the limits are 4 GiB and 2e+08 entries" in msg
    assert f"U = {u:g} m/s is Fn" in msg and "lower forward_speed" in msg


@pytest.mark.parametrize("g", [0.0, -9.81, math.nan, math.inf, True, None])
def test_gravity_must_be_a_positive_number(no_section_solver, g):
    hull = Hull.default(n_stations=5, n_points=9)
    with pytest.raises(InputError, match=rf"g = {g!r}; expected the acceleration of gravity.*9\.81 on Earth"):
        solve(hull, forward_speed=2.0, omega=[5.0, 8.0], g=g)
    with pytest.raises(InputError, match=rf"g = {g!r}; expected"):
        radiation_omega_grid([5.0], [math.pi], 2.0, g=g)


@pytest.mark.parametrize("hull", [None, "hull.toml"])
def test_solve_needs_a_hull_object(no_section_solver, hull):
    with pytest.raises(
        InputError, match=rf"hull must be a seakeep.hydro.Hull; got {type(hull).__name__}.*from_file"
    ):
        solve(hull, forward_speed=2.0, omega=[5.0])


def test_water_density_must_be_a_positive_number(no_section_solver):
    with pytest.raises(InputError, match=r"rho = 0; expected the water density.*1025"):
        solve(Hull.default(n_stations=5, n_points=9), forward_speed=2.0, omega=[5.0], rho=0)


def test_a_heading_in_degrees_is_refused_with_the_conversion(no_section_solver):
    hull = Hull.default(n_stations=5, n_points=9)
    with pytest.raises(
        InputError, match=r"wave_direction = 180 is beyond ±2π rad.*math\.radians.*3\.14159 rad"
    ):
        solve(hull, forward_speed=2.0, omega=[5.0], wave_omega=[5.0], wave_direction=[0.0, 180.0])
    with pytest.raises(InputError, match=r"wave_direction = -270 .*math\.radians"):
        radiation_omega_grid([5.0], [-270.0], 2.0)
    assert radiation_omega_grid([5.0], [-2 * math.pi, 2 * math.pi], 2.0).size == 40  # ±2π is still a heading


# ----------------------------------------------------------------------------- the 2.5D march grid


def test_a_march_surface_too_wide_is_refused_while_it_is_laid_out():
    with pytest.raises(
        InputError, match=r"over 6000 panels \(the limit\) to reach 1\.25\d*e\+04 m.*raise forward_speed"
    ):
        march_radiation(Hull.default(), [10.0], forward_speed=0.001)


def test_a_march_of_too_many_steps_is_refused_with_the_numbers():
    with pytest.raises(
        InputError, match=r"1\.999e\+06 steps of dx = 1e-06 m .*limits are 100000 steps.*MarchSettings"
    ):
        march_radiation(Hull.default(), [10.0], forward_speed=5.0, settings=MarchSettings(dx=1e-6))
    with pytest.raises(InputError, match=r"1\.79e\+11 matrix entries; the limits are .* 1e\+09 entries"):
        march_radiation(Hull.default(), [10.0], forward_speed=0.01)
