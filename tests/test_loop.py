"""The calibration loop's decisions, on a synthetic response (not engine results), and on the
paper soil's measured YADE rounds (tests/data).

The synthetic soil mimics what the YADE model showed: phi rises with friction and a little
with bond strength, cohesion grows as a power of the bond-strength scale above a threshold
and falls with friction.
"""

from __future__ import annotations

import math

import pytest

from calibration.loop import (Settings, best, converged, interval_within_tolerance, loop_ends,
                              propose, score, specimens_for_tolerance)

SETTINGS = Settings(friction_angle_tolerance_deg=1.0, cohesion_tolerance_fraction=0.1,
                    phi_parameter_min=0.05, phi_parameter_max=1.5, strength_scale_min=1e-4,
                    strength_scale_max=1e4)


def synthetic_soil(friction, strength_scale):
    phi = 14.0 + 90.0 * friction * (1 - friction) + 1.5 * math.log(strength_scale)
    cohesion = 40.0 * max(strength_scale - 3.0, 0.0) ** 1.4 * (1.2 - friction) - 50.0
    return {"friction": friction, "strength_scale": strength_scale,
            "friction_angle_deg": phi, "cohesion_pa": cohesion}


def calibrate(target, iterations=8):
    history = [synthetic_soil(0.3, 1.0)]
    while not converged(history[-1], target, SETTINGS) and len(history) < iterations:
        micro = propose(history, target, SETTINGS)
        history.append(synthetic_soil(micro["friction"], micro["strength_scale"]))
    return history


@pytest.mark.parametrize("target", [
    {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0},   # the paper's
    {"cohesion_pa": 20000.0, "friction_angle_deg": 32.0},  # Table 4: sand, slightly silty
    {"cohesion_pa": 0.0, "friction_angle_deg": 31.0},      # Table 4: sandy gravel
    {"cohesion_pa": 3000.0, "friction_angle_deg": 25.0},
])
def test_synthetic_soil_is_matched_within_eight_iterations(target):
    history = calibrate(target)
    assert converged(history[-1], target, SETTINGS), history


def test_steps_stay_within_limits_and_bounds():
    target = {"cohesion_pa": 1e6, "friction_angle_deg": 60.0}  # far away: every step is capped
    history = calibrate(target, iterations=6)
    for before, after in zip(history, history[1:]):
        assert abs(after["friction"] - before["friction"]) <= 0.15 + 1e-12
        assert after["strength_scale"] / before["strength_scale"] <= 5.0 + 1e-9
        assert SETTINGS.phi_parameter_min <= after["friction"] <= SETTINGS.phi_parameter_max


def test_proposal_moves_each_parameter_the_right_way():
    target = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0}
    too_frictional_no_cohesion = {"friction": 0.3, "strength_scale": 1.0,
                                  "friction_angle_deg": 42.0, "cohesion_pa": 0.0}
    micro = propose([too_frictional_no_cohesion], target, SETTINGS)
    assert micro["friction"] < 0.3 and micro["strength_scale"] > 1.0


# Table 2's LIGGGHTS soil at inertial number 1e-3, rounds 0-2 of its loop (measured fits)
TABLE2_TARGET = {"cohesion_pa": 722.0, "friction_angle_deg": 31.85}
TABLE2_ROUNDS = [
    {"friction": 0.313, "strength_scale": 1.0, "cohesion_pa": 608.0, "cohesion_ci95_pa": 153.0,
     "friction_angle_deg": 33.43, "friction_angle_ci95_deg": 0.89},
    {"friction": 0.293, "strength_scale": 1.147, "cohesion_pa": 570.0, "cohesion_ci95_pa": 140.0,
     "friction_angle_deg": 33.21, "friction_angle_ci95_deg": 0.81},
    {"friction": 0.276, "strength_scale": 1.382, "cohesion_pa": 596.0, "cohesion_ci95_pa": 109.0,
     "friction_angle_deg": 34.25, "friction_angle_ci95_deg": 0.61},
]


