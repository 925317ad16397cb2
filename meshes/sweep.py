"""Parametric duck-foot cultivator sweep, built with gmsh's OpenCASCADE kernel.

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

import numpy as np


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


def wing_outlines(g: SweepGeometry) -> list[np.ndarray]:
    """Lower-surface corner points (4 x 3) of the left and right wings, counter-clockwise from above."""
    theta, c, half = g.half_angle, g.wing_chord_m, g.wing_span_m / 2
    length = half / math.sin(theta)
    lead = np.array([-length * math.cos(theta), length * math.sin(theta)])
    inward = np.array([-math.sin(theta), -math.cos(theta)])  # perpendicular to the edge, backwards
    trail = lead + c * inward
    rear = np.array([-c / math.sin(theta), 0.0])
    tan_beta, cot_theta = math.tan(math.radians(g.rake_deg)), 1 / math.tan(theta)

    def lift(xy, side):
        return [xy[0], side * xy[1], -tan_beta * (xy[0] + xy[1] * cot_theta)]

    left = np.array([lift((0.0, 0.0), 1), lift(rear, 1), lift(trail, 1), lift(lead, 1)])
    right = np.array([lift((0.0, 0.0), -1), lift(lead, -1), lift(trail, -1), lift(rear, -1)])
    return [left, right]


def wing_normal(g: SweepGeometry, side: int) -> np.ndarray:
    """Unit upper normal of the left (side=1) or right (side=-1) wing."""
    tan_beta, cot_theta = math.tan(math.radians(g.rake_deg)), 1 / math.tan(g.half_angle)
    normal = np.array([tan_beta, side * tan_beta * cot_theta, 1.0])
    return normal / np.linalg.norm(normal)


def build_occ(g: SweepGeometry) -> None:
    """Add the sweep as one fused OpenCASCADE solid to the current gmsh model."""
    import gmsh

    occ = gmsh.model.occ
    solids = []
    for outline, side in zip(wing_outlines(g), (1, -1)):
        points = [occ.addPoint(*p) for p in outline]
        lines = [occ.addLine(points[i], points[(i + 1) % 4]) for i in range(4)]
        surface = occ.addPlaneSurface([occ.addCurveLoop(lines)])
        # Grow the plate straight up, by the height that gives the requested thickness normal
        # to it: both wings' upper faces then meet along the centre line like their lower
        # faces, and the union is one solid (along the normals they would only touch there).
        extruded = occ.extrude([(2, surface)], 0, 0, g.thickness_m / wing_normal(g, side)[2])
        solids += [dim_tag for dim_tag in extruded if dim_tag[0] == 3]
    rear_x = -g.wing_chord_m / math.sin(g.half_angle)
    # The shank's foot sinks a thickness into the blade so that the union is one solid.
    foot_z = g.trailing_height - g.thickness_m
    shank = occ.addBox(rear_x - g.shank_thickness_m / 2, -g.shank_width_m / 2, foot_z,
                       g.shank_thickness_m, g.shank_width_m, g.shank_height_m - foot_z)
    occ.rotate([(3, shank)], rear_x, 0.0, foot_z, 0, 1, 0, -math.radians(g.shank_rake_deg))
    fused, _ = occ.fuse(solids[:1], solids[1:] + [(3, shank)])
    occ.synchronize()
    if len([t for t in fused if t[0] == 3]) != 1:
        raise GeometryError("the wings and the shank did not fuse into one solid")
