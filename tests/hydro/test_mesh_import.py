"""Hulls from meshes (STL, OBJ, GDF) and from CSV and PDSTRIP offsets, against closed forms.

The meshes are written here of the analytic surface of Journée's Wigley hulls,
2y/B = (1 − ζ²)(1 − ξ²)(1 + 0.2ξ²) + α ζ²(1 − ζ⁸)(1 − ξ²)⁴, ξ = 2x/L, ζ = z/T, sampled on an
(nx, nz) grid of (ξ, ζ) and joined into triangles (STL, OBJ) or quadrilateral panels (GDF). A
mesh inscribed in the surface loses volume of the order of its spacing squared, h²; the hull
sliced from it is compared with the closed forms of Journée's hulls,

    ∇ = B (L/2) T [I₁ · 2/3 + α I₂ · 8/33],  A_wp = B (L/2) I₁,
    A(x) = B T [(1 − ξ²)(1 + 0.2ξ²) · 2/3 + α (1 − ξ²)⁴ · 8/33],

with I₁ = ∫(1 − ξ²)(1 + 0.2ξ²) dξ = 52/37.5 and I₂ = ∫(1 − ξ²)⁴ dξ = 256/315 over [−1, 1], within
h²/2, and the error is shown to fall by the square of the refinement.
"""

import numpy as np
import pytest
import trimesh

from seakeep.errors import HullFileError, HullGeometryError, InputError
from seakeep.hydro import Hull, hydrostatics

L, B, T = 3.0, 0.3, 0.1875
I1 = 2 - 0.8 * 2 / 3 - 0.2 * 2 / 5  # ∫ (1 - ξ²)(1 + 0.2 ξ²) dξ over [-1, 1]
I2 = 256 / 315  # ∫ (1 - ξ²)^4 dξ
ALPHA = {1: 1.0, 3: 0.0}  # Journée's hulls I and III (B = 0.3 m)


def exact_volume(alpha):
    return B * L / 2 * T * (I1 * 2 / 3 + alpha * I2 * 8 / 33)


def exact_waterplane():
    return B * L / 2 * I1


def exact_section_area(alpha, x):
    xi = 2 * x / L
    return B * T * ((1 - xi**2) * (1 + 0.2 * xi**2) * 2 / 3 + alpha * (1 - xi**2) ** 4 * 8 / 33)


def port_grid(alpha, nx, nz, *, deck=True):
    """(nx, nz, 3) points of the port side: ζ from −1 to +1 (wall-sided above the waterline up to
    a deck at z = T) or, without the deck, to 0 (the wetted surface only)."""
    xi = np.linspace(-1.0, 1.0, nx)
    zeta = np.linspace(-1.0, 1.0 if deck else 0.0, nz)
    x, z = np.meshgrid(xi, zeta, indexing="ij")
    zc = np.minimum(z, 0.0)
    y = (
        0.5
        * B
        * ((1 - zc**2) * (1 - x**2) * (1 + 0.2 * x**2) + alpha * zc**2 * (1 - zc**8) * (1 - x**2) ** 4)
    )
    return np.stack([0.5 * L * x, y, T * z], axis=-1)


def closed_mesh(alpha, nx, nz):
    """A watertight triangle mesh of both sides and the deck (shared vertices on the centreline)."""
    p = port_grid(alpha, nx, nz).reshape(-1, 3)
    n = len(p)
    mate = np.arange(n) + n  # the starboard twin of each port vertex, itself on the centreline
    mate[p[:, 1] == 0] = np.flatnonzero(p[:, 1] == 0)
    vertices = np.concatenate([p, p * [1, -1, 1]])
    tris = []
    for i in range(nx - 1):
        for j in range(nz - 1):
            a, b, c, d = i * nz + j, (i + 1) * nz + j, (i + 1) * nz + j + 1, i * nz + j + 1
            quad = [(a, d, b), (b, d, c)] if i == nx - 2 else [(a, c, b), (a, d, c)]  # none flat on y = 0
            for t in quad:  # wound anticlockwise seen from outside, port and (mirrored) starboard
                tris += [t, (mate[t[0]], mate[t[2]], mate[t[1]])]
        a, b = i * nz + nz - 1, (i + 1) * nz + nz - 1
        tris += [(a, mate[b], b), (a, mate[a], mate[b])]  # the deck
    tris = np.array(tris)
    distinct = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])
    mesh = trimesh.Trimesh(vertices, tris[distinct], process=True)
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0
    return mesh


