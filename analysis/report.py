"""The study's report: one self-contained HTML page (figures embedded) from the files on disk.

It holds every figure, the paper's Tables 1-4 analogues (moisture, calibration history of
both engines, model parameters, soil key), the draft grid, the quadratic fit, the analytical
and measured comparisons, and the provenance (config, engine versions, seeds, run times).
"""

from __future__ import annotations

import base64
import json
from collections.abc import Mapping
from pathlib import Path

import jinja2
import pandas as pd
from markupsafe import Markup

from analysis.effects import anova_words, significance_words
from analysis.rupture import DISTURBED_SPEED_FRACTION
from analysis.study import analytic_gaps
from analysis.summary import AGREEMENT_DEG, AGREEMENT_FRACTION
from calibration.iteration import interval_words, straightness_words
from calibration.shear_box import STRENGTH_WINDOW
from calibration.targets import moisture_table, soil_types
from dempipe.atomic import read_json, write_text
from dempipe.naming import readable_number
from dempipe.plan import ENGINES, FIGURE, prefixed
from dempipe.render import TEMPLATE_DIR

# The page (templates/report/report.html.j2) escapes every string it is given; the pieces
# built here are Markup, escaped as they are made.
PAGE = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR / "report")),
                          autoescape=True, undefined=jinja2.StrictUndefined)


def _table(frame: pd.DataFrame) -> Markup:
    """A table in a box of its own width: a wide one scrolls inside it, not the page."""
    return Markup('<div class="wide">{}</div>').format(Markup(frame.to_html(
        index=False, float_format=readable_number, border=0, na_rep="")))


def _figure(name: str, path: Path, caption: str) -> Markup:
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return Markup('<figure id="{0}"><img alt="{0}" src="data:image/png;base64,{1}">'
                  "<figcaption>{2}</figcaption></figure>").format(name, data, caption)


def _section(title: str, *parts) -> dict:
    return {"title": title, "parts": parts}


def _note(text: str) -> Markup:
    return Markup('<p class="note">{}</p>').format(text)


def _paragraph(text: str) -> Markup:
    return Markup("<p>{}</p>").format(text)


def _pre(text: str) -> Markup:
    return Markup("<pre>{}</pre>").format(text)


def _parameters(materials: dict) -> pd.DataFrame:
    """Table 3 analogue: the calibrated model parameters of both engines, one row each."""
    rows = []
    for engine, material in materials.items():
        model = material["yade"] if engine == "yade" else material["liggghts"]
        for key, value in model.items():
            rows.append({"engine": engine, "parameter": key, "value": value})
    return pd.DataFrame(rows)


DRAFT_NOTE = ("Each pass's draft is the mean of -Fx while the tool's front lies between the "
              "tool's length plus its rupture distance from the near wall and its rupture "
              "distance from the far wall (rupture_distance_m: how far ahead of the tool at "
              "least half the spheres in its path move faster than "
              f"{100 * DISTURBED_SPEED_FRACTION:g} % of its speed, "
              "measured mid-pass). With several beds (replicates) the 95 % interval is "
              "t(0.975, n - 1) standard errors of the beds' drafts; with one, it comes from "
              "the force series' effective sample size.")
BOUNDARY_WORDS = {"walls": "between walls", "periodic": "periodic cell"}
# the LIGGGHTS calibration's test (liggghts_soil.calibration_test), as its row and its check name it
LIGGGHTS_TEST_WORDS = {"shear_box": "shear box", "triaxial": "triaxial cell"}
CHECK_WORDS = {"shear_box": "the bin's soil as its box calibrated it, in a periodic triaxial cell",
               "triaxial": "the bin's soil as its cell calibrated it, on seeds the calibration did not use"}
