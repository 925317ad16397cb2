"""Draft processing on synthetic force series (built here, not engine output)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis.draft import (DraftError, batch_means_ci95, pool_replicates, read_force_series,
                            steady_window, summarise_draft)
from analysis.rupture import rupture_distance


def synthetic_series(mean_draft=800.0, noise=150.0, seed=0, length=2.0, speed=3.0):
    """Synthetic: draft ramps up over the entry, holds with white noise, rises at the far wall."""
    rng = np.random.default_rng(seed)
    front = np.arange(-0.04, length - 0.08, speed * 1e-3)
    draft = mean_draft * np.clip((front + 0.04) / 0.5, 0, 1) + noise * rng.standard_normal(front.size)
    draft += np.where(front > length - 0.3, 3000 * (front - (length - 0.3)), 0.0)
    return pd.DataFrame({"time_s": (front + 0.04) / speed, "tool_front_x_m": front,
                         "fx_n": -draft, "fy_n": rng.normal(0, 5, front.size),
                         "fz_n": 0.3 * draft, "draft_n": draft})


def test_steady_window_excludes_entry_and_exit():
    series = synthetic_series()
    window = steady_window(series, tool_length=0.25, rupture_distance=0.24, bin_length=2.0)
    chosen = series[window]
    assert chosen.tool_front_x_m.min() >= 0.25 + 0.24 - 1e-9
    assert chosen.tool_front_x_m.max() <= 2.0 - 0.24 + 1e-9


def test_summary_recovers_the_steady_draft_with_its_interval():
    hits = 0
    for seed in range(40):
        summary = summarise_draft(synthetic_series(seed=seed), tool_length=0.25, rupture_distance=0.24,
                                  bin_length=2.0)
        hits += abs(summary["draft_mean_n"] - 800.0) <= summary["draft_ci95_n"]
        assert summary["draft_std_n"] == pytest.approx(150.0, rel=0.2)
        assert summary["vertical_mean_n"] == pytest.approx(0.3 * summary["draft_mean_n"], rel=1e-9)
    assert hits >= 34  # about 95 % of 40


def synthetic_particles(disturbed_m, *, front_x=0.5, speed=3.0, seed=0):
    """Synthetic: a packed block of spheres 5 cm across, the ones less than ``disturbed_m``
    ahead of the front moving at half the tool's speed, the rest at 3 % of it."""
    rng = np.random.default_rng(seed)
    n = 4000
    x, y, z = rng.uniform(0, 2, n), rng.uniform(0, 1, n), rng.uniform(0, 0.5, n)
    moving = (x >= front_x) & (x < front_x + disturbed_m)
    v = np.where(moving, 0.5, 0.03) * speed
    return pd.DataFrame({"x": x, "y": y, "z": z, "vx": v, "vy": 0.0, "vz": 0.0,
                         "radius": np.full(n, 0.025)})


@pytest.mark.parametrize("disturbed", [0.1, 0.3, 0.6])
def test_the_rupture_distance_is_where_the_moving_soil_ends(disturbed):
    particles = synthetic_particles(disturbed)
    measured = rupture_distance(particles, front_x=0.5, tool_speed=3.0, centre_y=0.5,
                                half_width=0.15, lowest_z=0.3)
    # to within one slice (a mean diameter)
    assert abs(measured - disturbed) <= 0.05 + 1e-9


def test_soil_moving_behind_the_front_or_beside_the_tool_is_not_ahead_of_it():
    particles = synthetic_particles(0.2)
    beside = (particles.y < 0.33) | (particles.y > 0.67) | (particles.x < 0.5)
    particles.loc[beside, "vx"] = 1.5
    measured = rupture_distance(particles, front_x=0.5, tool_speed=3.0, centre_y=0.5,
                                half_width=0.15, lowest_z=0.3)
    assert abs(measured - 0.2) <= 0.05 + 1e-9


def test_too_short_a_bin_is_an_error():
    with pytest.raises(DraftError, match="too short for a steady window"):
        steady_window(synthetic_series(length=0.6), tool_length=0.25, rupture_distance=0.24, bin_length=0.6)


def test_too_few_samples_is_an_error():
    with pytest.raises(DraftError, match="at least 10"):
        batch_means_ci95(np.ones(8))


def synthetic_ar1(rho, n, rng, mean=5.0):
    """Synthetic: a stationary AR(1) series x_i = rho x_(i-1) + e_i around ``mean``."""
    noise = rng.standard_normal(n)
    x = np.empty(n)
    x[0] = noise[0] / np.sqrt(1 - rho**2)
    for i in range(1, n):
        x[i] = rho * x[i - 1] + noise[i]
    return mean + x


@pytest.mark.parametrize("rho, n, least, most_refused", [
    (0.0, 300, 0.93, 0.02), (0.9, 300, 0.925, 0.02), (0.97, 1000, 0.925, 0.02),
    (0.92, 154, 0.87, 0.4),  # 6.4 independent samples: a short window
])
def test_interval_covers_the_mean_of_correlated_series(rho, n, least, most_refused):
    # Ten fixed batches covered the mean of AR(1) series in 90 % of trials at rho = 0.9 and
    # 300 samples, 76 % at 0.97; the interval now counts the correlation.
    rng = np.random.default_rng(7)
    trials, hits, refused = 600, 0, 0
    for _ in range(trials):
        try:
            mean, half = batch_means_ci95(synthetic_ar1(rho, n, rng))
        except DraftError:  # an unlucky series that looks too correlated for an interval
            refused += 1
            continue
        hits += abs(mean - 5.0) <= half
    assert refused <= most_refused * trials
    assert least <= hits / (trials - refused) <= 0.985