def write_gdf(path, alpha, nx, nz, *, grav=9.80665, scale=1.0):
    """The port half of the wetted surface as WAMIT panels with ISY = 1, one vertex per line."""
    p = port_grid(alpha, nx, nz, deck=False) * scale
    lines = ["Journee Wigley, port half, wetted surface", f"{L * scale:g} {grav:g}", "0 1", ""]
    count = 0
    for i in range(nx - 1):
        for j in range(nz - 1):
            for v in (p[i, j], p[i, j + 1], p[i + 1, j + 1], p[i + 1, j]):  # anticlockwise from outside
                lines.append(f"{v[0]:.12e} {v[1]:.12e} {v[2]:.12e}")
            count += 1
    lines[3] = str(count)
    path.write_text("\n".join(lines) + "\n")
    return path


def errors(hull, alpha):
    """|error| of the displacement volume [m³], waterplane area [m²] and largest of the section
    areas [m²] of a hull, against the closed forms."""
    hs = hydrostatics(hull)
    w = hull.calm
    return np.array(
        [
            abs(hs.displacement_volume - exact_volume(alpha)),
            abs(hs.waterplane_area - exact_waterplane()),
            float(np.max(np.abs(w.area - exact_section_area(alpha, w.x)))),
        ]
    )


def bounds(alpha, nx, nz, *, deck=True):
    """What an inscribed mesh may lose, from its sagitta δ (the largest gap in y between the surface
    and the mesh at the middle of a grid cell, on either diagonal): over each side's projection on
    the centre plane, ≤ L T, the volume differs by ≤ 2 δ L T; the waterplane, of length L, by
    ≤ 2 δ L; a section, of draft T, by ≤ 2 δ T."""
    p = port_grid(alpha, 2 * nx - 1, 2 * nz - 1, deck=deck)  # the grid with its cells' middles
    mid = p[1::2, 1::2, 1]
    corners = p[::2, ::2, 1]
    diag = np.maximum(
        np.abs(mid - 0.5 * (corners[:-1, :-1] + corners[1:, 1:])),
        np.abs(mid - 0.5 * (corners[1:, :-1] + corners[:-1, 1:])),
    )
    delta = float(diag.max())
    return 2 * delta * np.array([L * T, L, T])


# ----------------------------------------------------------------------------- meshes
@pytest.mark.parametrize("n, kind", [(3, "stl-ascii"), (1, "stl-binary"), (3, "obj")])
def test_a_mesh_of_the_analytic_hull_gives_its_volume_waterplane_and_sections(tmp_path, n, kind):
    nx, nz = 24, 13
    mesh = closed_mesh(ALPHA[n], nx, nz)
    path = tmp_path / f"wigley.{kind[:3]}"
    if kind == "stl-ascii":
        path.write_text(trimesh.exchange.stl.export_stl_ascii(mesh))
        assert path.read_text().startswith("solid")
    else:
        mesh.export(path, file_type=kind[:3])  # trimesh writes binary STL
    hull = Hull.from_file(path)
    assert np.all(errors(hull, ALPHA[n]) < bounds(ALPHA[n], nx, nz))
    assert hull.length == pytest.approx(L, rel=3e-5) and hull.draft == pytest.approx(T, rel=1e-9)
    assert max(s.deck for s in hull.sections) == pytest.approx(T, rel=1e-9)  # the deck is the mesh's
    ref = hydrostatics(Hull.journee_wigley(n))  # seakeep's own offsets
    tol = bounds(ALPHA[n], nx, nz)[0] + abs(ref.displacement_volume - exact_volume(ALPHA[n]))
    assert abs(hydrostatics(hull).displacement_volume - ref.displacement_volume) < tol


@pytest.mark.parametrize("hull", [Hull.default(), Hull.journee_wigley(1)], ids=["transom", "pointed"])
def test_a_hull_drawn_as_a_mesh_reads_back_with_its_ends(tmp_path, hull):
    """Hull.mesh (float32 in STL, with zero-width faces along the keel and a fin of coincident faces
    at a pointed end) sliced again: the same ends (a transom stays one, a stem is a line), length
    and draft, and the beam and volume within 0.5 % (the mesh's contours are resampled chords)."""
    v, f = hull.mesh(n_points=24)
    trimesh.Trimesh(v, f).export(tmp_path / "drawn.stl")
    back = Hull.from_file(tmp_path / "drawn.stl")
    assert back.transom == hull.transom and back.sections[-1].degenerate
    assert back.length == pytest.approx(hull.length, rel=3e-5)  # the end stations are 1e-5 L in
    assert back.draft == pytest.approx(hull.draft, rel=1e-6)  # the keel points are vertices
    assert back.beam == pytest.approx(hull.beam, rel=5e-3)  # the waterline is not: cut on a chord
    assert hydrostatics(back).displacement_volume == pytest.approx(
        hydrostatics(hull).displacement_volume, rel=5e-3
    )


