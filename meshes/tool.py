"""Make a tool mesh (parametric sweep or CAD import), check it, measure it, write STL + JSON."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from dempipe.atomic import write_json
from dempipe.geometry import SweepGeometry
from meshes.checks import check_placement, check_surface, orient_outward
from meshes.measure import frontal_area, rake_angle_deg, working_width
from meshes.surface import (MeshError, gmsh_session, mesh_current_model, place, read_surface,
                            transform, write_stl)
from meshes.sweep import build_occ

MAX_TRIANGLES = 50000


def metadata_path(stl_path: str | Path) -> Path:
    return Path(stl_path).with_suffix(".json")


def _finish(points, triangles, out_stl, *, element_size, depth, blade_height, extra) -> dict:
    if len(triangles) > MAX_TRIANGLES:
        raise MeshError(f"{len(triangles)} triangles at element size {element_size:g} m: over the "
                        f"limit of {MAX_TRIANGLES}; use a larger element size")
    stats = check_surface(points, triangles)
    # Working depth is measured from the tool's lowest point.
    local = points - [0.0, 0.0, points[:, 2].min()]
    meta = {
        **extra,
        **stats,
        "element_size_m": element_size,
        "rake_deg_measured": rake_angle_deg(local, triangles, blade_height),
        "width_m": working_width(local),
        "depth_m": depth,
        "frontal_area_m2": frontal_area(local, triangles, below_z=depth),
        "height_m": float(np.ptp(local[:, 2])),
        "length_m": float(np.ptp(local[:, 0])),
    }
    write_stl(out_stl, points, triangles)
    write_json(metadata_path(out_stl), meta)
    return meta


def make_sweep(geometry: SweepGeometry, out_stl, *, element_size: float, depth: float) -> dict:
    """Build, mesh and measure the parametric sweep; write ``out_stl`` and its JSON."""
    geometry.check()
    with gmsh_session():
        build_occ(geometry)
        points, triangles = mesh_current_model(element_size)
    triangles = orient_outward(points, triangles)
    blade = geometry.trailing_height + 2 * geometry.thickness_m
    return _finish(points, triangles, out_stl, element_size=element_size, depth=depth,
                   blade_height=blade, extra={"source": "parametric sweep",
                                              "parameters": geometry.as_dict(),
                                              "rake_deg_requested": geometry.rake_deg})


def import_tool(cad_path, out_stl, *, element_size: float, depth: float, scale: float = 1.0,
                rotate_deg=(0.0, 0.0, 0.0), translate_m=(0.0, 0.0, 0.0),
                reorient: bool = False, blade_fraction: float = 0.25) -> dict:
    """Import a CAD or mesh file, transform it to metres, check, measure and write it."""
    points, triangles = read_surface(cad_path, element_size / scale)
    points = transform(points, scale=scale, rotate_deg=rotate_deg, translate_m=translate_m)
    if reorient:
        triangles = orient_outward(points, triangles)
    digest = hashlib.sha256(Path(cad_path).read_bytes()).hexdigest()
    height = float(np.ptp(points[:, 2])) if len(points) else 0.0
    return _finish(points, triangles, out_stl, element_size=element_size, depth=depth,
                   blade_height=blade_fraction * height,
                   extra={"source": f"import of {Path(cad_path).name}", "source_sha256": digest,
                          "scale": scale, "rotate_deg": list(rotate_deg),
                          "translate_m": list(translate_m), "reoriented": reorient})


def place_tool(stl_in, stl_out, *, bin_cfg: dict, soil_surface: float, depth: float,
               gap: float) -> dict:
    """Write the tool placed for a pass: centred across the bin, its front ``gap`` before the
    bin's near wall (x = 0), its lowest point ``depth`` below the soil surface."""
    points, triangles = read_surface(stl_in, element_size=1.0)
    placed = place(points, front_x=-gap, centre_y=bin_cfg["width_m"] / 2,
                   bottom_z=soil_surface - depth)
    check_placement(placed, bin_length=bin_cfg["length_m"], bin_width=bin_cfg["width_m"],
                    soil_surface=soil_surface, depth=depth, bin_height=bin_cfg["height_m"])
    placement = {"front_x_m": -gap, "length_m": float(np.ptp(placed[:, 0])),
                 "width_m": float(np.ptp(placed[:, 1])),
                 "bottom_z_m": soil_surface - depth, "soil_surface_m": soil_surface,
                 "depth_m": depth}
    write_stl(stl_out, placed, triangles)
    write_json(metadata_path(stl_out), placement)
    return placement
