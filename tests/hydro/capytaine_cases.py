"""Capytaine (3D BEM) reference cases, used as a test oracle. A helper module, not a test file.

Every function solves in deep water (``water_depth=inf``, free surface z = 0) with
rho = 1025 kg/m^3 and g = 9.81 m/s^2 by default, and returns Capytaine's own
``xarray.Dataset`` from :func:`capytaine.assemble_dataset`, untouched apart from ``attrs``.
Nothing is converted to seakeep's conventions here: that is the reader's job
(``from_capytaine``), so that the reader is what the tests check.

Capytaine conventions (capytaine 3.0.0; from its ``docs/user_manual/conventions.rst`` and
``body.rst``, confirmed on the returned datasets and the bodies' dof definitions)
------------------------------------------------------------------------------------
* Time dependence: x(t) = Re[X e^{-i omega t}] (WAMIT and seakeep use e^{+i omega t}; the
  excitation force is the complex conjugate of WAMIT's). Added mass and radiation damping are
  real, so the sign matters only for complex quantities (excitation, Froude-Krylov,
  diffraction force, RAOs).
* Incoming wave potential, deep water:
  Phi_0 = -i (g/omega) e^{kz} e^{ik(x cos beta + y sin beta)}, wave elevation amplitude 1 m at
  the origin. So ``wave_direction`` beta (radians) is the direction the waves travel *towards*,
  from +x counter-clockwise: beta = 0 travels to +x, beta = pi travels to -x (head seas for a
  bow at +x), as in seakeep.conventions.
* Frame and dofs: x, y horizontal, z up, free surface z = 0, normals pointing out of the body
  into the fluid. "Heave" is translation along +z. "Pitch" is a right-handed rotation about the
  +y axis through ``rotation_center`` (here the origin: midship, calm waterplane, centreline),
  i.e. displacement theta*(z - zc, 0, -(x - xc)): with the bow at +x, positive pitch is bow
  down, as in seakeep. Pitch coefficients are about that centre (units kg m^2, kg m, ...).
* Dataset layout (``assemble_dataset``):
  - dims ``omega`` (rad/s, float64), ``influenced_dof`` and ``radiating_dof`` (dof names,
    dtype *category*, values "Heave", "Pitch": convert with ``.values.astype(str)``),
    ``wave_direction`` (rad, float64, sorted ascending) for diffraction results, and
    ``space_coordinate`` ("x", "y", "z") carrying the coord ``rotation_center``.
  - ``added_mass`` and ``radiation_damping``: float64 with dims
    (omega, influenced_dof, radiating_dof) -- influenced *before* radiating, not the other way
    round. Element [w, i, j] is the force in dof i due to a unit acceleration (resp. velocity)
    of dof j. Capytaine's docs warn that the dof order is not guaranteed: always select by
    name, ``ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Pitch")``, or
    ``.transpose("omega", "influenced_dof", "radiating_dof")`` after ``.sel(...=[...])``.
    Units kg (Heave-Heave), kg m (Heave-Pitch), kg m^2 (Pitch-Pitch); damping per second.
    For these fore-aft symmetric hulls the Heave-Pitch coupling is zero to round-off.
  - ``excitation_force``, ``Froude_Krylov_force``, ``diffraction_force``: complex128 with dims
    (omega, wave_direction, influenced_dof), per metre of wave amplitude, e^{-i omega t}.
  - scalar coords ``rho``, ``g``, ``water_depth`` (inf), ``forward_speed`` (0), ``body``
    (name) and, for radiation datasets, ``wave_direction`` (0.0, meaningless there); coords
    along omega: ``freq`` (Hz), ``period``, ``wavenumber`` (k = omega^2/g), ``wavelength``.
  - ``attrs`` carry the case parameters (geometry, panel counts, capytaine version).
  Hydrostatics are not assembled (no mass/centre of gravity is given to Capytaine).
* Irregular frequencies are removed with a lid mesh on the interior waterplane (z = 0),
  passed as ``FloatingBody(lid_mesh=...)``; both hull and lid use the double reflection
  symmetry (planes xOz and yOz), which Capytaine exploits in the solve.

Excitation sign check: for the box at beta = 0 the Froude-Krylov pitch moment is negative
imaginary (-i * 2464 N m/m at omega = 4), as -int p x dS with p = rho g e^{kz} e^{ikx} gives.

Mesh density (capytaine 3.0.0, 2 cores, 8 frequencies omega*sqrt(L/g) = 1 ... 6, Heave+Pitch):
* box_barge L=2, B=0.4, T=0.16, default faces_per_metre=30: 1440 hull + 720 lid panels,
  about 6 s wall. Against faces_per_metre=60 at omega*sqrt(L/g) = 2 and 4: A33 +0.85 % and
  +0.5 %, B33 -0.1 % and +4.2 %, A55 +0.5 % / +0.7 %, B55 -0.6 % / +3.5 % (the damping at
  the sharp bilge converges slowest; faces_per_metre=45 is within 0.7 % of 60 but 3-4x dearer).
* wigley L=2, B=0.2, T=0.125, default nx=40, nz=16: 1280 hull + 640 lid panels, about 7 s.
  Against nx=80, nz=32 at the same two frequencies: A33, B33, A55, B55 all within 0.45 %.
Convergence is first order in the panel size. Above omega*sqrt(L/g) ~ 4.5 the heave damping
is small (a few % of its peak) and its relative error larger: compare it with a tolerance
scaled on the peak, not on the value.
"""

