"""Translate the paper's PFC3D contact parameters into what each engine takes.

PFC3D's linear model gives a normal and a shear stiffness per contact (N/m), a friction
coefficient, local (Cundall) damping on each ball and viscous dashpots at each contact as
fractions of critical damping. The engines parameterise the same physics differently:

* YADE's FrictMat and CohFrictMat take a Young's modulus per material and build
  kn = 2 E R1 R2 / (R1 + R2) for a contact; ``poisson`` there is the ratio ks / kn. One
  modulus cannot give one kn for every pair of a polydisperse packing, so E is chosen to give
  the PFC3D kn for a pair of mean-radius spheres (E = kn / r_mean); pairs of small spheres are
  softer, pairs of large ones stiffer, by up to the radius ratio.
* LIGGGHTS's hooke/stiffness model (the bin's walls and the tool) takes kn and kt directly,
  and a normal damping coefficient that it multiplies by the pair's effective mass
  (absolute_damping off): for a damping ratio zeta, gamma = 2 zeta sqrt(kn / m_eff),
  evaluated for a pair of mean-mass spheres.
* The soil itself is LIGGGHTS's hooke/hysteresis (Walton-Braun / Luding): a contact loads
  along a soft plastic spring k1, unloads and reloads along a stiffer elastic one k2 and
  holds tension along an adhesive branch -kc delta. PFC3D's Kn is the elastic stiffness
  (k2 at its limit, k2max) and Ks the plastic one, which hooke/hysteresis also uses
  tangentially (kt = k1), so coefficientMaxElasticStiffness = Kn / Ks. k1 comes from a
  Young's modulus through Hertz-like scaling at a characteristic velocity; the modulus is
  chosen to give Ks for a pair of mean spheres. See ``hysteresis_pull_off`` for the tension.
"""

from __future__ import annotations

import math

import numpy as np


def scaled_spheres(particles: dict, contact_cfg: dict, fill: dict) -> tuple[dict, dict, dict]:
    """The bin's spheres at ``particles["radius_scale"]`` = s, which then reads 1.

    Radii times s and both stiffnesses times s keep k / r, so the contacts' stiffness per
    unit area and the bulk stiffness stay; the hysteresis model's plastic range is a fraction
    of 2 R*, so a contact's pull-off force goes as k R* ~ s^2, like the area it stands for:
    its cohesion (a stress) stays, and so does friction. Mass goes as s^3 and the contact
    duration sqrt(m / k) as s, so a fixed time step is scaled by s (the automatic one follows).
    """
    s = particles.get("radius_scale", 1.0)
    particles = {**particles, "radius_min_m": s * particles["radius_min_m"],
                 "radius_max_m": s * particles["radius_max_m"], "radius_scale": 1.0}
    contact_cfg = {**contact_cfg, "normal_stiffness_n_m": s * contact_cfg["normal_stiffness_n_m"],
                   "shear_stiffness_n_m": s * contact_cfg["shear_stiffness_n_m"]}
    if "timestep_s" in fill:
        fill = {**fill, "timestep_s": s * fill["timestep_s"]}
    return particles, contact_cfg, fill


def radius_classes(radius_min: float, radius_max: float, classes: int) -> list[float]:
    """Radii of the discrete size classes, evenly spaced from the smallest to the largest."""
    if classes == 1:
        return [0.5 * (radius_min + radius_max)]
    return [float(r) for r in np.linspace(radius_min, radius_max, classes)]


def mean_radius(radius_min: float, radius_max: float, classes: int) -> float:
    return float(np.mean(radius_classes(radius_min, radius_max, classes)))


def sphere_mass(radius: float, density: float) -> float:
    return density * 4.0 / 3.0 * math.pi * radius**3


def yade_young_modulus(normal_stiffness: float, r_mean: float) -> float:
    """E such that 2 E R1 R2 / (R1 + R2) equals ``normal_stiffness`` for R1 = R2 = r_mean."""
    return normal_stiffness / r_mean


def yade_poisson(normal_stiffness: float, shear_stiffness: float) -> float:
    """YADE's ``poisson`` on FrictMat is the ks / kn ratio, not Poisson's ratio."""
    return shear_stiffness / normal_stiffness


def liggghts_damping(damping_ratio: float, stiffness: float, mass: float) -> float:
    """Mass-scaled dashpot coefficient (1/s) of a pair of spheres of ``mass`` each."""
    effective_mass = mass / 2.0
    return 2.0 * damping_ratio * math.sqrt(stiffness / effective_mass)


def rayleigh_time(radius: float, density: float, young: float, poisson: float) -> float:
    """Rayleigh-wave crossing time of a sphere: pi R sqrt(rho/G) / (0.1631 nu + 0.8766)."""
    shear_modulus = young / (2.0 * (1.0 + poisson))
    return math.pi * radius * math.sqrt(density / shear_modulus) / (0.1631 * poisson + 0.8766)


def linear_contact_time(stiffness: float, mass: float) -> float:
    """Duration of an undamped linear contact of two spheres of ``mass``: pi sqrt(m_eff / k)."""
    return math.pi * math.sqrt(mass / 2.0 / stiffness)


def liggghts_timestep(particles: dict, contact_cfg: dict, safety: float) -> float:
    """``safety`` times the shorter of the Rayleigh time and the linear contact duration,
    both for the smallest spheres (the criteria check/timestep/gran reports against)."""
    r_min, density = particles["radius_min_m"], particles["density_kg_m3"]
    r_mean = mean_radius(r_min, particles["radius_max_m"], particles["size_classes"])
    young = yade_young_modulus(contact_cfg["normal_stiffness_n_m"], r_mean)
    return safety * min(rayleigh_time(r_min, density, young, 0.3),
                        linear_contact_time(contact_cfg["normal_stiffness_n_m"],
                                            sphere_mass(r_min, density)))


