"""Strip theory at forward speed in the time domain: zero-speed kernels and exact speed operators.

STF's coefficients at speed are not the transform of a causal kernel one can fit: A(ω) grows like
(U/ω)² A⁰ and B like (U/ω)² B⁰ towards ω = 0, and rational fits of them extrapolate into
negative damping (docs/validation.md §6 keeps the record). But the STF operator factors exactly
(:func:`seakeep.hydro.strip.speed_coupling`):

    T(ω) = −(iω + U Q) 𝓜⁰(ω) (iω + U L) − U 𝓔(ω) (iω + U L),       F = T η,

with 𝓜⁰ = A⁰ + B⁰/(iω) the hull at rest and 𝓔 the same of the end sections (transom minus bow).
Both are zero-speed radiation impedances divided by iω — passive, and fitted as usual
(:func:`~seakeep.retardation.fit_radiation`, K̂(0) = 0): 𝓜⁰(s) = A∞⁰ + G(s),
G(s) = K̂(s)/s = C A⁻¹ (sI − A)⁻¹ B (as C A⁻¹ B = −K̂(0) = 0). With the memory driven by the
hull's relative velocity v = ẋ + U L x the force −F is

    A∞⁰ ẍ + U (A∞⁰ L + Q A∞⁰ + 𝓔∞) ẋ + U² (Q A∞⁰ + 𝓔∞) L x + (C + U Q C A⁻¹) ξ + U C_e A_e⁻¹ ξ_e,
    ξ' = A ξ + B v,   ξ_e' = A_e ξ_e + B_e v,

that is A∞ = A∞⁰, B∞ = U(A∞⁰L + QA∞⁰ + 𝓔∞), C∞ = U²(QA∞⁰ + 𝓔∞)L and a memory with a position
input: STF at speed, exactly up to the zero-speed fits, and causal by construction.

One term is changed, below the band. The U² memory terms, U² Q G(s) L x and U² G_e(s) L x, are
quasi-static stiffnesses: the Munk moment and the transom lift of a pitched hull in the stream,
with the 2D sections' added mass at the frequency of the motion. That added mass grows like
ln(1/ω) as ω → 0 — a 2D artefact (a 3D hull's is finite) — and at Fn 0.57 the default vessel's
U² A33⁰(ω₁) already reaches 0.9 C55: realised exactly, the model diverges in pitch (a real root
+0.022 1/s; holding A⁰ at its ω₁ value instead leaves a slow growing oscillation). These two terms
are passed through the high-pass s/(s + ω_c), ω_c = :data:`FADE` ω₁ (ω₁ the lowest frequency of
the data): their static limit becomes the A∞ one (Fossen 2005's choice for every speed term),
while above the band's lowest frequencies they are STF's to within ω_c/ω. The U-linear
terms are exact.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError
from seakeep.hydro.dataset import RadiationArrays, hydro_dataset
from seakeep.hydro.strip import speed_coupling
from seakeep.retardation.fit import fit_radiation
from seakeep.retardation.model import FitReport, RadiationModel, StateSpace, r_squared
from seakeep.retardation.passivity import passivity_margin

xr = lazy.module("xarray")
linalg = lazy.module("scipy.linalg")

__all__ = ["strip_speed_model", "stf_at_speed", "FADE"]

#: ω_c/ω₁ of the high-pass s/(s + ω_c) on the U² memory terms (see the module docstring).
FADE = 0.3


def _end_impedances(rest: xr.Dataset) -> list:
    """(sign, A, B) of the end stations: the aft one with +, the forward one with − (skipped
    where the section is closed, as at a normal bow)."""
    x = rest["x"].values
    sa = rest["section_added_mass"].values
    sb = rest["section_radiation_damping"].values
    scale = max(float(np.abs(sa).max()), 1e-300)
    out = []
    for sign, i in ((1.0, int(np.argmin(x))), (-1.0, int(np.argmax(x)))):
        if np.abs(sa[i]).max() > 1e-9 * scale or np.abs(sb[i]).max() > 1e-9 * scale:
            out.append((sign, sa[i], sb[i]))
    return out


def _check_rest(rest: xr.Dataset):
    if float(rest["forward_speed"].values) != 0.0 or rest.attrs.get("theory") != "stf":
        raise InputError(
            f"strip_speed_model needs the STF dataset of the hull at rest; got theory "
            f"{rest.attrs.get('theory')!r} at U = {float(rest['forward_speed'].values):.4g} m/s. "
            "Solve with theory='stf', forward_speed=0.0, keep_sections=True."
        )
    if "section_added_mass" not in rest or "x" not in rest:
        raise InputError(
            "the rest dataset has no sectional distributions (needed for the transom terms); solve "
            "with keep_sections=True."
        )


def stf_at_speed(rest: xr.Dataset, *, forward_speed: float) -> tuple:
    """STF's added mass and damping at speed U [m/s] from the dataset at rest (with sections),
    by the factorisation above: (A, B), each (W, n, n). Equal to ``solve(theory="stf",
    forward_speed=U)`` to round-off (``tests/retardation/test_speed.py``)."""
    _check_rest(rest)
    u = float(forward_speed)
    dofs = tuple(str(d) for d in rest["influenced_dof"].values)
    lm, qm = speed_coupling(dofs)
    w = rest["omega"].values
    s = 1j * w[:, None, None]
    eye = np.eye(len(dofs))
    m0 = rest["added_mass"].values + rest["radiation_damping"].values / s
    t = -((s * eye + u * qm) @ m0 @ (s * eye + u * lm))
    for sign, sa, sb in _end_impedances(rest):
        t = t - u * sign * (sa + sb / s) @ (s * eye + u * lm)
    return t.real / w[:, None, None] ** 2, -t.imag / w[:, None, None]


def strip_speed_model(
    rest: xr.Dataset, *, forward_speed: float, tol: float = 0.999, max_order: int = 24
) -> RadiationModel:
    """The STF radiation model at speed U, built from zero-speed fits and the exact speed operators.

    Parameters
    ----------
    rest
        STF hydro dataset of the hull at rest, with sections (``solve(hull, forward_speed=0.0,
        theory="stf", keep_sections=True, ...)``), on the encounter frequencies of interest.
    forward_speed
        U [m/s] ≥ 0.
    tol, max_order
        For each zero-speed fit (:func:`~seakeep.retardation.fit_radiation`).

    Returns
    -------
    RadiationModel
        At ``forward_speed``; its memory has a position input (``memory.E``). The report's R² are
        of the model's A, B against STF at speed (:func:`stf_at_speed`); its passivity margin is
        that of the model at speed (negative is allowed there: the stream can feed energy in).
    """
    _check_rest(rest)
    u = float(forward_speed)
    if not (np.isfinite(u) and u >= 0):
        raise InputError(f"forward_speed must be >= 0 m/s; got {forward_speed!r}.")
    dofs = tuple(str(d) for d in rest["influenced_dof"].values)
    n = len(dofs)
    lm, qm = speed_coupling(dofs)
    hull = fit_radiation(rest, tol=tol, max_order=max_order, enforce_passivity=False)
    ends = _end_fits(rest, dofs, tol=tol, max_order=max_order)
    a0 = hull.added_mass_inf
    e_inf = sum((sign * m.added_mass_inf for sign, m in ends), np.zeros((n, n)))
    wc = FADE * float(rest["omega"].values[0])
    binf = u * (a0 @ lm + qm @ a0 + e_inf)
    cinf = u * u * (qm @ a0 + e_inf) @ lm
    model = RadiationModel(
        dofs=dofs,
        forward_speed=u,
        added_mass_inf=a0,
        damping_inf=binf,
        stiffness_inf=cinf,
        memory=_speed_memory(hull, ends, u, wc),
        report=hull.report,
    )  # report replaced:
    return replace(model, report=_speed_report(rest, model, hull, ends, wc))


def _end_fits(rest: xr.Dataset, dofs: tuple, *, tol: float, max_order: int) -> list:
    """(sign, RadiationModel) of the zero-speed fit of each end section's impedance."""
    ends = []
    for sign, sa, sb in _end_impedances(rest):
        dse = hydro_dataset(
            RadiationArrays(
                omega=rest["omega"].values, added_mass=sa, radiation_damping=sb, dofs=tuple(dofs)
            ),
            forward_speed=0.0,
            theory="stf",
            rho=float(rest["rho"]),
            g=float(rest["g"]),
        )
        ends.append((sign, fit_radiation(dse, tol=tol, max_order=max_order, enforce_passivity=False)))
    return ends


