"""Mohr-Coulomb fits: exact on synthetic circles, honest errors on noisy ones, clear refusals.

All inputs here are synthetic stress states computed from a chosen c and phi.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from calibration.mohr import (FitError, fit_coulomb, fit_envelope, lack_of_fit, mohr_circle,
                             paired_change)


def failure_sigma1(sigma3, cohesion, phi_deg):
    n = math.tan(math.radians(45 + phi_deg / 2)) ** 2
    return n * np.asarray(sigma3, float) + 2 * cohesion * math.sqrt(n)


@pytest.mark.parametrize("cohesion, phi", [(7065.0, 32.0), (0.0, 31.0), (80e3, 22.0), (500.0, 5.0)])
def test_envelope_recovers_exact_parameters(cohesion, phi):
    sigma3 = [10e3, 20e3, 40e3]
    fit = fit_envelope(sigma3, failure_sigma1(sigma3, cohesion, phi))
    assert fit.cohesion == pytest.approx(cohesion, abs=1e-6)
    assert fit.friction_angle == pytest.approx(phi, abs=1e-9)
    assert fit.r_squared == pytest.approx(1.0)
    # the line it was read from: sigma1 = N sigma3 + 2 c sqrt(N)
    n = math.tan(math.radians(45 + phi / 2)) ** 2
    assert (fit.slope, fit.intercept) == pytest.approx((n, 2 * cohesion * math.sqrt(n)), abs=1e-6)


def test_line_is_tangent_to_every_circle():
    sigma3 = np.array([10e3, 20e3, 40e3])
    fit = fit_envelope(sigma3, failure_sigma1(sigma3, 7065.0, 32.0))
    phi = math.radians(fit.friction_angle)
    for s3, s1 in zip(sigma3, failure_sigma1(sigma3, 7065.0, 32.0)):
        centre, radius = (s1 + s3) / 2, (s1 - s3) / 2
        # distance from the centre to the line tau = c + sigma tan(phi)
        distance = (fit.cohesion + centre * math.tan(phi)) * math.cos(phi)
        assert distance == pytest.approx(radius, rel=1e-9)


def test_two_points_fit_exactly_without_error_estimate():
    fit = fit_envelope([10e3, 40e3], failure_sigma1([10e3, 40e3], 7065.0, 32.0))
    assert fit.friction_angle == pytest.approx(32.0)
    assert math.isnan(fit.cohesion_se) and math.isnan(fit.friction_angle_se)


def test_noisy_circles_fall_within_reported_errors():
    rng = np.random.default_rng(2024)
    sigma3 = np.repeat([10e3, 20e3, 40e3, 80e3], 5)
    misses = []
    for _ in range(200):
        # equal scatter at every pressure, as least squares assumes
        sigma1 = failure_sigma1(sigma3, 7065.0, 32.0) + 2e3 * rng.standard_normal(sigma3.size)
        fit = fit_envelope(sigma3, sigma1)
        misses.append((abs(fit.cohesion - 7065.0) > 2 * fit.cohesion_se,
                       abs(fit.friction_angle - 32.0) > 2 * fit.friction_angle_se))
    miss_rate = np.mean(misses, axis=0)
    # two standard errors hold about 95 % of fits if the errors are right
    assert (miss_rate < 0.12).all(), miss_rate


def test_coulomb_recovers_shear_box_line():
    sigma = np.array([10e3, 20e3, 40e3])
    tau = 7065.0 + sigma * math.tan(math.radians(32.0))
    fit = fit_coulomb(sigma, tau)
    assert fit.cohesion == pytest.approx(7065.0) and fit.friction_angle == pytest.approx(32.0)


@pytest.mark.parametrize("sigma3, sigma1, message", [
    ([10e3], [30e3], "at least two points"),
    ([10e3, 20e3], [30e3], "has 2 values but sigma1 has 1"),
    ([10e3, 20e3], [30e3, 15e3], "every sigma1 must exceed its sigma3"),
    ([-10e3, 20e3], [30e3, 60e3], "negative values"),
    ([10e3, float("nan")], [30e3, 60e3], "non-finite"),
    ([10e3, 20e3], [30e3, float("inf")], "non-finite"),
    ([10e3, 10e3], [30e3, 35e3], "two different values"),
    ([10e3, 20e3], [30e3, 35e3], "outside 0-90"),
])
def test_envelope_refuses_bad_input(sigma3, sigma1, message):
    with pytest.raises(FitError, match=message):
        fit_envelope(sigma3, sigma1)


@pytest.mark.parametrize("sigma, tau, message", [
    ([10e3, 20e3], [30e3, 20e3], "outside 0-90"),
    ([10e3], [5e3], "at least two points"),
    ([10e3, 20e3], [5e3, -1.0], "negative"),
])
def test_coulomb_refuses_bad_input(sigma, tau, message):
    with pytest.raises(FitError, match=message):
        fit_coulomb(sigma, tau)


def test_mohr_circle_spans_sigma3_to_sigma1():
    sigma, tau = mohr_circle(10e3, 30e3)
    assert sigma.min() == pytest.approx(10e3) and sigma.max() == pytest.approx(30e3)
    assert tau.max() == pytest.approx(10e3) and tau.min() >= -1e-9


def test_a_change_on_shared_packings_is_judged_on_the_changes_of_their_peaks():
    """Synthetic specimens: each packing's peak carries its own offset (sd 1.5 kPa) in both
    rounds, and each run a small noise of its own (sd 0.3 kPa)."""
    rng = np.random.default_rng(7)
    sigma3 = np.repeat([1e3, 4e3, 10e3], 13)
    misses, ratios = [], []
    for _ in range(200):
        packing = 1.5e3 * rng.standard_normal(sigma3.size)
        before, after = ((failure_sigma1(sigma3, c, phi) + packing
                          + 300.0 * rng.standard_normal(sigma3.size))
                         for c, phi in ((6900.0, 32.3), (7200.0, 31.8)))
        change = paired_change("triaxial", sigma3, before, after)
        misses.append((abs(change["friction_angle_change_deg"] + 0.5)
                       > change["friction_angle_change_ci95_deg"],
                       abs(change["cohesion_change_pa"] - 300.0)
                       > change["cohesion_change_ci95_pa"]))
        fits = [fit_envelope(sigma3, peaks) for peaks in (before, after)]
        ratios.append(math.hypot(*(fit.ci95(fit.friction_angle_se) for fit in fits))
                      / change["friction_angle_change_ci95_deg"])
    miss_rate = np.mean(misses, axis=0)
    assert (miss_rate < 0.1).all(), miss_rate  # 95 % intervals: about 5 % misses
    # the two fits' intervals in quadrature are about sqrt(2 (1.5^2 + 0.3^2)) / (0.3 sqrt(2))
    # = 5.1 times wider
    assert 4.0 < np.median(ratios) < 6.5, np.median(ratios)


def test_a_large_change_on_shared_packings_keeps_its_coverage():
    """Synthetic boxes, three a stress: each packing's peak carries its own offset (sd 700
    Pa) in both rounds and each run a noise of its own (sd 150 Pa); the round moves phi by
    8 deg, far enough that the reading's gradient differs between the two lines. Read through
    the after line's gradient alone, the interval covered 89 % of such changes."""
    rng = np.random.default_rng(5)
    sigma = np.repeat([1e3, 4e3, 10e3], 3)
    covered = np.zeros(2)
    for _ in range(2000):
        packing = rng.normal(0.0, 700.0, sigma.size)
        before, after = (c + sigma * math.tan(math.radians(phi)) + packing
                         + rng.normal(0.0, 150.0, sigma.size)
                         for c, phi in ((7065.0, 32.0), (8065.0, 40.0)))
        change = paired_change("coulomb", sigma, before, after)
        covered += [abs(change["friction_angle_change_deg"] - 8.0)
                    <= change["friction_angle_change_ci95_deg"],
                    abs(change["cohesion_change_pa"] - 1000.0) <= change["cohesion_change_ci95_pa"]]
    assert covered / 2000 == pytest.approx([0.95, 0.95], abs=0.015)


