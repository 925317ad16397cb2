"""One calibration iteration on disk: micro.json -> runs -> strength.csv -> fit.json.

Folder ``results/calibrations/<engine>/<key>/iter{n}/`` holds everything of iteration n, so a calibration
resumes from where it stopped and its history can be rebuilt from the files alone. One loop
serves both engines; only the virtual test differs (``test``): triaxial tests, Mohr circles
and their envelope (YADE's, or LIGGGHTS's cell), or LIGGGHTS's direct shear box (peak shear
stress against normal stress).
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from calibration.loop import (Settings, best, converged, interval_within_tolerance, propose,
                              specimens_for_tolerance)
from calibration.materials import micro_of, yade_material
from calibration.peaks import (CHANGE_COLUMNS, EXTRA_PEAK_COLUMNS, PEAK_COLUMNS, change_between,
                              fit_peaks, straightness)
from dempipe.atomic import read_json, write_csv, write_json, write_text
from dempipe.naming import readable_number
from dempipe.soil_model import liggghts_material


def fit_iteration(strength_path, micro_path, fit_path, *, engine: str, test: str,
                  iteration: int, target: dict, settings: Settings) -> dict:
    """Fit the Coulomb line to one iteration's peaks and judge it against the target;
    ``test``: triaxial or shear_box."""
    strength = pd.read_csv(strength_path)
    envelope = fit_peaks(strength, test)
    fit = {
        "engine": engine,
        "test": test,
        "iteration": iteration,
        **read_json(micro_path),
        **envelope.as_dict(),
        "lack_of_fit": straightness(strength, test, envelope),
        "peaks": strength[[*PEAK_COLUMNS[test], *EXTRA_PEAK_COLUMNS[test]]].to_dict(orient="records"),
        "target_cohesion_pa": target["cohesion_pa"],
        "target_friction_angle_deg": target["friction_angle_deg"],
    }
    fit["converged"] = converged(fit, target, settings)
    write_json(fit_path, fit)
    return fit


def write_next_micro(fit_paths, micro_path, *, target: dict, settings: Settings) -> dict:
    micro = propose([read_json(p) for p in fit_paths], target, settings)
    write_json(micro_path, micro)
    return micro


def model_parameters(engine: str, micro: dict, sections: dict) -> dict:
    """The engine's contact-model parameters for micro-parameters (the material file's part)."""
    if engine == "yade":
        bond = sections["bond"]
        scale = micro["strength_scale"]
        return {
            "pfc3d": {**sections["contact"], "friction": micro["friction"],
                      "bond": {**bond, "normal_strength_pa": scale * bond["normal_strength_pa"],
                               "shear_strength_pa": scale * bond["shear_strength_pa"]}},
            "yade": yade_material(sections["particles"], sections["contact"], bond, micro),
        }
    return {"liggghts": liggghts_material(sections["contact"], sections["liggghts_soil"], micro)}


def _parameter_columns(engine: str, micro: dict, sections: dict) -> dict:
    model = model_parameters(engine, micro, sections)
    if engine == "yade":
        bond = model["pfc3d"]["bond"]
        return {"bond_normal_strength_pa": bond["normal_strength_pa"],
                "bond_shear_strength_pa": bond["shear_strength_pa"]}
    soil = model["liggghts"]
    return {key: soil[key] for key in ("friction", "rolling_friction", "plasticity_depth",
                                       "compaction_stress_pa")}


def history_table(fits: list[dict], engine: str, test: str, sections: dict) -> pd.DataFrame:
    """The paper's Table 2 for this calibration: parameters and resulting c, phi per iteration,
    and how far each iteration moved c and phi from the one before, with 95 % intervals, on
    the specimens both ran (calibration.peaks.change_between; blank where none are shared)."""
    load, peak = PEAK_COLUMNS[test]
    rows = []
    for before, fit in zip([{}, *fits], fits):
        micro = micro_of(fit)
        row = {"iteration": fit["iteration"], **micro, **_parameter_columns(engine, micro, sections)}
        # the mean peak of the specimens at each stress
        peaks_table = pd.DataFrame(fit["peaks"])
        peaks = peaks_table.groupby(load, sort=True)[peak].mean()
        for stress, value in peaks.items():
            row[f"{peak}_at_{load}_{stress:.6g}"] = value
        if "peak_at_end" in peaks_table.columns:
            # specimens whose shear stress still rose at the limit displacement (no peak)
            row["peaks_at_end"] = int(peaks_table.peak_at_end.sum())
        row.update({key: fit.get(key, float("nan")) for key in (
            "points", "cohesion_pa", "cohesion_ci95_pa", "friction_angle_deg",
            "friction_angle_ci95_deg", "converged")})
        change = change_between(before, fit) or {}
        row.update({key: change.get(key, float("nan")) for key in CHANGE_COLUMNS})
        rows.append(row)
    return pd.DataFrame(rows)


def tolerance_words(settings: Settings, target_cohesion: float) -> str:
    """What converged means for this target, in the units a researcher checks."""
    fraction = f"{100 * settings.cohesion_tolerance_fraction:g} % of c"
    tolerance = settings.cohesion_tolerance_pa(target_cohesion)
    rule = (fraction if tolerance > settings.cohesion_floor_pa
            else f"the {settings.cohesion_floor_pa:g} Pa floor, not {fraction}")
    within = (f"c within +- {tolerance:.4g} Pa ({rule}) and phi within "
              f"+- {settings.friction_angle_tolerance_deg:g} deg")
    return f"the 95 % intervals of {within} of the target" if settings.interval_required else within


def interval_words(inside: bool, needed: int | None, specimens: int) -> str:
    """Whether a calibration's 95 % intervals lie inside the tolerance, and if not, how many
    specimens would narrow them to its width (``loop.specimens_for_tolerance``) or, when the
    fit has that many already, that its estimate's offset carries them outside."""
    if inside:
        return "lie inside the tolerance"
    if needed is None:
        return "do NOT lie inside the tolerance"
    if needed > specimens:
        return ("do NOT lie inside the tolerance; at this scatter about "
                f"{needed} specimens would narrow them to it")
    return ("do NOT lie inside the tolerance: they are as narrow as it (about "
            f"{needed} specimens would do), but the estimate sits off the target, so they reach "
            "beyond it")


