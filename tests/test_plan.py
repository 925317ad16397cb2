"""The workflow's plan, without Snakemake: which runs a config makes and where their files go."""

from __future__ import annotations

import copy
import re

import pytest

from calibration import liggghts_triaxial, triaxial
from calibration.first_round import keyed_plan
from dempipe.config import validate_config
from dempipe.plan import CALIBRATION_TEMPLATES, ENGINES, FIGURE, PROVENANCE, Plan, prefixed


@pytest.fixture
def quick_raw(quick) -> dict:
    return copy.deepcopy(quick)


def plan_of(raw: dict) -> Plan:
    return keyed_plan(validate_config(raw), out="results/x")


def test_the_grid_and_the_validation_pass(quick):
    plan = keyed_plan(quick, out="results/quick")
    study = quick["study"]
    grid = len(study["rake_deg"]) * len(study["speed_m_s"]) * len(study["depth_m"])
    assert len(plan.conditions) in (grid, grid + 1)
    assert plan.validation in plan.conditions
    # Fig. 12's passes are passes the study makes, at its deepest grid depth
    assert set(plan.speed_series.values()) <= set(plan.conditions)
    assert {plan.conditions[c]["depth_m"] for c in plan.speed_series.values()} == {max(study["depth_m"])}


def test_every_pass_has_its_mesh_and_its_bed(quick_raw):
    quick_raw["study"]["replicates"] = 3
    plan = plan_of(quick_raw)
    beds = {plan.bed_dir(bed) for bed in plan.beds}
    for condition in plan.conditions:
        assert plan.pass_mesh(condition) in plan.meshes
        for replicate in plan.replicates:
            assert plan.pass_bed(condition, replicate) in beds
    assert len(plan.beds) == 3 and len(plan.bed_packings) == 3
    assert plan.tool_mesh in plan.meshes


def test_the_validation_pass_runs_on_its_own_count_of_beds(quick_raw):
    quick_raw["study"].update(replicates=2, validation={"rake_deg": 15, "speed_m_s": 3.6,
                                                        "depth_m": 0.12, "replicates": 4})
    plan = plan_of(quick_raw)
    assert plan.validation == "rake_deg~15/speed_m_s~3.6/depth_m~0.12"
    runs = {}
    for condition, replicate in plan.passes:
        runs.setdefault(condition, []).append(replicate)
    assert runs.pop(plan.validation) == ["seed~1", "seed~2", "seed~3", "seed~4"]
    # the grid stays on its two beds; the validation's extra two are settled for it alone
    assert all(replicates == ["seed~1", "seed~2"] for replicates in runs.values())
    assert sorted(plan.beds) == ["seed~1", "seed~2", "seed~3", "seed~4"]
    assert plan.pass_bed(plan.validation, "seed~4") == plan.bed_dir("seed~4")
    provenance = [k for k in plan.provenance_records({"yade": [], "liggghts": []})
                  if k.startswith("pass ")]
    assert len(provenance) == 4 + 2 * len(runs)


def test_the_setups_of_a_pass_and_its_bed_carry_the_swept_sphere_size(quick_raw):
    quick_raw["study"]["sweep"] = {"particles.radius_scale": [1.0, 0.5]}
    plan = plan_of(quick_raw)
    radius = quick_raw["particles"]["radius_max_m"]
    for name, condition in plan.conditions.items():
        scale = condition["radius_scale"]
        setup = plan.pass_setup(name)
        assert setup["particles"]["radius_max_m"] == pytest.approx(radius * scale)
        # the tool starts one largest radius clear of the spheres, the pass ends two short of
        # the far wall, in the spheres of that pass (contact.scaled_spheres scales the radii)
        assert setup["gap"] == pytest.approx(radius * scale) == setup["end_clearance"] / 2
        assert (setup["depth"], setup["speed"]) == (condition["depth_m"], condition["speed_m_s"])
    radii = sorted({plan.bed_setup(bed)["particles"]["radius_max_m"] for bed in plan.beds})
    assert radii == pytest.approx([radius / 2, radius])


