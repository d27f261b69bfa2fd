"""State-space radiation models fitted to hydro data: :func:`fit_radiation` → :class:`RadiationModel`.

The impedance Z(iω) = B(ω) + iω A(ω) of the radiation force −Z ẋ is written (see
:mod:`seakeep.retardation.impulse`) as

    Z(s) = s A∞ + B∞ + C∞/s + K̂(s),

and K̂ — strictly proper, the Laplace transform of the retardation function — is fitted as one
MIMO rational model with poles shared by all entries (:mod:`seakeep.retardation.vectfit`), its
order raised until the added mass and damping it gives reach R² ≥ ``tol`` on every diagonal
entry over the valid band. The realization

    ξ' = A ξ + B ẋ,     μ = C ξ + D ẋ,     μ(s) = (C (sI − A)⁻¹ B + D) ẋ(s) ≈ K̂(s) ẋ(s)

is real, with D = 0, and stable by construction (every pole relocation reflects unstable poles;
the final poles keep a margin, reported). The memory force on the hull is −μ; the C∞ part is not
in the memory block — it is a stiffness, applied as −C∞ x (``stiffness_inf``). At U = 0,
K̂(0) = 0 is imposed exactly (B(0) = 0: no radiation at zero frequency).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from seakeep.errors import InputError, SeakeepWarning
from seakeep.retardation import vectfit as vf
from seakeep.retardation.impulse import RadiationData, asymptotics, radiation_data

__all__ = ["StateSpace", "FitReport", "RadiationModel", "fit_radiation", "r_squared"]


def _frozen(a) -> np.ndarray:
    a = np.array(a, dtype=float, copy=True)
    a.setflags(write=False)
    return a


@dataclass(frozen=True)
class StateSpace:
    """A continuous state-space block, plain read-only arrays:

        ξ' = A ξ + B ẋ + E x,     μ = C ξ + D ẋ.

    The memory of a fit takes the velocity only (E = 0). ``E``, the input of the position, is
    the speed term of a strip-theory model built from zero-speed kernels
    (:func:`seakeep.retardation.strip_speed_model`: the kernels act on ẋ + U L x).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    E: np.ndarray | None = None

    def __post_init__(self):
        if self.E is None:
            object.__setattr__(self, "E", np.zeros_like(np.asarray(self.B, dtype=float)))
        for k in "ABCDE":
            object.__setattr__(self, k, _frozen(getattr(self, k)))

    @property
    def order(self) -> int:
        return self.A.shape[0]

    def transfer(self, s) -> np.ndarray:
        """μ(s)/ẋ(s) = C (sI − A)⁻¹ (B + E/s) + D at the complex frequencies s (K,) → (K, n, n)."""
        s = np.atleast_1d(np.asarray(s, complex))
        eye = np.eye(self.order)
        return np.stack([self.C @ np.linalg.solve(si * eye - self.A, self.B + self.E / si) + self.D for si in s])

    def impulse(self, t) -> np.ndarray:
        """C e^{At} B (T, n, n) at times t ≥ 0 — the kernel of the velocity input (D contributes a
        delta at 0 and is left out; E, the position input, is not in it)."""
        from scipy.linalg import expm

        t = np.asarray(t, float)
        if self.order == 0:
            return np.zeros((t.size,) + self.D.shape)
        lam, v = np.linalg.eig(self.A)
        vinv_b = np.linalg.solve(v, self.B)
        cv = self.C @ v
        out = np.einsum("ik,tk,kj->tij", cv, np.exp(np.outer(t, lam)), vinv_b)
        if not np.all(np.isfinite(out)):  # defective A: fall back on the matrix exponential
            out = np.stack([self.C @ expm(self.A * ti) @ self.B for ti in t])
        return out.real


