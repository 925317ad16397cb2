"""Mohr-Coulomb envelopes from triaxial peaks and from shear-box peaks.

Triaxial: the Coulomb line tau = c + sigma tan(phi) touches every Mohr circle of a failure
state (sigma3, sigma1) exactly when sigma1 = N sigma3 + 2 c sqrt(N), N = tan^2(45 + phi/2)
(e.g. Craig, Soil Mechanics, 7th ed., eq. 4.6), so a least-squares line through the
(sigma3, sigma1) points gives N and c. Shear box: tau_peak = c + sigma_n tan(phi) directly.
Standard errors come from the regression's covariance (first-order propagation), and 95 %
intervals are t(0.975, n - 2) of them; two points determine the line exactly and leave no
error estimate (NaN). With several specimens (packing seeds) per stress, the points are every
specimen's peak: the pooled fit's interval carries the specimen-to-specimen scatter. Two
fits through the same specimens (each packing run twice, with other micro-parameters) have
correlated errors, so their difference (``paired_change``) is judged on both fits jointly:
the scatter the packings share cancels, and what remains is mostly that of the specimens'
changes of peak.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dempipe.stats import t_975


class FitError(ValueError):
    """Points from which no Mohr-Coulomb envelope can be fitted."""


@dataclass(frozen=True)
class Envelope:
    cohesion: float             # Pa
    friction_angle: float       # degrees
    cohesion_se: float          # Pa, NaN from two points
    friction_angle_se: float    # degrees, NaN from two points
    points: int
    r_squared: float
    # the fitted line it is read from: sigma1 = slope sigma3 + intercept (triaxial) or
    # tau = slope sigma + intercept (coulomb)
    slope: float
    intercept: float

    def shear_strength(self, normal_stress):
        return self.cohesion + np.asarray(normal_stress) * math.tan(math.radians(self.friction_angle))

    def ci95(self, standard_error: float) -> float:
        """Half-width of the 95 % interval: t(0.975, points - 2) standard errors (NaN from
        two points, which leave no degrees of freedom)."""
        return t_975(self.points - 2) * standard_error if self.points > 2 else math.nan

    def as_dict(self) -> dict:
        return {"cohesion_pa": self.cohesion, "friction_angle_deg": self.friction_angle,
                "cohesion_se_pa": self.cohesion_se, "friction_angle_se_deg": self.friction_angle_se,
                "cohesion_ci95_pa": self.ci95(self.cohesion_se),
                "friction_angle_ci95_deg": self.ci95(self.friction_angle_se),
                "points": self.points, "r_squared": self.r_squared}


def _points(x, y, x_name: str, y_name: str) -> tuple[np.ndarray, np.ndarray]:
    x, y = np.asarray(x, dtype=float).ravel(), np.asarray(y, dtype=float).ravel()
    if x.size != y.size:
        raise FitError(f"{x_name} has {x.size} values but {y_name} has {y.size}")
    if x.size < 2:
        raise FitError(f"at least two points are needed, got {x.size}")
    for name, values in ((x_name, x), (y_name, y)):
        if not np.all(np.isfinite(values)):
            raise FitError(f"{name} holds non-finite values: {values.tolist()}")
        if np.any(values < 0):
            raise FitError(f"{name} holds negative values (compression is positive): {values.tolist()}")
    if np.ptp(x) == 0:
        raise FitError(f"{x_name} must take at least two different values, got {x.tolist()}")
    return x, y


def _design(x: np.ndarray) -> np.ndarray:
    """The design matrix [x, 1] of the line y = a x + b."""
    return np.column_stack([x, np.ones_like(x)])


def _unscaled_covariance(x: np.ndarray) -> np.ndarray:
    """(X^T X)^-1 of the line's design: the covariance of (a, b) per unit residual variance."""
    design = _design(x)
    return np.linalg.inv(design.T @ design)


def _line(x: np.ndarray, y: np.ndarray):
    """Least-squares y = a x + b: (a, b, covariance of (a, b) or NaNs, R^2)."""
    (a, b), *_ = np.linalg.lstsq(_design(x), y, rcond=None)
    residual = y - (a * x + b)
    total = np.sum((y - y.mean()) ** 2)
    r_squared = 1.0 - np.sum(residual**2) / total if total > 0 else 1.0
    if x.size > 2:
        covariance = np.sum(residual**2) / (x.size - 2) * _unscaled_covariance(x)
    else:
        covariance = np.full((2, 2), np.nan)
    return float(a), float(b), covariance, float(r_squared)