from __future__ import annotations

import math

import capytaine as cpt
import numpy as np

RHO = 1025.0
G = 9.81

__all__ = ["box_barge", "wigley", "diffraction_box", "box_mesh", "wigley_mesh", "RHO", "G"]


# ----------------------------------------------------------------------------- bodies
def _even(n: float) -> int:
    return max(2, 2 * int(math.ceil(n / 2)))


def _mirror_quarter(quarter, name):
    """Full mesh from its quarter x <= 0: mirrored about yOz (x -> -x), then about xOz (y -> -y).

    Hull and lid are both built this way so that they have the same nested symmetry, which is
    what Capytaine needs to use the symmetry in the solve (else it silently solves the full mesh).
    """
    return cpt.ReflectionSymmetricMesh(
        cpt.ReflectionSymmetricMesh(quarter, plane="yOz"), plane="xOz", name=name
    )


def _grid_lid(xs, y_edges, name):
    """Quarter lid at z = 0: quads between stations ``xs`` with ``y_edges[i]`` (one row of y
    values per station, from the centreline outwards), normals down. A quad with a zero-width
    side becomes a triangle."""
    verts, faces = [], []
    for i in range(len(xs) - 1):
        for j in range(len(y_edges[i]) - 1):
            quad = [
                (xs[i], y_edges[i][j]),
                (xs[i], y_edges[i][j + 1]),
                (xs[i + 1], y_edges[i + 1][j + 1]),
                (xs[i + 1], y_edges[i + 1][j]),
            ]
            if quad[0] == quad[1]:  # at a pointed end: drop the repeated vertex
                quad = [quad[0], quad[2], quad[3], quad[3]]
            n0 = len(verts)
            verts.extend((x, y, 0.0) for x, y in quad)
            faces.append([n0, n0 + 1, n0 + 2, n0 + 3])
    mesh = cpt.Mesh(np.array(verts), np.array(faces), name=name)
    # This vertex order gives a downward normal for y_edges >= 0 increasing outwards.
    if not np.all(mesh.faces_normals[:, 2] < 0.0):
        raise AssertionError(f"{name}: lid normals do not point down")
    return mesh


