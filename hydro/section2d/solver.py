"""2D frequency-domain radiation of ship sections: a close-fit source method (Frank 1967 type)
with the free-surface Green function and an interior lid against irregular frequencies.

Problem (per section, deep water, time dependence e^{+iωt}, K = ω²/g): find the unit-velocity
potential ϕ_j of mode j = sway, heave, roll with ∇²ϕ = 0 in the fluid, ∂ϕ/∂z = Kϕ on z = 0,
outgoing waves, and ∂ϕ_j/∂n = n_j on the section, n pointing into the fluid and
n_roll = y n_z − z n_y (roll about the x axis, in the waterplane). The potential of the motion
ξ_j e^{iωt} is iω ξ_j ϕ_j.

Method: ϕ(x) = (1/2π) ∫ σ G ds over the wetted contour and over the interior waterplane (the
*lid*, z = 0 inside the body), G from :mod:`seakeep.hydro.section2d.greens`. Collocation at panel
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
import warnings
from dataclasses import dataclass

import numpy as np

from seakeep.errors import DimensionError, InputError, ValidityWarning
from seakeep.hydro.geometry.section import resample_contour
from seakeep.hydro.section2d.influence import Panels, build_panels, wave_part

__all__ = ["SectionSolution", "solve_sections", "MODES"]

#: 2D modes, in the order of the last axis of the potentials: sway, heave, roll.
MODES = ("Sway", "Heave", "Roll")
#: Largest K b (K = ω²/g, b the half-beam) at which the lid is verified free of spurious spikes.
KB_VERIFIED = 16.0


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
        for name in (
            "omega",
            "y",
            "z",
            "length",
            "normal_y",
            "normal_z",
            "potential",
            "added_mass",
            "damping",
            "far_field",
            "valid",
        ):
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
        raise InputError(
            f"omega must be finite and > 0 rad/s; got min {np.min(w)!r}. The 2D problem has no "
            "solution at ω = 0 (the heave added mass diverges)."
        )
    return w


def solve_sections(
    contours,
    omega,
    *,
    rho: float = 1025.0,
    g: float = 9.81,
    n_panels: int = 24,
    n_lid: int | None = None,
    lid: bool = True,
) -> SectionSolution:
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
    if len(contours) == 0:
        raise InputError("contours is empty; give at least one wetted half-section.")
    nodes_y, nodes_z, valid = _section_nodes(contours, n_panels)
    nl = _lid_panels(nodes_y[valid, -1].max(), w, g, n_panels=n_panels, n_lid=n_lid, lid=lid)
    pan = build_panels(nodes_y, nodes_z, nl)
    # frequencies in chunks, so that the stacked (S, W, M, M) arrays stay within ~64 MB each
    ns, m, nb = nodes_y.shape[0], pan.my.shape[1], n_panels
    per = max(1, int(4_000_000 // max(1, ns * m * m)))
    parts = [_frequency_block(pan, w[i : i + per], rho=rho, g=g) for i in range(0, w.size, per)]
    pot, far, added, damping = (np.concatenate([p_[j] for p_ in parts], axis=1) for j in range(4))
    vmask = valid[:, None, None, None]
    return SectionSolution(
        omega=w,
        rho=float(rho),
        g=float(g),
        y=pan.my[:, :nb],
        z=pan.mz[:, :nb],
        length=np.where(valid[:, None], pan.plen[:, :nb], 0.0),
        normal_y=pan.ny[:, :nb],
        normal_z=pan.nz[:, :nb],
        potential=np.where(vmask, pot, 0.0),
        added_mass=np.where(vmask, added, 0.0),
        damping=np.where(vmask, damping, 0.0),
        far_field=np.where(valid[:, None, None], far, 0.0),
        valid=valid,
    )


def _section_nodes(contours, nb: int):
    """The contours resampled to nb panels, (S, nb + 1) nodes, and which have breadth; sections
    without get a dummy geometry (a valid section's) that keeps the batch solvable."""
    ns = len(contours)
    nodes_y = np.zeros((ns, nb + 1))
    nodes_z = np.zeros((ns, nb + 1))
    valid = np.zeros(ns, dtype=bool)
    for i, (cy, cz) in enumerate(contours):
        cy, cz = np.asarray(cy, dtype=float), np.asarray(cz, dtype=float)
        if cy.size < 2:
            continue
        if abs(cz[-1]) > 1e-9 * max(1.0, float(np.ptp(cz))) or np.any(cz > 1e-12):
            raise InputError(
                f"contour {i} must end on the waterline z = 0 and stay below it; "
                f"its last point is at z = {cz[-1]:.6g} m."
            )
        if cy.max() <= 1e-9 * max(float(np.ptp(cz)), 1e-12):
            continue  # no breadth: nothing a source distribution can represent
        valid[i] = True
        nodes_y[i], nodes_z[i] = resample_contour(cy, cz, nb)
    if not valid.any():
        raise InputError(
            "no section has breadth: the 2D source method needs sections of finite beam "
            "(a flat plate is solved by the 2.5D theory)."
        )
    ref = np.flatnonzero(valid)[0]
    for i in np.flatnonzero(~valid):
        nodes_y[i], nodes_z[i] = nodes_y[ref], nodes_z[ref]
    return nodes_y, nodes_z, valid


def _lid_panels(b_max: float, w, g, *, n_panels: int, n_lid, lid: bool) -> int:
    """Panels on the half-lid; warns where K b exceeds the verified range."""
    kb = float(w.max() ** 2 / g * b_max)
    if n_lid is None:
        nl = max(2, n_panels // 2, int(math.ceil(kb))) if lid else 0
    else:
        nl = int(n_lid) if lid else 0
    if lid and kb > KB_VERIFIED:
        warnings.warn(
            f"K b = {kb:.3g} at the highest frequency exceeds {KB_VERIFIED:g}, the range in which the "
            "2D solver is verified free of spurious lid resonances; check the results for spikes or lower "
            "the frequency.",
            ValidityWarning,
            stacklevel=3,
        )
    return nl


def _frequency_block(pan: Panels, w, *, rho, g):
    """Potentials, far-field amplitudes, added mass and damping at frequencies ``w`` (S, W, ...)."""
    nb, my, mz, ny, nz, plen = pan.nb, pan.my, pan.mz, pan.ny, pan.nz, pan.plen
    ns, m = my.shape
    k = (w * w / g)[None, :, None, None]
    sy = my[:, None, None, :]
    wd, wyd, wzd = wave_part(pan, k, sy, pan.log_dir)
    wm, wym, wzm = wave_part(pan, k, -sy, pan.log_mir)
    s_dir = pan.s_dir[:, None] + wd
    s_mir = pan.s_mir[:, None] + wm
    nyf, nzf = ny[:, None, :, None], nz[:, None, :, None]
    d_dir = (pan.gy_dir[:, None] + wyd) * nyf + (pan.gz_dir[:, None] + wzd) * nzf
    d_mir = (pan.gy_mir[:, None] + wym) * nyf + (pan.gz_mir[:, None] + wzm) * nzf
    self_idx = np.arange(nb)
    d_dir[:, :, self_idx, self_idx] += 0.5 * pan.owned[:, None, :]

    inv2pi = 1.0 / (2 * np.pi)
    body = np.zeros(m, dtype=bool)
    body[:nb] = True

    def system(sign):
        # body rows: normal velocity; lid rows: dϕ/dz = Kϕ − σ = 0 (from below, see module docstring)
        a = np.where(
            body[None, None, :, None], inv2pi * (d_dir + sign * d_mir), k * inv2pi * (s_dir + sign * s_mir)
        )
        return a + (np.eye(m) * np.where(body, 0.5, -1.0)[None, :])[None, None]

    # right-hand sides (S, M, modes): body rows n_j, lid rows 0
    rhs_sym = np.where(body[None, :], nz, 0.0)[..., None]
    n_roll = my * nz - mz * ny
    rhs_anti = np.stack([np.where(body[None, :], ny, 0.0), np.where(body[None, :], n_roll, 0.0)], axis=-1)
    nw = w.size
    sig_sym = np.linalg.solve(system(+1.0), np.broadcast_to(rhs_sym[:, None], (ns, nw, m, 1)).astype(complex))
    sig_anti = np.linalg.solve(
        system(-1.0), np.broadcast_to(rhs_anti[:, None], (ns, nw, m, 2)).astype(complex)
    )
    # potentials at body midpoints
    pot_sym = inv2pi * np.einsum("swij,swjm->swim", (s_dir + s_mir)[:, :, :nb, :], sig_sym)
    pot_anti = inv2pi * np.einsum("swij,swjm->swim", (s_dir - s_mir)[:, :, :nb, :], sig_anti)
    pot = np.concatenate([pot_anti[..., :1], pot_sym, pot_anti[..., 1:]], axis=-1)  # sway, heave, roll
    far = _far_field(pan, w, g, sig_sym, sig_anti)
    # h_kj = rho ∫ n_k phi_j dl over the full section = 2 x the port half
    nk = np.stack([ny[:, :nb], nz[:, :nb], n_roll[:, :nb]], axis=-1)  # (S, N, 3)
    h = 2 * rho * np.einsum("sik,swij,si->swkj", nk, pot, plen[:, :nb])
    # symmetric and antisymmetric modes do not couple
    h[..., 1, 0] = h[..., 0, 1] = h[..., 1, 2] = h[..., 2, 1] = 0.0
    added = -h.real
    damping = w[None, :, None, None] * h.imag
    return pot, far, added, damping


def _far_field(pan: Panels, w, g, sig_sym, sig_anti):
    """M = sum over the full contour of σ ∫ e^{Kζ} e^{iKη} ds (midpoint rule), (S, W, 3)."""
    kk = (w * w / g)[None, :, None]
    ph = np.exp(kk * pan.mz[:, None, :]) * pan.plen[:, None, :]
    cos_, sin_ = np.cos(kk * pan.my[:, None, :]), np.sin(kk * pan.my[:, None, :])
    far_h = np.einsum("swj,swjm->swm", 2 * ph * cos_, sig_sym)
    far_a = np.einsum("swj,swjm->swm", 2j * ph * sin_, sig_anti)
    return np.concatenate([far_a[..., :1], far_h, far_a[..., 1:]], axis=-1)
