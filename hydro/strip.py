"""Strip theories at forward speed: the ordinary strip method and Salvesen–Tuck–Faltinsen (STF),
with the transom (end) terms, for sway, heave, roll, pitch and yaw; and STF wave excitation.

Derivation in the vessel frame (x forward, y port, z up, pitch bow down; steady flow −U x̂ past
the ship; e^{+iω_e t}). The body condition of mode j on the mean hull is
∂φ_j/∂n = iω n_j + U m_j with m5 = n3, m6 = −n2 (the uniform stream seen by the rotated hull;
(2.14) of the seed paper with φs = 0, turned into this frame) and, for a slender hull,
n5 = −x n3, n6 = x n2. So each 3D potential is a 2D unit-velocity potential times a factor,

    φ_j = v_j(x) ϕ_j',  v_j = iω c_j(x) + U e_j,
    (c, e) = (1, 0) for sway, heave, roll;  (−x, 1) for pitch (ϕ' = heave);  (x, −1) for yaw (ϕ' = sway).

The pressure is p = −ρ(iω − U ∂/∂x)φ and F_k = −∫∫ p n_k ds = T_kj η_j with n_k = w_k(x) n_k',
w = 1 (sway, heave, roll), −x (pitch, n' = heave), x (yaw, n' = sway). With
H(x) = v_j(x) h_{k'j'}(x), h = ρ ∫ n_k' ϕ_j' dl = −a + i b/ω the 2D coefficients, integrating the
x-derivative by parts (the strip form of Tuck's theorem) gives

    T_kj = iω ∫ w_k H dx + U w_k H |_{x_aft} − U w_k H |_{x_fwd} + U ∫ w_k' H dx           (STF)

and A = Re T / ω², B = −Im T / ω. The end terms at the transom are STF's transom terms (they
vanish where the section closes, a^A = b^A = 0). This reproduces every entry of STF's table
(e.g. A35 = −∫x a33 − (U/ω²) B33⁰ + (U/ω²) x_A b33^A − (U²/ω²) a33^A,
B53 = −∫x b33 − U A33⁰ − U x_A a33^A), tested in ``tests/hydro/test_strip.py``.

The ordinary strip method (Korvin-Kroukovsky & Jacobs 1957; Gerritsma & Beukelman 1967) takes
the sectional force from the relative motion, f = −(D/Dt)[a Dζ_r/Dt] − b Dζ_r/Dt with
D/Dt = iω − U∂/∂x: it is the STF operator applied to the added-mass part −a v_j only, the damping
part entering as −∫ w_k b v_j dx without speed terms.

Excitation (STF), per unit wave amplitude, heading β (direction of travel, from +x towards
port), wave frequency ω₀, wavenumber k, encounter ω: the incident potential is
φ_I = (i g/ω₀) e^{kz} e^{−ik(x cos β + y sin β)}; Froude–Krylov f_k' = −∫ p_I n_k' dl with
p_I = ρ g e^{kz} e^{−ik(x cos β + y sin β)}, F^FK_k = ∫ w_k f_k' dx; diffraction through the 2D
Haskind relation ∫ φ_D n_k' dl = −∫ ϕ_k' ∂φ_I/∂n dl, ∂φ_I/∂n = k φ_I (n3 − i n2 sin β), so
d_k'(x) = −ρ ∫ ϕ_k'(ω) ∂φ_I/∂n dl and F^D_k = the STF operator above applied to H = d_k'.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.errors import InputError, check_option
from seakeep.hydro.section2d.solver import SectionSolution, solve_sections

integrate = lazy.module("scipy.integrate")
interpolate = lazy.module("scipy.interpolate")

__all__ = [
    "StripResult",
    "strip_radiation",
    "strip_excitation",
    "section_excitation",
    "DOFS",
    "section_solutions",
    "speed_coupling",
    "row_weights",
    "assemble",
]

#: DOFs of the strip theories, in order.
DOFS = ("Sway", "Heave", "Roll", "Pitch", "Yaw")
# per DOF: index of the 2D mode (0 sway, 1 heave, 2 roll), and the x-weights
_MODE2D = {"Sway": 0, "Heave": 1, "Roll": 2, "Pitch": 1, "Yaw": 0}


def row_weights(dof, x):
    """w_k(x) and dw_k/dx of the influenced DOF k: the arm that turns a sectional force into
    the DOF's force or moment (−x for pitch, x for yaw, 1 otherwise; vessel frame)."""
    one, zero = np.ones_like(x), np.zeros_like(x)
    return {"Pitch": (-x, -one), "Yaw": (x, one)}.get(dof, (one, zero))


