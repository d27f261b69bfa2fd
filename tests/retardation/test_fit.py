"""Retardation functions and state-space radiation models.

Oracles:
- an analytic 2×2 heave–pitch system built from a known rational K̂(s) (coupled, with the
  antisymmetric B∞ and the C∞ of forward speed): the fit must give back A∞, B∞, C∞, K(t) and
  the frequency response (the issue's round trip);
- the same at U = 0, where K̂(0) = 0 and B∞ = C∞ = 0 hold exactly;
- the direct convolution of K(t) (the slow exact reference) against the state-space memory;
- properties of the default vessel's STF and 2.5D data: R² of the fit, stable poles, passivity
  at U = 0 when enforced, and the force-to-motion response of the model against that of the raw
  A(ω), B(ω) (Perez & Fossen's check).
"""

import math
import warnings

import numpy as np
import pytest
import xarray as xr
from scipy.linalg import block_diag
from scipy.signal import StateSpace as SciSS
from scipy.signal import lsim

from seakeep.hydro import Hull, RadiationArrays, default_mass_properties, hydro_dataset, rao, solve
from seakeep.retardation import (
    RadiationModel,
    StateSpace,
    asymptotics,
    convolve_memory,
    fit_radiation,
    impulse_response,
    radiation_data,
)
from seakeep.retardation.model import r_squared


def _pair(sig, om):
    return np.array([[sig, -om], [om, sig]])


def _analytic(u):
    """K̂(s) = C (sI − A)⁻¹ B, coupled heave–pitch. With speed: two resonant pairs and a real pole,
    arbitrary couplings. At rest: Σ R_k s/(s² + 2ζ_k ω_k s + ω_k²) with R_k symmetric positive
    definite — passive, K̂(0) = 0, as a body at rest must be."""
    if u:
        a = block_diag(_pair(-0.6, 1.8), _pair(-1.5, 4.0), np.array([[-2.5]]))
        b = np.array([[1.0, 0.3], [0.0, 0.0], [0.2, 1.0], [0.0, 0.0], [0.5, -0.4]])
        c = np.array([[2.0, 1.0, 0.5, -0.3, 1.2], [0.4, -0.8, 1.5, 0.9, 0.6]])
    else:
        blocks, bs, cs = [], [], []
        for wk, zk, rk in ((1.8, 0.3, [[2.0, 0.6], [0.6, 1.0]]), (4.0, 0.4, [[1.0, -0.3], [-0.3, 1.5]])):
            one = np.array([[0.0, 1.0], [-(wk**2), -2 * zk * wk]])
            blocks.append(np.kron(np.eye(2), one))
            bs.append(np.kron(np.eye(2), np.array([[0.0], [1.0]])))
            cs.append(np.kron(np.array(rk), np.array([[0.0, 1.0]])))
        a, b, c = block_diag(*blocks), np.vstack(bs), np.hstack(cs)
    true = StateSpace(a, b, c, np.zeros((2, 2)))
    w = np.geomspace(0.2, 20.0, 60)
    k = true.transfer(1j * w)
    ainf = np.array([[5.0, 0.8], [0.6, 3.0]])
    binf = np.array([[0.5, 0.9], [-0.9, 0.4]]) if u else np.zeros((2, 2))
    cinf = np.array([[0.0, 2.0], [0.0, 1.5]]) if u else np.zeros((2, 2))
    am = ainf[None] - cinf[None] / w[:, None, None] ** 2 + k.imag / w[:, None, None]
    bm = binf[None] + k.real
    ds = hydro_dataset(
        RadiationArrays(omega=w, added_mass=am, radiation_damping=bm, dofs=("Heave", "Pitch")),
        forward_speed=u,
    )
    return dict(true=true, w=w, ainf=ainf, binf=binf, cinf=cinf, a=am, b=bm, ds=ds)


@pytest.mark.parametrize("u", [3.0, 0.0], ids=["speed", "rest"])
def test_analytic_round_trip(u):
    """A∞ within 0.5 %, B∞ and C∞ within 1 % of the largest entry, K(t) R² ≥ 0.999 against the
    known C e^{At} B, the frequency response within 1 % on the band; stable poles."""
    sysd = _analytic(u)
    model = fit_radiation(sysd["ds"])
    np.testing.assert_allclose(model.added_mass_inf, sysd["ainf"], rtol=5e-3)
    np.testing.assert_allclose(
        model.damping_inf, sysd["binf"], atol=0.01 * np.abs(sysd["binf"]).max() + 1e-12
    )
    np.testing.assert_allclose(
        model.stiffness_inf, sysd["cinf"], atol=0.01 * max(np.abs(sysd["cinf"]).max(), 1.0)
    )
    t = np.linspace(0.0, 20.0, 401)
    r2 = r_squared(sysd["true"].impulse(t), model.memory.impulse(t))
    assert np.all(r2 >= 0.999), r2
    a, b = model.frequency_response(sysd["w"])
    assert np.abs(a - sysd["a"]).max() <= 0.01 * np.abs(sysd["a"]).max()
    assert np.abs(b - sysd["b"]).max() <= 0.01 * np.abs(sysd["b"]).max()
    assert model.report.max_pole_real < 0
    assert np.all(np.linalg.eigvals(model.memory.A).real < 0)
    if u == 0.0:  # K̂(0) = 0 exactly at rest
        assert np.abs(model.memory.transfer(np.array([1e-9j]))).max() < 1e-6 * np.abs(sysd["b"]).max()


