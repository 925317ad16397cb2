"""The machine-readable summary of one workflow run: results/<config>/summary.json."""

from __future__ import annotations

import math
import os
import re
from collections.abc import Mapping

import pandas as pd

from dempipe.atomic import read_json, write_json
from dempipe.plan import CALIBRATION_TEMPLATES, FIGURE, PROVENANCE, calibration_stage, prefixed
from dempipe.stats import mean_ci95, welch
from dempipe.sweep import GRID


def performance_entry(provenance: dict) -> dict:
    keys = ("engine", "engine_version", "particles", "steps", "wall_time_s",
            "particle_steps_per_s", "threads", "ranks")
    return {key: provenance[key] for key in keys}


# the provenance stages of the calibrations' runs, not the checks'
CALIBRATION_RUN = re.compile("({}) iter\\d+ ".format(
    "|".join(re.escape(calibration_stage(test)) for test in CALIBRATION_TEMPLATES)))


def calibration_cost(provenance: dict) -> dict:
    """Per calibrating engine: its virtual-test runs and their engine time (one core each)."""
    cost = {}
    for stage, record in provenance.items():
        engine = stage.split()[0]
        if CALIBRATION_RUN.match(stage):
            entry = cost.setdefault(engine, {"runs": 0, "engine_time_s": 0.0})
            entry["runs"] += 1
            entry["engine_time_s"] += record["wall_time_s"]
    return cost


# Virtual tests agree when phi is within this many degrees and c within this fraction.
AGREEMENT_DEG, AGREEMENT_FRACTION = 2.0, 0.20


def virtual_test_agreement(yade: dict, liggghts: dict, yade_box: dict,
                           liggghts_triaxial: dict) -> list[dict]:
    """How far the other virtual tests lie from the YADE triaxial one: the YADE shear box on
    the same material (plane strain with the failure plane imposed, against the triaxial's
    axisymmetric loading), the LIGGGHTS calibration on the bin's soil (its box or its cell,
    ``liggghts["test"]``; calibrated separately to the same target) and that soil in the
    triaxial cell's check (the same test as YADE's, on the other soil); agreed means within
    AGREEMENT_DEG and AGREEMENT_FRACTION of c. Each
    difference carries the 95 % half-width of two independent fits' (their half-widths added
    in quadrature; c's taken as a fraction of the triaxial c)."""
    rows = []
    for name, other in (("yade_shear_box", yade_box), (f"liggghts_{liggghts['test']}", liggghts),
                        ("liggghts_triaxial_check", liggghts_triaxial)):
        dphi = other["friction_angle_deg"] - yade["friction_angle_deg"]
        reference = max(abs(yade["cohesion_pa"]), 1e-9)
        dc = (other["cohesion_pa"] - yade["cohesion_pa"]) / reference
        rows.append({
            "test": name, "friction_angle_difference_deg": dphi,
            "friction_angle_difference_ci95_deg": math.hypot(other["friction_angle_ci95_deg"],
                                                             yade["friction_angle_ci95_deg"]),
            "cohesion_difference_fraction": dc,
            "cohesion_difference_ci95_fraction": math.hypot(other["cohesion_ci95_pa"],
                                                            yade["cohesion_ci95_pa"]) / reference,
            "agreed": bool(abs(dphi) <= AGREEMENT_DEG and abs(dc) <= AGREEMENT_FRACTION)})
    return rows


