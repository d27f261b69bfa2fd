"""The build cache of :meth:`~seakeep.sim.VesselModel.build`: the hydro dataset and the fitted
radiation model of a vessel, on disk under a hash of every input (:func:`cache_key`) in
:func:`cache_dir`, solved and fitted (:func:`hydro_and_fit`) when not there.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import seakeep
from seakeep.hydro import solve
from seakeep.hydro.dataset import load, to_netcdf
from seakeep.retardation import RadiationModel, fit_radiation, strip_speed_model

__all__ = ["cache_dir", "cache_key", "CACHE_LAYOUT", "FrequencyGrid", "hydro_and_fit", "FIT_MAX_ORDER"]

#: The most poles of a vessel's radiation fit (``VesselModel.build`` and ``from_hydro``).
FIT_MAX_ORDER = 40


def cache_dir() -> Path:
    """Where built vessels are cached: ``$SEAKEEP_CACHE`` or ``~/.cache/seakeep``."""
    return Path(os.environ.get("SEAKEEP_CACHE", Path.home() / ".cache" / "seakeep"))


#: Bumped when what the cache holds for the same inputs changes (2: STF by speed operators; 3:
#: no C∞ in the columns of surge and sway).
CACHE_LAYOUT = 3


def cache_key(hull, mass, u, theory, dofs, w, ww, beta, rho, g, fit_tol) -> str:
    """The cache folder's name: a hash of the hull, the mass, every build input and the package
    version."""
    h = hashlib.sha256()
    for s in hull.sections:
        h.update(np.asarray([s.x, s.deck], float).tobytes())
        h.update(np.asarray(s.y, float).tobytes())
        h.update(np.asarray(s.z, float).tobytes())
    h.update(np.asarray(mass.mass_matrix, float).tobytes())
    h.update(json.dumps([seakeep.__version__, CACHE_LAYOUT, u, theory, list(dofs), rho, g, fit_tol]).encode())
    for a in (w, ww, beta):
        h.update(np.asarray(a, float).tobytes())
    return h.hexdigest()[:24]


@dataclass(frozen=True)
class FrequencyGrid:
    """The frequency and heading grids of a build: radiation ``omega`` (encounter), excitation
    ``wave_omega`` and ``headings`` (increasing: the interpolation grid) [rad/s, rad]."""

    omega: np.ndarray
    wave_omega: np.ndarray
    headings: np.ndarray

    @classmethod
    def of(cls, hull, u, *, omega, wave_omega, headings, g) -> "FrequencyGrid":
        scale = math.sqrt(hull.length / g)
        ww = np.geomspace(0.4, 3.8, 50) / scale if wave_omega is None else np.asarray(wave_omega, float)
        # the radiation grid covers every encounter frequency of the wave grid (head seas the highest)
        we_max = float(ww.max() + ww.max() ** 2 * u / g)
        w = np.geomspace(0.3 / scale, 1.05 * we_max, 60) if omega is None else np.asarray(omega, float)
        return cls(omega=w, wave_omega=ww, headings=np.unique(np.atleast_1d(np.asarray(headings, float))))


def hydro_and_fit(
    hull,
    mass,
    u,
    theory,
    dofs,
    grid: FrequencyGrid,
    *,
    rho,
    g,
    fit_tol,
    cache,
    progress,
    interaction=None,
    steady_theory="linear",
):
    """The hydro dataset and the radiation model: from the build cache, or solved, fitted and
    written to it; ``interaction`` and ``steady_theory`` are :func:`~seakeep.hydro.solve`'s."""
    named = theory if interaction is None else f"{theory}+{interaction}+{steady_theory}"
    key = cache_key(hull, mass, u, named, dofs, grid.omega, grid.wave_omega, grid.headings, rho, g, fit_tol)
    folder = cache_dir() / key
    if cache and (folder / "hydro.nc").exists() and (folder / "radiation.nc").exists():
        return load(folder / "hydro.nc"), RadiationModel.from_netcdf(folder / "radiation.nc")
    with warnings.catch_warnings():
        # the 2.5D theory's τ ≤ 1/4 frequencies are in ds.valid, and the fit gives them no weight
        warnings.filterwarnings("ignore", message=r".*tau = omega U / g.*")
        ds = solve(
            hull,
            forward_speed=u,
            omega=grid.omega,
            wave_omega=grid.wave_omega,
            wave_direction=grid.headings,
            theory=theory,
            rho=rho,
            g=g,
            dofs=dofs,
            interaction=interaction,
            steady_theory=steady_theory,
            progress=progress,
        )
    if theory == "stf":
        # STF at speed from zero-speed kernels and its exact speed operators (causal)
        rest = solve(
            hull,
            forward_speed=0.0,
            omega=grid.omega,
            theory="stf",
            rho=rho,
            g=g,
            dofs=dofs,
            keep_sections=True,
        )
        model = strip_speed_model(rest, forward_speed=u, tol=fit_tol, max_order=FIT_MAX_ORDER)
    else:
        model = fit_radiation(ds, tol=fit_tol, max_order=FIT_MAX_ORDER)
    if cache:
        folder.mkdir(parents=True, exist_ok=True)
        to_netcdf(ds, folder / "hydro.nc")
        model.to_netcdf(folder / "radiation.nc")
    return ds, model
