"""Template rendering: only numbers and safe names get in, and rendered inputs match golden copies."""

from __future__ import annotations

import math
import os
import re
import shutil

import numpy as np
import pytest

from calibration.liggghts_triaxial import liggghts_triaxial_context
from calibration.materials import initial_micro, yade_material
from calibration.shear_box import liggghts_shear_box_context, shear_box_context
from calibration.triaxial import triaxial_context
from dempipe.render import (TEMPLATE_DIR, RenderError, render, render_to, template_sources,
                            templates_sha256)
from dempipe.contact import liggghts_timestep
from dempipe.soil_model import liggghts_material, liggghts_seeds, timestep
from dempipe.specimen_size import shear_box_geometry
from soil_bin.contexts import corrected_density, densify_context, fill_context, pass_context
from tests.conftest import ROOT

GOLDEN = ROOT / "tests" / "golden"

# Every command the fill deck may use; a line outside this vocabulary means a template or a
# value added something nobody reviewed.
LIGGGHTS_COMMANDS = {
    "atom_style", "atom_modify", "boundary", "newton", "communicate", "units", "processors",
    "region", "create_box", "neighbor", "neigh_modify", "fix", "pair_style", "pair_coeff",
    "timestep", "variable", "thermo_style", "thermo", "thermo_modify", "label", "run", "if",
    "next", "jump", "unfix", "dump", "undump", "write_restart", "print", "delete_atoms",
}


def soil(config):
    """The LIGGGHTS soil the calibration starts from."""
    return liggghts_material(config["contact"], config["liggghts_soil"],
                             initial_micro(config["liggghts_soil"]))


def fill_deck(config):
    return render("liggghts/fill.in.j2", fill_context(
        config["seed"], config["particles"], config["contact"], soil(config), config["soil"],
        config["bin"], config["fill"]))


def liggghts_shear_box_deck(config, stress=10000.0):
    return render("liggghts/shear_box.in.j2", liggghts_shear_box_context(
        config["seed"], config["particles"], config["contact"], soil(config), config["shear_box"],
        config["fill"], stress))


def liggghts_triaxial_deck(config, pressure=10000.0):
    return render("liggghts/triaxial.in.j2", liggghts_triaxial_context(
        config["seed"], config["particles"], config["contact"], soil(config),
        config["triaxial"], config["fill"], pressure))


def material(config):
    return yade_material(config["particles"], config["contact"], config["bond"],
                         initial_micro(config["contact"]))


def triaxial_script(config, pressure):
    return render("yade/triaxial.py.j2", triaxial_context(
        config["seed"], config["particles"], material(config), config["triaxial"], pressure))


def shear_box_script(config, stress):
    return render("yade/shear_box.py.j2", shear_box_context(
        config["seed"], config["particles"], material(config), config["shear_box"],
        config["triaxial"], stress))


def check_golden(name, text):
    """Compare with tests/golden/<name>; UPDATE_GOLDEN=1 rewrites it after a reviewed change."""
    path = GOLDEN / name
    if os.environ.get("UPDATE_GOLDEN") == "1":
        path.write_text(text)
    assert text == path.read_text(), f"{name} differs from its golden copy (diff to review)"


def test_fill_deck_matches_golden(quick):
    check_golden("fill_quick.in", fill_deck(quick))


def test_triaxial_script_matches_golden(quick):
    check_golden("triaxial_quick.py", triaxial_script(quick, 10000.0))


@pytest.mark.parametrize("mode", ["constant", "equal_inertial_number"])
def test_the_rendered_strain_rates_hold_the_inertial_number_their_mode_asks(quick, mode):
    """Read back from the scripts: equal_inertial_number gives every pressure the lowest
    one's inertial number (and its rate); constant lets it fall as sqrt(1/sigma3)."""
    triaxial = {**quick["triaxial"], "rate_with_pressure": mode,
                "confining_pressures_pa": [1000.0, 4000.0, 10000.0]}
    config = {**quick, "triaxial": triaxial}
    rates = {p: float(re.search(r"^STRAIN_RATE = (\S+)$", triaxial_script(config, p), re.M)[1])
             for p in triaxial["confining_pressures_pa"]}
    inertial = {p: rate / math.sqrt(p) for p, rate in rates.items()}  # up to d sqrt(rho)
    assert rates[1000.0] == pytest.approx(triaxial["strain_rate_1_s"])
    if mode == "constant":
        assert inertial[10000.0] == pytest.approx(inertial[1000.0] / math.sqrt(10))
    else:
        assert all(value == pytest.approx(inertial[1000.0]) for value in inertial.values())