@dataclass(frozen=True)
class FitReport:
    """What the fit achieved: ``order`` (states), ``n_poles``, ``r2_added_mass`` and
    ``r2_damping`` (n, n) over the valid band (NaN for entries that are zero), ``max_pole_real``
    [rad/s] (< 0), ``passivity_margin`` (the smallest eigenvalue of the symmetric part of Re Z
    over an extended grid ω₁/100 … 100 ω_N, scaled by each DOF's largest diagonal damping on
    both sides — dimensionless; ≥ 0 is passive), ``band``
    (ω_min, ω_max) of the weighted data, ``low_frequency`` how the band the theory does not
    cover was treated, ``added_mass_inf_spread`` (n, n), ``kramers_kronig_residual`` (n, n) of
    the input data, ``impulse_r2`` (n, n) of C e^{At} B against the K(t) of the data."""

    order: int
    n_poles: int
    r2_added_mass: np.ndarray
    r2_damping: np.ndarray
    max_pole_real: float
    passivity_margin: float
    band: tuple
    low_frequency: str
    added_mass_inf_spread: np.ndarray
    kramers_kronig_residual: np.ndarray
    impulse_r2: np.ndarray
    passivity_enforced: bool = False

    def table(self, dofs) -> str:
        """The report as a Markdown table, one row per entry."""
        lines = [f"order {self.order} ({self.n_poles} poles), max pole real part {self.max_pole_real:.3g} rad/s, "
                 f"passivity margin {self.passivity_margin:.3g}, band {self.band[0]:.3g}-{self.band[1]:.3g} rad/s; "
                 f"low frequencies: {self.low_frequency}",
                 "", "| entry | R² A | R² B | R² K(t) | KK residual |", "|---|---|---|---|---|"]
        for i, a in enumerate(dofs):
            for j, b in enumerate(dofs):
                if np.isnan(self.r2_damping[i, j]):
                    continue
                lines.append(f"| {a}-{b} | {self.r2_added_mass[i, j]:.4f} | {self.r2_damping[i, j]:.4f} | "
                             f"{self.impulse_r2[i, j]:.4f} | {self.kramers_kronig_residual[i, j]:.2%} |")
        return "\n".join(lines)


