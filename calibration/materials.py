"""The YADE materials and specimens of the virtual tests, and where a calibration starts."""

from __future__ import annotations

from calibration.loop import INITIAL_PHI_SLOPE
from dempipe import contact
from dempipe.atomic import read_json


# the coefficients a calibration can step for phi and the cohesion factor: the
# micro-parameters an iteration records
MICRO_KEYS = (*INITIAL_PHI_SLOPE, "strength_scale")


def initial_micro(section: dict, phi_parameter: str = "friction") -> dict:
    """The micro-parameters of a config section as it stands: the coefficient stepped for phi
    (``contact``'s friction, Table 3, for YADE; ``liggghts_soil``'s friction or rolling
    friction for LIGGGHTS) at strength factor 1."""
    return {phi_parameter: section[phi_parameter], "strength_scale": 1.0}


def start_micro(config: dict, engine: str) -> dict:
    """Where an engine's calibration loop starts: ``calibration.start`` for YADE when given,
    else the engine's config section as it stands."""
    if engine == "yade":
        start = config["calibration"].get("start")
        return dict(start) if start else initial_micro(config["contact"])
    soil = config["liggghts_soil"]
    return initial_micro(soil, soil["calibrate_phi_with"])


def micro_of(record: dict) -> dict:
    """The micro-parameters in an iteration's record (its micro.json or fit.json)."""
    return {key: record[key] for key in MICRO_KEYS if key in record}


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


def specimen(seed: int, particles: dict, count: int) -> dict:
    """A YADE specimen's seed, size classes and spheres per class (equal mass fractions)."""
    radii = contact.radius_classes(particles["radius_min_m"], particles["radius_max_m"],
                                   particles["size_classes"])
    return {"seed": seed, "class_radii": radii, "class_counts": contact.class_counts(radii, count)}


def read_micro(path) -> dict:
    """The micro-parameters of an iteration's micro.json or of a calibration's material.json."""
    record = read_json(path)
    return record.get("micro", record)
