"""VesselModel.from_hydro: a hydro dataset made elsewhere (Capytaine's file) simulates without
assembling a vessel by hand, and what it lacks is refused by name.

Oracle — the same hydrodynamics by two paths. seakeep's strip solver gives a Wigley hull's hydro
dataset at U = 0.5 m/s in head seas (inside ``VesselModel.build``, theory "strip"). A writer of
Capytaine's layout turns it into what Capytaine 3.0 gives for that problem: e^{-iωt} amplitudes
(conjugated), everything indexed by the wave frequency ``omega``, the radiation at speed on the
coordinate ``encounter_omega`` (omega, wave_direction), Capytaine's dim orders, the restoring with
the mass's gravity terms and the ``inertia_matrix`` (as Capytaine computes them for a body with a
centre of mass), a ``rotation_center`` at the origin; Capytaine's own
``save_dataset_as_netcdf`` writes it (complex values along a leading ``complex`` dimension).
``from_capytaine`` reads that file from its path and from a plain ``xarray.open_dataset``;
``from_hydro`` fits it. The vessel must have the build's matrices to round-off and run the same.
"""

import math

import numpy as np
import pytest

from seakeep.conventions import dof_indices, encounter_frequency
from seakeep.errors import InputError
from seakeep.hydro import (
    ExcitationArrays,
    Hull,
    MassProperties,
    RadiationArrays,
    from_capytaine,
    hydro_dataset,
)
from seakeep.sim import Sea, VesselModel, simulate
from seakeep.sim.fromhydro import hydro_for_vessel, vessel_matrices

cpt_io = pytest.importorskip("capytaine.io.xarray", reason="Capytaine is in the test extra")
xr = pytest.importorskip("xarray")

U = 0.5
L = 20.0
G = 9.81
DOFS = ("Heave", "Pitch")


@pytest.fixture(scope="module")
def built():
    """The strip vessel of VesselModel.build (no cache): wave frequencies ω and the radiation at
    their head-sea encounter frequencies, as Capytaine's radiation problems at speed are."""
    hull = Hull.wigley(length=L, beam=2.0, draft=1.25, n_stations=15)
    mass = MassProperties.from_displacement(hull, vcg=0.0)
    ww = np.geomspace(0.3, 4.0, 30) / math.sqrt(L / G)
    we = encounter_frequency(ww, U, math.pi, g=G)
    v = VesselModel.build(
        hull, mass=mass, forward_speed=U, theory="strip", dofs=DOFS, omega=we, wave_omega=ww, cache=False
    )
    return v, mass


def capytaine_layout(ds, mass) -> xr.Dataset:
    """seakeep's hydro dataset (radiation at the encounter frequencies of its wave frequencies,
    head seas) as Capytaine's ``assemble_dataset`` lays out that problem at speed."""
    w, beta = ds["wave_omega"].values, ds["wave_direction"].values
    assert beta.size == 1
    we = encounter_frequency(w, float(ds["forward_speed"]), beta[0], g=float(ds["g"]))
    np.testing.assert_allclose(ds["omega"].values, we, rtol=1e-14)
    dofs = [str(d) for d in ds["influenced_dof"].values]
    idx = list(dof_indices(dofs))
    g = float(ds["g"])
    restoring = ds["hydrostatic_stiffness"].values + mass.gravity_stiffness(g)[np.ix_(idx, idx)]
    loads = {
        name: (("omega", "wave_direction", "influenced_dof"), np.conj(ds[name].values))
        for name in ("excitation_force", "Froude_Krylov_force", "diffraction_force")
    }
    return xr.Dataset(
        {
            # Capytaine's dim order is not guaranteed: radiating before influenced here
            "added_mass": (
                ("omega", "radiating_dof", "influenced_dof"),
                ds["added_mass"].values.transpose(0, 2, 1),
            ),
            "radiation_damping": (
                ("omega", "radiating_dof", "influenced_dof"),
                ds["radiation_damping"].values.transpose(0, 2, 1),
            ),
            **loads,
            "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), restoring),
            "inertia_matrix": (("influenced_dof", "radiating_dof"), mass.mass_matrix[np.ix_(idx, idx)]),
        },
        coords={
            "omega": w,
            "wave_direction": beta,
            "influenced_dof": dofs,
            "radiating_dof": dofs,
            "encounter_omega": (("wave_direction", "omega"), we[None, :]),
            "period": ("omega", 2 * math.pi / w),
            "rotation_center": ("space_coordinate", [0.0, 0.0, 0.0]),
            "space_coordinate": ["x", "y", "z"],
            "forward_speed": float(ds["forward_speed"]),
            "rho": float(ds["rho"]),
            "g": g,
            "water_depth": math.inf,
        },
    )