def test_a_specimen_setup_is_its_own_size_and_stress(quick_raw):
    quick_raw["size_study"] = {"particle_factors": [1, 2]}
    plan = plan_of(quick_raw)
    for engine, section, key in (("yade", "triaxial", "pressure"),
                                 ("liggghts", "shear_box", "normal_stress")):
        for name, info in plan.specimen_info[engine].items():
            setup = plan.specimen_setup(engine, name)
            assert setup[section]["specimen_particles"] == info["particles"]
            assert setup[key] == info["stress"]
        sizes = {plan.specimen_setup(engine, n)[section]["specimen_particles"]
                 for n in plan.specimen_info[engine]}
        assert len(sizes) == 2
    for run, info in plan.box_runs.items():
        assert plan.box_setup(run)["normal_stress"] == info["stress"]
        assert plan.box_setup(run)["shear_box"]["specimen_particles"] == info["particles"]


def test_a_sweep_multiplies_only_what_it_changes(quick_raw):
    quick_raw["study"]["sweep"] = {"tool.geometry.wing_span_m": [0.2, 0.3],
                                   "contact.tool_friction": [0.3, 0.6],
                                   "soil.bulk_density_kg_m3": [1800, 1850]}
    plan = plan_of(quick_raw)
    rakes = quick_raw["study"]["rake_deg"]
    assert len(plan.conditions) == 4 * 8
    # a mesh per rake and span, plus the config's own tool at the first span
    assert len(plan.meshes) == len(rakes) * 2 + (quick_raw["tool"]["geometry"]["rake_deg"] not in rakes)
    assert {bed["config"]["soil"]["bulk_density_kg_m3"] for bed in plan.beds.values()} == {1800, 1850}
    assert len(plan.beds) == 2
    assert "fig15_draft_sweep" in plan.figures
    # a pass's config carries its swept values
    name = next(c for c in plan.conditions if "tool_friction~0.6" in c and "wing_span_m~0.3" in c)
    config = plan.pass_config(name)
    assert config["contact"]["tool_friction"] == 0.6 and config["tool"]["geometry"]["wing_span_m"] == 0.3


def test_a_cad_tool_is_the_only_mesh(quick_raw):
    # the plan does not open the file (validation checks that it exists)
    quick_raw["tool"]["cad"] = {"file": "cad/tool.stl", "scale": 1.0}
    plan = keyed_plan(quick_raw, out="results/x")
    assert plan.meshes == [plan.tool_mesh] and plan.tool_mesh.endswith("meshes/cad/tool.stl")
    assert {plan.pass_mesh(c) for c in plan.conditions} == {plan.tool_mesh}
    assert plan.tool_title == "tool from tool.stl"


def test_specimens_are_every_stress_at_every_seed(quick):
    plan = keyed_plan(quick, out="results/quick")
    per_stress = quick["calibration"]["specimens_per_stress"]
    stresses = {"yade": quick["triaxial"]["confining_pressures_pa"],
                "liggghts": quick["shear_box"]["normal_stresses_pa"]}
    for engine, values in stresses.items():
        runs = plan.specimens[engine]
        assert len(runs) == len(values) * per_stress
        assert sorted({info["stress"] for info in runs.values()}) == sorted(values)
        files = plan.specimen_files(engine, 2, "x.txt")
        assert all(path.startswith(plan.calibration_dir(engine) + "/iter2/") for path in files.values())
    assert set(plan.first_specimen.values()) <= set(plan.specimens["yade"]) | set(plan.specimens["liggghts"])
    assert plan.previous_fits("yade", 2) == [plan.iteration_dir("yade", n) + "/fit.json" for n in (0, 1)]


def test_the_liggghts_triaxial_check_tests_the_calibrated_soil_and_changes_no_calibration(quick_raw):
    base = plan_of(copy.deepcopy(quick_raw))
    more = copy.deepcopy(quick_raw)
    more["liggghts_triaxial"] = {"specimens_per_stress": 5}
    more = plan_of(more)
    pressures = quick_raw["triaxial"]["confining_pressures_pa"]
    assert len(base.liggghts_triaxial_runs) == 3 * len(pressures)  # three seeds unless given
    assert len(more.liggghts_triaxial_runs) == 5 * len(pressures)
    assert sorted({r["stress"] for r in more.liggghts_triaxial_runs.values()}) == sorted(pressures)
    # a check: more of it calibrates nothing anew, and it runs on the calibrated soil
    assert all(more.calibration_key(e) == base.calibration_key(e) for e in ("yade", "liggghts"))
    run = next(iter(base.liggghts_triaxial_runs))
    assert base.liggghts_triaxial_setup(run)["triaxial"] == base.cfg["triaxial"]
    assert f"results/x/liggghts_triaxial/{run}/provenance.json" in base.provenance_records(
        {"yade": [], "liggghts": []}).values()


