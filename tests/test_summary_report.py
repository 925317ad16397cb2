"""The summary and the report, built from a run's files. Every file here is SYNTHETIC: written
by the test (draft rows made up, the study tables by the toolkit's own writers from them)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from analysis.draft import pool_replicates
from analysis.report import build_report
from analysis.study import write_study_tables
from analysis.summary import build_summary
from dempipe.config import load_config, quasi_static
from dempipe.plan import FIGURE, PROVENANCE
from tests.conftest import ROOT

TARGET = {"cohesion_pa": 7065.0, "friction_angle_deg": 32.0, "source": "synthetic target"}
# the quick config's loading rates (the one thing here not made up)
QUICK = load_config(ROOT / "config" / "quick.yaml")
QUASI_STATIC = quasi_static(QUICK["particles"], QUICK["triaxial"], QUICK["shear_box"])


def material(engine: str, c: float, phi: float, converged: bool) -> dict:
    model = ({"normal_cohesion": 2.0e5, "friction": 0.31} if engine == "yade"
             else {"friction": 0.42, "plasticity_depth": 0.05, "cell_compaction": "isotropic",
                   "cell_loading_axis": "z"})
    return {"cohesion_pa": c, "friction_angle_deg": phi, "cohesion_ci95_pa": 900.0,
            "friction_angle_ci95_deg": 1.5, "interval_within_tolerance": False, "specimens": 6,
            "specimens_for_tolerance": 14, "cohesion_tolerance_pa": 706.5,
            "friction_angle_tolerance_deg": 1.0,
            "converged_means": "c within +- 706.5 Pa (10 % of c) and phi within +- 1 deg",
            "iterations": 3, "converged": converged, "micro": {"friction": 0.3, "strength_scale": 1.2},
            "target": TARGET, "test": "triaxial" if engine == "yade" else "shear_box", engine: model,
            # synthetic peaks of the chosen round: YADE's at the quick config's 10 and 40 kPa,
            # LIGGGHTS's (read only when it calibrated in the cell) two more at 10 kPa
            "peaks": [{"confining_pressure_pa": stress, "seed": seed, "peak_sigma1_pa": peak}
                      for stress, peaks in (({10e3: (48e3, 50e3, 52e3), 40e3: (140e3, 145e3, 150e3)})
                                            if engine == "yade" else {10e3: (51e3, 52e3)}).items()
                      for seed, peak in enumerate(peaks, start=1)],
            # YADE's at two stresses (nothing to test), LIGGGHTS's at three
            "lack_of_fit": None if engine == "yade" else {
                "f": 0.8, "lack_dof": 1, "pure_dof": 6, "p_value": 0.41, "offsets": [
                    {"stress_pa": 1000.0, "specimens": 3, "offset_pa": 35.0, "offset_ci95_pa": 120.0},
                    {"stress_pa": 4000.0, "specimens": 3, "offset_pa": -210.0, "offset_ci95_pa": 480.0},
                    {"stress_pa": 10000.0, "specimens": 3, "offset_pa": 20.0, "offset_ci95_pa": 90.0}]}}


def provenance(engine: str, wall: float) -> dict:
    return {"engine": engine, "engine_version": f"{engine}-synthetic", "particles": 600,
            "steps": 10000, "wall_time_s": wall, "particle_steps_per_s": 6e6 / wall,
            "threads": 1, "ranks": 1}


def write(path, content) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(content, pd.DataFrame):
        content.to_csv(path, index=False)
    else:
        path.write_text(json.dumps(content) if isinstance(content, dict) else content)
    return str(path)


@pytest.fixture
def run(tmp_path):
    """A run's files as the summary and report rules would be given them (named inputs)."""
    rng = np.random.default_rng(3)
    passes = pd.DataFrame([
        {"rake_deg": rake, "speed_m_s": speed, "depth_m": 0.14, "seed": seed,
         "draft_mean_n": 1000 + 20 * rake + 300 * speed + rng.normal(0, 30), "draft_std_n": 80.0,
         "draft_ci95_n": 60.0, "vertical_mean_n": -50.0, "side_mean_n": 2.0, "samples": 150, "rupture_distance_m": 0.25,
         "tool_width_m": 0.3, "spheres_per_tool_width": 4.8}
        for rake in (10, 25) for speed in (2.0, 3.0) for seed in (1, 2)])
    out = tmp_path / "results" / "quick"
    liggghts_material = write(tmp_path / "results/calibrations/liggghts/abcdef012345/material.json",
                              material("liggghts", 6900.0, 31.5, False))
    inputs = {
        "packing": write(out / "soil_bin/packing.json", {
            "particles": 900, "bulk_density_kg_m3": 1849.0, "target_bulk_density_kg_m3": 1850.0,
            "porosity": 0.41, "packing_fraction": 0.59, "core_packing_fraction": 0.575, "bed_height_m": 0.33, "surface_height_m": 0.315}),
        "yade_material": write(tmp_path / "results/calibrations/yade/0123456789ab/material.json",
                               material("yade", 7000.0, 32.5, True)),
        "liggghts_material": liggghts_material,
        # the YADE box reads a stronger soil than the triaxial test
        "shear_fit": write(out / "shear_box/fit.json", {"cohesion_pa": 15080.0, "friction_angle_deg": 44.7,
                                                         "cohesion_ci95_pa": 27353.0,
                                                         "friction_angle_ci95_deg": 89.6,
                                                         "points": 3,
                                                         "across_plane": {
                                                             "cohesion_pa": 14020.0,
                                                             "friction_angle_deg": 41.3,
                                                             "cohesion_ci95_pa": 25011.0,
                                                             "friction_angle_ci95_deg": 80.2,
                                                             "edge_share_at_peak": [0.081, 0.127]}}),
        # the bin's soil in the triaxial cell reads a weaker soil than its box
        "liggghts_triaxial_fit": write(out / "liggghts_triaxial/fit.json", {
            "cohesion_pa": 1720.0, "friction_angle_deg": 17.7, "cohesion_ci95_pa": 715.0,
            "friction_angle_ci95_deg": 3.9, "specimens": 9, "porosity_consolidated": [0.359, 0.372],
            "peaks_at_end": 0, "compaction_lateral_ratio": None,
            # synthetic: 3 % above YADE's mean at 10 kPa, 14 % below at 40 kPa
            "peaks": [{"confining_pressure_pa": stress, "seed": seed, "peak_sigma1_pa": peak}
                      for stress, peaks in ((10e3, (50.5e3, 51.5e3, 52.5e3)), (40e3, (120e3, 125e3, 130e3)))
                      for seed, peak in enumerate(peaks, start=4)]}),
        "drafts": write(out / "passes/draft.csv", pool_replicates(passes)),
    }
    write(out / "passes/passes.csv", passes)
    write_study_tables(inputs["drafts"], out / "passes/passes.csv", liggghts_material, out / "analysis",
                       depth=0.14, reference={}, target=TARGET, tool_friction=0.6,
                       bulk_density=1850.0, d497_soil="medium")
    inputs.update({name: str(out / "analysis" / file) for name, file in (
        ("fit", "draft_fit.json"), ("effects", "effects.json"),
        ("measured_summary", "measured_comparison.json"), ("analytic", "analytic_comparison.csv"),
        ("measured", "measured_comparison.csv"))})
    for name in ("fig13_draft_rake", "fig06_stress_strain"):
        inputs[FIGURE + name] = write(out / "figures" / f"{name}.png", "\x89PNG synthetic")
    inputs[PROVENANCE + "yade triaxial iter0 sigma3_pa~10000/seed~1"] = write(
        out / "p1.json", provenance("yade", 50.0))
    inputs[PROVENANCE + "yade triaxial iter1 sigma3_pa~10000/seed~1"] = write(
        out / "p2.json", provenance("yade", 70.0))
    inputs[PROVENANCE + "pass rake_deg~10/speed_m_s~2/depth_m~0.14 seed~1"] = write(
        out / "p3.json", provenance("liggghts", 20.0))
    inputs[PROVENANCE + "liggghts triaxial check sigma3_pa~1000/seed~1"] = write(
        out / "p4.json", provenance("liggghts", 80.0))
    return out, inputs