def test_impulse_response_of_the_data_is_the_known_kernel():
    """K(t) by the cosine transform of B − B∞ (with the tail beyond the data) against C e^{At} B:
    R² ≥ 0.999 on the diagonal (the couplings' smaller kernels ≥ 0.99)."""
    sysd = _analytic(3.0)
    t = np.linspace(0.0, 20.0, 401)
    k = impulse_response(sysd["ds"], t)
    assert k.dims == ("time", "influenced_dof", "radiating_dof")
    r2 = r_squared(sysd["true"].impulse(t), k.values)
    assert np.all(np.diag(r2) >= 0.999) and np.all(r2 >= 0.99), r2


def test_ogilvie_asymptotics_of_the_analytic_system():
    sysd = _analytic(3.0)
    asy = asymptotics(radiation_data(sysd["ds"]))
    np.testing.assert_allclose(asy.added_mass_inf, sysd["ainf"], rtol=5e-3)
    np.testing.assert_allclose(asy.stiffness_inf, sysd["cinf"], atol=0.01)
    assert np.all(asy.added_mass_inf_spread < 0.01 * np.abs(sysd["ainf"]).max())


def test_state_space_memory_equals_the_direct_convolution():
    """For a velocity record, the memory state's output equals ∫K(t − τ)ẋ(τ)dτ computed directly
    with the model's own kernel — to 0.2 % of its largest value (the trapezoidal rule's error)."""
    model = fit_radiation(_analytic(3.0)["ds"])
    dt, nt = 0.01, 3000
    t = np.arange(nt) * dt
    rng = np.random.default_rng(7)
    v = np.stack([np.sin(1.3 * t) + 0.3 * np.sin(4.1 * t + 1), np.cos(2.2 * t) * (1 - np.exp(-t))], axis=1)
    v = v + 0.05 * rng.standard_normal(v.shape).cumsum(axis=0) * dt
    v[0] = 0.0
    mem = model.memory
    _, y, _ = lsim(SciSS(mem.A, mem.B, mem.C, mem.D), v, t, interp=True)
    k = mem.impulse(t)
    conv = convolve_memory(k, v, dt)
    assert np.abs(y - conv).max() <= 2e-3 * np.abs(conv).max()


@pytest.fixture(scope="module")
def stf_default():
    hull = Hull.default()
    u = 0.57 * math.sqrt(9.81 * hull.length)
    w = np.geomspace(1.0, 30.0, 40)
    ds = solve(
        hull,
        forward_speed=u,
        omega=w,
        wave_omega=np.linspace(2.5, 8.0, 23),
        wave_direction=[math.pi],
        theory="stf",
    )
    return dict(hull=hull, u=u, w=w, ds=ds, model=fit_radiation(ds))


def test_default_vessel_stf_fit(stf_default):
    """All five DOFs: R² ≥ 0.99 on the diagonal (the default tol asks 0.999), ≥ 0.95 on the
    couplings (A and B), stable poles with margin; the symmetric/antisymmetric decoupling kept
    (zero entries stay zero)."""
    m = stf_default["model"]
    rep = m.report
    diag = np.eye(5, dtype=bool)
    for r2 in (rep.r2_added_mass, rep.r2_damping):
        assert np.all(r2[diag] >= 0.99), r2
        assert np.all(r2[~diag][np.isfinite(r2[~diag])] >= 0.95), r2
    assert rep.max_pole_real < -0.01 * stf_default["w"][0] * 0.99
    a, b = m.frequency_response(stf_default["w"])
    heave, sway = m.dofs.index("Heave"), m.dofs.index("Sway")
    assert np.all(a[:, heave, sway] == 0) and np.all(b[:, sway, heave] == 0)
    assert rep.order == m.memory.A.shape[0]


def test_force_to_motion_response_of_the_model_matches_the_raw_data(stf_default):
    """Heave and pitch RAOs in head seas with the model's A(ω), B(ω) against the raw data's:
    within 2 % in amplitude over the wave band (ω = 2.5 … 8 rad/s, encounter 4 … 24 rad/s)."""
    ds, m = stf_default["ds"], stf_default["model"]
    mass = default_mass_properties()
    raw = rao(ds, mass)
    mod = rao(m.applied_to(ds), mass)
    for dof in ("Heave", "Pitch"):
        x0 = np.abs(raw.sel(dof=dof).values)
        x1 = np.abs(mod.sel(dof=dof).values)
        assert np.all(np.abs(x1 - x0) <= 0.02 * x0.max()), dof