def peak_agreement(yade_peaks: list[dict], bin_peaks: list[dict]) -> list[dict]:
    """The bin's soil against the YADE material stress by stress: at each confining pressure
    both tested with two specimens or more, each one's mean peak sigma1 with its 95 %
    half-width, and their difference (the bin's soil less YADE's) as a fraction of YADE's mean
    with its Welch half-width. Two lines that agree in c and phi can still differ between the
    stresses they were fitted through."""
    peaks = {name: pd.DataFrame(records).groupby("confining_pressure_pa").peak_sigma1_pa
             for name, records in (("yade", yade_peaks), ("liggghts", bin_peaks))}
    rows = []
    for stress in sorted(set(peaks["yade"].groups) & set(peaks["liggghts"].groups)):
        samples = {name: group.get_group(stress).to_numpy() for name, group in peaks.items()}
        if min(len(values) for values in samples.values()) < 2:
            continue
        row = {"confining_pressure_pa": float(stress)}
        for name, values in samples.items():
            mean, half_width = mean_ci95(values)
            row.update({f"{name}_specimens": len(values), f"{name}_mean_peak_sigma1_pa": mean,
                        f"{name}_mean_peak_sigma1_ci95_pa": half_width})
        difference = welch(samples["liggghts"], samples["yade"])
        yade_mean = row["yade_mean_peak_sigma1_pa"]
        rows.append({**row, "difference_fraction": difference["difference"] / yade_mean,
                     "difference_ci95_fraction": difference["ci95"] / yade_mean,
                     "p_value": difference["p_value"]})
    return rows


