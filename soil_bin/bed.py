"""A bed of the soil bin: fill it, correct its density, measure it. The soil model is the
LIGGGHTS calibration's (``calibration/liggghts/material.json``)."""

from __future__ import annotations

from pathlib import Path

from dempipe.atomic import read_json, write_json
from dempipe.soil_model import read_soil_model
from dempipe.stage import prepare_and_run, render_input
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


def _measure(files: dict, setup: dict) -> dict:
    return tabulate_bed(files["particles"], files["packing"], files["profile"],
                        length=setup["bin_cfg"]["length_m"], width=setup["bin_cfg"]["width_m"],
                        target_bulk_density=setup["soil"]["bulk_density_kg_m3"],
                        slice_height=setup["particles"]["radius_min_m"])


def _settle_step(files: dict, logs: dict, prepare, inputs: dict, *, setup: dict, seed: int,
                 time_limit_s: float, ranks: int, launcher: str) -> dict:
    """A bed step in one job: ``prepare()`` renders its deck, LIGGGHTS settles the bed, the
    packing is measured; what the fill and the correction share."""
    record = prepare_and_run(
        logs["prepare"], prepare, "liggghts", files["deck"],
        outputs={"particles_file": files["particles"], "restart_file": files["restart"]},
        inputs=inputs, log_path=logs["engine"], provenance_path=files["provenance"], seed=seed,
        time_limit_s=time_limit_s, ranks=ranks, launcher=launcher)
    return {"record": record, "packing": _measure(files, setup)}


def fill_bed(files: dict, logs: dict, *, setup: dict, seed: int, time_limit_s: float,
             ranks: int = 1, launcher: str = "mpirun") -> dict:
    """Fill, settle and compact a bed in one job: the deck and the plate rendered (kept),
    LIGGGHTS, then the packing measured. ``files``: ``material`` in; ``deck``, ``plate``,
    ``particles``, ``restart``, ``provenance``, ``packing``, ``profile`` out. ``logs``:
    ``prepare``, ``engine``. ``setup``: ``particles``, ``contact``, ``soil``, ``bin_cfg``,
    ``fill`` (``dempipe.plan.Plan.bed_setup``)."""
    return _settle_step(
        files, logs, lambda: render_fill(files["material"], files["deck"], seed=seed, **setup),
        {"plate_file": files["plate"]}, setup=setup, seed=seed, time_limit_s=time_limit_s,
        ranks=ranks, launcher=launcher)


def correct_bed(files: dict, logs: dict, *, setup: dict, seed: int, time_limit_s: float,
                ranks: int = 1, launcher: str = "mpirun") -> dict:
    """Correct a filled bed's solid density to the target bulk density in one job, then
    measure it again. ``files``: ``material``, ``fill_packing``, ``fill_restart`` in; ``deck``,
    ``particles``, ``restart``, ``provenance``, ``packing``, ``profile`` out."""
    def prepare():
        render_densify(files["material"], files["fill_packing"], files["deck"],
                       particles=setup["particles"], contact=setup["contact"],
                       bin_cfg=setup["bin_cfg"], fill=setup["fill"],
                       target_bulk_density=setup["soil"]["bulk_density_kg_m3"])

    return _settle_step(files, logs, prepare, {"restart_in": files["fill_restart"]}, setup=setup,
                        seed=seed, time_limit_s=time_limit_s, ranks=ranks, launcher=launcher)


# the leaves of a bed step's folder (the workflow's rules name the same)
STEP_FILES = {"particles": "particles.txt", "restart": "settled.restart",
              "provenance": "provenance.json", "packing": "packing.json",
              "profile": "solid_fraction_profile.csv"}


def settle_bed(folder, *, material_path, seed: int, particles: dict, contact: dict, soil: dict,
               bin_cfg: dict, fill: dict, time_limit_s: float) -> dict:
    """Fill and correct a bed in ``folder`` (``fill/``, ``corrected/``), in one process, for
    the tests and benchmarks that want one bed. Returns each step's folder, record, packing."""
    folder = Path(folder)
    setup = dict(particles=particles, contact=contact, soil=soil, bin_cfg=bin_cfg, fill=fill)
    filled, corrected = folder / "fill", folder / "corrected"

    def files(out: Path, **more) -> dict:
        return {"material": material_path, **{k: out / leaf for k, leaf in STEP_FILES.items()}, **more}

    steps = {}
    for step, out, run, extra in (
            ("fill", filled, fill_bed, {"deck": filled / "fill.in", "plate": filled / "plate.stl"}),
            ("corrected", corrected, correct_bed,
             {"deck": corrected / "densify.in", "fill_packing": filled / "packing.json",
              "fill_restart": filled / "settled.restart"})):
        result = run(files(out, **extra), {"prepare": out / "prepare.log", "engine": out / "run.log"},
                     setup=setup, seed=seed, time_limit_s=time_limit_s)
        steps[step] = {"folder": out, **result}
    return steps


def write_soil_material(path, model: dict) -> None:
    """A material file holding only a LIGGGHTS soil, for beds made outside the calibration."""
    write_json(path, {"liggghts": model})
