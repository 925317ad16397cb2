"""Pictures of a tool (pyvista, off screen): the mesh with its normals, and the tool in the bin."""

from __future__ import annotations

import meshio
import numpy as np

from dempipe.atomic import write_screenshot
from meshes.surface import place


def _pyvista():
    import pyvista as pv  # loads VTK: only the previews need it

    pv.OFF_SCREEN = True
    return pv


def _polydata(pv, points, triangles):
    faces = np.column_stack([np.full(len(triangles), 3), triangles]).ravel()
    return pv.PolyData(np.asarray(points, float), faces)


def _read(stl_path):
    with np.errstate(over="ignore"):
        mesh = meshio.read(stl_path)
    return mesh.points, mesh.cells_dict["triangle"]


def preview_tool(stl_path, out, *, title: str) -> None:
    """The paper's Fig. 2: the triangle mesh that defines the sweep surface, with its normals."""
    pv = _pyvista()
    surface = _polydata(pv, *_read(stl_path)).compute_normals(cell_normals=True, point_normals=False,
                                                              auto_orient_normals=False)
    centres = surface.cell_centers()
    centres["normals"] = surface.cell_data["Normals"]
    arrows = centres.glyph(orient="normals", scale=False, factor=0.02)
    plotter = pv.Plotter(off_screen=True, window_size=(1000, 750))
    plotter.add_mesh(surface, color="lightsteelblue", show_edges=True, edge_color="navy")
    plotter.add_mesh(arrows, color="crimson")
    plotter.add_text(title, font_size=10)
    plotter.add_axes()
    plotter.view_vector((1.0, -1.2, 0.8))
    plotter.reset_camera()
    write_screenshot(plotter, out)


def preview_in_bin(stl_path, out, *, bin_cfg: dict, depth: float, title: str) -> None:
    """The tool at working depth in the soil bin (soil as a translucent block), a third along."""
    bin_length, bin_width = bin_cfg["length_m"], bin_cfg["width_m"]
    bin_height, soil_depth = bin_cfg["height_m"], bin_cfg["soil_depth_m"]
    front_x = 0.3 * bin_length
    pv = _pyvista()
    points, triangles = _read(stl_path)
    placed = place(points, front_x=front_x, centre_y=bin_width / 2, bottom_z=soil_depth - depth)
    plotter = pv.Plotter(off_screen=True, window_size=(1100, 700))
    plotter.enable_depth_peeling()  # so the translucent soil hides what lies below its surface
    plotter.add_mesh(pv.Box(bounds=(0, bin_length, 0, bin_width, 0, bin_height)).outline(),
                     color="black")
    plotter.add_mesh(pv.Box(bounds=(0, bin_length, 0, bin_width, 0, soil_depth)),
                     color="sienna", opacity=0.15)
    plotter.add_mesh(_polydata(pv, placed, triangles), color="firebrick", show_edges=False)
    plotter.add_text(title, font_size=10)
    plotter.add_axes()
    plotter.camera_position = "iso"
    write_screenshot(plotter, out)
