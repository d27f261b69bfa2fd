"""The self-similar oracle of a wedge entering water with the linear surface condition at g = 0.

A wedge of deadrise β, keel at depth h(t) = V t, with φ = 0 on z = 0 (the linear dynamic
condition at g = 0, started from rest) has φ = V h Φ(y/h, z/h), where Φ (odd in z) is the flow of
the wetted wedge and its mirror image — a rhombus of half-diagonals 1 (vertical) and 1/tan β
(horizontal) — translating downwards at unit speed in unbounded fluid. The pressure of the
linear theory at a fixed point is p = −ρ ∂φ/∂t = −ρ V² (Φ − ξ·∇Φ), ξ = (y, z)/h, and the
vertical force per metre on the wedge is f3 = −∫ p n_z ds = ρ V² h C(β) with

    C(β) = 2 ∫_face (Φ − ξ·∇Φ) n_z ds = −2 cos β [2 ∫_face Φ ds − cos²β / sin β − sin β Φ_keel]

(on a face ξ·n = cos β, ∂Φ/∂n = cos β; ∫ ξ_s Φ_s ds integrated by parts, Φ = 0 at the waterline
point). Its flat-plate limit is von Kármán's f3 = π ρ V² h / tan² β.

Φ is computed here by a direct boundary-element solution of the closed rhombus in unbounded
fluid — no free surface, no far-field closure, no marching, panels graded towards the four
vertices (where the flow is singular) — and extrapolated in the panel count (Richardson, the
error falls like 1/n² with this grading). It shares only the closed-form panel integrals of
:func:`seakeep.hydro.section2d.panels.ln_integral` with the code under test.
"""

from __future__ import annotations

import math

import numpy as np

from seakeep.hydro.section2d.panels import ln_integral


def _rhombus(beta, n):
    """Nodes of the rhombus (keel (0, −1), waterline points (±c, 0), top (0, 1)), n panels a
    face, clustered at both ends of each face like s = ½(1 − cos πj/n) (counter-clockwise: the
    fluid on the right of each panel, the convention of ``ln_integral``)."""
    c = 1.0 / math.tan(beta)
    corners = np.array([[0.0, -1.0], [c, 0.0], [0.0, 1.0], [-c, 0.0], [0.0, -1.0]])
    t = 0.5 * (1 - np.cos(np.pi * np.arange(n) / n))
    pts = [a + np.outer(t, b - a) for a, b in zip(corners[:-1], corners[1:])]
    pts = np.vstack(pts + [corners[-1:]])
    return pts[:, 0], pts[:, 1]


def _solve(beta, n):
    y, z = _rhombus(beta, n)
    ay, az, by, bz = y[:-1], z[:-1], y[1:], z[1:]
    ln = np.hypot(by - ay, bz - az)
    ny, nz = (bz - az) / ln, -(by - ay) / ln  # right of A→B: into the fluid for this orientation
    my, mz = 0.5 * (ay + by), 0.5 * (az + bz)
    s, _, _, theta = ln_integral(my[:, None], mz[:, None], ay[None], az[None], by[None], bz[None])
    d = -theta
    d[np.diag_indices_from(d)] = 0.0
    q = -nz  # unit downward translation: ∂Φ/∂N = (0, −1)·N
    # −π Φ_i = Σ Φ_j D_ij − Σ q_j S_ij
    phi = np.linalg.solve(d + np.pi * np.eye(d.shape[0]), s @ q)
    return y, z, ln, ny, nz, phi, q, (ay, az, by, bz)


def wedge_force_coefficient(beta, *, n=(200, 400)):
    """C(β) = f3 / (ρ V² h) of the linear, g = 0 wedge entry, Richardson-extrapolated from two
    panel counts per face (returns the extrapolated value and the two raw ones)."""
    vals = []
    for m in n:
        y, z, ln, ny, nz, phi, q, (ay, az, by, bz) = _solve(beta, m)
        face = slice(0, m)  # (0, −1) → (c, 0): the lower face at y > 0
        int_phi = float(np.sum(phi[face] * ln[face]))
        # Φ at the keel vertex: the value of the first panel, whose midpoint is (π/2n)²/2 of a face
        # from it (Φ is continuous there; the velocity is singular like r^(π/(π+2β) − 1))
        phi_k = float(phi[0])
        cb, sb = math.cos(beta), math.sin(beta)
        vals.append(-2 * cb * (2 * int_phi - cb * cb / sb - sb * phi_k))
    (n1, n2), (c1, c2) = n, vals
    r = (n2 / n1) ** 2
    return (r * c2 - c1) / (r - 1), c1, c2
