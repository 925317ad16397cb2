"""The calibration loop's decisions: has an iteration converged, and what to try next.

The loop itself is explicit and engine-blind (GrainLearning's pattern): propose micro-
parameters -> run the virtual tests (Snakemake jobs) -> fit c and phi -> test the stopping
rule -> propose again. Every decision is a pure function of the history on disk, so a
calibration resumes after a crash and reruns give the same sequence.

Two micro-parameters are iterated: a friction coefficient mu, which mostly sets phi, and one
factor k scaling the model's cohesion, which mostly sets c. mu is the sliding friction, or in
the LIGGGHTS triaxial cell the rolling friction (liggghts_soil.calibrate_phi_with): in cells
pressed from all sides the rolling springs, not sliding, hold phi. In YADE k scales both bond
strengths (their ratio stays the config's); in LIGGGHTS it scales the hysteresis model's
plasticity depth, to which a compacted contact's pull-off is proportional, or the stress the
soil is compacted at (liggghts_soil.calibrate_c_with), which sets c in cells pressed as the
plate presses the bed. Measured
on the YADE model, c grows roughly as a power of k (k 7 -> 75 took c from 0.5 to 22 kPa), so
the search works on
    x = (mu, ln k),   y = (phi [deg], asinh(c / c_ref)),   c_ref = c_scale / 10,
where asinh is logarithmic for large c and still defined for the small negative cohesions a
fit can return. It is Broyden's method on y(x) - y_target from a diagonal Jacobian (dphi/dmu
from INITIAL_PHI_SLOPE, d asinh(c/c_ref) / d ln k ~ 1), each row of it updated only by a change that
lies outside its 95 % interval (an update from noise divided by a small step is large and
wrong: the Table 2 soil's loop overshot so, docs/physics.md). The interval is that of the
change itself, from the specimens the two rounds share (every round runs the same packings,
so their peaks move together: calibration.peaks), and only without shared specimens the two
fits' intervals in quadrature, four times wider on the paper soil. Each step is scaled
down as a whole to |d mu| <= 0.15 and a factor of 5 in k, then kept inside the configured
bounds. Convergence is judged on c and phi themselves.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from calibration.peaks import change_between
from dempipe.virtual_tests import calibration_test

# dphi/dmu (deg per unit) the search starts from. Sliding friction: about 80 in the box
# (measured on the YADE model). Rolling friction in the LIGGGHTS cell: 40 in 600-sphere cells
# (mu_r 0.6 -> 0.8 raised phi by 8 deg) and 17 in 1200-sphere ones (0.7 -> 0.62 lowered it by
# 1.35 deg, with a plasticity depth x 1.05 that raises phi too; measured, docs/physics.md);
# the smaller takes the larger first step, which MAX_STEP bounds.
INITIAL_PHI_SLOPE = {"friction": 80.0, "rolling_friction": 20.0}
# Where a test's slope is not the box's: sliding friction in the LIGGGHTS cell, on the bed's
# path, 0.30 -> 0.45 raised phi by 3.6 deg (24 per unit; nine cells each, pressed at 80 kPa;
# measured, docs/physics.md). The box's 80 would take a step a third of the one needed.
TEST_PHI_SLOPE = {("liggghts_triaxial", "friction"): 24.0}
MAX_STEP = np.array([0.15, math.log(5.0)])


@dataclass(frozen=True)
class Settings:
    friction_angle_tolerance_deg: float
    cohesion_tolerance_fraction: float
    # the coefficient stepped for phi (a micro-parameter's name) and its bounds
    phi_parameter_min: float
    phi_parameter_max: float
    strength_scale_min: float
    strength_scale_max: float
    # calibration.converged_when: "interval" asks the 95 % intervals to lie inside the
    # tolerance, not only the estimate
    interval_required: bool = False
    # The least cohesion tolerance: 10 % of nothing is nothing, and a pooled fit through 18
    # specimens resolves c to about +- 450-750 Pa (the paper soil's two engines, measured), so
    # a target below 5 kPa is matched within this many pascals, not within its fraction.
    cohesion_floor_pa: float = 500.0
    phi_parameter: str = "friction"
    # dphi/dmu the search starts from (INITIAL_PHI_SLOPE of phi_parameter when not given)
    phi_slope: float | None = None

    @classmethod
    def from_config(cls, config: dict, engine: str) -> "Settings":
        """The target tolerances are shared; each engine has its own parameter bounds."""
        calibration = config["calibration"]
        own = {"yade": calibration, "liggghts": config["liggghts_soil"]}[engine]
        scale = {"yade": "bond_strength_scale", "liggghts": "cohesion_scale"}[engine]
        phi_parameter = own.get("calibrate_phi_with", "friction")
        test = calibration_test(config, engine)
        return cls(friction_angle_tolerance_deg=calibration["friction_angle_tolerance_deg"],
                   cohesion_tolerance_fraction=calibration["cohesion_tolerance_fraction"],
                   phi_parameter=phi_parameter,
                   phi_slope=TEST_PHI_SLOPE.get((test, phi_parameter)),
                   phi_parameter_min=own[f"{phi_parameter}_min"],
                   phi_parameter_max=own[f"{phi_parameter}_max"],
                   strength_scale_min=own[f"{scale}_min"], strength_scale_max=own[f"{scale}_max"],
                   interval_required=calibration["converged_when"] == "interval")

    def initial_jacobian(self) -> np.ndarray:
        return np.diag([self.phi_slope or INITIAL_PHI_SLOPE[self.phi_parameter], 1.0])

    def cohesion_scale(self, target_cohesion: float) -> float:
        return max(target_cohesion, self.cohesion_floor_pa / self.cohesion_tolerance_fraction)

    def cohesion_tolerance_pa(self, target_cohesion: float) -> float:
        """How far from the target a calibrated c may lie and count as matched."""
        return self.cohesion_tolerance_fraction * self.cohesion_scale(target_cohesion)


def misfit(result: dict, target: dict, settings: Settings) -> np.ndarray:
    """(phi error in deg, c error in units of the cohesion scale)."""
    scale = settings.cohesion_scale(target["cohesion_pa"])
    return np.array([result["friction_angle_deg"] - target["friction_angle_deg"],
                     (result["cohesion_pa"] - target["cohesion_pa"]) / scale])


def estimate_within_tolerance(result: dict, target: dict, settings: Settings) -> bool:
    dphi, dc = misfit(result, target, settings)
    return bool(abs(dphi) <= settings.friction_angle_tolerance_deg
                and abs(dc) <= settings.cohesion_tolerance_fraction)


def converged(result: dict, target: dict, settings: Settings) -> bool:
    """Whether an iteration meets the config's criterion (calibration.converged_when)."""
    if settings.interval_required:
        return interval_within_tolerance(result, target, settings)
    return estimate_within_tolerance(result, target, settings)


