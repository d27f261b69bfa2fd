"""Hull form constructors: Wigley, Journée's Wigley I–IV, prismatic sections, flat plate, the
built-in fast vessel.

Every constructor returns the stations as :class:`~seakeep.hydro.geometry.section.HullOffsets`,
which :class:`~seakeep.hydro.Hull`'s constructors of the same names (``Hull.wigley`` ...) check
and wrap: vessel frame, x forward, y to port, z up, z = 0 the design waterline, and the origin
above the centre of buoyancy (so a :class:`~seakeep.hydro.MassProperties` built from the
displacement has its centre of gravity on the vertical through the origin, as DESIGN.md's vessel
frame asks).
"""

from __future__ import annotations

import math

import numpy as np

from seakeep.errors import HullGeometryError, InputError, check_option
from seakeep.hydro.geometry.section import HullOffsets, Section, validate_contour
from seakeep.hydro.geometry.wetted import WettedHull, volume_integrals

__all__ = [
    "wigley",
    "journee_wigley",
    "prismatic",
    "lewis_coefficients",
    "flat_plate",
    "default_hull",
    "DEFAULT_VESSEL",
]


def _positive(**kw) -> None:
    for k, v in kw.items():
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise InputError(f"{k} must be a finite number > 0 [m]; got {v!r}.")


def _count(name: str, n: int, minimum: int) -> int:
    if not isinstance(n, (int, np.integer)) or n < minimum:
        raise InputError(f"{name} must be an integer >= {minimum}; got {n!r}.")
    return int(n)


def _section_with_deck(x, y, z, freeboard) -> Section:
    """Append a wall-sided (vertical) run from the last point up to the deck at z = freeboard."""
    y = np.asarray(y, dtype=float)
    z = np.asarray(z, dtype=float)
    if freeboard > z[-1]:
        y = np.append(y, y[-1])
        z = np.append(z, freeboard)
    return Section(x=x, y=y, z=z, deck=freeboard)


# ----------------------------------------------------------------------------- Wigley family
def _wigley_family(eta, *, name, length, beam, draft, n_stations, n_points, freeboard) -> HullOffsets:
    """Hull from a half-breadth function eta(xi, zeta) = 2y/B, xi = 2x/L, zeta = z/T in [-1, 0];
    wall-sided from the waterline to the deck."""
    _positive(length=length, beam=beam, draft=draft)
    n_stations = _count("n_stations", n_stations, 3)
    n_points = _count("n_points", n_points, 3)
    freeboard = draft if freeboard is None else float(freeboard)
    _positive(freeboard=freeboard)
    xi = np.linspace(-1.0, 1.0, n_stations)
    zeta = np.linspace(-1.0, 0.0, n_points)
    sections = []
    for s in xi:
        y = 0.5 * beam * eta(s, zeta)
        y[0] = 0.0  # keel point on the centreline
        y = np.maximum(y, 0.0)
        sections.append(_section_with_deck(0.5 * length * s, y, draft * zeta, freeboard))
    return HullOffsets(sections=tuple(sections), name=name)


def wigley(
    *,
    length: float,
    beam: float,
    draft: float,
    n_stations: int = 41,
    n_points: int = 41,
    freeboard: float | None = None,
) -> HullOffsets:
    """The parabolic Wigley hull.

    y(x, z) = (B/2) (1 − ξ²)(1 − ζ²) with ξ = 2x/L ∈ [−1, 1], ζ = z/T ∈ [−1, 0]; wall-sided from
    the waterline to the deck at z = ``freeboard`` (default T). Closed forms: volume (4/9) L B T,
    waterplane area (2/3) L B, centre of buoyancy at z = −3T/8.

    Parameters
    ----------
    length, beam, draft
        L, B, T [m].
    n_stations
        Stations, equally spaced from x = −L/2 (stern) to +L/2 (bow).
    n_points
        Contour points from the keel to the waterline, equally spaced in z.
    freeboard
        Deck height above the waterline [m].
    """
    return _wigley_family(
        lambda s, z: (1 - s * s) * (1 - z * z),
        name=f"Wigley L={length:g} B={beam:g} T={draft:g}",
        length=length,
        beam=beam,
        draft=draft,
        n_stations=n_stations,
        n_points=n_points,
        freeboard=freeboard,
    )


#: Journée (1992) Wigley hulls: (B [m], alpha) with L = 3 m, T = 0.1875 m for all four.
_JOURNEE = {1: (0.3, 1.0), 2: (0.6, 1.0), 3: (0.3, 0.0), 4: (0.6, 0.0)}