def test_a_liggghts_soil_calibrated_in_the_cell_runs_cells_keyed_by_the_triaxial_section(quick_raw):
    box = plan_of(copy.deepcopy(quick_raw))
    cell_raw = copy.deepcopy(quick_raw)
    cell_raw["liggghts_soil"]["calibration_test"] = "triaxial"
    cell = plan_of(cell_raw)
    assert box.calibration_tests["liggghts"] == "liggghts_shear_box"
    assert cell.calibration_tests == {"yade": "yade_triaxial", "liggghts": "liggghts_triaxial"}
    assert cell.calibration_kind("liggghts") == "triaxial"
    # the cell's specimens: the triaxial pressures at the calibration's seeds
    pressures = quick_raw["triaxial"]["confining_pressures_pa"]
    per_stress = quick_raw["calibration"]["specimens_per_stress"]
    assert sorted({i["stress"] for i in cell.specimens["liggghts"].values()}) == sorted(pressures)
    assert len(cell.specimens["liggghts"]) == per_stress * len(pressures)
    name = next(iter(cell.specimens["liggghts"]))
    assert name.startswith("sigma3_pa~")
    setup = cell.specimen_setup("liggghts", name)
    assert setup["triaxial"] == cell.cfg["triaxial"] and setup["pressure"] in pressures
    # another calibration, keyed by the cell's section and no longer by the box's; YADE's is the same
    assert cell.calibration_key("liggghts") != box.calibration_key("liggghts")
    assert cell.calibration_key("yade") == box.calibration_key("yade")
    for section, key, value, moves in (("shear_box", "shear_velocity_m_s", 0.01, False),
                                       ("triaxial", "strain_rate_1_s", 0.01, True)):
        changed = copy.deepcopy(cell_raw)
        changed[section][key] = value
        assert (plan_of(changed).calibration_key("liggghts") != cell.calibration_key("liggghts")) == moves
    # the check then runs on seeds the calibration did not use
    check_seeds = {r["seed"] for r in cell.liggghts_triaxial_runs.values()}
    calibration_seeds = {i["seed"] for i in cell.specimens["liggghts"].values()}
    assert check_seeds and not check_seeds & calibration_seeds
    assert {r["seed"] for r in box.liggghts_triaxial_runs.values()} == calibration_seeds
    # its runs' provenance is calibration, the check's is not
    records = cell.provenance_records({"yade": [], "liggghts": [cell.iteration_dir("liggghts", 0) + "/fit.json"]})
    assert f"liggghts triaxial iter0 {name}" in records


def test_the_liggghts_cell_can_be_larger_than_yades_specimen_and_keys_only_its_calibration(quick_raw):
    quick_raw["liggghts_soil"]["calibration_test"] = "triaxial"
    quick_raw["size_study"] = {"particle_factors": [1, 2], "tests": ["yade_triaxial", "liggghts_triaxial"]}
    same = plan_of(copy.deepcopy(quick_raw))
    yade = quick_raw["triaxial"]["specimen_particles"]
    quick_raw["triaxial"]["liggghts_specimen_particles"] = 3 * yade
    plan = plan_of(quick_raw)
    # the cells, the calibration's and the check's, are the LIGGGHTS count; YADE's are its own
    assert {i["particles"] for i in plan.specimens["liggghts"].values()} == {3 * yade}
    assert {i["particles"] for i in plan.specimens["yade"].values()} == {yade}
    name = next(iter(plan.specimens["liggghts"]))
    assert plan.specimen_setup("liggghts", name)["triaxial"]["specimen_particles"] == 3 * yade
    check = next(iter(plan.liggghts_triaxial_runs))
    assert plan.liggghts_triaxial_setup(check)["triaxial"]["specimen_particles"] == 3 * yade
    # the size study doubles each test's own specimen, and its 1x cells are the calibration's
    assert sorted(plan.size_specimens["liggghts_triaxial"]) == [3 * yade, 6 * yade]
    assert sorted(plan.size_specimens["yade_triaxial"]) == [yade, 2 * yade]
    assert set(plan.size_specimens["liggghts_triaxial"][3 * yade]) == set(plan.specimens["liggghts"])
    assert plan.size_factor("liggghts_triaxial", 6 * yade) == 2
    # another LIGGGHTS calibration; the YADE one is untouched
    assert plan.calibration_key("liggghts") != same.calibration_key("liggghts")
    assert plan.calibration_key("yade") == same.calibration_key("yade")


