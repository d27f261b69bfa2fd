"""Against another code: Capytaine (3D BEM, zero speed) for a box barge and a Wigley hull.

What is compared: heave added mass A33 and damping B33 of the whole hull at zero speed, from
seakeep's strip theory (2D sections integrated along the hull: at U = 0 STF and the ordinary
strip method coincide) and from Capytaine's 3D panel method with lids against irregular
frequencies (meshes in tests/hydro/capytaine_cases.py, converged to about 1 %). Strip theory
neglects the 3D flow at the ends, so agreement is expected for slender hulls (L/B = 10 here)
at mid frequencies (ω√(L/g) = 3 … 5), to 10 % as the issue asks; damping where it has fallen
below a tenth of its peak over the band is compared to 10 % of that peak. (At ω√(L/g) = 2.5 the
Wigley's strip A33 is 19 % low: the 2D low-frequency logarithm that 3D flow does not have.)
Also: ``from_capytaine`` on a real Capytaine diffraction result gives the same head-sea heave
excitation, in magnitude and in phase (e^{-iωt} → e^{+iωt}), as seakeep's strip excitation of
the same box, for waves longer than the box.
"""

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("capytaine", reason="Capytaine is in the test extra: pip install -e '.[test]'")

from seakeep.hydro import Hull, from_capytaine, solve  # noqa: E402

G = 9.81


def _cases():
    path = Path(__file__).with_name("capytaine_cases.py")
    spec = importlib.util.spec_from_file_location("capytaine_cases", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


L = 2.0
NONDIM = np.array([3.0, 3.5, 4.0, 4.5, 5.0])  # omega sqrt(L/g)
OMEGA = NONDIM * math.sqrt(G / L)


def _compare(ours, theirs):
    a_ours = ours.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    b_ours = ours.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
    a_cpt = theirs.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    b_cpt = theirs.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
    np.testing.assert_allclose(a_ours, a_cpt, rtol=0.10)
    np.testing.assert_allclose(b_ours, b_cpt, rtol=0.10, atol=0.10 * b_cpt.max())
    return a_ours, a_cpt, b_ours, b_cpt


def test_box_barge_heave_against_capytaine():
    cases = _cases()
    b, t = 0.2, 0.1
    cds = cases.box_barge(OMEGA, length=L, beam=b, draft=t, dofs=("Heave",))
    theirs = from_capytaine(cds)
    hull = Hull.prismatic(section="rectangle", beam=b, draft=t, length=L, n_stations=21)
    ours = solve(hull, forward_speed=0.0, omega=OMEGA, dofs=("Heave", "Pitch"), n_panels=24)
    _compare(ours, theirs)


def test_wigley_heave_against_capytaine():
    cases = _cases()
    b, t = 0.2, 0.125
    cds = cases.wigley(OMEGA, length=L, beam=b, draft=t, dofs=("Heave",))
    theirs = from_capytaine(cds)
    hull = Hull.wigley(length=L, beam=b, draft=t, n_stations=31)
    ours = solve(hull, forward_speed=0.0, omega=OMEGA, dofs=("Heave", "Pitch"), n_panels=24)
    _compare(ours, theirs)


def test_from_capytaine_converts_a_real_diffraction_result():
    import xarray as xr

    cases = _cases()
    b, t = 0.2, 0.1
    # waves longer than the box (kL/2 < pi): away from the cancellation of the heave force
    # along the length, where a relative comparison means nothing
    w = np.array([1.0, 1.5, 2.0]) * math.sqrt(G / L)
    rad = cases.box_barge(w, length=L, beam=b, draft=t, dofs=("Heave", "Pitch"))
    dif = cases.diffraction_box(w, beta=math.pi, length=L, beam=b, draft=t, dofs=("Heave", "Pitch"))
    cds = xr.merge([rad, dif], compat="override", combine_attrs="drop_conflicts")
    ds = from_capytaine(cds)
    assert ds.added_mass.dims == ("omega", "influenced_dof", "radiating_dof")
    assert ds.excitation_force.dims == ("wave_omega", "wave_direction", "influenced_dof")
    assert list(ds.influenced_dof.values) == ["Heave", "Pitch"]
    # the reader conjugates: Capytaine's e^{-iωt} amplitude becomes our e^{+iωt} one
    raw = cds["excitation_force"].sel(influenced_dof="Heave").values[:, 0]
    np.testing.assert_allclose(ds.excitation_force.sel(influenced_dof="Heave").values[:, 0], np.conj(raw))
    hull = Hull.prismatic(section="rectangle", beam=b, draft=t, length=L, n_stations=21)
    ours = solve(
        hull,
        forward_speed=0.0,
        omega=np.linspace(1.0, 20.0, 12),
        wave_omega=w,
        wave_direction=[math.pi],
        n_panels=24,
    )
    f_ours = ours.excitation_force.sel(influenced_dof="Heave").values[:, 0]
    f_cpt = ds.excitation_force.sel(influenced_dof="Heave").values[:, 0]
    np.testing.assert_allclose(np.abs(f_ours), np.abs(f_cpt), rtol=0.10)
    dphase = np.angle(f_ours / f_cpt)
    assert np.all(np.abs(dphase) < math.radians(10)), np.degrees(dphase)