AGREEMENT_NOTE = (
    f"Differences from the YADE triaxial test (agreed: within {AGREEMENT_DEG:g} deg and "
    f"{100 * AGREEMENT_FRACTION:g} % of c). The YADE "
    "shear box tests the same material in plane strain on a plane it imposes, where the "
    "triaxial specimen chooses its own under axisymmetric loading, and its specimen lies "
    "between rigid frames: a box reads a higher phi than a triaxial "
    "test on dense packings, and a steeper line meets the axis lower, so its c differs too. "
    "Measured (docs/physics.md, \"Where the box's gap comes from\"): the calibration's "
    "own specimens loaded in plane strain (triaxial.loading plane_strain) read phi 14.6 "
    "+- 3.1 deg higher on the paper config's soil, of the 1600-sphere box's 22.1 +- 3.9, "
    "and 7.0 +- 1.4 of 18.2 +- 2.5 on Table 2's, where the frames' edges add 3.7 +- 2.3 deg (the "
    "row across the box's plane above takes their part out) and the box's imposed plane "
    "and size the rest. "
    "Its size moves its phi as well: on the paper config's calibrated soil a box of twice "
    "its 1600 spheres read phi 7.5 +- 4.2 deg lower, the plane-strain cell's within -0.06 "
    "+- 3.42 deg, nearer the triaxial's (8.9 +- 5.1 deg "
    "on an earlier soil; docs/physics.md, measured with yade_shear_box in "
    "size_study.tests). ")
# what the LIGGGHTS rows of that table compare, by the LIGGGHTS calibration's test
LIGGGHTS_AGREEMENT_NOTE = {
    "shear_box": (
        "The LIGGGHTS box tests the bin's soil, another contact model calibrated to the "
        "same target; its difference is that of the two calibrations' outcomes. The LIGGGHTS "
        "triaxial row is that same soil in the test the target was measured with (a periodic "
        "cell at the YADE triaxial's stresses and rates): where it lies below the "
        "target, the bin's soil matches the target as a shear box reads it, not as a triaxial "
        "test does, and the passes run the weaker soil (measured on the paper config's box "
        "soil with CDT rolling friction: phi 14.4 +- 4.5 deg and c 75 +- 15 % below the YADE "
        "triaxial's; on Table 2's, phi 11.4 +- 2.0 deg below; docs/physics.md, \"The bin's "
        "soil in a triaxial cell\")."),
    "triaxial": (
        "The LIGGGHTS cell row is the bin's soil, another contact model, calibrated to the "
        "same target in the test the target was measured with (a periodic cell at the YADE "
        "triaxial's stresses and rates); its difference is that of the two "
        "calibrations' outcomes. Its check is the same soil on seeds the calibration did not "
        "use: a second draw, whose difference is the calibration's own scatter."),
}


PEAK_AGREEMENT_COLUMNS = [
    "confining_pressure_pa", "yade_specimens", "yade_mean_peak_sigma1_pa",
    "yade_mean_peak_sigma1_ci95_pa", "liggghts_specimens", "liggghts_mean_peak_sigma1_pa",
    "liggghts_mean_peak_sigma1_ci95_pa", "difference_fraction", "difference_ci95_fraction",
    "p_value"]
PEAK_AGREEMENT_NOTE = (
    "Peak sigma1 at each confining pressure: the YADE material's specimens (the chosen round) "
    "and the bin's soil in the triaxial cell (the check's specimens, with the calibration's when "
    "it calibrated in the cell), each mean with its 95 % interval, and the bin's soil's "
    "difference as a fraction of YADE's mean with its Welch 95 % interval and p. Two Coulomb "
    "lines that agree in c and phi can differ between the stresses they were fitted through.")


# how each calibration read its specimens' strengths: YADE's, and LIGGGHTS's by its test
STRENGTH_READING = {
    "yade": "peak sigma1",
    "liggghts_shear_box": "peaks of their shear curves' moving means over "
                          f"{STRENGTH_WINDOW['liggghts']:.0%} of the records",
    "liggghts_triaxial": "peak sigma1 of their curves' moving means over "
                         f"{STRENGTH_WINDOW['liggghts']:.0%} of the records",
}