def _speed_memory(hull: RadiationModel, ends: list, u: float, wc: float) -> StateSpace:
    """The memory at speed: the hull's and the ends' zero-speed kernels on ẋ + U L x, with the U² terms
    through the high-pass s/(s + ω_c)."""
    n = len(hull.dofs)
    lm, qm = speed_coupling(hull.dofs)
    a_l, b_l, e_l, c_l = [], [], [], []
    for mem_k, q_k in [(hull.memory, u * qm)] + [(m.memory, u * sign * np.eye(n)) for sign, m in ends]:
        m_k = mem_k.order
        # the velocity's states: K̂ ẋ + U Q G ẋ for the hull (q_k = U Q, the C term only there),
        # U G_e ẋ per end
        c_v = q_k @ mem_k.C @ np.linalg.inv(mem_k.A) + (mem_k.C if mem_k is hull.memory else 0.0)
        a_l.append(mem_k.A), b_l.append(mem_k.B), e_l.append(np.zeros((m_k, n))), c_l.append(c_v)
        # the position's (input U L x) and the faded U² part ζ' = −ω_c ζ + C ξ_x, output q_k ζ
        blk = np.block([[mem_k.A, np.zeros((m_k, n))], [mem_k.C, -wc * np.eye(n)]])
        a_l.append(blk), b_l.append(np.zeros((m_k + n, n)))
        e_l.append(np.vstack([u * mem_k.B @ lm, np.zeros((n, n))]))
        c_l.append(np.hstack([mem_k.C if mem_k is hull.memory else np.zeros((n, m_k)), q_k]))
    return StateSpace(
        A=linalg.block_diag(*a_l), B=np.vstack(b_l), C=np.hstack(c_l), D=np.zeros((n, n)), E=np.vstack(e_l)
    )


