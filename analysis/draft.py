"""Draft force of a tool pass from its force time series.

Draft is the horizontal force against the travel direction: the tool moves along +x, so
draft = -Fx. The steady-state window leaves out the entry transient (until the whole tool is
in the soil and the failure zone ahead of it has formed) and the exit transient (the failure
zone reaches the bin's far wall):

    front position x_f in [x_enter + tool_length + r,  bin_length - r],

where x_enter = 0 is the bin's near wall and r is the pass's rupture distance, measured on
its mid-pass snapshot (analysis.rupture), so that neither transient enters the mean.
The uncertainty of the mean counts the series' own correlation (the force at 1 kHz is
strongly autocorrelated: lag-1 coefficients of 0.76-0.96 were measured): the lag-1
autocorrelation r1, corrected for its small-sample bias (+ (1 + 3 r1) / n), gives the
integrated autocorrelation time of an AR(1) process, tau = (1 + r1) / (1 - r1), the effective
sample size n / tau, and the 95 % half-interval t(0.975, n/tau - 1) * s * sqrt(tau / n), with
the sample variance corrected for the correlation (s^2 / (1 - tau / n)). A window with fewer
than MIN_INDEPENDENT effective samples gets no interval of its own (null), not a narrow one:
its mean stands only among replicates, whose spread gives the condition's interval, and a
condition on one bed with such a pass is an error. On synthetic AR(1)
series this covers the true mean in 94.6 % of trials at rho = 0.9 and 300 samples (ten fixed
batches covered 90 %), 94.2 % at rho = 0.97 and 1000 samples; with 5-7 independent samples,
as a quick pass at 14 cm holds, about 90 %, because tau itself is then uncertain
(tests/test_draft.py). Each pass records its independent samples. Series whose
autocorrelation falls off faster than AR(1)'s, as the force's oscillations do, get a
conservative interval.

Replicates (the same condition on beds of different packing seeds) are pooled: the mean of
their means, and with two or more, a 95 % interval from the spread of those means
(t(0.975, n - 1) standard errors), which holds both the noise within a pass and the
bed-to-bed variation; the standard deviation pools the passes' variances and the spread of
their means.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from analysis.rupture import pass_rupture_distance
from dempipe.atomic import read_json, read_print_table, write_csv, write_json
from dempipe.stats import mean_ci95, t_975
from dempipe.sweep import GRID
from meshes.tool import metadata_path

FORCE_COLUMNS = ("time_s", "tool_front_x_m", "fx_n", "fy_n", "fz_n")
# fewer effective samples than this leave no interval worth printing
MIN_INDEPENDENT = 5
class DraftError(ValueError):
    """A force series from which no steady draft can be read."""


def read_force_series(path) -> pd.DataFrame:
    """The pass deck's force file as a table, with draft = -Fx."""
    try:
        series = read_print_table(path, FORCE_COLUMNS, "tool force series")
    except ValueError as exc:
        raise DraftError(str(exc)) from None
    series["draft_n"] = -series.fx_n
    return series


def steady_window(series: pd.DataFrame, *, tool_length: float, rupture_distance: float,
                  bin_length: float) -> pd.Series:
    """Boolean mask of the rows in the steady-state window (see the module docstring)."""
    start = tool_length + rupture_distance
    end = bin_length - rupture_distance
    if end <= start:
        raise DraftError(f"the bin ({bin_length:g} m) is too short for a steady window: the "
                         f"tool ({tool_length:g} m) and its entry and exit zones (its rupture "
                         f"distance, {rupture_distance:g} m, each) need more than "
                         f"{start + rupture_distance:g} m")
    return (series.tool_front_x_m >= start) & (series.tool_front_x_m <= end)


def autocorrelation_time(values: np.ndarray) -> float:
    """The AR(1) integrated autocorrelation time of a series, in samples (see the module
    docstring), from its bias-corrected lag-1 autocorrelation."""
    centred = values - values.mean()
    power = float(centred @ centred)
    r1 = float(centred[1:] @ centred[:-1]) / power if power > 0 else 0.0
    r1 = min(r1 + (1.0 + 3.0 * r1) / values.size, 0.999)
    return max((1.0 + r1) / (1.0 - r1), 1.0)


def correlated_mean(values: np.ndarray) -> tuple[float, float | None, float]:
    """Mean, 95 % half-interval (None below MIN_INDEPENDENT independent samples) and
    independent samples of a correlated series (see the module docstring)."""
    values = np.asarray(values, float)
    n = values.size
    if n < 2 * MIN_INDEPENDENT:
        raise DraftError(f"{n} samples in the steady window; at least {2 * MIN_INDEPENDENT} "
                         "are needed (record the force more often)")
    tau = autocorrelation_time(values)
    independent = n / tau
    if independent < MIN_INDEPENDENT:
        return float(values.mean()), None, independent
    variance = values.var(ddof=1) / (1.0 - tau / n)
    half = t_975(independent - 1.0) * math.sqrt(variance * tau / n)
    return float(values.mean()), half, independent