def test_the_summary_gathers_and_derives(run):
    out, inputs = run
    summary = build_summary(inputs, config_name="quick", triaxial_boundary="periodic",
                            quasi_static=QUASI_STATIC, summary_dir=str(out))
    calibration = summary["calibration"]
    assert calibration["calibration_keys"] == {"yade": "0123456789ab", "liggghts": "abcdef012345"}
    assert calibration["yade_lack_of_fit"] is None
    # the check's cells against YADE's specimens, stress by stress (Welch)
    low, high = calibration["peak_agreement"]
    assert (low["confining_pressure_pa"], low["yade_specimens"], low["liggghts_specimens"]) == (10e3, 3, 3)
    assert low["difference_fraction"] == pytest.approx(0.03) and low["p_value"] > 0.05
    assert high["difference_fraction"] == pytest.approx(-20 / 145)
    assert high["p_value"] < 0.05 and high["difference_ci95_fraction"] < -high["difference_fraction"]
    assert high["liggghts_mean_peak_sigma1_ci95_pa"] == pytest.approx(4.303 * 5e3 / 3**0.5, rel=1e-3)
    assert calibration["liggghts_lack_of_fit"]["p_value"] == 0.41
    agreement = {row["test"]: row for row in calibration["test_agreement"]}
    assert agreement["yade_shear_box"]["friction_angle_difference_deg"] == pytest.approx(12.2)
    # the difference's interval: both fits' half-widths in quadrature (89.6 and 1.5 deg)
    assert agreement["yade_shear_box"]["friction_angle_difference_ci95_deg"] == pytest.approx(89.61, abs=0.01)
    assert agreement["liggghts_shear_box"]["cohesion_difference_ci95_fraction"] == pytest.approx(
        900 * 2**0.5 / 7000)
    assert calibration["shear_box_friction_angle_ci95_deg"] == 89.6
    assert not agreement["yade_shear_box"]["agreed"] and agreement["liggghts_shear_box"]["agreed"]
    assert agreement["liggghts_triaxial_check"]["friction_angle_difference_deg"] == pytest.approx(-14.8)
    assert not agreement["liggghts_triaxial_check"]["agreed"]
    assert calibration["liggghts_triaxial"]["porosity_consolidated"] == [0.359, 0.372]
    # two YADE runs' engine time added up; neither a pass nor a check is calibration
    assert summary["calibration_cost"] == {"yade": {"runs": 2, "engine_time_s": 120.0}}
    assert summary["figures"] == {"fig13_draft_rake": "figures/fig13_draft_rake.png",
                                  "fig06_stress_strain": "figures/fig06_stress_strain.png"}
    # pooled over the two beds: four conditions; the rake effect at each speed, about 15 * 20 N
    assert len(summary["passes"]) == 4 and {p["replicates"] for p in summary["passes"]} == {2}
    rake = summary["rake_effect"]
    assert len(rake) == 2 and all(200 < e["effect_n"] < 400 for e in rake)
    # and over the whole grid, the beds as blocks: 20 N per degree of rake
    (grid,) = summary["blocked_anova"]
    trend = grid["rake"]["trend_n_per_unit"], grid["rake"]["trend_ci95_n_per_unit"]
    assert grid["residual_dof"] == 3 and abs(trend[0] - 20) < trend[1] < 20
    assert summary["engines"] == {"yade": "yade-synthetic", "liggghts": "liggghts-synthetic"}


