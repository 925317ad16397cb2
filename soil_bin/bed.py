"""A bed of the soil bin: fill it, correct its density, measure it. The soil model is the
LIGGGHTS calibration's (``calibration/liggghts/material.json``)."""

from __future__ import annotations

from pathlib import Path

from dempipe.atomic import read_json, write_json
from dempipe.soil_model import read_soil_model
from dempipe.stage import render_input, run_input
from meshes.surface import grid_quad, write_stl
from soil_bin.contexts import corrected_density, densify_context, fill_context
from soil_bin.packing import tabulate_bed


def render_fill(material_path, out, *, seed: int, particles: dict, contact: dict, soil: dict,
                bin_cfg: dict, fill: dict) -> None:
    """The fill deck, and beside it the compaction plate's mesh (at z = 0; the deck lifts it)."""
    context = fill_context(seed, particles, contact, read_soil_model(material_path), soil,
                           bin_cfg, fill)
    corners = [(x, y, 0.0) for x, y in context["plate_corners"]]
    write_stl(Path(out).with_name(context["plate_file"]),
              *grid_quad(corners, context["plate_mesh_size"]))
    render_input("liggghts/fill.in.j2", context, out)


def render_densify(material_path, packing_path, out, *, particles: dict, contact: dict,
                   bin_cfg: dict, fill: dict, target_bulk_density: float) -> None:
    """The density-correction deck for a bed whose packing was measured in ``packing_path``."""
    measured = read_json(packing_path)["bulk_density_kg_m3"]
    density = corrected_density(particles["density_kg_m3"], measured, target_bulk_density)
    render_input("liggghts/densify.in.j2", densify_context(
        particles, contact, read_soil_model(material_path), bin_cfg, fill,
        solid_density=density), out)


def settle_bed(folder, *, material_path, seed: int, particles: dict, contact: dict, soil: dict,
               bin_cfg: dict, fill: dict, time_limit_s: float) -> dict:
    """Fill, measure, density-correct and measure again a bed in ``folder``, in one process.

    The workflow runs these four steps as separate jobs (workflows/soil_bin.smk); the tests
    and benchmarks, which want one bed, call this. Returns each step's record and packing."""
    folder = Path(folder)
    bed = dict(length=bin_cfg["length_m"], width=bin_cfg["width_m"],
               target_bulk_density=soil["bulk_density_kg_m3"],
               slice_height=particles["radius_min_m"])
    steps = {}
    for step in ("fill", "corrected"):
        out = folder / step
        if step == "fill":
            render_fill(material_path, out / "fill.in", seed=seed, particles=particles,
                        contact=contact, soil=soil, bin_cfg=bin_cfg, fill=fill)
            deck, inputs = out / "fill.in", {"plate_file": out / "plate.stl"}
        else:
            render_densify(material_path, folder / "fill" / "packing.json", out / "densify.in",
                           particles=particles, contact=contact, bin_cfg=bin_cfg, fill=fill,
                           target_bulk_density=soil["bulk_density_kg_m3"])
            deck, inputs = out / "densify.in", {"restart_in": folder / "fill" / "settled.restart"}
        record = run_input("liggghts", deck, outputs={"particles_file": out / "particles.txt",
                                                      "restart_file": out / "settled.restart"},
                           inputs=inputs, log_path=out / "run.log",
                           provenance_path=out / "provenance.json", seed=seed,
                           time_limit_s=time_limit_s)
        packing = tabulate_bed(out / "particles.txt", out / "packing.json",
                               out / "solid_fraction_profile.csv", **bed)
        steps[step] = {"folder": out, "record": record, "packing": packing}
    return steps


def write_soil_material(path, model: dict) -> None:
    """A material file holding only a LIGGGHTS soil, for beds made outside the calibration."""
    write_json(path, {"liggghts": model})
