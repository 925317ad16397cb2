"""Interval arithmetic shared by the calibration fits and the draft tables."""

from __future__ import annotations

import math

import numpy as np


def t_975(dof: float) -> float:
    """Student's t 97.5 % quantile: half a two-sided 95 % interval in standard errors."""
    from scipy.stats import t  # scipy is slow to import; only the jobs that need it pay

    return float(t.ppf(0.975, dof))


def mean_ci95(values) -> tuple[float, float]:
    """A sample's mean and the 95 % half-width of it (t with n - 1 dof); NaN from one value."""
    values = np.asarray(values, dtype=float)
    if values.size < 2:
        return float(values.mean()), math.nan
    return float(values.mean()), t_975(values.size - 1) * float(values.std(ddof=1)) / math.sqrt(values.size)


def welch(a, b) -> dict:
    """mean(a) - mean(b) of two independent samples of unequal variances, with its 95 %
    half-width and two-sided p (Welch's t, Welch-Satterthwaite degrees of freedom)."""
    from scipy.stats import t

    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
    se = math.sqrt(va + vb)
    dof = (va + vb) ** 2 / (va**2 / (a.size - 1) + vb**2 / (b.size - 1))
    difference = float(a.mean() - b.mean())
    return {"difference": difference, "ci95": t_975(dof) * se, "dof": float(dof),
            "p_value": float(2.0 * t.sf(abs(difference) / se, dof))}