def test_a_shear_box_change_reads_its_coulomb_line():
    sigma = np.repeat([1e3, 4e3, 10e3], 3)
    before, after = (c + sigma * math.tan(math.radians(phi)) for c, phi in ((5000.0, 50.0),
                                                                           (5400.0, 51.0)))
    change = paired_change("coulomb", sigma, before, after)
    assert change["friction_angle_change_deg"] == pytest.approx(1.0)
    assert change["cohesion_change_pa"] == pytest.approx(400.0)
    assert change["friction_angle_change_ci95_deg"] == pytest.approx(0.0, abs=1e-6)


def cell_means_f(levels, y):
    """The lack-of-fit F by its definition: the straight line against one mean per stress,
    two nested least-squares models (independent of calibration.mohr's arithmetic)."""
    x = np.asarray(levels, float)
    line = np.column_stack([x, np.ones_like(x)])
    cells = (x[:, None] == np.unique(x)[None, :]).astype(float)
    rss = [float(np.sum((y - m @ np.linalg.lstsq(m, y, rcond=None)[0]) ** 2)) for m in (line, cells)]
    k = cells.shape[1]
    return (rss[0] - rss[1]) / (k - 2) / (rss[1] / (x.size - k))


def test_lack_of_fit_finds_a_bent_envelope_and_passes_a_straight_one():
    # synthetic peaks: six specimens at 1, 4 and 10 kPa scattered by 1.5 kPa about a line,
    # then the same with the 4 kPa peaks raised 3 kPa (an envelope bent at the middle stress)
    rng = np.random.default_rng(7)
    sigma3 = np.repeat([1e3, 4e3, 10e3], 6)
    straight = failure_sigma1(sigma3, 7065.0, 32.0) + rng.normal(0.0, 1500.0, sigma3.size)
    bent = straight + np.where(sigma3 == 4e3, 3000.0, 0.0)
    results = {}
    for name, sigma1 in (("straight", straight), ("bent", bent)):
        result = lack_of_fit(sigma3, sigma3, sigma1, fit_envelope(sigma3, sigma1))
        assert result["f"] == pytest.approx(cell_means_f(sigma3, sigma1), rel=1e-9)
        assert (result["lack_dof"], result["pure_dof"]) == (1, 15)
        results[name] = result
    assert results["bent"]["p_value"] < 1e-3 < results["straight"]["p_value"]
    middle = results["bent"]["offsets"][1]
    assert middle["stress_pa"] == 4e3 and middle["specimens"] == 6
    assert middle["offset_pa"] - middle["offset_ci95_pa"] > 0   # above the line, resolved