def _estimate(calibration: dict, engine: str, converged_key: str) -> dict:
    """One engine's calibrated c and phi with their 95 % intervals, and what they mean."""
    specimens = calibration["specimens_per_fit"][engine]
    reading = STRENGTH_READING["yade" if engine == "yade" else f"liggghts_{calibration['liggghts_test']}"]
    interval = "the 95 % intervals " + interval_words(
        calibration[f"{engine}_interval_within_tolerance"],
        calibration[f"{engine}_specimens_for_tolerance"], specimens)
    return {
        "cohesion_pa": calibration[f"{engine}_cohesion_pa"],
        "cohesion_ci95_pa": calibration[f"{engine}_cohesion_ci95_pa"],
        "friction_angle_deg": calibration[f"{engine}_friction_angle_deg"],
        "friction_angle_ci95_deg": calibration[f"{engine}_friction_angle_ci95_deg"],
        "note": ("converged" if calibration[converged_key] else "NOT converged: closest iteration")
                + f"; fit through {specimens} specimens' {reading}; {interval}; the line: "
                + straightness_words(calibration[f"{engine}_lack_of_fit"]),
    }


# a granular test is usually taken as quasi-static below this inertial number
QUASI_STATIC_INERTIAL_NUMBER = 1e-3


def quasi_static_words(quasi_static: dict) -> str:
    """How fast each virtual test loaded its specimens: its inertial number at its lowest
    stress, its limit and its rate, and whether it is past where a test counts as quasi-static."""
    words = {"triaxial": ("the YADE triaxial", "its lowest confining pressure",
                          "an axial strain rate", ""),
             "shear_box": ("both shear boxes", "their lowest normal stress", "a nominal shear rate",
                           " (the frame's speed over the specimen's height; the band it shears "
                           "in is thinner, so sheared faster)")}
    parts = []
    for name, test in quasi_static.items():
        who, stress, rate, rate_note = words[name]
        past = (f", above the {QUASI_STATIC_INERTIAL_NUMBER:g} under which a test is usually "
                "taken as quasi-static" if test["inertial_number"] > QUASI_STATIC_INERTIAL_NUMBER
                else "")
        higher = (", each higher stress at the same inertial number (its rate raised with the "
                  "root of the stress)" if test["rate_with_stress"] == "equal_inertial_number"
                  else "")
        parts.append(f"{who} ran at inertial number {test['inertial_number']:.2g} (limit "
                     f"{test['max_inertial_number']:g}) at {stress}, "
                     f"{test['at_stress_pa']:g} Pa, at {rate} of {test['rate_1_s']:.3g} 1/s"
                     f"{rate_note}{past}{higher}")
    return "Loading rate: " + "; ".join(parts) + "."


# how the LIGGGHTS triaxial cells are pressed at the compaction stress
# (liggghts_soil.cell_compaction) and loaded (cell_loading_axis)
CELLS_PRESSED = {"isotropic": "from all sides",
                 "plate": "along one axis as the plate presses the bed, after 4 kPa (at most "
                          "half the stress) from all sides"}
CELLS_LOADED = {"z": "along the axis they were pressed along",
                "x": "across the axis they were pressed along, as the tool pushes the bed"}
COMPACTION_PATH_NOTE = {
    "isotropic": (
        " This soil's strength follows the path: on the paper config's soil, cells pressed along "
        "one axis as the plate presses the bed and loaded along it read a third of the cohesion "
        "of cells pressed from all sides, and loaded across it, as the tool pushes the bed, two "
        "thirds (c = 2360 +- 483 and 4555 +- 308 Pa against 6944 +- 593 Pa; docs/physics.md, "
        "\"The cell compacted as the bed is\"), so the bed is not shown to hold the calibrated "
        "soil."),
    "plate": (
        " The cells follow the bed's path, where this soil's strength depends on it "
        "(docs/physics.md, \"The cell compacted as the bed is\"). They leave out that the bed "
        "lies under its own weight before the plate comes, and the packings differ as above."),
}


