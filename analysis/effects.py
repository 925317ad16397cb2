"""Does rake (or speed) change the draft? Effects with their intervals and significance.

An effect is the draft at a factor's largest value minus the draft at its smallest, the other
grid values held (at every speed and depth for rake, every rake and depth for speed). It is
read from passes on the same beds (paired differences), which cancels the bed-to-bed
variation:
  - two or more beds: the mean of the per-bed differences, a t interval on n - 1 degrees of
    freedom and the one-sample t-test's p-value;
  - one bed: the difference of the two passes, its interval from their within-pass intervals
    (independent passes: half-widths add in quadrature) and a normal p-value; this holds the
    noise within a pass but not a bed's own bias, which is the same for both passes.
Beside each effect is the smallest one the design could have detected (5 % two-sided test,
80 % power): (t_0.975 + t_0.80) standard errors of the difference.

Those pairwise effects use two passes per bed of the grid's many; ``blocked_anova`` asks the
grid as a whole. At each depth it is the two-way analysis of variance of a randomized
complete block design: every pass's draft = bed + rake + speed + rake x speed (each a
category) + error, the beds the blocks. Its error is the scatter of the passes about that
model, the bed-to-bed variation of each condition beyond the beds' common offsets: it holds
every pass's own noise, however correlated its force series, without reading it from the
series. Each factor gets its F-test and its marginal means (over the other factor and the
beds) with their 95 % intervals, and a straight-line trend through those means with its
interval and p-value (per degree of rake, per m/s of speed): one degree of freedom, so it
finds a steady trend that the F-test over all the levels, spread over their five, may miss.

That trend's interval holds for the beds that ran: its error assumes every bed answers the
factor alike. Beds of one soil need not (their packings differ), and a bed x trend
interaction hidden in the passes' scatter makes it too narrow for the soil's beds at large.
So each trend also gets its interval with the beds taken as a sample of them: each bed's own
trend through its level means, and a t interval on their spread (beds - 1 degrees of freedom;
the beds' mean trend is the grid's, the design being balanced).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from dempipe.sweep import GRID

FACTORS = {"rake_effect": "rake_deg", "speed_effect": "speed_m_s"}
POWER = 0.80


def _mean_and_t(values: np.ndarray) -> tuple[float, float, int, float]:
    """The mean of two or more values, its standard error, degrees of freedom and the
    one-sample t-test's two-sided p-value against zero."""
    from scipy import stats  # deferred: the workflow imports this module in every job
    se = float(np.std(values, ddof=1)) / math.sqrt(len(values))
    p = float(stats.ttest_1samp(values, 0.0).pvalue) if se > 0 else 0.0
    return float(values.mean()), se, len(values) - 1, p


def _paired(low: pd.DataFrame, high: pd.DataFrame) -> dict:
    """The effect high - low of two sets of passes, one pass per bed seed in each."""
    from scipy import stats  # deferred: the workflow imports this module in every job
    both = low.merge(high, on="seed", suffixes=("_low", "_high"))
    differences = (both.draft_mean_n_high - both.draft_mean_n_low).to_numpy()
    beds = len(differences)
    if beds >= 2:
        effect, se, dof, p = _mean_and_t(differences)
        t975, t_power = stats.t.ppf(0.975, dof), stats.t.ppf(POWER, dof)
        method = f"paired differences on {beds} beds"
    else:
        # the passes' own 95 % half-widths, read as 1.96 standard errors
        half = math.hypot(both.draft_ci95_n_low.iloc[0], both.draft_ci95_n_high.iloc[0])
        se = half / stats.norm.ppf(0.975)
        effect = float(differences[0])
        p = float(2 * stats.norm.sf(abs(effect) / se)) if se > 0 else 0.0
        t975, t_power = stats.norm.ppf(0.975), stats.norm.ppf(POWER)
        method = "one bed: within-pass intervals"
    return {"effect_n": effect, "effect_ci95_n": float(t975 * se), "p_value": p,
            "detectable_n": float((t975 + t_power) * se), "beds": beds, "method": method}