def report_page(out, inputs, tmp_path) -> str:
    """The report of a run's synthetic files, its config line carrying a script tag."""
    summary = build_summary(inputs, config_name="quick", triaxial_boundary="periodic",
                            quasi_static=QUASI_STATIC, summary_dir=str(out))
    config = tmp_path / "quick.yaml"
    config.write_text("seed: 1  # <script>alert(1)</script>\n")
    report_inputs = {
        "summary": write(out / "summary.json", summary), "config_file": str(config),
        **{f"history_{e}": write(out / f"history_{e}.csv", pd.DataFrame([{"iteration": 0}]))
           for e in ("yade", "liggghts")},
        **{f"material_{e}": inputs[f"{e}_material"] for e in ("yade", "liggghts")},
        **{key: inputs[key] for key in ("drafts", "fit", "effects", "analytic", "measured",
                                        "measured_summary")},
        **{key: path for key, path in inputs.items() if key.startswith(FIGURE)},
    }
    return build_report(report_inputs, captions={"fig13_draft_rake": "Draft against rake",
                                                 "fig06_stress_strain": "Stress & strain"})


def test_the_report_embeds_escapes_and_reads_numbers_plainly(run, tmp_path):
    page = report_page(*run, tmp_path)
    assert page.count("data:image/png;base64,") == 2
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in page and "<script>alert" not in page
    assert "Stress &amp; strain" in page
    # does rake matter: the grid's blocked analysis before the paired effects
    assert "over the whole grid (8 passes, 4 conditions on 2 beds as blocks" in page
    assert page.index("over the whole grid") < page.index("paired differences on 2 beds")
    # a cohesion of 15 kPa beside one of 7 kPa, both plain
    assert "15080" in page and "1.508e+04" not in page
    # each estimate stands beside its interval, in the strength table and the agreement's
    headers = re.findall(r"<th>([a-z0-9_]+)</th>", page)
    for estimate in ("cohesion_pa", "friction_angle_deg", "friction_angle_difference_deg",
                     "cohesion_difference_fraction"):
        interval = estimate.replace("_pa", "_ci95_pa").replace("_deg", "_ci95_deg").replace(
            "_fraction", "_ci95_fraction")
        assert headers[headers.index(estimate) + 1] == interval
    # the YADE box's check carries its intervals too, in the strength table's row
    row = page[page.index("YADE shear box (check)"):]
    row = row[:row.index("</tr>")]
    assert "27353" in row and "89.6" in row
    # and beside it the same peaks without the frames' edges' part, with that part's range
    row = page[page.index("YADE shear box, across its plane"):]
    row = row[:row.index("</tr>")]
    assert "14020" in row and "80.2" in row and "8%-13% of them" in row
    # the bin's soil in the triaxial cell, with its intervals and how its specimens packed
    row = page[page.index("LIGGGHTS triaxial (check)"):]
    row = row[:row.index("</tr>")]
    assert "1720" in row and "715" in row and "17.7" in row and "3.9" in row
    assert "9 specimens" in row and "porosity 0.359-0.372" in row
    assert "NOT converged" in page and "do NOT lie inside the tolerance" in page
    assert "about 14 specimens would narrow them to it" in page
    # the two soils stress by stress under the agreement of their lines
    assert "Peak sigma1 at each confining pressure" in page and "difference_ci95_fraction" in page
    # whether each engine's Coulomb line fits its peaks' means, or why that is not tested
    assert "its straightness is not tested (that takes three stresses" in page
    assert ("no bend off it is resolved (lack of fit F(1, 6) = 0.8, p = 0.41; the 4000 Pa peaks' "
            "mean 210 +- 480 Pa below it)") in page
    assert "Table 2: calibration history, liggghts" in page
    # how the YADE specimens were held is part of how their c and phi were measured
    assert "YADE triaxial (bonded, periodic cell)" in page
    # and how each engine's specimens' strengths were read
    row = page[page.index("LIGGGHTS shear box (hysteresis soil)"):]
    assert "moving means over 10% of the records" in row[:row.index("</tr>")]
    # and what converged means, beside the target
    row = page[page.index("<td>target</td>"):]
    assert "converged means c within +- 706.5 Pa" in row[:row.index("</tr>")]
    # where the bed's packing was measured, beside the cells the bin's soil was checked in
    note = page[page.index("Bulk density, packing fraction and porosity are the bed"):]
    note = note[:note.index("</p>")]
    assert "the whole bin area the core holds 0.575 solid" in note
    assert "consolidated to porosity 0.359-0.372; this bed" in note and "interior holds 0.410." in note
    # and how each was pressed: this run calibrated in the box, whose lid presses along one axis
    assert "pressed by a plate, its calibration&#39;s box specimens by their lid" in note
    assert "the bed is not shown to hold the calibrated soil" in note
    # and how fast each test loaded: the quick triaxial is quasi-static, its 300-sphere box
    # (0.02 m/s over 0.255 m, at 1 kPa) is not
    rate = page[page.index("Loading rate:"):]
    rate = rate[:rate.index("</p>")]
    triaxial, box = rate.split("; both shear boxes")
    assert "inertial number 0.00087 (limit 0.001" in triaxial and "above" not in triaxial
    assert "inertial number 0.0086 (limit 0.01" in box and "above the 0.001" in box
    # its higher pressures load at the same rate, so at lower inertial numbers
    assert "same inertial number" not in triaxial


