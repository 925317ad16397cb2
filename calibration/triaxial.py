"""Summaries of one triaxial run's stress-strain table (written by templates/yade/triaxial.py.j2)."""

from __future__ import annotations

import pandas as pd

from calibration.materials import specimen, yade_material
from dempipe.atomic import read_json, read_table, write_csv, write_json
from dempipe.plan import CALIBRATION_TEMPLATES
from dempipe.specimen_size import loading_rate
from dempipe.stage import prepare_and_run, render_input
from dempipe.virtual_tests import YADE_STOP

CURVE_COLUMNS = ("axial_strain", "sigma1_pa", "sigma2_pa", "sigma3_pa", "deviator_pa",
                 "volumetric_strain", "porosity", "intact_bonds", "unbalanced_force")


def triaxial_context(seed: int, particles: dict, material: dict, triaxial: dict,
                     confining_pressure_pa: float) -> dict:
    """Context of ``yade/triaxial.py.j2``: consolidation at sigma3, bonding, axial loading
    (axisymmetric or plane strain)."""
    return {
        **material,
        **specimen(seed, particles, triaxial["specimen_particles"]),
        "boundary": triaxial["boundary"],
        "loading": triaxial["loading"],
        "sigma3": confining_pressure_pa,
        "strain_rate": loading_rate(triaxial["strain_rate_1_s"], triaxial["rate_with_pressure"],
                                    confining_pressure_pa, triaxial["confining_pressures_pa"]),
        "max_strain": triaxial["max_axial_strain"],
        # None: the test runs to max_strain
        "stop_drop": triaxial.get(YADE_STOP),
        "timestep_safety": triaxial["timestep_safety"],
        "consolidation_friction": triaxial["consolidation_friction"],
        "record_every": 200,
        "max_consolidation_steps": 400000,
        "curve_file": "curve.csv",
        "spheres_file": "spheres.csv",
        "bonds_file": "bonds.csv",
    }




def read_curve(path) -> pd.DataFrame:
    return read_table(path, CURVE_COLUMNS, "triaxial curve")


def summarise_curve(curve: pd.DataFrame) -> dict:
    """Peak sigma1 and its strain, and where loading ended."""
    peak = curve.sigma1_pa.idxmax()
    return {
        "sigma3_pa": float(curve.sigma3_pa.mean()),
        "peak_sigma1_pa": float(curve.sigma1_pa[peak]),
        "peak_sigma2_pa": float(curve.sigma2_pa[peak]),
        "peak_axial_strain": float(curve.axial_strain[peak]),
        "peak_deviator_pa": float(curve.deviator_pa[peak]),
        "max_axial_strain": float(curve.axial_strain.max()),
        # a peak at the end of loading is a strength still rising: the test stopped too soon
        "peak_at_end": bool(curve.axial_strain[peak] >= 0.98 * curve.axial_strain.max()),
        "final_volumetric_strain": float(curve.volumetric_strain.iloc[-1]),
    }


def write_run_summary(curve_path, provenance_path, summary_path) -> dict:
    """Summary of one run: strength figures from its curve plus what the engine reported."""
    provenance = read_json(provenance_path)
    summary = summarise_curve(read_curve(curve_path))
    summary["confining_pressure_pa"] = provenance["parameters"]["sigma3"]
    summary["seed"] = provenance["seed"]
    summary["inertial_number"] = provenance["reported"]["inertial_number"]
    summary["porosity_consolidated"] = provenance["reported"]["porosity_consolidated"]
    summary["particles"] = provenance["particles"]
    summary["bonds_initial"] = provenance["reported"]["bonds_initial"]
    summary["bonds_final"] = provenance["reported"]["bonds_final"]
    write_json(summary_path, summary)
    return summary


def runs_table(summary_paths) -> pd.DataFrame:
    """One row per run (several specimens may share a confining pressure), sorted by it."""
    return pd.DataFrame([read_json(path) for path in summary_paths]).sort_values(
        "confining_pressure_pa", ignore_index=True, kind="stable")


def tabulate_runs(summary_paths, table_path) -> pd.DataFrame:
    table = runs_table(summary_paths)
    write_csv(table_path, table)
    return table


def triaxial_input(micro: dict, *, seed: int, particles: dict, contact: dict, bond: dict,
                   triaxial: dict, pressure: float) -> dict:
    """The context of one confining pressure's script for an iteration's micro-parameters."""
    return triaxial_context(seed, particles, yade_material(particles, contact, bond, micro),
                            triaxial, pressure)


def render_triaxial(micro_path, out, *, seed: int, **setup) -> None:
    """Render the triaxial script of one confining pressure for an iteration's micro-parameters."""
    render_input(CALIBRATION_TEMPLATES["yade_triaxial"],
                 triaxial_input(read_json(micro_path), seed=seed, **setup), out)


def run_triaxial(files: dict, logs: dict, *, setup: dict, seed: int, time_limit_s: float,
                 threads: int = 1) -> dict:
    """One triaxial test in one job: the script rendered (kept, to read and diff), YADE, the
    run's summary. ``files``: ``micro`` in; ``script``, ``curve``, ``spheres``, ``bonds``,
    ``provenance``, ``summary`` out. ``logs``: ``prepare``, ``engine``. ``setup``:
    ``particles``, ``contact``, ``bond``, ``triaxial`` (at the specimen's size), ``pressure``."""
    prepare_and_run(
        logs["prepare"], lambda: render_triaxial(files["micro"], files["script"], seed=seed, **setup),
        "yade", files["script"],
        outputs={"curve_file": files["curve"], "spheres_file": files["spheres"],
                 "bonds_file": files["bonds"]},
        log_path=logs["engine"], provenance_path=files["provenance"], seed=seed,
        time_limit_s=time_limit_s, threads=threads)
    return write_run_summary(files["curve"], files["provenance"], files["summary"])
