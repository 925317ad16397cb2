"""The numbers each template receives, derived from a validated config.

One function per template; each takes plain config sections and returns a flat dict of
numbers and fixed file names, which is also what the provenance record stores as the run's
parameters.
"""

from __future__ import annotations

import math

from dempipe import contact


def liggghts_seeds(seed: int, count: int) -> list[int]:
    """``count`` distinct primes above 10000 (LIGGGHTS insists on both), fixed by ``seed``."""
    primes, candidate = [], 10007 + 7919 * seed
    while len(primes) < count:
        if all(candidate % d for d in range(2, int(candidate**0.5) + 1)):
            primes.append(candidate)
        candidate += 2 if candidate % 2 else 1
    return primes


def soil_model_context(particles: dict, contact_cfg: dict, model: dict, timestep: float, *,
                       wall_friction: float) -> dict:
    """Context of ``liggghts/soil_model.in.j2``, shared by the fill, the passes and the shear box.

    ``model`` is the LIGGGHTS soil (``liggghts_material``): friction, rolling friction and the
    hysteresis model's plasticity depth and adhesion, from the calibration. Kn is the elastic
    stiffness and Ks the plastic one (dempipe/contact.py); the damping ratios are of Kn.
    """
    r_mean = contact.mean_radius(particles["radius_min_m"], particles["radius_max_m"],
                                 particles["size_classes"])
    mass = contact.sphere_mass(r_mean, particles["density_kg_m3"])
    kn, ks = contact_cfg["normal_stiffness_n_m"], contact_cfg["shear_stiffness_n_m"]
    ratio = kn / ks
    return {
        "kn": kn,
        "kt": ks,
        "gamman": contact.liggghts_damping(contact_cfg["viscous_damping_normal"], kn, mass),
        "gammat": contact.liggghts_damping(contact_cfg["viscous_damping_shear"], ks, mass),
        "friction": model["friction"],
        "rolling_friction": model["rolling_friction"],
        "wall_friction": wall_friction,
        "young": contact.young_for_hooke_stiffness(ks, r_mean, particles["density_kg_m3"]),
        "poisson": contact.POISSON,
        "characteristic_velocity": contact.CHARACTERISTIC_VELOCITY,
        # hooke/hysteresis damps relative to k1 = Ks: the same dashpot is zeta of Kn
        "restitution": contact.restitution(contact_cfg["viscous_damping_normal"] * ratio**0.5),
        "stiffness_ratio": ratio,
        "adhesion_coefficient": model["adhesion_stiffness_ratio"] * ratio,
        "plasticity_depth": model["plasticity_depth"],
        "timestep": timestep,
        "skin": 0.2 * particles["radius_min_m"],
    }


def pull_off_context(particles: dict, contact_cfg: dict, model: dict, *, radius: float,
                     max_overlap: float) -> dict:
    """Context of ``liggghts/pull_off.in.j2``: two spheres of ``radius`` pressed to
    ``max_overlap`` and pulled apart, slowly enough (1 mm/s, then 0.2 mm/s) for the dashpot to
    add under a thousandth of the contact force."""
    dt = contact.liggghts_timestep(particles, contact_cfg, 0.1)
    gap = 0.1 * max_overlap
    press_speed, pull_speed = 1e-3, 2e-4
    return {
        **soil_model_context(particles, contact_cfg, model, dt, wall_friction=0.0),
        "box_lo": -4 * radius, "box_hi": 6 * radius,
        "diameter": 2 * radius,
        "density": particles["density_kg_m3"],
        "start_distance": 2 * radius + gap,
        "press_speed": press_speed,
        "pull_speed": pull_speed,
        "press_steps": round((max_overlap + gap) / press_speed / dt),
        "pull_steps": round((max_overlap + 2 * gap) / pull_speed / dt),
        "force_file": "force.txt",
    }