def _half_widths(result: dict, target: dict, settings: Settings) -> np.ndarray:
    """The 95 % half-widths of phi and c on misfit's axes (deg, units of the cohesion scale)."""
    scale = settings.cohesion_scale(target["cohesion_pa"])
    return np.array([result["friction_angle_ci95_deg"], result["cohesion_ci95_pa"] / scale])


def _width_ratios(result: dict, target: dict, settings: Settings) -> tuple[float, float]:
    """Each 95 % half-width over its tolerance (phi, c); nan when an interval is unknown."""
    half_phi, half_c = _half_widths(result, target, settings)
    return (half_phi / settings.friction_angle_tolerance_deg,
            half_c / settings.cohesion_tolerance_fraction)


def interval_within_tolerance(result: dict, target: dict, settings: Settings) -> bool:
    """Whether both 95 % intervals lie inside the tolerance around the target (False when an
    interval is unknown: two points leave none)."""
    dphi, dc = np.abs(misfit(result, target, settings))
    half_phi, half_c = _half_widths(result, target, settings)
    if not (math.isfinite(half_phi) and math.isfinite(half_c)):
        return False
    return bool(dphi + half_phi <= settings.friction_angle_tolerance_deg
                and dc + half_c <= settings.cohesion_tolerance_fraction)


def loop_ends(result: dict, target: dict, settings: Settings) -> bool:
    """Whether the loop stops after this iteration: it converged, or it asks for intervals
    inside the tolerance and these are wider than it (or unknown), which no step of the
    micro-parameters mends: that takes more specimens."""
    if converged(result, target, settings):
        return True
    return settings.interval_required and not all(
        ratio <= 1.0 for ratio in _width_ratios(result, target, settings))


def tolerance_scale(*ratios: float) -> float:
    """How many times the specimens would shrink every 95 % half-width to its tolerance, given
    each half-width over its tolerance: a half-width falls as one over the root of the count.
    The t quantile falls too, so the scale is an upper estimate."""
    return max(ratios) ** 2


def specimens_for_tolerance(result: dict, target: dict, settings: Settings) -> int | None:
    """How many specimens the fit would need for both 95 % half-widths to shrink to the
    tolerance, at the scatter it has (``tolerance_scale``). None when an interval is
    unknown."""
    ratios = _width_ratios(result, target, settings)
    if not all(math.isfinite(ratio) for ratio in ratios):
        return None
    return math.ceil(result["points"] * tolerance_scale(*ratios))


