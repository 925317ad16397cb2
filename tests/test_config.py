"""Config validation: every bad input is refused with a message naming key, value and rule."""

from __future__ import annotations

import math
import re

import pytest
import yaml

from calibration.first_round import keyed_plan
from dempipe import contact
from dempipe.config import ConfigError, config_name, load_config, load_schema, validate_config
from dempipe.plan import particle_counts
from dempipe.virtual_tests import TESTS
from tests.conftest import ROOT

INJECTIONS = [
    "3.0\nshell rm -rf /",
    "__import__('os').system('touch /tmp/pwned')",
    "1; run 1000",
    "${x}",
]


def leaves(node, path=()):
    """Every (path, value) of a parsed config, down to list items."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from leaves(value, path + (key,))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from leaves(value, path + (i,))
    else:
        yield path, node


def set_at(config, path, value):
    node = config
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


def dotted(path):
    return "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path).lstrip(".")


@pytest.mark.parametrize("name", ["paper", "quick", "paper_table2", "size_study"])
def test_shipped_configs_are_valid(name):
    config = load_config(ROOT / "config" / f"{name}.yaml")
    assert config["triaxial"]["max_inertial_number"] == 1.0e-3  # default filled in


def test_paper_config_holds_table3_values():
    config = load_config(ROOT / "config" / "paper.yaml")
    assert config["particles"]["radius_min_m"] == 0.02344
    assert config["particles"]["radius_max_m"] == 0.03907
    assert config["contact"]["normal_stiffness_n_m"] == 1.0e6
    # Table 3 says 1e3; the deviation to Ks/Kn = 0.25 is stated in the config and the README
    assert config["contact"]["shear_stiffness_n_m"] == 2.5e5
    assert "Table 3 gives Ks = 1.0e+3" in (ROOT / "config" / "paper.yaml").read_text()
    assert config["bond"] == {"radius_multiplier": 1.0, "normal_stiffness_pa_m": 3.0e5,
                              "shear_stiffness_pa_m": 3.0e2, "normal_strength_pa": 1.0e5,
                              "shear_strength_pa": 1.0e3}
    assert config["calibration"]["target"]["strength"] == {"cohesion_pa": 7065,
                                                           "friction_angle_deg": 32}
    assert config["contact"]["friction"] == 0.3
    assert config["contact"]["tool_friction"] == 0.6
    assert config["soil"]["bulk_density_kg_m3"] == 1850
    # the automatic step: shown equivalent to half of it on the validation pass
    assert "timestep_s" not in config["fill"]
    assert (config["bin"]["length_m"], config["bin"]["width_m"], config["bin"]["height_m"]) == (2, 1, 0.8)


def test_every_field_refuses_injected_text(paper_raw):
    """No key accepts free text: each one, given a deck line or Python code, is refused by name."""
    checked = 0
    for path, _ in leaves(paper_raw):
        for text in INJECTIONS:
            config = yaml.safe_load(yaml.safe_dump(paper_raw))
            set_at(config, path, text)
            with pytest.raises(ConfigError) as err:
                validate_config(config)
            assert dotted(path) in str(err.value)
            assert repr(text)[:40] in str(err.value)
            checked += 1
    assert checked >= 4 * 30


def test_malformed_yaml(tmp_path):
    bad = tmp_path / "broken.yaml"
    bad.write_text("seed: 1\nparticles: {radius_min_m: 0.02\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config(bad)


def test_missing_file(tmp_path):
    with pytest.raises(ConfigError, match="does not exist"):
        load_config(tmp_path / "absent.yaml")


def test_top_level_must_be_mapping():
    with pytest.raises(ConfigError, match="top level must be a mapping"):
        validate_config([1, 2])


@pytest.mark.parametrize("path", [("colour",), ("particles", "colour"), ("engines", "gpu")])
def test_unknown_key(raw, path):
    set_at(raw, path, 1)
    with pytest.raises(ConfigError, match=rf"unknown key\(s\) '{path[-1]}'; allowed keys: "):
        validate_config(raw)


def test_missing_key(raw):
    del raw["contact"]["friction"]
    with pytest.raises(ConfigError, match=r"contact\.friction: required key is missing"):
        validate_config(raw)


@pytest.mark.parametrize("path, value, allowed", [
    (("seed",), 1.5, "an integer in [1, 1000000]"),
    (("seed",), True, "an integer"),
    (("contact", "friction"), "0.3", "a number in [0, 2]"),
    (("triaxial", "confining_pressures_pa"), 10000, "a list of 1 to 20 items"),
    (("particles", "size_classes"), 2.5, "an integer in [1, 10]"),
])
def test_wrong_type(raw, path, value, allowed):
    set_at(raw, path, value)
    with pytest.raises(ConfigError) as err:
        validate_config(raw)
    assert f"{dotted(path)}: value {value!r} is not allowed; allowed: {allowed}" in str(err.value)


@pytest.mark.parametrize("path, value", [
    (("particles", "radius_min_m"), -0.01),
    (("particles", "radius_max_m"), 3.0),
    (("contact", "friction"), 2.5),
    (("contact", "local_damping"), 1.0),
    (("soil", "bulk_density_kg_m3"), 100),
    (("fill", "timestep_s"), 0.5),
    (("triaxial", "confining_pressures_pa", 1), 0),
    (("engines", "time_limit_s"), 0),
])
def test_out_of_range(raw, path, value):
    set_at(raw, path, value)
    with pytest.raises(ConfigError) as err:
        validate_config(raw)
    assert f"{dotted(path)}: value {value!r} is not allowed" in str(err.value)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_numbers(raw, value):
    raw["contact"]["friction"] = value
    with pytest.raises(ConfigError, match=r"contact\.friction: value .* allowed: a finite number"):
        validate_config(raw)


def test_yaml_number_without_dot_gets_a_hint(tmp_path, paper_raw):
    text = (ROOT / "config" / "paper.yaml").read_text().replace("1.0e+6", "1e6", 1)
    path = tmp_path / "hint.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=r"normal_stiffness_n_m: value '1e6'.*write 1\.0e\+6"):
        load_config(path)


@pytest.mark.parametrize("change, message", [
    (lambda c: c["particles"].update(radius_max_m=0.01), "radius_max_m: value 0.01 is below"),
    (lambda c: c["bin"].update(soil_depth_m=0.9), "soil_depth_m: value 0.9 exceeds"),
    (lambda c: c["bin"].update(width_m=0.2), "bin.width_m: value 0.2 is under four"),
    (lambda c: c["triaxial"].update(confining_pressures_pa=[2e4, 1e4]), "strictly increasing"),
    (lambda c: c["triaxial"].update(strain_rate_1_s=1.0), "inertial number"),
    (lambda c: c.update(size_study={"particle_factors": [0.5, 1, 4]}), "include 1 and 2"),
    (lambda c: c.update(size_study={"particle_factors": [2, 1, 0.5]}), "strictly increasing"),
    (lambda c: c["calibration"].update(start={"friction": 1.8, "strength_scale": 30.0}),
     r"calibration\.start\.friction: value 1\.8 lies outside"),
    (lambda c: c["calibration"].update(start={"friction": 0.2, "strength_scale": 2.0e+4}),
     r"calibration\.start\.strength_scale: value 20000\.0 lies outside"),
    (lambda c: c["calibration"].update(max_iterations=5), r"calibration\.max_iterations: value 5"),
    (lambda c: c["triaxial"].update(boundary="walls", loading="plane_strain"),
     r"triaxial\.loading: value 'plane_strain' needs triaxial\.boundary 'periodic', not 'walls'"),
    (lambda c: c["calibration"].update(yade_specimens_per_stress=[8, 8]),
     r"calibration\.yade_specimens_per_stress: value \[8, 8\] has 2 counts for 3 "
     r"triaxial\.confining_pressures_pa; allowed: one count per stress"),
    (lambda c: c["calibration"].update(liggghts_specimens_per_stress=[8, 8]),
     r"calibration\.liggghts_specimens_per_stress: value \[8, 8\] has 2 counts for 3 "
     r"triaxial\.confining_pressures_pa; allowed: one count per stress"),
    (lambda c: (c["calibration"].update(liggghts_specimens_per_stress=[8, 8, 8]),
                c["liggghts_soil"].update(calibration_test="shear_box"),
                c["shear_box"].update(normal_stresses_pa=[1000, 10000])),
     r"calibration\.liggghts_specimens_per_stress: value \[8, 8, 8\] has 3 counts for 2 "
     r"shear_box\.normal_stresses_pa; allowed: one count per stress"),
])
def test_cross_checks(raw, change, message):
    change(raw)
    with pytest.raises(ConfigError, match=message):
        validate_config(raw)


def test_the_shear_box_is_held_to_its_inertial_number_in_its_smallest_box(raw):
    # the paper's box at 0.01 m/s over a 0.468 m specimen of 1600 spheres: I = 2.35e-3 at 1 kPa
    raw["shear_box"].update(shear_velocity_m_s=0.01, max_inertial_number=2.0e-3)
    with pytest.raises(ConfigError) as err:
        validate_config(raw)
    assert ("shear_box.shear_velocity_m_s: value 0.01 gives inertial number 0.00235 at the "
            "lowest normal stress, above shear_box.max_inertial_number = 0.002; allowed: a speed "
            "up to 0.00853 m/s") in str(err.value)
    raw["shear_box"]["shear_velocity_m_s"] = 0.0085
    validate_config(raw)
    # a size study also shears a box of half the spheres, shorter, so sheared faster
    raw["size_study"] = {"particle_factors": [0.5, 1, 2]}
    with pytest.raises(ConfigError, match=r"inertial number 0\.002\d+ at the lowest normal "
                                          r"stress in the size study's box of 800 spheres"):
        validate_config(raw)
    # unless the study leaves both boxes out: then no box is smaller than the config's
    raw["size_study"]["tests"] = ["yade_triaxial"]
    validate_config(raw)


def test_all_problems_reported_at_once(raw):
    raw["seed"] = -1
    raw["contact"]["friction"] = -1
    with pytest.raises(ConfigError) as err:
        validate_config(raw)
    assert "seed:" in str(err.value) and "contact.friction:" in str(err.value)


@pytest.mark.parametrize("stem", ["my config", "a.b", "a;b", "-dash", "\u00e9t\u00e9"])
def test_config_name_must_be_safe(stem):
    with pytest.raises(ConfigError, match="cannot name a results folder"):
        config_name(f"/tmp/{stem}.yaml")


def schema_nodes(node, path=()):
    yield path, node
    for key, sub in node.get("properties", {}).items():
        yield from schema_nodes(sub, path + (key,))
    if "items" in node:
        yield from schema_nodes(node["items"], path + ("[]",))


def test_schema_bounds_every_number_and_closes_every_object():
    for path, node in schema_nodes(load_schema()):
        kind = node.get("type")
        if kind in ("number", "integer"):
            assert "minimum" in node or "exclusiveMinimum" in node, path
            assert "maximum" in node or "exclusiveMaximum" in node, path
        if kind == "object":
            assert node.get("additionalProperties") is False, path
        if kind == "string":
            # a name from a list, or a file path anchored at both ends (it never reaches a template)
            anchored = node.get("pattern", "").startswith("^") and node["pattern"].endswith("$")
            assert "enum" in node or anchored, f"{path}: free-text strings are not allowed"


@pytest.mark.parametrize("target, message", [
    ({}, "calibration.target: keys [] given; allowed: exactly one"),
    ({"strength": {"cohesion_pa": 1, "friction_angle_deg": 30}, "soil_type": "moist_clay"},
     "keys ['soil_type', 'strength'] given"),
    ({"soil_type": "peat"}, "calibration.target.soil_type: value 'peat' is not allowed; allowed: one of"),
    ({"lab_triaxial": {"sigma3_pa": [1e4, 2e4, 4e4], "sigma1_pa": [3e4, 5e4]}}, "one sigma1 per sigma3"),
    ({"lab_triaxial": {"sigma3_pa": [1e4, 2e4], "sigma1_pa": [3e4, 1.5e4]}}, "each above its sigma3"),
    ({"strength": {"cohesion_pa": 1, "friction_angle_deg": 90}}, "friction_angle_deg: value 90"),
])
def test_bad_calibration_targets(raw, target, message):
    raw["calibration"]["target"] = target
    with pytest.raises(ConfigError, match=message.replace("[", r"\[").replace("]", r"\]")):
        validate_config(raw)


def test_initial_friction_must_lie_inside_the_search_bounds(raw):
    # without a start, the loop starts at the contact's friction
    del raw["calibration"]["start"]
    raw["calibration"]["friction_max"] = 0.2
    with pytest.raises(ConfigError, match=r"contact\.friction: value 0\.3 lies outside"):
        validate_config(raw)


def test_the_liggghts_loops_start_coefficient_is_given_and_inside_its_bounds(raw):
    soil = raw["liggghts_soil"]
    soil["calibrate_phi_with"] = "rolling_friction"
    soil.pop("rolling_friction", None)
    with pytest.raises(ConfigError, match=r"liggghts_soil\.rolling_friction: missing; "
                                          r"liggghts_soil\.calibrate_phi_with is 'rolling_friction'"):
        validate_config(raw)
    soil["rolling_friction"], soil["rolling_friction_max"] = 0.9, 0.8
    with pytest.raises(ConfigError, match=r"liggghts_soil\.rolling_friction: value 0\.9 lies "
                                          r"outside liggghts_soil\.rolling_friction_min/max"):
        validate_config(raw)
    soil["calibrate_phi_with"] = "rolling"
    with pytest.raises(ConfigError, match=r"liggghts_soil\.calibrate_phi_with: value 'rolling'.*"
                                          r"friction.*rolling_friction"):
        validate_config(raw)


def test_a_liggghts_loop_stepping_the_compaction_keeps_it_inside_its_bounds(raw):
    soil = raw["liggghts_soil"]
    soil["calibrate_c_with"], soil["compaction_stress_pa"] = "compaction_stress_pa", 50000
    # the default factors (1e-3 to 100) would press at 50 Pa to 5 MPa
    soil["cohesion_scale_min"], soil["cohesion_scale_max"] = 0.001, 100
    with pytest.raises(ConfigError) as caught:
        validate_config(raw)
    assert re.search(r"liggghts_soil\.cohesion_scale_min: value 0\.001 would press at 50 Pa.*"
                     r"allowed: >= 0\.002\b", str(caught.value))
    assert re.search(r"liggghts_soil\.cohesion_scale_max: value 100 would press at 5e\+06 Pa.*"
                     r"allowed: <= 20\b", str(caught.value))
    soil["cohesion_scale_min"], soil["cohesion_scale_max"] = 0.5, 2.0
    assert validate_config(raw)["liggghts_soil"]["calibrate_c_with"] == "compaction_stress_pa"
    soil["calibrate_c_with"] = "compaction"
    with pytest.raises(ConfigError, match=r"liggghts_soil\.calibrate_c_with: value 'compaction'.*"
                                          r"plasticity_depth.*compaction_stress_pa"):
        validate_config(raw)


@pytest.mark.parametrize("path", ["tools/sweep.stl\nrun 1", "../secret.stl", "/etc/tool.stl",
                                  "tool.exe", "a b.stl", "x/.hidden/y.step"])
def test_cad_file_path_is_refused_unless_plain(raw, path):
    raw["tool"]["cad"] = {"file": path}
    with pytest.raises(ConfigError, match=r"tool\.cad\.file: value"):
        validate_config(raw)


def test_cad_file_path_and_defaults(raw, tmp_path, monkeypatch):
    import dempipe.config

    raw["tool"]["cad"] = {"file": "tools/my_sweep.v2.STEP"}
    monkeypatch.setattr(dempipe.config, "REPOSITORY", tmp_path)
    with pytest.raises(ConfigError, match=r"tool\.cad\.file: value 'tools/my_sweep\.v2\.STEP' is "
                                          r"not a file in the repository"):
        validate_config(raw)
    (tmp_path / "tools").mkdir()
    (tmp_path / "tools" / "my_sweep.v2.STEP").write_text("ISO-10303-21;\n")
    cad = validate_config(raw)["tool"]["cad"]
    assert cad == {"file": "tools/my_sweep.v2.STEP", "scale": 1.0, "rotate_deg": [0, 0, 0],
                   "translate_m": [0, 0, 0], "reorient": False}


@pytest.mark.parametrize("sweep, message", [
    ({"tool.geometry.wing_span_m": [0.2, 1.5]},
     r"study\.sweep\.tool\.geometry\.wing_span_m\[1\] = 1\.5: tool\.geometry\.wing_span_m: value 1\.5 "
     r"is not less than bin\.width_m"),
    ({"soil.bulk_density_kg_m3": [1850, 200]},
     r"study\.sweep\.soil\.bulk_density_kg_m3\[1\] = 200: soil\.bulk_density_kg_m3: value 200 is not "
     r"allowed; allowed: a number in \[500, 3000\]"),
    ({"contact.tool_friction": [0.3, 0.3]}, r"tool_friction: value \[0\.3, 0\.3\].*distinct items"),
    ({"contact.friction": [0.2, 0.4]},
     r"study\.sweep: unknown key\(s\) 'contact\.friction'; allowed keys: contact\.tool_friction"),
    ({"contact.tool_friction": []}, r"tool_friction: value \[\] is not allowed"),
    # each value passes alone; together they make wings that overlap behind the tip
    ({"tool.geometry.wing_span_m": [0.05], "tool.geometry.wing_chord_m": [0.05]},
     r"study\.rake_deg: value 5, wing_span_m 0\.05, wing_chord_m 0\.05 makes no sweep"),
])
def test_bad_sweeps_name_the_swept_key_and_value(raw, sweep, message):
    raw["study"]["sweep"] = sweep
    with pytest.raises(ConfigError, match=message):
        validate_config(raw)


def test_a_cad_tool_has_no_geometry_to_sweep(raw):
    raw["tool"]["cad"] = {"file": "meshes/examples/sweep.step"}
    raw["study"]["sweep"] = {"tool.geometry.wing_span_m": [0.2, 0.3]}
    with pytest.raises(ConfigError, match=r"study\.sweep\.tool\.geometry\.wing_span_m: a CAD tool"):
        validate_config(raw)


@pytest.mark.parametrize("section, changes, message", [
    # hooke/hysteresis unloads at Kn and loads at Ks: LIGGGHTS divides by Kn - Ks
    ("contact", {"shear_stiffness_n_m": 1.0e6},
     r"contact\.shear_stiffness_n_m: value 1000000\.0 is not below contact\.normal_stiffness_n_m"),
    # the damping ratio of Kn is sqrt(Kn/Ks) = 4 times that of Ks: 0.3 of Kn is overdamped there
    ("contact", {"shear_stiffness_n_m": 6.25e4, "viscous_damping_normal": 0.3},
     r"contact\.viscous_damping_normal: value 0\.3 is overdamped for the LIGGGHTS soil \(Kn/Ks = 16\); allowed: < 0\.25"),
    ("liggghts_soil", {"adhesion_stiffness_ratio": 2.0},
     r"liggghts_soil\.adhesion_stiffness_ratio: value 2\.0 is not allowed; allowed: a number in \(0, 1\]"),
    ("liggghts_soil", {"plasticity_depth": 0},
     r"liggghts_soil\.plasticity_depth: value 0 is not allowed"),
    ("liggghts_soil", {"friction": 3.0}, r"liggghts_soil\.friction: value 3\.0 is not allowed"),
    # the Debian binary's rolling models with hooke/hysteresis and tangential history
    ("liggghts_soil", {"rolling_model": "epsd2"},
     r"liggghts_soil\.rolling_model: value 'epsd2' is not allowed; allowed: one of 'cdt', 'epsd'"),
    ("liggghts_soil", {"rolling_friction": -0.1},
     r"liggghts_soil\.rolling_friction: value -0\.1 is not allowed"),
    # the cell's paths are the deck's own vocabulary, never a line of it
    ("liggghts_soil", {"cell_compaction": "uniaxial"},
     r"liggghts_soil\.cell_compaction: value 'uniaxial' is not allowed; allowed: one of 'isotropic', 'plate'"),
    ("liggghts_soil", {"cell_loading_axis": "y"},
     r"liggghts_soil\.cell_loading_axis: value 'y' is not allowed; allowed: one of 'z', 'x'"),
])
def test_liggghts_soil_the_engine_would_refuse_fails_at_validation(raw, section, changes, message):
    raw[section].update(changes)
    with pytest.raises(ConfigError, match=message):
        validate_config(raw)


def test_a_size_study_of_the_liggghts_box_needs_the_box_calibration(raw):
    raw["liggghts_soil"]["calibration_test"] = "triaxial"
    raw["size_study"] = {"particle_factors": [1, 2], "tests": ["yade_triaxial", "liggghts_shear_box"]}
    with pytest.raises(ConfigError, match=r"size_study\.tests: value 'liggghts_shear_box' is not the "
                                          r"LIGGGHTS calibration's test \(liggghts_soil\.calibration_test = 'triaxial'\)"):
        validate_config(raw)
    raw["size_study"]["tests"] = ["yade_triaxial"]
    validate_config(raw)
    # by default the study takes each engine's calibration test, here the cell, and the YADE box
    del raw["size_study"]["tests"]
    cfg = validate_config(raw)
    assert [test for test in TESTS if particle_counts(cfg, test)] == [
        "yade_triaxial", "yade_shear_box", "liggghts_triaxial"]


def test_the_config_reference_in_docs_is_current():
    from dempipe.config_reference import reference
    from dempipe.config import load_schema

    assert (ROOT / "docs" / "config.md").read_text() == reference(load_schema()), (
        "docs/config.md is stale: .venv/bin/python -m dempipe.config_reference > docs/config.md")


@pytest.mark.parametrize("names", [("quick", "convergence_quick"), ("paper", "convergence"),
                                   ("paper", "size_study")])
def test_the_studies_of_a_case_run_on_its_calibrations(names):
    # each measures the case's spheres, step or specimens, not another soil: a drifted key
    # would calibrate a second soil for it, and its numbers would not be the case's
    plans = [keyed_plan(load_config(ROOT / "config" / f"{name}.yaml"), out="r")
             for name in names]
    for engine in ("yade", "liggghts"):
        assert plans[0].calibration_key(engine) == plans[1].calibration_key(engine)


@pytest.mark.parametrize("name", ["convergence", "convergence_quick"])
def test_the_convergence_configs_step_at_the_automatic_step_and_half_of_it(name):
    config = load_config(ROOT / "config" / f"{name}.yaml")
    steps = config["study"]["sweep"]["fill.timestep_s"]
    automatic = contact.liggghts_timestep(config["particles"], config["contact"],
                                          config["fill"]["timestep_safety"])
    assert steps == pytest.approx([automatic, automatic / 2], rel=1e-6)
    assert config["study"]["sweep"]["particles.radius_scale"] == [1.0, 0.75, 0.5]
