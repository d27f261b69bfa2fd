"""Passivity of a radiation model: the check, and the least change of a fit that restores it.

The radiation force −Z(iω) ẋ takes energy out of every motion when the symmetric part of
Re Z(iω) = B∞ + Re K̂(iω) is positive semi-definite at every ω (the C∞/s term is reactive and
does not enter). The check scales the matrices by S = diag(1/d) on both sides, d the square root
of each DOF's largest diagonal damping (:func:`damping_scale`): a congruence, so definiteness is
unchanged, but the eigenvalues become dimensionless and comparable across DOFs of different units.
It is made on an extended grid, ω₁/100 … 100 ω_N (:func:`extended_grid`), since a model can lose
passivity outside the band it was fitted on.
"""

from __future__ import annotations

import numpy as np

from seakeep.retardation import vectfit as vf
from seakeep.retardation.model import StateSpace

__all__ = ["extended_grid", "damping_scale", "passivity_eigenvalues", "passivity_margin", "passive_residues"]


def extended_grid(omega) -> np.ndarray:
    """400 frequencies [rad/s], log-spaced from ω₁/100 to 100 ω_N of ``omega`` (W,) increasing."""
    w = np.asarray(omega, float)
    return np.geomspace(w[0] / 100, w[-1] * 100, 400)


def damping_scale(damping) -> np.ndarray:
    """d (n,): √ of each DOF's largest |diagonal damping| of ``damping`` (W, n, n) over frequency."""
    return np.sqrt(np.maximum(np.abs(np.einsum("wii->wi", damping)).max(axis=0), 1e-300))


def _scaled_symmetric_part(damping_inf, k, dscale) -> np.ndarray:
    """S sym(B∞ + Re K̂) S (W, n, n), S = diag(1/dscale), for K̂ (W, n, n)."""
    re = damping_inf[None] + k.real
    return 0.5 * (re + np.transpose(re, (0, 2, 1))) / np.outer(dscale, dscale)[None]


def passivity_eigenvalues(memory: StateSpace, damping_inf, omega, dscale) -> np.ndarray:
    """Eigenvalues (W, n), ascending, of S sym(B∞ + Re K̂(iω)) S at ``omega`` (W,) [rad/s].

    K̂ is the velocity transfer of ``memory``, B∞ ``damping_inf`` (n, n), S = diag(1/``dscale``)
    (:func:`damping_scale`); dimensionless, ≥ 0 where the model is passive.
    """
    lam, _ = np.linalg.eigh(_scaled_symmetric_part(damping_inf, memory.transfer(1j * omega), dscale))
    return lam


def passivity_margin(memory: StateSpace, damping_inf, omega, damping) -> float:
    """The smallest of :func:`passivity_eigenvalues` over :func:`extended_grid` of ``omega``, scaled
    by :func:`damping_scale` of ``damping`` (W, n, n) — the fit report's ``passivity_margin``."""
    lam = passivity_eigenvalues(memory, damping_inf, extended_grid(omega), damping_scale(damping))
    return float(lam.min())


def _fit_metric(s, weight, real, pairs, nb, nn) -> tuple:
    """The fit's metric Σ_m ‖w_m Φ Δc_m‖² as the block-diagonal Q (flat index b * nn + m), kept to
    the unknowns (Q restricted, their flat indices): entries zero by symmetry (no weight) stay zero,
    only the others' residues are unknowns."""
    phi = vf.basis(s, real, pairs)
    q = np.zeros((nb * nn, nb * nn))
    for m in range(nn):
        a = np.concatenate([(weight[:, m][:, None] * phi).real, (weight[:, m][:, None] * phi).imag], axis=0)
        idx = np.arange(nb) * nn + m
        q[np.ix_(idx, idx)] = a.T @ a
    keep = np.flatnonzero(np.tile(np.any(weight > 0, axis=0), nb))
    q = q[np.ix_(keep, keep)]
    q += 1e-12 * np.trace(q) / q.shape[0] * np.eye(q.shape[0])
    return q, keep


def _origin_rows(constraint, nb, nn) -> list:
    """Rows keeping g · c = 0 on every entry (K̂(0) = 0), none without a constraint."""
    rows = []
    if constraint is not None:
        for m in range(nn):
            r = np.zeros(nb * nn)
            r[np.arange(nb) * nn + m] = constraint
            rows.append(r)
    return rows


def _eigen(sym, diagonal_only: bool) -> tuple:
    """Eigenvalues (W, n) and eigenvectors (W, n, n) of ``sym``, or its diagonal and unit vectors."""
    if diagonal_only:
        return np.einsum("wii->wi", sym), np.broadcast_to(np.eye(sym.shape[1]), sym.shape)
    return np.linalg.eigh(sym)


