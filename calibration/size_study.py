"""Representative specimens: c and phi of each virtual test against its particle count.

The calibrations' starting soil (iteration 0's micro-parameters, so the study does not wait
for the loop and does not move with it) is tested at multiples of each test's
specimen_particles (``size_study.particle_factors``), ``calibration.specimens_per_stress``
specimens at every stress, one pooled Coulomb fit per test and size. The factor-1 specimens
are iteration 0's own calibration specimens. A size is representative when doubling its
particles moves c by less than the calibration's cohesion tolerance and phi by less than its
friction-angle tolerance; the difference carries the two fits' intervals, and where those
are wider than the tolerance the study says it cannot tell, and what telling would take: the
present count of specimens and the measured runs' engine time, both scaled by
``calibration.loop.tolerance_scale`` (an upper estimate).
"""

from __future__ import annotations

import math

import pandas as pd

from calibration.liggghts_triaxial import cells_table
from calibration.loop import tolerance_scale
from calibration.peaks import fit_peaks
from calibration.shear_box import shear_strength_table
from calibration.triaxial import runs_table
from dempipe.atomic import read_json, write_csv, write_json
from dempipe.plan import TESTS
from dempipe.specimen_size import shear_box_geometry, solid_volume

TABLE_COLUMNS = ("test", "particles", "particle_factor", "specimen_side_largest_diameters", "points",
                 "cohesion_pa", "cohesion_ci95_pa", "friction_angle_deg",
                 "friction_angle_ci95_deg", "engine_time_s")


def strength_table(test: str, runs: list[tuple[float, int, str]],
                   provenance_paths) -> pd.DataFrame:
    """The peaks of one test and size: ``runs`` are (stress, seed, file) triples, the file a YADE
    triaxial run's summary.json, a LIGGGHTS cell's curve or a shear curve;
    ``provenance_paths`` the runs' records, in the same order (a cell's pressure, seed and
    porosity are read from its record)."""
    if test == "liggghts_triaxial":
        return cells_table([(path, record) for (*_, path), record in zip(runs, provenance_paths)])
    if TESTS[test][1] == "triaxial":
        return runs_table([path for *_, path in runs])
    return shear_strength_table(runs, TESTS[test][0])


def specimen_side(test: str, table: pd.DataFrame, particles: int, particle_dict: dict) -> float:
    """The side of a test's specimen: the shear box's, or that of the cube the triaxial
    specimens fill at their measured consolidated porosity (the mean over the table's runs)."""
    if TESTS[test][1] == "triaxial":
        solid = solid_volume(particle_dict, particles)
        return (solid / (1.0 - table.porosity_consolidated.mean())) ** (1.0 / 3.0)
    return shear_box_geometry(particle_dict, particles)["side"]


def write_size_fit(test: str, runs: list[tuple[float, int, str]], provenance_paths, table_path,
                   fit_path, *, particles: int, particle_factor: float,
                   particle_dict: dict) -> dict:
    """One test at one size: its peaks table and pooled Coulomb fit, and the engine time of
    its runs (their provenance records' wall times)."""
    table = strength_table(test, runs, provenance_paths)
    write_csv(table_path, table)
    side = specimen_side(test, table, particles, particle_dict)
    fit = {"test": test, "particles": particles, "particle_factor": particle_factor,
           "specimen_side_largest_diameters": side / (2 * particle_dict["radius_max_m"]),
           **fit_peaks(table, TESTS[test][1]).as_dict(),
           "engine_time_s": sum(read_json(p)["wall_time_s"] for p in provenance_paths)}
    write_json(fit_path, fit)
    return fit


def _difference(small: pd.Series, large: pd.Series, value: str, half: str) -> tuple[float, float]:
    """large - small and the half-width of its 95 % interval (the fits are independent)."""
    return float(large[value] - small[value]), math.hypot(small[half], large[half])


def resolving_cost(own: pd.Series, doubled: pd.Series, *, cohesion_ratio: float,
                   friction_angle_ratio: float, specimens_per_stress: int) -> dict:
    """What narrowing a change's intervals to the tolerance would take (see the module
    docstring): ``*_ratio`` are half-width over tolerance, ``specimens_per_stress`` the
    present count at each size."""
    factor = max(1.0, tolerance_scale(cohesion_ratio, friction_angle_ratio))
    return {"specimens_per_stress_to_resolve": math.ceil(specimens_per_stress * factor),
            "engine_time_to_resolve_s": factor * (own["engine_time_s"] + doubled["engine_time_s"])}


def verdicts(table: pd.DataFrame, *, cohesion_tolerance_pa: float,
             friction_angle_tolerance_deg: float, specimens_per_stress: int) -> dict:
    """Per test: what doubling the config's specimen (factor 1 -> 2) does to c and phi.

    representative: both moves are inside the tolerance. resolved: the moves' 95 % intervals
    are narrower than the tolerance, so the verdict is a measurement and not noise; where they
    are not, how many specimens and how much engine time would make them so.
    """
    out = {}
    for test, rows in table.groupby("test", sort=False):
        rows = rows.set_index("particle_factor")
        if not {1.0, 2.0} <= set(rows.index):
            continue
        own, doubled = rows.loc[1.0], rows.loc[2.0]
        dc, dc_half = _difference(own, doubled, "cohesion_pa", "cohesion_ci95_pa")
        dphi, dphi_half = _difference(own, doubled, "friction_angle_deg",
                                      "friction_angle_ci95_deg")
        out[test] = {
            "particles": int(own["particles"]), "doubled_particles": int(doubled["particles"]),
            "cohesion_change_pa": dc, "cohesion_change_ci95_pa": dc_half,
            "friction_angle_change_deg": dphi, "friction_angle_change_ci95_deg": dphi_half,
            "cohesion_tolerance_pa": cohesion_tolerance_pa,
            "friction_angle_tolerance_deg": friction_angle_tolerance_deg,
            "representative": bool(abs(dc) <= cohesion_tolerance_pa
                                   and abs(dphi) <= friction_angle_tolerance_deg),
            "resolved": bool(dc_half <= cohesion_tolerance_pa
                             and dphi_half <= friction_angle_tolerance_deg),
            **resolving_cost(own, doubled, cohesion_ratio=dc_half / cohesion_tolerance_pa,
                             friction_angle_ratio=dphi_half / friction_angle_tolerance_deg,
                             specimens_per_stress=specimens_per_stress),
        }
    return out


def write_size_study(fit_paths, table_path, summary_path, *, target: dict, settings,
                     specimens_per_stress: int) -> dict:
    """The size study's table (one row per test and size) and its verdicts."""
    table = pd.DataFrame([read_json(p) for p in fit_paths])[list(TABLE_COLUMNS)]
    table = table.sort_values(["test", "particles"], ignore_index=True, kind="stable")
    write_csv(table_path, table)
    summary = {
        "micro_parameters": "iteration 0 (the config's starting values)",
        "target_cohesion_pa": target["cohesion_pa"],
        "target_friction_angle_deg": target["friction_angle_deg"],
        "tests": verdicts(
            table, cohesion_tolerance_pa=settings.cohesion_tolerance_pa(target["cohesion_pa"]),
            friction_angle_tolerance_deg=settings.friction_angle_tolerance_deg,
            specimens_per_stress=specimens_per_stress),
    }
    write_json(summary_path, summary)
    return summary
