"""The parametric sweep of ``dempipe.geometry``, built with gmsh's OpenCASCADE kernel."""

from __future__ import annotations

import math

import numpy as np

from dempipe.geometry import SweepGeometry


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