@dataclass(frozen=True)
class RadiationModel:
    """A fitted radiation model (vessel frame, SI).

    Attributes
    ----------
    dofs
        DOF names of the matrix axes.
    forward_speed
        U [m/s] the data was computed at.
    added_mass_inf, damping_inf, stiffness_inf
        A∞, B∞, C∞ (n, n): the radiation force is −A∞ ẍ − B∞ ẋ − C∞ x − μ.
    memory
        :class:`StateSpace` of μ(s) = (C (sI − A)⁻¹ B + D) ẋ(s) ≈ K̂(s) ẋ(s), where
        K̂(iω) = [B(ω) − B∞] + iω [A(ω) − A∞ + C∞/ω²].
    report
        :class:`FitReport`.
    """

    dofs: tuple
    forward_speed: float
    added_mass_inf: np.ndarray
    damping_inf: np.ndarray
    stiffness_inf: np.ndarray
    memory: StateSpace
    report: FitReport = field(repr=False)

    def __post_init__(self):
        for k in ("added_mass_inf", "damping_inf", "stiffness_inf"):
            object.__setattr__(self, k, _frozen(getattr(self, k)))

    def frequency_response(self, omega):
        """Added mass and damping of the model at ω (W,) [rad/s] > 0: arrays (W, n, n)."""
        w = np.atleast_1d(np.asarray(omega, float))
        if np.any(w <= 0) or not np.all(np.isfinite(w)):
            raise InputError("omega must be finite and > 0 rad/s.")
        k = self.memory.transfer(1j * w)
        a = self.added_mass_inf[None] - self.stiffness_inf[None] / w[:, None, None] ** 2 + k.imag / w[:, None, None]
        b = self.damping_inf[None] + k.real
        return a, b

    def applied_to(self, ds: xr.Dataset) -> xr.Dataset:
        """A copy of the hydro dataset ``ds`` with its added mass and damping replaced by the
        model's at ``ds``'s frequencies (everything else kept: excitation, restoring, mask) —
        for comparing, e.g. RAOs, the model against the data it was fitted to."""
        a, b = self.frequency_response(ds["omega"].values)
        out = ds.copy()
        out["added_mass"] = (ds["added_mass"].dims, a)
        out["radiation_damping"] = (ds["radiation_damping"].dims, b)
        return out

    def to_dataset(self) -> xr.Dataset:
        """The model as an xarray Dataset (NetCDF-ready: real arrays, the report in attributes)."""
        d = list(self.dofs)
        n_states = self.memory.order
        ds = xr.Dataset(
            {"added_mass_inf": (("influenced_dof", "radiating_dof"), np.array(self.added_mass_inf)),
             "damping_inf": (("influenced_dof", "radiating_dof"), np.array(self.damping_inf)),
             "stiffness_inf": (("influenced_dof", "radiating_dof"), np.array(self.stiffness_inf)),
             "memory_A": (("state", "state_in"), np.array(self.memory.A)),
             "memory_B": (("state", "radiating_dof"), np.array(self.memory.B)),
             "memory_C": (("influenced_dof", "state_in"), np.array(self.memory.C)),
             "memory_D": (("influenced_dof", "radiating_dof"), np.array(self.memory.D)),
             "memory_E": (("state", "radiating_dof"), np.array(self.memory.E)),
             "r2_added_mass": (("influenced_dof", "radiating_dof"), np.array(self.report.r2_added_mass)),
             "r2_damping": (("influenced_dof", "radiating_dof"), np.array(self.report.r2_damping)),
             "impulse_r2": (("influenced_dof", "radiating_dof"), np.array(self.report.impulse_r2)),
             "added_mass_inf_spread": (("influenced_dof", "radiating_dof"), np.array(self.report.added_mass_inf_spread)),
             "kramers_kronig_residual": (("influenced_dof", "radiating_dof"),
                                         np.array(self.report.kramers_kronig_residual))},
            coords={"influenced_dof": d, "radiating_dof": d, "state": np.arange(n_states),
                    "state_in": np.arange(n_states), "forward_speed": self.forward_speed},
            attrs={"kind": "seakeep radiation model", "schema_version": 1, "order": self.report.order,
                   "n_poles": self.report.n_poles, "max_pole_real": self.report.max_pole_real,
                   "passivity_margin": self.report.passivity_margin, "band_min": self.report.band[0],
                   "band_max": self.report.band[1], "low_frequency": self.report.low_frequency,
                   "passivity_enforced": int(self.report.passivity_enforced),
                   "memory": "xi' = A xi + B xdot + E x, mu = C xi + D xdot; radiation force -A_inf xddot - B_inf xdot "
                             "- C_inf x - mu"})
        return ds

    @classmethod
    def from_dataset(cls, ds: xr.Dataset) -> "RadiationModel":
        """Rebuild a model written by :meth:`to_dataset` (or read back from its NetCDF file)."""
        if ds.attrs.get("kind") != "seakeep radiation model":
            raise InputError("not a seakeep radiation model dataset (attribute kind is missing); write one with "
                             "RadiationModel.to_dataset().")
        v = {k: np.asarray(ds[k].values) for k in ds.data_vars}
        rep = FitReport(order=int(ds.attrs["order"]), n_poles=int(ds.attrs["n_poles"]),
                        r2_added_mass=v["r2_added_mass"], r2_damping=v["r2_damping"],
                        max_pole_real=float(ds.attrs["max_pole_real"]),
                        passivity_margin=float(ds.attrs["passivity_margin"]),
                        band=(float(ds.attrs["band_min"]), float(ds.attrs["band_max"])),
                        low_frequency=str(ds.attrs["low_frequency"]),
                        added_mass_inf_spread=v["added_mass_inf_spread"],
                        kramers_kronig_residual=v["kramers_kronig_residual"], impulse_r2=v["impulse_r2"],
                        passivity_enforced=bool(ds.attrs.get("passivity_enforced", 0)))
        return cls(dofs=tuple(str(d) for d in ds["influenced_dof"].values),
                   forward_speed=float(ds["forward_speed"].values), added_mass_inf=v["added_mass_inf"],
                   damping_inf=v["damping_inf"], stiffness_inf=v["stiffness_inf"],
                   memory=StateSpace(v["memory_A"], v["memory_B"], v["memory_C"], v["memory_D"], v.get("memory_E")),
                   report=rep)


def r_squared(y, yhat, axis=0):
    """Coefficient of determination 1 − Σ(y − ŷ)²/Σ(y − ȳ)² along ``axis`` (NaN where y is constant)."""
    y, yhat = np.asarray(y), np.asarray(yhat)
    ss_res = np.sum((y - yhat) ** 2, axis=axis)
    ss_tot = np.sum((y - y.mean(axis=axis, keepdims=True)) ** 2, axis=axis)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(ss_tot > 0, 1 - ss_res / ss_tot, np.nan)


