"""Figures measured back from a tool surface: rake angle, working width, frontal area."""

from __future__ import annotations

import math

import numpy as np

from meshes.checks import triangle_areas_normals


def rake_angle_deg(points: np.ndarray, triangles: np.ndarray, blade_height: float) -> float | None:
    """Rake angle of the blade from its upward-facing facets in the lowest ``blade_height``.

    The angle is that of the mean upper normal in the x-z plane: atan(n_x / n_z), the surface's
    rise against the travel direction (+x) seen from the side. Normals must point outward.
    None when the lowest ``blade_height`` holds no upward-facing facet (a tool without a blade).
    """
    areas, normals = triangle_areas_normals(points, triangles)
    centroid_z = points[triangles].mean(axis=1)[:, 2]
    upward = (normals[:, 2] > 0.5) & (centroid_z <= points[:, 2].min() + blade_height)
    if not upward.any():
        return None
    nx = np.sum(areas[upward] * normals[upward, 0])
    nz = np.sum(areas[upward] * normals[upward, 2])
    return math.degrees(math.atan2(nx, nz))


def working_width(points: np.ndarray) -> float:
    return float(np.ptp(points[:, 1]))


def frontal_area(points: np.ndarray, triangles: np.ndarray, below_z: float,
                 cell: float = 0.002) -> float:
    """Area of the tool's silhouette seen along x (the y-z plane), below the height ``below_z``.

    The silhouette is rasterised on a square grid of ``cell`` metres: each grid point is tested
    against every projected triangle whose bounding box holds it.
    """
    yz = points[:, 1:3]
    y = np.arange(yz[:, 0].min(), yz[:, 0].max() + cell, cell)
    z = np.arange(yz[:, 1].min(), min(yz[:, 1].max(), below_z) + cell, cell)
    if z.size == 0 or y.size == 0:
        return 0.0
    grid_y, grid_z = np.meshgrid(y, z, indexing="ij")
    covered = np.zeros(grid_y.shape, bool)
    for tri in yz[triangles]:
        (y0, z0), (y1, z1), (y2, z2) = tri
        det = (y1 - y0) * (z2 - z0) - (y2 - y0) * (z1 - z0)
        if abs(det) < 1e-14:
            continue
        iy = slice(np.searchsorted(y, tri[:, 0].min()), np.searchsorted(y, tri[:, 0].max(), "right"))
        iz = slice(np.searchsorted(z, tri[:, 1].min()), np.searchsorted(z, tri[:, 1].max(), "right"))
        py, pz = grid_y[iy, iz], grid_z[iy, iz]
        a = ((y1 - py) * (z2 - pz) - (y2 - py) * (z1 - pz)) / det
        b = ((y2 - py) * (z0 - pz) - (y0 - py) * (z2 - pz)) / det
        covered[iy, iz] |= (a >= 0) & (b >= 0) & (a + b <= 1)
    return float(covered[:, z <= below_z].sum() * cell**2)