def test_the_error_falls_with_the_square_of_the_mesh_spacing(tmp_path):
    found, allowed = [], []
    for nx, nz in ((24, 13), (47, 25)):
        path = tmp_path / f"w{nx}.stl"
        closed_mesh(ALPHA[3], nx, nz).export(path)
        found.append(errors(Hull.from_mesh(path, n_stations=21), ALPHA[3]))
        allowed.append(bounds(ALPHA[3], nx, nz))
    assert np.all(found[1] < allowed[1])
    assert np.all(allowed[0] / allowed[1] > 3.5)  # the bound falls as the spacing squared...
    assert np.all(found[0] / found[1] > 3.0), found  # ... and so do the errors (second order: 4)


def test_a_half_gdf_with_isy_1_is_mirrored_and_feet_are_read_from_its_gravity(tmp_path):
    nx, nz = 24, 7
    hull = Hull.from_file(write_gdf(tmp_path / "half.gdf", ALPHA[1], nx, nz))
    assert np.all(errors(hull, ALPHA[1]) < bounds(ALPHA[1], nx, nz, deck=False))
    assert hull.x[0] == pytest.approx(-L / 2, rel=3e-5) and max(s.deck for s in hull.sections) == 0.0
    ft = 0.3048
    feet = Hull.from_mesh(write_gdf(tmp_path / "ft.gdf", ALPHA[1], nx, nz, grav=32.174, scale=1 / ft))
    assert hydrostatics(feet).displacement_volume == pytest.approx(
        hydrostatics(hull).displacement_volume, rel=1e-9
    )
    with pytest.raises(HullFileError, match=r"GRAV = 32\.174 is gravity in ft/s\^2 but units = 'm'"):
        Hull.from_mesh(tmp_path / "ft.gdf", units="m")


def test_capytaine_reads_the_same_gdf_volume(tmp_path):
    """Another code's reader of the GDF file: Capytaine's mesh volume of the mirrored wetted surface
    closed by its waterplane equals the sliced hull's to the slicing's accuracy."""
    import capytaine as cpt  # in the test extra; heavy, so imported here only

    path = write_gdf(tmp_path / "half.gdf", ALPHA[3], 24, 7)
    volume = cpt.load_mesh(str(path), file_format="gdf").volume
    assert hydrostatics(Hull.from_file(path)).displacement_volume == pytest.approx(volume, rel=2e-3)


# ----------------------------------------------------------------------------- the mesh's frame, refused
def test_a_mesh_measured_from_the_keel_is_refused_until_its_waterline_is_given(tmp_path):
    mesh = closed_mesh(ALPHA[3], 24, 7)
    mesh.apply_translation([0, 0, T])
    path = tmp_path / "keel.stl"
    mesh.export(path)
    with pytest.raises(
        HullFileError, match=r"z = 0 \.\. 0\.375 m, all of it above the waterline z = 0.*waterline="
    ):
        Hull.from_file(path)
    hull = Hull.from_mesh(path, waterline=T)
    assert hull.draft == pytest.approx(T, rel=1e-9)


@pytest.mark.parametrize(
    "move, match",
    [
        (
            np.array([[0, 0, 1, 0], [0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1.0]]),
            r"x forward along the hull \(its longest",
        ),
        (
            trimesh.transformations.translation_matrix([0, 0.05, 0]),
            r"not symmetric about the centreline y = 0",
        ),
    ],
)
def test_a_mesh_in_another_frame_is_refused(tmp_path, move, match):
    mesh = closed_mesh(ALPHA[3], 24, 7)
    mesh.apply_transform(move)
    path = tmp_path / "turned.stl"
    mesh.export(path)
    with pytest.raises(HullFileError, match=match):
        Hull.from_file(path)


def test_a_mesh_with_a_hole_below_the_waterline_is_refused(tmp_path):
    mesh = closed_mesh(ALPHA[3], 24, 7)
    centre = mesh.triangles_center
    hole = (np.abs(centre[:, 0]) < 0.2) & (centre[:, 2] < -0.5 * T) & (centre[:, 1] > 0)
    mesh.update_faces(~hole)
    path = tmp_path / "holed.stl"
    mesh.export(path)
    with pytest.raises(
        HullFileError, match=r"the mesh is not closed: its cut ends at .* below the waterline"
    ):
        Hull.from_file(path)


