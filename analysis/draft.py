"""Draft force of a tool pass from its force time series.

Draft is the horizontal force against the travel direction: the tool moves along +x, so
draft = -Fx. The steady-state window leaves out the entry transient (until the whole tool is
in the soil and the failure wedge ahead of it has formed) and the exit transient (the soil
heaps against the bin's far wall):

    front position x_f in [x_enter + tool_length + 2 * depth,  bin_length - 2 * depth],

where x_enter = 0 is the bin's near wall and 2 * depth bounds the failure zone ahead of a
blade at that depth (the passive Rankine wedge of a vertical wall reaches
d tan(45 + phi/2) = 1.8 d at phi = 32 deg), so that neither transient enters the mean.
The uncertainty of the mean is by batch means: the window is cut into ten equal batches, whose
means are close to independent when each batch spans many particle diameters of travel, and
the 95 % interval is t(0.975, 9) = 2.262 standard errors of their mean.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from dempipe.atomic import read_json, write_csv

FORCE_COLUMNS = ("time_s", "tool_front_x_m", "fx_n", "fy_n", "fz_n")
BATCHES = 10
T_975 = {9: 2.262}


class DraftError(ValueError):
    """A force series from which no steady draft can be read."""


def read_force_series(path) -> pd.DataFrame:
    """The pass deck's force file (whitespace separated, one header line) as a table."""
    with open(path, encoding="utf-8") as fh:
        header = fh.readline().lstrip("#").split()
    if tuple(header) != FORCE_COLUMNS:
        raise DraftError(f"{path}: expected columns {FORCE_COLUMNS}, found {header}")
    series = pd.read_csv(path, sep=r"\s+", comment="#", names=list(FORCE_COLUMNS), skiprows=1)
    if series.empty or not np.isfinite(series.to_numpy()).all():
        raise DraftError(f"{path}: no rows, or non-finite forces")
    series["draft_n"] = -series.fx_n
    return series


def steady_window(series: pd.DataFrame, *, tool_length: float, depth: float,
                  bin_length: float) -> pd.Series:
    """Boolean mask of the rows in the steady-state window (see the module docstring)."""
    start = tool_length + 2.0 * depth
    end = bin_length - 2.0 * depth
    if end <= start:
        raise DraftError(f"the bin ({bin_length:g} m) is too short for a steady window: the "
                         f"tool ({tool_length:g} m) and its entry and exit zones at "
                         f"{depth:g} m depth need more than {start + 2 * depth:g} m")
    return (series.tool_front_x_m >= start) & (series.tool_front_x_m <= end)


def batch_means_ci95(values: np.ndarray) -> tuple[float, float]:
    """Mean and 95 % half-interval by batch means (ten batches)."""
    values = np.asarray(values, float)
    if values.size < 2 * BATCHES:
        raise DraftError(f"{values.size} samples in the steady window; at least {2 * BATCHES} "
                         "are needed (record the force more often)")
    batches = np.array_split(values, BATCHES)
    means = np.array([b.mean() for b in batches])
    return float(values.mean()), T_975[BATCHES - 1] * float(means.std(ddof=1)) / math.sqrt(BATCHES)


def summarise_draft(series: pd.DataFrame, *, tool_length: float, depth: float,
                    bin_length: float) -> dict:
    window = series[steady_window(series, tool_length=tool_length, depth=depth,
                                  bin_length=bin_length)]
    mean, ci = batch_means_ci95(window.draft_n)
    return {
        "draft_mean_n": mean,
        "draft_std_n": float(window.draft_n.std(ddof=1)),
        "draft_ci95_n": ci,
        "vertical_mean_n": float(window.fz_n.mean()),
        "side_mean_n": float(window.fy_n.mean()),
        "window_start_m": float(window.tool_front_x_m.min()),
        "window_end_m": float(window.tool_front_x_m.max()),
        "samples": int(len(window)),
    }


def tabulate_drafts(summary_paths, table_path) -> pd.DataFrame:
    """The draft table over the study: one row per condition (one replicate each, for now)."""
    rows = [read_json(path) for path in summary_paths]
    columns = ["rake_deg", "speed_m_s", "depth_m", "draft_mean_n", "draft_std_n", "draft_ci95_n",
               "vertical_mean_n", "side_mean_n", "samples"]
    table = pd.DataFrame(rows)[columns].sort_values(["depth_m", "rake_deg", "speed_m_s"],
                                                    ignore_index=True)
    table["replicates"] = 1
    write_csv(table_path, table)
    return table
