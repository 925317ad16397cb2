"""The bin's soil in a triaxial cell (LIGGGHTS, templates/liggghts/triaxial.in.j2): the test
the calibration targets were measured with. It is the LIGGGHTS loop's test when
``liggghts_soil.calibration_test`` is ``triaxial``, and a check of the calibrated soil either
way (on seeds the calibration did not use when it calibrated in the cell). The cell, its
specimens, stresses and rates are the YADE triaxial's (config ``triaxial``); the specimen is
compacted at the bed's stress, from all sides or along one axis as the plate presses the bed
(``liggghts_soil.cell_compaction``), and loaded along that axis or across it
(``cell_loading_axis``)."""

from __future__ import annotations

import math

import pandas as pd

from calibration.materials import read_micro
from calibration.peaks import fit_peaks
from calibration.shear_box import NO_PEAK_SMOOTHING, moving_mean
from calibration.triaxial import summarise_curve
from dempipe import contact
from dempipe.atomic import read_json, read_print_table, write_csv, write_json
from dempipe.plan import CALIBRATION_TEMPLATES
from dempipe.soil_model import (liggghts_material, liggghts_seeds, settle_checks,
                                soil_model_context, timestep)
from dempipe.specimen_size import loading_rate
from dempipe.stage import prepare_and_run, render_input
from dempipe.virtual_tests import CELL_TIMESTEP

CURVE_COLUMNS = ("axial_strain", "sigma1_pa", "sigma2_pa", "sigma3_pa", "deviator_pa",
                 "volumetric_strain", "porosity")
TEMPLATE = CALIBRATION_TEMPLATES["liggghts_triaxial"]

# The cloud fills the periodic cube at this solid fraction: insert/pack places every sphere
# without overlap well below random loose packing.
CLOUD_SOLID_FRACTION = 0.25
# The deck's servo (templates/liggghts/triaxial.in.j2) acts once a segment. A segment of
# 9.06 ms (100 steps at the paper's step) is longer than a stress wave's crossing of a
# 600-sphere cell (about 5 ms at 90 m/s). It is a time, not a count of steps: with 100 steps
# a segment at half and 1.5 times the step, six 2400-sphere cells at 1 kPa consolidated
# +0.0046 +- 0.0015 and -0.0029 +- 0.0015 in porosity from those at the step (sd 0.0010
# across seeds); with the segment held at 9.06 ms, +0.0003 +- 0.0018 and +0.0004 +- 0.0018
# (measured, docs/physics.md). The stress error is turned into a strain by a modulus of the
# soil's plastic (loading) branch, Ks / d: 4 MPa for the paper's soil. While isotropic, a
# fifth of that strain per segment; while loading, PI gains of 0.3 and 0.1 held sigma3
# within 1-3 % of its target at 1, 4 and 10 kPa on the paper's soil (one-off runs; the
# proportional servo alone let it rise 25-100 % above).
SEGMENT_TIME_S = 9.06e-3
ISOTROPIC_GAIN = 0.2
PROPORTIONAL_GAIN, INTEGRAL_GAIN = 0.3, 0.1
# a cell is consolidated when the three stresses lie within this mean relative error
STRESS_TOLERANCE = 0.02
MAX_ISOTROPIC_SEGMENTS = 4000
# the fastest strain rates of the cell's sides (1/s): compaction, unloading, and while
# loading the lateral sides at most this many times the axial rate
COMPACTION_RATE_MAX, UNLOADING_RATE_MAX, LATERAL_RATE_FACTOR = 0.5, 0.05, 3.0
# On the plate's path the cell is first pressed from all sides to this stress, at most half
# the compaction stress: a deposited bed carries its own weight before the plate comes (3.6 kPa
# at 20 cm in the paper's bin). From the cloud the servo closes in at a rate proportional to
# its target: the quick 150-sphere cell did not reach 2 kPa in its 4000 segments.
PLATE_PRESTRESS_PA = 4000.0


