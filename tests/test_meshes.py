"""Tool geometry: the parametric sweep measured back, CAD import, and every refusal.

Boxes and broken surfaces built here are synthetic test geometry.
"""

from __future__ import annotations

import json
import subprocess
import sys

import meshio
import numpy as np
import pytest

from dempipe.geometry import GeometryError, SweepGeometry
from meshes.checks import check_placement, check_surface, edge_report, orient_outward
from meshes.measure import frontal_area
from meshes.surface import MeshError, gmsh_session, place, read_surface
from meshes.tool import import_tool, make_sweep
from tests.conftest import ROOT

ELEMENT = 0.02344


def box_surface(lx=0.2, ly=0.1, lz=0.3):
    """Synthetic: a closed box [0,lx]x[0,ly]x[0,lz] of 12 outward triangles."""
    points = np.array([[x, y, z] for z in (0, lz) for y in (0, ly) for x in (0, lx)], float)
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    triangles = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])
    return points, orient_outward(points, triangles)


def write_mesh(path, points, triangles):
    meshio.write(path, meshio.Mesh(points, [("triangle", triangles)]), file_format="stl", binary=False)


@pytest.mark.parametrize("rake", [5, 10, 15, 20, 25, 30])
def test_rake_angle_is_recovered_from_the_mesh(tmp_path, rake):
    meta = make_sweep(SweepGeometry(rake_deg=rake), tmp_path / "sweep.stl", element_size=ELEMENT,
                      depth=0.2)
    assert abs(meta["rake_deg_measured"] - rake) < 0.5
    assert meta["width_m"] == pytest.approx(0.30, abs=1e-6)
    assert meta["boundary_edges"] == meta["inconsistent_edges"] == meta["non_manifold_edges"] == 0
    assert 200 < meta["triangles"] < 5000 and meta["element_size_m"] == ELEMENT
    saved = json.loads((tmp_path / "sweep.json").read_text())
    assert saved["rake_deg_measured"] == meta["rake_deg_measured"]
    assert saved["parameters"]["rake_deg"] == rake


def test_frontal_area_grows_with_depth_and_rake_and_stays_inside_the_span(tmp_path):
    areas = {}
    for rake in (10, 30):
        for depth in (0.12, 0.20):
            meta = make_sweep(SweepGeometry(rake_deg=rake), tmp_path / f"s{rake}_{depth}.stl",
                              element_size=ELEMENT, depth=depth)
            areas[rake, depth] = meta["frontal_area_m2"]
            assert 0 < meta["frontal_area_m2"] < 0.30 * depth
    assert areas[10, 0.20] > areas[10, 0.12] and areas[30, 0.12] > areas[10, 0.12]


def test_frontal_area_of_a_box_is_width_times_height():
    points, triangles = box_surface(0.2, 0.1, 0.3)
    assert frontal_area(points, triangles, below_z=0.3) == pytest.approx(0.1 * 0.3, rel=0.05)
    assert frontal_area(points, triangles, below_z=0.1) == pytest.approx(0.1 * 0.1, rel=0.08)


@pytest.mark.parametrize("change, message", [
    ({"wing_span_m": -0.3}, "wing_span_m = -0.3: must be a positive length"),
    ({"thickness_m": 0.0}, "thickness_m = 0.0"),
    ({"rake_deg": 90}, "rake_deg = 90: must lie strictly between 0 and 90"),
    ({"rake_deg": 0}, "rake_deg = 0"),
    ({"wing_angle_deg": 5}, "wing_angle_deg = 5"),
    ({"wing_chord_m": 0.2}, "wings overlap"),
    ({"shank_width_m": 0.5}, "wider than the span"),
    ({"shank_height_m": 0.01}, "must rise above the blade"),
])
def test_bad_sweep_parameters(change, message):
    with pytest.raises(GeometryError, match=message):
        SweepGeometry(**change).check()


def test_wing_wider_than_the_bin_is_refused_by_the_config(raw):
    from dempipe.config import ConfigError, validate_config

    raw["tool"]["geometry"]["wing_span_m"] = 1.2
    with pytest.raises(ConfigError, match="wing_span_m: value 1.2 is not less than bin.width_m"):
        validate_config(raw)