@pytest.fixture(scope="module")
def capytaine_file(built, tmp_path_factory):
    v, mass = built
    path = tmp_path_factory.mktemp("cpt") / "wigley.nc"
    cpt_io.save_dataset_as_netcdf(path, capytaine_layout(v.hydro, mass))
    return path


@pytest.fixture(scope="module")
def from_file(built, capytaine_file):
    _, mass = built
    ds = from_capytaine(capytaine_file)
    return ds, VesselModel.from_hydro(ds, mass)


def test_the_file_has_capytaines_layout(capytaine_file):
    raw = xr.open_dataset(capytaine_file)
    assert raw["excitation_force"].dims[0] == "complex"  # Capytaine's convention
    assert list(raw["complex"].values) == ["re", "im"]


def test_from_capytaine_reads_the_path_and_a_plain_open_dataset_alike(built, capytaine_file, from_file):
    v, _ = built
    ds, _ = from_file
    with xr.open_dataset(capytaine_file) as plain:
        again = from_capytaine(plain)
    xr.testing.assert_identical(ds, again)
    # the hydrodynamics came back: conjugated twice, dims by name, frequencies from encounter_omega
    for name in ("added_mass", "radiation_damping", "excitation_force", "Froude_Krylov_force"):
        assert ds[name].dims == v.hydro[name].dims
        np.testing.assert_array_equal(ds[name].values, v.hydro[name].values)
    np.testing.assert_array_equal(ds["omega"].values, v.hydro["omega"].values)
    assert ds.attrs["stiffness_includes_gravity"] == 1


def test_from_hydro_gives_the_vessel_build_gives(built, from_file):
    v, _ = built
    _, w = from_file
    assert w.dofs == v.dofs and w.forward_speed == v.forward_speed
    np.testing.assert_array_equal(w.mass_matrix, v.mass_matrix)
    np.testing.assert_allclose(w.stiffness, v.stiffness, rtol=1e-13, atol=0)
    r, s = w.radiation, v.radiation
    assert r.report.n_poles == s.report.n_poles
    for name in ("added_mass_inf", "damping_inf", "stiffness_inf"):
        np.testing.assert_allclose(getattr(r, name), getattr(s, name), rtol=1e-12, atol=0)
    for name in "ABCDE":
        np.testing.assert_allclose(getattr(r.memory, name), getattr(s.memory, name), rtol=1e-10, atol=1e-12)
    beta = np.full(5, math.pi)
    wq = np.linspace(0.5, 2.5, 5)
    np.testing.assert_array_equal(w.excitation(wq, beta), v.excitation(wq, beta))
    assert w.sources["radiation"] == "capytaine" and w.build_args["kind"] == "from_hydro"
    assert math.isnan(w.length) and w.sources["max_growth_rate"] < 0


def test_from_hydro_simulates_the_run_build_simulates(built, from_file):
    v, _ = built
    _, w = from_file
    sea = Sea.jonswap(hs=1.0, tp=8.0)
    kw = {"duration": 30.0, "dt": 0.05, "seed": 3, "n_components": 60, "points": {"bow": (8.0, 0.0)}}
    a, b = simulate(v, sea, **kw), simulate(w, sea, **kw)
    scale = np.abs(a["position"].values).max(axis=0)
    assert np.all(scale > 0)
    np.testing.assert_allclose(b["position"].values, a["position"].values, rtol=0, atol=1e-9 * scale.max())
    np.testing.assert_allclose(
        b["vertical_acceleration"].values, a["vertical_acceleration"].values, rtol=1e-9, atol=1e-12
    )


def test_a_restoring_given_to_from_hydro_replaces_a_missing_one(built, capytaine_file):
    v, mass = built
    with xr.open_dataset(capytaine_file) as plain:
        cds = plain.drop_vars(["hydrostatic_stiffness", "inertia_matrix"]).load()
    ds = from_capytaine(cds)
    with pytest.raises(InputError, match="hydrostatic_stiffness") as err:
        VesselModel.from_hydro(ds, mass)
    assert "restoring of Heave is 0" in str(err.value)
    # what from_hydro assembles (before the fit, which is the one of the test above)
    given, dofs, _ = hydro_for_vessel(ds, mass, hydrostatic_stiffness=v.hydro["hydrostatic_stiffness"].values)
    _, c, _ = vessel_matrices(given, mass, v.radiation, dofs, g=G, course_keeping=None)
    np.testing.assert_allclose(c, v.stiffness, rtol=1e-13, atol=0)