def bin_context(particles: dict, contact_cfg: dict, model: dict, bin_cfg: dict,
                timestep: float) -> dict:
    """The soil model with the tool's friction, and the bin's walls (``liggghts/bin.in.j2``)."""
    return {
        **soil_model_context(particles, contact_cfg, model, timestep,
                             wall_friction=contact_cfg["tool_friction"]),
        "length": bin_cfg["length_m"],
        "width": bin_cfg["width_m"],
    }


def liggghts_material(contact_cfg: dict, liggghts_soil: dict, micro: dict) -> dict:
    """The LIGGGHTS soil for calibrated micro-parameters: the friction, and the cohesion scale
    as a factor on the plasticity depth (a saturated contact's pull-off is proportional to it)."""
    return {
        "friction": micro["friction"],
        "plasticity_depth": micro["strength_scale"] * liggghts_soil["plasticity_depth"],
        "adhesion_stiffness_ratio": liggghts_soil["adhesion_stiffness_ratio"],
        "compaction_stress_pa": liggghts_soil["compaction_stress_pa"],
        "rolling_friction": contact_cfg["rolling_resistance"],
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
        "radii": radii,
        "mass_fraction": 1.0 / len(radii),
        "density": particles["density_kg_m3"],
        "insertion_fraction": fill["insertion_volume_fraction"],
        "seeds": liggghts_seeds(seed, len(radii) + 2),
        **_compaction_plate(particles, model, bin_cfg, dt),
    }


PLATE_SPEED = 1.0  # m/s, the compaction plate's speed in contact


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
        # well under the servo's limit of skin / (2 dt)
        "plate_max_speed": min(0.5, 0.02 * r_min / dt),
        # In contact the servo moves at ratio * r_min / dt (a tenth of it near the target):
        # PLATE_SPEED, slow beside a tool pass. A gain from the bed's stiffness, as for the
        # shear box's lid, drove the plate at tens of m/s and it chattered on the bed.
        "plate_ratio": PLATE_SPEED * dt / r_min,
    }


def timestep(particles: dict, contact_cfg: dict, fill: dict) -> float:
    """The LIGGGHTS time step: the configured one, or the automatic one."""
    if "timestep_s" in fill:
        return fill["timestep_s"]
    return contact.liggghts_timestep(particles, contact_cfg, fill["timestep_safety"])