def _column_factor(dof, x, omega, u):
    """v_j(x) = iω c_j(x) + U e_j of the radiating DOF j, shape (W, S)."""
    one = np.ones_like(x)
    c, e = {"Pitch": (-x, 1.0), "Yaw": (x, -1.0)}.get(dof, (one, 0.0))
    return 1j * omega[:, None] * c[None, :] + u * e


def speed_coupling(dofs) -> tuple:
    """The constant matrices L and Q (n, n) that factor STF's speed terms.

    With 𝓜⁰(ω) = A⁰(ω) + B⁰(ω)/(iω) of the hull at rest (the strip sums ∫ w_k c_j (a + b/iω) dx)
    and 𝓔(ω) = 𝓣(x_aft) − 𝓣(x_fwd) its sectional values at the end stations, the STF operator of
    :func:`assemble` is exactly

        T(ω) = −(iω + U Q) 𝓜⁰(ω) (iω + U L) − U 𝓔(ω) (iω + U L),      F = T η,

    because v_j = iω c_j + U e_j and iω w_k + U w_k' are the zero-speed factors recombined:
    e_pitch = c_heave, e_yaw = −c_sway (L[Heave, Pitch] = 1, L[Sway, Yaw] = −1: the stream seen
    by the pitched or yawed hull), w_pitch' = −w_heave, w_yaw' = w_sway (Q[Pitch, Heave] = −1,
    Q[Yaw, Sway] = 1: the moment of the x-derivative). The zero-speed kernels then act on
    ẋ + U L x — causal by construction (:func:`seakeep.retardation.strip_speed_model`).

    Raises
    ------
    InputError
        When ``dofs`` holds Pitch without Heave, or Yaw without Sway (the factors need both).
    """
    dofs = tuple(dofs)
    n = len(dofs)
    lm, qm = np.zeros((n, n)), np.zeros((n, n))
    for rot, trans, el, q in (("Pitch", "Heave", 1.0, -1.0), ("Yaw", "Sway", -1.0, 1.0)):
        if rot in dofs:
            if trans not in dofs:
                raise InputError(
                    f"the speed terms of {rot} act through {trans}; got dofs {dofs}: add {trans!r}."
                )
            lm[dofs.index(trans), dofs.index(rot)] = el
            qm[dofs.index(rot), dofs.index(trans)] = q
    return lm, qm


def _integral(f, x):
    return integrate.simpson(f, x=x, axis=-1)


def _pressure_form(h, w, x, omega, u):
    """The sectional integrand before integrating by parts: w (iω H − U dH/dx), (..., S).

    It is the local pressure force per metre — what segmented-model experiments measure (the
    seed paper's Fig. 6) — and integrates to the total including the transom term.
    """
    return w * (1j * np.asarray(omega)[..., None] * h - u * np.gradient(h, x, axis=-1))