def _cell_side(radii: list[float], count: int) -> float:
    """The cube that ``count`` spheres of these classes fill at CLOUD_SOLID_FRACTION."""
    solid = sum(n * 4.0 / 3.0 * math.pi * r**3
                for n, r in zip(contact.class_counts(radii, count), radii))
    return (solid / CLOUD_SOLID_FRACTION) ** (1.0 / 3.0)


def liggghts_triaxial_context(seed: int, particles: dict, contact_cfg: dict, model: dict,
                              triaxial: dict, fill: dict, sigma3: float) -> dict:
    """Context of ``liggghts/triaxial.in.j2`` at one confining pressure."""
    dt = (contact.liggghts_timestep(particles, contact_cfg, triaxial[CELL_TIMESTEP])
          if CELL_TIMESTEP in triaxial else timestep(particles, contact_cfg, fill))
    radii = contact.radius_classes(particles["radius_min_m"], particles["radius_max_m"],
                                   particles["size_classes"])
    d_mean = 2.0 * contact.mean_radius(particles["radius_min_m"], particles["radius_max_m"],
                                       particles["size_classes"])
    rate = loading_rate(triaxial["strain_rate_1_s"], triaxial["rate_with_pressure"], sigma3,
                        triaxial["confining_pressures_pa"])
    segment_steps = max(1, round(SEGMENT_TIME_S / dt))
    segment_time = segment_steps * dt
    # each segment shortens the cell by rate x segment_time of its length then
    segments = math.ceil(math.log(1.0 - triaxial["max_axial_strain"])
                         / math.log(1.0 - rate * segment_time))
    return {
        **soil_model_context(particles, contact_cfg, model, dt, wall_friction=0.0),
        "cell_side": _cell_side(radii, triaxial["specimen_particles"]),
        "particles": triaxial["specimen_particles"],
        "class_radii": radii,
        "mass_fraction": 1.0 / len(radii),
        "density": particles["density_kg_m3"],
        "seeds": liggghts_seeds(seed, len(radii) + 2),
        "sigma3": sigma3,
        # pressed as the bed is, unless the test's own stress is higher
        "compact": int(model["compaction_stress_pa"] > sigma3),
        "compaction_stress": model["compaction_stress_pa"],
        "compaction_path": model["cell_compaction"],
        "prestress": min(PLATE_PRESTRESS_PA, 0.5 * model["compaction_stress_pa"]),
        "loading_axis": model["cell_loading_axis"],
        "segment_steps": segment_steps,
        "segment_time": segment_time,
        "modulus": contact_cfg["shear_stiffness_n_m"] / d_mean,
        "isotropic_gain": ISOTROPIC_GAIN,
        "proportional_gain": PROPORTIONAL_GAIN,
        "integral_gain": INTEGRAL_GAIN,
        "stress_tolerance": STRESS_TOLERANCE,
        "ke_threshold": settle_checks(fill, dt)["ke_threshold"],
        "max_isotropic_segments": MAX_ISOTROPIC_SEGMENTS,
        "compaction_rate_max": COMPACTION_RATE_MAX,
        "unloading_rate_max": UNLOADING_RATE_MAX,
        "lateral_rate_max": LATERAL_RATE_FACTOR * rate,
        "strain_rate": rate,
        "max_strain": triaxial["max_axial_strain"],
        "loading_segments": segments,
        # about 200 records, each at a segment's end, where the stress is evaluated
        "record_every": segment_steps * max(1, segments // 200),
        "curve_file": "curve.txt",
    }


def liggghts_triaxial_input(micro: dict, *, seed: int, particles: dict, contact: dict,
                            liggghts_soil: dict, triaxial: dict, fill: dict,
                            pressure: float) -> dict:
    """The context of one confining pressure's deck for a soil's micro-parameters."""
    model = liggghts_material(contact, liggghts_soil, micro)
    return liggghts_triaxial_context(seed, particles, contact, model, triaxial, fill, pressure)


def render_liggghts_triaxial(material_path, out, *, seed: int, **setup) -> dict:
    """The deck of one confining pressure on a LIGGGHTS calibration's soil."""
    context = liggghts_triaxial_input(read_micro(material_path), seed=seed, **setup)
    render_input(TEMPLATE, context, out)
    return context


def run_liggghts_triaxial(files: dict, logs: dict, *, setup: dict, seed: int,
                          time_limit_s: float, launcher: str = "mpirun") -> dict:
    """One LIGGGHTS triaxial test in one job: the deck rendered (kept), then LIGGGHTS.
    ``files``: ``material`` in; ``deck``, ``curve``, ``provenance`` out. ``setup``:
    ``particles``, ``contact``, ``liggghts_soil``, ``triaxial``, ``fill``, ``pressure``."""
    return prepare_and_run(
        logs["prepare"],
        lambda: render_liggghts_triaxial(files["material"], files["deck"], seed=seed, **setup),
        "liggghts", files["deck"], outputs={"curve_file": files["curve"]},
        log_path=logs["engine"], provenance_path=files["provenance"], seed=seed,
        time_limit_s=time_limit_s, launcher=launcher)


def read_curve(path) -> pd.DataFrame:
    return read_print_table(path, CURVE_COLUMNS, "LIGGGHTS triaxial curve")


def summarise_run(curve_path, provenance_path) -> dict:
    """One run's strength: its curve's stresses averaged over a tenth of its records (the
    LIGGGHTS soil's stress swings from record to record as force chains form and fail, as in
    its shear box: calibration.shear_box.STRENGTH_WINDOW), then read as the YADE triaxial's."""
    curve = read_curve(curve_path)
    stresses = ["sigma1_pa", "sigma2_pa", "sigma3_pa", "deviator_pa"]
    curve[stresses] = moving_mean(curve[stresses], NO_PEAK_SMOOTHING)
    provenance = read_json(provenance_path)
    return {**summarise_curve(curve),
            "confining_pressure_pa": provenance["parameters"]["sigma3"],
            "seed": provenance["seed"],
            "particles": provenance["particles"],
            "porosity_consolidated": provenance["reported"]["porosity_consolidated"],
            # the sides' stress over the plate's at compaction, on the plate's path alone
            "compaction_lateral_ratio": provenance["reported"].get("compaction_lateral_ratio")}


def cells_table(runs) -> pd.DataFrame:
    """``runs``: (curve, provenance) path pairs. The strength table, one row per run sorted by
    confining pressure."""
    return pd.DataFrame([summarise_run(c, p) for c, p in runs]).sort_values(
        "confining_pressure_pa", ignore_index=True, kind="stable")


def tabulate_liggghts_cells(runs, table_path) -> pd.DataFrame:
    """``cells_table`` written: a calibration iteration's (calibration/iteration.py fits it)
    or the check's."""
    table = cells_table(runs)
    write_csv(table_path, table)
    return table


def _range(values) -> list[float] | None:
    """[min, max] of a column, or None for none."""
    return [float(values.min()), float(values.max())] if len(values) else None


def tabulate_liggghts_triaxial(runs, table_path, fit_path) -> dict:
    """The check's strength table (``tabulate_liggghts_cells``) and the Coulomb line through
    its peaks with its 95 % intervals, read as the calibrations read theirs (at the nominal
    confining pressures)."""
    table = tabulate_liggghts_cells(runs, table_path)
    fit = {**fit_peaks(table, "triaxial").as_dict(),
           "specimens": len(table),
           "porosity_consolidated": _range(table.porosity_consolidated),
           "peaks_at_end": int(table.peak_at_end.sum()),
           "compaction_lateral_ratio": _range(table.compaction_lateral_ratio.dropna()),
           "peaks": table[["confining_pressure_pa", "seed", "peak_sigma1_pa"]].to_dict(orient="records")}
    write_json(fit_path, fit)
    return fit