def yade_bond(strength_pa: float, radius_multiplier: float) -> float:
    """YADE cohesion (Pa) giving the same bond force limit as a PFC3D parallel bond.

    PFC3D: a bond of radius lambda * Rmin fails at strength * pi (lambda Rmin)^2 (its moment
    part ignored). YADE: CohFrictPhys gets normalAdhesion = normalCohesion * Rmin^2, with no pi,
    so normalCohesion = pi * lambda^2 * strength; likewise for shear.
    """
    return math.pi * radius_multiplier**2 * strength_pa


def bond_stiffness_fraction(bond_stiffness_pa_m: float, radius_multiplier: float,
                            radius: float, contact_stiffness: float) -> float:
    """A parallel bond's own spring (pb_k * bond area) over the contact spring it parallels.

    YADE's CohFrictPhys keeps the contact stiffness for bonded contacts and adds none, so this
    is the relative stiffness the YADE model leaves out.
    """
    return bond_stiffness_pa_m * math.pi * (radius_multiplier * radius) ** 2 / contact_stiffness


def class_counts(radii: list[float], total: int) -> list[int]:
    """Number of spheres per size class for equal mass fractions, summing to ``total``."""
    weights = [r**-3 for r in radii]
    raw = [total * w / sum(weights) for w in weights]
    counts = [max(1, int(x)) for x in raw]
    # hand the remainder to the classes that lost most in rounding down
    for i in sorted(range(len(raw)), key=lambda i: counts[i] - raw[i])[: total - sum(counts)]:
        counts[i] += 1
    return counts


# hooke/hysteresis derives k1 from a modulus at this impact speed (m/s); fixed, documented
CHARACTERISTIC_VELOCITY = 1.0
# Poisson's ratio behind the modulus (LIGGGHTS needs one; it only rescales the modulus)
POISSON = 0.3


def pair_mass(r1: float, r2: float, density: float) -> float:
    m1, m2 = sphere_mass(r1, density), sphere_mass(r2, density)
    return m1 * m2 / (m1 + m2)


def hooke_stiffness(young: float, r1: float, r2: float, density: float,
                    velocity: float = CHARACTERISTIC_VELOCITY, poisson: float = POISSON) -> float:
    """LIGGGHTS's hooke kn for a sphere pair: 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5)."""
    y_eff = young / (2.0 * (1.0 - poisson**2))
    root_r = math.sqrt(r1 * r2 / (r1 + r2))
    m_eff = pair_mass(r1, r2, density)
    return 16.0 / 15.0 * root_r * y_eff * (15.0 * m_eff * velocity**2 / (16.0 * root_r * y_eff)) ** 0.2


def young_for_hooke_stiffness(stiffness: float, radius: float, density: float,
                              velocity: float = CHARACTERISTIC_VELOCITY,
                              poisson: float = POISSON) -> float:
    """The modulus for which ``hooke_stiffness`` of two spheres of ``radius`` is ``stiffness``
    (the formula inverted: kn = (16/15)^(4/5) (sqrt(R*) Y*)^(4/5) (m* V^2)^(1/5))."""
    root_r = math.sqrt(radius / 2.0)
    m_eff = sphere_mass(radius, density) / 2.0
    y_eff = (stiffness / ((16.0 / 15.0) ** 0.8 * (m_eff * velocity**2) ** 0.2)) ** 1.25 / root_r
    return y_eff * 2.0 * (1.0 - poisson**2)


def restitution(damping_ratio: float) -> float:
    """Coefficient of restitution of a linear dashpot at ``damping_ratio`` of critical."""
    return math.exp(-math.pi * damping_ratio / math.sqrt(1.0 - damping_ratio**2))


def hysteresis_limit_overlap(stiffness_ratio: float, plasticity_depth: float, reff: float) -> float:
    """Overlap past which a hooke/hysteresis contact is elastic (k2 = k2max): the contact's
    plastic range, k2max / (k2max - k1) * phiF * 2 R*."""
    return stiffness_ratio / (stiffness_ratio - 1.0) * plasticity_depth * 2.0 * reff


def hysteresis_pull_off(plastic_stiffness: float, stiffness_ratio: float, adhesion_ratio: float,
                        plasticity_depth: float, reff: float, max_overlap: float) -> float:
    """Largest tension (N, positive) a hooke/hysteresis contact holds once loaded to ``max_overlap``.

    k1 = ``plastic_stiffness``, k2max = ratio * k1, kc = ``adhesion_ratio`` * k1 (LIGGGHTS's
    coefficientAdhesionStiffness). Below the limit overlap the unloading stiffness is
    k2 = k1 + (k2max - k1) delta_max / delta_lim and the branch meets -kc delta at a tension
    kc (k2 - k1) delta_max / (k2 + kc); past it the contact is elastic and the tension stays at
    kc k2max / (k2max + kc) * phiF * 2 R*, whatever the load was. Read from LIGGGHTS-PUBLIC
    3.8's normal_model_hooke_hysteresis.h; the two-sphere engine test checks it.
    """
    k1 = plastic_stiffness
    k2max, kc = stiffness_ratio * k1, adhesion_ratio * k1
    limit = hysteresis_limit_overlap(stiffness_ratio, plasticity_depth, reff)
    if max_overlap >= limit:
        return kc * k2max / (k2max + kc) * plasticity_depth * 2.0 * reff
    k2 = k1 + (k2max - k1) * max_overlap / limit
    return kc * (k2 - k1) * max_overlap / (k2 + kc)