def assemble(sectional, dofs, x, omega, u, *, leading_edge: bool = False):
    """A, B and their sectional distributions from sectional integrals H_kj(x).

    ``sectional(k, j)`` gives (H, extra) of shape (W, S) — H the integral ρ∫n_k' φ_j dl, extra an
    additional local force per metre without speed terms (or None) — or None where k and j do
    not couple. T_kj is the STF operator on H plus ∫extra dx; the distribution is the pressure
    form plus extra. Returns (A, B, section_A, section_B) of shapes (W, n, n) and (S, W, n, n).

    ``leading_edge=True`` (the 2.5D theory): the flow ahead of the bow is undisturbed, so where
    the first section is not empty (a plate's leading edge, a blunt bow) H jumps from 0 to H_fwd
    there and −U dH/dx carries a concentrated force U w H_fwd — the forward end term of the STF
    operator cancels, and the total depends only on the aft end, as in slender-body theory
    (the lift of a low-aspect-ratio plate, U² β m(trailing edge)). In the distribution this
    force is put on the bow station (divided by that node's quadrature weight, so that the
    distribution still integrates to the total).
    """
    n = len(dofs)
    if leading_edge:
        e_fwd = np.zeros_like(x)
        e_fwd[-1] = 1.0
        w_fwd = float(_integral(e_fwd, x))
    t = np.zeros((omega.size, n, n), dtype=complex)
    ts = np.zeros((x.size, omega.size, n, n), dtype=complex)
    for ik, k in enumerate(dofs):
        w, dw = row_weights(k, x)
        for ij, j in enumerate(dofs):
            got = sectional(k, j)
            if got is None:
                continue
            h, extra = got
            t[:, ik, ij] = _stf_operator(h, w, dw, x, omega, u)
            local = _pressure_form(h, w, x, omega, u)
            if leading_edge:
                le = u * w[-1] * h[..., -1]
                t[:, ik, ij] += le
                local[..., -1] += le / w_fwd
            if extra is not None:
                t[:, ik, ij] += _integral(extra, x)
                local = local + extra
            ts[:, :, ik, ij] = local.T
    w2 = omega[:, None, None] ** 2
    return (
        t.real / w2,
        -t.imag / omega[:, None, None],
        ts.real / w2[None],
        -ts.imag / omega[None, :, None, None],
    )


def _stf_operator(h, w, dw, x, omega, u):
    """iω∫wH dx + U wH|aft − U wH|fwd + U∫w'H dx for H of shape (..., S); ω broadcasts to H[..., 0]."""
    return (
        1j * omega * _integral(w * h, x)
        + u * (w[0] * h[..., 0] - w[-1] * h[..., -1])
        + u * _integral(dw * h, x)
    )


@dataclass(frozen=True)
class StripResult:
    """Added mass and damping of a strip theory (vessel frame, DOFs :data:`DOFS`).

    ``added_mass``, ``damping``: (W, 5, 5) [influenced, radiating]; ``section_added_mass``,
    ``section_damping``: (S, W, 5, 5) per metre — the local pressure force per metre,
    w_k(iωH − U dH/dx) (its x-derivative by second-order differences), which integrates to the
    totals including the transom terms.
    """

    omega: np.ndarray
    x: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    section_added_mass: np.ndarray
    section_damping: np.ndarray


def section_solutions(contours, omega, *, rho, g, n_panels, max_direct: int = 32) -> SectionSolution:
    """2D solutions at frequencies |ω|: solved directly at up to ``max_direct`` distinct values,
    else on ``max_direct`` log-spaced frequencies and interpolated by cubic splines in ln ω
    (the potentials and coefficients are smooth in ω once the lid removes irregular frequencies)."""
    w = np.unique(np.abs(np.asarray(omega, dtype=float)))
    if w.size <= max_direct:
        return solve_sections(contours, w, rho=rho, g=g, n_panels=n_panels)
    grid = np.geomspace(w[0], w[-1], max_direct)
    sol = solve_sections(contours, grid, rho=rho, g=g, n_panels=n_panels)
    lw, lg = np.log(w), np.log(grid)

    def interp(a, axis=1):
        return interpolate.CubicSpline(lg, a, axis=axis)(lw)

    return SectionSolution(
        omega=w,
        rho=sol.rho,
        g=sol.g,
        y=sol.y,
        z=sol.z,
        length=sol.length,
        normal_y=sol.normal_y,
        normal_z=sol.normal_z,
        potential=interp(sol.potential),
        added_mass=interp(sol.added_mass),
        damping=interp(sol.damping),
        far_field=interp(sol.far_field),
        valid=sol.valid,
    )