@pytest.mark.parametrize("mode", ["constant", "equal_inertial_number"])
def test_both_boxes_shear_at_the_speeds_their_mode_asks_over_the_same_travel(quick, mode):
    """Read back from both engines' box inputs: the frame's speed at each stress holds the
    lowest stress's inertial number under equal_inertial_number, and the LIGGGHTS box runs
    as many fewer steps as it goes faster, so every stress shears to the same displacement."""
    stresses = [1000.0, 4000.0, 10000.0]
    config = {**quick, "shear_box": {**quick["shear_box"], "speed_with_stress": mode,
                                     "normal_stresses_pa": stresses}}
    speeds, travels = {}, set()
    for stress in stresses:
        deck = liggghts_shear_box_deck(config, stress)
        speed = float(re.search(r"move/mesh mesh upper linear (\S+) 0\.0 0\.0", deck)[1])
        assert f"VELOCITY = {speed!r}" in shear_box_script(config, stress)
        steps = int(re.search(r"DEMPIPE shear_steps (\d+)", deck)[1])
        dt = float(re.search(r"^timestep\s+(\S+)", deck, re.M)[1])
        travels.add(round(speed * steps * dt, 4))
        speeds[stress] = speed
    assert speeds[1000.0] == config["shear_box"]["shear_velocity_m_s"]
    inertial = {stress: speed / math.sqrt(stress) for stress, speed in speeds.items()}
    expected = [1.0, 0.5, 1 / math.sqrt(10)] if mode == "constant" else [1.0, 1.0, 1.0]
    assert [inertial[s] / inertial[1000.0] for s in stresses] == pytest.approx(expected)
    assert len(travels) == 1


def test_shear_box_script_matches_golden(quick):
    check_golden("shear_box_quick.py", shear_box_script(quick, 10000.0))


def pass_deck(config):
    return render("liggghts/pass.in.j2", pass_context(
        config["particles"], config["contact"], soil(config), config["bin"], config["fill"], speed=3.0,
        front_start=-0.04, travel=1.1, output_interval_s=1e-3, vtk_interval_s=0.05))


def densify_deck(config):
    return render("liggghts/densify.in.j2", densify_context(
        config["particles"], config["contact"], soil(config), config["bin"], config["fill"],
        solid_density=3206.0))


def test_densify_deck_sets_the_corrected_density(quick):
    assert "set             type 1 density 3206.0" in densify_deck(quick)
    assert corrected_density(3080.0, 1777.2, 1850.0) == pytest.approx(3080.0 * 1850.0 / 1777.2)


def test_pass_deck_matches_golden(quick):
    check_golden("pass_quick.in", pass_deck(quick))


def test_liggghts_shear_box_deck_matches_golden(quick):
    check_golden("shear_box_quick.in", liggghts_shear_box_deck(quick))


def test_liggghts_triaxial_deck_matches_golden(quick):
    check_golden("triaxial_quick.in", liggghts_triaxial_deck(quick))


@pytest.mark.parametrize("pressure", [10000.0, 40000.0])
def test_liggghts_triaxial_cell_loads_to_the_end_strain_at_the_yade_cells_rate(quick, pressure):
    context = liggghts_triaxial_context(quick["seed"], quick["particles"], quick["contact"],
                                        soil(quick), quick["triaxial"], quick["fill"], pressure)
    yade = triaxial_context(quick["seed"], quick["particles"], material(quick), quick["triaxial"],
                            pressure)
    assert context["strain_rate"] == pytest.approx(yade["strain_rate"])
    # each segment shortens the cell by rate x segment time of its length then
    left = (1.0 - context["strain_rate"] * context["segment_time"]) ** context["loading_segments"]
    assert 1.0 - left == pytest.approx(quick["triaxial"]["max_axial_strain"], rel=0.01)
    assert 1.0 - left >= quick["triaxial"]["max_axial_strain"]
    # the stress is read where a segment ends, and only there is it current
    assert context["record_every"] % context["segment_steps"] == 0
    # compacted at the bed's stress unless the test's own is higher
    assert context["compact"] == int(quick["liggghts_soil"]["compaction_stress_pa"] > pressure)