def _cell_path_words(soil: dict, lateral_ratio: list[float] | None) -> str:
    """How the cells were pressed and loaded, and what their sides carried at compaction."""
    k0 = (f" (their sides then at K0 = {lateral_ratio[0]:.2f}-{lateral_ratio[1]:.2f} of its "
          f"stress)" if lateral_ratio else "")
    return (f"; pressed {CELLS_PRESSED[soil['cell_compaction']]}{k0}, loaded "
            f"{CELLS_LOADED[soil['cell_loading_axis']]}")


def pressed_words(test: str, compaction: str) -> str:
    """How the LIGGGHTS calibration's specimens (``test``) and the cells were pressed."""
    cells = CELLS_PRESSED[compaction]
    if test == "shear_box":
        return (f"its calibration's box specimens by their lid, along one axis too, the "
                f"triaxial check's cells {cells}")
    return f"its calibration's and check's cells {cells}"


def bed_words(soil_bin: dict, cell_porosity: list[float], test: str, soil: dict) -> str:
    """Where the bed's figures are measured, its packing beside the cells' the bin's soil was
    checked in, and how each was pressed (``test``: the LIGGGHTS calibration's; ``soil``: its
    ``liggghts_soil``)."""
    low, high = cell_porosity
    compaction = soil["cell_compaction"]
    return (f"Bulk density, packing fraction and porosity are the bed's interior's: one largest "
            f"diameter clear of its floor, its surface and every side wall, where a core sampler "
            f"would go (the density correction brings this to the target). Across the whole bin "
            f"area the core holds {soil_bin['core_packing_fraction']:.3f} solid, less by the "
            f"looser layer the spheres pack against a flat wall. The bin's soil in its "
            f"triaxial cells consolidated to porosity {low:.3f}-{high:.3f}; this bed's interior "
            f"holds {soil_bin['porosity']:.3f}. At the compaction stress the bed was pressed by "
            f"a plate, {pressed_words(test, compaction)}; the cells were loaded "
            f"{CELLS_LOADED[soil['cell_loading_axis']]}." + COMPACTION_PATH_NOTE[compaction])


def _duration(seconds: float) -> str:
    """Engine time in words: whole hours from 10 h, tenths of an hour from 1 h, else minutes."""
    hours = seconds / 3600
    if hours >= 10:
        return f"{hours:.0f} h"
    return f"{hours:.1f} h" if hours >= 1 else f"{seconds / 60:.0f} min"


def _size_study(study: dict, table_path) -> dict:
    """The size study's fits and, per test, what doubling the config's specimen does."""
    verdicts = pd.DataFrame([{"test": test, **entry} for test, entry in study["tests"].items()])
    words = []
    for test, entry in study["tests"].items():
        if not entry["resolved"]:
            words.append(f"{test}: doubling {entry['particles']} particles moved c by "
                         f"{entry['cohesion_change_pa']:.0f} +- {entry['cohesion_change_ci95_pa']:.0f} Pa "
                         f"and phi by {entry['friction_angle_change_deg']:.2f} +- "
                         f"{entry['friction_angle_change_ci95_deg']:.2f} deg: the intervals are "
                         "wider than the tolerance, so these specimens cannot show whether they "
                         "are representative. Narrowing them to it would take about "
                         f"{entry['specimens_per_stress_to_resolve']} specimens per stress at "
                         f"each size, {_duration(entry['engine_time_to_resolve_s'])} of "
                         "engine time (projected from these runs' own times; an upper "
                         "estimate).")
        else:
            words.append(f"{test}: {entry['particles']} particles are "
                         + ("" if entry["representative"] else "NOT ") + "representative.")
    return _section(f"Representative specimens (size study, {study['micro_parameters']})",
                    _table(pd.read_csv(table_path)), _table(verdicts),
                    *[_note(text) for text in words])


def _effects_section(effects: dict) -> dict:
    """Does rake matter, does speed: the grid's blocked analysis of variance, then the paired
    effects, and what they say."""
    parts = [_note(anova_words(entry)) for entry in effects["blocked_anova"]]
    for name, factor, unit in (("rake_effect", "rake_deg", "deg"), ("speed_effect", "speed_m_s", "m/s")):
        entries = effects[name]
        parts.append(_note(significance_words(entries, factor, unit)))
        if entries:
            parts.append(_table(pd.DataFrame(entries)))
    return _section("Does rake matter? Effects on draft with their 95 % intervals", *parts)