def test_passivity_is_enforced_at_rest_without_spoiling_the_fit():
    """U = 0: the plain fit dips below zero above the band (a margin of −0.03); enforced,
    the symmetric part of Re Z is positive semi-definite from ω₁/100 to 100 ω_N and R² stays
    ≥ 0.99 on the diagonal."""
    hull = Hull.default()
    ds = solve(hull, forward_speed=0.0, omega=np.geomspace(1.0, 30.0, 40), theory="stf")
    m = fit_radiation(ds, enforce_passivity=True)
    assert m.report.passivity_enforced
    assert m.report.passivity_margin >= -1e-8
    diag = np.eye(5, dtype=bool)
    assert np.all(m.report.r2_added_mass[diag] >= 0.99) and np.all(m.report.r2_damping[diag] >= 0.99)


def test_2p5d_fit_gives_no_weight_below_the_validity_limit():
    """The 2.5D data below τ = 1/4 are masked: the fit leaves them out (reported), reaches
    R² ≥ 0.999 on the valid band (all five DOFs), its diagonal damping there is constrained
    to be ≥ 0 and its memory added mass there stays of the size of the valid band's."""
    hull = Hull.default()
    u = 0.57 * math.sqrt(9.81 * hull.length)
    w = np.geomspace(0.5, 30.0, 40)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the mask warning of the 2.5D theory
        d25 = solve(hull, forward_speed=u, omega=w, theory="2.5d-linear")
    valid = d25["valid"].values
    assert not valid.all()
    m = fit_radiation(d25)
    assert "weight 0" in m.report.low_frequency
    assert m.report.band[0] == pytest.approx(w[valid][0])
    assert np.all(np.diag(m.report.r2_added_mass) >= 0.999) and np.all(np.diag(m.report.r2_damping) >= 0.999)
    assert m.report.max_pole_real < 0
    a, b = m.frequency_response(w[~valid])
    assert np.all(np.einsum("wii->wi", b) >= -1e-9 * np.abs(d25["radiation_damping"].values).max())
    assert "constrained >= 0" in m.report.low_frequency

    # the memory's added mass there (A − A∞ + C∞/ω²; C∞/ω² is the speed's stiffness) stays bounded
    def mem(aa, ww):
        return np.einsum("wii->wi", aa - m.added_mass_inf + m.stiffness_inf / ww[:, None, None] ** 2)

    a_valid = np.abs(mem(d25["added_mass"].values[valid], w[valid])).max(axis=0)
    assert np.all(np.abs(mem(a, w[~valid])) <= 3 * a_valid)


def test_model_round_trips_through_netcdf(tmp_path):
    m = fit_radiation(_analytic(3.0)["ds"])
    path = tmp_path / "radiation.nc"
    m.to_dataset().to_netcdf(path)
    with xr.open_dataset(path) as f:
        back = RadiationModel.from_dataset(f.load())
    w = np.geomspace(0.3, 10, 7)
    for x, y in zip(m.frequency_response(w), back.frequency_response(w)):
        np.testing.assert_allclose(x, y, rtol=1e-12)
    assert back.report.order == m.report.order and back.dofs == m.dofs
    with pytest.raises(ValueError, match="not a seakeep radiation model"):
        RadiationModel.from_dataset(xr.Dataset())


@pytest.mark.parametrize(
    "case, match",
    [
        ("nan", "NaN"),
        ("unsorted", "unsorted"),
        ("duplicate", "duplicate"),
        ("few", "at least 8"),
        ("negative", "negative diagonal damping"),
    ],
)
def test_bad_input_is_refused(case, match):
    sysd = _analytic(0.0)
    w, a, b = sysd["w"].copy(), sysd["a"].copy(), sysd["b"].copy()
    if case == "nan":
        a[3, 0, 0] = np.nan
    elif case == "unsorted":
        w[[4, 5]] = w[[5, 4]]
    elif case == "duplicate":
        w[5] = w[4]
    elif case == "few":
        w, a, b = w[:5], a[:5], b[:5]
    elif case == "negative":
        b[10, 1, 1] = -abs(b[10, 1, 1]) - 1.0
    try:
        ds = hydro_dataset(
            RadiationArrays(omega=w, added_mass=a, radiation_damping=b, dofs=("Heave", "Pitch"))
        )
    except ValueError as err:  # the dataset builder may already refuse it
        assert match.split()[0].lower() in str(err).lower() or case in ("unsorted", "duplicate", "nan")
        return
    with pytest.raises(ValueError, match=match):
        fit_radiation(ds)
