"""seakeep.retardation — retardation functions K(t), A∞ and state-space radiation models.

Public names
------------
fit_radiation, RadiationModel, StateSpace, FitReport, DEFAULT_TOL
    A stable MIMO state-space model of the radiation memory fitted to a hydro dataset, with
    A∞, B∞, C∞ and a report (order, R² per entry, poles, passivity, band); the R² a fit reaches
    by default (also ``seakeep fit --tol`` and ``VesselModel.build``'s ``fit_tol``).
impulse_response, asymptotics, radiation_data
    K(t) of every entry; A∞ by Ogilvie's relation, B∞, C∞ and the damping's tail; the checked
    radiation arrays of a hydro dataset that both start from.
strip_speed_model, stf_at_speed
    STF at forward speed from zero-speed kernels and STF's exact speed operators (causal).
convolve_memory
    The direct convolution ∫K(t − τ) ẋ(τ) dτ, the slow exact reference.

Modules
-------
impulse (K(t), asymptotics), model (the model's data objects, NetCDF), fit (the identification),
report (the fit report and its one-line summary), vectfit (vector fitting with common poles),
passivity (the check and the least-change correction), speed (STF at speed), convolution, plot
(:func:`~seakeep.retardation.plot.plot_fit`).

It imports :mod:`seakeep.hydro` and the root only.
"""

from seakeep.retardation.convolution import convolve_memory
from seakeep.retardation.fit import DEFAULT_TOL, fit_radiation
from seakeep.retardation.impulse import asymptotics, impulse_response, radiation_data
from seakeep.retardation.model import FitReport, RadiationModel, StateSpace
from seakeep.retardation.speed import stf_at_speed, strip_speed_model

__all__ = [
    "fit_radiation",
    "RadiationModel",
    "StateSpace",
    "FitReport",
    "DEFAULT_TOL",
    "impulse_response",
    "asymptotics",
    "radiation_data",
    "convolve_memory",
    "strip_speed_model",
    "stf_at_speed",
]