def _settling(fill: dict, dt: float) -> dict:
    """Context of ``liggghts/settle.in.j2``: settle in checks until the bed is at rest."""
    return {
        "ke_threshold": fill["settle_kinetic_energy_j"],
        "steps_per_check": max(1, round(fill["check_interval_s"] / dt)),
        "max_checks": max(1, round(fill["max_settle_time_s"] / fill["check_interval_s"])),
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
        **bin_context(particles, contact_cfg, model, bin_cfg, dt),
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


def initial_micro(section: dict) -> dict:
    """The micro-parameters a calibration starts from: the friction of its config section
    (``contact``, Table 3, for YADE; ``liggghts_soil`` for LIGGGHTS) at strength factor 1."""
    return {"friction": section["friction"], "strength_scale": 1.0}


def yade_material(particles: dict, contact_cfg: dict, bond: dict, micro: dict) -> dict:
    """CohFrictMat parameters for the PFC3D-style config and the calibrated micro-parameters."""
    r_mean = contact.mean_radius(particles["radius_min_m"], particles["radius_max_m"],
                                 particles["size_classes"])
    kn, ks = contact_cfg["normal_stiffness_n_m"], contact_cfg["shear_stiffness_n_m"]
    scale, lam = micro["strength_scale"], bond["radius_multiplier"]
    return {
        "young": contact.yade_young_modulus(kn, r_mean),
        "poisson": contact.yade_poisson(kn, ks),
        "normal_stiffness": kn,
        "friction": micro["friction"],
        "rolling_resistance": contact_cfg["rolling_resistance"],
        "rolling_stiffness": contact_cfg["rolling_stiffness_ratio"],
        "local_damping": contact_cfg["local_damping"],
        "normal_cohesion": contact.yade_bond(scale * bond["normal_strength_pa"], lam),
        "shear_cohesion": contact.yade_bond(scale * bond["shear_strength_pa"], lam),
        "bond_normal_stiffness_fraction": contact.bond_stiffness_fraction(
            bond["normal_stiffness_pa_m"], lam, particles["radius_min_m"], kn),
        "density": particles["density_kg_m3"],
    }


def _specimen(seed: int, particles: dict, count: int) -> dict:
    """A YADE specimen's seed, size classes and spheres per class (equal mass fractions)."""
    radii = contact.radius_classes(particles["radius_min_m"], particles["radius_max_m"],
                                   particles["size_classes"])
    return {"seed": seed, "class_radii": radii, "class_counts": contact.class_counts(radii, count)}


def triaxial_context(seed: int, particles: dict, material: dict, triaxial: dict,
                     confining_pressure_pa: float) -> dict:
    """Context of ``yade/triaxial.py.j2``: consolidation at sigma3, bonding, axial loading."""
    return {
        **material,
        **_specimen(seed, particles, triaxial["specimen_particles"]),
        "sigma3": confining_pressure_pa,
        "strain_rate": triaxial["strain_rate_1_s"],
        "max_strain": triaxial["max_axial_strain"],
        "timestep_safety": triaxial["timestep_safety"],
        "consolidation_friction": triaxial["consolidation_friction"],
        "record_every": 200,
        "max_consolidation_steps": 400000,
        "curve_file": "curve.csv",
        "spheres_file": "spheres.csv",
        "bonds_file": "bonds.csv",
    }


def shear_box_context(seed: int, particles: dict, material: dict, shear_box: dict,
                      triaxial: dict, normal_stress_pa: float) -> dict:
    """Context of ``yade/shear_box.py.j2``; specimen preparation follows the triaxial test's."""
    return {
        **material,
        **_specimen(seed, particles, shear_box["specimen_particles"]),
        **shear_box_geometry(particles, shear_box["specimen_particles"]),
        "normal_stress": normal_stress_pa,
        "shear_velocity": shear_box["shear_velocity_m_s"],
        "max_displacement_fraction": shear_box["max_shear_displacement"],
        "consolidation_friction": triaxial["consolidation_friction"],
        "timestep_safety": triaxial["timestep_safety"],
        "record_every": 200,
        "max_consolidation_steps": 400000,
        "curve_file": "shear.csv",
    }


def shear_box_geometry(particles: dict, count: int) -> dict:
    """The shear box both engines use: its side holds the consolidated specimen (about 0.58
    solid) 0.6 sides high; the shear plane is at half that height. The loose cloud it starts
    from fills a quarter of its column."""
    radii = contact.radius_classes(particles["radius_min_m"], particles["radius_max_m"],
                                   particles["size_classes"])
    solid = sum(n * 4.0 / 3.0 * math.pi * r**3
                for r, n in zip(radii, contact.class_counts(radii, count)))
    side = (solid / (0.58 * 0.6)) ** (1.0 / 3.0)
    return {"side": side, "plane": 0.3 * side, "cloud_height": solid / (0.25 * side**2)}


def _servo_ratio(normal_stress: float, particles: dict, stiffness: float, dt: float) -> float:
    """LIGGGHTS's servo ratio for a 0.002 s response (see liggghts_shear_box_context)."""
    # force / stiffness = sigma * side^2 / (k * side^2 / d_max^2), independent of the side
    compliance = normal_stress * (2 * particles["radius_max_m"]) ** 2 / stiffness
    # Not slower than 0.1 m/s: a lid set down from the compaction stress to 1 kPa crept at
    # under a mm/s onto the rebounded specimen and did not reach its stress in 2 s.
    fast_speed = max(10.0 * compliance / 0.002, 0.1)
    return fast_speed * dt / particles["radius_min_m"]


COLUMN_STAND_TIME_S = 0.5  # twice the free-fall time over a quick specimen's height


def liggghts_shear_box_context(seed: int, particles: dict, contact_cfg: dict, model: dict,
                               shear_box: dict, fill: dict, normal_stress_pa: float) -> dict:
    """Context of ``liggghts/shear_box.in.j2`` (box meshes: calibration.shear_box.box_meshes)."""
    dt = timestep(particles, contact_cfg, fill)
    box = shear_box_geometry(particles, shear_box["specimen_particles"])
    side, r_max = box["side"], particles["radius_max_m"]
    travel = shear_box["max_shear_displacement"] * side
    shear_steps = max(1, round(travel / shear_box["shear_velocity_m_s"] / dt))
    radii = contact.radius_classes(particles["radius_min_m"], r_max, particles["size_classes"])
    lid_z = box["cloud_height"] + 1.01 * r_max
    return {
        **soil_model_context(particles, contact_cfg, model, dt, wall_friction=0.0),
        **box,
        "box_xlo": -0.1 * side, "box_xhi": (1.2 + shear_box["max_shear_displacement"]) * side,
        "box_ylo": -0.1 * side, "box_yhi": 1.1 * side,
        "box_zlo": -0.1 * side, "box_zhi": lid_z + 0.2 * side,
        "frame_top": lid_z + 0.1 * side,
        "lid_x": 0.5 * side, "lid_y": 0.5 * side, "lid_z": lid_z,
        "lid_x_span": (-0.05 * side, (1.05 + shear_box["max_shear_displacement"]) * side),
        "normal_force": normal_stress_pa * side**2,
        "lid_target": -normal_stress_pa * side**2,
        # a test above the compaction stress compacts the specimen itself
        "compact": int(model["compaction_stress_pa"] > normal_stress_pa),
        "compaction_force": model["compaction_stress_pa"] * side**2,
        "compaction_target": -model["compaction_stress_pa"] * side**2,
        # The servo: the lid may cross the box side in a second before it touches; in contact
        # its speed near the target, a tenth of ratio * r_min / dt per unit relative error,
        # closes the error in about 0.002 s on a bed as stiff as one contact per particle under
        # the lid (stiffness kn * (side / d_max)^2), many contact durations.
        "lid_max_speed": side,
        "lid_ratio": _servo_ratio(normal_stress_pa, particles, contact_cfg["normal_stiffness_n_m"], dt),
        # compaction loads the contacts along their plastic (Ks) branch
        "compaction_ratio": _servo_ratio(model["compaction_stress_pa"], particles,
                                         contact_cfg["shear_stiffness_n_m"], dt),
        "class_radii": radii,
        "mass_fraction": 1.0 / len(radii),
        "density": particles["density_kg_m3"],
        "particles": shear_box["specimen_particles"],
        "seeds": liggghts_seeds(seed, len(radii) + 2),
        "cloud_lo": 1e-3 * side,
        "cloud_hi_xy": side * (1 - 1e-3),
        "cloud_hi_z": box["cloud_height"],
        "deposition_steps": round(2 * math.sqrt(2 * box["cloud_height"] / 9.81) / dt),
        "ke_threshold": fill["settle_kinetic_energy_j"],
        "steps_per_check": max(1, round(fill["check_interval_s"] / dt)),
        "max_checks": max(1, round(fill["max_settle_time_s"] / fill["check_interval_s"])),
        "shear_velocity": shear_box["shear_velocity_m_s"],
        "shear_steps": shear_steps,
        # the unconfined column (liggghts/column.in.j2) stands this long under gravity
        "stand_steps": round(COLUMN_STAND_TIME_S / dt),
        "record_every": max(1, shear_steps // 200),
        "mesh_size": 2 * particles["radius_min_m"],
        "lower_file": "lower.stl",
        "upper_file": "upper.stl",
        "lid_file": "lid.stl",
        "curve_file": "shear.txt",
    }
