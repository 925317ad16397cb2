"""The study's conditions and the outputs a swept parameter changes (dempipe.sweep)."""

from __future__ import annotations

import pytest

from dempipe.naming import run_name
from dempipe import contact
from dempipe.sweep import (bed_config, bed_name, condition_config, reference, study_conditions,
                           tool_name)

PARTICLES = {"radius_min_m": 0.02, "radius_max_m": 0.04, "size_classes": 2,
             "density_kg_m3": 3000, "radius_scale": 1.0}
STIFFNESS = {"normal_stiffness_n_m": 1e6, "shear_stiffness_n_m": 2.5e5}
STUDY = {
    "rake_deg": [10, 20], "speed_m_s": [2.0, 3.0], "depth_m": [0.2],
    "validation": {"rake_deg": 15, "speed_m_s": 3.6, "depth_m": 0.12},
    "sweep": {"tool.geometry.wing_span_m": [0.25, 0.35], "contact.tool_friction": [0.4, 0.6, 0.8],
              "soil.bulk_density_kg_m3": [1800, 1850]},
}


def test_every_condition_at_every_swept_combination():
    conditions = study_conditions(STUDY)
    assert len(conditions) == (2 * 2 * 1 + 1) * 2 * 3 * 2
    names = [run_name(**c) for c in conditions]
    assert len(set(names)) == len(names)
    assert names[0] == ("rake_deg~10/speed_m_s~2/depth_m~0.2/wing_span_m~0.25/tool_friction~0.4/"
                        "bulk_density_kg_m3~1800")
    assert {"rake_deg": 15, "speed_m_s": 3.6, "depth_m": 0.12, "wing_span_m": 0.35,
            "tool_friction": 0.8, "bulk_density_kg_m3": 1850} in conditions
    assert reference(STUDY) == {"wing_span_m": 0.25, "tool_friction": 0.4, "bulk_density_kg_m3": 1800}


def test_without_a_sweep_the_grid_and_validation_only():
    study = {key: STUDY[key] for key in ("rake_deg", "speed_m_s", "depth_m", "validation")}
    assert [run_name(**c) for c in study_conditions(study)][-1] == "rake_deg~15/speed_m_s~3.6/depth_m~0.12"
    assert len(study_conditions(study)) == 5 and reference(study) == {}
    condition = study_conditions(study)[0]
    assert tool_name(study, condition) == "rake_deg~10" and bed_name(study, condition, 3) == "seed~3"


def test_a_swept_value_changes_only_its_stage_and_its_key():
    condition = study_conditions(STUDY)[-1]
    # the mesh depends on rake and geometry, the bed on soil and seed; the friction on neither
    assert tool_name(STUDY, condition) == "rake_deg~15/wing_span_m~0.35"
    assert bed_name(STUDY, condition, 1) == "bulk_density_kg_m3~1850/seed~1"
    config = {"study": STUDY, "tool": {"geometry": {"wing_span_m": 0.3, "rake_deg": 15}},
              "contact": {"tool_friction": 0.6, "friction": 0.3, **STIFFNESS},
              "soil": {"bulk_density_kg_m3": 1850}, "particles": PARTICLES, "fill": {}}
    swept = condition_config(config, condition)
    assert swept["tool"]["geometry"] == {"wing_span_m": 0.35, "rake_deg": 15}
    assert swept["contact"] == {"tool_friction": 0.8, "friction": 0.3, **STIFFNESS}
    assert config["tool"]["geometry"]["wing_span_m"] == 0.3  # the given config is left alone


def test_a_radius_scale_makes_a_bed_per_value_of_smaller_stiffer_per_area_spheres():
    study = {"rake_deg": [15], "speed_m_s": [3.0], "depth_m": [0.2],
             "sweep": {"particles.radius_scale": [1.0, 0.5], "contact.tool_friction": [0.4, 0.6]}}
    config = {"study": study, "contact": {"tool_friction": 0.6, "friction": 0.3, **STIFFNESS},
              "particles": PARTICLES, "fill": {"timestep_s": 4e-5}}
    half = next(c for c in study_conditions(study) if c["radius_scale"] == 0.5 and c["tool_friction"] == 0.4)
    assert bed_name(study, half, 1) == "radius_scale~0.5/seed~1"
    bed, run = bed_config(config, half), condition_config(config, half)
    for swept in (bed, run):
        assert swept["particles"]["radius_min_m"] == 0.01 and swept["particles"]["radius_max_m"] == 0.02
        assert swept["particles"]["radius_scale"] == 1.0  # applied once, not again downstream
        assert swept["fill"]["timestep_s"] == 2e-5
    # the bed is settled at the config's tool friction, the pass runs at its own
    assert bed["contact"]["tool_friction"] == 0.6 and run["contact"]["tool_friction"] == 0.4
    # what the scaling keeps: a saturated contact's pull-off per unit of contact area (a
    # cohesion), and the contact duration as a fraction of the time step
    def pull_off_per_area(particles, stiffness):
        reff = particles["radius_min_m"] / 2
        force = contact.hysteresis_pull_off(stiffness["shear_stiffness_n_m"], 4.0, 0.5, 0.1, reff, 1.0)
        return force / reff**2

    assert pull_off_per_area(run["particles"], run["contact"]) == \
        pytest.approx(pull_off_per_area(PARTICLES, STIFFNESS))
    full = contact.liggghts_timestep(PARTICLES, STIFFNESS, 0.1) / 4e-5
    assert contact.liggghts_timestep(run["particles"], run["contact"], 0.1) / 2e-5 == pytest.approx(full)