def test_garbage_meshes_are_refused(tmp_path):
    (tmp_path / "text.stl").write_text("hello, not a mesh\n")
    with pytest.raises(HullFileError, match=r"holds no triangles"):
        Hull.from_file(tmp_path / "text.stl")
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2 9\n")
    with pytest.raises(HullFileError, match=r"bad\.obj is not a readable OBJ mesh"):
        Hull.from_file(tmp_path / "bad.obj")
    rng = np.random.default_rng(3)
    soup = trimesh.Trimesh(
        rng.uniform([-1.5, -0.2, -0.2], [1.5, 0.2, 0.2], (600, 3)), rng.integers(0, 600, (200, 3))
    )
    soup.export(tmp_path / "soup.stl")
    with pytest.raises(HullFileError, match=r"station \d+ .*(contours|not closed|branches|centreline)"):
        Hull.from_file(tmp_path / "soup.stl")


def test_bad_gdf_files_are_refused(tmp_path):
    path = write_gdf(tmp_path / "h.gdf", ALPHA[3], 6, 4)
    text = path.read_text().splitlines()
    cases = [
        (text[:2] + ["0 2"] + text[3:], r"line 3: ISY = 2; expected 0 or 1"),
        (text[:3] + ["1000"] + text[4:], r"NPAN = 1000 panels need 12000 vertex coordinates .* found 180"),
        (text[:3] + ["2.5"] + text[4:], r"NPAN = 2\.5; expected a whole number"),
        (text[:6] + ["0.1 zero 0.3"] + text[7:], r"'zero' is not a number"),
        (text[:3], r"got 3 line\(s\)"),
    ]
    for lines, match in cases:
        path.write_text("\n".join(lines) + "\n")
        with pytest.raises(HullFileError, match=match):
            Hull.from_file(path)


def test_a_file_name_seakeep_does_not_know_is_an_input_error_listing_the_formats(tmp_path):
    path = tmp_path / "hull.iges"
    path.write_text("x")
    with pytest.raises(
        InputError, match=r"ending in '\.iges'.*\*\.toml.*\*\.stl, \*\.obj, \*\.gdf.*\*\.csv.*geomet"
    ):
        Hull.from_file(path)
    with pytest.raises(HullFileError, match=r"writes hulls as offsets"):
        Hull.journee_wigley(1).to_file(tmp_path / "h.stl")
    with pytest.raises(InputError, match=r"n_stations must be an integer >= 3"):
        Hull.from_mesh(tmp_path / "any.stl", n_stations=2)
    with pytest.raises(InputError, match=r"units='yd' is not an option"):
        Hull.from_mesh(tmp_path / "any.stl", units="yd")
    with pytest.raises(FileNotFoundError):
        Hull.from_file(tmp_path / "missing.stl")


# ----------------------------------------------------------------------------- CSV and PDSTRIP offsets
def test_csv_round_trip_is_exact(tmp_path):
    hull = Hull.journee_wigley(1, n_stations=21, n_points=11)
    hull.to_file(tmp_path / "h.csv")
    back = Hull.from_file(tmp_path / "h.csv")
    assert back.name == "h" and len(back.sections) == len(hull.sections)
    for a, b in zip(hull.sections, back.sections):
        assert a.x == b.x and a.deck == b.deck
        np.testing.assert_array_equal(a.y, b.y)
        np.testing.assert_array_equal(a.z, b.z)


def test_a_csv_box_in_millimetres_has_its_volume(tmp_path):
    rows = [f"{x}, {y}, {z}" for x in (0, 2000, 4000) for y, z in ((0, -500), (600, -500), (600, 300))]
    (tmp_path / "box.csv").write_text(
        "# a 4 m x 1.2 m x 0.5 m box\nx [mm], y [mm], z [mm]\n" + "\n".join(rows)
    )
    hs = hydrostatics(Hull.from_file(tmp_path / "box.csv"))
    assert hs.displacement_volume == pytest.approx(4.0 * 1.2 * 0.5, rel=1e-14)
    assert hs.waterplane_area == pytest.approx(4.0 * 1.2, rel=1e-14)