def test_cells_pressed_as_the_bed_is_say_so_with_their_sides_stress_in_the_report(run, tmp_path):
    out, inputs = run
    soil = json.loads(Path(inputs["liggghts_material"]).read_text())
    soil["liggghts"].update(cell_compaction="plate", cell_loading_axis="x")
    write(Path(inputs["liggghts_material"]), {**soil, "test": "triaxial"})
    fit = json.loads(Path(inputs["liggghts_triaxial_fit"]).read_text())
    write(Path(inputs["liggghts_triaxial_fit"]), {**fit, "compaction_lateral_ratio": [0.42, 0.43]})
    page = report_page(out, inputs, tmp_path)
    row = page[page.index("LIGGGHTS triaxial (check)"):]
    row = row[:row.index("</tr>")]
    assert "pressed along one axis as the plate presses the bed" in row
    assert "sides then at K0 = 0.42-0.43 of its stress" in row
    assert "loaded across the axis they were pressed along, as the tool pushes the bed" in row
    note = page[page.index("Bulk density, packing fraction and porosity are the bed"):]
    note = note[:note.index("</p>")]
    assert "check&#39;s cells along one axis as the plate presses the bed" in note
    assert "The cells follow the bed&#39;s path" in note and "not shown to hold" not in note


def test_a_soil_calibrated_in_the_cell_is_named_by_its_test_in_the_report(run, tmp_path):
    out, inputs = run
    cell = {**json.loads(Path(inputs["liggghts_material"]).read_text()), "test": "triaxial"}
    write(Path(inputs["liggghts_material"]), cell)
    page = report_page(out, inputs, tmp_path)
    assert "LIGGGHTS shear box (hysteresis soil)" not in page
    row = page[page.index("LIGGGHTS triaxial cell (hysteresis soil)"):]
    assert "peak sigma1 of their curves' moving means" in row[:row.index("</tr>")]
    row = page[page.index("LIGGGHTS triaxial (check)"):]
    assert "on seeds the calibration did not use" in row[:row.index("</tr>")]
    assert "liggghts_triaxial_check" in page and "<td>liggghts_triaxial</td>" in page
    # and the note under the agreement table compares what this soil was calibrated in
    assert "calibrated to the same target in the test the target was measured with" in page
    # its calibration's own cells join the check's in the stress-by-stress comparison
    summary = json.loads((out / "summary.json").read_text())
    assert [row["liggghts_specimens"] for row in summary["calibration"]["peak_agreement"]] == [5, 3]
    assert "the passes run the weaker soil" not in page