def test_step_round_trip(tmp_path):
    import gmsh

    step = tmp_path / "block.step"
    with gmsh_session():
        gmsh.model.occ.addBox(0, 0, 0, 0.25, 0.1, 0.5)
        gmsh.model.occ.synchronize()
        gmsh.write(str(step))
    meta = import_tool(step, tmp_path / "block.stl", element_size=0.05, depth=0.2, reorient=True)
    assert meta["width_m"] == pytest.approx(0.1) and meta["height_m"] == pytest.approx(0.5)
    assert meta["frontal_area_m2"] == pytest.approx(0.1 * 0.2, rel=0.08)
    assert meta["boundary_edges"] == 0 and meta["source"] == "import of block.step"
    points, triangles = read_surface(tmp_path / "block.stl", 0.05)
    assert check_surface(points, triangles)["area_m2"] == pytest.approx(2 * (0.025 + 0.125 + 0.05))


def test_millimetre_cad_is_scaled_and_placed(tmp_path):
    points, triangles = box_surface(200.0, 100.0, 300.0)  # synthetic tool drawn in mm
    write_mesh(tmp_path / "mm.stl", points, triangles)
    with pytest.raises(MeshError, match="units look wrong .*--scale 0.001"):
        import_tool(tmp_path / "mm.stl", tmp_path / "out.stl", element_size=0.02, depth=0.1)
    meta = import_tool(tmp_path / "mm.stl", tmp_path / "out.stl", element_size=0.02, depth=0.1,
                       scale=0.001, rotate_deg=(0, 0, 90))
    # rotated a quarter turn about z: the 0.2 m side now lies across the travel direction
    assert meta["width_m"] == pytest.approx(0.2) and meta["length_m"] == pytest.approx(0.1)


@pytest.mark.parametrize("content, suffix, message", [
    (b"", ".stl", "the file is empty"),
    (b"solid x\nthis is not an stl\n", ".stl", "not a readable STL"),
    (b"ISO-10303-21;\nnonsense\n", ".step", "OpenCASCADE could not read it"),
    (b"a,b\n1,2\n", ".csv", "unknown format '.csv'"),
])
def test_unreadable_files(tmp_path, content, suffix, message):
    path = tmp_path / f"tool{suffix}"
    path.write_bytes(content)
    with pytest.raises(MeshError, match=message):
        read_surface(path, 0.02)


def test_missing_file(tmp_path):
    with pytest.raises(MeshError, match="no such file"):
        read_surface(tmp_path / "absent.stl", 0.02)


def test_degenerate_triangles_are_refused():
    points, triangles = box_surface()
    points = np.vstack([points, points[0]])  # a twin of point 0
    triangles = np.vstack([triangles, [0, 1, len(points) - 1]])
    with pytest.raises(MeshError, match="1 degenerate triangle"):
        check_surface(points, triangles)


def test_inconsistent_normals_are_refused_and_can_be_fixed(tmp_path):
    points, triangles = box_surface()
    flipped = triangles.copy()
    flipped[3] = flipped[3][::-1]
    assert edge_report(points, flipped)["inconsistent_edges"] == 3
    with pytest.raises(MeshError, match="inconsistent normals: 3 edge"):
        check_surface(points, flipped)
    write_mesh(tmp_path / "flipped.stl", points, flipped)
    meta = import_tool(tmp_path / "flipped.stl", tmp_path / "fixed.stl", element_size=0.05,
                       depth=0.1, reorient=True)
    assert meta["inconsistent_edges"] == 0 and meta["reoriented"]


def test_non_manifold_edges_are_refused():
    points, triangles = box_surface()
    points = np.vstack([points, [[0.1, -0.2, 0.0]]])
    fin = [0, 1, len(points) - 1]  # a third triangle on the box's edge 0-1
    with pytest.raises(MeshError, match="1 non-manifold edge"):
        check_surface(points, np.vstack([triangles, fin]))


