"""The size study's planning and verdicts (no engine: the fits are synthetic, labelled so)."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from calibration.loop import Settings
from dempipe.specimen_size import shear_box_geometry
from calibration.size_study import specimen_side, verdicts, write_size_study
from dempipe.plan import particle_counts, specimens
from dempipe.atomic import read_json, write_json
from dempipe.config import load_config
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def config():
    return load_config(ROOT / "config" / "size_study.yaml")


def test_the_configs_own_size_shares_its_runs_with_the_calibration(config):
    own = specimens(config, "yade_triaxial")
    assert "sigma3_pa~1000/seed~1" in own and len(own) == 3 * 3
    assert specimens(config, "yade_triaxial", 600) == own
    doubled = specimens(config, "liggghts_shear_box", 800)
    assert "particles~800/sigma_n_pa~10000/seed~3" in doubled
    assert {v["particles"] for v in doubled.values()} == {800}


def test_counts_are_multiples_of_each_tests_specimen(config):
    assert particle_counts(config, "yade_triaxial") == [300, 600, 1200]
    assert particle_counts(config, "yade_shear_box") == [800, 1600, 3200]
    assert particle_counts({**config, "size_study": {"particle_factors": []}}, "yade_triaxial") == []


def test_the_triaxial_specimens_side_is_the_cube_at_its_measured_porosity(config):
    particles = config["particles"]
    largest = 2 * particles["radius_max_m"]
    # synthetic porosities: 600 spheres at 0.40, the periodic cell's
    cell = pd.DataFrame({"porosity_consolidated": [0.39, 0.41]})
    side = specimen_side("yade_triaxial", cell, 600, particles) / largest
    # 600 spheres of these classes hold 0.0618 m3 of solid: a cube of 0.103 m3, 0.469 m
    # (the shear box's side at 600 spheres, 0.6 sides high at 0.58 solid, is 7.2 diameters)
    assert side == pytest.approx(6.00, abs=0.01)
    looser = specimen_side("yade_triaxial", cell + 0.05, 600, particles) / largest
    assert looser > side
    # the shear box keeps its own geometry, 0.6 sides high at 0.58 solid
    assert specimen_side("liggghts_shear_box", cell, 400, particles) == pytest.approx(
        shear_box_geometry(particles, 400)["side"])


def _row(test, factor, c, c_half, phi, phi_half):
    """A synthetic fit (not an engine result)."""
    return {"test": test, "particles": round(400 * factor), "particle_factor": factor,
            "specimen_side_largest_diameters": 6.3 * factor ** (1 / 3), "points": 9,
            "cohesion_pa": c, "cohesion_ci95_pa": c_half, "friction_angle_deg": phi,
            "friction_angle_ci95_deg": phi_half}


def test_verdicts_tell_representative_unrepresentative_and_unresolved_apart():
    table = pd.DataFrame([
        _row("steady", 1, 7000, 200, 32.0, 0.3), _row("steady", 2, 7300, 200, 32.4, 0.3),
        _row("drifting", 1, 7000, 200, 32.0, 0.3), _row("drifting", 2, 8500, 200, 32.1, 0.3),
        _row("noisy", 1, 7000, 3000, 32.0, 3.0), _row("noisy", 2, 7100, 3000, 32.2, 3.0),
        _row("incomplete", 0.5, 7000, 200, 32.0, 0.3), _row("incomplete", 1, 7000, 200, 32.0, 0.3),
    ])
    out = verdicts(table, cohesion_tolerance_pa=706.5, friction_angle_tolerance_deg=1.0)
    assert out["steady"]["representative"] and out["steady"]["resolved"]
    assert out["steady"]["cohesion_change_pa"] == pytest.approx(300)
    assert out["steady"]["cohesion_change_ci95_pa"] == pytest.approx(200 * math.sqrt(2))
    assert not out["drifting"]["representative"] and out["drifting"]["resolved"]
    assert out["noisy"]["representative"] and not out["noisy"]["resolved"]
    assert "incomplete" not in out  # no doubled size to judge by


def test_size_study_files(tmp_path):
    fits = []
    for i, row in enumerate([_row("yade_triaxial", 1, 7000, 200, 32.0, 0.3),
                             _row("yade_triaxial", 2, 7300, 200, 32.4, 0.3)]):
        fits.append(tmp_path / f"fit{i}.json")
        write_json(fits[-1], {**row, "r_squared": 0.99})
    settings = Settings(1.0, 0.1, 0.0, 1.0, 0.1, 10.0)
    write_size_study(fits, tmp_path / "t.csv", tmp_path / "s.json",
                     target={"cohesion_pa": 7065, "friction_angle_deg": 32}, settings=settings)
    assert list(pd.read_csv(tmp_path / "t.csv").particles) == [400, 800]
    verdict = read_json(tmp_path / "s.json")["tests"]["yade_triaxial"]
    assert verdict["cohesion_tolerance_pa"] == pytest.approx(706.5)
    assert verdict["representative"]