def test_the_liggghts_cell_can_take_its_own_time_step_and_keys_only_its_calibration(quick_raw):
    quick_raw["liggghts_soil"]["calibration_test"] = "triaxial"
    same = plan_of(copy.deepcopy(quick_raw))
    quick_raw["triaxial"]["liggghts_timestep_safety"] = 0.14
    plan = plan_of(quick_raw)
    name = next(iter(plan.specimens["liggghts"]))
    assert plan.specimen_setup("liggghts", name)["triaxial"]["liggghts_timestep_safety"] == 0.14
    assert plan.calibration_key("liggghts") != same.calibration_key("liggghts")
    assert plan.calibration_key("yade") == same.calibration_key("yade")


@pytest.mark.parametrize("engine, other", [("yade", "liggghts"), ("liggghts", "yade")])
def test_each_calibration_can_take_its_own_specimens_at_each_pressure_and_keys_only_them(
        quick_raw, engine, other):
    quick_raw["liggghts_soil"]["calibration_test"] = "triaxial"
    quick_raw["size_study"] = {"particle_factors": [1, 2], "tests": ["yade_triaxial"]}
    same = plan_of(copy.deepcopy(quick_raw))
    shared = quick_raw["calibration"]["specimens_per_stress"]
    pressures = quick_raw["triaxial"]["confining_pressures_pa"]
    counts = [shared + 2, shared + 4, shared][:len(pressures)]
    quick_raw["calibration"][f"{engine}_specimens_per_stress"] = counts
    plan = plan_of(quick_raw)
    for pressure, count in zip(pressures, counts):
        seeds = [i["seed"] for i in plan.specimens[engine].values() if i["stress"] == pressure]
        assert seeds == list(range(quick_raw["seed"], quick_raw["seed"] + count))
    assert plan.specimens[other] == same.specimens[other]
    assert plan.size_specimens == same.size_specimens
    # the LIGGGHTS check takes the seeds after the calibration's largest count, its own count
    check_seeds = sorted({i["seed"] for i in plan.liggghts_triaxial_runs.values()})
    first = quick_raw["seed"] + (max(counts) if engine == "liggghts" else shared)
    assert check_seeds == list(range(first, first + quick_raw["liggghts_triaxial"]["specimens_per_stress"]))
    assert plan.calibration_key(engine) != same.calibration_key(engine)
    assert plan.calibration_key(other) == same.calibration_key(other)


def test_the_size_study_shares_the_calibrations_own_size(quick_raw):
    assert keyed_plan(validate_config(copy.deepcopy(quick_raw)), out="r").size_fits == []
    quick_raw["size_study"] = {"particle_factors": [0.5, 1, 2]}
    quick_raw["shear_box"]["max_inertial_number"] = 0.02  # its half box: 1.1e-2
    plan = plan_of(quick_raw)
    own = quick_raw["triaxial"]["specimen_particles"]
    # the factor-1 triaxial runs are the calibration's iteration 0, not a second set
    assert set(plan.size_specimens["yade_triaxial"][own]) == set(plan.specimens["yade"])
    assert len(plan.size_fits) == 3 * 3
    runs = plan.size_runs("yade_shear_box", 2 * quick_raw["shear_box"]["specimen_particles"])
    assert all(path.startswith("results/x/shear_box/start/particles~") for *_, path in runs)
    # each run's provenance record (its engine time) lies beside its result
    provenance = plan.size_run_provenance("yade_shear_box", 2 * quick_raw["shear_box"]["specimen_particles"])
    assert [p.rsplit("/", 1)[0] for p in provenance] == [path.rsplit("/", 1)[0] for *_, path in runs]
    assert all(p.endswith("/provenance.json") for p in provenance)
    starts = {name.removeprefix("start/") for name in plan.box_runs if name.startswith("start/")}
    assert starts == {name for runs in plan.size_specimens["yade_shear_box"].values() for name in runs}
    assert plan.box_micro("start/sigma_n_pa~1000/seed~1") == plan.iteration_dir("yade", 0) + "/micro.json"
    assert plan.box_micro("sigma_n_pa~1000/seed~1") == plan.material("yade")
    assert "size_study" in plan.figures and set(plan.size_study_outputs) <= set(plan.report_inputs())