def test_empty_surface_is_refused():
    with pytest.raises(MeshError, match="empty"):
        check_surface(np.zeros((0, 3)), np.zeros((0, 3), int))


@pytest.mark.parametrize("bottom, top_add, width, message", [
    (0.7, 0.0, 0.2, "above the working depth"),
    (0.3, -0.31, 0.2, "stays below the soil surface"),
    (0.3, 0.0, 1.2, "wide, not less than the bin"),
    (-0.1, 0.0, 0.2, "below the bin floor"),
])
def test_placement_in_the_bin(bottom, top_add, width, message):
    points, _ = box_surface(0.2, width, 0.6 + top_add)
    placed = place(points, front_x=1.0, centre_y=0.5, bottom_z=bottom)
    with pytest.raises(MeshError, match=message):
        check_placement(placed, bin_length=2.0, bin_width=1.0, soil_surface=0.8, depth=0.2,
                        bin_height=0.8)


def test_good_placement_passes():
    points, _ = box_surface(0.2, 0.3, 0.6)
    placed = place(points, front_x=1.0, centre_y=0.5, bottom_z=0.6)
    check_placement(placed, bin_length=2.0, bin_width=1.0, soil_surface=0.8, depth=0.2, bin_height=0.8)
    assert placed[:, 0].max() == pytest.approx(1.0) and placed[:, 2].min() == pytest.approx(0.6)


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "meshes", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=300, check=False)


def test_cli_sweep_and_import(tmp_path):
    done = run_cli("sweep", "--rake-deg", "20", "--wing-span-m", "0.25", "--out", str(tmp_path / "s.stl"))
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert abs(summary["rake_deg_measured"] - 20) < 0.5 and summary["width_m"] == pytest.approx(0.25)
    assert (tmp_path / "s.json").exists()
    again = run_cli("import", str(tmp_path / "s.stl"), "--out", str(tmp_path / "i.stl"))
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout)["triangles"] == summary["triangles"]


@pytest.mark.parametrize("args, message", [
    (["sweep", "--rake-deg", "95"], "rake_deg = 95.0"),
    (["sweep", "--thickness-m", "-1"], "thickness_m = -1.0"),
    (["import", "missing.step"], "no such file"),
])
def test_cli_bad_input_exits_2_with_a_message(tmp_path, args, message):
    done = run_cli(*args, "--out", str(tmp_path / "x.stl"))
    assert done.returncode == 2 and message in done.stderr
    assert not (tmp_path / "x.stl").exists()


@pytest.mark.engine
def test_yade_reads_the_sweep_stl(tmp_path):
    """The same STL LIGGGHTS moves in a pass loads as YADE facets, one per triangle."""
    from dempipe.runner import run_engine

    meta = make_sweep(SweepGeometry(), tmp_path / "sweep.stl", element_size=ELEMENT, depth=0.2)
    script = tmp_path / "load.py"
    script.write_text("from yade import ymport\n"
                      "facets = ymport.stl('sweep.stl')\n"
                      "print('DEMPIPE facets %d' % len(facets))\n"
                      "print('DEMPIPE done')\n")
    record = run_engine("yade", script, outputs={}, inputs={"sweep.stl": tmp_path / "sweep.stl"},
                        log_path=tmp_path / "load.log", provenance_path=tmp_path / "load.json",
                        parameters={}, seed=None, time_limit_s=120)
    assert record["reported"]["facets"] == meta["triangles"]


def test_a_box_inside_out_or_half_flipped_comes_back_outward():
    points, triangles = box_surface()

    def enclosed_volume(tris):
        a, b, c = (points[tris[:, i]] for i in range(3))
        return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)

    assert enclosed_volume(triangles) == pytest.approx(0.2 * 0.1 * 0.3)
    mixed = triangles.copy()
    mixed[::2] = mixed[::2, ::-1]
    for bad in (triangles[:, ::-1], mixed):
        fixed = orient_outward(points, bad)
        assert enclosed_volume(fixed) == pytest.approx(0.2 * 0.1 * 0.3)
        assert edge_report(points, fixed)["inconsistent_edges"] == 0