def too_few_independent(samples: int, independent: float) -> str:
    return (f"the steady window holds {samples} samples but only {independent:.1f} independent "
            f"ones (autocorrelation time {samples / independent:.1f} samples); at least "
            f"{MIN_INDEPENDENT} are needed for an interval (a longer bin gives a longer steady "
            "stretch, replicate beds an interval from their spread; sampling faster does not help)")


def batch_means_ci95(values: np.ndarray) -> tuple[float, float]:
    """Mean and 95 % half-interval of a correlated series (effective sample size from the
    AR(1) autocorrelation time, see the module docstring)."""
    mean, half, independent = correlated_mean(values)
    if half is None:
        raise DraftError(too_few_independent(len(values), independent))
    return mean, half


def summarise_draft(series: pd.DataFrame, *, tool_length: float, rupture_distance: float,
                    bin_length: float) -> dict:
    window = series[steady_window(series, tool_length=tool_length,
                                  rupture_distance=rupture_distance, bin_length=bin_length)]
    mean, ci, independent = correlated_mean(window.draft_n)
    return {
        "draft_mean_n": mean,
        "draft_std_n": float(window.draft_n.std(ddof=1)),
        "draft_ci95_n": ci,
        "vertical_mean_n": float(window.fz_n.mean()),
        "side_mean_n": float(window.fy_n.mean()),
        "rupture_distance_m": rupture_distance,
        "window_start_m": float(window.tool_front_x_m.min()),
        "window_end_m": float(window.tool_front_x_m.max()),
        "samples": int(len(window)),
        "independent_samples": independent,
    }


def pool_replicates(passes: pd.DataFrame, swept=()) -> pd.DataFrame:
    """One row per condition (the grid's columns and the ``swept`` ones) from one row per pass
    (see the module docstring)."""
    columns = [*GRID, *swept]
    rows = []
    for condition, group in passes.groupby(columns, sort=True):
        n = len(group)
        means = group.draft_mean_n.to_numpy()
        spread = float(np.std(means, ddof=1)) if n > 1 else 0.0
        ci = mean_ci95(means)[1] if n > 1 else group.draft_ci95_n.iloc[0]
        if pd.isna(ci):
            only = group.iloc[0]
            raise DraftError(f"{dict(zip(columns, condition))} on one bed: "
                             + too_few_independent(int(only.samples), float(only.independent_samples)))
        rows.append({
            **dict(zip(columns, condition)),
            "draft_mean_n": float(means.mean()),
            "draft_std_n": math.sqrt(float(np.mean(group.draft_std_n.to_numpy() ** 2)) + spread**2),
            "draft_ci95_n": float(ci),
            "vertical_mean_n": float(group.vertical_mean_n.mean()),
            "side_mean_n": float(group.side_mean_n.mean()),
            "rupture_distance_m": float(group.rupture_distance_m.mean()),
            "samples": int(group.samples.sum()),
            "replicates": n,
            "tool_width_m": float(group.tool_width_m.iloc[0]),
            "spheres_per_tool_width": float(group.spheres_per_tool_width.iloc[0]),
        })
    return pd.DataFrame(rows).sort_values(["depth_m", "rake_deg", "speed_m_s", *swept],
                                          ignore_index=True)


def tabulate_drafts(summary_paths, table_path, passes_path, swept=()) -> pd.DataFrame:
    """The draft tables over the study: one row per pass (with its bed's seed), and one per
    condition with the replicates pooled."""
    passes = pd.DataFrame([read_json(path) for path in summary_paths])
    write_csv(passes_path, passes)
    table = pool_replicates(passes, swept)
    write_csv(table_path, table)
    return table


def write_pass_draft(force_path, placed_stl, snapshot_path, context_path, out_json, *,
                     condition: dict, bin_length: float, sphere_diameter: float) -> dict:
    """One pass's draft summary (``tool.json`` beside it): the condition, the tool's width (in
    metres and in mean sphere diameters), its rupture distance and the steady draft with its
    interval."""
    placement = read_json(metadata_path(placed_stl))
    rupture = pass_rupture_distance(snapshot_path, context=read_json(context_path),
                                    placement=placement)
    summary = {**condition, "tool_width_m": placement["width_m"],
               "spheres_per_tool_width": placement["width_m"] / sphere_diameter,
               **summarise_draft(read_force_series(force_path), tool_length=placement["length_m"],
                                 rupture_distance=rupture, bin_length=bin_length)}
    write_json(out_json, summary)
    return summary
