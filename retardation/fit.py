"""Identification of a state-space radiation model: :func:`fit_radiation` → :class:`RadiationModel`.

The impedance Z(iω) = B(ω) + iω A(ω) of the radiation force −Z ẋ is written (see
:mod:`seakeep.retardation.impulse`) as

    Z(s) = s A∞ + B∞ + C∞/s + K̂(s),

and K̂ — strictly proper, the Laplace transform of the retardation function — is fitted as one
MIMO rational model with poles shared by all entries (:mod:`seakeep.retardation.vectfit`), its
order raised until the added mass and damping it gives reach R² ≥ ``tol`` on every diagonal
entry over the valid band. The realization

    ξ' = A ξ + B ẋ,     μ = C ξ + D ẋ,     μ(s) = (C (sI − A)⁻¹ B + D) ẋ(s) ≈ K̂(s) ẋ(s)

is real, with D = 0, and stable by construction (every pole relocation reflects unstable poles;
the final poles keep a margin, reported). At U = 0, K̂(0) = 0 is imposed exactly (B(0) = 0: no
radiation at zero frequency). The steps: the weighted target (:func:`_memory_target`), the order
(:func:`_select_order`), the passivity constraints (:func:`_constrain`), the realization, and
the report (:func:`seakeep.retardation.report.fit_report`).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, replace

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError, SeakeepWarning
from seakeep.retardation import vectfit as vf
from seakeep.retardation.impulse import Asymptotics, RadiationData, asymptotics, radiation_data
from seakeep.retardation.model import RadiationModel, StateSpace, r_squared
from seakeep.retardation.passivity import damping_scale, extended_grid, passive_residues
from seakeep.retardation.report import fit_report, memory_added_mass

xr = lazy.module("xarray")
linalg = lazy.module("scipy.linalg")

__all__ = ["fit_radiation", "TAIL_WEIGHT", "DEFAULT_TOL"]

#: Weight of the extrapolated tail points beyond the data (the data have 1).
TAIL_WEIGHT = 0.03
#: The R² a fit must reach on every diagonal entry of A(ω) and B(ω) unless told otherwise: the
#: default of :func:`fit_radiation`, of ``seakeep fit --tol`` and of
#: :meth:`seakeep.sim.VesselModel.build` (``fit_tol``). With 0.999 the default vessel's STF RAOs
#: were up to 4 % off the raw data's near the peak, with 0.9999 1.7 %.
DEFAULT_TOL = 0.9999


@dataclass(frozen=True)
class _Target:
    """What the memory is fitted to: ``s`` (K,) the complex frequencies (the data's iω, then the
    tail's), ``h`` (K, n²) K̂ there, ``weight`` (K, n²), ``active`` (n, n) the entries not zero."""

    s: np.ndarray
    h: np.ndarray
    weight: np.ndarray
    active: np.ndarray


@dataclass(frozen=True)
class _Quality:
    """R² (n, n) of the model's added mass and damping on the valid band (NaN for zero entries)."""

    r2_added_mass: np.ndarray
    r2_damping: np.ndarray

    @property
    def score(self) -> float:
        """The worst diagonal R² of the two."""
        return min(np.nanmin(np.diag(self.r2_added_mass)), np.nanmin(np.diag(self.r2_damping)))


@dataclass(frozen=True)
class _Candidate:
    """The fit of one order: poles (``real``, upper members of ``pairs``), residues ``coef``
    (N, n²) on :func:`vectfit.basis`, the constant (n, n) that refines B∞, and its quality."""

    real: np.ndarray
    pairs: np.ndarray
    coef: np.ndarray
    constant: np.ndarray
    quality: _Quality

    @property
    def n_poles(self) -> int:
        return int(self.real.size + 2 * self.pairs.size)


@dataclass(frozen=True)
class _Constrained:
    """The residues after the passivity constraints, their quality, and what was done."""

    coef: np.ndarray
    quality: _Quality
    passivity_enforced: bool
    low_note: str


def _low_frequency_weight(data: RadiationData) -> tuple:
    """Per-frequency weight — 1 on the valid band, 0 where the theory's mask excludes it — and
    the report's note.

    The other option, guiding the masked band with strip-theory data of the same hull, was tried
    and dropped: at speed STF's damping grows like U² B⁰/ω² towards ω = 0, which no causal
    rational model follows — on the default vessel (Fn 0.57, 2.5D heave–pitch from 0.5 rad/s)
    STF at weight 0.1 there took 24 poles, left R² 0.93 on the pitch damping and put a pole at
    −0.01 rad/s, where the masked fit needs 4 poles and reaches 0.9996 (docs/validation.md §5).
    """
    wgt = data.valid.astype(float)
    if data.valid.all():
        return wgt, "all frequencies valid"
    cut = data.omega[data.valid][0]
    return wgt, (
        f"not fitted below {cut:.3g} rad/s (weight 0; the theory's mask); the model's diagonal damping "
        "there constrained >= 0"
    )


def _memory_target(data: RadiationData, asy: Asymptotics) -> _Target:
    """K̂(iω) = [B − B∞] + iω[A − A∞ + C∞/ω²] with per-entry weights, and the tail beyond the
    data as weak extra points up to 4 ω_N: B − B∞ ≈ c/ω^p (as K(t) assumes) and
    A − A∞ + C∞/ω² falling like 1/ω² from its last value (a strictly proper memory) — so the
    model's out-of-band behaviour, which K(0+) integrates, is the data's assumed one."""
    w, v, n = data.omega, data.valid, len(data.dofs)
    freq_weight, _ = _low_frequency_weight(data)
    mem_a = memory_added_mass(data, asy)
    kh = (data.damping - asy.damping_inf) + 1j * w[:, None, None] * mem_a
    h = kh.reshape(w.size, n * n)
    diag = np.abs(np.einsum("wii->wi", kh)[v]).max(axis=0)
    scale = np.sqrt(np.outer(diag, diag)).reshape(-1)
    entry_max = np.abs(h[v]).max(axis=0)
    active = entry_max > 1e-9 * np.maximum(scale, 1e-300)
    wt = np.where(
        active[None], freq_weight[:, None] / np.maximum(np.maximum(entry_max, 1e-3 * scale), 1e-300), 0.0
    )
    wb = w[v]
    w_tail = wb[-1] * np.geomspace(1.25, 4.0, 6)
    m_last = mem_a[np.flatnonzero(v)[-1]]
    k_tail = (
        asy.tail_coefficient[None] / w_tail[:, None, None] ** asy.tail_power[None]
        + 1j * w_tail[:, None, None] * m_last[None] * (wb[-1] / w_tail[:, None, None]) ** 2
    )
    return _Target(
        s=np.concatenate([1j * w, 1j * w_tail]),
        h=np.concatenate([h, k_tail.reshape(w_tail.size, n * n)]),
        weight=np.concatenate([wt, TAIL_WEIGHT * np.repeat(wt.max(axis=0)[None], w_tail.size, axis=0)]),
        active=active.reshape(n, n),
    )


def _quality(data: RadiationData, asy: Asymptotics, damping_inf, real, pairs, coef, active) -> _Quality:
    """R² of the model's A, B (A∞ − C∞/ω² + Im K̂/ω, B∞ + Re K̂) against the data on the valid band."""
    w, v, n = data.omega, data.valid, len(data.dofs)
    hf = vf.evaluate(1j * w, real, pairs, coef).reshape(w.size, n, n)
    a_m = asy.added_mass_inf - asy.stiffness_inf / w[:, None, None] ** 2 + hf.imag / w[:, None, None]
    b_m = damping_inf + hf.real
    return _Quality(
        r2_added_mass=np.where(active, r_squared(data.added_mass[v], a_m[v]), np.nan),
        r2_damping=np.where(active, r_squared(data.damping[v], b_m[v]), np.nan),
    )


def _origin_row(real, pairs) -> np.ndarray:
    """The basis at s = 0 (N,): g · c = 0 is K̂(0) = 0."""
    return vf.basis(np.array([0.0 + 0j]), real, pairs)[0].real


def _fit_order(
    target: _Target, data: RadiationData, asy: Asymptotics, n_pairs: int, iterations: int
) -> _Candidate:
    """Poles relocated from ``n_pairs`` starting pairs, kept stable with a margin, and residues."""
    wb, n = data.omega[data.valid], len(data.dofs)
    real, pairs = np.zeros(0), vf.initial_poles(wb[0], wb[-1], n_pairs)
    for _ in range(int(iterations)):
        real, pairs = vf.relocate_poles(target.s, target.h, target.weight, real, pairs)
    real, pairs = _margin(real, pairs, wb[0])
    # poles far above the band act there as constants and would blur B∞ into a spike of K(t)
    real, pairs = real[np.abs(real) <= 5 * wb[-1]], pairs[np.abs(pairs) <= 5 * wb[-1]]
    at_rest = data.forward_speed == 0.0
    g0 = _origin_row(real, pairs) if at_rest else None
    coef = vf.fit_residues(
        target.s, target.h, target.weight, real, pairs, constraint=g0, constant=not at_rest
    )
    if at_rest:
        d = np.zeros((n, n))
    else:  # a real constant, fitted with the residues, refines B∞ (memory strictly proper)
        d = coef[-1].reshape(n, n)
        coef = coef[:-1]
    quality = _quality(data, asy, asy.damping_inf + d, real, pairs, coef, target.active)
    return _Candidate(real=real, pairs=pairs, coef=coef, constant=d, quality=quality)


def _select_order(
    target: _Target, data: RadiationData, asy: Asymptotics, *, tol, max_order, iterations
) -> _Candidate:
    """One more pole pair at a time until the diagonal R² reaches ``tol``; the best candidate."""
    best = None
    for n_pairs in range(1, max(1, int(max_order) // 2) + 1):
        cand = _fit_order(target, data, asy, n_pairs, iterations)
        if best is None or cand.quality.score > best.quality.score + 1e-6:
            best = cand
        if cand.quality.score >= tol:
            break
    return best


def _constrain(
    best: _Candidate, target: _Target, data: RadiationData, asy: Asymptotics, damping_inf, enforce: bool
) -> _Constrained:
    """Passivity on the extended grid if ``enforce``; a diagonal damping ≥ 0 below the valid band
    (where the fit has no data) — each the least residue change that achieves it."""
    w, v = data.omega, data.valid
    g0 = _origin_row(best.real, best.pairs) if data.forward_speed == 0.0 else None
    dscale = damping_scale(data.damping)
    fit = (target.s, target.h, target.weight, best.real, best.pairs)
    coef, enforced, quality = best.coef, False, best.quality
    _, low_note = _low_frequency_weight(data)
    if enforce:
        coef, enforced = passive_residues(*fit, coef, damping_inf, extended_grid(w), dscale, constraint=g0)
        quality = _quality(data, asy, damping_inf, best.real, best.pairs, coef, target.active)
    if not v.all():
        coef, lifted = passive_residues(
            *fit, coef, damping_inf, w[~v], dscale, constraint=g0, diagonal_only=True
        )
        low_note += "; enforced" if lifted else "; satisfied without change"
        if lifted:
            quality = _quality(data, asy, damping_inf, best.real, best.pairs, coef, target.active)
    return _Constrained(coef=coef, quality=quality, passivity_enforced=enforced, low_note=low_note)


def _check_options(ds, tol, max_order) -> None:
    if not isinstance(ds, xr.Dataset):
        raise InputError(
            f"fit_radiation needs a hydro dataset; got {' '.join(repr(ds).split())[:60]} ({type(ds).__name__}"
            "): an xarray.Dataset with added_mass and radiation_damping on (omega, influenced_dof, "
            "radiating_dof), as seakeep.hydro.solve(...) returns or seakeep.hydro.load(path) reads."
        )
    if isinstance(tol, bool) or not (isinstance(tol, (int, float, np.number)) and 0.0 < tol < 1.0):
        raise InputError(f"tol is an R² in (0, 1), e.g. 0.999; got {tol!r}.")
    if isinstance(max_order, bool) or not (isinstance(max_order, (int, float, np.number)) and max_order >= 2):
        raise InputError(f"max_order must be a number of poles >= 2, e.g. 24; got {max_order!r}.")


def fit_radiation(
    ds: xr.Dataset,
    *,
    tol: float = DEFAULT_TOL,
    max_order: int = 24,
    enforce_passivity: bool = False,
    iterations: int = 12,
) -> RadiationModel:
    """Fit a stable state-space radiation model to a hydro dataset.

    Parameters
    ----------
    ds
        Hydro dataset (any theory, or :func:`seakeep.hydro.hydro_dataset` from arrays); anything
        else (None, a path: ``seakeep.hydro.load`` reads one) raises :class:`~seakeep.errors.InputError`.
    tol
        R² the added mass and damping of the model must reach on every diagonal entry over the
        valid band (default :data:`DEFAULT_TOL`); the number of poles grows (one pair at a time)
        until they do.
    max_order
        Most poles (complex pairs count two); if ``tol`` is not reached the best model is
        returned with a :class:`~seakeep.errors.SeakeepWarning`.
    enforce_passivity
        Perturb the residues (least change, linear constraints) until the symmetric part of
        Re Z(iω) is positive semi-definite on an extended grid (ω₁/100 … 100 ω_N). Meant for
        U = 0; with speed the radiation force need not be passive.
    iterations
        Pole relocations per order.

    Returns
    -------
    RadiationModel

    Notes
    -----
    Frequencies the dataset's mask excludes (the 2.5D theory below τ = 1/4) get no weight; there
    the model's diagonal damping is constrained to be ≥ 0 (the least residue change that makes it
    so) and the size of its added mass reported (``report.low_frequency``).

    Examples
    --------
    A heave memory with one resonance at rest, K̂(s) = 2s/(s² + 1.2s + 4), on A∞ = 5:

    >>> import numpy as np
    >>> from seakeep.hydro import RadiationArrays, hydro_dataset
    >>> w = np.geomspace(0.2, 20.0, 40)
    >>> k = 2.0 * (1j * w) / ((1j * w) ** 2 + 1.2 * (1j * w) + 4.0)
    >>> a, b = (5.0 + k.imag / w).reshape(-1, 1, 1), k.real.reshape(-1, 1, 1)
    >>> ds = hydro_dataset(RadiationArrays(omega=w, added_mass=a, radiation_damping=b, dofs=("Heave",)))
    >>> model = fit_radiation(ds)
    >>> print(model.report.n_poles, f"{model.added_mass_inf[0, 0]:.2f}", model.report.max_pole_real < 0)
    2 5.00 True
    """
    _check_options(ds, tol, max_order)
    data = radiation_data(ds)
    asy = asymptotics(data)
    target = _memory_target(data, asy)
    best = _select_order(target, data, asy, tol=tol, max_order=max_order, iterations=iterations)
    if best.quality.score < tol:
        warnings.warn(
            f"fit_radiation: the best model ({best.n_poles} poles) reaches R² = {best.quality.score:.4f} "
            f"on the diagonal, below tol = {tol}; raise max_order (now {max_order}) or check the data "
            "(the report's Kramers–Kronig residual).",
            SeakeepWarning,
            stacklevel=2,
        )
    binf = asy.damping_inf + best.constant
    target = replace(target, h=target.h - best.constant.reshape(-1)[None])
    fin = _constrain(best, target, data, asy, binf, enforce_passivity)
    memory = _realize(best.real, best.pairs, fin.coef, len(data.dofs))
    report = fit_report(
        ds,
        data,
        asy,
        memory,
        poles=np.concatenate([best.real, best.pairs]),
        n_poles=best.n_poles,
        r2_added_mass=fin.quality.r2_added_mass,
        r2_damping=fin.quality.r2_damping,
        damping_inf=binf,
        active=target.active,
        low_note=fin.low_note,
        passivity_enforced=fin.passivity_enforced,
    )
    return RadiationModel(
        dofs=data.dofs,
        forward_speed=data.forward_speed,
        added_mass_inf=asy.added_mass_inf,
        damping_inf=binf,
        stiffness_inf=asy.stiffness_inf,
        memory=memory,
        report=report,
    )


def _margin(real, pairs, w_min):
    """Keep every pole at least 1 % of ω_min (and of its own modulus, 1e-3) left of the axis."""
    m = 0.01 * w_min
    real = np.minimum(real, -m)
    pairs = np.where(pairs.real > -max(m, 0.0), -np.maximum(m, 1e-3 * np.abs(pairs)) + 1j * pairs.imag, pairs)
    return real, pairs


def _realize(real, pairs, coef, n) -> StateSpace:
    """Real state-space realization of Σ c/(s − a) (coefficients on :func:`vectfit.basis`), with
    n states per pole (one per input): real pole a → ξ' = a ξ + u, y = c ξ; pair a = σ + iω with
    residue r = c1 + i c2 (the basis's coefficient pair means r/(s − a) + r̄/(s − ā)) → states
    (ξr, ξi): ξr' = σ ξr − ω ξi + u, ξi' = ω ξr + σ ξi, y = 2 (c1 ξr − c2 ξi)."""
    blocks_a, blocks_b, blocks_c, eye, col = [], [], [], np.eye(n), 0
    cm = coef.reshape(-1, n, n)  # (N, n_out, n_in)
    for a in real:
        blocks_a.append(a * eye)
        blocks_b.append(eye)
        blocks_c.append(cm[col])
        col += 1
    for a in pairs:
        c1, c2 = cm[col], cm[col + 1]
        col += 2
        blocks_a.append(np.block([[a.real * eye, -a.imag * eye], [a.imag * eye, a.real * eye]]))
        blocks_b.append(np.vstack([eye, np.zeros((n, n))]))
        blocks_c.append(np.hstack([2 * c1, -2 * c2]))
    big_a = linalg.block_diag(*blocks_a) if blocks_a else np.zeros((0, 0))
    big_b = np.vstack(blocks_b) if blocks_b else np.zeros((0, n))
    big_c = np.hstack(blocks_c) if blocks_c else np.zeros((n, 0))
    return StateSpace(big_a, big_b, big_c, np.zeros((n, n)))