@pytest.mark.parametrize("pressure", [1000.0, 40000.0])
def test_a_plate_pressed_cell_presses_z_alone_and_loads_across_it(quick, pressure):
    soil_cfg = {**quick["liggghts_soil"], "cell_compaction": "plate", "cell_loading_axis": "x"}
    model = liggghts_material(quick["contact"], soil_cfg, initial_micro(soil_cfg))
    context = liggghts_triaxial_context(quick["seed"], quick["particles"], quick["contact"],
                                        model, quick["triaxial"], quick["fill"], pressure)
    deck = render("liggghts/triaxial.in.j2", context)
    rate = -context["strain_rate"]
    # loaded along x, the other two held at sigma3
    assert "variable        sigma1 equal c_stress[1]\n" in deck
    assert "variable        sigma3 equal 0.5*(c_stress[2]+c_stress[3])\n" in deck
    assert f"variable        rate1 equal {rate!r}\n" in deck
    assert "variable        axial_strain equal (v_l0-lx)/v_l0\n" in deck
    # x and y held while the plate's stress is reached along z, unless the test's own
    # stress is above the compaction's (then there is nothing to press)
    plate = ("variable        e1 equal 0.0\nvariable        e2 equal 0.0\n"
             "variable        error equal abs(c_stress[3]-v_target)/v_target\n")
    assert (plate in deck) == (pressure < soil_cfg["compaction_stress_pa"])


def test_liggghts_cell_runs_at_its_own_step_where_given(quick):
    triaxial = {**quick["triaxial"], "liggghts_timestep_safety": 0.14}
    context = liggghts_triaxial_context(quick["seed"], quick["particles"], quick["contact"],
                                        soil(quick), triaxial, quick["fill"], 1000.0)
    assert context["timestep"] == pytest.approx(
        liggghts_timestep(quick["particles"], quick["contact"], 0.14))
    assert context["timestep"] != pytest.approx(timestep(quick["particles"], quick["contact"],
                                                         quick["fill"]))


@pytest.mark.parametrize("safety", [0.05, 0.14])
def test_liggghts_cell_servo_acts_at_the_same_times_whatever_the_step(quick, safety):
    # with a segment of a fixed count of steps, half the step consolidated the paper's cells
    # 0.0046 looser (docs/physics.md): the servo's period is a time
    base = liggghts_triaxial_context(quick["seed"], quick["particles"], quick["contact"],
                                     soil(quick), quick["triaxial"], quick["fill"], 1000.0)
    fill = {key: value for key, value in quick["fill"].items() if key != "timestep_s"}
    other = liggghts_triaxial_context(quick["seed"], quick["particles"], quick["contact"],
                                      soil(quick), quick["triaxial"],
                                      {**fill, "timestep_safety": safety}, 1000.0)
    assert other["timestep"] != pytest.approx(base["timestep"])
    assert other["segment_time"] == pytest.approx(base["segment_time"], rel=0.02)
    assert other["loading_segments"] == pytest.approx(base["loading_segments"], rel=0.02)
    assert other["segment_steps"] * other["timestep"] == pytest.approx(other["segment_time"])


def test_soil_model_carries_the_calibrated_soil_between_soil_spheres_only(quick):
    model = soil(quick)
    deck = pass_deck(quick)
    assert "pair_style      gran model hooke/hysteresis tangential history rolling_friction cdt" in deck
    depth = model["plasticity_depth"]
    assert f"coefficientPlasticityDepth peratomtypepair 2 {depth!r} {depth!r} {depth!r} {depth!r}" in deck
    # adhesion and rolling friction between soil spheres only; the tool's own friction
    kn, ks = quick["contact"]["normal_stiffness_n_m"], quick["contact"]["shear_stiffness_n_m"]
    adhesion = model["adhesion_stiffness_ratio"] * kn / ks
    assert f"coefficientAdhesionStiffness peratomtypepair 2 {adhesion!r} 0.0 0.0 0.0" in deck
    assert f"coefficientRollingFriction peratomtypepair 2 {model['rolling_friction']!r} 0.0 0.0 0.0" in deck
    assert f"coefficientFriction peratomtypepair 2 {model['friction']!r} 0.6 0.6 0.6" in deck
    assert f"coefficientFriction peratomtypepair 2 {model['friction']!r} 0.0 0.0 0.0" in liggghts_shear_box_deck(quick)
    assert "coefficientRollingViscousDamping" not in deck