def _linearised_constraints(lam, vec, lmin, tol, phi_ext, flat, symb, dscale):
    """Rows r and targets of v·Re ΔK̂(iω_e)·v = −1.05 λ at the local minima over ω of the
    negative smallest eigenvalue (v its eigenvector, back in the DOFs' units)."""
    rows, target = [], []
    for e in np.flatnonzero(lmin < -tol):  # the violations now, at the local minima over ω
        if (e == 0 or lmin[e] <= lmin[e - 1]) and (e == lmin.size - 1 or lmin[e] <= lmin[e + 1]):
            for qv in np.flatnonzero(lam[e] < -tol):
                v = vec[e, :, qv] / dscale  # back to the DOFs' units: the congruence S v
                # v·Re K̂(iω_e)·v = Σ_b phi_ext[e, b] Σ_ij v_i v_j c[b, ij]: linear in the residues
                r = np.outer(phi_ext[e], np.outer(v, v).reshape(-1)).reshape(-1)
                now = float(v @ symb @ v + r @ flat)
                rows.append(r)
                target.append(50.0 * tol * float(v @ (dscale**2 * v)) - 1.05 * now)
    return rows, target


def passive_residues(
    s,
    h,
    weight,
    real,
    pairs,
    coef,
    damping_inf,
    omega,
    dscale,
    *,
    constraint=None,
    diagonal_only: bool = False,
    max_iter: int = 200,
) -> tuple:
    """Least change of a fit's residues (in its own weighted least-squares norm) that lifts the
    negative eigenvalues of sym(B∞ + Re K̂) at ``omega`` to zero.

    Parameters
    ----------
    s, h, weight
        The fit's data: (K,) complex frequencies, (K, n²) values, (K, n²) weights (as
        :func:`seakeep.retardation.vectfit.fit_residues`).
    real, pairs, coef
        Its poles (fixed) and residues (N, n²) on :func:`seakeep.retardation.vectfit.basis`.
    damping_inf
        B∞ (n, n).
    omega
        (E,) frequencies [rad/s] where passivity is imposed.
    dscale
        (n,) :func:`damping_scale`.
    constraint
        (N,) real row g kept at g · c = 0 on every entry (K̂(0) = 0 at U = 0), or None.
    diagonal_only
        Keep only the diagonal entries ≥ 0 (the unit vectors stand for the eigenvectors).
    max_iter
        Most linearisation passes.

    Returns
    -------
    tuple
        (coef, changed): the new residues (N, n²) and whether any change was needed.

    Notes
    -----
    Each pass linearises at the local minima of the smallest eigenvalue over ω: with v its
    eigenvector, v·Re ΔK̂(iω)·v = −1.05 λ is linear in the residues (the poles are fixed). The
    constraints gathered so far and ``constraint`` are kept, and the KKT system of
    min ‖W Φ Δc‖² subject to them solved; repeated until no eigenvalue is negative.
    """
    n = damping_inf.shape[0]
    phi_ext = vf.basis(1j * omega, real, pairs).real  # (E, N): Re of the basis
    nb = phi_ext.shape[1]
    nn = n * n
    q, keep = _fit_metric(s, weight, real, pairs, nb, nn)
    fixed = _origin_rows(constraint, nb, nn)
    symb = 0.5 * (damping_inf + damping_inf.T)
    changed = False
    tol = None
    for _ in range(max_iter):
        kk = (vf.basis(1j * omega, real, pairs) @ coef).reshape(omega.size, n, n)
        lam, vec = _eigen(_scaled_symmetric_part(damping_inf, kk, dscale), diagonal_only)
        lmin = lam.min(axis=1)
        if tol is None:
            tol = 1e-9 * max(float(np.abs(lam).max()), 1e-300)  # negative below this is a violation
        if lmin.min() >= -tol:
            break
        changed = True
        rows, target = _linearised_constraints(lam, vec, lmin, tol, phi_ext, coef.reshape(-1), symb, dscale)
        g = np.array(fixed + rows)[:, keep]
        kkt = np.block([[q, g.T], [g, np.zeros((g.shape[0], g.shape[0]))]])
        rhs = np.concatenate([np.zeros(keep.size), [0.0] * len(fixed) + target])
        sol = np.linalg.lstsq(kkt, rhs, rcond=None)[0]
        dc = np.zeros(nb * nn)
        dc[keep] = sol[: keep.size]
        coef = coef + dc.reshape(nb, nn)
    return coef, changed