def journee_wigley(n: int, *, n_stations: int = 41, n_points: int = 41) -> HullOffsets:
    """Wigley hull I, II, III or IV of Journée (1992), model scale.

    2y/B = (1 − ζ²)(1 − ξ²)(1 + 0.2 ξ²) + α ζ² (1 − ζ⁸)(1 − ξ²)⁴, ξ = 2x/L, ζ = z/T,
    with L = 3 m, T = 0.1875 m, and (B, α) = (0.3, 1), (0.6, 1), (0.3, 0), (0.6, 0) m for
    n = 1..4. Displacements 0.0946, 0.1892, 0.0780, 0.1560 m³ (Journée 1992, Delft University
    of Technology, Ship Hydromechanics Laboratory, report 909). Freeboard T, wall-sided.
    """
    if n not in _JOURNEE:
        raise InputError(f"Journée's Wigley hulls are numbered 1..4 (I..IV); got n={n!r}.")
    beam, alpha = _JOURNEE[n]
    roman = ("I", "II", "III", "IV")[n - 1]
    return _wigley_family(
        lambda s, z: (
            (1 - z * z) * (1 - s * s) * (1 + 0.2 * s * s) + alpha * z * z * (1 - z**8) * (1 - s * s) ** 4
        ),
        name=f"Journee Wigley {roman}",
        length=3.0,
        beam=beam,
        draft=0.1875,
        n_stations=n_stations,
        n_points=n_points,
        freeboard=None,
    )


# ----------------------------------------------------------------------------- prismatic bodies
def lewis_coefficients(*, beam: float, draft: float, sigma: float) -> tuple[float, float, float]:
    """Lewis-form coefficients (M, a1, a3) of a section of beam B, draft T, area coefficient σ.

    The contour is y = M[(1 + a1) sin θ − a3 sin 3θ], z = −M[(1 − a1) cos θ + a3 cos 3θ],
    θ ∈ [0, π/2] from the keel to the waterline, with B/2 = M(1 + a1 + a3), T = M(1 − a1 + a3)
    and σ = A/(BT) = (π/4)(1 − a1² − 3a3²)/((1 + a3)² − a1²) (Lewis 1929). Of the two roots of
    the quadratic in a3 the one continuous with the semicircle (a3 = 0 at B/2T = 1, σ = π/4)
    is taken.
    """
    _positive(beam=beam, draft=draft)
    if not (isinstance(sigma, (int, float)) and 0 < sigma < 1):
        raise InputError(f"sigma (sectional area coefficient A/(B T)) must lie in (0, 1); got {sigma!r}.")
    c = (beam / (2 * draft) - 1) / (beam / (2 * draft) + 1)
    u = 4 * sigma / math.pi
    qa = u * (1 - c * c) + c * c + 3
    qb = 2 * u * (1 - c * c) + 2 * c * c
    qc = u * (1 - c * c) - 1 + c * c
    disc = qb * qb - 4 * qa * qc
    if disc < 0:
        raise InputError(f"no Lewis form has B/2T = {beam / (2 * draft):.4g} and sigma = {sigma:.4g}.")
    a3 = (-qb + math.sqrt(disc)) / (2 * qa)
    a1 = c * (1 + a3)
    m = 0.5 * beam / (1 + a1 + a3)
    return m, a1, a3