def build_report(inputs: Mapping[str, str], *, captions: dict[str, str]) -> str:
    """The page as a string. ``inputs`` are the report rule's named inputs
    (``dempipe.plan.Plan.report_inputs`` and the config file); ``captions``: figure name ->
    caption."""
    summary = read_json(inputs["summary"])
    calibration = summary["calibration"]
    fit = read_json(inputs["fit"])
    measured_summary = read_json(inputs["measured_summary"])
    size_study_table = inputs.get("size_study_table")
    strengths = pd.DataFrame([
        {"source": "target", "cohesion_pa": calibration["target_cohesion_pa"],
         "friction_angle_deg": calibration["target_friction_angle_deg"],
         "note": f"{calibration['target_source']}; converged means {calibration['converged_means']}"},
        {"source": f"YADE triaxial (bonded, {BOUNDARY_WORDS[calibration['yade_triaxial_boundary']]})",
         **_estimate(calibration, "yade", "converged")},
        {"source": f"LIGGGHTS {LIGGGHTS_TEST_WORDS[calibration['liggghts_test']]} (hysteresis soil)",
         **_estimate(calibration, "liggghts", "liggghts_converged")},
        {"source": "LIGGGHTS triaxial (check)",
         **{key: calibration["liggghts_triaxial"][key] for key in (
             "cohesion_pa", "cohesion_ci95_pa", "friction_angle_deg", "friction_angle_ci95_deg")},
         "note": "{}: fit through {} specimens' peak sigma1 (moving means over {:.0%} of the records), "
                 "porosity {:.3f}-{:.3f} consolidated, {} of them still rising at the end{}".format(
                     CHECK_WORDS[calibration["liggghts_test"]],
                     calibration["liggghts_triaxial"]["specimens"], STRENGTH_WINDOW["liggghts"],
                     *calibration["liggghts_triaxial"]["porosity_consolidated"],
                     calibration["liggghts_triaxial"]["peaks_at_end"],
                     _cell_path_words(calibration["liggghts_soil"],
                                      calibration["liggghts_triaxial"]["compaction_lateral_ratio"]))},
        {"source": "YADE shear box (check)", "cohesion_pa": calibration["shear_box_cohesion_pa"],
         "cohesion_ci95_pa": calibration["shear_box_cohesion_ci95_pa"],
         "friction_angle_deg": calibration["shear_box_friction_angle_deg"],
         "friction_angle_ci95_deg": calibration["shear_box_friction_angle_ci95_deg"],
         "note": f"calibrated YADE material; fit through {calibration['shear_box_specimens']} "
                 "boxes' peaks"},
        {"source": "YADE shear box, across its plane",
         **{key: calibration["shear_box_across_plane"][key] for key in (
             "cohesion_pa", "cohesion_ci95_pa", "friction_angle_deg", "friction_angle_ci95_deg")},
         "note": "the same peaks less the frames' edges' part, {:.0%}-{:.0%} of them".format(
             *calibration["shear_box_across_plane"]["edge_share_at_peak"])},
    ], columns=["source", "cohesion_pa", "cohesion_ci95_pa", "friction_angle_deg",
                "friction_angle_ci95_deg", "note"])
    figure_html = [_figure(name, Path(path), captions[name])
                   for name, path in prefixed(inputs, FIGURE).items()]
    if fit["fitted"]:
        fit_parts = [_table(pd.DataFrame([{"term": t, "coefficient": c,
                                           "ci95_low": fit["coefficient_ci95"][t][0],
                                           "ci95_high": fit["coefficient_ci95"][t][1]}
                                          for t, c in fit["coefficients"].items()])),
                     _paragraph(f"R² = {fit['r_squared']:.4f} over {fit['points']} conditions "
                                f"({fit['units']}).")]
        for name in ("rake", "speed"):
            test = fit[f"{name}_terms_f_test"]
            if test:
                fit_parts.append(_paragraph(
                    f"F-test that the {name} terms ({', '.join(test['terms'])}) are zero: "
                    f"F({test['df_num']}, {test['df_denom']}) = {test['f']:.3g}, "
                    f"p = {test['p_value']:.3g}."))
    else:
        fit_parts = [_note(f"No quadratic fit at {fit['depth_m']:g} m: {fit['reason']}.")]
    measured = pd.read_csv(inputs["measured"])
    measured_html = (_table(measured) if measured_summary["supplied"] else
                     _note(measured_summary["note"] + ": the DEM is shown without measured drafts."))
    performance = pd.DataFrame([{"stage": stage, **entry} for stage, entry in summary["performance"].items()])
    sections = [
        _section("Strength: target and both engines", _table(strengths),
                 _table(pd.DataFrame(calibration["test_agreement"], columns=[
                     "test", "friction_angle_difference_deg", "friction_angle_difference_ci95_deg",
                     "cohesion_difference_fraction", "cohesion_difference_ci95_fraction", "agreed"])),
                 _note(AGREEMENT_NOTE + LIGGGHTS_AGREEMENT_NOTE[calibration["liggghts_test"]]),
                 _table(pd.DataFrame(calibration["peak_agreement"], columns=PEAK_AGREEMENT_COLUMNS)),
                 _note(PEAK_AGREEMENT_NOTE),
                 _note(quasi_static_words(calibration["quasi_static"]))),
        _section("Figures", *figure_html),
        *([_size_study(summary["size_study"], size_study_table)] if size_study_table else []),
        _section("Table 1: soil moisture (paper's samples)", _table(moisture_table())),
        *[_section(f"Table 2: calibration history, {engine}",
                   _table(pd.read_csv(inputs[f"history_{engine}"]))) for engine in ENGINES],
        _section("Table 3: model parameters",
                 _table(_parameters({e: read_json(inputs[f"material_{e}"]) for e in ENGINES}))),
        _section("Table 4: soil key", _table(soil_types().reset_index())),
        _section("Soil bin", _table(pd.DataFrame([summary["soil_bin"]])),
                 _note(bed_words(summary["soil_bin"],
                                 calibration["liggghts_triaxial"]["porosity_consolidated"],
                                 calibration["liggghts_test"], calibration["liggghts_soil"]))),
        _section("Draft grid", _note(DRAFT_NOTE), _table(pd.read_csv(inputs["drafts"]))),
        _section("Quadratic fit of draft over speed and rake", *fit_parts),
        _effects_section(read_json(inputs["effects"])),
        _section("Analytical models beside the DEM",
                 _note("The sweep is a buried wide blade (the wings) on a narrow tine (the shank): "
                       "Godwin's tine plus wings is the model made for it; the Reece and "
                       "McKyes-Ali wedges are for blades that reach the surface. Each model is "
                       "fed the target's strength and the bin soil's own (the LIGGGHTS "
                       "calibration's c and phi). Each gap is the DEM's draft over the model's, "
                       "minus one, averaged over the conditions, beside its lowest and highest "
                       "condition; its 95 % half-width comes from the DEM's intervals alone "
                       "(averaged, as for conditions that share their beds and err together), "
                       "the models' c and phi taken as exact."),
                 _table(analytic_gaps(pd.read_csv(inputs["analytic"]))),
                 _table(pd.read_csv(inputs["analytic"]))),
        _section("Measured soil-bin draft", measured_html),
        _section("Provenance: engines, seeds, run times",
                 _table(pd.DataFrame([{"engine": k, "version": v} for k, v in summary["engines"].items()])),
                 _table(performance)),
        _section("Configuration", _pre(Path(inputs["config_file"]).read_text())),
        _section("Summary (summary.json)", _pre(json.dumps(summary, indent=1))),
    ]
    return PAGE.get_template("report.html.j2").render(config=summary["config"], sections=sections)


def write_report(out, inputs: Mapping[str, str], **kwargs) -> None:
    write_text(out, build_report(inputs, **kwargs))