def box_mesh(length, beam, draft, faces_per_metre, *, lid=True):
    """Hull (open top, z in [-T, 0]) and waterplane lid of the box barge.

    Returns ``(hull, lid, (nx, ny, nz))``, the last being the panel counts along L, B and T.

    The hull is ``cpt.mesh_parallelepiped`` with its double reflection symmetry; the lid covers
    the whole waterplane L x B with the panels of the bottom (Capytaine's ``generate_lid`` only
    covered 55-80 % of it here, which left the high-frequency damping poorly converged).
    """
    nx = _even(length * faces_per_metre)
    ny = _even(beam * faces_per_metre)
    nz = max(2, int(math.ceil(draft * faces_per_metre)))
    # With reflection_symmetry capytaine builds the quarter x <= 0, y <= 0 centred at z = 0,
    # whatever center[2] is, hence the translation afterwards.
    hull = cpt.mesh_parallelepiped(
        size=(length, beam, draft),
        center=(0.0, 0.0, 0.0),
        resolution=(nx, ny, nz),
        missing_sides={"top"},
        reflection_symmetry=True,
        name="box_barge",
    ).translated_z(-draft / 2)
    if not lid:
        return hull, None, (nx, ny, nz)
    xs = np.linspace(-length / 2, 0.0, nx // 2 + 1)
    ys = np.linspace(0.0, beam / 2, ny // 2 + 1)
    quarter_lid = _grid_lid(xs, [ys] * len(xs), "quarter_box_lid")
    return hull, _mirror_quarter(quarter_lid, "box_barge_lid"), (nx, ny, nz)


def _box_body(length, beam, draft, faces_per_metre, dofs, lid):
    hull, lid_mesh, res = box_mesh(length, beam, draft, faces_per_metre, lid=lid)
    body = cpt.FloatingBody(
        mesh=hull,
        lid_mesh=lid_mesh,
        name="box_barge",
        dofs=cpt.rigid_body_dofs(only=list(dofs), rotation_center=(0.0, 0.0, 0.0)),
    )
    return body, res


def wigley_mesh(length, beam, draft, nx, nz, *, lid=True):
    """Hull (and lid) meshes of the parabolic Wigley hull y = (B/2)(1-(2x/L)^2)(1-(z/T)^2).

    Quads on a grid in x and z: ``nx`` (even) panels along the length, uniform; ``nz`` panels
    over the draft with cosine spacing, finer at the keel (a sharp V edge) and at the
    waterline. The quarter x <= 0, y >= 0 is built and mirrored about yOz then xOz. The lid
    covers the waterplane at z = 0 with the same x stations and ``max(2, nz // 2)`` strips
    across the half-breadth (triangles at the stems). Returns ``(hull_mesh, lid_mesh)``.
    """
    if nx % 2:
        raise ValueError("nx must be even (the mesh is built as a mirrored quarter)")
    xs = np.linspace(-length / 2, 0.0, nx // 2 + 1)
    zs = -draft * 0.5 * (1.0 + np.cos(np.pi * np.arange(nz + 1) / nz))  # -T ... 0

    def half_breadth(x, z):
        return 0.5 * beam * (1.0 - (2.0 * x / length) ** 2) * (1.0 - (z / draft) ** 2)

    X, Z = np.meshgrid(xs, zs, indexing="ij")  # (nx/2+1, nz+1)
    verts = np.column_stack([X.ravel(), half_breadth(X, Z).ravel(), Z.ravel()])
    idx = np.arange(verts.shape[0]).reshape(X.shape)
    # Order (x_i, z_j), (x_i, z_j+1), (x_i+1, z_j+1), (x_i+1, z_j): normals towards +y, out of
    # the body on this y >= 0 side (checked below).
    faces = np.stack([idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:], idx[1:, :-1]], axis=-1).reshape(-1, 4)
    # The hull is doubly curved, so the quads are slightly twisted; Capytaine's automatic check
    # would log a "non-coplanar faces" warning for most of them. It is switched off and the
    # orientation is checked here instead.
    quarter = cpt.Mesh(verts, faces, name="quarter_wigley", auto_check=False)
    if not np.all(quarter.faces_normals[:, 1] > 0.0):
        raise AssertionError("Wigley hull normals do not point out of the body")
    hull = _mirror_quarter(quarter, "wigley")
    if not lid:
        return hull, None
    eta = np.linspace(0.0, 1.0, max(2, nz // 2) + 1)
    quarter_lid = _grid_lid(xs, [eta * half_breadth(x, 0.0) for x in xs], "quarter_wigley_lid")
    return hull, _mirror_quarter(quarter_lid, "wigley_lid")


# ----------------------------------------------------------------------------- solving
def _solve(body, problems, attrs, n_threads):
    solver = cpt.BEMSolver()
    results = solver.solve_all(problems, progress_bar=False, n_threads=n_threads)
    ds = cpt.assemble_dataset(results, hydrostatics=False)
    ds.attrs.update(
        capytaine_version=cpt.__version__,
        nb_hull_faces=int(body.mesh.nb_faces),
        nb_lid_faces=int(body.lid_mesh.nb_faces) if body.lid_mesh is not None else 0,
        rotation_center="0 0 0",
        **attrs,
    )
    return ds


def _radiation(body, omegas, dofs, rho, g, attrs, n_threads):
    problems = [
        cpt.RadiationProblem(body=body, omega=float(w), radiating_dof=dof, water_depth=np.inf, rho=rho, g=g)
        for w in np.atleast_1d(omegas)
        for dof in dofs
    ]
    return _solve(body, problems, attrs, n_threads)


def box_barge(
    omegas,
    *,
    length,
    beam,
    draft,
    faces_per_metre=30.0,
    dofs=("Heave", "Pitch"),
    lid=True,
    rho=RHO,
    g=G,
    n_threads=None,
):
    """Zero-speed radiation of a rectangular barge L x B x T, deep water.

    The box spans x in [-L/2, L/2], y in [-B/2, B/2], z in [-T, 0]; panel size about
    1/faces_per_metre (counts rounded up, even across x and y). Returns the Capytaine dataset
    with ``added_mass`` and ``radiation_damping`` (omega, radiating_dof, influenced_dof).
    """
    body, (nx, ny, nz) = _box_body(length, beam, draft, faces_per_metre, dofs, lid)
    attrs = dict(
        case="box_barge",
        length=length,
        beam=beam,
        draft=draft,
        faces_per_metre=faces_per_metre,
        resolution=f"{nx} {ny} {nz}",
    )
    return _radiation(body, omegas, list(dofs), rho, g, attrs, n_threads)


def wigley(
    omegas,
    *,
    length,
    beam,
    draft,
    nx=40,
    nz=16,
    dofs=("Heave", "Pitch"),
    lid=True,
    rho=RHO,
    g=G,
    n_threads=None,
):
    """Zero-speed radiation of the parabolic Wigley hull, deep water.

    y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2), x in [-L/2, L/2], z in [-T, 0]; ``nx`` panels along
    the length and ``nz`` over the draft on each side (see :func:`wigley_mesh`).
    """
    hull, lid_mesh = wigley_mesh(length, beam, draft, nx, nz, lid=lid)
    body = cpt.FloatingBody(
        mesh=hull,
        lid_mesh=lid_mesh,
        name="wigley",
        dofs=cpt.rigid_body_dofs(only=list(dofs), rotation_center=(0.0, 0.0, 0.0)),
    )
    attrs = dict(case="wigley", length=length, beam=beam, draft=draft, nx=nx, nz=nz)
    return _radiation(body, omegas, list(dofs), rho, g, attrs, n_threads)


def diffraction_box(
    omegas,
    beta=np.pi,
    *,
    length,
    beam,
    draft,
    faces_per_metre=30.0,
    dofs=("Heave", "Pitch"),
    lid=True,
    rho=RHO,
    g=G,
    n_threads=None,
):
    """Zero-speed diffraction of the box barge of :func:`box_barge` in regular waves.

    ``beta`` (rad, scalar or sequence) is Capytaine's wave_direction: the direction the waves
    travel towards, beta = pi is head seas for a bow at +x. Returns the dataset with complex
    ``excitation_force`` = ``Froude_Krylov_force`` + ``diffraction_force``
    (omega, wave_direction, influenced_dof), per metre of wave amplitude, e^{-i omega t}.
    """
    body, (nx, ny, nz) = _box_body(length, beam, draft, faces_per_metre, dofs, lid)
    problems = [
        cpt.DiffractionProblem(
            body=body, omega=float(w), wave_direction=float(b), water_depth=np.inf, rho=rho, g=g
        )
        for w in np.atleast_1d(omegas)
        for b in np.atleast_1d(beta)
    ]
    attrs = dict(
        case="diffraction_box",
        length=length,
        beam=beam,
        draft=draft,
        faces_per_metre=faces_per_metre,
        resolution=f"{nx} {ny} {nz}",
    )
    return _solve(body, problems, attrs, n_threads)
