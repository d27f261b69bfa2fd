"""The outputs people look at (issue 19 §4): the plots of a run and their spectra, the example
configuration and the schema table of ``seakeep simulate --help``, the fit's one-line summary,
and the one default of the fit's tolerance.

Oracles: the sea's encounter spectrum against a JONSWAP written here (its own normalisation to
Hs²/16) carried through the Doppler map's Jacobian; a response spectrum's integral against the
variance of its record; the example file against its own TOML; the fit summary against the
report it summarises."""

import inspect
import math
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import trapezoid

from seakeep.cli.config import SimulationConfig
from seakeep.cli.main import main
from seakeep.cli.parser import build_parser
from seakeep.cli.schema import EXAMPLE, KIND_TEXT, SPEC, default_text
from seakeep.conventions import froude_speed
from seakeep.errors import InputError
from seakeep.hydro import RadiationArrays, hydro_dataset, to_netcdf
from seakeep.retardation import DEFAULT_TOL, RadiationModel, fit_radiation
from seakeep.retardation.model import FitReport
from seakeep.retardation.report import IMPULSE_R2_NOTED, format_r2, summary_line
from seakeep.sim import McapRecorder, Sea, VesselModel, default_vessel, simulate
from seakeep.sim.plot import plot_comparison, plot_run
from seakeep.sim.spectra import encounter_spectrum, record_spectrum, run_spectra

ROOT = Path(__file__).resolve().parents[1]
G = 9.81
SEA = dict(hs=2.5, tp=10.0, gamma=3.3)


def _jonswap(w, hs, tp, gamma):
    """JONSWAP (σ 0.07 / 0.09) normalised here, by its own quadrature, to ∫S dω = Hs²/16."""

    def shape(x):
        wp = 2 * math.pi / tp
        with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
            pm = np.where(x > 0, x**-5.0 * np.exp(-1.25 * (wp / x) ** 4), 0.0)
        sigma = np.where(x <= wp, 0.07, 0.09)
        return pm * gamma ** np.exp(-((x - wp) ** 2) / (2 * sigma**2 * wp**2))

    grid = np.linspace(1e-3, 40.0, 400_001)
    return hs**2 / 16 * shape(np.asarray(w, float)) / trapezoid(shape(grid), grid)


@pytest.fixture(scope="module")
def vessel():
    return default_vessel(forward_speed=froude_speed(0.57, 40.0))


@pytest.fixture(scope="module")
def long_run(vessel):
    points = {"passenger": (10.0, 0.0), "bow": (16.0, 0.0)}
    return simulate(vessel, Sea.jonswap(**SEA), duration=600.0, dt=0.05, seed=1, points=points)


def test_the_sea_spectrum_drawn_is_the_analytic_jonswap_met_at_speed(long_run):
    """Head seas: S_e(ω_e) (1 + 2ωU/g) = S(ω) at ω_e = ω + ω²U/g; the variance is kept."""
    sea = Sea.jonswap(**SEA)
    u = float(long_run.attrs["forward_speed"])
    sp = run_spectra(long_run, sea=sea)
    np.testing.assert_array_equal(sp.sea_spectrum, encounter_spectrum(sea, sp.sea_omega, forward_speed=u))
    w = np.linspace(0.2, 3.0, 300)
    we = w + w**2 * u / G
    met = encounter_spectrum(sea, we, forward_speed=u) * (1 + 2 * w * u / G)
    np.testing.assert_allclose(met, _jonswap(w, **SEA), rtol=1e-4, atol=1e-9 * met.max())
    assert trapezoid(sp.sea_spectrum, sp.sea_omega) == pytest.approx(2.5**2 / 16, rel=2e-3)
    # following and beam seas fold or keep the frequencies; the variance is the sea's all the same
    for beta, spread in ((0.0, None), (math.pi / 2, None), (3 * math.pi / 4, 10.0)):
        s = Sea.jonswap(**SEA, direction=beta, spreading=spread)
        grid = np.linspace(0.0, 12.0, 24_001 if spread is None else 3_001)
        var = trapezoid(encounter_spectrum(s, grid, forward_speed=u), grid)
        assert var == pytest.approx(2.5**2 / 16, rel=0.01), (beta, spread)
    with pytest.raises(InputError, match="regular sea has no spectrum"):
        encounter_spectrum(Sea.regular(amplitude=1.0, omega=1.0), grid, forward_speed=u)