def prismatic(
    *,
    section: str,
    beam: float,
    draft: float,
    length: float,
    sigma: float | None = None,
    n_stations: int = 11,
    n_points: int = 65,
    freeboard: float | None = None,
) -> HullOffsets:
    """A constant cross-section extruded from x = −L/2 to +L/2 (both ends cut square).

    Parameters
    ----------
    section
        "semicircle" (needs ``draft == beam / 2``), "rectangle" or "lewis" (needs ``sigma``).
    beam, draft, length
        B, T, L [m].
    sigma
        Sectional area coefficient A/(B T) of the Lewis form (π/4 gives a semi-ellipse).
    n_stations
        Number of (identical) stations.
    n_points
        Contour points from keel to waterline for the curved sections (inscribed polygon).
    freeboard
        Deck height above the waterline [m], wall-sided above it (default ``draft``).
    """
    check_option("section", section, ("semicircle", "rectangle", "lewis"))
    _positive(beam=beam, draft=draft, length=length)
    n_stations = _count("n_stations", n_stations, 2)
    n_points = _count("n_points", n_points, 3)
    freeboard = draft if freeboard is None else float(freeboard)
    _positive(freeboard=freeboard)
    if section != "lewis" and sigma is not None:
        raise InputError(f"sigma is the Lewis-form area coefficient; section={section!r} takes no sigma.")
    theta = np.linspace(0.0, 0.5 * math.pi, n_points)
    if section == "semicircle":
        if not math.isclose(draft, 0.5 * beam, rel_tol=1e-9):
            raise InputError(
                f"a semicircle has draft = beam/2; got beam={beam:g} m, draft={draft:g} m. Use "
                "section='lewis' with sigma=pi/4 for a semi-ellipse."
            )
        y, z = 0.5 * beam * np.sin(theta), -draft * np.cos(theta)
        name = f"semicircle R={0.5 * beam:g}"
    elif section == "rectangle":
        y, z = np.array([0.0, 0.5 * beam, 0.5 * beam]), np.array([-draft, -draft, 0.0])
        name = f"rectangle B={beam:g} T={draft:g}"
    else:
        if sigma is None:
            raise InputError("section='lewis' needs sigma, the sectional area coefficient A/(B T) in (0, 1).")
        m, a1, a3 = lewis_coefficients(beam=beam, draft=draft, sigma=sigma)
        y = m * ((1 + a1) * np.sin(theta) - a3 * np.sin(3 * theta))
        z = -m * ((1 - a1) * np.cos(theta) + a3 * np.cos(3 * theta))
        y[0] = 0.0
        z[-1] = 0.0
        name = f"Lewis B={beam:g} T={draft:g} sigma={sigma:g}"
    xs = np.linspace(-0.5 * length, 0.5 * length, n_stations)
    try:
        sections = tuple(_section_with_deck(x, y, z, freeboard) for x in xs)
        validate_contour(0, sections[0].x, sections[0].y, sections[0].z, sections[0].deck)  # all alike
        return HullOffsets(sections=sections, name=name)
    except HullGeometryError as err:
        if section == "lewis":
            raise HullGeometryError(
                f"the Lewis form of B/2T = {beam / (2 * draft):.4g}, sigma = {sigma:.4g} is not a valid "
                f"section (it loops or folds back): {err}. Choose sigma nearer pi/4."
            ) from None
        raise


def flat_plate(
    *, length: float, draft: float, n_stations: int = 21, freeboard: float | None = None
) -> HullOffsets:
    """A vertical surface-piercing flat plate of zero thickness in the plane y = 0.

    Chapman's (1975) problem: length L from x = −L/2 to +L/2, immersed to depth T, reaching
    ``freeboard`` (default T) above the waterline. It has no volume and no waterplane area.
    """
    _positive(length=length, draft=draft)
    n_stations = _count("n_stations", n_stations, 2)
    freeboard = draft if freeboard is None else float(freeboard)
    _positive(freeboard=freeboard)
    xs = np.linspace(-0.5 * length, 0.5 * length, n_stations)
    return HullOffsets(
        sections=tuple(Section(x=x, y=[0.0, 0.0], z=[-draft, freeboard], deck=freeboard) for x in xs),
        name=f"flat plate L={length:g} T={draft:g}",
    )


# ----------------------------------------------------------------------------- the default vessel
#: Parameters of the built-in fast vessel at scale 1 (see :func:`default_hull`).
DEFAULT_VESSEL = {
    "length": 2.00,  # waterline length [m], seed Table 1
    "beam": 0.25,  # waterline beam [m], seed Table 1
    "draft": 0.0624,  # draft [m], seed Table 1
    "block_coefficient": 0.396,  # seed Table 1 (reached by the shape constants below)
    "transom_beam_ratio": 0.65,  # t: waterline beam at the transom / B
    "max_beam_at": 0.55,  # xi_m: station of largest beam, fraction of L from the transom
    "entry_exponent": 2.0,  # p: waterline ahead of xi_m is 1 - ((xi - xi_m)/(1 - xi_m))^p
    "transom_draft_ratio": 0.70,  # s: keel depth at the transom / T
    "keel_level_from": 0.35,  # xi_a: keel rises aft of this station
    "keel_level_to": 0.50,  # xi_k: keel rises forward of this station
    "stem_draft_ratio": 0.20,  # r: keel depth at the stem / T
    "vee_from": 0.30,  # xi_v: sections turn from round-bilge to vee (flared) forward of this
    "bilge_exponent": 1.4174,  # m: round-bilge fullness (solved for C_B = 0.396)
    "freeboard_ratio": 1.5,  # deck height above the waterline / T
    "vcg_ratio": 0.5,  # height of G above the waterline / T (KG = 1.5 T)
}


