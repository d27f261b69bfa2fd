"""Vector fitting with common poles (Gustavsen & Semlyen 1999; relaxed, Gustavsen 2006).

Fits many complex frequency responses H_m(s) at s = iω with one set of poles,

    H_m(s) ≈ Σ_n c_mn / (s − a_n)                 (strictly proper: no constant term),

by iterating the pole relocation: a weighting function σ(s) = d̃ + Σ c̃_n/(s − a_n) is fitted so
that σ H is rational with the current poles, and the zeros of σ become the new poles. Unstable
poles are reflected into the left half-plane every iteration, so the result is stable by
construction. Complex poles come in conjugate pairs and are carried with real basis functions
1/(s − a) + 1/(s − ā) and i/(s − a) − i/(s − ā), so every residue set is conjugate-symmetric
and the state-space realization real.

The entries are eliminated one by one with a QR factorisation (the "fast" variant), so the cost
grows linearly with their number.
"""

from __future__ import annotations

import numpy as np

__all__ = ["initial_poles", "basis", "relocate_poles", "fit_residues", "evaluate", "split_poles"]


def initial_poles(w_min: float, w_max: float, n_pairs: int) -> np.ndarray:
    """n complex pairs (upper half only) −ω/100 + iω, ω log-spaced over the band."""
    wn = np.geomspace(w_min, w_max, n_pairs)
    return -0.01 * wn + 1j * wn


def split_poles(poles):
    """Classify poles into real ones and the upper members of conjugate pairs."""
    p = np.asarray(poles, complex)
    real = p[np.abs(p.imag) <= 1e-9 * np.abs(p)].real
    pairs = p[p.imag > 1e-9 * np.abs(p)]
    return real, pairs


def basis(s, real, pairs):
    """Real basis functions at s (K,): columns for the real poles, then two per pair. (K, N)."""
    cols = [1.0 / (s - a) for a in real]
    for a in pairs:
        f1, f2 = 1.0 / (s - a), 1.0 / (s - np.conj(a))
        cols += [f1 + f2, 1j * f1 - 1j * f2]
    return np.stack(cols, axis=1) if cols else np.zeros((s.size, 0), complex)


def _ri(m):
    """Stack real and imaginary parts of complex rows."""
    return np.concatenate([m.real, m.imag], axis=0)


def relocate_poles(s, h, weight, real, pairs):
    """One relaxed pole relocation. ``h`` (K, M) data, ``weight`` (K, M) ≥ 0. Returns new
    (real, pairs), unstable ones reflected."""
    phi = basis(s, real, pairs)
    n = phi.shape[1]
    k, m = h.shape
    rows = []
    for j in range(m):
        wj = weight[:, j]
        if not np.any(wj > 0):
            continue
        a1 = wj[:, None] * phi
        a2 = -(wj * h[:, j])[:, None] * np.concatenate([phi, np.ones((k, 1))], axis=1)
        blk = _ri(np.concatenate([a1, a2], axis=1))
        r = np.linalg.qr(blk, mode="r")
        rows.append(r[n : 2 * n + 1, n:])
    # relaxation: the mean of Re σ over the band is 1 (fixes the scale without forcing d̃ = 1)
    sig = np.concatenate([phi, np.ones((k, 1))], axis=1)
    scale = np.linalg.norm(np.concatenate(rows, axis=0)) / max(k, 1)
    norm_row = scale * np.sum(sig.real, axis=0) / k
    mat = np.concatenate(rows + [norm_row[None]], axis=0)
    rhs = np.zeros(mat.shape[0])
    rhs[-1] = scale
    x, *_ = np.linalg.lstsq(mat, rhs, rcond=None)
    ct, dt = x[:n], x[n]
    if abs(dt) < 1e-8:
        dt = 1e-8 if dt >= 0 else -1e-8
    # zeros of σ: eig(Λ − b c̃ᵀ / d̃) in the real realization of the basis
    lam = np.zeros((n, n))
    bvec = np.zeros(n)
    i = 0
    for a in real:
        lam[i, i] = a
        bvec[i] = 1.0
        i += 1
    for a in pairs:
        lam[i : i + 2, i : i + 2] = [[a.real, a.imag], [-a.imag, a.real]]
        bvec[i] = 2.0
        i += 2
    z = np.linalg.eigvals(lam - np.outer(bvec, ct) / dt)
    z = np.where(z.real > 0, -z.real + 1j * z.imag, z)  # reflect unstable poles
    r2, p2 = split_poles(z)
    return np.sort(r2), p2[np.argsort(p2.imag)]


def fit_residues(s, h, weight, real, pairs, *, constraint=None, constant=False):
    """Residues for fixed poles by weighted least squares, entry by entry.

    Returns the real coefficient matrix (N, M) on :func:`basis` — with ``constant=True`` one
    more last row, a real constant d per entry (H ≈ d + Σ c/(s − a)). ``constraint`` (N,) real
    row ``g`` imposes g · c = 0 on every entry (used for K̂(0) = 0), by elimination.
    """
    phi = basis(s, real, pairs)
    if constant:
        phi = np.concatenate([phi, np.ones((s.size, 1))], axis=1)
        if constraint is not None:
            constraint = np.append(constraint, 0.0)
    n = phi.shape[1]
    m = h.shape[1]
    coef = np.zeros((n, m))
    if constraint is not None:
        g = np.asarray(constraint, float)
        # null space of g: c = N y
        _, _, vt = np.linalg.svd(g[None])
        null = vt[1:].T
    for j in range(m):
        wj = weight[:, j]
        if not np.any(wj > 0):
            continue
        a = _ri(wj[:, None] * phi)
        b = _ri(wj * h[:, j])
        if constraint is None:
            coef[:, j], *_ = np.linalg.lstsq(a, b, rcond=None)
        else:
            y, *_ = np.linalg.lstsq(a @ null, b, rcond=None)
            coef[:, j] = null @ y
    return coef


def evaluate(s, real, pairs, coef):
    """H(s) (K, M) of the fitted model."""
    return basis(s, real, pairs) @ coef
