"""The workflow's own templates on the real engines, on tiny inputs, judged by their physics."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from analysis.draft import read_force_series, write_pass_draft
from calibration.liggghts_triaxial import read_curve as read_liggghts_curve
from calibration.liggghts_triaxial import run_liggghts_triaxial, summarise_run
from calibration.materials import initial_micro, yade_material
from calibration.mohr import fit_envelope
from calibration.peaks import fit_peaks
from calibration.shear_box import (STRENGTH_WINDOW, read_shear_curve, render_liggghts_shear_box,
                                   shear_box_context, summarise_shear)
from calibration.triaxial import read_curve, summarise_curve, triaxial_context
from dempipe import contact
from dempipe.atomic import read_json, read_print_table, write_json
from dempipe.config import load_config
from dempipe.geometry import SweepGeometry
from dempipe.runner import EngineError
from dempipe.soil_model import liggghts_material, pull_off_context
from dempipe.stage import render_input, run_input
from dempipe.virtual_tests import YADE_STOP
from meshes.tool import make_sweep, place_tool
from soil_bin.bed import settle_bed, write_soil_material
from soil_bin.contexts import pass_context
from soil_bin.packing import read_dump
from tests.conftest import QUICK_CELL_SOIL, ROOT

pytestmark = pytest.mark.engine


def quick_bed(folder, quick, soil):
    """A quick bed of ``soil`` with the LIGGGHTS soil the calibration starts from: fill, then
    corrected (``soil_bin.bed.settle_bed``'s steps)."""
    write_soil_material(folder / "material.json", liggghts_material(
        quick["contact"], quick["liggghts_soil"], initial_micro(quick["liggghts_soil"])))
    return settle_bed(folder, material_path=folder / "material.json", seed=quick["seed"],
                      particles=quick["particles"], contact=quick["contact"], soil=soil,
                      bin_cfg=quick["bin"], fill=quick["fill"], time_limit_s=300)


@pytest.fixture(scope="module")
def bed_steps(tmp_path_factory, quick):
    return quick_bed(tmp_path_factory.mktemp("bed"), quick, quick["soil"])


@pytest.fixture(scope="module")
def settled_bed(bed_steps):
    step = bed_steps["fill"]
    return step["folder"], step["record"], step["packing"]


@pytest.fixture(scope="module")
def corrected_bed(bed_steps):
    step = bed_steps["corrected"]
    return step["folder"], step["record"], step["packing"]


def test_density_correction_brings_the_bed_to_the_target_bulk_density(settled_bed, corrected_bed):
    _, _, before = settled_bed
    _, record, after = corrected_bed
    assert record["reported"]["settled"] == 1 and record["particles"] == before["particles"]
    # the packing stays as it settled; the solid density takes the bulk density to the target
    assert after["packing_fraction"] == pytest.approx(before["packing_fraction"], abs=0.005)
    assert abs(after["bulk_density_error"]) < 0.03
    assert abs(before["bulk_density_error"]) > abs(after["bulk_density_error"])


def test_the_plate_compacts_the_bed_at_the_compaction_stress(settled_bed, quick):
    _, record, _ = settled_bed
    # the plate's own force over its area when the bed came to rest under it
    stress = quick["liggghts_soil"]["compaction_stress_pa"]
    assert record["reported"]["compacted"] == 1
    assert record["reported"]["compaction_stress_pa"] == pytest.approx(stress, rel=0.02)


def test_bed_settles_to_a_random_packing(settled_bed, quick):
    folder, record, summary = settled_bed
    assert record["reported"]["settled"] == 1
    assert record["reported"]["kinetic_energy_per_particle_j"] < quick["fill"]["settle_kinetic_energy_j"]
    # Random packings of frictional spheres in a box hold 0.55-0.64 solid; walls and the rough
    # surface lower the bed average a little below the core value, and the looser layer the
    # spheres pack against the side walls lowers the core across the whole bin below its
    # interior's.
    assert 0.50 < summary["bed_packing_fraction"] < summary["packing_fraction"] < 0.66
    assert summary["bed_packing_fraction"] < summary["core_packing_fraction"] < summary["packing_fraction"]
    density = quick["particles"]["density_kg_m3"]
    # masses in the dump carry six digits
    assert summary["bulk_density_kg_m3"] == pytest.approx(summary["packing_fraction"] * density, rel=1e-5)
    assert summary["particles"] == record["particles"] > 100


def test_bed_lies_inside_the_bin_and_below_its_insertion_height(settled_bed, quick):
    folder, record, summary = settled_bed
    frame = read_dump(folder / "particles.txt")
    length, width = quick["bin"]["length_m"], quick["bin"]["width_m"]
    assert (frame.x - frame.radius >= -1e-3).all() and (frame.x + frame.radius <= length + 1e-3).all()
    assert (frame.y - frame.radius >= -1e-3).all() and (frame.y + frame.radius <= width + 1e-3).all()
    assert (frame.z - frame.radius >= -1e-3).all()
    # The loose cloud (0.3 solid) collapses to about half its height.
    assert summary["bed_height_m"] < 0.7 * record["parameters"]["insert_zhi"]
    # the mass-equivalent surface lies under the ruler laid on the rough top, by about a radius
    r_max = quick["particles"]["radius_max_m"]
    assert summary["bed_height_m"] - 2 * r_max < summary["surface_height_m"] < summary["bed_height_m"]
    profile = pd.read_csv(folder / "solid_fraction_profile.csv")
    assert list(profile.columns) == ["z_m", "solid_fraction"]


def test_a_fill_with_more_solid_than_the_bin_holds_is_levelled_at_its_depth(tmp_path, quick):
    # a denser target puts in solid for 0.64 of the depth; this soil settles to about 0.6
    fill = quick_bed(tmp_path, quick, {**quick["soil"], "bulk_density_kg_m3": 2000.0})["fill"]
    frame = read_dump(fill["folder"] / "particles.txt")
    # no sphere's centre above the depth but for the few mm the bed swells by as its
    # overburden goes, and its surface there to the same few mm
    depth, r_min = quick["bin"]["soil_depth_m"], quick["particles"]["radius_min_m"]
    print(f"surface {fill['packing']['surface_height_m']:.4f} m, highest centre {frame.z.max():.4f} m")
    assert frame.z.max() < depth + 0.5 * r_min
    assert fill["packing"]["surface_height_m"] == pytest.approx(depth, abs=0.5 * r_min)


def test_time_step_is_a_small_fraction_of_the_contact_times(settled_bed):
    _, record, _ = settled_bed
    assert 0 < record["reported"]["timestep_rayleigh_fraction"] < 0.2
    assert 0 < record["reported"]["timestep_hertz_fraction"] < 0.2


def small(config, **changes):
    """A copy of a config with some sections changed, for shorter engine runs."""
    out = {key: dict(value) if isinstance(value, dict) else value for key, value in config.items()}
    for section, values in changes.items():
        out[section].update(values)
    return out


@pytest.fixture(scope="module")
def bonded_material(quick):
    # strong bonds (40 x Table 3) and moderate friction: the calibrated region of the quick case
    return yade_material(quick["particles"], quick["contact"], quick["bond"],
                         {"friction": 0.2, "strength_scale": 40.0})


def run_triaxial_script(config: dict, material: dict, pressure: float, folder) -> dict:
    """One triaxial test rendered into ``folder`` and run; its provenance record."""
    render_input("yade/triaxial.py.j2", triaxial_context(
        config["seed"], config["particles"], material, config["triaxial"], pressure),
        folder / "triaxial.py")
    return run_input("yade", folder / "triaxial.py",
                     outputs={"curve_file": folder / "curve.csv",
                              "spheres_file": folder / "spheres.csv",
                              "bonds_file": folder / "bonds.csv"},
                     log_path=folder / "run.log", provenance_path=folder / "prov.json",
                     seed=config["seed"], time_limit_s=300)


def run_to_the_end(config: dict, section: str = "triaxial") -> dict:
    """A config whose YADE test in ``section`` (its specimen, or with "shear_box" its box)
    loads to its limit strain or displacement, past its peak."""
    out = small(config)
    out[section].pop(YADE_STOP, None)
    return out


@pytest.fixture(scope="module", params=["walls", "periodic"])
def triaxial_runs(request, tmp_path_factory, quick, bonded_material):
    config = run_to_the_end(small(quick, triaxial={"max_axial_strain": 0.06,
                                                   "boundary": request.param}))
    runs = {}
    for pressure in config["triaxial"]["confining_pressures_pa"]:
        folder = tmp_path_factory.mktemp(f"triaxial_{request.param}{pressure:g}")
        record = run_triaxial_script(config, bonded_material, pressure, folder)
        runs[pressure] = (read_curve(folder / "curve.csv"), record, folder)
    return runs


def test_axial_stress_rises_under_compression_at_constant_confinement(triaxial_runs):
    for pressure, (curve, record, _) in triaxial_runs.items():
        loading = curve[curve.axial_strain > 0.005]
        assert loading.sigma3_pa.between(0.95 * pressure, 1.05 * pressure).all()
        assert curve.sigma1_pa.iloc[0] == pytest.approx(pressure, rel=0.05)
        assert curve.sigma1_pa.max() > 1.5 * pressure
        assert curve.axial_strain.max() >= 0.06
        assert record["reported"]["inertial_number"] <= 1e-3


def test_loading_stops_past_the_peak_and_leaves_the_peak_as_it_was(tmp_path, quick,
                                                                   bonded_material):
    # The same specimen loaded to 15 % and stopped once sigma1 has fallen 20 % below its peak:
    # the engine is deterministic, so the stopped curve is the full one cut short, and its
    # peak the same. Measured here: the peak at 1.0 % strain, the stop at 1.5 %, in 5201
    # loading steps against 56601.
    pressure = quick["triaxial"]["confining_pressures_pa"][0]
    drop = quick["triaxial"][YADE_STOP]
    records, curves = {}, {}
    for name, config in (("full", run_to_the_end(quick)), ("stopped", quick)):
        records[name] = run_triaxial_script(config, bonded_material, pressure, tmp_path / name)
        curves[name] = read_curve(tmp_path / name / "curve.csv")
    full, stopped = (summarise_curve(curves[k]) for k in ("full", "stopped"))
    assert stopped["peak_sigma1_pa"] == full["peak_sigma1_pa"]
    assert full["max_axial_strain"] >= quick["triaxial"]["max_axial_strain"]
    assert stopped["max_axial_strain"] < 0.5 * full["max_axial_strain"]
    # it stopped at the first record that had fallen that far
    sigma1 = curves["stopped"].sigma1_pa
    below = sigma1 <= (1 - drop) * sigma1.cummax()
    assert below.iloc[-1] and not below.iloc[:-1].any()
    assert (records["stopped"]["reported"]["loading_steps"]
            < 0.5 * records["full"]["reported"]["loading_steps"])


def test_bonds_form_after_consolidation_and_break_under_loading(triaxial_runs):
    for pressure, (curve, record, folder) in triaxial_runs.items():
        made = record["reported"]["bonds_initial"]
        # about two bonds per sphere in a packing at 0.56 solid (coordination ~4)
        assert made > record["particles"]
        assert curve.intact_bonds.iloc[0] <= made
        assert curve.intact_bonds.iloc[-1] < 0.8 * made
        bonds = pd.read_csv(folder / "bonds.csv")
        assert len(bonds) == made and bonds.intact.sum() == record["reported"]["bonds_final"]


def test_periodic_cell_packs_denser_than_walls(tmp_path, quick, bonded_material):
    # The same spheres consolidated at the same stress: walls leave a looser layer along each
    # face, a periodic cell has none (measured with 150 spheres: porosity 0.44 against 0.35).
    porosity = {}
    for boundary in ("walls", "periodic"):
        config = small(quick, triaxial={"max_axial_strain": 0.002, "boundary": boundary,
                                        "consolidation_friction": 0.0})
        record = run_triaxial_script(config, bonded_material,
                                     config["triaxial"]["confining_pressures_pa"][0],
                                     tmp_path / boundary)
        porosity[boundary] = record["reported"]["porosity_consolidated"]
    assert 0.30 < porosity["periodic"] < porosity["walls"] - 0.03 < 0.5


def test_plane_strain_holds_an_intermediate_stress_and_a_higher_peak(tmp_path, quick,
                                                                      bonded_material):
    # The same packing loaded twice at 40 kPa. With its z strain held, the cell carries a
    # sigma2 between sigma3 and sigma1, and that confinement raises the peak (measured on the
    # paper's 600 spheres at 4 and 10 kPa: +37-41 % on sigma1).
    curves = {}
    for loading in ("axisymmetric", "plane_strain"):
        config = small(quick, triaxial={"max_axial_strain": 0.06, "loading": loading})
        pressure = config["triaxial"]["confining_pressures_pa"][-1]
        run_triaxial_script(config, bonded_material, pressure, tmp_path / loading)
        curves[loading] = read_curve(tmp_path / loading / "curve.csv")
    assert (curves["axisymmetric"].sigma2_pa == curves["axisymmetric"].sigma3_pa).all()
    axisymmetric, plane = (summarise_curve(curves[k]) for k in ("axisymmetric", "plane_strain"))
    b = ((plane["peak_sigma2_pa"] - plane["sigma3_pa"])
         / (plane["peak_sigma1_pa"] - plane["sigma3_pa"]))
    assert 0.1 < b < 0.7
    assert plane["sigma3_pa"] == pytest.approx(pressure, rel=0.05)
    assert plane["peak_sigma1_pa"] > 1.1 * axisymmetric["peak_sigma1_pa"]


def test_strength_rises_with_confinement_and_gives_finite_friction_angle(triaxial_runs):
    pressures = sorted(triaxial_runs)
    peaks = [summarise_curve(triaxial_runs[p][0])["peak_sigma1_pa"] for p in pressures]
    assert peaks[1] > peaks[0]
    envelope = fit_envelope(pressures, peaks)
    assert 0 < envelope.friction_angle < 60 and math.isfinite(envelope.cohesion)
    # bonds add strength: a positive intercept of the Coulomb line
    assert envelope.cohesion > 0


def small_box(config: dict, max_shear_displacement: float) -> dict:
    """A dense 150-sphere YADE box (consolidated frictionless) sheared that far."""
    return small(config, shear_box={"max_shear_displacement": max_shear_displacement,
                                    "specimen_particles": 150},
                 triaxial={"consolidation_friction": 0.0})


def run_yade_box(config: dict, material: dict, stress: float, folder):
    """One YADE shear box rendered into ``folder`` and run: its curve and provenance record."""
    render_input("yade/shear_box.py.j2", shear_box_context(
        config["seed"], config["particles"], material, config["shear_box"], config["triaxial"],
        stress), folder / "shear_box.py")
    record = run_input("yade", folder / "shear_box.py", outputs={"curve_file": folder / "shear.csv"},
                       log_path=folder / "run.log", provenance_path=folder / "prov.json",
                       seed=config["seed"], time_limit_s=300)
    return read_shear_curve(folder / "shear.csv"), record


def test_shear_box_peak_rises_with_normal_stress(tmp_path, quick, bonded_material):
    # At the quick config's friction 0.1 this box at 1 kPa dilates before its peak and
    # collapses after it, faster than the lid follows: the stress swung 0.16-2.9 kPa (median
    # 0.83), measured; the fit takes the stress acting at each peak.
    config = run_to_the_end(small_box(quick, 0.05), "shear_box")
    peaks, shares = {}, {}
    for stress in config["shear_box"]["normal_stresses_pa"]:
        curve, record = run_yade_box(config, bonded_material, stress, tmp_path / f"s{stress:g}")
        summary = summarise_shear(curve, stress, STRENGTH_WINDOW["yade"])
        # the servo holds the lid's force: normal stress on the shrinking area stays near target
        assert curve.normal_stress_pa.median() == pytest.approx(stress, rel=0.15)
        assert summary["bonds_final"] < summary["bonds_initial"] == record["reported"]["bonds_initial"]
        peaks[stress] = summary["peak_tau_pa"]
        shares[stress] = summary["edge_tau_at_peak_pa"] / summary["peak_tau_pa"]
    low, *_, high = sorted(peaks)
    assert 0 < peaks[low] < peaks[high]
    # the frames' edges resist the shear, never drive it, and the spheres across the plane
    # carry most of it (measured: 15-25 % of the peaks here, 8-13 % in Table 2's 1600-sphere
    # box, where the spheres' own forces across the plane were summed to check it)
    assert all(0 < share < 0.5 for share in shares.values())


def test_shearing_stops_past_the_peak_and_leaves_the_peak_as_it_was(tmp_path, quick,
                                                                   bonded_material):
    # The same box sheared to 10 % of its side and stopped once tau has fallen 20 % below its
    # peak: the stopped curve is the full one cut short. Measured here: the peak at 4.1 mm,
    # the stop 7 records later, in 2201 shear steps against 14801.
    stress = quick["shear_box"]["normal_stresses_pa"][0]
    drop = quick["shear_box"][YADE_STOP]
    runs = {name: run_yade_box(config, bonded_material, stress, tmp_path / name)
            for name, config in (("full", run_to_the_end(small_box(quick, 0.1), "shear_box")),
                                 ("stopped", small_box(quick, 0.1)))}
    (full, full_record), (stopped, stopped_record) = runs["full"], runs["stopped"]
    assert full.travel_fraction.iloc[-1] >= 1.0 > stopped.travel_fraction.iloc[-1]
    pd.testing.assert_frame_equal(stopped, full.iloc[:len(stopped)])
    read = {name: summarise_shear(curve, stress, STRENGTH_WINDOW["yade"])
            for name, (curve, _) in runs.items()}
    assert read["stopped"]["peak_tau_pa"] == read["full"]["peak_tau_pa"]
    assert not read["stopped"]["peak_at_end"]
    # it stopped at the first record that had fallen that far below a peak above the floor
    tau = stopped.tau_pa
    below = (tau <= (1 - drop) * tau.cummax()) & (tau.cummax() > 0.1 * stress)
    assert below.iloc[-1] and not below.iloc[:-1].any()
    assert (stopped_record["reported"]["shear_steps"]
            < 0.5 * full_record["reported"]["shear_steps"])


def liggghts_shear_run(folder, config, micro, stress):
    write_json(folder / "micro.json", micro)
    render_liggghts_shear_box(folder / "micro.json", folder / "shear_box.in", seed=config["seed"],
                              particles=config["particles"], contact=config["contact"],
                              liggghts_soil=config["liggghts_soil"],
                              shear_box=config["shear_box"], fill=config["fill"],
                              normal_stress=stress)
    return run_input("liggghts", folder / "shear_box.in",
                     outputs={"curve_file": folder / "out" / "shear.txt"},
                     inputs={key: folder / name for key, name in (
                         ("lower_file", "lower.stl"), ("upper_file", "upper.stl"),
                         ("lid_file", "lid.stl"))},
                     log_path=folder / "run.log", provenance_path=folder / "out" / "prov.json",
                     seed=config["seed"], time_limit_s=300)


def pull_off_curve(folder, config, model, radius, max_overlap):
    render_input("liggghts/pull_off.in.j2", pull_off_context(
        config["particles"], config["contact"], model, radius=radius, max_overlap=max_overlap),
        folder / "pull.in")
    run_input("liggghts", folder / "pull.in", outputs={"force_file": folder / "out" / "force.txt"},
              log_path=folder / "run.log", provenance_path=folder / "out" / "prov.json",
              seed=None, time_limit_s=120)
    return read_print_table(folder / "out" / "force.txt", ("overlap_m", "force_n"), "pull-off curve")


@pytest.mark.parametrize("load", [0.5, 3.0], ids=["inside-plastic-range", "past-plastic-range"])
def test_two_soil_spheres_hold_the_pull_off_their_contact_parameters_predict(tmp_path, quick, load):
    model = liggghts_material(quick["contact"], quick["liggghts_soil"], initial_micro(quick["liggghts_soil"]))
    particles = quick["particles"]
    radius = contact.mean_radius(particles["radius_min_m"], particles["radius_max_m"],
                                 particles["size_classes"])
    # the contact the config describes: loading at Ks, unloading at Kn, adhesion kc = ratio Kn
    ks, kn = quick["contact"]["shear_stiffness_n_m"], quick["contact"]["normal_stiffness_n_m"]
    adhesion = model["adhesion_stiffness_ratio"] * kn / ks
    reff = radius / 2
    limit = contact.hysteresis_limit_overlap(kn / ks, model["plasticity_depth"], reff)
    curve = pull_off_curve(tmp_path, quick, model, radius, load * limit)
    predicted = contact.hysteresis_pull_off(ks, kn / ks, adhesion, model["plasticity_depth"],
                                            reff, load * limit)
    # pressed along the plastic branch Ks, the elastic Kn past its range (repulsion positive)
    pressed = ks * min(load, 1.0) * limit + kn * max(load - 1.0, 0.0) * limit
    assert curve.force_n.max() == pytest.approx(pressed, rel=0.2)
    # then held in tension (negative) while pulled apart
    print(f"load {load} x plastic range: pressed {curve.force_n.max():.4g} N (expected "
          f"{pressed:.4g}), pull-off {-curve.force_n.min():.4g} N (predicted {predicted:.4g})")
    assert -curve.force_n.min() == pytest.approx(predicted, rel=0.2)
    # and parted in the end
    assert curve.overlap_m.iloc[-1] < 0 and curve.force_n.iloc[-1] == 0


# The column's sliding friction: at the calibrated 0.001 the twin without adhesion flows, and
# its lid never reached the compaction stress (measured), so there is nothing to compare.
COLUMN_FRICTION = 0.1


def column(folder, config, adhesion_ratio):
    """The quick shear-box specimen of the soil the calibration starts from, with
    COLUMN_FRICTION, compacted and freed as an unconfined column."""
    soil = {**config["liggghts_soil"], "adhesion_stiffness_ratio": adhesion_ratio}
    write_json(folder / "micro.json", {**initial_micro(config["liggghts_soil"]),
                                       "friction": COLUMN_FRICTION})
    render_liggghts_shear_box(folder / "micro.json", folder / "column.in", seed=config["seed"],
                              particles=config["particles"], contact=config["contact"],
                              liggghts_soil=soil, shear_box=config["shear_box"],
                              fill=config["fill"], normal_stress=10000.0, test="column")
    record = run_input("liggghts", folder / "column.in", outputs={},
                       inputs={key: folder / name for key, name in (
                           ("lower_file", "lower.stl"), ("upper_file", "upper.stl"),
                           ("lid_file", "lid.stl"))},
                       log_path=folder / "run.log", provenance_path=folder / "prov.json",
                       seed=config["seed"], time_limit_s=300)
    return record["reported"]


def test_compacted_cohesive_soil_stands_as_a_column_the_same_soil_without_adhesion_cannot(tmp_path, quick):
    cohesive = column(tmp_path / "cohesive", quick, quick["liggghts_soil"]["adhesion_stiffness_ratio"])
    loose = column(tmp_path / "no_adhesion", quick, 1e-6)
    assert cohesive["compacted"] == loose["compacted"] == 1
    # half a second free under gravity: the cohesive block keeps its height and footprint
    assert cohesive["height_after_m"] > 0.97 * cohesive["height_before_m"]
    assert cohesive["outside_fraction"] < 0.05
    # without adhesion the same specimen slumps out of its footprint
    assert loose["height_after_m"] < 0.8 * loose["height_before_m"]
    assert loose["outside_fraction"] > 0.3


def liggghts_triaxial(folder, config, adhesion_ratio, pressure, micro=None, **soil_changes):
    """The quick LIGGGHTS soil the calibration starts from (or ``micro``) in the periodic
    triaxial cell."""
    write_json(folder / "material.json", micro or initial_micro(config["liggghts_soil"]))
    soil = {**config["liggghts_soil"], "adhesion_stiffness_ratio": adhesion_ratio, **soil_changes}
    files = {"material": folder / "material.json", "deck": folder / "triaxial.in",
             "curve": folder / "curve.txt", "provenance": folder / "provenance.json"}
    run_liggghts_triaxial(files, {"prepare": folder / "prepare.log", "engine": folder / "run.log"},
                          setup={"particles": config["particles"], "contact": config["contact"],
                                 "liggghts_soil": soil, "triaxial": config["triaxial"],
                                 "fill": config["fill"], "pressure": pressure},
                          seed=config["seed"], time_limit_s=300)
    return summarise_run(files["curve"], files["provenance"]), read_liggghts_curve(files["curve"])


def test_liggghts_triaxial_cell_holds_sigma3_and_its_cohesive_soil_outlasts_its_twin(tmp_path, quick):
    pressure = quick["triaxial"]["confining_pressures_pa"][0]
    cohesive, curve = liggghts_triaxial(tmp_path / "cohesive", quick,
                                        quick["liggghts_soil"]["adhesion_stiffness_ratio"], pressure)
    loose, _ = liggghts_triaxial(tmp_path / "no_adhesion", quick, 1e-6, pressure)
    print(f"sigma3 {curve.sigma3_pa.median():.0f} Pa (median), peak sigma1 "
          f"{cohesive['peak_sigma1_pa']:.0f} Pa cohesive, {loose['peak_sigma1_pa']:.0f} Pa without "
          f"adhesion; porosity {cohesive['porosity_consolidated']:.3f}")
    # the servo holds the cell's sides at sigma3 while z is shortened to the end strain
    assert curve.sigma3_pa.median() == pytest.approx(pressure, rel=0.05)
    assert cohesive["max_axial_strain"] >= 0.98 * quick["triaxial"]["max_axial_strain"]
    # a granular solid: compressed, it carries more than its confinement, and packs like one
    assert cohesive["peak_sigma1_pa"] > 1.5 * pressure
    assert 0.30 < cohesive["porosity_consolidated"] < 0.45
    # the same compacted specimen without adhesion is weaker
    assert cohesive["peak_sigma1_pa"] > 1.3 * loose["peak_sigma1_pa"]


def test_a_cell_pressed_as_the_plate_presses_the_bed_carries_k0_on_its_sides_and_loads_across(tmp_path, quick):
    # Pressed along z alone with x and y held, a frictional soil's sides carry K0 of the
    # plate's stress, under 1 (Jaky: 1 - sin phi, 0.47 at 32 deg); pressed from all sides
    # they would carry all of it. The paper's soil read 0.42-0.43 (1200 spheres, 4 -> 40 kPa);
    # this 150-sphere cell of the quick cell soil, 4 -> 20 kPa, 0.83; the quick box's soil at
    # sliding friction 0.03, 0.91 (measured). Loaded along x, x is the axis that shortens to
    # the end strain while y and z hold sigma3.
    pressure = quick["triaxial"]["confining_pressures_pa"][0]
    soil = {key: QUICK_CELL_SOIL[key] for key in ("friction", "rolling_model", "rolling_friction")}
    run, curve = liggghts_triaxial(tmp_path / "plate", quick,
                                   quick["liggghts_soil"]["adhesion_stiffness_ratio"], pressure,
                                   cell_compaction="plate", cell_loading_axis="x", **soil)
    k0 = read_json(tmp_path / "plate" / "provenance.json")["reported"]["compaction_lateral_ratio"]
    print(f"K0 {k0:.3f}; peak sigma1 {run['peak_sigma1_pa']:.0f} Pa, sigma3 "
          f"{curve.sigma3_pa.median():.0f} Pa (median)")
    assert 0.2 < k0 < 0.95
    assert run["max_axial_strain"] >= 0.98 * quick["triaxial"]["max_axial_strain"]
    assert curve.sigma3_pa.median() == pytest.approx(pressure, rel=0.05)
    assert run["peak_sigma1_pa"] > 1.5 * pressure


def test_epsd_rolling_springs_make_the_soil_stronger_in_the_cell_than_cdt_torques(tmp_path, quick):
    # A cohesionless soil at sliding friction 0.5 and rolling friction 0.6: CDT's torque has
    # no spring, so a contact at rest holds no moment and the packing rolls much as without it
    # (peak ratio 2.25-2.49, phi 23-25 deg, over three seeds at 10 kPa); EPSD's capped spring
    # holds the moment (3.50-4.08, phi 34-37 deg; measured).
    pressure = quick["triaxial"]["confining_pressures_pa"][0]
    micro = {"friction": 0.5, "strength_scale": 1.0}
    ratio = {}
    for model in ("cdt", "epsd"):
        run, _ = liggghts_triaxial(tmp_path / model, quick, 1e-6, pressure, micro,
                                   rolling_model=model, rolling_friction=0.6)
        ratio[model] = run["peak_sigma1_pa"] / run["sigma3_pa"]
    print(f"peak sigma1 / sigma3: cdt {ratio['cdt']:.2f}, epsd {ratio['epsd']:.2f}")
    # sin phi = (R - 1) / (R + 1): R 3 is phi 30 deg
    assert ratio["epsd"] > 3.0
    assert ratio["epsd"] > 1.3 * ratio["cdt"]


def test_liggghts_shear_box_gives_a_coulomb_strength(tmp_path, quick):
    micro = initial_micro(quick["liggghts_soil"])
    config = small(quick, shear_box={"lid_servo": "pi"})
    rows = {}
    for stress in quick["shear_box"]["normal_stresses_pa"]:
        record = liggghts_shear_run(tmp_path / f"s{stress:g}", config, micro, stress)
        assert record["reported"]["consolidated"] == 1
        curve = read_shear_curve(tmp_path / f"s{stress:g}" / "out" / "shear.txt")
        # The PI servo holds the lid's force while the specimen dilates under it (the
        # proportional one let the stress rise to 1.6 and 5.5 kPa at 1 and 4 kPa, measured);
        # on the shrinking contact area the stress still rises, so the fit takes the stress
        # acting at each peak.
        side = read_json(tmp_path / f"s{stress:g}" / "shear_box.in.context.json")["side"]
        force = curve.normal_stress_pa * side * (side - curve.shear_displacement_m)
        print(f"{stress:g} Pa: lid force {force.median() / (stress * side**2):.3f} x target "
              f"(median), {force.quantile(0.05) / (stress * side**2):.3f}-"
              f"{force.quantile(0.95) / (stress * side**2):.3f} (5-95 %)")
        assert force.median() == pytest.approx(stress * side**2, rel=0.05)
        rows[stress] = summarise_shear(curve, stress, STRENGTH_WINDOW["liggghts"])
    fit = fit_peaks(pd.DataFrame(list(rows.values())), "shear_box")
    low, *_, high = sorted(rows)
    assert 0 < rows[low]["peak_tau_pa"] < rows[high]["peak_tau_pa"]
    # a frictional, cohesive soil: not a fluid, not a rock
    assert 10 < fit.friction_angle < 60 and -5e3 < fit.cohesion < 50e3


def test_liggghts_shear_box_lid_consolidates_a_paper_size_specimen(tmp_path):
    # With the lid servo present during deposition, the paper's specimen (then 400 spheres
    # of 23-39 mm; 1600 now) met the lid while falling and the lid shot through it to
    # z = -2084 m.
    paper = load_config(ROOT / "config" / "paper.yaml")
    config = small(paper, shear_box={"max_shear_displacement": 0.01})
    record = liggghts_shear_run(tmp_path, config, initial_micro(paper["liggghts_soil"]), 20000.0)
    assert record["reported"]["consolidated"] == 1
    assert record["particles"] == paper["shear_box"]["specimen_particles"]
    curve = read_shear_curve(tmp_path / "out" / "shear.txt")
    assert curve.normal_stress_pa.median() == pytest.approx(20000.0, rel=0.3)
    # the lid rests on the specimen: above the shear plane, below the frames' top
    box = read_json(tmp_path / "shear_box.in.context.json")
    assert box["plane"] < record["reported"]["specimen_height_m"] < box["frame_top"]


def test_liggghts_shear_box_that_cannot_consolidate_fails_clearly(tmp_path, quick):
    # one check interval (0.05 s) is far too short for the lid to bring the cloud to the stress
    with pytest.raises(EngineError, match="lid did not reach the (compaction|normal) stress"):
        liggghts_shear_run(tmp_path, small(quick, fill={"max_settle_time_s": 0.05}),
                           initial_micro(quick["liggghts_soil"]), 10000.0)
    assert not (tmp_path / "out" / "shear.txt").exists()


@pytest.fixture(scope="module")
def passes(tmp_path_factory, quick, corrected_bed):
    """Two passes of the quick sweep through the one settled bed, at the study's two depths."""
    soil, _, packing = corrected_bed
    folder = tmp_path_factory.mktemp("passes")
    geometry = SweepGeometry(**{**quick["tool"]["geometry"], "rake_deg": 25.0})
    make_sweep(geometry, folder / "sweep.stl", element_size=quick["particles"]["radius_min_m"],
               depth=max(quick["study"]["depth_m"]))
    gap = quick["particles"]["radius_max_m"]
    runs = {}
    for depth in quick["study"]["depth_m"]:
        run = folder / f"depth{depth:g}"
        placed = place_tool(folder / "sweep.stl", run / "tool.stl", bin_cfg=quick["bin"],
                            soil_surface=packing["surface_height_m"], depth=depth, gap=gap)
        travel = quick["bin"]["length_m"] - 2 * gap - placed["front_x_m"]
        render_input("liggghts/pass.in.j2", pass_context(
            quick["particles"], quick["contact"], read_json(soil.parent / "material.json")["liggghts"],
            quick["bin"], quick["fill"], speed=3.0,
            front_start=placed["front_x_m"], travel=travel, output_interval_s=1e-3,
            vtk_interval_s=0), run / "pass.in")
        record = run_input("liggghts", run / "pass.in", outputs={"force_file": run / "force.txt",
                                                                 "snapshot_file": run / "snapshot.txt"},
                           inputs={"restart_file": soil / "settled.restart",
                                   "tool_file": run / "tool.stl"},
                           log_path=run / "pass.log", provenance_path=run / "prov.json",
                           seed=quick["seed"], time_limit_s=300)
        summary = write_pass_draft(run / "force.txt", run / "tool.stl", run / "snapshot.txt",
                                   run / "pass.in.context.json", run / "draft.json",
                                   condition={"depth_m": depth}, bin_length=quick["bin"]["length_m"],
                                   sphere_diameter=2 * contact.mean_radius(
                                       quick["particles"]["radius_min_m"],
                                       quick["particles"]["radius_max_m"],
                                       quick["particles"]["size_classes"]))
        runs[depth] = (read_force_series(run / "force.txt"), summary, record)
    return runs


def test_pass_draft_is_positive_and_rises_with_depth(passes):
    (shallow, (_, s_low, _)), (deep, (_, s_high, _)) = sorted(passes.items())
    for summary in (s_low, s_high):
        assert math.isfinite(summary["draft_mean_n"]) and summary["draft_mean_n"] > 0
        assert summary["draft_mean_n"] > summary["draft_ci95_n"] > 0
        # a few kN at most for a 0.2 m sweep in a shallow bed of 3 kg spheres
        assert summary["draft_mean_n"] < 20e3
    assert s_high["draft_mean_n"] > s_low["draft_mean_n"]


def test_the_soil_fails_ahead_of_the_tool_and_the_window_keeps_clear_of_it(passes, quick):
    (shallow, (_, s_low, _)), (deep, (_, s_high, _)) = sorted(passes.items())
    for depth, summary in ((shallow, s_low), (deep, s_high)):
        # the disturbed zone reaches past the tool's face, and not across the bin
        assert 0.5 * depth <= summary["rupture_distance_m"] <= quick["bin"]["length_m"] / 3
        # the steady window keeps clear of it at both ends
        assert summary["window_start_m"] >= summary["rupture_distance_m"]
    assert s_high["rupture_distance_m"] >= s_low["rupture_distance_m"]


def test_passes_reuse_one_settled_bed_and_record_the_force_at_1khz(passes, corrected_bed):
    soil, fill_record, _ = corrected_bed
    restart_hash = fill_record["outputs_sha256"]["settled.restart"]
    for series, _, record in passes.values():
        assert record["inputs_sha256"]["settled.restart"] == restart_hash
        assert record["particles"] == fill_record["particles"]  # no particle lost
        interval = record["parameters"]["output_every"] * record["parameters"]["timestep"]
        assert interval <= 1e-3 and np.allclose(np.diff(series.time_s), interval, rtol=1e-6)
        assert record["reported"]["timestep_hertz_fraction"] < 0.2


def test_a_loop_stepping_the_compaction_makes_the_cell_denser_and_stronger(tmp_path, quick):
    # The compaction lever (liggghts_soil.calibrate_c_with: compaction_stress_pa): the
    # cohesion factor doubles the stress the plate-pressed cell is compacted at, so more of
    # its contacts pass their plastic range and keep the pull-off. The paper's 2400-sphere
    # cells, pressed at 80 kPa instead of 40, peaked 24-67 % higher (docs/physics.md).
    pressure = quick["triaxial"]["confining_pressures_pa"][0]
    soil = {key: QUICK_CELL_SOIL[key] for key in ("friction", "rolling_model", "rolling_friction")}
    runs = {}
    for scale in (1.0, 2.0):
        runs[scale], _ = liggghts_triaxial(
            tmp_path / f"x{scale:g}", quick, quick["liggghts_soil"]["adhesion_stiffness_ratio"],
            pressure, {"friction": soil["friction"], "strength_scale": scale},
            calibrate_c_with="compaction_stress_pa", cell_compaction="plate",
            cell_loading_axis="x", **soil)
    print({scale: (round(run["peak_sigma1_pa"]), round(run["porosity_consolidated"], 4))
           for scale, run in runs.items()})
    assert runs[2.0]["porosity_consolidated"] < runs[1.0]["porosity_consolidated"]
    assert runs[2.0]["peak_sigma1_pa"] > 1.1 * runs[1.0]["peak_sigma1_pa"]