def default_hull(*, scale: float = 1.0, n_stations: int = 41, n_points: int = 41) -> HullOffsets:
    """The built-in fast vessel: a transom-stern high-speed displacement hull.

    At ``scale`` = 1 it has the main particulars of the model of Keuning (1988) in Table 1 of the
    seed paper (Faltinsen & Zhao 1991): L = 2.00 m, B = 0.25 m, T = 0.0624 m, C_B = 0.396.
    Keuning's offsets are not published in the seed; this is seakeep's own parametric form with
    those particulars and the features the paper describes — a transom stern, fine entry and
    sections that are flared (not wall-sided) forward. All lengths scale with ``scale``
    (Froude scaling: ``scale=20`` is a 40 m craft).

    The form, with ξ ∈ [0, 1] the fraction of L from the transom (ξ = 0) to the stem (ξ = 1),
    parameters in :data:`DEFAULT_VESSEL`:

    * waterline half-breadth b(ξ) = (B/2) w(ξ), w = 1 − (1 − t)((ξ_m − ξ)/ξ_m)² aft of ξ_m and
      w = 1 − ((ξ − ξ_m)/(1 − ξ_m))^p forward of it;
    * keel depth T(ξ) = T [1 − (1 − s)((ξ_a − ξ)/ξ_a)²] aft of ξ_a, T between ξ_a and ξ_k and
      T [1 − (1 − r)((ξ − ξ_k)/(1 − ξ_k))²] forward of ξ_k;
    * section below the waterline, η = (z + T(ξ))/T(ξ) ∈ [0, 1]: y = b(ξ) f(η) with
      f = (1 − v) [1 − (1 − η)^m] + v η and v(ξ) = clip((ξ − ξ_v)/(1 − ξ_v), 0, 1): aft a round
      bilge, wall-sided at the waterline; forward a vee whose sides continue straight above the
      waterline, y = b(ξ)(1 + v z/T(ξ)), up to the deck at z = 1.5 T (flare);
    * the origin is put above the centre of buoyancy.

    Parameters
    ----------
    scale
        Geometric scale factor (1 = the 2 m model).
    n_stations, n_points
        Stations from transom to stem (equally spaced) and contour points below the waterline.
    """
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise InputError(f"scale must be a finite number > 0; got {scale!r}.")
    n_stations = _count("n_stations", n_stations, 3)
    n_points = _count("n_points", n_points, 3)
    p = DEFAULT_VESSEL
    length, half_beam, draft = p["length"], 0.5 * p["beam"], p["draft"]
    xs = np.linspace(0.0, 1.0, n_stations)
    eta = np.linspace(0.0, 1.0, n_points)
    freeboard = p["freeboard_ratio"] * draft
    sections = []
    for xi in xs:
        t, xm = p["transom_beam_ratio"], p["max_beam_at"]
        if xi < xm:
            w = 1 - (1 - t) * ((xm - xi) / xm) ** 2
        else:
            w = 1 - ((xi - xm) / (1 - xm)) ** p["entry_exponent"]
        xa, xk = p["keel_level_from"], p["keel_level_to"]
        if xi < xa:
            tk = draft * (1 - (1 - p["transom_draft_ratio"]) * ((xa - xi) / xa) ** 2)
        elif xi <= xk:
            tk = draft
        else:
            tk = draft * (1 - (1 - p["stem_draft_ratio"]) * ((xi - xk) / (1 - xk)) ** 2)
        v = min(max((xi - p["vee_from"]) / (1 - p["vee_from"]), 0.0), 1.0)
        b = half_beam * max(w, 0.0)
        f = (1 - v) * (1 - (1 - eta) ** p["bilge_exponent"]) + v * eta
        y = b * f
        z = -tk + tk * eta
        y_deck = b * (1 + v * freeboard / tk)
        y = np.append(y, y_deck)
        z = np.append(z, freeboard)
        sections.append(Section(x=(xi - 0.5) * length, y=y, z=z, deck=freeboard))
    # the origin above the centre of buoyancy at the design waterline
    x_b = _center_of_buoyancy_x(sections)
    sections = [sec.shifted(dx=-x_b) for sec in sections]
    if scale != 1.0:
        sections = [sec.scaled(scale) for sec in sections]
    return HullOffsets(
        sections=tuple(sections), name="seakeep default fast vessel (Keuning 1988 particulars)"
    )


def _center_of_buoyancy_x(sections) -> float:
    """x_B [m] of stations floating at z = 0 (Simpson's rule over the stations, as hydrostatics)."""
    wet = tuple(sec.clipped(0.0) for sec in sections)
    _, cb = volume_integrals(
        WettedHull(sections=wet, heave=0.0, pitch=0.0, waterline_elevation=np.zeros(len(wet)))
    )
    if cb is None:
        raise HullGeometryError("the default vessel's stations displace no water at z = 0.")
    return float(cb[0])