def test_a_change_inside_its_fits_intervals_does_not_bend_the_model():
    from calibration.loop import jacobian

    INITIAL_JACOBIAN = SETTINGS.initial_jacobian()
    # round 0 -> 1: phi -0.22 deg and c -38 Pa, each inside its two fits' intervals
    assert (jacobian(TABLE2_ROUNDS[:2], TABLE2_TARGET, SETTINGS) == INITIAL_JACOBIAN).all()
    # round 1 -> 2: phi +1.04 deg, outside +-1.01 in quadrature, updates the phi row alone
    jac = jacobian(TABLE2_ROUNDS, TABLE2_TARGET, SETTINGS)
    assert (jac[1] == INITIAL_JACOBIAN[1]).all() and jac[0, 1] > 1.0
    # trusted blindly, c's 26 Pa over a 20 % step in k had left c almost blind to k (0.19
    # against 1), and the loop multiplied k by 2.15 and cut the friction by 0.15: phi fell
    # 5.0 deg where 2.4 were asked for
    micro = propose(TABLE2_ROUNDS, TABLE2_TARGET, SETTINGS)
    assert 0.276 - micro["friction"] < 0.1 and micro["strength_scale"] / 1.382 < 1.5
    # the same change with narrow intervals is resolved and updates c's row too
    sharp = [{**r, "cohesion_ci95_pa": 1.0, "friction_angle_ci95_deg": 0.01} for r in TABLE2_ROUNDS]
    assert jacobian(sharp[1:], TABLE2_TARGET, SETTINGS)[1, 1] < 0.5


def test_convergence_and_score():
    target = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0}
    assert converged({"cohesion_pa": 7700.0, "friction_angle_deg": 32.9}, target, SETTINGS)
    assert not converged({"cohesion_pa": 7900.0, "friction_angle_deg": 32.0}, target, SETTINGS)
    assert not converged({"cohesion_pa": 7065.0, "friction_angle_deg": 30.9}, target, SETTINGS)
    # a zero-cohesion target is met within the 500 Pa floor
    assert converged({"cohesion_pa": 400.0, "friction_angle_deg": 31.0},
                     {"cohesion_pa": 0.0, "friction_angle_deg": 31.0}, SETTINGS)
    near = {"iteration": 1, "cohesion_pa": 7000.0, "friction_angle_deg": 33.5}
    far = {"iteration": 0, "cohesion_pa": 1000.0, "friction_angle_deg": 33.0}
    assert score(near, target, SETTINGS) < score(far, target, SETTINGS)
    assert best([far, near], target, SETTINGS) is near


def test_a_loop_that_asks_for_the_interval_steps_on_from_an_estimate_within_tolerance():
    from dataclasses import replace

    from calibration.iteration import tolerance_words

    strict = replace(SETTINGS, interval_required=True)
    target = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0}
    # the paper's YADE soil through 84 specimens (measured): the estimate within tolerance,
    # the phi interval 31.48-33.15 deg reaching 0.15 deg past 33
    measured = {"cohesion_pa": 6849.0, "cohesion_ci95_pa": 299.0,
                "friction_angle_deg": 32.31, "friction_angle_ci95_deg": 0.84}
    assert converged(measured, target, SETTINGS)
    assert not converged(measured, target, strict)
    assert converged({**measured, "friction_angle_deg": 32.1}, target, strict)
    # two points leave no interval, so no interval-converged iteration
    assert not converged({**measured, "friction_angle_ci95_deg": math.nan}, target, strict)
    # of two estimates within tolerance, the closer is chosen, unless only the other's
    # intervals lie inside it
    inside = {"cohesion_pa": 6600.0, "cohesion_ci95_pa": 100.0,
              "friction_angle_deg": 32.5, "friction_angle_ci95_deg": 0.3}
    assert best([inside, measured], target, SETTINGS) is measured
    assert best([inside, measured], target, strict) is inside
    assert tolerance_words(strict, 7065.0).startswith("the 95 % intervals of c within +- 706.5 Pa")
    # the loop steps on from intervals as narrow as the tolerance, and stops at wider ones:
    # no step of the micro-parameters narrows them
    assert not loop_ends(measured, target, strict) and loop_ends(measured, target, SETTINGS)
    six_per_stress = {**measured, "friction_angle_ci95_deg": 2.07}  # the paper's YADE fit
    assert loop_ends(six_per_stress, target, strict)
    assert loop_ends({**measured, "cohesion_ci95_pa": 800.0}, target, strict)
    assert not loop_ends({**six_per_stress, "friction_angle_deg": 35.0}, target, SETTINGS)
    # both engines' loops read it from the config
    from dempipe.config import load_config, validate_config
    from tests.conftest import ROOT

    config = load_config(ROOT / "config" / "quick.yaml")
    assert not Settings.from_config(config, "yade").interval_required
    config["calibration"]["converged_when"] = "interval"
    assert all(Settings.from_config(validate_config(config), engine).interval_required
               for engine in ("yade", "liggghts"))


