"""Triangle surfaces: mesh a gmsh model, import CAD and mesh files, place and write them.

A surface is plain arrays: ``points`` (n x 3, metres) and ``triangles`` (m x 3 indices).
"""

from __future__ import annotations

import math
from pathlib import Path

import meshio
import numpy as np

from dempipe.atomic import write_with

CAD_SUFFIXES = {".step", ".stp", ".iges", ".igs", ".brep"}
MESH_SUFFIXES = {".stl", ".obj"}


class MeshError(ValueError):
    """A surface that cannot be read or used as a tool."""


def mesh_current_model(element_size: float) -> tuple[np.ndarray, np.ndarray]:
    """Surface-mesh the current gmsh model with triangles of about ``element_size``."""
    import gmsh

    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.2 * element_size)
    gmsh.option.setNumber("Mesh.MeshSizeMax", element_size)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 12)
    gmsh.model.mesh.generate(2)
    node_tags, coords, _ = gmsh.model.mesh.getNodes()
    index = {tag: i for i, tag in enumerate(node_tags)}
    points = coords.reshape(-1, 3)
    _, tri_nodes = gmsh.model.mesh.getElementsByType(2)
    triangles = np.array([index[t] for t in tri_nodes], dtype=np.int64).reshape(-1, 3)
    return _compact(points, triangles)


def _compact(points: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Drop points no triangle uses and renumber."""
    used, inverse = np.unique(triangles, return_inverse=True)
    return points[used].astype(float), inverse.reshape(triangles.shape)


def import_cad(path: str | Path, element_size: float) -> tuple[np.ndarray, np.ndarray]:
    """Read a STEP/IGES/BREP solid with OpenCASCADE and surface-mesh it (model units)."""
    import gmsh

    with gmsh_session():
        try:
            gmsh.model.occ.importShapes(str(path))
        except Exception as exc:  # gmsh raises plain Exception with its own message
            raise MeshError(f"{path}: OpenCASCADE could not read it ({exc})") from None
        gmsh.model.occ.synchronize()
        if not gmsh.model.getEntities(2):
            raise MeshError(f"{path}: the file holds no surfaces")
        return mesh_current_model(element_size)


def read_surface(path: str | Path, element_size: float) -> tuple[np.ndarray, np.ndarray]:
    """Read a tool surface from CAD (STEP, IGES, BREP) or a mesh file (STL, OBJ)."""
    path = Path(path)
    if not path.is_file():
        raise MeshError(f"{path}: no such file")
    if path.stat().st_size == 0:
        raise MeshError(f"{path}: the file is empty")
    suffix = path.suffix.lower()
    if suffix in CAD_SUFFIXES:
        return import_cad(path, element_size)
    if suffix not in MESH_SUFFIXES:
        raise MeshError(f"{path}: unknown format {suffix!r}; allowed: "
                        f"{', '.join(sorted(CAD_SUFFIXES | MESH_SUFFIXES))}")
    try:
        # meshio probes for binary STL with an int product that overflows on ASCII files
        with np.errstate(over="ignore"):
            mesh = meshio.read(path)
    except Exception as exc:  # meshio raises several types for unreadable files
        raise MeshError(f"{path}: not a readable {suffix[1:].upper()} file ({exc})") from None
    triangles = [block.data for block in mesh.cells if block.type == "triangle"]
    if not triangles or not sum(len(t) for t in triangles):
        raise MeshError(f"{path}: the file holds no triangles")
    return _compact(np.asarray(mesh.points, float), np.vstack(triangles))


def rotation_matrix(rx_deg: float, ry_deg: float, rz_deg: float) -> np.ndarray:
    """Rotation about x, then y, then z (degrees, right-handed)."""
    rx, ry, rz = (math.radians(a) for a in (rx_deg, ry_deg, rz_deg))
    mx = np.array([[1, 0, 0], [0, math.cos(rx), -math.sin(rx)], [0, math.sin(rx), math.cos(rx)]])
    my = np.array([[math.cos(ry), 0, math.sin(ry)], [0, 1, 0], [-math.sin(ry), 0, math.cos(ry)]])
    mz = np.array([[math.cos(rz), -math.sin(rz), 0], [math.sin(rz), math.cos(rz), 0], [0, 0, 1]])
    return mz @ my @ mx


def transform(points: np.ndarray, *, scale: float = 1.0, rotate_deg=(0.0, 0.0, 0.0),
              translate_m=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Scale (e.g. 0.001 for millimetres), rotate, then translate."""
    return (np.asarray(points) * scale) @ rotation_matrix(*rotate_deg).T + np.asarray(translate_m)


def place(points: np.ndarray, *, front_x: float, centre_y: float, bottom_z: float) -> np.ndarray:
    """Translate a tool so its foremost point is at front_x, its middle at centre_y and its
    lowest point at bottom_z (for a working depth d: the soil surface minus d)."""
    low, high = points.min(axis=0), points.max(axis=0)
    return points + [front_x - high[0], centre_y - 0.5 * (low[1] + high[1]), bottom_z - low[2]]


def write_stl(path: str | Path, points: np.ndarray, triangles: np.ndarray) -> None:
    """Write an ASCII STL atomically (LIGGGHTS and YADE's ymport.stl both read it)."""
    mesh = meshio.Mesh(points, [("triangle", triangles)])
    write_with(path, lambda tmp: meshio.write(tmp, mesh, file_format="stl", binary=False))


class gmsh_session:
    """gmsh initialised for one job, quiet, and always finalised."""

    def __enter__(self):
        import gmsh

        gmsh.initialize(interruptible=False)
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("tool")
        return gmsh

    def __exit__(self, *exc):
        import gmsh

        gmsh.finalize()
        return False


def grid_quad(quad, size: float) -> tuple[np.ndarray, np.ndarray]:
    """A planar quadrilateral (corners in order) as a grid of triangles no longer than
    ``size`` a side: LIGGGHTS detected contacts unreliably on a few very large triangles (the
    lid once passed through the specimen)."""
    a, b, c, d = (np.asarray(p, float) for p in quad)
    nu = max(1, int(np.ceil(np.linalg.norm(b - a) / size)))
    nv = max(1, int(np.ceil(np.linalg.norm(d - a) / size)))
    u, v = np.meshgrid(np.linspace(0, 1, nu + 1), np.linspace(0, 1, nv + 1), indexing="ij")
    u, v = u[..., None], v[..., None]
    points = ((1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d).reshape(-1, 3)
    index = np.arange((nu + 1) * (nv + 1)).reshape(nu + 1, nv + 1)
    corners = index[:-1, :-1], index[1:, :-1], index[1:, 1:], index[:-1, 1:]
    triangles = np.concatenate([np.stack([corners[0], corners[1], corners[2]], -1).reshape(-1, 3),
                                np.stack([corners[0], corners[2], corners[3]], -1).reshape(-1, 3)])
    return points, triangles