def test_response_spectra_integrate_to_the_variance_of_their_record(long_run):
    """Parseval: the smoothed periodogram of each record drawn (the 540 s after the transient)
    sums to the record's variance — the spectra's 2π, one-sidedness and smoothing lose nothing."""
    sp = run_spectra(long_run)
    k0 = int(round(sp.skipped / 0.05))
    dw = sp.omega[1] - sp.omega[0]
    assert dw == pytest.approx(2 * math.pi / ((long_run.sizes["time"] - k0) * 0.05), rel=1e-12)
    records = {
        "Heave": long_run["position"].sel(dof="Heave").values,
        "Pitch": long_run["position"].sel(dof="Pitch").values,
        "wave_elevation": long_run["wave_elevation"].values,
        "vertical_acceleration at bow": long_run["vertical_acceleration"].sel(point="bow").values,
    }
    for name, x in records.items():
        s, _ = sp.spectra[name]
        assert s.sum() * dw == pytest.approx(np.var(x[k0:]), rel=1e-9), name
        assert np.all(s >= 0)
    assert sp.spectra["Pitch"][1] == "rad" and sp.spectra["Heave"][1] == "m"
    # odd and even record lengths, with and without averaging, columns at once
    x = np.random.default_rng(0).normal(size=(1001, 2))
    for n, bandwidth in ((1001, 0.5), (1000, 0.5), (1000, 1e-9)):
        w, s = record_spectrum(x[:n], 0.1, bandwidth=bandwidth)
        np.testing.assert_allclose(s.sum(axis=0) * (w[1] - w[0]), x[:n].var(axis=0), rtol=1e-12)
        assert w[-1] == pytest.approx(math.pi / 0.1, rel=2 / n)


def test_plots_of_a_log_and_a_comparison(vessel, tmp_path):
    """seakeep replay --plot on a short run's log (the whole record drawn, the sea rebuilt from the
    log), plot_comparison of two runs; too short a run and an unknown point are refused (the
    example's test draws a run from seakeep simulate --plot)."""
    sea = Sea.jonswap(**SEA)
    log = tmp_path / "short.mcap"
    short = simulate(vessel, sea, duration=30.0, dt=0.05, seed=2, recorders=[McapRecorder(log)])
    assert main(["replay", str(log), "--plot", str(tmp_path / "replay.png")]) == 0
    assert (tmp_path / "replay.png").stat().st_size > 20_000
    tabs = simulate(
        vessel, sea, duration=120.0, dt=0.05, seed=1, points={"passenger": (10.0, 0.0)},
        controller=lambda state: [np.radians([5.0, 5.0])],
    )  # fmt: skip
    rest = tabs.copy(data={**{k: v.values for k, v in tabs.data_vars.items()}})
    png = plot_comparison(
        {"held 5 deg": tabs, "copy": rest}, tmp_path / "cmp.png", point="passenger", skip=20.0
    )
    assert png.read_bytes()[:4] == b"\x89PNG"
    with pytest.raises(InputError, match="no point 'helm'"):
        plot_comparison({"a": tabs}, tmp_path / "x.png", point="helm")
    with pytest.raises(InputError, match="at least 40 samples"):
        plot_run(short.isel(time=slice(0, 20)), tmp_path / "x.png")


def test_the_example_configuration_loads_and_runs(tmp_path, capsys):
    """examples/run.toml: what the loader reads is what the file says; a short copy of it runs with
    --plot and writes a run whose tabs are held where the file holds them."""
    import xarray as xr

    path = ROOT / EXAMPLE
    raw = tomllib.loads(path.read_text())
    cfg = SimulationConfig.from_toml(path)
    assert (cfg.vessel.speed_key, cfg.vessel.speed_value) == ("fn", raw["vessel"]["fn"])
    assert cfg.vessel.dofs == tuple(raw["vessel"]["dofs"]) and cfg.sea.kind == raw["sea"]["kind"]
    assert (cfg.sea.hs, cfg.sea.tp, cfg.sea.gamma) == (
        raw["sea"]["hs"],
        raw["sea"]["tp"],
        raw["sea"]["gamma"],
    )
    assert cfg.sea.direction == pytest.approx(math.radians(raw["sea"]["direction_deg"]))
    assert cfg.controller.deflection == pytest.approx(math.radians(raw["controller"]["deflection_deg"]))
    assert cfg.outputs.points == {k: tuple(v) for k, v in raw["outputs"]["points"].items()}
    short = tmp_path / "short.toml"
    short.write_text(path.read_text().replace("duration = 600.0", "duration = 60.0"))
    nc, png = tmp_path / "run.nc", tmp_path / "run.png"
    assert main(["simulate", str(short), "-o", str(nc), "--plot", str(png), "--quiet"]) == 0
    out = capsys.readouterr().out
    assert f"wrote {png}" in out and "vertical acceleration at passenger" in out
    with xr.open_dataset(nc) as run:
        assert run.sizes["time"] == 1201
        np.testing.assert_allclose(run["actuator"].values[-1], cfg.controller.deflection, rtol=1e-9)
    assert png.stat().st_size > 20_000


