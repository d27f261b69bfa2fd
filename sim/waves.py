"""Waves for the simulator: spectra, directional spreading and wave realizations.

Conventions (docs/conventions.md): the wave direction β is where the waves travel to, measured
from the vessel's +x axis counter-clockwise (β = π head seas); time-harmonic quantities are
Re[· e^{+iωt}]; deep water unless a depth is given. A realization is a sum of components

    η(x, y, t) = Σ a_j cos(ω_e,j t − k_j (x cos β_j + y sin β_j) + φ_j)

in the vessel frame moving at U along +x, with the *signed* encounter frequency
ω_e = ω − k U cos β: in following seas a component the vessel overtakes has ω_e < 0 and its
phase runs backwards — kept as it is, so that the response, Re[H(ω_e) a e^{i(ω_e t + …)}] with
H(−ω) = conj H(ω), is right without folding the frequency.

Spectra are one-sided, S(ω) [m² s/rad], with ∫S dω = Hs²/16:

- ITTC–Bretschneider / Pierson–Moskowitz in (Hs, Tp): S = (5/16) Hs² ω_p⁴ ω⁻⁵ exp(−1.25 (ω_p/ω)⁴);
- JONSWAP: S_PM γ^r, r = exp(−(ω − ω_p)²/(2 σ² ω_p²)), σ = 0.07 below ω_p and 0.09 above
  (DNV-RP-C205, 2010, §3.5.5), rescaled so that ∫S dω = Hs²/16 exactly (DNV's factor
  1 − 0.287 ln γ does so only approximately);
- cos-2s spreading D(θ) = G(s) cos^{2s}((θ − β₀)/2), G(s) = Γ(s + 1)/(2√π Γ(s + ½)) (Longuet-Higgins
  et al. 1963), ∫D dθ = 1 over (−π, π].
"""

from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass

import numpy as np

from seakeep import lazy
from seakeep.conventions import wavenumber
from seakeep.errors import InputError, SeakeepWarning

integrate = lazy.module("scipy.integrate")

__all__ = ["Sea", "WaveRealization", "pierson_moskowitz", "jonswap", "spreading", "realize"]


def _positive(**kw):
    for k, v in kw.items():
        if isinstance(v, bool) or not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise InputError(f"{k} must be a finite number > 0; got {v!r}.")


def pierson_moskowitz(omega, *, hs: float, tp: float) -> np.ndarray:
    """ITTC–Bretschneider (two-parameter Pierson–Moskowitz) spectrum S(ω) [m² s/rad]."""
    _positive(hs=hs, tp=tp)
    w = np.asarray(omega, dtype=float)
    wp = 2 * math.pi / tp
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        s = 5.0 / 16.0 * hs**2 * wp**4 / w**5 * np.exp(-1.25 * (wp / w) ** 4)
    return np.where(w > 0, s, 0.0)


def _jonswap_shape(w, wp, gamma):
    sigma = np.where(w <= wp, 0.07, 0.09)
    return gamma ** np.exp(-((w - wp) ** 2) / (2 * sigma**2 * wp**2))


def jonswap(omega, *, hs: float, tp: float, gamma: float = 3.3) -> np.ndarray:
    """JONSWAP spectrum S(ω) [m² s/rad] with ∫S dω = Hs²/16 (peak enhancement ``gamma`` ≥ 1)."""
    _positive(hs=hs, tp=tp, gamma=gamma)
    if gamma < 1:
        raise InputError(f"gamma must be >= 1 (1 is Pierson–Moskowitz); got {gamma!r}.")
    wp = 2 * math.pi / tp
    w = np.asarray(omega, dtype=float)
    return pierson_moskowitz(w, hs=hs, tp=tp) * _jonswap_shape(w, wp, gamma) / _jonswap_norm(float(gamma))


@functools.lru_cache(maxsize=64)
def _jonswap_norm(gamma: float) -> float:
    """∫S_PM·γ^r / ∫S_PM — a function of γ only (both spectra scale with ω/ω_p), so computed
    once per γ on a grid of ω/ω_p."""
    grid = np.linspace(0.2, 30.0, 60000)
    pm = pierson_moskowitz(grid, hs=1.0, tp=2 * math.pi)
    return float(
        integrate.trapezoid(pm * _jonswap_shape(grid, 1.0, gamma), grid) / integrate.trapezoid(pm, grid)
    )


@functools.lru_cache(maxsize=64)
def _range_of_peak(gamma: float) -> tuple:
    """[ω_lo, ω_hi]/ω_p holding all but 0.1 % of a JONSWAP spectrum's variance at either end."""
    grid = np.linspace(0.3, 20.0, 20000)
    c = np.cumsum(jonswap(grid, hs=1.0, tp=2 * math.pi, gamma=gamma))
    c /= c[-1]
    return float(grid[np.searchsorted(c, 1e-3)]), float(grid[np.searchsorted(c, 1 - 1e-3)])