def build_summary(inputs: Mapping[str, str], *, config_name: str, triaxial_boundary: str,
                  quasi_static: dict, swept_columns=(), summary_dir) -> dict:
    """Collect the tables of one run into one dict. ``inputs`` are the summary rule's named
    inputs (``dempipe.plan.Plan.summary_inputs``); figure paths are made relative to
    ``summary_dir``; each pass entry carries the swept parameters' columns too;
    ``triaxial_boundary`` is how the YADE specimens were held (config triaxial.boundary);
    ``quasi_static`` the virtual tests' inertial numbers (``dempipe.config.quasi_static``)."""
    packing = read_json(inputs["packing"])
    material = read_json(inputs["yade_material"])
    liggghts = read_json(inputs["liggghts_material"])
    shear = read_json(inputs["shear_fit"])
    liggghts_triaxial = read_json(inputs["liggghts_triaxial_fit"])
    provenance = {stage: read_json(path) for stage, path in prefixed(inputs, PROVENANCE).items()}
    size_study = inputs.get("size_study_summary")
    return {
        "config": config_name,
        # the interior's (clear of floor, surface and side walls), and the core's across the
        # whole bin, the walls' looser layer in it (soil_bin.packing)
        "soil_bin": {key: packing[key] for key in (
            "particles", "bulk_density_kg_m3", "target_bulk_density_kg_m3", "porosity",
            "packing_fraction", "core_packing_fraction", "bed_height_m", "surface_height_m")},
        "calibration": {
            "target_cohesion_pa": material["target"]["cohesion_pa"],
            "target_friction_angle_deg": material["target"]["friction_angle_deg"],
            "target_source": material["target"]["source"],
            "target_cohesion_tolerance_pa": material["cohesion_tolerance_pa"],
            "target_friction_angle_tolerance_deg": material["friction_angle_tolerance_deg"],
            "converged_means": material["converged_means"],
            "yade_cohesion_pa": material["cohesion_pa"],
            "yade_friction_angle_deg": material["friction_angle_deg"],
            # 95 % intervals of the pooled fit through every specimen's peak
            "yade_cohesion_ci95_pa": material["cohesion_ci95_pa"],
            "yade_friction_angle_ci95_deg": material["friction_angle_ci95_deg"],
            "yade_interval_within_tolerance": material["interval_within_tolerance"],
            # specimens whose fit would narrow both intervals to the tolerance, at this scatter
            "yade_specimens_for_tolerance": material["specimens_for_tolerance"],
            # whether the Coulomb line fits the peaks' means at each stress (lack-of-fit F test)
            "yade_lack_of_fit": material["lack_of_fit"],
            "specimens_per_fit": {"yade": material["specimens"], "liggghts": liggghts["specimens"]},
            "yade_triaxial_boundary": triaxial_boundary,
            # each virtual test's inertial number at its lowest stress, its rate and its limit
            "quasi_static": quasi_static,
            "iterations": material["iterations"],
            "converged": material["converged"],
            "micro": material["micro"],
            "liggghts_cohesion_pa": liggghts["cohesion_pa"],
            "liggghts_friction_angle_deg": liggghts["friction_angle_deg"],
            "liggghts_cohesion_ci95_pa": liggghts["cohesion_ci95_pa"],
            "liggghts_friction_angle_ci95_deg": liggghts["friction_angle_ci95_deg"],
            "liggghts_interval_within_tolerance": liggghts["interval_within_tolerance"],
            "liggghts_specimens_for_tolerance": liggghts["specimens_for_tolerance"],
            "liggghts_lack_of_fit": liggghts["lack_of_fit"],
            # the LIGGGHTS calibration's test: shear_box or triaxial (liggghts_soil.calibration_test)
            "liggghts_test": liggghts["test"],
            "liggghts_iterations": liggghts["iterations"],
            "liggghts_converged": liggghts["converged"],
            "liggghts_soil": liggghts["liggghts"],
            # the YADE material in the YADE shear box: a check, not part of the calibration
            "shear_box_cohesion_pa": shear["cohesion_pa"],
            "shear_box_cohesion_ci95_pa": shear["cohesion_ci95_pa"],
            "shear_box_friction_angle_deg": shear["friction_angle_deg"],
            "shear_box_friction_angle_ci95_deg": shear["friction_angle_ci95_deg"],
            "shear_box_specimens": shear["points"],
            # its spheres' own shear across the plane, the frames' edges' part taken out
            "shear_box_across_plane": shear["across_plane"],
            # the bin's soil in the triaxial cell, the test the target was measured with:
            # a check, not part of the calibration
            "liggghts_triaxial": {key: liggghts_triaxial[key] for key in (
                "cohesion_pa", "cohesion_ci95_pa", "friction_angle_deg", "friction_angle_ci95_deg",
                "specimens", "porosity_consolidated", "peaks_at_end", "compaction_lateral_ratio")},
            "test_agreement": virtual_test_agreement(material, liggghts, shear, liggghts_triaxial),
            # the bin's soil in the cell (its check, and its calibration's cells when it
            # calibrated there) against the YADE material at each confining pressure
            "peak_agreement": peak_agreement(
                material["peaks"], liggghts_triaxial["peaks"]
                + (liggghts["peaks"] if liggghts["test"] == "triaxial" else [])),
            # the shared calibration folders (results/calibrations/<engine>/<key>/) used
            "calibration_keys": {engine: os.path.basename(os.path.dirname(inputs[f"{engine}_material"]))
                                 for engine in ("yade", "liggghts")},
        },
        "passes": pd.read_csv(inputs["drafts"])[[
            *GRID, *swept_columns, "draft_mean_n", "draft_ci95_n",
            "vertical_mean_n", "replicates"]].to_dict(orient="records"),
        # the quadratic response surface of draft (Fig. 14) and whether measurements came
        "draft_fit": read_json(inputs["fit"]),
        # draft at the largest minus the smallest rake (speed), paired on the same beds
        **read_json(inputs["effects"]),
        "measurements": read_json(inputs["measured_summary"]),
        "figures": {name: os.path.relpath(path, summary_dir)
                    for name, path in prefixed(inputs, FIGURE).items()},
        "engines": {p["engine"]: p["engine_version"] for p in provenance.values()},
        "performance": {stage: performance_entry(p) for stage, p in provenance.items()},
        "calibration_cost": calibration_cost(provenance),
        # representative specimens (config size_study), when the study ran
        "size_study": read_json(size_study) if size_study else None,
    }


def write_summary(summary_path, inputs: Mapping[str, str], **kwargs) -> dict:
    summary = build_summary(inputs, summary_dir=os.path.dirname(os.path.abspath(summary_path)),
                            **kwargs)
    write_json(summary_path, summary)
    return summary