def _at(sol: SectionSolution, omega: np.ndarray, field: str) -> np.ndarray:
    """sol.<field> at signed frequencies ω (axis 1); negative ω gives the complex conjugate."""
    idx = np.searchsorted(sol.omega, np.abs(omega))
    a = getattr(sol, field)[:, idx]
    neg = (omega < 0).reshape((1, -1) + (1,) * (a.ndim - 2))
    return np.where(neg, np.conj(a), a)


def strip_radiation(
    x, sol: SectionSolution, omega, *, forward_speed: float, theory: str = "stf", dofs=DOFS
) -> StripResult:
    """Added mass and damping of a hull from its 2D section solutions.

    Parameters
    ----------
    x
        (S,) station positions [m], increasing, vessel frame.
    sol
        2D solutions of the stations (``section_solutions``) covering |ω|.
    omega
        (W,) encounter frequencies [rad/s] > 0.
    forward_speed
        U [m/s].
    theory
        "stf" (Salvesen–Tuck–Faltinsen) or "strip" (the ordinary strip method).
    dofs
        The DOFs solved (a subset of :data:`DOFS`).
    """
    check_option("theory", theory, ("stf", "strip"))
    omega = np.asarray(omega, dtype=float)
    x = np.asarray(x, dtype=float)
    u = float(forward_speed)
    # 2D h_kj = -a + i b / omega at each station and frequency: (S, W, 3, 3)
    a2 = _at(sol, omega, "added_mass")
    b2 = _at(sol, omega, "damping")

    def sectional(k, j):
        v = _column_factor(j, x, omega, u)  # (W, S)
        aa = a2[:, :, _MODE2D[k], _MODE2D[j]].T  # (W, S)
        bb = b2[:, :, _MODE2D[k], _MODE2D[j]].T
        if theory == "stf":
            return v * (-aa + 1j * bb / omega[:, None]), None
        w, _ = row_weights(k, x)
        return -aa * v, -w * bb * v  # ordinary strip: the damping part without speed terms

    am, bm, sam, sbm = assemble(sectional, dofs, x, omega, u)
    return StripResult(
        omega=omega, x=x, added_mass=am, damping=bm, section_added_mass=sam, section_damping=sbm
    )


def section_excitation(
    x, sol: SectionSolution, wave_omega, wave_direction, encounter_omega, *, rho: float, g: float
):
    """2D wave loads per unit length at each station, per unit wave amplitude, phase at x = 0.

    Returns ``froude_krylov`` f_k'(x) = −∫ p_I n_k' dl and ``diffraction_integral``
    d_k'(x) = ρ ∫ φ_D n_k' dl = −ρ ∫ ϕ_k'(ω_e) ∂φ_I/∂n dl (2D Haskind), each (Ω, D, S, 3) for the 2D
    modes sway, heave, roll. At zero speed the 2D diffraction force is iω d_k'.
    """
    w0 = np.asarray(wave_omega, dtype=float)
    beta = np.asarray(wave_direction, dtype=float)
    we = np.asarray(encounter_omega, dtype=float)
    k = w0 * w0 / g
    y, z, ln = sol.y, sol.z, sol.length  # (S, N)
    ny, nz = sol.normal_y, sol.normal_z
    n4 = y * nz - z * ny
    nk = np.stack([ny, nz, n4], axis=-1)  # (S, N, 3) for 2D modes sway, heave, roll
    sym = np.array([False, True, False])  # heave is symmetric
    sb = np.sin(beta)
    # phase along the hull and depth decay, (Ω, D, S, N)
    kk = k[:, None, None, None]
    ez = np.exp(kk * z[None, None])
    arg = kk * sb[None, :, None, None] * y[None, None]
    c, s = np.cos(arg), np.sin(arg)
    ph_x = np.exp(-1j * k[:, None, None] * np.cos(beta)[None, :, None] * x[None, None, :])  # (Ω, D, S)
    # Froude-Krylov: -rho g ∫_full e^{kz} e^{-iky sinβ} n_k dl
    #   = -2 rho g ∫_half e^{kz} (C n_sym or -i S n_anti) dl
    fk = np.empty(w0.shape + beta.shape + x.shape + (3,), dtype=complex)
    for m in range(3):
        kern = c if sym[m] else -1j * s
        fk[..., m] = -2 * rho * g * np.sum(ez * kern * nk[None, None, :, :, m] * ln[None, None], axis=-1)
    fk = fk * ph_x[..., None]
    # diffraction: d = -rho ∫_full phi_k (dphi_I/dn) dl, dphi_I/dn = k phi_I (n3 - i n2 sinβ)
    pot = np.stack([_at(sol, we[:, d], "potential") for d in range(beta.size)], axis=2)  # (S, Ω, D, N, 3)
    pot = np.moveaxis(pot, 0, 2)  # (Ω, D, S, N, 3)
    sbb = sb[None, :, None, None]
    sym_kern = nz[None, None] * c - sbb * ny[None, None] * s  # for symmetric modes
    anti_kern = -1j * (nz[None, None] * s + sbb * ny[None, None] * c)
    pref = -rho * kk * (1j * g / w0[:, None, None, None]) * ez * ln[None, None]
    dif = np.empty_like(fk)
    for m in range(3):
        kern = sym_kern if sym[m] else anti_kern
        dif[..., m] = 2 * np.sum(pref * pot[..., m] * kern, axis=-1)
    dif = dif * ph_x[..., None]
    return fk, dif