# below this p the lack-of-fit test says the peaks' means bend off the Coulomb line
LACK_OF_FIT_P = 0.05


def straightness_words(entry: dict | None) -> str:
    """Whether the Coulomb line fits the peaks' means at each stress (``mohr.lack_of_fit``),
    with the stress whose mean lies furthest off it for its interval."""
    if entry is None:
        return "its straightness is not tested (that takes three stresses, with repeats)"
    # through three stresses every offset is as far off as the others for its interval (the
    # test has one degree of freedom), so ties go to the largest in pascals
    worst = max(entry["offsets"], key=lambda o: (
        round(abs(o["offset_pa"]) / max(o["offset_ci95_pa"], 1e-9), 2), abs(o["offset_pa"])))
    where = (f"the {readable_number(worst['stress_pa'])} Pa peaks' mean "
             f"{abs(worst['offset_pa']):.0f} +- {worst['offset_ci95_pa']:.0f} Pa "
             f"{'above' if worst['offset_pa'] > 0 else 'below'} it")
    test = (f"lack of fit F({entry['lack_dof']}, {entry['pure_dof']}) = {entry['f']:.3g}, "
            f"p = {entry['p_value']:.2g}")
    if entry["p_value"] < LACK_OF_FIT_P:
        return (f"the peaks bend off it ({test}; {where}): c and phi are the line's through "
                "the stresses tested, not the strength at each")
    # not a proof of straightness: with few specimens at a stress a bend goes unresolved
    return f"no bend off it is resolved ({test}; {where})"


def _cell(value):
    """A history table's cell for a reader: numbers to four figures, blank where a round has
    no value (round 0 has no change from a round before)."""
    if not isinstance(value, float):
        return value
    return "" if math.isnan(value) else readable_number(value)


def write_history(fit_paths, history_csv, history_md, material_path, *, engine: str, test: str,
                  target: dict, settings: Settings, sections: dict) -> dict:
    """History as CSV and Markdown, and the chosen material (best iteration) as JSON.

    ``sections``: the config sections the engine's model is built from (yade: particles,
    contact, bond; liggghts: contact, liggghts_soil)."""
    fits = [read_json(p) for p in fit_paths]
    table = history_table(fits, engine, test, sections)
    write_csv(history_csv, table)
    chosen = best(fits, target, settings)
    inside = interval_within_tolerance(chosen, target, settings)
    needed = specimens_for_tolerance(chosen, target, settings)
    converged_means = tolerance_words(settings, target["cohesion_pa"])
    write_text(history_md, f"# {engine} calibration history ({test} test; "
                           f"target: c = {target['cohesion_pa']:.4g} Pa, "
                           f"phi = {target['friction_angle_deg']:.4g} deg; {target['source']}; "
                           f"converged: {converged_means})\n\n"
                           + table.map(_cell).to_markdown(index=False, disable_numparse=True)
                           + "\n"
                           + f"\nChosen: iteration {chosen['iteration']}"
                           + (" (converged)" if chosen["converged"] else
                              " (NOT converged: closest to the target)")
                           + f": c = {chosen['cohesion_pa']:.0f} +- {chosen['cohesion_ci95_pa']:.0f} Pa, "
                           f"phi = {chosen['friction_angle_deg']:.4g} +- "
                           f"{chosen['friction_angle_ci95_deg']:.2f} deg (95 % intervals of the "
                           f"fit through {chosen['points']} specimens' peaks); the intervals "
                           + interval_words(inside, needed, chosen["points"])
                           + ". The line: " + straightness_words(chosen["lack_of_fit"]) + ".\n")
    micro = micro_of(chosen)
    material = {
        "engine": engine,
        "test": test,
        "converged": chosen["converged"],
        "iterations": len(fits),
        "chosen_iteration": chosen["iteration"],
        "target": target,
        # what converged means: |c - target| and |phi - target| at most these
        "cohesion_tolerance_pa": settings.cohesion_tolerance_pa(target["cohesion_pa"]),
        "friction_angle_tolerance_deg": settings.friction_angle_tolerance_deg,
        "converged_means": converged_means,
        "cohesion_pa": chosen["cohesion_pa"],
        "friction_angle_deg": chosen["friction_angle_deg"],
        "cohesion_ci95_pa": chosen["cohesion_ci95_pa"],
        "friction_angle_ci95_deg": chosen["friction_angle_ci95_deg"],
        "specimens": chosen["points"],
        "interval_within_tolerance": inside,
        # specimens whose fit would have half-widths at the tolerance (loop.specimens_for_tolerance)
        "specimens_for_tolerance": needed,
        # whether the Coulomb line fits the peaks' means at each stress (mohr.lack_of_fit)
        "lack_of_fit": chosen["lack_of_fit"],
        # the chosen round's specimens: stress, seed and peak (its fit.json's)
        "peaks": chosen["peaks"],
        "micro": micro,
        **model_parameters(engine, micro, sections),
    }
    write_json(material_path, material)
    return material


def chosen_iteration_dir(material_path, calibration_dir) -> Path:
    """The folder of the iteration the calibration chose (see write_history)."""
    return Path(calibration_dir) / f"iter{read_json(material_path)['chosen_iteration']}"
