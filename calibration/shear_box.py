"""Direct shear box runs with the calibrated material: render, summarise, Coulomb fit."""

from __future__ import annotations

import pandas as pd

from calibration.mohr import fit_coulomb
from dempipe.atomic import read_json, read_table, write_csv, write_json
from dempipe.contexts import shear_box_context, yade_material
from dempipe.stage import render_input

SHEAR_COLUMNS = ("shear_displacement_m", "tau_pa", "normal_stress_pa", "normal_displacement_m",
                 "intact_bonds")


def render_shear_box(material_path, out, *, seed: int, particles: dict, contact: dict,
                     bond: dict, shear_box: dict, triaxial: dict, normal_stress: float) -> None:
    micro = read_json(material_path)["micro"]
    material = yade_material(particles, contact, bond, micro)
    render_input("yade/shear_box.py.j2", shear_box_context(seed, particles, material, shear_box,
                                                           triaxial, normal_stress), out)


def read_shear_curve(path) -> pd.DataFrame:
    return read_table(path, SHEAR_COLUMNS, "shear-box curve")


def summarise_shear(curve: pd.DataFrame, applied_normal_stress: float) -> dict:
    """Peak shear stress, the normal stress acting then, and where the peak came."""
    peak = curve.tau_pa.idxmax()
    return {
        "applied_normal_stress_pa": applied_normal_stress,
        "peak_tau_pa": float(curve.tau_pa[peak]),
        "normal_stress_at_peak_pa": float(curve.normal_stress_pa[peak]),
        "shear_displacement_at_peak_m": float(curve.shear_displacement_m[peak]),
        "max_normal_displacement_m": float(curve.normal_displacement_m.max()),
        "bonds_initial": int(curve.intact_bonds.iloc[0]),
        "bonds_final": int(curve.intact_bonds.iloc[-1]),
    }


def tabulate_shear(curve_paths: dict, table_path, fit_path) -> dict:
    """One row per normal stress; the Coulomb line through the peaks (at their normal stress)."""
    rows = [summarise_shear(read_shear_curve(path), stress) for stress, path in curve_paths.items()]
    table = pd.DataFrame(rows).sort_values("applied_normal_stress_pa", ignore_index=True)
    write_csv(table_path, table)
    fit = fit_coulomb(table.normal_stress_at_peak_pa, table.peak_tau_pa).as_dict()
    write_json(fit_path, fit)
    return fit