def _triaxial_reading(n: float, intercept: float):
    """phi (deg) and c of the line sigma1 = n sigma3 + intercept, with their gradients in
    (n, intercept) for first-order propagation."""
    phi = math.degrees(math.asin((n - 1.0) / (n + 1.0)))
    cohesion = intercept / (2.0 * math.sqrt(n))
    grad_phi = np.array([math.degrees(1.0 / ((n + 1.0) * math.sqrt(n))), 0.0])
    grad_c = np.array([-intercept / (4.0 * n**1.5), 1.0 / (2.0 * math.sqrt(n))])
    return phi, cohesion, grad_phi, grad_c


def _coulomb_reading(slope: float, intercept: float):
    """phi (deg) and c of the line tau = slope sigma + intercept, with their gradients."""
    phi = math.degrees(math.atan(slope))
    grad_phi = np.array([math.degrees(1.0 / (1.0 + slope**2)), 0.0])
    return phi, intercept, grad_phi, np.array([0.0, 1.0])


# how each kind of line reads as (phi, c): sigma1 against sigma3, or tau against sigma
READINGS = {"triaxial": _triaxial_reading, "coulomb": _coulomb_reading}


def _envelope(kind: str, slope: float, intercept: float, cov: np.ndarray, points: int,
              r_squared: float) -> Envelope:
    phi, cohesion, grad_phi, grad_c = READINGS[kind](slope, intercept)
    return Envelope(cohesion=cohesion, friction_angle=phi,
                    cohesion_se=float(math.sqrt(grad_c @ cov @ grad_c)),
                    friction_angle_se=float(math.sqrt(grad_phi @ cov @ grad_phi)),
                    points=points, r_squared=r_squared, slope=slope, intercept=intercept)


def fit_envelope(sigma3, sigma1) -> Envelope:
    """Coulomb line touching the Mohr circles of failure states (sigma3, sigma1), in Pa."""
    s3, s1 = _points(sigma3, sigma1, "sigma3", "sigma1")
    if np.any(s1 <= s3):
        raise FitError(f"every sigma1 must exceed its sigma3: sigma3={s3.tolist()}, sigma1={s1.tolist()}")
    n, intercept, cov, r2 = _line(s3, s1)
    if n <= 1.0:
        raise FitError(f"the fitted slope N = {n:.4g} <= 1 gives a friction angle outside 0-90 deg")
    return _envelope("triaxial", n, intercept, cov, int(s3.size), r2)


def fit_coulomb(normal_stress, shear_stress) -> Envelope:
    """tau = c + sigma tan(phi) through shear-box peaks (normal stress, peak shear stress), Pa."""
    sigma, tau = _points(normal_stress, shear_stress, "normal_stress", "shear_stress")
    slope, cohesion, cov, r2 = _line(sigma, tau)
    if not 0.0 < math.atan(slope) < math.pi / 2:
        raise FitError(f"the fitted slope tan(phi) = {slope:.4g} gives a friction angle outside 0-90 deg")
    return _envelope("coulomb", slope, cohesion, cov, int(sigma.size), r2)


FITS = {"triaxial": fit_envelope, "coulomb": fit_coulomb}