def test_the_loading_rate_says_when_higher_pressures_load_faster():
    from analysis.report import quasi_static_words

    def words(name):
        config = load_config(ROOT / "config" / f"{name}.yaml")
        return quasi_static_words(quasi_static(config["particles"], config["triaxial"],
                                               config["shear_box"])).split("; both shear boxes")

    triaxial, box = words("paper")
    assert "0.009 1/s, each higher stress at the same inertial number" in triaxial
    assert "0.00911 1/s (the frame's" in box and "same inertial number (its rate raised" in box
    assert "above the 0.001" not in box
    assert all("same inertial number" not in part for part in words("quick"))


def test_measured_drafts_are_merged_on_the_conditions_both_have(tmp_path):
    from analysis.study import measured_comparison

    drafts = pd.DataFrame([{"rake_deg": r, "speed_m_s": 3.0, "depth_m": 0.2,
                            "draft_mean_n": d, "draft_ci95_n": 100.0}
                           for r, d in ((10, 1100.0), (20, 1300.0), (30, 1500.0))])
    # SYNTHETIC measurements: two of the DEM's conditions (written as a user would, 0.20 for
    # 0.2) and one the DEM did not run
    measured = tmp_path / "measured.csv"
    measured.write_text("rake_deg,speed_m_s,depth_m,draft_mean_n\n"
                        "10,3.0,0.20,1000\n30,3,0.2,1200\n25,3.0,0.2,999\n")
    table, summary = measured_comparison(drafts, measured)
    assert table.rake_deg.tolist() == [10, 30]
    assert table.error_fraction.tolist() == pytest.approx([0.10, 0.25])
    assert summary["supplied"] and summary["conditions_compared"] == 2
    assert summary["mean_absolute_error_fraction"] == pytest.approx(0.175)
    _, none = measured_comparison(drafts, None)
    assert not none["supplied"] and "no measured soil-bin data" in none["note"]