def test_epsd_rolling_resistance_reaches_every_deck_with_its_own_friction_and_dashpot(quick):
    config = {**quick, "liggghts_soil": {**quick["liggghts_soil"], "rolling_model": "epsd",
                                         "rolling_friction": 0.8}}
    for deck in (pass_deck(config), liggghts_shear_box_deck(config), liggghts_triaxial_deck(config)):
        assert "tangential history rolling_friction epsd\n" in deck
        assert "coefficientRollingFriction peratomtypepair 2 0.8 0.0 0.0 0.0" in deck
        assert "coefficientRollingViscousDamping peratomtypepair 2 0.3 0.0 0.0 0.0" in deck


def test_a_cell_calibrated_on_rolling_friction_carries_its_rolling_friction_and_the_configs_friction(quick):
    soil_cfg = {**quick["liggghts_soil"], "rolling_model": "epsd", "rolling_friction": 0.8,
                "calibrate_phi_with": "rolling_friction"}
    model = liggghts_material(quick["contact"], soil_cfg,
                              {"rolling_friction": 0.55, "strength_scale": 1.2})
    deck = render("liggghts/triaxial.in.j2", liggghts_triaxial_context(
        quick["seed"], quick["particles"], quick["contact"], model, quick["triaxial"],
        quick["fill"], 10000.0))
    assert "coefficientRollingFriction peratomtypepair 2 0.55 0.0 0.0 0.0" in deck
    assert f"coefficientFriction peratomtypepair 2 {soil_cfg['friction']!r} 0.0 0.0 0.0" in deck
    depth = 1.2 * soil_cfg["plasticity_depth"]
    assert f"coefficientPlasticityDepth peratomtypepair 2 {depth!r}" in deck


def test_a_loop_stepping_the_compaction_presses_the_cells_and_the_bed_harder_at_the_same_depth(quick):
    soil_cfg = {**quick["liggghts_soil"], "calibrate_c_with": "compaction_stress_pa",
                "cell_compaction": "plate"}
    stress = 1.5 * soil_cfg["compaction_stress_pa"]
    model = liggghts_material(quick["contact"], soil_cfg, {"friction": 0.3, "strength_scale": 1.5})
    cell = render("liggghts/triaxial.in.j2", liggghts_triaxial_context(
        quick["seed"], quick["particles"], quick["contact"], model, quick["triaxial"],
        quick["fill"], 1000.0))
    assert f"variable        target equal {stress!r}\n" in cell
    assert f"coefficientPlasticityDepth peratomtypepair 2 {soil_cfg['plasticity_depth']!r}" in cell
    context = fill_context(quick["seed"], quick["particles"], quick["contact"], model,
                           quick["soil"], quick["bin"], quick["fill"])
    assert context["plate_target"] == pytest.approx(-stress * context["plate_area"], rel=1e-12)
    assert f"target_val {context['plate_target']!r}" in render("liggghts/fill.in.j2", context)


def test_both_engines_shear_the_same_box(quick):
    box = shear_box_geometry(quick["particles"], quick["shear_box"]["specimen_particles"])
    assert f"side = {box['side']!r}" in shear_box_script(quick, 10000.0)
    deck = liggghts_shear_box_deck(quick, 20000.0)
    assert f"DEMPIPE box_side_m {box['side']!r}" in deck
    # the lid's target force is the normal stress on the box (servo sign: negative = push down)
    assert f"target_val {-20000.0 * box['side'] ** 2!r}" in deck