# --- what is missing is refused, by name ------------------------------------------------------


@pytest.fixture(scope="module")
def capytaine_plain(capytaine_file):
    with xr.open_dataset(capytaine_file) as f:
        return f.load()


@pytest.mark.parametrize(
    "drop, says",
    [
        (["radiation_damping"], "no radiation_damping"),
        (["added_mass", "radiation_damping"], "no added_mass and no radiation_damping"),
        (["excitation_force", "Froude_Krylov_force"], "has diffraction_force but no Froude_Krylov_force"),
    ],
)
def test_from_capytaine_names_a_missing_variable(capytaine_plain, drop, says):
    with pytest.raises(InputError, match=says):
        from_capytaine(capytaine_plain.drop_vars(drop))


def test_from_capytaine_refuses_what_it_cannot_take(capytaine_plain, tmp_path):
    with pytest.raises(InputError, match="no such file"):
        from_capytaine(tmp_path / "none.nc")
    moved = capytaine_plain.assign_coords(rotation_center=("space_coordinate", [0.0, 0.0, -0.5]))
    with pytest.raises(InputError, match="rotation_center"):
        from_capytaine(moved)
    two = xr.concat([capytaine_plain, capytaine_plain.assign_coords(water_depth=30.0)], dim="water_depth")
    with pytest.raises(InputError, match="2 values of 'water_depth'"):
        from_capytaine(two)
    with pytest.raises(InputError, match="encounter_omega"):
        from_capytaine(capytaine_plain.drop_vars("encounter_omega"))


def test_from_hydro_names_what_the_dataset_lacks(built, from_file):
    v, mass = built
    ds, _ = from_file
    cases = [
        (dict(ds=ds.drop_vars("excitation_force")), "'excitation_force'"),
        (dict(ds=ds, dofs=("Heave", "Roll")), r"not \['Roll'\]"),
        (dict(ds=ds, forward_speed=2.0), "computed at U = 0.5"),
        (dict(ds=ds.isel(omega=slice(0, 5))), "5 valid radiation frequencies"),
        (dict(ds=ds.drop_vars("radiation_damping")), "'radiation_damping' is missing"),
        (
            dict(
                ds=ds,
                mass_properties=MassProperties(
                    mass=2 * mass.mass, center_of_gravity=(0, 0, 0), inertia=mass.inertia
                ),
            ),
            "inertia_matrix",
        ),
        (dict(ds="hydro.nc"), "seakeep.hydro.load"),
        (dict(ds=ds, mass_properties=1000.0), "MassProperties"),
    ]
    for kw, says in cases:
        kw = {"mass_properties": mass} | kw
        with pytest.raises(InputError, match=says):
            VesselModel.from_hydro(kw.pop("ds"), **kw)


def test_from_hydro_at_rest_refuses_data_that_stop_before_the_damping_falls():
    """At U = 0 the damping must have died out at the top of the band, or no A∞ can be found:
    a one-resonance memory K̂(s) = 2s/(s² + 1.2s + 4) (peak of B near ω = 2 rad/s), cut at 2.2."""
    w = np.geomspace(0.2, 20.0, 40)
    k = 2.0 * (1j * w) / ((1j * w) ** 2 + 1.2 * (1j * w) + 4.0)
    a, b = (5.0 + k.imag / w).reshape(-1, 1, 1), k.real.reshape(-1, 1, 1)
    exc = ExcitationArrays(wave_omega=w, wave_direction=[math.pi], excitation_force=np.ones((40, 1, 1)))
    ds = hydro_dataset(
        RadiationArrays(omega=w, added_mass=a, radiation_damping=b, dofs=("Heave",)),
        hydrostatic_stiffness=[[20.0]],
        excitation=exc,
    )
    mass = MassProperties(mass=10.0, center_of_gravity=(0, 0, 0), radii_of_gyration=(1, 1, 1))
    with pytest.raises(InputError, match="A∞"):
        VesselModel.from_hydro(ds.isel(omega=slice(0, 22)), mass)
    hydro_for_vessel(ds, mass)  # the whole band is taken (and fitted: tests/retardation)
