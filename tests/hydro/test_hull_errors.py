"""Each kind of bad hull input gives its own clear error, naming what was wrong and where."""

import math

import numpy as np
import pytest

from seakeep.errors import HullFileError, HullGeometryError, InputError, UnknownOptionError
from seakeep.hydro import Hull, Section

GOOD = dict(y=[0.0, 0.5, 0.5], z=[-0.5, -0.4, 0.3])


def _hull(*sections):
    return Hull(sections=tuple(sections))


def _sec(x, y=GOOD["y"], z=GOOD["z"], deck=math.nan):
    return Section(x=x, y=y, z=z, deck=deck)


def test_good_hull_builds():
    assert len(_hull(_sec(0.0), _sec(1.0)).sections) == 2


@pytest.mark.parametrize(
    "sections, match",
    [
        ((_sec(0.0), _sec(1.0), _sec(0.5)), r"not strictly increasing.*station 2 \(x = 0\.5 m\)"),
        ((_sec(0.0), _sec(0.0)), r"not strictly increasing.*station 1"),
        ((_sec(0.0), _sec(1.0, y=[0.1, 0.5, 0.5])), r"station 1 \(x = 1 m\): the section is open"),
        ((_sec(0.0), _sec(1.0, y=[0.0, 0.5, 0.0, 0.5], z=[-0.5, -0.2, -0.2, -0.3])), "self-intersecting"),
        (
            (_sec(0.0), _sec(1.0, deck=0.1)),
            r"station 1 \(x = 1 m\) point 2 \(z = 0\.3 m\) is above the deck line",
        ),
        ((_sec(0.0), _sec(1.0, y=[0.0, np.nan, 0.5])), r"station 1 \(x = 1 m\) point 1 has a non-finite"),
        ((_sec(0.0), _sec(1.0, y=[0.0, -0.5, 0.5])), r"point 1 has y = -0\.5 m < 0"),
        ((_sec(0.0), _sec(1.0, z=[-0.5, 0.2, 0.1])), r"z decreases from point 1"),
        ((_sec(0.0), _sec(1.0, y=[0.0, 0.5, 0.5], z=[-0.5, 0.3, 0.3])), r"points 1 and 2 coincide"),
        ((_sec(0.0),), "at least 2 stations"),
        ((_sec(0.0), _sec(1.0, y=[0.0], z=[0.0])), "at least 2 points"),
    ],
)
def test_bad_geometry_names_station_and_point(sections, match):
    with pytest.raises(HullGeometryError, match=match):
        _hull(*sections)


def test_submerged_deck_is_an_error_not_a_clipped_value():
    hull = Hull.wigley(length=2.0, beam=0.2, draft=0.1, freeboard=0.05)
    with pytest.raises(HullGeometryError, match="above the deck"):
        hull.wetted(heave=-0.2)


def test_bad_attitude_and_waterline():
    hull = Hull.default()
    with pytest.raises(InputError, match="finite"):
        hull.wetted(heave=math.nan)
    with pytest.raises(InputError, match="pi/4"):
        hull.wetted(pitch=1.0)
    with pytest.raises(InputError, match="covers"):
        hull.wetted(waterline=([0.0, 0.5], [0.0, 0.0]))
    with pytest.raises(InputError, match="NaN"):
        hull.wetted(waterline=(hull.x, np.full(hull.x.shape, np.nan)))


@pytest.mark.parametrize(
    "call, err, match",
    [
        (
            lambda: Hull.wigley(length=-1.0, beam=0.2, draft=0.1),
            InputError,
            r"length must be a finite number > 0",
        ),
        (
            lambda: Hull.prismatic(section="circle", beam=1, draft=0.5, length=1),
            UnknownOptionError,
            r"'semicircle', 'rectangle', 'lewis'",
        ),
        (
            lambda: Hull.prismatic(section="semicircle", beam=1, draft=0.4, length=1),
            InputError,
            "draft = beam/2",
        ),
        (lambda: Hull.prismatic(section="lewis", beam=1, draft=0.4, length=1), InputError, "needs sigma"),
        (
            lambda: Hull.prismatic(section="lewis", beam=1, draft=0.4, length=1, sigma=0.2),
            HullGeometryError,
            "not a valid section",
        ),
        (lambda: Hull.journee_wigley(5), InputError, "1..4"),
        (lambda: Hull.default(scale=0), InputError, "scale"),
        (lambda: Hull.flat_plate(length=1.0, draft=0.0), InputError, "draft"),
    ],
)
def test_bad_constructor_arguments(call, err, match):
    with pytest.raises(err, match=match):
        call()


HEADER = 'format = "seakeep-hull"\nversion = 1\n'
STATIONS = (
    "[[station]]\nx = 0.0\npoints = [[0.0, -0.5], [0.5, 0.3]]\n"
    "[[station]]\nx = 1.0\npoints = [[0.0, -0.5], [0.5, 0.3]]\n"
)


@pytest.mark.parametrize(
    "text, match",
    [
        ("this is = not [toml", "is not a TOML hull offsets file"),
        ('format = "other"\nversion = 1\n' + STATIONS, "expected format = 'seakeep-hull'"),
        (
            HEADER + "[hull]\nunits = 'furlong'\n" + STATIONS,
            r"units = 'furlong' is not allowed; expected one of 'm', 'cm'",
        ),
        (HEADER + "[hull]\nlenght = 2.0\n" + STATIONS, r"unknown key\(s\) lenght"),
        (HEADER + "[hull]\nz_reference = 'baseline'\ndraft = -0.1\n" + STATIONS, "negative or zero"),
        (HEADER + "[hull]\nz_reference = 'baseline'\n" + STATIONS, "needs draft"),
        (HEADER + "[hull]\ndraft = 0.1\n" + STATIONS, "only read with z_reference = 'baseline'"),
        (HEADER + STATIONS.replace("x = 1.0", "x = -1.0"), r"station 1: x = -1 m does not increase"),
        (HEADER + STATIONS.replace("x = 1.0", "x = nan"), "not finite"),
        (HEADER + STATIONS.replace("x = 1.0\n", ""), "missing key 'x'"),
        (HEADER + STATIONS.replace("[[0.0, -0.5], [0.5, 0.3]]", "[[0.0], [0.5]]", 1), r"\[y, z\] pairs"),
        (HEADER + "[hull]\ntransom = false\n" + STATIONS, "transom = false but the aftmost station"),
        (HEADER + STATIONS[: STATIONS.index("[[station]]", 5)], "at least 2"),
    ],
)
def test_bad_hull_files(tmp_path, text, match):
    path = tmp_path / "hull.toml"
    path.write_text(text)
    with pytest.raises(HullFileError, match=match):
        Hull.from_file(path)


def test_bad_offsets_in_a_file_name_the_station_and_point(tmp_path):
    path = tmp_path / "hull.toml"
    path.write_text(HEADER + STATIONS.replace("[[0.0, -0.5], [0.5, 0.3]]", "[[0.0, -0.5], [0.5, nan]]", 1))
    with pytest.raises(HullGeometryError, match=r"station 0 \(x = 0 m\) point 1 has a non-finite"):
        Hull.from_file(path)
    path.write_text(HEADER + "[hull]\n" + STATIONS.replace("x = 1.0\n", "x = 1.0\ndeck = 0.1\n"))
    with pytest.raises(HullGeometryError, match=r"station 1 .* above the deck line"):
        Hull.from_file(path)


def test_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError):
        Hull.from_file(tmp_path / "nope.toml")


def test_all_input_errors_are_value_errors():
    with pytest.raises(ValueError):
        Hull.wigley(length=0.0, beam=0.2, draft=0.1)