def test_on_a_straight_envelope_the_test_errs_as_often_as_it_says():
    # synthetic: 4000 draws of a straight envelope's scatter at the paper's 20 / 3 / 30
    # specimens; p < 0.05 about 5 % of the time, and each stress's offset from the fitted
    # line inside its own 95 % half-width about 95 % of the time
    rng = np.random.default_rng(3)
    sigma3 = np.repeat([1e3, 4e3, 10e3], [20, 3, 30])
    truth = failure_sigma1(sigma3, 7065.0, 32.0)
    rejected, inside = 0, np.zeros(3)
    for _ in range(4000):
        sigma1 = truth + rng.normal(0.0, 2000.0, sigma3.size)
        result = lack_of_fit(sigma3, sigma3, sigma1, fit_envelope(sigma3, sigma1))
        rejected += result["p_value"] < 0.05
        inside += [abs(o["offset_pa"]) <= o["offset_ci95_pa"] for o in result["offsets"]]
    assert rejected / 4000 == pytest.approx(0.05, abs=0.012)
    assert inside / 4000 == pytest.approx([0.95] * 3, abs=0.012)


def test_lack_of_fit_needs_three_stresses_and_repeats():
    sigma3 = np.repeat([1e3, 10e3], 3)
    sigma1 = failure_sigma1(sigma3, 7065.0, 32.0) + [0, 50, -50, 0, 80, -80]
    assert lack_of_fit(sigma3, sigma3, sigma1, fit_envelope(sigma3, sigma1)) is None
    once = np.array([1e3, 4e3, 10e3])
    one_each = failure_sigma1(once, 7065.0, 32.0) + [10, -20, 10]
    assert lack_of_fit(once, once, one_each, fit_envelope(once, one_each)) is None
    twice, same_twice = np.repeat(once, 2), np.repeat(one_each, 2)
    assert lack_of_fit(twice, twice, same_twice, fit_envelope(twice, same_twice)) is None
