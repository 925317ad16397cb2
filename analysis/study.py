"""The study's tables beyond the draft grid: the quadratic response surface of draft over
speed and rake (Fig. 14), the analytical models at every condition, and the comparison with
the user's soil-bin measurements.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from analysis.analytic import asabe_d497_draft, mckyes_ali_draft, reece_draft, sweep_draft
from analysis.effects import FACTORS, blocked_anova, effects
from dempipe.atomic import read_json, read_table, write_csv, write_json
from dempipe.sweep import GRID

D497_IMPLEMENTS = ("field_cultivator_primary", "field_cultivator_secondary")
MEASURED_COLUMNS = (*GRID, "draft_mean_n")
NO_MEASUREMENT = "no measured soil-bin data supplied (config key measurements)"


def fit_quadratic(table: pd.DataFrame, depth: float) -> dict:
    """Draft at one depth as a full quadratic in speed v and rake beta (the paper's
    "parabolic" dependence): b0 + b1 v + b2 beta + b3 v^2 + b4 beta^2 + b5 v beta, ordinary
    least squares over the conditions' mean drafts, with 95 % coefficient intervals and
    F-tests that the rake terms (all holding beta) and the speed terms (all holding v) are
    zero; the error is the residual about the surface. With one of the two held constant it
    is a parabola in the other; with fewer distinct values than a term needs the fit is not
    made and the reason is returned."""
    rows = table[np.isclose(table.depth_m, depth)]
    v, beta, y = (rows[c].to_numpy(float) for c in ("speed_m_s", "rake_deg", "draft_mean_n"))
    columns = {"1": np.ones_like(v)}
    for name, x in (("v", v), ("beta", beta)):
        if len(np.unique(x)) >= 3:
            columns.update({name: x, f"{name}^2": x**2})
        elif len(np.unique(x)) == 2:
            columns[name] = x
    if "v" in columns and "beta" in columns and len(rows) > len(columns):
        columns["v*beta"] = v * beta
    design = np.column_stack(list(columns.values()))
    result = {"depth_m": depth, "points": int(len(rows)), "terms": list(columns),
              "units": "draft in N, v in m/s, beta in deg"}
    if len(rows) <= design.shape[1] or not any("^2" in t for t in columns):
        return {**result, "fitted": False, "coefficients": {}, "r_squared": None,
                "reason": f"{len(rows)} conditions with {len(np.unique(v))} speeds and "
                          f"{len(np.unique(beta))} rake angles cannot fix a quadratic"}
    import statsmodels.api as sm  # seconds to import: only the job that fits pays for it

    model = sm.OLS(y, design).fit()
    names = list(columns)
    return {**result, "fitted": True, "coefficients": dict(zip(names, map(float, model.params))),
            "coefficient_ci95": {n: [float(lo), float(hi)]
                                 for n, (lo, hi) in zip(names, model.conf_int(0.05))},
            "r_squared": float(model.rsquared), "residual_dof": int(model.df_resid),
            "rake_terms_f_test": _f_test(model, names, "beta"),
            "speed_terms_f_test": _f_test(model, names, "v")}


def _f_test(model, names: list[str], variable: str) -> dict | None:
    """F-test that every term holding ``variable`` is zero (None without such terms or
    without residual degrees of freedom)."""
    terms = [i for i, name in enumerate(names) if variable in name.replace("^2", "").split("*")]
    if not terms or model.df_resid <= 0:
        return None
    test = model.f_test(np.eye(len(names))[terms])
    return {"terms": [names[i] for i in terms], "f": float(np.squeeze(test.fvalue)),
            "p_value": float(test.pvalue), "df_num": int(test.df_num),
            "df_denom": int(test.df_denom)}


def evaluate_quadratic(fit: dict, v, beta):
    v, beta = np.asarray(v, float), np.asarray(beta, float)
    terms = {"1": np.ones_like(v), "v": v, "beta": beta, "v^2": v**2, "beta^2": beta**2,
             "v*beta": v * beta}
    return sum(c * terms[t] for t, c in fit["coefficients"].items())


def reference_rows(drafts: pd.DataFrame, reference: dict) -> pd.DataFrame:
    """The rows at the reference value of every swept parameter (``{column: value}``)."""
    keep = np.ones(len(drafts), bool)
    for column, value in reference.items():
        keep &= np.isclose(drafts[column].to_numpy(float), value)
    return drafts[keep]


def analytic_table(drafts: pd.DataFrame, *, swept=(), soils: dict[str, dict], tool_friction: float,
                   bulk_density: float, d497_soil: str, sweep: dict | None = None) -> pd.DataFrame:
    """The DEM draft of every condition beside the analytical models (the wedges are
    quasi-static, Godwin's tine has an inertia term; D497 takes the speed in km/h and one
    tool), each wedge model for every soil in ``soils`` (name -> cohesion_pa,
    friction_angle_deg; columns ``<model>_<soil>_n``), with the tool's working width of the
    table and, where the study sweeps them, each condition's tool friction and bulk density.
    ``sweep``: the parametric tool's wing span, shank width and shank rake, for the composite
    sweep model (None for a CAD tool, whose parts are not known)."""
    rows = []
    for row in drafts.to_dict(orient="records"):
        delta = math.degrees(math.atan(row.get("tool_friction", tool_friction)))
        density = row.get("bulk_density_kg_m3", bulk_density)
        out = {**{key: row[key] for key in (*GRID, *swept)},
               "tool_width_m": row["tool_width_m"], "dem_draft_n": row["draft_mean_n"],
               "dem_ci95_n": row["draft_ci95_n"]}
        for soil, strength in soils.items():
            wedge = dict(rake_deg=row["rake_deg"], interface_friction_deg=delta,
                         friction_angle_deg=strength["friction_angle_deg"], depth_m=row["depth_m"],
                         width_m=row["tool_width_m"], bulk_density=density,
                         cohesion_pa=max(strength["cohesion_pa"], 0.0))
            reece = reece_draft(**wedge)
            out[f"reece_{soil}_n"] = reece.draft
            out[f"reece_failure_angle_{soil}_deg"] = reece.failure_angle
            out[f"mckyes_ali_{soil}_n"] = mckyes_ali_draft(**wedge).draft
            if sweep is not None:
                parts = sweep_draft(**{k: wedge[k] for k in (
                    "rake_deg", "interface_friction_deg", "friction_angle_deg", "depth_m",
                    "bulk_density", "cohesion_pa")}, **sweep, speed_m_s=row["speed_m_s"])
                out[f"godwin_sweep_{soil}_n"] = parts["total_n"]
                out[f"godwin_shank_{soil}_n"] = parts["shank_n"]
        for implement in D497_IMPLEMENTS:
            out[f"d497_{implement}_n"] = asabe_d497_draft(implement, row["speed_m_s"] * 3.6, 1,
                                                          row["depth_m"] * 100, d497_soil)
        rows.append(out)
    return pd.DataFrame(rows)


def measured_comparison(drafts: pd.DataFrame, measured_path) -> tuple[pd.DataFrame, dict]:
    """DEM against the user's measured mean drafts, per condition they share."""
    if measured_path is None:
        return pd.DataFrame(columns=[*MEASURED_COLUMNS[:3], "dem_draft_n", "measured_draft_n",
                                     "error_n", "error_fraction"]), {"supplied": False,
                                                                     "note": NO_MEASUREMENT}
    measured = read_table(measured_path, MEASURED_COLUMNS, "measured draft table")
    keys = list(MEASURED_COLUMNS[:3])
    merged = pd.merge(drafts[keys + ["draft_mean_n", "draft_ci95_n"]].round({k: 9 for k in keys}),
                      measured.round({k: 9 for k in keys}), on=keys, suffixes=("_dem", "_measured"))
    table = pd.DataFrame({
        **{k: merged[k] for k in keys},
        "dem_draft_n": merged.draft_mean_n_dem,
        "dem_ci95_n": merged.draft_ci95_n,
        "measured_draft_n": merged.draft_mean_n_measured,
    })
    table["error_n"] = table.dem_draft_n - table.measured_draft_n
    table["error_fraction"] = table.error_n / table.measured_draft_n
    summary = {"supplied": True, "file": str(measured_path), "conditions_compared": int(len(table)),
               "mean_absolute_error_fraction": float(table.error_fraction.abs().mean())
               if len(table) else None}
    return table, summary