def test_the_first_step_on_sliding_friction_in_the_liggghts_cell_is_sized_for_the_cell():
    from dempipe.config import load_config
    from tests.conftest import ROOT

    config = load_config(ROOT / "config" / "quick.yaml")
    config["liggghts_soil"].update(calibration_test="triaxial", calibrate_phi_with="friction")
    target = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0}
    # phi 2 deg high, c on target (synthetic round)
    first = {"friction": 0.45, "strength_scale": 1.0, "cohesion_pa": 7065.0,
             "friction_angle_deg": 34.0}
    in_cell = propose([first], target, Settings.from_config(config, "liggghts"))
    assert in_cell["friction"] == pytest.approx(0.45 - 2.0 / 24.0)
    # in the box (and in YADE) the box's slope
    config["liggghts_soil"]["calibration_test"] = "shear_box"
    in_box = propose([first], target, Settings.from_config(config, "liggghts"))
    assert in_box["friction"] == pytest.approx(0.45 - 2.0 / 80.0)


def test_best_prefers_converged_then_the_closest_on_both_axes():
    target = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0}
    converged_entry = {"friction_angle_deg": 32.9, "cohesion_pa": 7065 * 1.09}
    closer_on_phi_only = {"friction_angle_deg": 32.0, "cohesion_pa": 7065 * 1.11}
    assert best([converged_entry, closer_on_phi_only], target, SETTINGS) is converged_entry
    # c out of reach in both (as the LIGGGHTS SJKR soil): the one matching phi is chosen
    phi_matched = {"friction_angle_deg": 32.4, "cohesion_pa": 2400.0}
    phi_off = {"friction_angle_deg": 29.1, "cohesion_pa": 2640.0}
    assert best([phi_off, phi_matched], target, SETTINGS) is phi_matched


def test_specimens_for_tolerance_scale_with_the_square_of_the_wider_interval():
    target = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0}
    at_tolerance = {"points": 9, "friction_angle_ci95_deg": 1.0, "cohesion_ci95_pa": 500.0}
    assert specimens_for_tolerance(at_tolerance, target, SETTINGS) == 9
    # twice the tolerance in phi: four times the specimens; c's interval is then narrower
    assert specimens_for_tolerance({**at_tolerance, "friction_angle_ci95_deg": 2.0},
                                   target, SETTINGS) == 36
    # c's 1413 Pa is twice its 706.5 Pa tolerance and decides
    assert specimens_for_tolerance({**at_tolerance, "cohesion_ci95_pa": 1413.0},
                                   target, SETTINGS) == 36
    # two points leave no interval, so no count
    assert specimens_for_tolerance({**at_tolerance, "cohesion_ci95_pa": math.nan},
                                   target, SETTINGS) is None


