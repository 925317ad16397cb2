"""Reading a direct-shear curve's strength, on synthetic curves (built here, not engine output)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from calibration.iteration import history_table
from calibration.shear_box import STRENGTH_WINDOW, across_plane, summarise_shear


def synthetic_curve(tau):
    displacement = np.linspace(0.0, 0.05, tau.size)
    return pd.DataFrame({"shear_displacement_m": displacement, "tau_pa": tau,
                         "normal_stress_pa": np.full(tau.size, 4000.0),
                         "normal_displacement_m": displacement / 10})


def test_a_curve_still_rising_at_the_limit_has_no_peak():
    rising = summarise_shear(synthetic_curve(np.linspace(0, 9000, 101)), 4000.0, 0.0)
    assert rising["peak_at_end"] and rising["peak_tau_pa"] == 9000.0
    peaked = summarise_shear(synthetic_curve(9000 * np.sin(np.linspace(0, 2.5, 101))), 4000.0,
                             0.0)
    assert not peaked["peak_at_end"] and peaked["shear_displacement_at_peak_m"] < 0.04


def test_a_box_stopped_past_its_peak_has_one_though_the_peak_is_near_its_end():
    # synthetic, like the paper config's 1 kPa YADE box, whose brittle peak came at 4.6 mm
    # and the stop 0.5 mm later, of a 93.5 mm travel: here the peak at 4.9 mm, the fall to
    # 7 kPa in the last two records
    displacement = np.linspace(0.0, 0.0051, 52)
    tau = np.where(displacement <= 0.0049, 9000.0 * displacement / 0.0049, 7000.0)
    curve = synthetic_curve(tau).assign(shear_displacement_m=displacement)
    assert summarise_shear(curve, 1000.0, 0.0)["peak_at_end"]
    stopped = curve.assign(travel_fraction=displacement / 0.0935)
    assert not summarise_shear(stopped, 1000.0, 0.0)["peak_at_end"]


def test_the_liggghts_reading_is_not_lifted_by_record_to_record_noise():
    # synthetic: a rising curve as the LIGGGHTS box draws it (200 records, swings of 5 %)
    clean = 9000.0 * (1.0 - np.exp(-np.linspace(0.0, 4.0, 200)))
    noisy = clean + np.random.default_rng(1).normal(0.0, 450.0, clean.size)
    window = STRENGTH_WINDOW["liggghts"]
    truth = summarise_shear(synthetic_curve(clean), 4000.0, window)["peak_tau_pa"]
    read = summarise_shear(synthetic_curve(noisy), 4000.0, window)
    assert read["peak_tau_pa"] == pytest.approx(truth, rel=0.03)
    # the largest record would be the noise's maximum, several per cent high
    assert summarise_shear(synthetic_curve(noisy), 4000.0, 0.0)["peak_tau_pa"] > 1.05 * truth


def test_the_yade_reading_keeps_a_brittle_peak():
    # synthetic: bonds breaking within a few records, then a residual plateau
    records = np.arange(200)
    tau = 4000.0 + 6000.0 * np.exp(-0.5 * ((records - 20) / 3.0) ** 2)
    assert summarise_shear(synthetic_curve(tau), 4000.0,
                           STRENGTH_WINDOW["yade"])["peak_tau_pa"] == pytest.approx(10000.0)


def test_the_history_counts_the_specimens_without_a_peak(quick):
    peaks = [{"applied_normal_stress_pa": s, "peak_tau_pa": 1000.0 + s,
              "normal_stress_at_peak_pa": s, "peak_at_end": at_limit}
             for s, at_limit in ((1000, True), (1000, False), (4000, True))]
    fit = {"iteration": 0, "friction": 0.1, "strength_scale": 1.0, "peaks": peaks,
           "points": 3, "cohesion_pa": 1000.0, "friction_angle_deg": 45.0}
    table = history_table([fit], "liggghts", "shear_box",
                          {key: quick[key] for key in ("contact", "liggghts_soil")})
    assert table.peaks_at_end.tolist() == [2]


def test_the_frames_edge_part_comes_off_the_peaks_before_the_plane_is_fitted():
    # synthetic peaks: tau = 1000 + 0.8 sigma, of which the edges carry 100 + 0.1 sigma
    sigma = np.array([1000.0, 4000.0, 10000.0])
    table = pd.DataFrame({"normal_stress_at_peak_pa": sigma, "peak_tau_pa": 1000 + 0.8 * sigma,
                          "edge_tau_at_peak_pa": 100 + 0.1 * sigma})
    plane = across_plane(table)
    assert plane["cohesion_pa"] == pytest.approx(900.0)
    assert plane["friction_angle_deg"] == pytest.approx(np.degrees(np.arctan(0.7)))
    shares = (100 + 0.1 * sigma) / (1000 + 0.8 * sigma)
    assert plane["edge_share_at_peak"] == pytest.approx([shares.min(), shares.max()])


def test_the_yade_reading_takes_the_edges_part_at_the_peak():
    tau = np.array([0.0, 3000.0, 5000.0, 4000.0, 3500.0])
    curve = synthetic_curve(tau).assign(edge_tau_pa=[0.0, 200.0, 600.0, 300.0, 250.0])
    summary = summarise_shear(curve, 4000.0, STRENGTH_WINDOW["yade"])
    assert summary["peak_tau_pa"] == 5000.0 and summary["edge_tau_at_peak_pa"] == 600.0