def lid_error_under_dilation(context, stress, *, stiffness_factor, lift_speed, seconds=0.2,
                             integral=True):
    """LIGGGHTS's PID servo law (lid speed vel_max * (kp e + ki * sum of e dt), e the relative
    force error) on a linear bed whose dilation lifts the lid, at a speed rising to lift_speed
    over the first 0.05 s: the relative errors, step by step. The bed is stiffness_factor
    times as stiff as the estimate the gains assume."""
    side, dt = context["side"], context["timestep"]
    target = stress * side**2
    stiffness = stiffness_factor * target / (stress * (2 * context["radius_max"]) ** 2
                                             / context["kn"])
    kp, ki = context["shear_lid_kp"], context["shear_lid_ki"] if integral else 0.0
    force, total, errors = target, 0.0, []
    for step in range(round(seconds / dt)):
        error = 1.0 - force / target
        total += error * dt
        speed = context["lid_max_speed"] * (kp * error + ki * total)
        force += stiffness * (speed - lift_speed * min(1.0, step * dt / 0.05)) * dt
        errors.append(error)
    return np.array(errors)


@pytest.mark.parametrize("stress", [1000.0, 10000.0])
def test_shear_lid_holds_its_force_while_the_specimen_lifts_it(quick, stress):
    context = {**liggghts_shear_box_context(
        quick["seed"], quick["particles"], quick["contact"], soil(quick), quick["shear_box"],
        quick["fill"], stress), "radius_max": quick["particles"]["radius_max_m"]}
    # A shearing specimen lifts the lid at up to half the shear speed (0.46 of it at 1 kPa in
    # the 1600-sphere box, measured), reached over about a centimetre of shear; the model
    # reaches it in 0.05 s, 1 mm at the quick speed, a harder case.
    lift = 0.5 * quick["shear_box"]["shear_velocity_m_s"]
    # a bed softer (the specimen's layers in series) or stiffer than the gains' estimate
    for factor in (0.25, 1.0, 4.0):
        errors = lid_error_under_dilation(context, stress, stiffness_factor=factor, lift_speed=lift)
        assert np.isfinite(errors).all() and abs(errors).max() < 0.1
        assert abs(errors[-len(errors) // 10:]).max() < 0.01
    # proportional alone (the auto servo near its target) lags the lift by lift / gain
    lagging = lid_error_under_dilation(context, stress, stiffness_factor=1.0, lift_speed=lift,
                                       integral=False)
    assert abs(lagging[-1]) > 0.1


@pytest.mark.parametrize("deck", [fill_deck, pass_deck, densify_deck, liggghts_shear_box_deck,
                                  liggghts_triaxial_deck])
def test_liggghts_decks_use_only_known_commands(quick, deck):
    for line in deck(quick).splitlines():
        if line.strip() and not line.startswith("#"):
            assert line.split()[0] in LIGGGHTS_COMMANDS | {"read_restart", "set", "compute",
                                                           "reset_timestep"}, line


def test_pass_deck_moves_the_tool_the_requested_distance(quick):
    deck = pass_deck(quick)
    assert "move/mesh mesh tool linear 3.0 0.0 0.0" in deck
    # 1.1 m at 3 m/s with the automatic 9.06e-5 s step, the force every 11 steps (< 1 ms)
    assert re.search(r"^timestep\s+9.055\d*e-05$", deck, re.M)
    assert re.search(r"^run\s+4049$", deck, re.M)
    assert "fix             force_out all print 11 " in deck


def test_yade_scripts_are_python(quick):
    compile(triaxial_script(quick, 10000.0), "triaxial.py", "exec")
    compile(shear_box_script(quick, 10000.0), "shear_box.py", "exec")


def test_yade_bond_strength_follows_the_pfc_mapping(quick):
    script = triaxial_script(quick, 10000.0)
    # pb_nstren 1e5 Pa, pb_rad 1: YADE normalCohesion = pi * 1e5
    assert f"normalCohesion={math.pi * 1e5!r}" in script
    assert f"shearCohesion={math.pi * 1e3!r}" in script


def test_fill_deck_has_one_template_per_size_class(quick):
    deck = fill_deck(quick)
    radii = re.findall(r"particletemplate/sphere \d+ atom_type 1 density constant \S+ radius constant (\S+)", deck)
    assert [float(r) for r in radii] == [0.02344, 0.03907]


@pytest.mark.parametrize("value", [
    "1.0\nrun 100", "a b", "x;y", "$(rm)", True, math.nan, math.inf, None, {"a": 1},
])
def test_unsafe_values_are_refused(value):
    with pytest.raises(RenderError):
        render("liggghts/fill.in.j2", {"length": value})


@pytest.mark.parametrize("value", [
    "1.0\nrun 100", "a b", "x;y", "$(rm)", True, math.nan, math.inf, None, {"a": 1},
])
def test_the_finaliser_alone_refuses_what_a_full_context_would_print(value, quick):
    # Every other name defined, so that only the finaliser stands between the value and the
    # deck (with a name missing, StrictUndefined raises first and hides a bypassed finaliser).
    context = fill_context(quick["seed"], quick["particles"], quick["contact"], soil(quick),
                           quick["soil"], quick["bin"], quick["fill"])
    with pytest.raises(RenderError, match="cannot be rendered|non-finite|boolean"):
        render("liggghts/fill.in.j2", {**context, "length": value})


def test_undefined_name_is_an_error():
    with pytest.raises(RenderError, match="undefined"):
        render("liggghts/fill.in.j2", {})


def test_missing_template():
    with pytest.raises(RenderError, match="no template"):
        render("liggghts/none.in.j2", {})


def test_render_to_writes_atomically_and_hashes(tmp_path, quick):
    out = tmp_path / "deck" / "fill.in"
    digest = render_to("liggghts/fill.in.j2", fill_context(
        quick["seed"], quick["particles"], quick["contact"], soil(quick), quick["soil"],
        quick["bin"], quick["fill"]), out)
    assert len(digest) == 64
    assert [p.name for p in out.parent.iterdir()] == ["fill.in"]


def test_liggghts_seeds_are_distinct_primes_over_10000():
    seeds = liggghts_seeds(3, 6)
    assert len(set(seeds)) == 6
    assert all(s > 10000 and all(s % d for d in range(2, int(s**0.5) + 1)) for s in seeds)
    assert liggghts_seeds(3, 6) == seeds and liggghts_seeds(4, 6) != seeds


def test_a_templates_digest_follows_every_template_it_includes(tmp_path):
    # the LIGGGHTS box includes the specimen, which includes the soil model, the size classes
    # and the lid
    assert set(template_sources("liggghts/shear_box.in.j2")) == {
        "liggghts/shear_box.in.j2", "liggghts/specimen.in.j2", "liggghts/lid.in.j2",
        "liggghts/soil_model.in.j2", "liggghts/size_classes.in.j2"}
    # a name built while rendering may be any template with its constant ends: the boundary
    # includes, not the shear box beside them
    assert set(template_sources("yade/triaxial.py.j2")) == {
        "yade/triaxial.py.j2", "yade/triaxial_walls.py.j2", "yade/triaxial_periodic.py.j2",
        "yade/materials.py.j2", "yade/loose_cloud.py.j2", "yade/past_peak.py.j2"}
    # one line changed two includes down is another digest
    same, changed = tmp_path / "same", tmp_path / "changed"
    for copy in (same, changed):
        shutil.copytree(TEMPLATE_DIR, copy)
    lid = changed / "liggghts" / "lid.in.j2"
    lid.write_text(lid.read_text() + "# one more line\n")
    digest = templates_sha256("liggghts/shear_box.in.j2")
    assert templates_sha256("liggghts/shear_box.in.j2", same) == digest
    assert templates_sha256("liggghts/shear_box.in.j2", changed) != digest


def stop_rule(stop_drop):
    """The YADE tests' stop past the peak (yade/past_peak.py.j2), rendered and loaded."""
    namespace = {"math": math}
    exec(render("yade/past_peak.py.j2", {"stop_drop": stop_drop}), namespace)
    return namespace["past_peak"]


def first_stop(stresses, floor, stop_drop=0.2):
    past_peak = stop_rule(stop_drop)
    return next((i for i, stress in enumerate(stresses) if past_peak(stress, floor)), None)


def test_the_stop_past_the_peak_waits_for_a_peak_above_its_floor():
    # the first taus of the paper config's 10 kPa YADE box (-268, 2341, 4235 Pa, measured),
    # then a synthetic peak and fall
    taus = [-268.0, 2341.0, 4235.0, 12000.0, 21000.0, 19000.0, 16500.0, 14000.0]
    assert first_stop(taus, floor=1000.0) == 6          # 16500 <= 0.8 * 21000
    assert first_stop(taus, floor=-math.inf) == 0       # 0.8 of a negative peak is no fall
    assert first_stop(taus, floor=1000.0, stop_drop=0.3) == 7
    assert first_stop(taus, floor=1000.0, stop_drop=None) is None