def spreading(theta, *, s: float, mean_direction: float = 0.0) -> np.ndarray:
    """cos-2s directional spreading D(θ) [1/rad], ∫D dθ = 1 over a full turn."""
    _positive(s=s)
    d = np.angle(np.exp(1j * (np.asarray(theta, dtype=float) - mean_direction)))
    g = math.exp(math.lgamma(s + 1) - math.lgamma(s + 0.5)) / (2 * math.sqrt(math.pi))
    return g * np.cos(0.5 * d) ** (2 * s)


@dataclass(frozen=True)
class WaveRealization:
    """One realization of a sea, relative to a vessel moving at ``forward_speed`` along +x.

    Arrays (N,): ``omega`` [rad/s] (absolute), ``direction`` β [rad], ``amplitude`` [m],
    ``phase`` φ [rad], ``wavenumber`` k [rad/m]. ``encounter_omega`` is signed.
    """

    omega: np.ndarray
    direction: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    wavenumber: np.ndarray
    forward_speed: float
    g: float = 9.81

    def __post_init__(self):
        for k in ("omega", "direction", "amplitude", "phase", "wavenumber"):
            a = np.array(getattr(self, k), dtype=float, copy=True).reshape(-1)
            a.setflags(write=False)
            object.__setattr__(self, k, a)
        n = {getattr(self, k).size for k in ("omega", "direction", "amplitude", "phase", "wavenumber")}
        if len(n) != 1:
            raise InputError("omega, direction, amplitude, phase and wavenumber must have the same length.")

    @property
    def encounter_omega(self) -> np.ndarray:
        """ω_e = ω − k U cos β [rad/s], signed (negative: the vessel overtakes the component)."""
        return self.omega - self.wavenumber * self.forward_speed * np.cos(self.direction)

    def elevation(self, t, x=0.0, y=0.0) -> np.ndarray:
        """η [m] at vessel-frame points (x, y) [m] and times t [s]; broadcasts t against x, y."""
        t, x, y = np.broadcast_arrays(np.asarray(t, float), np.asarray(x, float), np.asarray(y, float))
        out = np.zeros(t.shape)
        we = self.encounter_omega
        kx = self.wavenumber * np.cos(self.direction)
        ky = self.wavenumber * np.sin(self.direction)
        for j in range(self.omega.size):  # components one by one: memory stays O(points)
            out += self.amplitude[j] * np.cos(we[j] * t - kx[j] * x - ky[j] * y + self.phase[j])
        return out

    def surface(self, t, x, y) -> np.ndarray:  # η [m] (F, V) at (x, y) (V,), t (F,): surface_patch
        return self.surface_patch(x, y)(t)

    def surface_patch(self, x, y):
        """η on fixed vessel-frame points (x, y) (V,) [m] as a function of times t (F,) → (F, V): the
        spatial factor a e^{i(φ − k·x)} once, then two real matrix products a call (for drawing)."""
        kx, ky = self.wavenumber * np.cos(self.direction), self.wavenumber * np.sin(self.direction)
        sp = self.amplitude[:, None] * np.exp(1j * (self.phase[:, None] - np.outer(kx, x) - np.outer(ky, y)))
        re, im, we = np.ascontiguousarray(sp.real), np.ascontiguousarray(sp.imag), self.encounter_omega
        return lambda t: np.cos(wt := np.outer(np.atleast_1d(t), we)) @ re - np.sin(wt) @ im

    def complex_amplitudes(self) -> np.ndarray:
        """a e^{iφ} (N,): η at the origin is Re Σ a e^{i(ω_e t + φ)}."""
        return self.amplitude * np.exp(1j * self.phase)


