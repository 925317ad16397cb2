"""Checks that a triangle surface can serve as a tool, with errors that say what is wrong."""

from __future__ import annotations

import numpy as np

from meshes.surface import MeshError


def triangle_areas_normals(points: np.ndarray, triangles: np.ndarray):
    a, b, c = (points[triangles[:, i]] for i in range(3))
    cross = np.cross(b - a, c - a)
    double_area = np.linalg.norm(cross, axis=1)
    normals = np.divide(cross, double_area[:, None], out=np.zeros_like(cross),
                        where=double_area[:, None] > 0)
    return 0.5 * double_area, normals


def _edges(triangles: np.ndarray):
    """Directed edges (3m x 2), their undirected keys, and the triangle of each."""
    directed = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    owner = np.tile(np.arange(len(triangles)), 3)
    keys = np.sort(directed, axis=1)
    return directed, keys, owner


def _polydata(points: np.ndarray, triangles: np.ndarray):
    import pyvista as pv  # here, not at import: most jobs that import meshes never mesh

    return pv.PolyData.from_regular_faces(np.asarray(points, float), np.asarray(triangles))


def edge_report(points: np.ndarray, triangles: np.ndarray) -> dict:
    """Counts of boundary, non-manifold and wrongly oriented edges: the first two VTK's
    feature edges; the orientation, which VTK does not count, from the directed edges."""
    mesh = _polydata(points, triangles)

    def count(kind: str) -> int:
        flags = {f"{k}_edges": k == kind for k in ("boundary", "non_manifold", "feature", "manifold")}
        return int(mesh.extract_feature_edges(**flags).n_cells)

    directed, keys, _ = _edges(triangles)
    _, inverse, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    # a shared edge is consistently oriented when its two triangles run it in opposite senses
    forward = (directed[:, 0] < directed[:, 1]).astype(int)
    forward_count = np.bincount(inverse.ravel(), weights=forward, minlength=len(counts))
    return {
        "boundary_edges": count("boundary"),
        "non_manifold_edges": count("non_manifold"),
        "inconsistent_edges": int(np.sum((counts == 2) & (forward_count != 1))),
    }


def orient_outward(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Triangles turned to agree with their neighbours and to face out of the enclosed volume
    (VTK's vtkPolyDataNormals: consistency by traversal, then auto-orientation)."""
    oriented = _polydata(points, triangles).compute_normals(
        cell_normals=True, point_normals=False, split_vertices=False, consistent_normals=True,
        auto_orient_normals=True)
    if oriented.n_points != len(points) or oriented.n_cells != len(triangles):
        raise MeshError("the surface changed while its normals were oriented")
    return np.asarray(oriented.regular_faces)


def check_surface(points: np.ndarray, triangles: np.ndarray) -> dict:
    """Raise MeshError listing every defect; return the surface's statistics otherwise."""
    if len(triangles) == 0 or len(points) < 3:
        raise MeshError("the surface is empty: no triangles")
    if not np.all(np.isfinite(points)):
        raise MeshError("the surface has non-finite coordinates")
    extent = points.max(axis=0) - points.min(axis=0)
    size = float(np.linalg.norm(extent))
    areas, _ = triangle_areas_normals(points, triangles)
    problems = []
    degenerate = int(np.sum(areas <= 1e-12 * size**2))
    if degenerate:
        problems.append(f"{degenerate} degenerate triangle(s) with (near) zero area")
    edges = edge_report(points, triangles)
    if edges["non_manifold_edges"]:
        problems.append(f"{edges['non_manifold_edges']} non-manifold edge(s) shared by more than "
                        "two triangles")
    if edges["inconsistent_edges"]:
        problems.append(f"inconsistent normals: {edges['inconsistent_edges']} edge(s) where "
                        "neighbouring triangles face opposite ways (import with --reorient)")
    largest = float(extent.max())
    if largest > 10.0:
        problems.append(f"the surface is {largest:.4g} m across: units look wrong (millimetres? "
                        "use --scale 0.001)")
    elif largest < 0.01:
        problems.append(f"the surface is {largest:.4g} m across: units look wrong (too small "
                        "for a tillage tool)")
    if problems:
        raise MeshError("the tool surface is unusable: " + "; ".join(problems))
    return {"triangles": int(len(triangles)), "points": int(len(points)),
            "area_m2": float(areas.sum()), "extent_m": extent.tolist(), **edges}


def check_placement(points: np.ndarray, *, bin_length: float, bin_width: float,
                    soil_surface: float, depth: float, bin_height: float) -> None:
    """The placed tool must fit the bin across and reach the working depth and the surface."""
    low, high = points.min(axis=0), points.max(axis=0)
    problems = []
    width = high[1] - low[1]
    if width >= bin_width:
        problems.append(f"the tool is {width:.4g} m wide, not less than the bin's {bin_width:.4g} m")
    if high[0] - low[0] >= bin_length / 2:
        problems.append(f"the tool is {high[0] - low[0]:.4g} m long, over half the bin's "
                        f"{bin_length:.4g} m: no room for a pass")
    if low[2] > soil_surface - depth + 1e-6:
        problems.append(f"the tool's lowest point is at {low[2]:.4g} m, above the working depth "
                        f"({soil_surface - depth:.4g} m)")
    if low[2] < 0:
        problems.append(f"the tool reaches {low[2]:.4g} m, below the bin floor")
    if high[2] <= soil_surface:
        problems.append(f"the tool's top ({high[2]:.4g} m) stays below the soil surface "
                        f"({soil_surface:.4g} m): the shank must rise out of the soil")
    if high[2] > bin_height + 2.0:
        problems.append(f"the tool rises to {high[2]:.4g} m, far above the bin ({bin_height:.4g} m)")
    if problems:
        raise MeshError("the tool does not fit the bin: " + "; ".join(problems))