# What each model is and why it may part from the DEM, for the report's gap table.
MODEL_NOTES = {
    "reece": "2-D wedge of a wide blade reaching the surface, applied to the whole working width "
             "at the sweep's rake: the sweep's wings are buried and lift the soil over "
             "themselves, and its shank's crescents are not counted",
    "mckyes_ali": "3-D wedge of a narrow blade reaching the surface, the whole tool as one blade "
                  "at the sweep's rake: applies to neither part exactly",
    "godwin_sweep": "the model made for this tool: the shank as a narrow tine with its crescents "
                    "(Godwin and O'Dogherty 2007) plus the wings as a wide blade; the two wedges "
                    "overlap, so it is an upper estimate, and it ignores lateral failure below "
                    "the critical depth",
    "d497": "ASABE D497 field-cultivator average per tool from field data, not this soil",
}
GAP_LIMIT = 0.30


def analytic_gaps(table: pd.DataFrame) -> pd.DataFrame:
    """Per model and soil: the DEM's draft over the model's, minus one, averaged over the
    table's conditions, with its lowest and highest condition and the 95 % half-width the
    DEM's own intervals give it (each condition's interval over the model's draft, averaged:
    the bound for conditions that share their beds, so err together; the model's inputs, c
    and phi, are taken as exact), and the model's note wherever the gap stays above GAP_LIMIT."""
    rows = []
    for column in table.columns:
        model = next((m for m in MODEL_NOTES if column.startswith(m + "_")), None)
        if model is None or not column.endswith("_n") or "shank" in column:
            continue
        ratio, interval = table.dem_draft_n / table[column], table.dem_ci95_n / table[column]
        gap = float(ratio.mean() - 1.0)
        variant = column[len(model) + 1:-2]  # the soil, or the D497 row
        rows.append({"model": model, "variant": variant, "dem_over_model_minus_1": gap,
                     "dem_over_model_minus_1_ci95": float(interval.mean()),
                     "lowest_condition": float(ratio.min() - 1.0),
                     "highest_condition": float(ratio.max() - 1.0),
                     "explanation": MODEL_NOTES[model] if abs(gap) > GAP_LIMIT else ""})
    return pd.DataFrame(rows)


