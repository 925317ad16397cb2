"""The numbers the soil bin's decks receive (``templates/liggghts/{fill,densify,pass}.in.j2``),
derived from a validated config and the calibrated LIGGGHTS soil."""

from __future__ import annotations

from dempipe import contact
from dempipe.soil_model import (SKIN_RADII, liggghts_seeds, settle_checks, soil_model_context,
                                timestep)

# LIGGGHTS rebuilds every neighbour list whenever a mesh node has moved half the skin, so the
# moving tool, not the soil, sets how often a pass rebuilds: with the soil model's 0.2 r_min,
# every 9.8 steps at 2 m/s and 5.5 at 4. Half a radius rebuilds 2.3-2.4 times less often; a
# paper-scale pass took 0.78-0.84 of the wall time (0.92 in `make bench`, on a busier
# machine), a whole radius more again at 4 m/s (longer lists in the pair loop; measured,
# docs/performance.md). The skin is the neighbour list's, not the contact model's.
PASS_SKIN_RADII = 0.5


def bin_context(particles: dict, contact_cfg: dict, model: dict, bin_cfg: dict,
                timestep: float, skin_radii: float = SKIN_RADII) -> dict:
    """The soil model with the tool's friction, and the bin's walls (``liggghts/bin.in.j2``)."""
    return {
        **soil_model_context(particles, contact_cfg, model, timestep,
                             wall_friction=contact_cfg["tool_friction"], skin_radii=skin_radii),
        "length": bin_cfg["length_m"],
        "width": bin_cfg["width_m"],
    }


def fill_context(seed: int, particles: dict, contact_cfg: dict, model: dict, soil: dict,
                 bin_cfg: dict, fill: dict) -> dict:
    """Context of ``liggghts/fill.in.j2``: random insertion into the bin, then settling."""
    radii = contact.radius_classes(particles["radius_min_m"], particles["radius_max_m"],
                                   particles["size_classes"])
    # Insert the solid volume a bed of the target bulk density would hold, as a loose cloud
    # in a column tall enough for it; the column may rise above the bin walls.
    target_fraction = min(soil["bulk_density_kg_m3"] / particles["density_kg_m3"], 0.64)
    column = bin_cfg["soil_depth_m"] * target_fraction / fill["insertion_volume_fraction"]
    r_max = particles["radius_max_m"]
    dt = timestep(particles, contact_cfg, fill)
    return {
        **bin_context(particles, contact_cfg, model, bin_cfg, dt),
        **_settling(fill, dt),
        # room for a tool pass: a tool up to half the bin long ahead of x = 0, up to 2 m above
        "box_xlo": -(0.5 * bin_cfg["length_m"] + 0.1),
        "box_xhi": bin_cfg["length_m"] + 0.1,
        "box_height": max(bin_cfg["height_m"] + 2.0, column + 2 * r_max),
        "insert_zlo": r_max,
        "insert_zhi": column + r_max,
        "class_radii": radii,
        "mass_fraction": 1.0 / len(radii),
        "density": particles["density_kg_m3"],
        "insertion_fraction": fill["insertion_volume_fraction"],
        "seeds": liggghts_seeds(seed, len(radii) + 2),
        **_compaction_plate(particles, model, bin_cfg, dt),
    }


PLATE_SPEED = 1.0  # m/s, the compaction plate's speed in contact
# The bed is compacted once the plate's force is this close to its target, the bed at rest:
# the triaxial cells' tolerance. At 0.1 the paper's eight plates stopped at 36.0-37.0 kPa of
# 40, still sinking 0.5 mm a check; at 0.02 its seed-1 bed reached 39.3 kPa in 20 s more
# (measured, docs/physics.md).
PLATE_TOLERANCE = 0.02


def _compaction_plate(particles: dict, model: dict, bin_cfg: dict, dt: float) -> dict:
    """The plate that compacts the bed (``liggghts/compact.in.j2``), a little inside the
    walls so it never touches them, with its triangles no longer than a small diameter."""
    gap, r_min = 0.25 * particles["radius_min_m"], particles["radius_min_m"]
    length, width = bin_cfg["length_m"], bin_cfg["width_m"]
    area = (length - 2 * gap) * (width - 2 * gap)
    stress = model["compaction_stress_pa"]
    return {
        "plate_file": "plate.stl",
        "plate_corners": [[gap, gap], [length - gap, gap], [length - gap, width - gap],
                          [gap, width - gap]],
        "plate_mesh_size": 2 * r_min,
        "plate_x": 0.5 * length,
        "plate_y": 0.5 * width,
        "plate_clearance": 0.5 * r_min,
        "plate_area": area,
        "plate_force": stress * area,
        "plate_target": -stress * area,
        "plate_tolerance": PLATE_TOLERANCE,
        "soil_depth": bin_cfg["soil_depth_m"],
        # well under the servo's limit of skin / (2 dt)
        "plate_max_speed": min(0.5, 0.02 * r_min / dt),
        # In contact the servo moves at ratio * r_min / dt (a tenth of it near the target):
        # PLATE_SPEED, slow beside a tool pass. A gain from the bed's stiffness, as for the
        # shear box's lid, drove the plate at tens of m/s and it chattered on the bed.
        "plate_ratio": PLATE_SPEED * dt / r_min,
    }


def _settling(fill: dict, dt: float) -> dict:
    """Context of ``liggghts/settle.in.j2``: settle in checks until the bed is at rest."""
    return {
        **settle_checks(fill, dt),
        "particles_file": "particles.txt",
        "restart_file": "settled.restart",
    }


def densify_context(particles: dict, contact_cfg: dict, model: dict, bin_cfg: dict,
                    fill: dict, *, solid_density: float) -> dict:
    """Context of ``liggghts/densify.in.j2``: the settled bed with a corrected solid density."""
    dt = timestep(particles, contact_cfg, fill)
    return {
        **bin_context(particles, contact_cfg, model, bin_cfg, dt),
        **_settling(fill, dt),
        "density": solid_density,
        "restart_in": "fill.restart",
    }


def corrected_density(solid_density: float, measured_bulk: float, target_bulk: float) -> float:
    """Solid density that gives the target bulk density at the measured packing fraction."""
    return solid_density * target_bulk / measured_bulk


def pass_context(particles: dict, contact_cfg: dict, model: dict, bin_cfg: dict, fill: dict, *,
                 speed: float, front_start: float, travel: float, output_interval_s: float,
                 vtk_interval_s: float) -> dict:
    """Context of ``liggghts/pass.in.j2``: the tool (already placed) moves ``travel`` metres."""
    dt = timestep(particles, contact_cfg, fill)
    steps = max(1, round(travel / speed / dt))
    # never coarser than asked: 1 kHz asked gives 1 kHz or finer
    output_every = max(1, int(output_interval_s / dt + 1e-9))
    return {
        **bin_context(particles, contact_cfg, model, bin_cfg, dt, skin_radii=PASS_SKIN_RADII),
        "speed": speed,
        "front_start": front_start,
        "steps": steps,
        "output_every": output_every,
        # thermo must be a multiple of check/timestep/gran's interval
        "thermo_every": output_every * max(1, steps // (output_every * 20)),
        "vtk_every": round(vtk_interval_s / dt) if vtk_interval_s > 0 else 0,
        "snapshot_every": max(1, steps // 2),
        "snapshot_file": "snapshot.txt",
        "contacts_file": "contacts.txt",
        "restart_file": "settled.restart",
        "tool_file": "tool.stl",
        "force_file": "force.txt",
    }