@dataclass(frozen=True)
class Sea:
    """A sea state, relative to the vessel's course (frozen).

    Build with :meth:`regular`, :meth:`jonswap` or :meth:`pierson_moskowitz`; draw realizations
    with :meth:`realize`.
    """

    kind: str
    hs: float = math.nan
    tp: float = math.nan
    gamma: float = 1.0
    direction: float = math.pi
    spreading: float | None = None
    amplitude: float = math.nan
    omega: float = math.nan
    depth: float = math.inf

    @classmethod
    def regular(
        cls, *, amplitude: float, omega: float, direction: float = math.pi, depth: float = math.inf
    ) -> "Sea":
        """A regular wave of amplitude [m], frequency ω [rad/s] and direction β [rad]."""
        _positive(amplitude=amplitude, omega=omega)
        return cls(
            kind="regular",
            amplitude=float(amplitude),
            omega=float(omega),
            direction=float(direction),
            depth=float(depth),
        )

    @classmethod
    def jonswap(
        cls,
        *,
        hs: float,
        tp: float,
        gamma: float = 3.3,
        direction: float = math.pi,
        spreading: float | None = None,
        depth: float = math.inf,
    ) -> "Sea":
        """JONSWAP sea of significant height Hs [m], peak period Tp [s]; cos-2s spreading
        exponent ``spreading`` (None: long-crested)."""
        _positive(hs=hs, tp=tp, gamma=gamma)
        if spreading is not None:
            _positive(spreading=spreading)
        return cls(
            kind="jonswap",
            hs=float(hs),
            tp=float(tp),
            gamma=float(gamma),
            direction=float(direction),
            spreading=spreading,
            depth=float(depth),
        )

    @classmethod
    def pierson_moskowitz(
        cls,
        *,
        hs: float,
        tp: float,
        direction: float = math.pi,
        spreading: float | None = None,
        depth: float = math.inf,
    ) -> "Sea":
        """ITTC–Bretschneider sea (JONSWAP with γ = 1)."""
        return cls.jonswap(hs=hs, tp=tp, gamma=1.0, direction=direction, spreading=spreading, depth=depth)

    def spectrum(self, omega) -> np.ndarray:
        """S(ω) [m² s/rad] (one-sided); a regular sea has none (raises)."""
        if self.kind == "regular":
            raise InputError("a regular sea has no spectrum; its amplitude and omega are the wave.")
        return jonswap(omega, hs=self.hs, tp=self.tp, gamma=self.gamma)

    def frequency_range(self) -> tuple:
        """[ω_lo, ω_hi] holding all but 0.1 % of the variance at either end [rad/s]."""
        if self.kind == "regular":
            raise InputError("a regular sea has no spectrum; its amplitude and omega are the wave.")
        wp = 2 * math.pi / self.tp
        lo, hi = _range_of_peak(float(self.gamma))  # the range scales with ω_p
        return lo * wp, hi * wp

    def realize(
        self,
        *,
        forward_speed: float,
        rng: np.random.Generator | None = None,
        seed: int | None = None,
        n_components: int = 200,
        omega_range=None,
        random_amplitudes: bool = False,
        direction_range=None,
        g: float = 9.81,
    ) -> WaveRealization:
        """Draw a realization: ``n_components`` frequencies, one in each of equal bins over
        ``omega_range`` (default :meth:`frequency_range`), placed at random inside its bin (so
        that the record does not repeat), amplitudes √(2 S Δω) — or Rayleigh-distributed with
        that mean square when ``random_amplitudes`` — uniform random phases, and with spreading
        a direction for each drawn from D(θ). A regular sea is one component of phase 0.

        Give an explicit ``rng`` (a :class:`numpy.random.Generator`) or a ``seed``.
        ``direction_range`` (lo, hi) [rad] truncates the spreading to those directions (the
        headings a vessel's excitation covers), renormalised.
        """
        u = float(forward_speed)
        if not math.isfinite(u):
            raise InputError(f"forward_speed must be finite; got {forward_speed!r}.")
        if self.kind == "regular":
            k = float(wavenumber(self.omega, g=g, depth=self.depth))
            return WaveRealization(
                omega=[self.omega],
                direction=[self.direction],
                amplitude=[self.amplitude],
                phase=[0.0],
                wavenumber=[k],
                forward_speed=u,
                g=g,
            )
        if rng is None:
            if seed is None:
                raise InputError(
                    "give rng= (numpy.random.Generator) or seed= so that the sea can be reproduced."
                )
            rng = np.random.default_rng(seed)
        n = int(n_components)
        if n < 1:
            raise InputError(f"n_components must be >= 1; got {n_components!r}.")
        lo, hi = (
            self.frequency_range() if omega_range is None else (float(omega_range[0]), float(omega_range[1]))
        )
        if not (0 < lo < hi):
            raise InputError(f"omega_range must be 0 < lo < hi; got {lo!r}, {hi!r}.")
        edges = np.linspace(lo, hi, n + 1)
        dw = edges[1] - edges[0]
        w = edges[:-1] + dw * rng.uniform(size=n)
        var = self.spectrum(w) * dw
        amp = np.sqrt(2 * var)
        if random_amplitudes:
            amp = np.sqrt(-2.0 * var * np.log(1.0 - rng.uniform(size=n)))  # Rayleigh, E[a²] = 2 S Δω
        phase = rng.uniform(0.0, 2 * math.pi, size=n)
        if self.spreading is None:
            beta = np.full(n, self.direction)
        else:
            th = np.linspace(-math.pi, math.pi, 4001)
            if direction_range is not None:
                lo_d = float(np.angle(np.exp(1j * (direction_range[0] - self.direction))))
                hi_d = float(np.angle(np.exp(1j * (direction_range[1] - self.direction))))
                th = np.linspace(min(lo_d, hi_d), max(lo_d, hi_d), 4001)
            cdf = np.cumsum(spreading(th, s=self.spreading))
            cdf = (cdf - cdf[0]) / (cdf[-1] - cdf[0])
            beta = self.direction + np.interp(rng.uniform(size=n), cdf, th)
        k = wavenumber(w, g=g, depth=self.depth)
        return WaveRealization(
            omega=w, direction=beta, amplitude=amp, phase=phase, wavenumber=k, forward_speed=u, g=g
        )