def test_history_and_material_files_from_synthetic_fits(tmp_path):
    import json

    from calibration.iteration import write_history
    from dempipe.config import load_config
    from tests.conftest import ROOT

    config = load_config(ROOT / "config" / "quick.yaml")
    target = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0, "source": "synthetic"}
    settings = Settings.from_config(config, "yade")
    fits = []
    for n, (mu, k, c, phi) in enumerate([(0.3, 1.0, 1579.0, 40.4), (0.2, 20.0, 15080.0, 31.0),
                                         (0.23, 9.0, 6900.0, 32.4)]):  # synthetic fits
        path = tmp_path / f"fit{n}.json"
        path.write_text(json.dumps({
            "iteration": n, "friction": mu, "strength_scale": k, "cohesion_pa": c,
            "friction_angle_deg": phi, "cohesion_ci95_pa": 900.0, "friction_angle_ci95_deg": 0.5,
            "points": 9, "converged": converged({"cohesion_pa": c, "friction_angle_deg": phi},
                                                target, settings),
            "peaks": [{"confining_pressure_pa": 1e4, "peak_sigma1_pa": 5e4}],
            "lack_of_fit": None if n < 2 else {  # synthetic: the middle stress's mean off the line
                "f": 6.1, "lack_dof": 1, "pure_dof": 6, "p_value": 0.048, "offsets": [
                    {"stress_pa": 1000.0, "specimens": 3, "offset_pa": -87.0, "offset_ci95_pa": 310.0},
                    {"stress_pa": 4000.0, "specimens": 3, "offset_pa": 1750.0, "offset_ci95_pa": 1702.0},
                    {"stress_pa": 10000.0, "specimens": 3, "offset_pa": -60.0, "offset_ci95_pa": 104.0}]}}))
        fits.append(path)
    sections = {key: config[key] for key in ("particles", "contact", "bond")}
    material = write_history(fits, tmp_path / "h.csv", tmp_path / "h.md", tmp_path / "m.json",
                             engine="yade", test="triaxial", target=target, settings=settings,
                             sections=sections)
    assert material["chosen_iteration"] == 2 and material["converged"]
    assert material["pfc3d"]["bond"]["normal_strength_pa"] == pytest.approx(
        9.0 * config["bond"]["normal_strength_pa"])
    # 6900 +- 900 Pa reaches outside 7065 +- 706.5 Pa: the interval is not inside the tolerance
    assert not material["interval_within_tolerance"]
    # c's +- 900 Pa against its 706.5 Pa tolerance: 9 x (900 / 706.5)^2 = 14.6 specimens
    assert material["specimens_for_tolerance"] == 15
    text = (tmp_path / "h.md").read_text()
    assert "15080" in text and "e+04" not in text
    # rounds without a change from the one before (no shared specimens) leave it blank
    assert "nan" not in text
    assert "Chosen: iteration 2 (converged)" in text and "do NOT lie" in text
    # its line's numbers as a reader writes them, not "9e+02"
    assert "c = 6900 +- 900 Pa, phi = 32.4 +- 0.50 deg" in text
    assert "about 15 specimens would narrow them" in text
    # the chosen round's line, and the stress whose mean lies furthest off it for its interval
    assert material["lack_of_fit"]["p_value"] == 0.048
    assert "the peaks bend off it (lack of fit F(1, 6) = 6.1, p = 0.048; the 4000 Pa peaks' mean 1750 +- 1702 Pa above it)" in text
    assert material["cohesion_tolerance_pa"] == pytest.approx(706.5)
    assert "converged: c within +- 706.5 Pa (10 % of c) and phi within +- 1 deg" in text


def test_a_small_target_cohesion_is_matched_within_the_floor_and_says_so():
    from calibration.iteration import tolerance_words

    # Table 2's own peaks give c = 722 Pa: 10 % would be 72 Pa, finer than a fit resolves
    assert SETTINGS.cohesion_tolerance_pa(722.0) == pytest.approx(500.0)
    assert converged({"cohesion_pa": 1200.0, "friction_angle_deg": 31.9},
                     {"cohesion_pa": 722.0, "friction_angle_deg": 31.9}, SETTINGS)
    assert "+- 500 Pa (the 500 Pa floor, not 10 % of c)" in tolerance_words(SETTINGS, 722.0)
    assert "(10 % of c)" in tolerance_words(SETTINGS, 7065.0)


