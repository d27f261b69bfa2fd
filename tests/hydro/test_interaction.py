"""The cross-plane machinery of the full 2.5D theory (Faltinsen & Zhao 1991, eqs. 2.7, 2.15–2.18).

Oracle: a harmonic function known in closed form — a vertical dipole inside the section and its
image above the calm surface, φ = A[(z + c)/(y² + (z + c)²) + (z − c)/(y² + (z − c)²)], which
vanishes on z = 0 and is the far-field dipole (2.8) far away. It stands in for the steady
potential φs, whose second derivatives the particular solutions need.
"""

import numpy as np
import pytest

from seakeep.errors import InputError
from seakeep.hydro.twofive.cross import CrossSection
from seakeep.hydro.twofive.interaction import control_surface, control_surface_term, particular_solutions

C0 = 0.03  # dipole depth [m]
R = 0.0625  # section radius [m]


def phi_s(y, z):
    return (z + C0) / (y**2 + (z + C0) ** 2) + (z - C0) / (y**2 + (z - C0) ** 2)


def grad_s(y, z):
    out = np.zeros(np.shape(y) + (2,))
    for c, s in ((C0, 1.0), (-C0, 1.0)):
        w = z + c
        r2 = y**2 + w**2
        out[..., 0] += s * (-2 * w * y / r2**2)
        out[..., 1] += s * ((y**2 - w**2) / r2**2)
    return out


def hess_s(y, z, h=1e-7):
    gyp, gym = grad_s(y + h, z), grad_s(y - h, z)
    gzp, gzm = grad_s(y, z + h), grad_s(y, z - h)
    hy = (gyp - gym) / (2 * h)
    hz = (gzp - gzm) / (2 * h)
    return np.stack([hy, hz], axis=-1)  # [..., i, j] = ∂_j ∂_i φ


def _section(symmetric, n=32, fs_z=None):
    th = np.linspace(0.0, 0.5 * np.pi, n + 1)
    by, bz = R * np.sin(th), -R * np.cos(th)
    offs = np.concatenate([[0.0], np.cumsum(0.1 * R * 1.08 ** np.arange(70))])
    fy = R + offs
    fz = None if fs_z is None else fs_z(offs)
    if fz is not None:
        bz = bz + fz[0] * (1 - np.cos(th))  # the hull reaches up to the raised waterline point
    return CrossSection.build(by, bz, fy, symmetric=symmetric, fs_nodes_z=fz), (by, bz)


@pytest.mark.parametrize("raised", [0.0, 0.3])
def test_curved_surface_problem_reproduces_a_harmonic_function(raised):
    """On a free surface z = ζ(y) (the nonlinear steady surface, raised by 0.3 R at the hull),
    the body potential and the surface's normal derivative of the closed-form dipole come back
    from its Neumann data on the hull and Dirichlet data on the surface."""
    cs, _ = _section(True, fs_z=lambda d: raised * R * np.exp(-d / R))
    g_b = grad_s(cs.body_y, cs.body_z)
    flux = g_b[:, 0] * cs.normal_y + g_b[:, 1] * cs.normal_z
    fs_z = cs.fs_z if cs.fs_z is not None else np.zeros_like(cs.fs_y)
    body, dn = cs.solve(flux[:, None], phi_s(cs.fs_y, fs_z)[:, None])
    exact = phi_s(cs.body_y, cs.body_z)
    assert np.max(np.abs(body[:, 0] - exact)) < 5e-3 * np.max(np.abs(exact))
    g_f = grad_s(cs.fs_y, fs_z)
    dn_exact = -(g_f[:, 0] * cs.fs_normal_y + g_f[:, 1] * cs.fs_normal_z)
    far = slice(5, None)  # away from the corner at the waterline point, where constant panels err
    assert np.max(np.abs(dn[far, 0] - dn_exact[far])) < 0.02 * np.max(np.abs(dn_exact))