def test_simulate_help_shows_the_schema_as_a_table():
    """One row per key of the schema, with its type and default, under its table's heading."""
    sub = next(a for a in build_parser()._actions if a.dest == "command").choices["simulate"]
    text = sub.format_help()
    assert EXAMPLE in text and (ROOT / EXAMPLE).is_file()
    lines = text.splitlines()
    for table, keys in SPEC.items():
        head = next(i for i, ln in enumerate(lines) if ln.startswith(f"[{table}]"))
        for key, (kind, _, _) in keys.items():
            cells = (re.escape(key), re.escape(KIND_TEXT[kind]), re.escape(default_text(table, key)))
            row = r"^\s+" + r"\s+".join(cells) + r"\s"
            found = [i for i, ln in enumerate(lines) if re.match(row, ln)]
            assert found and found[0] > head, (table, key)
    assert re.search(r"^\s+duration\s+number > 0\s+600\s", text, re.M)  # a default the loader uses


def _two_dof_dataset():
    """Heave and pitch memories with one resonance each, at rest, on A∞ = 5 and 9."""
    w = np.geomspace(0.4, 10.0, 30)
    s = 1j * w
    k = np.stack([2.0 * s / (s**2 + 1.2 * s + 4.0), 3.0 * s / (s**2 + 0.8 * s + 2.0)], axis=1)
    a = np.zeros((w.size, 2, 2))
    b = np.zeros((w.size, 2, 2))
    for i, a_inf in enumerate((5.0, 9.0)):
        a[:, i, i] = a_inf + k[:, i].imag / w
        b[:, i, i] = k[:, i].real
    return hydro_dataset(RadiationArrays(omega=w, added_mass=a, radiation_damping=b, dofs=("Heave", "Pitch")))


def test_the_fit_summary_quotes_the_kt_r2_the_report_holds(tmp_path, capsys):
    import xarray as xr

    nc, out = tmp_path / "h.nc", tmp_path / "r.nc"
    to_netcdf(_two_dof_dataset(), nc)
    assert main(["fit", str(nc), "-o", str(out)]) == 0
    text = capsys.readouterr().out
    with xr.open_dataset(out) as f:
        model = RadiationModel.from_dataset(f.load())
    line = next(ln for ln in text.splitlines() if "K(t)" in ln and "shared poles" in ln)
    assert f"R² >= {DEFAULT_TOL:g}" in line
    for i, dof in enumerate(model.dofs):
        quoted = float(re.search(rf"K\(t\)[^;]*\b{dof} (-?\d+\.\d+)", line).group(1))
        r2 = float(model.report.impulse_r2[i, i])
        assert quoted <= r2 < quoted + 1e-4 and format_r2(r2) == f"{quoted:.4f}", (dof, quoted, r2)
    # a poor kernel is quoted as it is, and flagged; a near-perfect R² is never rounded up to 1
    eye = np.eye(2, dtype=bool)
    rep = FitReport(
        order=8, n_poles=4, r2_added_mass=np.where(eye, 0.99996, np.nan),
        r2_damping=np.where(eye, 0.9992, np.nan), max_pole_real=-0.21, passivity_margin=-0.1,
        band=(0.5, 9.0), low_frequency="", added_mass_inf_spread=np.eye(2),
        kramers_kronig_residual=np.eye(2), impulse_r2=np.diag([0.731, -0.104]),
    )  # fmt: skip
    line = summary_line(rep, ("Heave", "Pitch"))
    assert "A >= 0.9999" in line and "B >= 0.9992" in line and "1.0000" not in line
    assert "K(t) Heave 0.7310, Pitch -0.1040" in line and f"below {IMPULSE_R2_NOTED:g}" in line


def test_one_default_tolerance_for_fit_and_build():
    sub = next(a for a in build_parser()._actions if a.dest == "command").choices["fit"]
    assert f"default {DEFAULT_TOL:g}" in " ".join(sub.format_help().split())
    assert inspect.signature(fit_radiation).parameters["tol"].default == DEFAULT_TOL
    assert inspect.signature(VesselModel.build).parameters["fit_tol"].default == DEFAULT_TOL