def test_intervals_as_narrow_as_the_tolerance_but_off_target_are_not_sent_for_more_specimens():
    from calibration.iteration import interval_words

    # Table 2's LIGGGHTS soil (measured): phi = 32.82 +- 0.93 deg against 31.85 +- 1 deg, 18
    # specimens; 16 would make the interval as narrow as the tolerance
    text = interval_words(False, 16, 18)
    assert "do NOT lie inside" in text and "estimate sits off the target" in text
    assert "would narrow them" not in text
    assert "about 78 specimens would narrow them to it" in interval_words(False, 78, 18)
    assert interval_words(True, 16, 18) == "lie inside the tolerance"


def synthetic_cell(friction, rolling_friction, strength_scale):
    """A synthetic triaxial cell's soil (not engine results) with the slopes the LIGGGHTS
    cell showed: phi gains about 11 deg per unit of sliding friction and 30 per unit of
    rolling friction; c grows with the plasticity-depth factor."""
    phi = 8.0 + 11.0 * friction + 30.0 * rolling_friction + 1.5 * math.log(strength_scale)
    return {"friction": friction, "rolling_friction": rolling_friction,
            "strength_scale": strength_scale, "friction_angle_deg": phi,
            "cohesion_pa": 6000.0 * strength_scale ** 1.3}


def calibrate_cell(settings, rounds=4):
    """Up to ``rounds`` rounds from friction 0.45, rolling friction 0.9 (phi 40 deg), the
    stepped coefficient from the proposal, the other kept."""
    target = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0}
    history = [synthetic_cell(0.45, 0.9, 1.0)]
    while not converged(history[-1], target, settings) and len(history) < rounds:
        micro = {**history[-1], **propose(history, target, settings)}
        history.append(synthetic_cell(micro["friction"], micro["rolling_friction"],
                                      micro["strength_scale"]))
    return history, converged(history[-1], target, settings)


def test_the_cell_is_calibrated_by_stepping_its_rolling_friction():
    from dataclasses import replace

    rolling = replace(SETTINGS, phi_parameter="rolling_friction")
    history, done = calibrate_cell(rolling)
    assert done and all(entry["friction"] == 0.45 for entry in history), history
    assert all(abs(after["rolling_friction"] - before["rolling_friction"]) <= 0.15 + 1e-12
               for before, after in zip(history, history[1:])), history
    # stepping sliding friction, 8 deg takes more than four rounds of at most 0.15 each
    history, done = calibrate_cell(SETTINGS)
    assert not done and all(entry["rolling_friction"] == 0.9 for entry in history), history


def test_on_the_paper_soils_measured_rounds_the_loop_places_the_hand_made_secant(
        paper_yade_rounds):
    from calibration.peaks import change_between

    target = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0}
    start, proposal, secant = (paper_yade_rounds[name] for name in ("start", "proposal", "secant"))
    assert propose([start], target, SETTINGS) == {key: proposal[key]
                                                  for key in ("friction", "strength_scale")}
    # the step moved phi by -0.56 deg: inside the two fits' intervals in quadrature
    # (+-1.06 deg), outside the +-0.26 deg of the change on the 78 specimens both ran
    change = change_between(start, proposal)
    quadrature = math.hypot(start["friction_angle_ci95_deg"], proposal["friction_angle_ci95_deg"])
    assert (change["friction_angle_change_ci95_deg"] < abs(change["friction_angle_change_deg"])
            < quadrature)
    # so both rows are updated, and the loop's next round lands where the secant between the
    # two rounds was placed by hand (friction 0.41976, bonds x 21.854), measured there with
    # both intervals inside the tolerance; judged on the fits' intervals it stepped back
    # almost to the start (friction 0.4211, bonds x 21.63)
    micro = propose([start, proposal], target, SETTINGS)
    assert micro["friction"] == pytest.approx(secant["friction"], abs=5e-4)
    assert micro["strength_scale"] == pytest.approx(secant["strength_scale"], rel=5e-3)
    assert interval_within_tolerance(secant, target, SETTINGS)
