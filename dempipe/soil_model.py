"""The LIGGGHTS soil model as deck numbers, shared by every LIGGGHTS input: the bin's fill,
density correction and passes, the LIGGGHTS shear box and the pull-off test.

Each function takes plain config sections and returns a flat dict of numbers and fixed file
names, which is also what the provenance record stores as the run's parameters.
"""

from __future__ import annotations

from dempipe import contact
from dempipe.atomic import read_json


def liggghts_seeds(seed: int, count: int) -> list[int]:
    """``count`` distinct primes above 10000 (LIGGGHTS insists on both), fixed by ``seed``."""
    primes, candidate = [], 10007 + 7919 * seed
    while len(primes) < count:
        if all(candidate % d for d in range(2, int(candidate**0.5) + 1)):
            primes.append(candidate)
        candidate += 2 if candidate % 2 else 1
    return primes


# the neighbour skin in smallest radii, of every deck but the passes (soil_bin.contexts)
SKIN_RADII = 0.2
# EPSD's rolling dashpot as a fraction of critical: Ai et al.'s (2011) value for the model
EPSD_ROLLING_DAMPING = 0.3


def soil_model_context(particles: dict, contact_cfg: dict, model: dict, timestep: float, *,
                       wall_friction: float, skin_radii: float = SKIN_RADII) -> dict:
    """Context of ``liggghts/soil_model.in.j2``, shared by the fill, the passes and the shear box.

    ``model`` is the LIGGGHTS soil (``liggghts_material``): friction, rolling model and
    friction, and the hysteresis model's plasticity depth and adhesion, from the calibration. Kn
    is the elastic stiffness and Ks the plastic one (dempipe/contact.py); the damping ratios are
    of Kn.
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
        "rolling_model": model["rolling_model"],
        "rolling_friction": model["rolling_friction"],
        **({"rolling_damping": EPSD_ROLLING_DAMPING} if model["rolling_model"] == "epsd" else {}),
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
        "skin": skin_radii * particles["radius_min_m"],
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


def liggghts_material(contact_cfg: dict, liggghts_soil: dict, micro: dict) -> dict:
    """The LIGGGHTS soil for calibrated micro-parameters: the coefficient stepped for phi
    (friction or rolling friction; the other is the config's), and the cohesion scale as a
    factor on what ``calibrate_c_with`` names: the plasticity depth (a saturated contact's
    pull-off is proportional to it) or the compaction stress (the harder the bed and its
    specimens are pressed, the more contacts reach that pull-off)."""
    scaled = liggghts_soil["calibrate_c_with"]

    def value(key: str) -> float:
        return micro["strength_scale"] * liggghts_soil[key] if key == scaled else liggghts_soil[key]

    return {
        "friction": micro.get("friction", liggghts_soil["friction"]),
        "plasticity_depth": value("plasticity_depth"),
        "adhesion_stiffness_ratio": liggghts_soil["adhesion_stiffness_ratio"],
        "compaction_stress_pa": value("compaction_stress_pa"),
        "cell_compaction": liggghts_soil["cell_compaction"],
        "cell_loading_axis": liggghts_soil["cell_loading_axis"],
        "rolling_model": liggghts_soil["rolling_model"],
        "rolling_friction": micro.get("rolling_friction", liggghts_soil.get(
            "rolling_friction", contact_cfg["rolling_resistance"])),
    }


def timestep(particles: dict, contact_cfg: dict, fill: dict) -> float:
    """The LIGGGHTS time step: the configured one, or the automatic one."""
    if "timestep_s" in fill:
        return fill["timestep_s"]
    return contact.liggghts_timestep(particles, contact_cfg, fill["timestep_safety"])


def settle_checks(fill: dict, dt: float) -> dict:
    """How a LIGGGHTS deck settles (``liggghts/settle.in.j2``): in checks every
    ``fill.check_interval_s`` until the kinetic energy is below its threshold, at most
    ``fill.max_settle_time_s``."""
    return {
        "ke_threshold": fill["settle_kinetic_energy_j"],
        "steps_per_check": max(1, round(fill["check_interval_s"] / dt)),
        "max_checks": max(1, round(fill["max_settle_time_s"] / fill["check_interval_s"])),
    }


def read_soil_model(material_path) -> dict:
    """The calibrated LIGGGHTS soil (``liggghts_material``) of a calibration's material file."""
    return read_json(material_path)["liggghts"]
