"""`seakeep hull FILE` reads any hull file format by its name, and prints the library's warnings."""

import json

import numpy as np
import pytest
import trimesh

from seakeep.cli.main import main


def test_hull_reads_a_mesh_file_by_its_extension(tmp_path, capsys):
    """A 4 m × 1.2 m box, 0.5 m below and above the waterline, as an STL mesh: its rectangular
    sections give ∇ = 2.4 m³ and A_wp = 4.8 m² (less the 1e-5 L by which each end station is moved in)."""
    box = trimesh.creation.box(extents=(4.0, 1.2, 1.0))
    box.export(tmp_path / "box.stl")
    assert main(["hull", str(tmp_path / "box.stl"), "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["name"] == "box" and rep["warnings"] == []
    assert rep["displacement_volume"] == pytest.approx(2.4 * (1 - 2e-5), rel=1e-6)
    assert rep["waterplane_area"] == pytest.approx(4.8 * (1 - 2e-5), rel=1e-6)
    np.testing.assert_allclose(rep["center_of_buoyancy"], [0.0, 0.0, -0.25], atol=1e-9)


def test_hull_prints_a_negative_gm_warning(capsys):
    assert main(["hull", "--journee", "3", "--vcg", "0.05"]) == 0
    out = capsys.readouterr()
    assert "seakeep hull: warning: GM_T = -0.078 m < 0 (threshold 0)" in out.err
    assert "GM_T, GM_L" in out.out  # the table is still printed
    assert main(["hull", "--journee", "3", "--vcg", "0.05", "--json"]) == 0
    out = capsys.readouterr()
    rep = json.loads(out.out)
    assert len(rep["warnings"]) == 1 and rep["warnings"][0].startswith("GM_T = -0.078 m")
    assert rep["gm_t"] == pytest.approx(-0.078, abs=5e-4)


def test_hull_refuses_a_file_of_an_unknown_kind_in_one_line(tmp_path, capsys):
    (tmp_path / "hull.step").write_text("ISO-10303-21;\n")
    assert main(["hull", str(tmp_path / "hull.step")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("seakeep hull: error:") and "'.step'" in err and "*.stl, *.obj, *.gdf" in err