def test_a_size_study_runs_only_the_tests_it_names(quick_raw):
    quick_raw["size_study"] = {"particle_factors": [0.5, 1, 2], "tests": ["liggghts_shear_box"]}
    quick_raw["shear_box"]["max_inertial_number"] = 0.02  # its half box: 1.1e-2
    plan = plan_of(quick_raw)
    assert [fit.split("/")[-3] for fit in plan.size_fits] == ["liggghts_shear_box"] * 3
    # no YADE box on the starting soil, and no triaxial beyond the calibration's own
    assert not [name for name in plan.box_runs if name.startswith("start/")]
    assert set(plan.specimen_info["yade"]) == set(plan.specimens["yade"])
    assert len(plan.specimen_info["liggghts"]) == 3 * len(plan.specimens["liggghts"])


def test_summary_inputs_name_every_run_and_figure_once(quick):
    plan = keyed_plan(quick, out="results/quick")
    fits = {"yade": ["results/quick/calibration/yade/iter0/fit.json",
                     "results/quick/calibration/yade/iter1/fit.json"],
            "liggghts": ["results/quick/calibration/liggghts/iter0/fit.json"]}
    inputs = plan.summary_inputs(fits)
    provenance = prefixed(inputs, PROVENANCE)
    passes = [k for k in provenance if k.startswith("pass ")]
    assert len(passes) == len(plan.passes) == len(plan.conditions) * len(plan.replicates)
    triaxial = [k for k in provenance if k.startswith("yade triaxial ")]
    assert len(triaxial) == 2 * len(plan.specimens["yade"])
    assert prefixed(inputs, FIGURE) == plan.figures == prefixed(plan.report_inputs(), FIGURE)
    # one path per name: nothing planned twice under two names
    assert len(set(inputs.values())) == len(inputs)


def test_wildcard_constraints_match_the_planned_names_only(quick):
    plan = keyed_plan(quick, out="results/quick")
    constraints = plan.wildcard_constraints()
    for wildcard, names in (("condition", plan.conditions), ("replicate", plan.seeds),
                            ("tool", plan.tools), ("soil", plan.beds)):
        for name in names:
            assert re.fullmatch(constraints[wildcard], name), (wildcard, name)
    assert not re.fullmatch(constraints["condition"], "rake_deg~99/speed_m_s~3/depth_m~0.14")
    assert not re.fullmatch(constraints["replicate"], "seed~99")


def test_configs_on_one_soil_share_their_calibrations(quick_raw):
    base = plan_of(copy.deepcopy(quick_raw))
    other_study = copy.deepcopy(quick_raw)
    other_study["study"]["speed_m_s"] = [2.0]
    other_study["bin"]["length_m"] = 1.5
    shared = keyed_plan(validate_config(other_study), out="results/y")
    assert all(shared.calibration_dir(e) == base.calibration_dir(e) for e in ("yade", "liggghts"))
    assert shared.material("liggghts") == base.material("liggghts")
    # the LIGGGHTS calibration runs on the fill's time step; YADE's does not
    stepped = copy.deepcopy(quick_raw)
    stepped["fill"]["timestep_s"] = 2e-5
    stepped = plan_of(stepped)
    assert stepped.calibration_key("yade") == base.calibration_key("yade")
    assert stepped.calibration_key("liggghts") != base.calibration_key("liggghts")
    # where the YADE loop starts is YADE's alone
    started = copy.deepcopy(quick_raw)
    started["calibration"]["start"] = {"friction": 0.3, "strength_scale": 2.0}
    started = plan_of(started)
    assert started.calibration_key("yade") != base.calibration_key("yade")
    assert started.calibration_key("liggghts") == base.calibration_key("liggghts")
    # a limit that only validates the config calibrates nothing differently; the box's speed does
    for section in ("triaxial", "shear_box"):
        checked = copy.deepcopy(quick_raw)
        checked[section]["max_inertial_number"] = 0.05
        assert all(plan_of(checked).calibration_key(e) == base.calibration_key(e)
                   for e in ("yade", "liggghts"))
    slower = copy.deepcopy(quick_raw)
    slower["shear_box"]["shear_velocity_m_s"] = 0.01
    assert plan_of(slower).calibration_key("liggghts") != base.calibration_key("liggghts")
    # the tolerances and specimens are both loops'
    wider = copy.deepcopy(quick_raw)
    wider["calibration"]["specimens_per_stress"] = 4
    assert plan_of(wider).calibration_key("liggghts") != base.calibration_key("liggghts")
    # asking the loop for intervals inside the tolerance is another calibration
    strict = copy.deepcopy(quick_raw)
    strict["calibration"]["converged_when"] = "interval"
    assert all(plan_of(strict).calibration_key(e) != base.calibration_key(e) for e in ("yade", "liggghts"))
    # plane strain is another YADE calibration
    plane = copy.deepcopy(quick_raw)
    plane["triaxial"]["loading"] = "plane_strain"
    plane = plan_of(plane)
    assert plane.calibration_key("yade") != base.calibration_key("yade")
    assert plane.calibration_key("liggghts") == base.calibration_key("liggghts")
    # another target is another calibration
    target = keyed_plan(base.cfg, out="results/x", target={"cohesion_pa": 1.0})
    assert target.calibration_key("yade") != keyed_plan(base.cfg, out="r").calibration_key("yade")


