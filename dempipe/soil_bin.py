"""Stages of the soil bin: correct the bed's density, place the tool, render a pass, read its draft."""

from __future__ import annotations

from analysis.draft import read_force_series, summarise_draft
from dempipe.atomic import read_json, write_json
from dempipe.contexts import corrected_density, densify_context, pass_context
from dempipe.stage import render_input
from meshes.tool import metadata_path, place_tool


def render_densify(packing_path, out, *, particles: dict, contact: dict, bin_cfg: dict,
                   fill: dict, target_bulk_density: float) -> None:
    """The density-correction deck for a bed whose packing was measured in ``packing_path``."""
    measured = read_json(packing_path)["bulk_density_kg_m3"]
    density = corrected_density(particles["density_kg_m3"], measured, target_bulk_density)
    render_input("liggghts/densify.in.j2", densify_context(particles, contact, bin_cfg, fill,
                                                           solid_density=density), out)


def place_for_pass(mesh_path, packing_path, out_stl, *, bin_cfg: dict, depth: float,
                   gap: float) -> dict:
    """The tool placed at ``depth`` below the settled bed's measured surface."""
    surface = read_json(packing_path)["bed_height_m"]
    return place_tool(mesh_path, out_stl, bin_cfg=bin_cfg, soil_surface=surface, depth=depth,
                      gap=gap)


def render_pass(placed_stl, out, *, particles: dict, contact: dict, bin_cfg: dict, fill: dict,
                passes: dict, speed: float, end_clearance: float) -> None:
    """The pass deck: the tool travels from its start until its front is ``end_clearance``
    short of the far wall."""
    placement = read_json(metadata_path(placed_stl))
    travel = bin_cfg["length_m"] - end_clearance - placement["front_x_m"]
    render_input("liggghts/pass.in.j2", pass_context(
        particles, contact, bin_cfg, fill, speed=speed, front_start=placement["front_x_m"],
        travel=travel, output_interval_s=passes["output_interval_s"],
        vtk_interval_s=passes["vtk_interval_s"]), out)


def write_pass_draft(force_path, placed_stl, out_json, *, condition: dict,
                     bin_length: float) -> dict:
    placement = read_json(metadata_path(placed_stl))
    summary = {**condition, **summarise_draft(read_force_series(force_path),
                                              tool_length=placement["length_m"],
                                              depth=condition["depth_m"], bin_length=bin_length)}
    write_json(out_json, summary)
    return summary
