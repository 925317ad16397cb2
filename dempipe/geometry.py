"""The parametric duck-foot cultivator sweep: its dimensions and the rules that make them a tool.
The config is validated against them; ``meshes.sweep`` builds the tool with gmsh.

Axes and origin (metres): travel along +x, y to the left, z up; the origin is the sweep's
tip (its foremost, lowest point). In plan the blade is an arrowhead: two leading edges run
back from the tip at half the wing angle theta either side of -x, to a span w; each wing has
a constant chord c behind its leading edge. Each wing is a flat plate through its leading
edge, lifted so that in a vertical plane along the travel direction (x-z, the view of the
paper's Fig. 1) its surface rises at the rake angle beta:

    left wing (y >= 0):  z = -tan(beta) (x + y cot(theta)),   right wing: y -> -y,

so the trailing edge lies at height c tan(beta) / sin(theta) and the wing's steepest slope is
atan(tan(beta) / sin(theta)). The plates have the given thickness (normal to the plate), grown
upwards. A straight shank of rectangular section rises from the blade's rear vertex, leaning
back by the shank rake from vertical, to the shank height above the tip.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass


class GeometryError(ValueError):
    """Sweep parameters that do not make a tool."""


@dataclass(frozen=True)
class SweepGeometry:
    rake_deg: float = 15.0
    wing_span_m: float = 0.30
    wing_angle_deg: float = 70.0
    wing_chord_m: float = 0.08
    thickness_m: float = 0.008
    shank_width_m: float = 0.04
    shank_thickness_m: float = 0.025
    shank_height_m: float = 0.60
    shank_rake_deg: float = 10.0

    def check(self) -> None:
        """Refuse parameters that give no tool or a self-intersecting one, naming the value."""
        positive = ("wing_span_m", "wing_chord_m", "thickness_m", "shank_width_m",
                    "shank_thickness_m", "shank_height_m")
        for name in positive:
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise GeometryError(f"{name} = {value!r}: must be a positive length in metres")
        if not 0 < self.rake_deg < 90:
            raise GeometryError(f"rake_deg = {self.rake_deg!r}: must lie strictly between 0 and 90")
        if not 10 <= self.wing_angle_deg <= 170:
            raise GeometryError(f"wing_angle_deg = {self.wing_angle_deg!r}: the angle between the "
                                "two leading edges must lie in [10, 170]")
        if not 0 <= self.shank_rake_deg < 60:
            raise GeometryError(f"shank_rake_deg = {self.shank_rake_deg!r}: must lie in [0, 60)")
        half = self.wing_span_m / 2
        if self.wing_chord_m >= half * math.cos(self.half_angle):
            raise GeometryError(
                f"wing_chord_m = {self.wing_chord_m!r}: a chord this wide makes the wings overlap "
                f"behind the tip; allowed below {half * math.cos(self.half_angle):.4g} m")
        if self.shank_width_m >= self.wing_span_m:
            raise GeometryError(f"shank_width_m = {self.shank_width_m!r}: wider than the span "
                                f"{self.wing_span_m!r}")
        if self.shank_height_m <= self.trailing_height + self.thickness_m:
            raise GeometryError(f"shank_height_m = {self.shank_height_m!r}: must rise above the "
                                f"blade's trailing edge ({self.trailing_height:.4g} m)")

    @property
    def half_angle(self) -> float:
        return math.radians(self.wing_angle_deg / 2)

    @property
    def trailing_height(self) -> float:
        return self.wing_chord_m * math.tan(math.radians(self.rake_deg)) / math.sin(self.half_angle)

    def as_dict(self) -> dict:
        return asdict(self)
