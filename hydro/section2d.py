"""2D frequency-domain radiation of ship sections: a close-fit source method (Frank 1967 type)
with the free-surface Green function and an interior lid against irregular frequencies.

Problem (per section, deep water, time dependence e^{+iωt}, K = ω²/g): find the unit-velocity
potential ϕ_j of mode j = sway, heave, roll with ∇²ϕ = 0 in the fluid, ∂ϕ/∂z = Kϕ on z = 0,
outgoing waves, and ∂ϕ_j/∂n = n_j on the section, n pointing into the fluid and
n_roll = y n_z − z n_y (roll about the x axis, in the waterplane). The potential of the motion
ξ_j e^{iωt} is iω ξ_j ϕ_j.

Method: ϕ(x) = (1/2π) ∫ σ G ds over the wetted contour and over the interior waterplane (the
*lid*, z = 0 inside the body), G from :mod:`seakeep.hydro.greens2d`. Collocation at panel
midpoints of constant-strength straight panels:

* body panels: σ_i/2 + (1/2π) Σ_j σ_j ∫_j ∂G/∂n_i ds = n_{j,i};
* lid panels: ∂ϕ/∂z = 0 on the interior waterplane, approached from inside the body. Every
  source off the lid satisfies ∂G/∂z = KG at z = 0, and a lid source adds the jump −σ, so the
  row reads K ϕ_i − σ_i = 0.

Without the lid the source formulation fails at the eigenfrequencies of the interior Dirichlet
problem with the free-surface condition on the waterplane (near KB/2 = (π/2) coth(πT/B) for a
rectangle). With the lid, a homogeneous solution has an interior potential that vanishes on the
hull and has ∂ϕ/∂z = 0 on the waterplane — a mixed problem whose only solution is zero — so the
sources vanish and the solution is unique at every frequency (an interior-lid method in the
spirit of Ohmatsu 1975; the Neumann lid condition, rather than ϕ = 0, keeps the interior data
continuous at the waterline corner, which a Dirichlet lid does not and which costs it accuracy).
The discrete lid has spurious resonances of its own when its panels are too long for the
waves: ``n_lid`` is raised to at least K_max b, which keeps sections spike-free up to
Kb = :data:`KB_VERIFIED` (tested on semicircles, boxes and vees). Port–starboard
symmetry halves the unknowns: heave is solved with symmetric, sway and roll with antisymmetric
source strengths. The Rankine parts ln r, ln r₁ of G are integrated over panels in closed form;
the bounded wave part with the midpoint rule (its value at a lid panel's own midpoint is the
limit 2γ + 2 ln K).

Results per section and frequency, per unit length:

    h_kj = ρ ∫ n_k ϕ_j dl,   a_kj = −Re h_kj,   b_kj = ω Im h_kj,

(sectional force −(−ω² a + iω b) ξ), and the far-field wave amplitude ratio A_j = K |M_j| with
ϕ_j → i e^{Kz − iK|y|} M_j (per unit motion amplitude, on the port side y → +∞), which gives
the energy relation b_jj = ρ g² (|A_j⁺|² + |A_j⁻|²) / (2ω³).

All sections and frequencies are solved in one vectorised call: contours are resampled to the
same number of panels, matrices are stacked over (section, frequency) and solved in batch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import warnings

from seakeep.errors import DimensionError, InputError, ValidityWarning
from seakeep.hydro.greens2d import exp_e1
from seakeep.hydro.panels import ln_integral as _ln_integral

__all__ = ["SectionSolution", "solve_sections", "resample_contour", "MODES"]

#: 2D modes, in the order of the last axis of the potentials: sway, heave, roll.
MODES = ("Sway", "Heave", "Roll")
_EULER = 0.5772156649015329
#: Largest K b (K = ω²/g, b the half-beam) at which the lid is verified free of spurious spikes.
KB_VERIFIED = 16.0


def resample_contour(y, z, n: int, *, corner_deg: float = 20.0):
    """Panel nodes (n + 1) along a half-section contour from keel to waterline.

    The contour is split at its corners (vertices turning by more than ``corner_deg``: chines,
    the bilge of a box), the panels are shared among the pieces in proportion to their length
    (at least two each), and within each piece the nodes are cosine-spaced, so they cluster at
    the keel, the waterline and every corner, where the flow varies fastest (and, at a corner,
    is singular). Corners are kept exactly.
    """
    y = np.asarray(y, dtype=float)
    z = np.asarray(z, dtype=float)
    seg = np.hypot(np.diff(y), np.diff(z))
    keep = seg > 0
    y = np.append(y[:-1][keep], y[-1])
    z = np.append(z[:-1][keep], z[-1])
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    corners = [0]
    if len(y) > 2:
        d1 = np.arctan2(np.diff(z)[:-1], np.diff(y)[:-1])
        d2 = np.arctan2(np.diff(z)[1:], np.diff(y)[1:])
        turn = np.abs(np.angle(np.exp(1j * (d2 - d1))))
        corners += [int(c) + 1 for c in np.flatnonzero(turn > math.radians(corner_deg))]
    corners.append(len(y) - 1)
    lengths = np.diff(s[corners])
    npiece = len(lengths)
    if n < 2 * npiece:
        raise InputError(f"n_panels = {n} is too few for a contour with {npiece - 1} corners; give at least {2 * npiece}.")
    share = np.maximum(2, np.round(n * lengths / lengths.sum()).astype(int))
    while share.sum() > n:
        share[np.argmax(share)] -= 1
    while share.sum() < n:
        share[np.argmax(lengths / share)] += 1
    t = [np.array([0.0])]
    for (a, b), m in zip(zip(s[corners][:-1], s[corners][1:]), share):
        t.append(a + 0.5 * (b - a) * (1 - np.cos(np.pi * np.arange(1, m + 1) / m)))
    t = np.concatenate(t)
    return np.interp(t, s, y), np.interp(t, s, z)


@dataclass(frozen=True)
class SectionSolution:
    """2D radiation solutions of a set of half-sections at a set of frequencies.

    Shapes: S sections, W frequencies, N body panels per half-section, modes (sway, heave, roll).

    Attributes
    ----------
    omega
        (W,) frequencies [rad/s].
    y, z, length, normal_y, normal_z
        (S, N) panel midpoints [m], lengths [m] and unit normals (into the fluid) of the port half.
    potential
        (S, W, N, 3) unit-velocity potentials ϕ_j at the panel midpoints [m].
    added_mass, damping
        (S, W, 3, 3) per unit length, index [k, j] = force in k due to motion j
        [kg/m, kg, kg m] and [kg/(m s), kg/s, kg m/s].
    far_field
        (S, W, 3) complex M_j of ϕ_j → i e^{Kz − iKy} M_j as y → +∞ [m].
    valid
        (S,) False for sections without breadth (stem, plate): their results, and their panel
        lengths, are zero.
    """

    omega: np.ndarray
    rho: float
    g: float
    y: np.ndarray
    z: np.ndarray
    length: np.ndarray
    normal_y: np.ndarray
    normal_z: np.ndarray
    potential: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    far_field: np.ndarray
    valid: np.ndarray

    def __post_init__(self):
        for name in ("omega", "y", "z", "length", "normal_y", "normal_z", "potential", "added_mass",
                     "damping", "far_field", "valid"):
            a = np.asarray(getattr(self, name))
            a.flags.writeable = False
            object.__setattr__(self, name, a)

    @property
    def wave_amplitude_ratio(self) -> np.ndarray:
        """(S, W, 3) |ζ/ξ| of the radiated waves on each side (symmetric in |.|) [m/m or m/rad]."""
        k = (self.omega**2 / self.g)[None, :, None]
        return k * np.abs(self.far_field)


def _check_omega(omega) -> np.ndarray:
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    if w.ndim != 1 or w.size == 0:
        raise DimensionError(f"omega must be a 1-D array of frequencies [rad/s]; got shape {w.shape}.")
    if not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise InputError(f"omega must be finite and > 0 rad/s; got min {np.min(w)!r}. The 2D problem has no "
                         "solution at ω = 0 (the heave added mass diverges).")
    return w


def solve_sections(contours, omega, *, rho: float = 1025.0, g: float = 9.81, n_panels: int = 24,
                   n_lid: int | None = None, lid: bool = True) -> SectionSolution:
    """Solve the 2D radiation problems of half-sections at frequencies ω.

    Parameters
    ----------
    contours
        Sequence of (y, z) pairs: wetted half-section contours [m] from the keel (y = 0) to the
        waterline point (b, 0), z ≤ 0 (e.g. from ``Hull.wetted()``). Sections of zero breadth
        are marked invalid and get zero coefficients.
    omega
        (W,) frequencies [rad/s] > 0.
    rho, g
        Water density [kg/m³] and gravity [m/s²].
    n_panels
        Panels on each half-contour (the convergence with it is in ``docs/validation.md``).
    n_lid
        Panels on the half-lid, equally spaced (default ``max(2, n_panels // 2, ceil(K_max b))``).
    lid
        Use the interior lid (removes irregular frequencies); ``False`` only for demonstrating them.

    Returns
    -------
    SectionSolution
    """
    w = _check_omega(omega)
    if n_panels < 4:
        raise InputError(f"n_panels must be >= 4; got {n_panels}.")
    ns = len(contours)
    if ns == 0:
        raise InputError("contours is empty; give at least one wetted half-section.")
    nb = n_panels
    nodes_y = np.zeros((ns, nb + 1))
    nodes_z = np.zeros((ns, nb + 1))
    valid = np.zeros(ns, dtype=bool)
    for i, (cy, cz) in enumerate(contours):
        cy, cz = np.asarray(cy, dtype=float), np.asarray(cz, dtype=float)
        if cy.size < 2:
            continue
        if abs(cz[-1]) > 1e-9 * max(1.0, float(np.ptp(cz))) or np.any(cz > 1e-12):
            raise InputError(f"contour {i} must end on the waterline z = 0 and stay below it; "
                             f"its last point is at z = {cz[-1]:.6g} m.")
        if cy.max() <= 1e-9 * max(float(np.ptp(cz)), 1e-12):
            continue  # no breadth: nothing a source distribution can represent
        valid[i] = True
        nodes_y[i], nodes_z[i] = resample_contour(cy, cz, nb)
    if not valid.any():
        raise InputError("no section has breadth: the 2D source method needs sections of finite beam "
                         "(a flat plate is solved by the 2.5D theory).")
    kb = float(w.max() ** 2 / g * nodes_y[valid, -1].max())
    if n_lid is None:
        nl = max(2, n_panels // 2, int(math.ceil(kb))) if lid else 0
    else:
        nl = int(n_lid) if lid else 0
    if lid and kb > KB_VERIFIED:
        warnings.warn(
            f"K b = {kb:.3g} at the highest frequency exceeds {KB_VERIFIED:g}, the range in which the 2D solver "
            "is verified free of spurious lid resonances; check the results for spikes or lower the frequency.",
            ValidityWarning, stacklevel=2,
        )
    # dummy geometry for invalid sections (a small semicircle) keeps the batch solvable
    ref = np.flatnonzero(valid)[0]
    for i in np.flatnonzero(~valid):
        nodes_y[i], nodes_z[i] = nodes_y[ref], nodes_z[ref]

    # ---- panels: body half (port) then lid half, field points at midpoints
    by0, bz0, by1, bz1 = nodes_y[:, :-1], nodes_z[:, :-1], nodes_y[:, 1:], nodes_z[:, 1:]
    b = nodes_y[:, -1]
    if nl:
        ly = b[:, None] * np.linspace(0.0, 1.0, nl + 1)[None, :]
        ly0, ly1 = ly[:, :-1], ly[:, 1:]
        lz0 = lz1 = np.zeros_like(ly0)
        ay = np.concatenate([by0, ly0], axis=1)
        az = np.concatenate([bz0, lz0], axis=1)
        ey = np.concatenate([by1, ly1], axis=1)
        ez = np.concatenate([bz1, lz1], axis=1)
    else:
        ay, az, ey, ez = by0, bz0, by1, bz1
    m = nb + nl
    my, mz = 0.5 * (ay + ey), 0.5 * (az + ez)
    plen = np.hypot(ey - ay, ez - az)
    ny = (ez - az) / plen  # into the fluid for the body half (keel -> waterline)
    nz = -(ey - ay) / plen
    fy, fz = my[:, :, None], mz[:, :, None]  # field (S, M, 1)

    # ---- Rankine parts, frequency independent: ln r + ln r1 for the panel and its mirror y -> -y
    def rankine(sy0, sz0, sy1, sz1):
        v1, gx1, gz1, th = _ln_integral(fy, fz, sy0[:, None, :], sz0[:, None, :], sy1[:, None, :], sz1[:, None, :])
        v2, gx2, gz2, _ = _ln_integral(fy, fz, sy0[:, None, :], -sz0[:, None, :], sy1[:, None, :], -sz1[:, None, :])
        return v1 + v2, gx1 + gx2, gz1 + gz2, th, v2

    sd, gyd, gzd, th_d, ld = rankine(ay, az, ey, ez)
    # mirrored panels run from (-ey, ez) to (-ay, az) (keeps the orientation consistent)
    sm, gym, gzm, _, lm = rankine(-ey, ez, -ay, az)
    eye = np.eye(m, dtype=bool)[None]
    # principal value: the self panel's own subtended angle (pi) is the jump, added as sigma/2
    gyd = np.where(eye, gyd - th_d * ny[:, :, None], gyd)
    gzd = np.where(eye, gzd - th_d * nz[:, :, None], gzd)

    # curvature of the true contour: a flat self panel misses ∫ ∂ln r/∂n ds ≈ κℓ/2 of the arc it
    # stands for, an O(h) error; restore it from the turning angles at the panel's ends (half of
    # each vertex's turn belongs to each neighbour). The contour continues into its mirror image
    # at the keel and its free-surface image at the waterline; corners (turn > 20°) are geometry,
    # not curvature, and get no correction.
    tx, tz = (by1 - by0) / plen[:, :nb], (bz1 - bz0) / plen[:, :nb]
    txe = np.concatenate([tx[:, :1], tx, -tx[:, -1:]], axis=1)
    tze = np.concatenate([-tz[:, :1], tz, tz[:, -1:]], axis=1)
    tau = np.arctan2(txe[:, :-1] * tze[:, 1:] - tze[:, :-1] * txe[:, 1:], txe[:, :-1] * txe[:, 1:] + tze[:, :-1] * tze[:, 1:])
    tau = np.where(np.abs(tau) > math.radians(20.0), 0.0, tau)
    owned = 0.5 * (tau[:, :-1] + tau[:, 1:])
    self_idx = np.arange(nb)

    def frequency_block(w):
        # ---- wave part at every frequency (midpoint rule), shapes (S, W, M, M)
        k = (w * w / g)[None, :, None, None]
        sy, sz = my[:, None, None, :], mz[:, None, None, :]
        fy4, fz4 = my[:, None, :, None], mz[:, None, :, None]
        lens = plen[:, None, None, :]

        def wave(src_y, log_image):
            xx = np.abs(fy4 - src_y)
            yy = fz4 + sz
            wv = k * (yy + 1j * xx)
            zero = (xx == 0) & (yy == 0)
            wv_safe = np.where(zero, -1.0 + 0j, wv)
            f = exp_e1(wv_safe)
            e = np.exp(np.conj(wv))
            r1 = np.hypot(xx, yy)
            with np.errstate(divide="ignore"):
                gt = np.where(zero, 2 * _EULER + 2 * np.log(k + 0 * xx), -2 * np.log(np.where(zero, 1.0, r1)) - 2 * f.real) \
                    + 2j * np.pi * e
            s = np.sign(fy4 - src_y)
            gy = 2 * k * s * (f.imag + np.pi * e)
            # dG~/dz = 2K ln r1 + smooth: the log-singular part (at the waterline corner) is
            # integrated exactly (log_image = ∫ ln r1 ds), the rest by the midpoint rule
            with np.errstate(divide="ignore"):
                gz_smooth = -2 * k * (f.real + np.log(np.where(zero, 1.0, r1))) + 2j * np.pi * k * e
            gy = np.where(zero, 0.0, gy)
            gz_smooth = np.where(zero, 0.0, gz_smooth)
            return gt * lens, gy * lens, gz_smooth * lens + 2 * k * log_image[:, None]

        wd, wyd, wzd = wave(sy, ld)
        wm, wym, wzm = wave(-sy, lm)
        s_dir = sd[:, None] + wd
        s_mir = sm[:, None] + wm
        nyf, nzf = ny[:, None, :, None], nz[:, None, :, None]
        d_dir = (gyd[:, None] + wyd) * nyf + (gzd[:, None] + wzd) * nzf
        d_mir = (gym[:, None] + wym) * nyf + (gzm[:, None] + wzm) * nzf

        d_dir[:, :, self_idx, self_idx] += 0.5 * owned[:, None, :]

        inv2pi = 1.0 / (2 * np.pi)
        body = np.zeros(m, dtype=bool)
        body[:nb] = True

        def system(sign):
            # body rows: normal velocity; lid rows: dϕ/dz = Kϕ − σ = 0 (from below, see module docstring)
            a = np.where(body[None, None, :, None], inv2pi * (d_dir + sign * d_mir), k * inv2pi * (s_dir + sign * s_mir))
            a = a + (np.eye(m) * np.where(body, 0.5, -1.0)[None, :])[None, None]
            return a

        # right-hand sides (S, M, modes): body rows n_j, lid rows 0
        rhs_sym = np.where(body[None, :], nz, 0.0)[..., None]
        n_roll = my * nz - mz * ny
        rhs_anti = np.stack([np.where(body[None, :], ny, 0.0), np.where(body[None, :], n_roll, 0.0)], axis=-1)
        nw = w.size
        sig_sym = np.linalg.solve(system(+1.0), np.broadcast_to(rhs_sym[:, None], (ns, nw, m, 1)).astype(complex))
        sig_anti = np.linalg.solve(system(-1.0), np.broadcast_to(rhs_anti[:, None], (ns, nw, m, 2)).astype(complex))
        # potentials at body midpoints
        pot_sym = inv2pi * np.einsum("swij,swjm->swim", (s_dir + s_mir)[:, :, :nb, :], sig_sym)
        pot_anti = inv2pi * np.einsum("swij,swjm->swim", (s_dir - s_mir)[:, :, :nb, :], sig_anti)
        pot = np.concatenate([pot_anti[..., :1], pot_sym, pot_anti[..., 1:]], axis=-1)  # sway, heave, roll

        # far field: M = sum over full contour of sigma * ∫ e^{K zeta} e^{i K eta} ds (midpoint rule)
        kk = (w * w / g)[None, :, None]
        ph = np.exp(kk * mz[:, None, :]) * plen[:, None, :]
        cos_, sin_ = np.cos(kk * my[:, None, :]), np.sin(kk * my[:, None, :])
        far_h = np.einsum("swj,swjm->swm", 2 * ph * cos_, sig_sym)
        far_a = np.einsum("swj,swjm->swm", 2j * ph * sin_, sig_anti)
        far = np.concatenate([far_a[..., :1], far_h, far_a[..., 1:]], axis=-1)

        # h_kj = rho ∫ n_k phi_j dl over the full section = 2 x the port half
        nk = np.stack([ny[:, :nb], nz[:, :nb], n_roll[:, :nb]], axis=-1)  # (S, N, 3)
        h = 2 * rho * np.einsum("sik,swij,si->swkj", nk, pot, plen[:, :nb])
        # symmetric and antisymmetric modes do not couple
        h[..., 1, 0] = h[..., 0, 1] = h[..., 1, 2] = h[..., 2, 1] = 0.0
        added = -h.real
        damping = w[None, :, None, None] * h.imag
        return pot, far, added, damping

    # frequencies in chunks, so that the stacked (S, W, M, M) arrays stay within ~64 MB each
    per = max(1, int(4_000_000 // max(1, ns * m * m)))
    parts = [frequency_block(w[i:i + per]) for i in range(0, w.size, per)]
    pot, far, added, damping = (np.concatenate([p_[j] for p_ in parts], axis=1) for j in range(4))
    vmask = valid[:, None, None, None]
    return SectionSolution(
        omega=w, rho=float(rho), g=float(g),
        y=my[:, :nb], z=mz[:, :nb], length=np.where(valid[:, None], plen[:, :nb], 0.0), normal_y=ny[:, :nb], normal_z=nz[:, :nb],
        potential=np.where(valid[:, None, None, None], pot, 0.0),
        added_mass=np.where(vmask, added, 0.0), damping=np.where(vmask, damping, 0.0),
        far_field=np.where(valid[:, None, None], far, 0.0), valid=valid,
    )