def realize(vessel, sea, *, rng=None, seed=None, n_components: int = 200) -> WaveRealization:
    """Draw ``sea`` for ``vessel`` over the part of its band the vessel's excitation covers (and
    its spreading over the vessel's headings); warn, naming the share, when more than 1 % of the
    sea's variance (or of the spreading) lies outside and is left out.

    ``vessel`` is a :class:`~seakeep.sim.VesselModel` (its ``hydro`` dataset gives the
    frequencies, headings and g, ``forward_speed`` the speed); ``rng`` or ``seed`` the draw, as
    :meth:`Sea.realize`. Raises :class:`~seakeep.errors.InputError` for a finite-depth sea, a sea
    outside the vessel's data, or a spread sea on a vessel with one heading.
    """
    g = float(vessel.hydro["g"])
    if math.isfinite(sea.depth):
        raise InputError(
            f"the sea has a finite depth ({sea.depth:g} m) but the vessel's hydrodynamics are for deep "
            "water; the wavenumbers, encounter frequencies and excitation would not match. Use "
            "depth=math.inf (finite depth in the hydro stage is not there yet)."
        )
    if sea.kind == "regular":
        return sea.realize(forward_speed=vessel.forward_speed, g=g)
    band = _band(sea, vessel.hydro["wave_omega"].values)
    drange = None
    if sea.spreading is not None:
        drange = _heading_range(sea, vessel.hydro["excitation_force"]["wave_direction"].values)
    return sea.realize(
        forward_speed=vessel.forward_speed,
        rng=rng,
        seed=seed,
        n_components=n_components,
        g=g,
        omega_range=band,
        direction_range=drange,
    )


def _band(sea, wq) -> tuple:
    """The sea's frequency range cut to the data's ``wq``; warns when > 1 % of the variance is cut."""
    lo, hi = sea.frequency_range()
    a, b = max(lo, wq[0]), min(hi, wq[-1])
    if not a < b:
        raise InputError(
            f"the sea ({lo:.3g}-{hi:.3g} rad/s) lies outside the vessel's excitation data "
            f"({wq[0]:.3g}-{wq[-1]:.3g} rad/s); build the vessel with a wave_omega that covers it."
        )
    if (a, b) != (lo, hi):
        grid = np.linspace(lo, hi, 4000)
        s = sea.spectrum(grid)
        lost = 1 - float(
            integrate.trapezoid(np.where((grid >= a) & (grid <= b), s, 0.0), grid)
            / integrate.trapezoid(s, grid)
        )
        if lost > 0.01:
            warnings.warn(
                f"{lost:.1%} of the sea's variance lies outside the vessel's excitation data "
                f"({wq[0]:.3g}-{wq[-1]:.3g} rad/s) and is left out of the realization (threshold 1 %); "
                "build the vessel with a wider wave_omega to keep it.",
                SeakeepWarning,
                stacklevel=4,
            )
    return a, b


def _heading_range(sea, bb) -> tuple:
    """(lo, hi) of the data's headings ``bb``; warns when > 1 % of the spreading lies outside."""
    if bb.size < 2:
        raise InputError(
            "a spread sea needs the vessel's excitation at several headings; build it with "
            "headings= spanning the spread (e.g. mean ± 90°)."
        )
    drange = (float(bb.min()), float(bb.max()))
    th = np.linspace(-math.pi, math.pi, 20001)
    d = spreading(th, s=sea.spreading)
    rel = np.angle(np.exp(1j * (np.array(drange) - sea.direction)))
    inside = (th >= rel.min()) & (th <= rel.max())
    lost_d = 1 - float(integrate.trapezoid(np.where(inside, d, 0.0), th))
    if lost_d > 0.01:
        warnings.warn(
            f"{lost_d:.1%} of the spreading lies outside the vessel's headings "
            f"{np.round(np.degrees(bb), 3).tolist()} deg and is left out (threshold 1 %); build the "
            "vessel with headings that cover the spread.",
            SeakeepWarning,
            stacklevel=4,
        )
    return drange