def _speed_report(
    rest: xr.Dataset, model: RadiationModel, hull: RadiationModel, ends: list, wc: float
) -> FitReport:
    """The report at speed: R² against STF at speed on the band, the margin at speed, the rest from the
    zero-speed fits."""
    u, mem = model.forward_speed, model.memory
    a_ref, b_ref = stf_at_speed(rest, forward_speed=u)
    w = rest["omega"].values
    a_m, b_m = model.frequency_response(w)
    active = (np.abs(a_ref).max(axis=0) > 0) | (np.abs(b_ref).max(axis=0) > 0)
    rep = hull.report
    return FitReport(
        order=mem.order,
        n_poles=rep.n_poles + sum(m.report.n_poles for _, m in ends),
        r2_added_mass=np.where(active, r_squared(a_ref, a_m), np.nan),
        r2_damping=np.where(active, r_squared(b_ref, b_m), np.nan),
        max_pole_real=max([rep.max_pole_real] + [m.report.max_pole_real for _, m in ends]),
        passivity_margin=passivity_margin(mem, model.damping_inf, w, b_ref),
        band=rep.band,
        low_frequency=(
            f"STF at U = {u:.4g} m/s from zero-speed kernels on xdot + U L x (hull "
            f"{rep.n_poles} poles, {len(ends)} end section(s); U^2 terms faded below {wc:.3g} rad/s); "
            + rep.low_frequency
        ),
        added_mass_inf_spread=rep.added_mass_inf_spread,
        kramers_kronig_residual=rep.kramers_kronig_residual,
        impulse_r2=rep.impulse_r2,
        passivity_enforced=False,
    )