def effects(passes: pd.DataFrame, factor: str, swept=()) -> list[dict]:
    """One entry per combination of the other grid values (and swept ones) where the factor
    takes two or more values: the effect of going from its smallest to its largest value."""
    held = [c for c in (*GRID, *swept) if c != factor]
    out = []
    for values, group in passes.groupby(held, sort=True):
        levels = np.unique(group[factor])
        if len(levels) < 2:
            continue
        low, high = (group[np.isclose(group[factor], level)] for level in (levels[0], levels[-1]))
        out.append({**dict(zip(held, map(float, values))), f"{factor}_low": float(levels[0]),
                    f"{factor}_high": float(levels[-1]), **_paired(low, high)})
    return out


def significance_words(entries: list[dict], factor: str, unit: str) -> str:
    """What the effects say, in one sentence a reader can act on."""
    if not entries:
        return f"The grid has a single {factor} value: no {factor} effect can be measured."
    significant = [e for e in entries if e["p_value"] < 0.05]
    smallest = min(e["detectable_n"] for e in entries)
    low, high = entries[0][f"{factor}_low"], entries[0][f"{factor}_high"]
    verdict = (f"going from {low:g} to {high:g} {unit} changes the draft significantly (p < 0.05) "
               f"at {len(significant)} of {len(entries)} conditions")
    return (f"{factor}: {verdict}; the smallest effect this design could detect "
            f"(80 % power) is {smallest:.0f} N.")


# each factor of the blocked analysis: its column and its unit
ANOVA_FACTORS = {"rake": ("rake_deg", "deg"), "speed": ("speed_m_s", "m/s")}
ANOVA_COLUMNS = [column for column, _ in ANOVA_FACTORS.values()]


def blocked_anova(passes: pd.DataFrame, swept=()) -> list[dict]:
    """One entry per depth (and swept values) where a factor takes two or more values and two
    or more beds ran every condition (see the module docstring); the beds that did not run
    every condition there are left out, so the blocks are complete."""
    held = ["depth_m", *swept]
    return [entry for values, group in passes.groupby(held, sort=True)
            if (entry := _anova(group, dict(zip(held, map(float, values))))) is not None]


def _anova(passes: pd.DataFrame, at: dict) -> dict | None:
    from scipy import stats  # deferred: the workflow imports this module in every job
    factors = {name: column for name, (column, _) in ANOVA_FACTORS.items()
               if passes[column].nunique() >= 2}
    if not factors:
        return None
    conditions = passes.groupby(ANOVA_COLUMNS).seed.apply(frozenset)
    complete = sorted(frozenset.intersection(*conditions))
    beds, cells = len(complete), len(conditions)
    crossed = math.prod(passes[column].nunique() for column in ANOVA_COLUMNS)
    reason = (f"{cells} conditions do not cross the {crossed} rake and speed pairs"
              if cells != crossed else
              f"{beds} bed(s) ran every condition; blocks need two" if beds < 2 else None)
    if reason:
        return {**at, "fitted": False, "reason": reason}
    rows = passes[passes.seed.isin(complete)]
    # the means of each condition, each bed and overall: the balanced design's estimates
    condition_mean = rows.groupby(ANOVA_COLUMNS).draft_mean_n.transform("mean")
    bed_mean = rows.groupby("seed").draft_mean_n.transform("mean")
    grand = rows.draft_mean_n.mean()
    residual = rows.draft_mean_n - condition_mean - bed_mean + grand
    dof = (beds - 1) * (cells - 1)
    mse = float((residual ** 2).sum()) / dof
    t975 = stats.t.ppf(0.975, dof)
    entry = {**at, "fitted": True, "passes": int(len(rows)), "beds": beds, "conditions": cells,
             "residual_dof": dof, "residual_sd_n": math.sqrt(mse),
             "model": "draft ~ bed + rake + speed + rake x speed"}
    marginal = {}  # each pass's factor-level mean, for the interaction
    for name, column in factors.items():
        means = rows.groupby(column).draft_mean_n.mean()
        marginal[name] = rows[column].map(means)
        per_level = len(rows) / len(means)
        levels, m = means.index.to_numpy(float), means.to_numpy()
        df_num = len(means) - 1
        f = float(per_level * ((m - grand) ** 2).sum() / df_num / mse)
        centred = levels - levels.mean()
        slope = float(centred @ m / (centred @ centred))
        slope_se = math.sqrt(mse / per_level / (centred @ centred))
        bed_means = rows.groupby(["seed", column]).draft_mean_n.mean().unstack(column)
        bed_slopes = bed_means.to_numpy() @ centred / (centred @ centred)
        entry[name] = {"levels": levels.tolist(), "marginal_mean_n": m.tolist(),
                       "marginal_ci95_n": float(t975 * math.sqrt(mse / per_level)),
                       "f": f, "df_num": df_num, "df_denom": dof,
                       "p_value": float(stats.f.sf(f, df_num, dof)),
                       "trend_n_per_unit": slope, "trend_ci95_n_per_unit": float(t975 * slope_se),
                       "trend_p_value": float(2 * stats.t.sf(abs(slope) / slope_se, dof)),
                       "bed_trends_n_per_unit": bed_slopes.tolist(),
                       **_across_beds(bed_slopes)}
    if len(factors) == 2:
        interaction = condition_mean - sum(marginal.values()) + grand
        df_num = cells - 1 - sum(entry[name]["df_num"] for name in factors)
        if df_num > 0:
            f = float((interaction ** 2).sum() / df_num / mse)
            entry["interaction"] = {"f": f, "df_num": df_num, "df_denom": dof,
                                    "p_value": float(stats.f.sf(f, df_num, dof))}
    return entry


