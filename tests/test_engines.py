"""The workflow's own templates on the real engines, on tiny inputs, judged by their physics."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from analysis.packing import read_dump, tabulate_bed
from calibration.triaxial import read_curve, summarise_curve
from dempipe.contexts import fill_context, triaxial_context
from dempipe.render import render_to
from dempipe.runner import run_engine

pytestmark = pytest.mark.engine


@pytest.fixture(scope="module")
def settled_bed(tmp_path_factory, quick):
    folder = tmp_path_factory.mktemp("fill")
    context = fill_context(quick["seed"], quick["particles"], quick["contact"], quick["soil"],
                           quick["bin"], quick["fill"])
    render_to("liggghts/fill.in.j2", context, folder / "fill.in")
    record = run_engine(
        "liggghts", folder / "fill.in",
        outputs={"particles.txt": folder / "particles.txt",
                 "settled.restart": folder / "settled.restart"},
        log_path=folder / "fill.log", provenance_path=folder / "provenance.json",
        parameters=context, seed=quick["seed"], time_limit_s=300)
    summary = tabulate_bed(folder / "particles.txt", folder / "packing.json",
                           folder / "profile.csv", length=quick["bin"]["length_m"],
                           width=quick["bin"]["width_m"],
                           target_bulk_density=quick["soil"]["bulk_density_kg_m3"],
                           slice_height=quick["particles"]["radius_min_m"])
    return folder, record, summary


def test_bed_settles_to_a_random_packing(settled_bed, quick):
    folder, record, summary = settled_bed
    assert record["reported"]["settled"] == 1
    assert record["reported"]["kinetic_energy_per_particle_j"] < quick["fill"]["settle_kinetic_energy_j"]
    # Random packings of frictional spheres in a box hold 0.55-0.64 solid; walls and the rough
    # surface lower the bed average a little below the core value.
    assert 0.50 < summary["packing_fraction"] < summary["core_packing_fraction"] < 0.66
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
    profile = pd.read_csv(folder / "profile.csv")
    assert list(profile.columns) == ["z_m", "solid_fraction"]


def test_time_step_is_a_small_fraction_of_the_contact_times(settled_bed):
    _, record, _ = settled_bed
    assert 0 < record["reported"]["timestep_rayleigh_fraction"] < 0.2
    assert 0 < record["reported"]["timestep_hertz_fraction"] < 0.2


@pytest.fixture(scope="module")
def triaxial_runs(tmp_path_factory, quick):
    runs = {}
    for pressure in quick["triaxial"]["confining_pressures_pa"]:
        folder = tmp_path_factory.mktemp(f"triaxial{pressure:g}")
        context = triaxial_context(quick["seed"], quick["particles"], quick["contact"],
                                   quick["triaxial"], pressure)
        render_to("yade/triaxial.py.j2", context, folder / "triaxial.py")
        record = run_engine("yade", folder / "triaxial.py",
                            outputs={"curve.csv": folder / "curve.csv"},
                            log_path=folder / "run.log", provenance_path=folder / "prov.json",
                            parameters=context, seed=quick["seed"], time_limit_s=300)
        runs[pressure] = (read_curve(folder / "curve.csv"), record)
    return runs


def test_axial_stress_rises_under_compression_at_constant_confinement(triaxial_runs):
    for pressure, (curve, record) in triaxial_runs.items():
        loading = curve[curve.axial_strain > 0.005]
        assert loading.sigma3_pa.between(0.97 * pressure, 1.03 * pressure).all()
        assert curve.sigma1_pa.iloc[0] == pytest.approx(pressure, rel=0.03)
        assert curve.sigma1_pa.max() > 1.2 * pressure
        assert curve.axial_strain.max() >= 0.04
        assert record["reported"]["inertial_number"] <= 1e-3


def test_strength_rises_with_confinement_and_gives_a_plausible_friction_angle(triaxial_runs):
    (low, (c_low, _)), (high, (c_high, _)) = sorted(triaxial_runs.items())[:2]
    s_low, s_high = summarise_curve(c_low), summarise_curve(c_high)
    assert s_high["peak_sigma1_pa"] > s_low["peak_sigma1_pa"]
    # Friction-only spheres (no bonds yet): the Mohr-Coulomb slope through the two peaks,
    # sigma1 = N sigma3 (+ cohesion term), must give a positive angle below 45 deg.
    slope = (s_high["peak_sigma1_pa"] - s_low["peak_sigma1_pa"]) / (high - low)
    phi = math.degrees(2 * math.atan(math.sqrt(slope)) - math.pi / 2)
    assert 3 < phi < 45
