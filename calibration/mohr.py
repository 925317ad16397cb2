"""Mohr-Coulomb envelopes from triaxial peaks and from shear-box peaks.

Triaxial: the Coulomb line tau = c + sigma tan(phi) touches every Mohr circle of a failure
state (sigma3, sigma1) exactly when sigma1 = N sigma3 + 2 c sqrt(N), N = tan^2(45 + phi/2)
(e.g. Craig, Soil Mechanics, 7th ed., eq. 4.6), so a least-squares line through the
(sigma3, sigma1) points gives N and c. Shear box: tau_peak = c + sigma_n tan(phi) directly.
Standard errors come from the regression's covariance (first-order propagation), and 95 %
intervals are t(0.975, n - 2) of them; two points determine the line exactly and leave no
error estimate (NaN). With several specimens (packing seeds) per stress, the points are every
specimen's peak: the pooled fit's interval carries the specimen-to-specimen scatter.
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


def _line(x: np.ndarray, y: np.ndarray):
    """Least-squares y = a x + b: (a, b, covariance of (a, b) or NaNs, R^2)."""
    design = np.column_stack([x, np.ones_like(x)])
    (a, b), *_ = np.linalg.lstsq(design, y, rcond=None)
    residual = y - (a * x + b)
    total = np.sum((y - y.mean()) ** 2)
    r_squared = 1.0 - np.sum(residual**2) / total if total > 0 else 1.0
    if x.size > 2:
        covariance = np.sum(residual**2) / (x.size - 2) * np.linalg.inv(design.T @ design)
    else:
        covariance = np.full((2, 2), np.nan)
    return float(a), float(b), covariance, float(r_squared)


def fit_envelope(sigma3, sigma1) -> Envelope:
    """Coulomb line touching the Mohr circles of failure states (sigma3, sigma1), in Pa."""
    s3, s1 = _points(sigma3, sigma1, "sigma3", "sigma1")
    if np.any(s1 <= s3):
        raise FitError(f"every sigma1 must exceed its sigma3: sigma3={s3.tolist()}, sigma1={s1.tolist()}")
    n, intercept, cov, r2 = _line(s3, s1)
    if n <= 1.0:
        raise FitError(f"the fitted slope N = {n:.4g} <= 1 gives a friction angle outside 0-90 deg")
    phi = math.asin((n - 1.0) / (n + 1.0))
    cohesion = intercept / (2.0 * math.sqrt(n))
    # first-order propagation through phi(N) and c(N, b)
    dphi_dn = 1.0 / ((n + 1.0) * math.sqrt(n))
    grad_c = np.array([-intercept / (4.0 * n**1.5), 1.0 / (2.0 * math.sqrt(n))])
    return Envelope(
        cohesion=cohesion,
        friction_angle=math.degrees(phi),
        cohesion_se=float(math.sqrt(grad_c @ cov @ grad_c)),
        friction_angle_se=math.degrees(dphi_dn * math.sqrt(cov[0, 0])),
        points=int(s3.size),
        r_squared=r2,
    )


def fit_coulomb(normal_stress, shear_stress) -> Envelope:
    """tau = c + sigma tan(phi) through shear-box peaks (normal stress, peak shear stress), Pa."""
    sigma, tau = _points(normal_stress, shear_stress, "normal_stress", "shear_stress")
    slope, cohesion, cov, r2 = _line(sigma, tau)
    phi = math.atan(slope)
    if not 0.0 < phi < math.pi / 2:
        raise FitError(f"the fitted slope tan(phi) = {slope:.4g} gives a friction angle outside 0-90 deg")
    return Envelope(
        cohesion=cohesion,
        friction_angle=math.degrees(phi),
        cohesion_se=float(math.sqrt(cov[1, 1])),
        friction_angle_se=math.degrees(math.sqrt(cov[0, 0]) / (1.0 + slope**2)),
        points=int(sigma.size),
        r_squared=r2,
    )


def mohr_circle(sigma3: float, sigma1: float, points: int = 181) -> tuple[np.ndarray, np.ndarray]:
    """Upper half of the Mohr circle of (sigma3, sigma1): normal and shear stress arrays."""
    centre, radius = 0.5 * (sigma1 + sigma3), 0.5 * (sigma1 - sigma3)
    angle = np.linspace(0.0, math.pi, points)
    return centre + radius * np.cos(angle), radius * np.sin(angle)