def write_study_tables(drafts_path, passes_path, simulated_material_path, out_dir, *,
                       depth: float, reference: dict, target: dict, tool_friction: float,
                       bulk_density: float, d497_soil: str, sweep: dict | None = None,
                       measured_path=None) -> None:
    """analysis/: draft_fit.json, effects.json, analytic_comparison.csv,
    measured_comparison.csv/.json. The fit, the effects and the measured comparison take the
    rows at the ``reference`` swept values, the analytical table every row, its models fed
    both the target's strength and the bin soil's own (the LIGGGHTS calibration's c and phi,
    ``simulated_material_path``)."""
    drafts = pd.read_csv(drafts_path)
    at_reference = reference_rows(drafts, reference)
    passes = reference_rows(pd.read_csv(passes_path), reference)
    write_json(f"{out_dir}/effects.json", {**{name: effects(passes, factor)
                                              for name, factor in FACTORS.items()},
                                           "blocked_anova": blocked_anova(passes)})
    write_json(f"{out_dir}/draft_fit.json", {**fit_quadratic(at_reference, depth), "at": reference})
    simulated = read_json(simulated_material_path)
    soils = {name: {key: source[key] for key in ("cohesion_pa", "friction_angle_deg")}
             for name, source in (("target", target), ("bin_soil", simulated))}
    write_csv(f"{out_dir}/analytic_comparison.csv", analytic_table(
        drafts, swept=list(reference), soils=soils, tool_friction=tool_friction,
        bulk_density=bulk_density, d497_soil=d497_soil, sweep=sweep))
    table, summary = measured_comparison(at_reference, measured_path)
    write_csv(f"{out_dir}/measured_comparison.csv", table)
    write_json(f"{out_dir}/measured_comparison.json", summary)