@pytest.mark.parametrize("symmetric", [True, False])
def test_particular_solution_identity_does_not_depend_on_the_control_surface(symmetric):
    """Eq. (2.18): solving for ψ = Φ − Φ_p with ∂ψ/∂N = 0 on the hull and the control-surface
    term gives the same Φ as the direct problem with ∂Φ/∂N = m_j (the second derivatives of φs
    on the hull), for two control surfaces (depth 0.25 R and 1 R below the keel): heave
    (symmetric) and sway (antisymmetric), within 1 %."""
    cs, body = _section(symmetric)
    mode = 1 if symmetric else 0
    nb = cs.body_y.size
    pts_y = np.concatenate([cs.body_y, cs.fs_y])
    pts_z = np.concatenate([cs.body_z, np.zeros_like(cs.fs_y)])
    phi_fs = (0.5 * np.exp(-(cs.fs_y - R) / R))[:, None]
    # direct: the body condition with m_j evaluated on the hull
    _, dphi_b = particular_solutions(
        grad_s(cs.body_y, cs.body_z),
        hess_s(cs.body_y, cs.body_z),
        cs.body_y,
        cs.body_z,
        0.0,
        normal=(cs.normal_y, cs.normal_z),
    )
    phi_direct, dn_direct = cs.solve(dphi_b[:, [mode]], phi_fs)
    results = []
    for depth in (0.25 * R, R):
        sy, sz = control_surface((R, 0.0), -R, depth=depth, n_panels=48, body=body)
        my, mz = 0.5 * (sy[:-1] + sy[1:]), 0.5 * (sz[:-1] + sz[1:])
        ln = np.hypot(np.diff(sy), np.diff(sz))
        ny, nz = np.diff(sz) / ln, -np.diff(sy) / ln  # right of each panel: into Ω_c
        pp, dpp = particular_solutions(grad_s(my, mz), hess_s(my, mz), my, mz, 0.0, normal=(ny, nz))
        extra = control_surface_term(pts_y, pts_z, sy, sz, pp[:, [mode]], dpp[:, [mode]], sign=cs.sign)
        psi, dn = cs.solve(np.zeros((nb, 1)), phi_fs, extra)
        pb, _ = particular_solutions(grad_s(cs.body_y, cs.body_z), None, cs.body_y, cs.body_z, 0.0)
        results.append((psi[:, 0] + pb[:, mode], dn[:, 0]))
    scale = np.max(np.abs(phi_direct))
    for phi_b, dn in results:
        assert np.max(np.abs(phi_b - phi_direct[:, 0])) < 0.01 * scale
        assert np.max(np.abs(dn - dn_direct[:, 0])) < 0.01 * np.max(np.abs(dn_direct))
    # the two control surfaces agree with each other more closely still
    assert np.max(np.abs(results[0][0] - results[1][0])) < 0.005 * scale


def test_control_surface_refuses_a_circle_that_cuts_the_hull():
    with pytest.raises(InputError, match="depth"):
        control_surface((0.3, 0.0), -0.05, depth=0.01)
    th = np.linspace(0, np.pi / 2, 9)
    box = (np.array([0.0, 0.1, 0.1]), np.array([-0.1, -0.1, 0.0]))
    with pytest.raises(InputError, match="cuts the hull"):
        control_surface((0.1, 0.0), -0.1, depth=0.001, body=box)
    y, z = control_surface((R, 0.0), -R, depth=0.5 * R, body=(R * np.sin(th), -R * np.cos(th)))
    assert (
        y[0] == pytest.approx(R)
        and z[0] == pytest.approx(0.0)
        and y[-1] == 0.0
        and z[-1] == pytest.approx(-1.5 * R)
    )


def test_field_influence_gives_the_potential_and_velocity_inside_the_fluid():
    """Green's representation at points in the fluid from a solved cross-plane problem (what the
    control surface needs of φs): the closed-form dipole's potential and velocity within 0.1 %
    (0.03 % measured) at points half a radius and a radius from the hull."""
    cs, _ = _section(True)
    g_b = grad_s(cs.body_y, cs.body_z)
    flux = g_b[:, 0] * cs.normal_y + g_b[:, 1] * cs.normal_z
    phi_f = phi_s(cs.fs_y, np.zeros_like(cs.fs_y))
    body, dn, amp = cs.solve_with_dipole(flux[:, None], phi_f[:, None])
    values = np.concatenate([body[:, 0], phi_f])
    fluxes = np.concatenate([flux, -dn[:, 0]])  # ∂φ/∂N into the fluid; on the surface −∂φ/∂n(up)
    ang = np.linspace(0.1, 1.4, 6)
    for rad in (1.5 * R, 2.0 * R):
        py, pz = rad * np.sin(ang), -rad * np.cos(ang)
        s, d, e, ds, dd, de = cs.influence(py, pz)
        phi = -(d @ values - s @ fluxes + amp[0] * e) / (2 * np.pi)
        grad = -(np.einsum("fpk,p->fk", dd, values) - np.einsum("fpk,p->fk", ds, fluxes) + amp[0] * de) / (
            2 * np.pi
        )
        exact = phi_s(py, pz)
        assert np.max(np.abs(phi - exact)) < 1e-3 * np.max(np.abs(exact))
        ge = grad_s(py, pz)
        assert np.max(np.abs(grad - ge)) < 1e-3 * np.max(np.abs(ge))