def score(result: dict, target: dict, settings: Settings) -> float:
    """Distance from the target in tolerances, both axes together (Euclidean): when one of c
    and phi cannot be reached, the other still decides."""
    dphi, dc = misfit(result, target, settings)
    return float(math.hypot(dphi / settings.friction_angle_tolerance_deg,
                            dc / settings.cohesion_tolerance_fraction))


def _x(entry: dict, settings: Settings) -> np.ndarray:
    return np.array([entry[settings.phi_parameter], math.log(entry["strength_scale"])])


def _cohesion_reference(target: dict, settings: Settings) -> float:
    """c_ref of the search's asinh(c / c_ref) axis."""
    return settings.cohesion_scale(target["cohesion_pa"]) / 10.0


def _residual(entry: dict, target: dict, settings: Settings) -> np.ndarray:
    """y(x) - y_target in the search's transformed outputs."""
    reference = _cohesion_reference(target, settings)
    return np.array([entry["friction_angle_deg"] - target["friction_angle_deg"],
                     math.asinh(entry["cohesion_pa"] / reference)
                     - math.asinh(target["cohesion_pa"] / reference)])


def _noise(before: dict, after: dict, target: dict, settings: Settings) -> np.ndarray:
    """The 95 % half-widths of the change between two fits on _residual's axes (phi, c): a
    change inside them carries no slope. Judged on the specimens both rounds ran where they
    share some (calibration.peaks.change_between), else the two fits' half-widths in
    quadrature; nan where neither gives an interval (two points leave none)."""
    reference = _cohesion_reference(target, settings)

    def on_axes(phi_ci95: float, c_ci95: float, cohesion: float) -> np.ndarray:
        return np.array([phi_ci95, c_ci95 / math.hypot(reference, cohesion)])  # asinh's slope

    change = change_between(before, after)
    if change is not None:
        return on_axes(change["friction_angle_change_ci95_deg"],
                       change["cohesion_change_ci95_pa"], after["cohesion_pa"])
    return np.hypot(*(on_axes(entry.get("friction_angle_ci95_deg", math.nan),
                              entry.get("cohesion_ci95_pa", math.nan), entry["cohesion_pa"])
                      for entry in (before, after)))


def jacobian(history: list[dict], target: dict, settings: Settings) -> np.ndarray:
    """Broyden's rank-one updates of the initial Jacobian along the iterations so far, each
    row only from a change its fits resolve."""
    jac = settings.initial_jacobian()
    for before, after in zip(history, history[1:]):
        dx = _x(after, settings) - _x(before, settings)
        df = _residual(after, target, settings) - _residual(before, target, settings)
        if dx @ dx > 1e-12:
            rows = ~(np.abs(df) <= _noise(before, after, target, settings))  # nan noise: updated
            candidate = jac + np.outer(rows * (df - jac @ dx), dx) / (dx @ dx)
            # an update that makes the model lose the expected monotonic trends is noise
            if candidate[0, 0] > 1.0 and candidate[1, 1] > 0.05:
                jac = candidate
    return jac


def propose(history: list[dict], target: dict, settings: Settings) -> dict:
    """Next micro-parameters from the history (each entry: parameters and fitted c, phi)."""
    last = history[-1]
    residual = _residual(last, target, settings)
    jac = jacobian(history, target, settings)
    try:
        step = -np.linalg.solve(jac, residual)
    except np.linalg.LinAlgError:
        step = -np.linalg.solve(settings.initial_jacobian(), residual)
    # Shrink the whole step to the limits, keeping its direction: clipping each component
    # alone would keep the compensation in one parameter for a move the other never makes.
    step *= min(1.0, float(np.min(MAX_STEP / np.maximum(np.abs(step), 1e-300))))
    coefficient, log_scale = _x(last, settings) + step
    return {
        settings.phi_parameter: float(np.clip(coefficient, settings.phi_parameter_min,
                                              settings.phi_parameter_max)),
        "strength_scale": float(np.clip(math.exp(log_scale), settings.strength_scale_min,
                                             settings.strength_scale_max)),
    }


def best(history: list[dict], target: dict, settings: Settings) -> dict:
    """A converged iteration if there is one (the closest, the later on a tie), else the
    iteration closest to the target."""
    return min(reversed(history), key=lambda entry: (not converged(entry, target, settings),
                                                     score(entry, target, settings)))