def test_a_window_of_too_few_independent_samples_is_an_error_not_a_narrow_interval():
    rng = np.random.default_rng(3)
    refused = 0
    for _ in range(100):
        try:
            batch_means_ci95(synthetic_ar1(0.995, 150, rng))  # about 0.4 independent samples
        except DraftError as err:
            assert "independent" in str(err)
            refused += 1
    assert refused >= 90


def test_a_pass_too_correlated_for_its_own_interval_keeps_its_mean_for_the_beds_spread():
    # SYNTHETIC: the steady window of a slowly wandering draft (AR(1), rho = 0.995)
    series = synthetic_series()
    rng = np.random.default_rng(5)
    series["draft_n"] += 300.0 * synthetic_ar1(0.995, len(series), rng, mean=0.0)
    summary = summarise_draft(series, tool_length=0.25, rupture_distance=0.2, bin_length=2.0)
    assert summary["draft_ci95_n"] is None and summary["independent_samples"] < 5
    window = series[steady_window(series, tool_length=0.25, rupture_distance=0.2, bin_length=2.0)]
    assert summary["draft_mean_n"] == pytest.approx(window.draft_n.mean())
    # among three beds it stands by its mean; the condition's interval is their spread's
    def row(seed, mean, ci):
        return {"rake_deg": 10, "speed_m_s": 3.0, "depth_m": 0.14, "seed": seed,
                "draft_mean_n": mean, "draft_std_n": 50.0, "draft_ci95_n": ci,
                "vertical_mean_n": -10.0, "side_mean_n": 1.0, "samples": 200,
                "independent_samples": 3.0, "rupture_distance_m": 0.2, "tool_width_m": 0.3,
                "spheres_per_tool_width": 4.8}
    pooled = pool_replicates(pd.DataFrame([row(1, 1000.0, None), row(2, 1100.0, 90.0),
                                           row(3, 1300.0, 70.0)]))
    spread = np.std([1000.0, 1100.0, 1300.0], ddof=1)
    assert pooled.draft_ci95_n.iloc[0] == pytest.approx(4.303 * spread / np.sqrt(3), rel=1e-3)
    # alone, it leaves its condition without an interval: an error that says why
    with pytest.raises(DraftError, match=r"on one bed: the steady window holds 200 samples but "
                                         r"only 3\.0 independent ones"):
        pool_replicates(pd.DataFrame([row(1, 1000.0, None)]))


def test_force_file_round_trip_and_bad_header(tmp_path):
    series = synthetic_series()
    good = tmp_path / "force.txt"
    good.write_text("# time_s tool_front_x_m fx_n fy_n fz_n\n" + series.drop(columns="draft_n")
                    .to_csv(sep=" ", header=False, index=False))
    read = read_force_series(good)
    assert np.allclose(read.draft_n, series.draft_n)
    bad = tmp_path / "bad.txt"
    bad.write_text("# time x f\n1 2 3\n")
    with pytest.raises(DraftError, match="expected columns"):
        read_force_series(bad)


def test_replicates_pool_into_one_row_with_a_t_interval_from_their_spread():
    # SYNTHETIC per-pass rows: three beds at one condition, one bed at another
    def row(rake, seed, mean, ci):
        return {"rake_deg": rake, "speed_m_s": 3.0, "depth_m": 0.14, "seed": seed,
                "draft_mean_n": mean, "draft_std_n": 50.0, "draft_ci95_n": ci,
                "vertical_mean_n": -10.0, "side_mean_n": 1.0, "samples": 200, "rupture_distance_m": 0.2,
                "tool_width_m": 0.3, "spheres_per_tool_width": 4.8}
    passes = pd.DataFrame([row(10, 1, 1000.0, 80.0), row(10, 2, 1100.0, 90.0),
                           row(10, 3, 1300.0, 70.0), row(25, 1, 1500.0, 120.0)])
    pooled = pool_replicates(passes).set_index("rake_deg")
    three = pooled.loc[10]
    assert three.replicates == 3 and three.samples == 600
    assert three.draft_mean_n == pytest.approx(1133.333, abs=1e-3)
    # t(0.975, 2) = 4.303 times the standard error of the three means
    spread = np.std([1000.0, 1100.0, 1300.0], ddof=1)
    assert three.draft_ci95_n == pytest.approx(4.303 * spread / np.sqrt(3), rel=1e-3)
    # within-pass and between-bed spread add
    assert three.draft_std_n == pytest.approx(np.sqrt(50.0**2 + spread**2))
    # one bed keeps its own pass's interval
    assert pooled.loc[25].replicates == 1 and pooled.loc[25].draft_ci95_n == 120.0
    assert pooled.loc[25].spheres_per_tool_width == 4.8