#: Weight of the extrapolated tail points beyond the data (the data have 1).
TAIL_WEIGHT = 0.03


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
    return wgt, (f"not fitted below {cut:.3g} rad/s (weight 0; the theory's mask); the model's diagonal damping "
                 "there constrained >= 0")


def _passivity(model_k, binf, w_ext, dscale):
    """Eigenvalues of S sym(B∞ + Re K̂(iω)) S over w_ext, S = diag(1/dscale) (dimensionless)."""
    kk = model_k(1j * w_ext)
    re = binf[None] + kk.real
    sym = 0.5 * (re + np.transpose(re, (0, 2, 1))) / np.outer(dscale, dscale)[None]
    lam, vec = np.linalg.eigh(sym)
    return lam, vec


def fit_radiation(ds: xr.Dataset, *, tol: float = 0.999, max_order: int = 24, enforce_passivity: bool = False,
                  iterations: int = 12) -> RadiationModel:
    """Fit a stable state-space radiation model to a hydro dataset.

    Parameters
    ----------
    ds
        Hydro dataset (any theory, or :func:`seakeep.hydro.hydro_dataset` from arrays).
    tol
        R² the added mass and damping of the model must reach on every diagonal entry over the
        valid band; the number of poles grows (one pair at a time) until they do.
    max_order
        Most poles (complex pairs count two); if ``tol`` is not reached the best model is
        returned with a :class:`~seakeep.errors.SeakeepWarning`.
    enforce_passivity
        Perturb the residues (least change, linear constraints) until the symmetric part of
        Re Z(iω) is positive semi-definite on an extended grid (ω₁/100 … 100 ω_N). Meant for
        U = 0; with speed the radiation force need not be passive.
    iterations
        Pole relocations per order.

    Notes
    -----
    Frequencies the dataset's mask excludes (the 2.5D theory below τ = 1/4) get no weight; there
    the model's diagonal damping is constrained to be ≥ 0 (the least residue change that makes it
    so) and the size of its added mass reported (``report.low_frequency``).

    Returns
    -------
    RadiationModel
    """
    from seakeep.hydro.causality import kramers_kronig_residual
    from seakeep.retardation.impulse import _kernel, _tail, default_time_grid

    if not (0.0 < tol < 1.0):
        raise InputError(f"tol is an R² in (0, 1); got {tol!r}.")
    if int(max_order) < 2:
        raise InputError(f"max_order must be >= 2; got {max_order!r}.")
    data = radiation_data(ds)
    w, u = data.omega, data.forward_speed
    n = len(data.dofs)
    a_fit, b_fit = data.added_mass, data.damping
    freq_weight, low_note = _low_frequency_weight(data)
    weight_band = data.valid
    fitted = RadiationData(omega=w, added_mass=a_fit, damping=b_fit, valid=weight_band, dofs=data.dofs,
                           forward_speed=u, rho=data.rho, g=data.g)
    asy = asymptotics(fitted)
    ainf, binf, cinf = asy.added_mass_inf, asy.damping_inf, asy.stiffness_inf
    s = 1j * w
    # K̂(iω) = [B − B∞] + iω[A − A∞ + C∞/ω²]
    kh = (b_fit - binf) + 1j * w[:, None, None] * (a_fit - ainf + cinf / w[:, None, None] ** 2)
    h = kh.reshape(w.size, n * n)
    diag = np.abs(np.einsum("wii->wi", kh)[weight_band]).max(axis=0)
    scale = np.sqrt(np.outer(diag, diag)).reshape(-1)
    entry_max = np.abs(h[weight_band]).max(axis=0)
    active = entry_max > 1e-9 * np.maximum(scale, 1e-300)
    wt = np.where(active[None], freq_weight[:, None] / np.maximum(np.maximum(entry_max, 1e-3 * scale), 1e-300),
                  0.0)
    constraint_zero = u == 0.0
    wb = w[weight_band]
    # the tail beyond the data, as weak extra points up to 4 ω_N: B − B∞ ≈ c/ω^p (as K(t) assumes)
    # and A − A∞ + C∞/ω² falling like 1/ω² from its last value (a strictly proper memory) — so the
    # model's out-of-band behaviour, which K(0+) integrates, is the data's assumed one
    w_tail = wb[-1] * np.geomspace(1.25, 4.0, 6)
    m_last = (a_fit - ainf + cinf / w[:, None, None] ** 2)[np.flatnonzero(weight_band)[-1]]
    k_tail = (asy.tail_coefficient[None] / w_tail[:, None, None] ** asy.tail_power[None]
              + 1j * w_tail[:, None, None] * m_last[None] * (wb[-1] / w_tail[:, None, None]) ** 2)
    s_fit = np.concatenate([s, 1j * w_tail])
    h_fit = np.concatenate([h, k_tail.reshape(w_tail.size, n * n)])
    wt_fit = np.concatenate([wt, TAIL_WEIGHT * np.repeat(wt.max(axis=0)[None], w_tail.size, axis=0)])
    best = None
    for n_pairs in range(1, max(1, int(max_order) // 2) + 1):
        real, pairs = np.zeros(0), vf.initial_poles(wb[0], wb[-1], n_pairs)
        for _ in range(int(iterations)):
            real, pairs = vf.relocate_poles(s_fit, h_fit, wt_fit, real, pairs)
        real, pairs = _margin(real, pairs, wb[0])
        # poles far above the band act there as constants and would blur B∞ into a spike of K(t)
        real, pairs = real[np.abs(real) <= 5 * wb[-1]], pairs[np.abs(pairs) <= 5 * wb[-1]]
        g0 = vf.basis(np.array([0.0 + 0j]), real, pairs)[0].real if constraint_zero else None
        coef = vf.fit_residues(s_fit, h_fit, wt_fit, real, pairs, constraint=g0, constant=not constraint_zero)
        if not constraint_zero:  # a real constant, fitted with the residues, refines B∞ (memory strictly proper)
            d = coef[-1].reshape(n, n)
            coef = coef[:-1]
        else:
            d = np.zeros((n, n))
        hf = vf.evaluate(s, real, pairs, coef).reshape(w.size, n, n)
        a_m = ainf - cinf / w[:, None, None] ** 2 + hf.imag / w[:, None, None]
        b_m = binf + d + hf.real
        r2a = np.where(active.reshape(n, n), r_squared(a_fit[weight_band], a_m[weight_band]), np.nan)
        r2b = np.where(active.reshape(n, n), r_squared(b_fit[weight_band], b_m[weight_band]), np.nan)
        score = min(np.nanmin(np.diag(r2a)), np.nanmin(np.diag(r2b)))
        if best is None or score > best[0] + 1e-6:
            best = (score, real, pairs, coef, r2a, r2b, d)
        if score >= tol:
            break
    score, real, pairs, coef, r2a, r2b, d = best
    binf = binf + d
    h_fit = h_fit - np.tile(d.reshape(-1), (h_fit.shape[0], 1))
    if score < tol:
        warnings.warn(f"fit_radiation: the best model ({real.size + 2 * pairs.size} poles) reaches R² = {score:.4f} "
                      f"on the diagonal, below tol = {tol}; raise max_order (now {max_order}) or check the data "
                      "(the report's Kramers–Kronig residual).", SeakeepWarning, stacklevel=2)
    w_ext = np.geomspace(w[0] / 100, w[-1] * 100, 400)
    enforced = False
    dscale = np.sqrt(np.maximum(np.abs(np.einsum("wii->wi", b_fit)).max(axis=0), 1e-300))
    if enforce_passivity:
        coef, enforced = _enforce_passivity(s_fit, h_fit, wt_fit, real, pairs, coef, binf, w_ext, n,
                                            g0 if constraint_zero else None, dscale)
        hf = vf.evaluate(s, real, pairs, coef).reshape(w.size, n, n)
        a_m = ainf - cinf / w[:, None, None] ** 2 + hf.imag / w[:, None, None]
        b_m = binf + hf.real
        r2a = np.where(active.reshape(n, n), r_squared(a_fit[weight_band], a_m[weight_band]), np.nan)
        r2b = np.where(active.reshape(n, n), r_squared(b_fit[weight_band], b_m[weight_band]), np.nan)
    if not weight_band.all():
        # below the theory's limit the fit has no data: constrain the model there to a diagonal
        # damping >= 0 (the same least-change residue perturbation, on the diagonal only)
        coef, lifted = _enforce_passivity(s_fit, h_fit, wt_fit, real, pairs, coef, binf, w[~weight_band], n,
                                          g0 if constraint_zero else None, dscale, diagonal_only=True)
        low_note += "; enforced" if lifted else "; satisfied without change"
        if lifted:
            hf = vf.evaluate(s, real, pairs, coef).reshape(w.size, n, n)
            a_m = ainf - cinf / w[:, None, None] ** 2 + hf.imag / w[:, None, None]
            b_m = binf + hf.real
            r2a = np.where(active.reshape(n, n), r_squared(a_fit[weight_band], a_m[weight_band]), np.nan)
            r2b = np.where(active.reshape(n, n), r_squared(b_fit[weight_band], b_m[weight_band]), np.nan)
    memory = _realize(real, pairs, coef, n)
    lam, _ = _passivity(lambda z: memory.transfer(z), binf, w_ext, dscale)
    margin = float(lam.min())
    if not weight_band.all():
        # the memory's added mass there, A − A∞ + C∞/ω² (the C∞/ω² growth is stiffness, not memory)
        w_low, wv = w[~weight_band], w[weight_band]
        mem_low = np.einsum("wii->wi", memory.transfer(1j * w_low).imag / w_low[:, None, None])
        mem_val = np.einsum("wii->wi", (a_fit - ainf + cinf / w[:, None, None] ** 2)[weight_band])
        excess = float(np.max(np.abs(mem_low).max(axis=0) / np.maximum(np.abs(mem_val).max(axis=0), 1e-300)))
        low_note += (f"; there the memory's diagonal added mass is at most {excess:.2g} x its largest on the valid "
                     f"band ({wv[0]:.3g}-{wv[-1]:.3g} rad/s)")
    t = default_time_grid(w)
    power, tail = _tail(w, b_fit - binf, weight_band)
    k_data = _kernel(fitted, binf, power, tail, t)
    k_model = memory.impulse(t)
    r2k = np.where(active.reshape(n, n), r_squared(k_data, k_model), np.nan)
    kk = kramers_kronig_residual(ds).values
    poles = np.concatenate([real, pairs])
    report = FitReport(order=memory.order, n_poles=int(real.size + 2 * pairs.size), r2_added_mass=r2a,
                       r2_damping=r2b, max_pole_real=float(poles.real.max()), passivity_margin=margin,
                       band=(float(wb[0]), float(wb[-1])), low_frequency=low_note,
                       added_mass_inf_spread=asy.added_mass_inf_spread, kramers_kronig_residual=kk, impulse_r2=r2k,
                       passivity_enforced=enforced)
    return RadiationModel(dofs=data.dofs, forward_speed=u, added_mass_inf=ainf, damping_inf=binf,
                          stiffness_inf=cinf, memory=memory, report=report)


def _margin(real, pairs, w_min):
    """Keep every pole at least 1 % of ω_min (and of its own modulus, 1e-3) left of the axis."""
    m = 0.01 * w_min
    real = np.minimum(real, -m)
    pairs = np.where(pairs.real > -max(m, 0.0), -np.maximum(m, 1e-3 * np.abs(pairs)) + 1j * pairs.imag, pairs)
    return real, pairs


def _realize(real, pairs, coef, n):
    """Real state-space realization of Σ c/(s − a) (coefficients on :func:`vectfit.basis`), with
    n states per pole (one per input): real pole a → ξ' = a ξ + u, y = c ξ; pair a = σ + iω with
    residue r = c1 + i c2 (the basis's coefficient pair means r/(s − a) + r̄/(s − ā)) → states
    (ξr, ξi): ξr' = σ ξr − ω ξi + u, ξi' = ω ξr + σ ξi, y = 2 (c1 ξr − c2 ξi)."""
    blocks_a, blocks_b, blocks_c = [], [], []
    eye = np.eye(n)
    col = 0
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
    from scipy.linalg import block_diag

    big_a = block_diag(*blocks_a) if blocks_a else np.zeros((0, 0))
    big_b = np.vstack(blocks_b) if blocks_b else np.zeros((0, n))
    big_c = np.hstack(blocks_c) if blocks_c else np.zeros((n, 0))
    return StateSpace(big_a, big_b, big_c, np.zeros((n, n)))


def _enforce_passivity(s, h, wt, real, pairs, coef, binf, w_ext, n, g0, dscale, *, diagonal_only=False,
                       max_iter=200):
    """Least change of the fit (in its own weighted least-squares norm over the band) that lifts
    the negative eigenvalues of sym(B∞ + Re K̂) on ``w_ext`` to zero.

    The matrices are scaled by ``dscale`` (√ of each DOF's largest diagonal damping) on both sides
    — a congruence, so definiteness is unchanged, but the eigenvalues become dimensionless and
    comparable across DOFs of different units. With ``diagonal_only`` only the diagonal entries
    are kept ≥ 0 (the unit vectors stand for the eigenvectors). Each pass linearises at the local
    minima of the smallest eigenvalue over ω: with v its
    eigenvector, v·Re ΔK̂(iω)·v = −1.05 λ is linear in the residues (the poles are fixed). The
    constraints gathered so far and K̂(0) = 0 (at U = 0) are kept, and the KKT system of
    min ‖W Φ Δc‖² subject to them solved; repeated until no eigenvalue is negative.
    """
    phi_ext = vf.basis(1j * w_ext, real, pairs).real  # (E, N): Re of the basis
    nb = phi_ext.shape[1]
    nn = n * n
    phi = vf.basis(s, real, pairs)
    # the fit's metric: Σ_m ‖w_m Φ Δc_m‖² → block-diagonal Q (flat index b * nn + m)
    q = np.zeros((nb * nn, nb * nn))
    for m in range(nn):
        a = np.concatenate([(wt[:, m][:, None] * phi).real, (wt[:, m][:, None] * phi).imag], axis=0)
        idx = np.arange(nb) * nn + m
        q[np.ix_(idx, idx)] = a.T @ a
    # entries zero by symmetry (no weight) stay zero: only the others' residues are unknowns
    keep = np.flatnonzero(np.tile(np.any(wt > 0, axis=0), nb))
    q = q[np.ix_(keep, keep)]
    q += 1e-12 * np.trace(q) / q.shape[0] * np.eye(q.shape[0])
    rows, rhs = [], []
    if g0 is not None:  # keep K̂(0) = 0 on every entry
        for m in range(nn):
            r = np.zeros(nb * nn)
            r[np.arange(nb) * nn + m] = g0
            rows.append(r)
            rhs.append(0.0)
    fixed = len(rows)
    symb = 0.5 * (binf + binf.T)
    changed = False
    tol = None
    for _ in range(max_iter):
        kk = (vf.basis(1j * w_ext, real, pairs) @ coef).reshape(w_ext.size, n, n)
        re = binf[None] + kk.real
        sym = 0.5 * (re + np.transpose(re, (0, 2, 1))) / np.outer(dscale, dscale)[None]
        if diagonal_only:
            lam = np.einsum("wii->wi", sym)
            vec = np.broadcast_to(np.eye(n), sym.shape)
        else:
            lam, vec = np.linalg.eigh(sym)
        lmin = lam.min(axis=1)
        if tol is None:
            tol = 1e-9 * max(float(np.abs(lam).max()), 1e-300)  # negative below this is a violation
        if lmin.min() >= -tol:
            break
        changed = True
        act, target = list(rows[:fixed]), [0.0] * fixed
        flat = coef.reshape(-1)
        for e in np.flatnonzero(lmin < -tol):  # the violations now, at the local minima over ω
            if (e == 0 or lmin[e] <= lmin[e - 1]) and (e == lmin.size - 1 or lmin[e] <= lmin[e + 1]):
                for qv in np.flatnonzero(lam[e] < -tol):
                    v = vec[e, :, qv] / dscale  # back to the DOFs' units: the congruence S v
                    # v·Re K̂(iω_e)·v = Σ_b phi_ext[e, b] Σ_ij v_i v_j c[b, ij]: linear in the residues
                    r = np.outer(phi_ext[e], np.outer(v, v).reshape(-1)).reshape(-1)
                    now = float(v @ symb @ v + r @ flat)
                    act.append(r)
                    target.append(50.0 * tol * float(v @ (dscale**2 * v)) - 1.05 * now)
        g = np.array(act)[:, keep]
        kkt = np.block([[q, g.T], [g, np.zeros((g.shape[0], g.shape[0]))]])
        sol = np.linalg.lstsq(kkt, np.concatenate([np.zeros(keep.size), target]), rcond=None)[0]
        dc = np.zeros(nb * nn)
        dc[keep] = sol[: keep.size]
        coef = coef + dc.reshape(nb, nn)
    return coef, changed
