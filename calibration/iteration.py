"""One calibration iteration on disk: micro.json -> runs -> strength.csv -> fit.json.

Folder ``calibration/iter{n}/`` holds everything of iteration n, so a calibration resumes
from where it stopped and its history can be rebuilt from the files alone.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from calibration.loop import Settings, best, converged, propose
from calibration.mohr import fit_envelope
from dempipe.atomic import read_json, write_csv, write_json, write_text
from dempipe.contexts import yade_material


def fit_iteration(strength_path, micro_path, fit_path, *, iteration: int, target: dict,
                  settings: Settings) -> dict:
    """Fit the Coulomb line to one iteration's peaks and judge it against the target."""
    strength = pd.read_csv(strength_path)
    envelope = fit_envelope(strength.confining_pressure_pa, strength.peak_sigma1_pa)
    fit = {
        "iteration": iteration,
        **read_json(micro_path),
        **envelope.as_dict(),
        "peaks": strength[["confining_pressure_pa", "peak_sigma1_pa"]].to_dict(orient="records"),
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


def history_table(fits: list[dict], bond: dict) -> pd.DataFrame:
    """The paper's Table 2 for this calibration: parameters and resulting c, phi per iteration."""
    rows = []
    for fit in fits:
        row = {
            "iteration": fit["iteration"],
            "friction": fit["friction"],
            "bond_strength_scale": fit["bond_strength_scale"],
            "bond_normal_strength_pa": fit["bond_strength_scale"] * bond["normal_strength_pa"],
            "bond_shear_strength_pa": fit["bond_strength_scale"] * bond["shear_strength_pa"],
        }
        for peak in fit["peaks"]:
            row[f"peak_sigma1_pa_at_sigma3_{peak['confining_pressure_pa']:g}_pa"] = peak["peak_sigma1_pa"]
        row.update({key: fit[key] for key in ("cohesion_pa", "cohesion_se_pa",
                                               "friction_angle_deg", "friction_angle_se_deg",
                                               "converged")})
        rows.append(row)
    return pd.DataFrame(rows)


def markdown_table(table: pd.DataFrame) -> str:
    """A plain Markdown table (numbers to four significant figures)."""
    def cell(value):
        return f"{value:.4g}" if isinstance(value, float) else str(value)

    lines = ["| " + " | ".join(table.columns) + " |",
             "|" + "---|" * len(table.columns)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in table.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def write_history(fit_paths, history_csv, history_md, material_path, *, target: dict,
                  settings: Settings, particles: dict, contact: dict, bond: dict) -> dict:
    """History as CSV and Markdown, and the chosen material (best iteration) as JSON."""
    fits = [read_json(p) for p in fit_paths]
    table = history_table(fits, bond)
    write_csv(history_csv, table)
    chosen = best(fits, target, settings)
    write_text(history_md, f"# Calibration history (target: c = {target['cohesion_pa']:.4g} Pa, "
                           f"phi = {target['friction_angle_deg']:.4g} deg; {target['source']})\n\n"
                           + markdown_table(table)
                           + f"\nChosen: iteration {chosen['iteration']}"
                           + (" (converged)\n" if chosen["converged"] else
                              " (NOT converged: closest to the target)\n"))
    micro = {"friction": chosen["friction"], "bond_strength_scale": chosen["bond_strength_scale"]}
    material = {
        "converged": chosen["converged"],
        "iterations": len(fits),
        "chosen_iteration": chosen["iteration"],
        "target": target,
        "cohesion_pa": chosen["cohesion_pa"],
        "friction_angle_deg": chosen["friction_angle_deg"],
        "micro": micro,
        "pfc3d": {**contact, "friction": chosen["friction"],
                  "bond": {**bond,
                           "normal_strength_pa": chosen["bond_strength_scale"] * bond["normal_strength_pa"],
                           "shear_strength_pa": chosen["bond_strength_scale"] * bond["shear_strength_pa"]}},
        "yade": yade_material(particles, contact, bond, micro),
    }
    write_json(material_path, material)
    return material


def chosen_iteration_dir(material_path, calibration_dir) -> Path:
    """The folder of the iteration the calibration chose (see write_history)."""
    return Path(calibration_dir) / f"iter{read_json(material_path)['chosen_iteration']}"
