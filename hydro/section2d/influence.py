"""The panel integrals of the 2D section solver: the body and lid panels of a batch of
sections, the frequency-independent Rankine parts (exact panel integrals of ln r and its image),
and the wave part of the free-surface Green function (midpoint rule). See
:mod:`seakeep.hydro.section2d.solver` for the formulation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep.hydro.section2d.greens import exp_e1
from seakeep.hydro.section2d.panels import ln_integral

__all__ = ["Panels", "build_panels", "wave_part"]

#: Euler's constant γ (the Green function's log term at coincident points).
EULER = 0.5772156649015329


@dataclass(frozen=True)
class Panels:
    """Body (port half) and lid panels of S sections, their midpoints, lengths and normals (into
    the fluid for the body), and the frequency-independent Rankine parts for the panels and their
    mirror images y → −y: S = ∫(ln r + ln r1), its gradient (principal value on the self panel),
    ∫ln r1 (the log part of the wave term's ∂/∂z) and the curvature correction of the self panels."""

    nb: int
    my: np.ndarray
    mz: np.ndarray
    plen: np.ndarray
    ny: np.ndarray
    nz: np.ndarray
    s_dir: np.ndarray
    gy_dir: np.ndarray
    gz_dir: np.ndarray
    log_dir: np.ndarray
    s_mir: np.ndarray
    gy_mir: np.ndarray
    gz_mir: np.ndarray
    log_mir: np.ndarray
    owned: np.ndarray


def build_panels(nodes_y, nodes_z, nl: int) -> Panels:
    nb = nodes_y.shape[1] - 1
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
        v1, gx1, gz1, th = ln_integral(
            fy, fz, sy0[:, None, :], sz0[:, None, :], sy1[:, None, :], sz1[:, None, :]
        )
        v2, gx2, gz2, _ = ln_integral(
            fy, fz, sy0[:, None, :], -sz0[:, None, :], sy1[:, None, :], -sz1[:, None, :]
        )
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
    tau = np.arctan2(
        txe[:, :-1] * tze[:, 1:] - tze[:, :-1] * txe[:, 1:],
        txe[:, :-1] * txe[:, 1:] + tze[:, :-1] * tze[:, 1:],
    )
    tau = np.where(np.abs(tau) > math.radians(20.0), 0.0, tau)
    owned = 0.5 * (tau[:, :-1] + tau[:, 1:])
    return Panels(
        nb=nb,
        my=my,
        mz=mz,
        plen=plen,
        ny=ny,
        nz=nz,
        s_dir=sd,
        gy_dir=gyd,
        gz_dir=gzd,
        log_dir=ld,
        s_mir=sm,
        gy_mir=gym,
        gz_mir=gzm,
        log_mir=lm,
        owned=owned,
    )


def wave_part(pan: Panels, k, src_y, log_image):
    """The wave part of the Green function integrated over the panels (midpoint rule), shapes
    (S, W, M, M): G̃, ∂G̃/∂y and ∂G̃/∂z, for sources at (src_y, mz) (src_y = ±my: a panel or its mirror)."""
    my, mz = pan.my, pan.mz
    sz = mz[:, None, None, :]
    fy4, fz4 = my[:, None, :, None], mz[:, None, :, None]
    lens = pan.plen[:, None, None, :]
    xx = np.abs(fy4 - src_y)
    yy = fz4 + sz
    wv = k * (yy + 1j * xx)
    zero = (xx == 0) & (yy == 0)
    wv_safe = np.where(zero, -1.0 + 0j, wv)
    f = exp_e1(wv_safe)
    e = np.exp(np.conj(wv))
    r1 = np.hypot(xx, yy)
    with np.errstate(divide="ignore"):
        gt = (
            np.where(
                zero, 2 * EULER + 2 * np.log(k + 0 * xx), -2 * np.log(np.where(zero, 1.0, r1)) - 2 * f.real
            )
            + 2j * np.pi * e
        )
    s = np.sign(fy4 - src_y)
    gy = 2 * k * s * (f.imag + np.pi * e)
    # dG~/dz = 2K ln r1 + smooth: the log-singular part (at the waterline corner) is
    # integrated exactly (log_image = ∫ ln r1 ds), the rest by the midpoint rule
    with np.errstate(divide="ignore"):
        gz_smooth = -2 * k * (f.real + np.log(np.where(zero, 1.0, r1))) + 2j * np.pi * k * e
    gy = np.where(zero, 0.0, gy)
    gz_smooth = np.where(zero, 0.0, gz_smooth)
    return gt * lens, gy * lens, gz_smooth * lens + 2 * k * log_image[:, None]