@pytest.mark.parametrize(
    "text, match",
    [
        ("a,b,c\n0,0,-1\n", r"line 1: header 'a,b,c'; expected the columns x, y, z"),
        ("x [m],y [mm],z [m]\n0,0,-1\n", r"expected one unit for x, y and z"),
        (
            "x,y,z\n0,0,-1\n0,1,0\n1,0,-1\n1,1,0\n0,0.5,0.1\n",
            r"line 6: x = 0 comes again after other stations",
        ),
        ("x,y,z\n1,0,-1\n1,1,0\n0,0,-1\n0,1,0\n", r"line 4: x = 0 is smaller than the previous station's 1"),
        ("x,y,z\n0,0,-1\n0,one,0\n", r"line 3 column y: 'one' is not a number"),
        ("x,y,z\n0,0,-1\n0,1,nan\n", r"'nan' is not a finite number"),
        ("x,y,z\n0,0,-1,2\n", r"line 2: 4 values; expected 3"),
        ("x,y,z\n0,0,-1\n0,1,0\n", r"needs at least 2 stations"),
    ],
)
def test_bad_csv_tables_are_refused_naming_the_line(tmp_path, text, match):
    (tmp_path / "h.csv").write_text(text)
    with pytest.raises(HullFileError, match=match):
        Hull.from_file(tmp_path / "h.csv")


def test_csv_offsets_that_are_no_hull_name_the_station(tmp_path):
    (tmp_path / "h.csv").write_text("x,y,z\n0,0.2,-1\n0,1,0\n1,0,-1\n1,1,0\n")
    with pytest.raises(HullGeometryError, match=r"station 0 .* the section is open"):
        Hull.from_file(tmp_path / "h.csv")


def test_pdstrip_round_trip_keeps_the_wetted_hull(tmp_path):
    hull = Hull.journee_wigley(1, n_stations=21, n_points=11)
    hull.to_file(tmp_path / "wigley_geomet.out")
    back = Hull.from_file(tmp_path / "wigley_geomet.out")
    wet = [s for s in hull.calm.sections if not s.dry]
    assert len(back.sections) == len(wet)
    for a, b in zip(wet, back.sections):
        assert a.x == b.x
        np.testing.assert_array_equal(a.y, b.y)
        np.testing.assert_array_equal(a.z, b.z)
    for key in ("displacement_volume", "waterplane_area"):
        assert getattr(hydrostatics(back), key) == pytest.approx(getattr(hydrostatics(hull), key), rel=1e-14)


BARGE = """    3  true  2.2500    reference draft
 -50.000    4     0
     0.0000     5.0000
     5.0000     5.0000
     0.0000     0.0000     1.0000     2.2500
   0.000    4     0
     0.0000     5.0000     5.0000     5.0000     0.0000     0.0000     1.0000     2.2500   trailing text
  50.000    4     0
     0.0000     5.0000     5.0000     5.0000     0.0000     0.0000     1.0000     2.2500
"""


def test_a_pdstrip_barge_laid_out_as_pdstrip_writes_it_has_its_volume(tmp_path):
    """A 100 m × 10 m barge, keel at z = 0, waterline zwl = 2.25 m (PDSTRIP's sections end there):
    records over several lines, text after the values ignored, as Fortran's list-directed read."""
    (tmp_path / "barge.pdstrip").write_text(BARGE)
    hull = Hull.from_file(tmp_path / "barge.pdstrip")
    hs = hydrostatics(hull)
    assert hull.draft == pytest.approx(2.25, rel=1e-14)
    assert hs.displacement_volume == pytest.approx(100 * 10 * 2.25, rel=1e-14)
    assert hs.waterplane_area == pytest.approx(100 * 10, rel=1e-14)


@pytest.mark.parametrize(
    "text, match",
    [
        (BARGE.replace("true", "F", 1), r"sym = F .* seakeep reads symmetric PDSTRIP files"),
        (BARGE.replace("true", "maybe", 1), r"sym = 'maybe'; expected T or F"),
        (
            BARGE.replace(" 0.000    4     0", " 0.000    4     1 3", 1),
            r"section 1: ngap = 1; .* without gaps",
        ),
        (
            BARGE.replace("1.0000     2.2500   trailing", "1.0000     2.2000   trailing"),
            r"end at z = 2\.2 \.\. 2\.25 m",
        ),
        (BARGE[: BARGE.index("  50.000")], r"the file ends while reading section 2's x, nof, ngap"),
    ],
)
def test_bad_pdstrip_files_are_refused(tmp_path, text, match):
    (tmp_path / "b_geomet.out").write_text(text)
    with pytest.raises(HullFileError, match=match):
        Hull.from_file(tmp_path / "b_geomet.out")
