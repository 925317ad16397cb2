"""Rake and speed effects and the response surface's significance, on synthetic drafts (not
engine results: each table below is made up with a known effect)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis.effects import effects, significance_words
from analysis.study import fit_quadratic


def _passes(rake_effect_n, bed_offsets_n, noise_n, seed=0):
    """One pass per rake, speed and bed: draft = 3000 + rake effect per 20 deg + bed offset +
    noise, each pass with a within-pass interval of 2 noise."""
    rng = np.random.default_rng(seed)
    rows = []
    for bed, offset in enumerate(bed_offsets_n, start=1):
        for rake in (10.0, 30.0):
            for speed in (2.0, 4.0):
                rows.append({"rake_deg": rake, "speed_m_s": speed, "depth_m": 0.2, "seed": bed,
                             "draft_mean_n": 3000 + rake_effect_n * (rake - 10) / 20 + offset
                             + 200 * speed + rng.normal(0, noise_n),
                             "draft_ci95_n": 2 * noise_n})
    return pd.DataFrame(rows)


def test_pairing_on_beds_cancels_the_bed_to_bed_variation():
    # beds differ by +-500 N, rake adds 100 N: unpaired, 100 N would drown
    out = effects(_passes(100, [-500, 0, 500], noise_n=10), "rake_deg")
    assert len(out) == 2  # one per speed at the one depth
    for entry in out:
        assert entry["beds"] == 3 and entry["method"] == "paired differences on 3 beds"
        assert entry["effect_n"] == pytest.approx(100, abs=40)
        assert entry["effect_ci95_n"] < 100
        assert entry["p_value"] < 0.05
        assert entry["rake_deg_low"] == 10 and entry["rake_deg_high"] == 30


def test_no_effect_is_not_significant_and_the_detectable_effect_is_stated():
    out = effects(_passes(0, [-500, 0, 500], noise_n=50, seed=3), "rake_deg")
    assert all(e["p_value"] > 0.05 for e in out)
    assert all(e["detectable_n"] > e["effect_ci95_n"] for e in out)
    words = significance_words(out, "rake_deg", "deg")
    assert "at 0 of 2 conditions" in words and "could detect" in words


def test_one_bed_uses_the_within_pass_intervals():
    out = effects(_passes(300, [0], noise_n=20), "rake_deg")
    assert all(e["beds"] == 1 and e["method"].startswith("one bed") for e in out)
    # two passes with 40 N intervals: the difference's is sqrt(2) * 40
    assert out[0]["effect_ci95_n"] == pytest.approx(40 * np.sqrt(2))
    assert all(e["p_value"] < 1e-3 for e in out)


def test_speed_effect_holds_rake_fixed():
    out = effects(_passes(0, [0, 50], noise_n=5), "speed_m_s")
    assert [e["rake_deg"] for e in out] == [10.0, 30.0]
    assert all(e["effect_n"] == pytest.approx(400, abs=30) for e in out)


def test_a_single_level_has_no_effect():
    passes = _passes(100, [0], noise_n=5)
    assert effects(passes[passes.rake_deg == 10], "rake_deg") == []
    assert "single rake_deg value" in significance_words([], "rake_deg", "deg")


def _grid(rake_curvature):
    """Condition means over 5 speeds x 6 rakes: a quadratic in speed, and in rake with the
    given curvature, plus a little noise."""
    rng = np.random.default_rng(1)
    rows = [{"rake_deg": b, "speed_m_s": v, "depth_m": 0.2,
             "draft_mean_n": 2000 + 300 * v + 20 * v**2 + rake_curvature * (b - 17.5) ** 2
             + rng.normal(0, 20)}
            for b in (5, 10, 15, 20, 25, 30) for v in (2.0, 2.5, 3.0, 3.5, 4.0)]
    return pd.DataFrame(rows)


def test_the_surfaces_f_tests_find_a_rake_effect_only_where_there_is_one():
    with_rake, without = fit_quadratic(_grid(2.0), 0.2), fit_quadratic(_grid(0.0), 0.2)
    assert with_rake["rake_terms_f_test"]["p_value"] < 1e-6
    assert without["rake_terms_f_test"]["p_value"] > 0.01
    assert with_rake["rake_terms_f_test"]["terms"] == ["beta", "beta^2", "v*beta"]
    assert without["speed_terms_f_test"]["p_value"] < 1e-6
    low, high = with_rake["coefficient_ci95"]["beta^2"]
    assert low < 2.0 < high
    assert with_rake["residual_dof"] == 30 - 6


def test_gaps_above_thirty_percent_are_explained():
    from analysis.study import analytic_gaps

    table = pd.DataFrame({"dem_draft_n": [1000.0, 2000.0], "dem_ci95_n": [100.0, 300.0],
                          "reece_target_n": [500.0, 1250.0],
                          "reece_failure_angle_target_deg": [30.0, 31.0],
                          "godwin_sweep_bin_soil_n": [1100.0, 2100.0],
                          "godwin_shank_bin_soil_n": [900.0, 1800.0]})  # synthetic
    gaps = analytic_gaps(table).set_index(["model", "variant"])
    reece = gaps.loc[("reece", "target")]
    assert reece.dem_over_model_minus_1 == pytest.approx(0.8)  # 2.0 and 1.6 times the model
    assert (reece.lowest_condition, reece.highest_condition) == pytest.approx((0.6, 1.0))
    # the DEM's intervals over the model's drafts, 0.2 and 0.24, averaged
    assert reece.dem_over_model_minus_1_ci95 == pytest.approx(0.22)
    assert "wide blade" in gaps.loc[("reece", "target"), "explanation"]
    assert gaps.loc[("godwin_sweep", "bin_soil"), "explanation"] == ""
    assert len(gaps) == 2  # the failure angle and the shank alone are not models


def test_virtual_tests_agree_within_two_degrees_and_a_fifth_of_c():
    from analysis.summary import virtual_test_agreement

    def fit(c, phi, c_ci, phi_ci):  # synthetic
        return {"cohesion_pa": c, "friction_angle_deg": phi, "cohesion_ci95_pa": c_ci,
                "friction_angle_ci95_deg": phi_ci}

    triaxial = fit(7000.0, 32.0, 600.0, 2.0)
    liggghts_box = {**fit(7900.0, 30.5, 800.0, 1.5), "test": "shear_box"}
    rows = virtual_test_agreement(triaxial, liggghts_box,
                                  fit(11960.0, 46.6, 2000.0, 8.0), fit(2030.0, 16.3, 1200.0, 2.9))
    box, liggghts, liggghts_triaxial = rows
    assert box["test"] == "yade_shear_box" and not box["agreed"]
    assert box["friction_angle_difference_deg"] == pytest.approx(14.6)
    assert box["cohesion_difference_fraction"] == pytest.approx(4960 / 7000)
    # independent fits: their half-widths add in quadrature
    assert box["friction_angle_difference_ci95_deg"] == pytest.approx(68**0.5)
    assert liggghts["cohesion_difference_ci95_fraction"] == pytest.approx(1000 / 7000)
    assert liggghts["test"] == "liggghts_shear_box" and liggghts["agreed"]
    assert liggghts_triaxial["test"] == "liggghts_triaxial_check" and not liggghts_triaxial["agreed"]
    assert liggghts_triaxial["friction_angle_difference_deg"] == pytest.approx(-15.7)



def _full_grid(rake_n_per_deg, bed_offsets_n, noise_n, seed=0):
    """Synthetic passes (not engine results) over the paper's 6 rakes x 5 speeds on each bed:
    draft = 3000 + rake_n_per_deg per degree + 300 per m/s + bed offset + noise."""
    rng = np.random.default_rng(seed)
    return pd.DataFrame([{"rake_deg": rake, "speed_m_s": speed, "depth_m": 0.2, "seed": bed,
                          "draft_mean_n": 3000 + rake_n_per_deg * rake + 300 * speed + offset
                          + rng.normal(0, noise_n), "draft_ci95_n": 2 * noise_n}
                         for bed, offset in enumerate(bed_offsets_n, start=1)
                         for rake in (5.0, 10.0, 15.0, 20.0, 25.0, 30.0)
                         for speed in (2.0, 2.5, 3.0, 3.5, 4.0)])


def test_the_blocked_analysis_finds_a_rake_trend_the_pairwise_effects_cannot():
    from analysis.effects import blocked_anova

    # 4 N/deg, 100 N from 5 to 30 deg, under 100 N of pass-to-pass noise and +-500 N beds
    passes = _full_grid(4.0, [-500, 0, 500], noise_n=100, seed=2)
    pairwise = effects(passes, "rake_deg")
    assert sum(e["p_value"] < 0.05 for e in pairwise) <= 1
    (entry,) = blocked_anova(passes)
    assert entry["fitted"] and entry["beds"] == 3 and entry["conditions"] == 30
    assert entry["residual_dof"] == 2 * 29
    rake = entry["rake"]
    assert (rake["df_num"], rake["df_denom"]) == (5, 58)
    trend, half = rake["trend_n_per_unit"], rake["trend_ci95_n_per_unit"]
    assert trend - half < 4.0 < trend + half and rake["trend_p_value"] < 0.01
    assert entry["speed"]["trend_n_per_unit"] == pytest.approx(300, abs=3 * entry["speed"]["trend_ci95_n_per_unit"])
    # the noise it reads is the passes' own, not the beds' offsets
    assert entry["residual_sd_n"] == pytest.approx(100, rel=0.25)
    assert entry["interaction"]["df_num"] == 20


def test_the_blocked_analysis_is_statsmodels_two_way_anova_and_finds_no_rake_where_there_is_none():
    import statsmodels.formula.api as smf
    from statsmodels.stats.anova import anova_lm
    from analysis.effects import blocked_anova

    passes = _full_grid(0.0, [-500, 0, 500], noise_n=100, seed=5)
    (entry,) = blocked_anova(passes)
    assert entry["rake"]["p_value"] > 0.01 and entry["rake"]["trend_p_value"] > 0.01
    reference = anova_lm(smf.ols("draft_mean_n ~ C(seed) + C(rake_deg) * C(speed_m_s)",
                                 data=passes).fit(), typ=2)
    assert entry["rake"]["f"] == pytest.approx(reference.loc["C(rake_deg)", "F"], rel=1e-9)
    assert entry["speed"]["f"] == pytest.approx(reference.loc["C(speed_m_s)", "F"], rel=1e-9)
    assert entry["interaction"]["f"] == pytest.approx(
        reference.loc["C(rake_deg):C(speed_m_s)", "F"], rel=1e-9)
    assert entry["residual_dof"] == reference.loc["Residual", "df"]


def test_the_blocked_analysis_needs_complete_crossed_blocks():
    from analysis.effects import blocked_anova

    passes = _full_grid(4.0, [0, 100], noise_n=50)
    # a bed that ran one condition only is left out; one complete bed is not enough
    extra = passes.iloc[[0]].assign(seed=9)
    (entry,) = blocked_anova(pd.concat([passes, extra]))
    assert entry["beds"] == 2
    (entry,) = blocked_anova(passes[passes.seed == 1])
    assert not entry["fitted"] and "blocks need two" in entry["reason"]
    # a condition off the grid (a validation pass at the grid's depth) unbalances it
    off = passes.iloc[[0, 30]].assign(speed_m_s=3.6)
    (entry,) = blocked_anova(pd.concat([passes, off]))
    assert not entry["fitted"] and "do not cross" in entry["reason"]


def test_a_trend_the_beds_do_not_share_is_resolved_on_them_but_not_across_them():
    import statsmodels.formula.api as smf
    from analysis.effects import anova_words, blocked_anova

    # synthetic: three beds whose own rake trends are -20, +10 and +40 N per deg (mean +10)
    passes = _full_grid(0.0, [-500, 0, 500], noise_n=100, seed=3)
    own = {1: -20.0, 2: 10.0, 3: 40.0}
    passes["draft_mean_n"] += passes.seed.map(own) * passes.rake_deg
    (entry,) = blocked_anova(passes)
    rake = entry["rake"]
    # each bed's trend is its own least-squares slope, speed held
    for bed, trend in zip(sorted(own), rake["bed_trends_n_per_unit"]):
        fit = smf.ols("draft_mean_n ~ C(speed_m_s) + rake_deg", passes[passes.seed == bed]).fit()
        assert trend == pytest.approx(fit.params["rake_deg"], rel=1e-9)
        assert trend == pytest.approx(own[bed], abs=5)
    # on these beds the trend is resolved; across beds (2 dof) it is not, its interval wider
    assert rake["trend_p_value"] < 0.05 < rake["across_beds_trend_p_value"]
    assert rake["across_beds_dof"] == 2
    assert rake["across_beds_trend_ci95_n_per_unit"] > 3 * rake["trend_ci95_n_per_unit"]
    assert 10.0 == pytest.approx(rake["trend_n_per_unit"],
                                 abs=rake["across_beds_trend_ci95_n_per_unit"])
    assert "rake changes the draft on these beds, not resolved across" in anova_words(entry)


def test_a_trend_every_bed_shares_is_resolved_across_them():
    from analysis.effects import anova_words, blocked_anova

    passes = _full_grid(4.0, [-500, 0, 500, 200, -300, 100], noise_n=100, seed=4)
    (entry,) = blocked_anova(passes)
    rake = entry["rake"]
    assert np.mean(rake["bed_trends_n_per_unit"]) == pytest.approx(rake["trend_n_per_unit"], rel=1e-9)
    assert rake["across_beds_trend_p_value"] < 0.05 and rake["across_beds_dof"] == 5
    lower = rake["trend_n_per_unit"] - rake["across_beds_trend_ci95_n_per_unit"]
    assert lower < 4.0 < rake["trend_n_per_unit"] + rake["across_beds_trend_ci95_n_per_unit"]
    assert "rake changes the draft" in anova_words(entry)