def strip_excitation(
    x,
    sol: SectionSolution,
    wave_omega,
    wave_direction,
    *,
    forward_speed: float,
    rho: float,
    g: float,
    dofs=DOFS,
    encounter_omega=None,
):
    """STF wave excitation per unit wave amplitude (e^{+iωt}, phase at the vessel-frame origin).

    Parameters
    ----------
    x
        (S,) stations [m].
    sol
        2D solutions covering |ω_e| of every (ω, β).
    wave_omega, wave_direction
        (Ω,) wave frequencies [rad/s] and (D,) headings β [rad].
    forward_speed
        U [m/s].
    encounter_omega
        (Ω, D) signed encounter frequencies (deep water: ω − ω²U cos β / g when not given).

    Returns
    -------
    froude_krylov, diffraction : numpy.ndarray
        (Ω, D, len(dofs)) complex forces [N/m, N m/m].
    section_froude_krylov, section_diffraction : numpy.ndarray
        (Ω, D, S, len(dofs)) their integrands along the hull [per metre] (the transom end terms of
        the diffraction, point contributions, are not in them).
    """
    w0 = np.asarray(wave_omega, dtype=float)
    beta = np.asarray(wave_direction, dtype=float)
    u = float(forward_speed)
    k = w0 * w0 / g
    we = (
        w0[:, None] - k[:, None] * u * np.cos(beta)[None, :]
        if encounter_omega is None
        else np.asarray(encounter_omega)
    )
    if np.any(np.abs(we) < 1e-6):
        bad = np.argwhere(np.abs(we) < 1e-6)[0]
        raise InputError(
            f"the encounter frequency is zero at wave_omega = {w0[bad[0]]:.6g} rad/s, wave_direction = "
            f"{beta[bad[1]]:.6g} rad (the ship rides with the wave); strip theory has no solution there: "
            "leave that frequency out."
        )
    fk, dif = section_excitation(x, sol, w0, beta, we, rho=rho, g=g)
    nd = len(dofs)
    f_fk = np.zeros(w0.shape + beta.shape + (nd,), dtype=complex)
    f_d = np.zeros_like(f_fk)
    sec_fk = np.zeros(w0.shape + beta.shape + x.shape + (nd,), dtype=complex)
    sec_fd = np.zeros_like(sec_fk)
    for jk, dof in enumerate(dofs):
        w, dw = row_weights(dof, x)
        m = _MODE2D[dof]
        sec_fk[..., jk] = w * fk[..., m]
        f_fk[..., jk] = _integral(sec_fk[..., jk], x)
        h = dif[..., m]  # (Ω, D, S)
        sec_fd[..., jk] = 1j * we[..., None] * w * h + u * dw * h
        f_d[..., jk] = _stf_operator(h, w, dw, x, we, u)
    return f_fk, f_d, sec_fk, sec_fd
