"""The shared interval arithmetic, against scipy's own tests and by its coverage (synthetic
samples throughout)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from dempipe.stats import mean_ci95, welch


def test_welch_is_scipys_unequal_variance_t_test():
    rng = np.random.default_rng(2)
    a, b = rng.normal(40e3, 1.8e3, 15), rng.normal(37e3, 1.7e3, 18)
    result = welch(a, b)
    scipy_result = stats.ttest_ind(a, b, equal_var=False)
    assert result["difference"] == pytest.approx(a.mean() - b.mean())
    assert result["p_value"] == pytest.approx(scipy_result.pvalue, rel=1e-9)
    se = result["difference"] / scipy_result.statistic
    assert result["ci95"] == pytest.approx(stats.t.ppf(0.975, result["dof"]) * se, rel=1e-9)


def test_welch_covers_a_difference_of_unequal_samples_as_it_says():
    # 6 against 18 specimens, sd 2.2 and 1.0: a pooled-variance t would not cover 95 %
    # (Welch's own approximation loosens at 3 against 30: 93 %)
    rng = np.random.default_rng(4)
    covered = []
    for _ in range(4000):
        result = welch(rng.normal(1.0, 2.2, 6), rng.normal(0.0, 1.0, 18))
        covered.append(abs(result["difference"] - 1.0) <= result["ci95"])
    covered = np.mean(covered)
    assert covered == pytest.approx(0.95, abs=0.015)


def test_a_mean_carries_its_t_interval():
    values = [29.3e3, 31.1e3, 27.9e3, 30.2e3]
    mean, half_width = mean_ci95(values)
    low, high = stats.t.interval(0.95, len(values) - 1, loc=np.mean(values), scale=stats.sem(values))
    assert (mean - half_width, mean + half_width) == pytest.approx((low, high), rel=1e-9)
    assert np.isnan(mean_ci95([1.0])[1])
