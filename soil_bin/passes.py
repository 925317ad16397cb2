"""A pass of the tool through a settled bed: place the tool at its depth, render the deck,
run LIGGGHTS on it."""

from __future__ import annotations

from dempipe.atomic import read_json
from dempipe.soil_model import read_soil_model
from dempipe.stage import prepare_and_run, render_input
from meshes.tool import metadata_path, place_tool
from soil_bin.contexts import pass_context


def place_for_pass(mesh_path, packing_path, out_stl, *, bin_cfg: dict, depth: float,
                   gap: float) -> dict:
    """The tool placed at ``depth`` below the settled bed's mass-equivalent surface (where
    the solid-fraction profile falls to half its core value: ``soil_bin.packing``)."""
    surface = read_json(packing_path)["surface_height_m"]
    return place_tool(mesh_path, out_stl, bin_cfg=bin_cfg, soil_surface=surface, depth=depth,
                      gap=gap)


def render_pass(material_path, placed_stl, out, *, particles: dict, contact: dict, bin_cfg: dict,
                fill: dict, passes: dict, speed: float, end_clearance: float) -> None:
    """The pass deck: the tool travels from its start until its front is ``end_clearance``
    short of the far wall."""
    placement = read_json(metadata_path(placed_stl))
    travel = bin_cfg["length_m"] - end_clearance - placement["front_x_m"]
    render_input("liggghts/pass.in.j2", pass_context(
        particles, contact, read_soil_model(material_path), bin_cfg, fill, speed=speed,
        front_start=placement["front_x_m"], travel=travel,
        output_interval_s=passes["output_interval_s"], vtk_interval_s=passes["vtk_interval_s"]), out)


def run_pass(files: dict, logs: dict, *, setup: dict, seed: int, time_limit_s: float,
             ranks: int = 1, launcher: str = "mpirun") -> dict:
    """One pass in one job: the tool placed and the deck rendered (both kept beside the run,
    to read and diff), then LIGGGHTS. ``files``: the paths of ``mesh``, ``packing`` (the bed's
    packing.json), ``material``, ``restart`` (the settled bed) in; ``stl`` (the placed tool),
    ``deck``, ``force``, ``snapshot``, ``contacts``, ``provenance`` out. ``logs``: ``prepare``
    and ``engine``. ``setup``: ``bin_cfg``, ``depth``, ``gap``, ``particles``, ``contact``,
    ``fill``, ``passes``, ``speed``, ``end_clearance`` (``dempipe.plan.Plan.pass_setup``)."""
    def prepare():
        place_for_pass(files["mesh"], files["packing"], files["stl"], bin_cfg=setup["bin_cfg"],
                       depth=setup["depth"], gap=setup["gap"])
        render_pass(files["material"], files["stl"], files["deck"],
                    **{key: setup[key] for key in ("particles", "contact", "bin_cfg", "fill",
                                                   "passes", "speed", "end_clearance")})

    return prepare_and_run(
        logs["prepare"], prepare, "liggghts", files["deck"],
        outputs={"force_file": files["force"], "snapshot_file": files["snapshot"],
                 "contacts_file": files["contacts"]},
        inputs={"restart_file": files["restart"], "tool_file": files["stl"]},
        log_path=logs["engine"], provenance_path=files["provenance"], seed=seed,
        time_limit_s=time_limit_s, ranks=ranks, launcher=launcher)