def lack_of_fit(levels, stress, peak, envelope: Envelope) -> dict | None:
    """Whether the straight line of ``envelope`` fits peaks taken at three or more stresses
    (``levels``: the stress each specimen was tested at; ``stress``: the one it is plotted
    at), each with repeats: the lack-of-fit F test, the scatter of each stress's peaks about
    their own mean (pure error) against that of the stresses' means about the line (e.g.
    Draper and Smith, Applied Regression Analysis, 3rd ed., sec. 2.1), and each stress's mean
    offset from the line with its 95 % half-width. None when two stresses (any two points lie
    on a line) or repeats without scatter (no pure error) leave nothing to test."""
    from scipy import stats  # deferred, as dempipe.stats does

    x, y = _points(stress, peak, "stress", "peak")
    stresses, groups = np.unique(np.asarray(levels, dtype=float), return_inverse=True)
    count, k = np.bincount(groups), stresses.size
    pure_dof = x.size - k
    if k < 3 or pure_dof < 1:
        return None
    residual = y - (envelope.slope * x + envelope.intercept)
    mean_residual = np.bincount(groups, residual) / count
    pure = float(np.sum((residual - mean_residual[groups]) ** 2)) / pure_dof
    if pure == 0.0:  # repeats without scatter: nothing to weigh a bend against
        return None
    lack = float(np.sum(count * mean_residual**2)) / (k - 2)
    f = lack / pure
    # a stress's mean offset less the line's own error there: var = s^2 (1/n_j - 1/n - (x_j -
    # x_mean)^2 / Sxx), the line's point and the stress's mean being correlated
    level_x = np.bincount(groups, x) / count
    leverage = 1.0 / x.size + (level_x - x.mean()) ** 2 / np.sum((x - x.mean()) ** 2)
    half_width = t_975(pure_dof) * np.sqrt(pure * np.clip(1.0 / count - leverage, 0.0, None))
    return {"f": f, "lack_dof": int(k - 2), "pure_dof": int(pure_dof),
            "p_value": float(stats.f.sf(f, k - 2, pure_dof)),
            "offsets": [{"stress_pa": float(s), "specimens": int(n), "offset_pa": float(o),
                         "offset_ci95_pa": float(h)}
                        for s, n, o, h in zip(stresses, count, mean_residual, half_width)]}


def paired_change(kind: str, stress, before, after) -> dict:
    """How the fitted (phi, c) change from peaks ``before`` to peaks ``after`` of the same
    specimens at ``stress`` (``kind``: triaxial or coulomb), with the change's 95 % half-widths.
    A specimen's two peaks share its packing, so the two lines' errors are correlated: the
    change's variance is read through both lines' gradients (the delta method on their joint
    covariance, whose cross term comes from the two fits' residuals at each specimen), and the
    scatter the packings share largely cancels. A change large enough to move the reading's
    gradient keeps the part it does not cancel. NaN half-widths from fewer than three
    specimens."""
    x, y0 = _points(stress, before, "stress", "before")
    _, y1 = _points(stress, after, "stress", "after")
    first, last = FITS[kind](x, y0), FITS[kind](x, y1)
    change = {"friction_angle_change_deg": last.friction_angle - first.friction_angle,
              "cohesion_change_pa": last.cohesion - first.cohesion, "points": int(x.size)}
    if x.size < 3:
        return {**change, "friction_angle_change_ci95_deg": math.nan,
                "cohesion_change_ci95_pa": math.nan}
    unscaled = _unscaled_covariance(x)
    residuals = np.column_stack([y - (fit.slope * x + fit.intercept)
                                 for y, fit in ((y0, first), (y1, last))])
    # the two fits' residual covariance: (before, after) x (before, after)
    shared = residuals.T @ residuals / (x.size - 2)
    *_, grad_phi0, grad_c0 = READINGS[kind](first.slope, first.intercept)
    *_, grad_phi1, grad_c1 = READINGS[kind](last.slope, last.intercept)
    t = t_975(x.size - 2)

    def half_width(grad0, grad1) -> float:
        variance = (shared[0, 0] * grad0 @ unscaled @ grad0 + shared[1, 1] * grad1 @ unscaled @ grad1
                    - 2.0 * shared[0, 1] * grad0 @ unscaled @ grad1)
        return t * math.sqrt(max(variance, 0.0))

    return {**change, "friction_angle_change_ci95_deg": half_width(grad_phi0, grad_phi1),
            "cohesion_change_ci95_pa": half_width(grad_c0, grad_c1)}


def mohr_circle(sigma3: float, sigma1: float, points: int = 181) -> tuple[np.ndarray, np.ndarray]:
    """Upper half of the Mohr circle of (sigma3, sigma1): normal and shear stress arrays."""
    centre, radius = 0.5 * (sigma1 + sigma3), 0.5 * (sigma1 - sigma3)
    angle = np.linspace(0.0, math.pi, points)
    return centre + radius * np.cos(angle), radius * np.sin(angle)
