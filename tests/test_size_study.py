"""The size study's planning and verdicts (no engine: the fits are synthetic, labelled so)."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from calibration.loop import Settings
from dempipe.specimen_size import shear_box_geometry
from analysis.report import _size_study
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
    assert "sigma3_pa~1000/seed~6" in own and len(own) == 3 * 6
    assert specimens(config, "yade_triaxial", 600) == own
    # the LIGGGHTS cell's own count is four times YADE's (triaxial.liggghts_specimen_particles)
    assert specimens(config, "liggghts_triaxial", 2400) == specimens(config, "liggghts_triaxial")
    doubled = specimens(config, "liggghts_triaxial", 4800)
    assert "particles~4800/sigma3_pa~10000/seed~6" in doubled
    assert {v["particles"] for v in doubled.values()} == {4800}


def test_counts_are_multiples_of_each_tests_specimen(config):
    assert particle_counts(config, "yade_triaxial") == [300, 600, 1200]
    assert particle_counts(config, "liggghts_triaxial") == [1200, 2400, 4800]
    # the config leaves the YADE box out of its study, and calibrates LIGGGHTS in the cell
    assert particle_counts(config, "yade_shear_box") == []
    assert particle_counts(config, "liggghts_shear_box") == []
    no_factors = {"particle_factors": [], "tests": ["yade_triaxial"]}
    assert particle_counts({**config, "size_study": no_factors}, "yade_triaxial") == []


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
            "friction_angle_ci95_deg": phi_half, "engine_time_s": 500.0 * factor}


def test_verdicts_tell_representative_unrepresentative_and_unresolved_apart():
    table = pd.DataFrame([
        _row("steady", 1, 7000, 200, 32.0, 0.3), _row("steady", 2, 7300, 200, 32.4, 0.3),
        _row("drifting", 1, 7000, 200, 32.0, 0.3), _row("drifting", 2, 8500, 200, 32.1, 0.3),
        _row("noisy", 1, 7000, 3000, 32.0, 3.0), _row("noisy", 2, 7100, 3000, 32.2, 3.0),
        _row("incomplete", 0.5, 7000, 200, 32.0, 0.3), _row("incomplete", 1, 7000, 200, 32.0, 0.3),
    ])
    out = verdicts(table, cohesion_tolerance_pa=706.5, friction_angle_tolerance_deg=1.0,
                   specimens_per_stress=3)
    assert out["steady"]["representative"] and out["steady"]["resolved"]
    # resolved already: no more specimens than it has, no more time than it took
    assert out["steady"]["specimens_per_stress_to_resolve"] == 3
    assert out["steady"]["engine_time_to_resolve_s"] == pytest.approx(500 + 1000)
    assert out["steady"]["cohesion_change_pa"] == pytest.approx(300)
    assert out["steady"]["cohesion_change_ci95_pa"] == pytest.approx(200 * math.sqrt(2))
    assert not out["drifting"]["representative"] and out["drifting"]["resolved"]
    assert out["noisy"]["representative"] and not out["noisy"]["resolved"]
    # c decides: its change's half-width, 3000 sqrt(2) Pa, is 6.0 tolerances; phi's 4.2
    factor = (3000 * math.sqrt(2) / 706.5) ** 2
    assert out["noisy"]["specimens_per_stress_to_resolve"] == math.ceil(3 * factor) == 109
    assert out["noisy"]["engine_time_to_resolve_s"] == pytest.approx(1500 * factor)
    assert "incomplete" not in out  # no doubled size to judge by


def test_size_study_files(tmp_path):
    fits = []
    for i, row in enumerate([_row("yade_triaxial", 1, 7000, 200, 32.0, 0.3),
                             _row("yade_triaxial", 2, 7300, 200, 32.4, 0.3)]):
        fits.append(tmp_path / f"fit{i}.json")
        write_json(fits[-1], {**row, "r_squared": 0.99})
    settings = Settings(1.0, 0.1, 0.0, 1.0, 0.1, 10.0)
    write_size_study(fits, tmp_path / "t.csv", tmp_path / "s.json",
                     target={"cohesion_pa": 7065, "friction_angle_deg": 32}, settings=settings,
                     specimens_per_stress=3)
    assert list(pd.read_csv(tmp_path / "t.csv").particles) == [400, 800]
    verdict = read_json(tmp_path / "s.json")["tests"]["yade_triaxial"]
    assert verdict["cohesion_tolerance_pa"] == pytest.approx(706.5)
    assert verdict["representative"]


def test_the_report_says_what_resolving_an_unresolved_size_would_take(tmp_path):
    table = pd.DataFrame([_row("yade_triaxial", 1, 7000, 3000, 32.0, 3.0),
                          _row("yade_triaxial", 2, 7100, 3000, 32.2, 3.0)])
    table.to_csv(tmp_path / "size_study.csv", index=False)
    study = {"micro_parameters": "iteration 0",
             "tests": verdicts(table, cohesion_tolerance_pa=706.5,
                               friction_angle_tolerance_deg=1.0, specimens_per_stress=3)}
    text = str(_size_study(study, tmp_path / "size_study.csv"))
    assert "cannot show whether they are representative" in text
    # 109 specimens per stress; 36 times the runs' 1500 s of engine time is 15 h
    assert "about 109 specimens per stress at each size, 15 h of engine time" in text
    # a small study's 80 s of runs: 109/3 times that is 48 min, in minutes, not "0 h"
    quick = table.assign(engine_time_s=40.0)
    quick.to_csv(tmp_path / "size_study.csv", index=False)
    study["tests"] = verdicts(quick, cohesion_tolerance_pa=706.5, friction_angle_tolerance_deg=1.0,
                              specimens_per_stress=3)
    assert "48 min of engine time" in str(_size_study(study, tmp_path / "size_study.csv"))