def _across_beds(bed_slopes: np.ndarray) -> dict:
    """The trend with the beds taken as a sample of the soil's: the t interval and p-value of
    the mean of the beds' own trends."""
    from scipy import stats  # deferred: the workflow imports this module in every job
    _, se, dof, p = _mean_and_t(bed_slopes)
    return {"across_beds_trend_ci95_n_per_unit": float(stats.t.ppf(0.975, dof) * se),
            "across_beds_trend_p_value": p, "across_beds_dof": dof}


def anova_words(entry: dict) -> str:
    """What one blocked analysis says, in a sentence per factor."""
    where = f"At {entry['depth_m']:g} m depth"
    if not entry["fitted"]:
        return f"{where} no blocked analysis of variance: {entry['reason']}."
    words = [f"{where}, over the whole grid ({entry['passes']} passes, {entry['conditions']} "
             f"conditions on {entry['beds']} beds as blocks; the passes scatter by "
             f"{entry['residual_sd_n']:.0f} N about the model, {entry['residual_dof']} dof):"]
    for name, (_, unit) in ANOVA_FACTORS.items():
        if name not in entry:
            continue
        f = entry[name]
        if min(f["p_value"], f["trend_p_value"]) >= 0.05:
            verdict = "is not shown to change the draft"
        elif f["across_beds_trend_p_value"] < 0.05:
            verdict = "changes the draft"
        else:
            verdict = "changes the draft on these beds, not resolved across the soil's beds"
        words.append(
            f"{name} {verdict}: its trend is {f['trend_n_per_unit']:+.3g} +- "
            f"{f['trend_ci95_n_per_unit']:.3g} N per {unit} (p = {f['trend_p_value']:.2g}) on "
            f"these beds, +- {f['across_beds_trend_ci95_n_per_unit']:.3g} (p = "
            f"{f['across_beds_trend_p_value']:.2g}) with the beds taken as a sample of the "
            f"soil's (their own trends' spread, {f['across_beds_dof']} dof), "
            f"F({f['df_num']}, {f['df_denom']}) = {f['f']:.2f} over its levels (p = "
            f"{f['p_value']:.2g}); its mean draft goes from {f['marginal_mean_n'][0]:.0f} N at "
            f"{f['levels'][0]:g} to {f['marginal_mean_n'][-1]:.0f} N at {f['levels'][-1]:g} "
            f"{unit}, each +- {f['marginal_ci95_n']:.0f} N.")
    if "interaction" in entry:
        i = entry["interaction"]
        words.append(f"Rake x speed: F({i['df_num']}, {i['df_denom']}) = {i['f']:.2f} "
                     f"(p = {i['p_value']:.2g}).")
    return " ".join(words)