def test_a_calibration_is_keyed_by_its_tests_templates(quick_raw, monkeypatch):
    base = plan_of(copy.deepcopy(quick_raw))
    keys = {engine: base.calibration_key(engine) for engine in ("yade", "liggghts")}
    # another deck for the LIGGGHTS test (the column shares the box's specimen, not its lid)
    monkeypatch.setitem(CALIBRATION_TEMPLATES, "liggghts_shear_box", "liggghts/column.in.j2")
    assert base.calibration_key("liggghts") != keys["liggghts"]
    assert base.calibration_key("yade") == keys["yade"]


def test_a_calibration_is_keyed_by_what_its_first_round_renders(paper_raw, monkeypatch):
    # The Python between the config and a deck: a servo period that moved the cells'
    # consolidation (docs/physics.md) must key a new calibration, not reuse the old one.
    paper = validate_config(copy.deepcopy(paper_raw))
    keys = {engine: keyed_plan(paper, out="r").calibration_key(engine) for engine in ENGINES}
    segment = liggghts_triaxial.SEGMENT_TIME_S
    monkeypatch.setattr(liggghts_triaxial, "SEGMENT_TIME_S", 0.5 * segment)
    halved = keyed_plan(paper, out="r")
    assert halved.calibration_key("liggghts") != keys["liggghts"]
    assert halved.calibration_key("yade") == keys["yade"]
    # a constant the decks do not see (a segment still of 100 steps) keys the same runs
    monkeypatch.setattr(liggghts_triaxial, "SEGMENT_TIME_S", 1.001 * segment)
    assert keyed_plan(paper, out="r").calibration_key("liggghts") == keys["liggghts"]
    # and YADE's scripts: their loading rate
    rate = triaxial.loading_rate
    monkeypatch.setattr(triaxial, "loading_rate", lambda *args: 2.0 * rate(*args))
    faster = keyed_plan(paper, out="r")
    assert faster.calibration_key("yade") != keys["yade"]
    assert faster.calibration_key("liggghts") == keys["liggghts"]


def test_the_yade_box_check_runs_its_own_seeds_at_each_stress_and_keys_no_calibration(quick_raw):
    same = plan_of(copy.deepcopy(quick_raw))
    unstopped = copy.deepcopy(quick_raw)
    del unstopped["shear_box"]["yade_stop_after_drop"]
    quick_raw["shear_box"]["yade_check_specimens_per_stress"] = 3
    plan = plan_of(quick_raw)
    stresses = quick_raw["shear_box"]["normal_stresses_pa"]
    assert sorted((i["stress"], i["seed"]) for i in plan.box_checks.values()) == sorted(
        (s, seed) for s in stresses for seed in (1, 2, 3))
    assert len(same.box_checks) == len(stresses)
    # every box in the fit, the first seed's curves in the figures
    assert set(plan.shear_curves()) == set(plan.box_checks)
    assert list(plan.shear_curves_by_stress().values()) == [
        f"results/x/shear_box/sigma_n_pa~{s:g}/seed~1/shear.csv" for s in stresses]
    assert all(plan.box_micro(name) == plan.material("yade") for name in plan.box_checks)
    # the LIGGGHTS box calibration (the quick config's) and the YADE one keep their keys
    # whatever the check's seeds and whether YADE's box stops past its peak
    for engine in ENGINES:
        assert plan.calibration_key(engine) == same.calibration_key(engine)
        assert plan_of(unstopped).calibration_key(engine) == same.calibration_key(engine)
