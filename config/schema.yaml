# JSON schema (draft 2020-12, written as YAML) for every workflow config.
# SI units throughout; the unit is the key's suffix (_m, _pa, _kg_m3, _s, _n_m, _1_s, _j) and
# a key without a suffix is dimensionless. Every number has bounds, every object is closed
# (no unknown keys) and every key is required unless it has a default.
# Strings appear only as names from a fixed vocabulary (enum): no free text reaches a template.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: DEM tillage workflow configuration
type: object
additionalProperties: false
required: [seed, particles, contact, soil, bin, fill, triaxial, engines]
properties:
  seed:
    description: Master random seed; every engine seed is derived from it.
    type: integer
    minimum: 1
    maximum: 1000000

  particles:
    description: Sphere size distribution and solid density, shared by YADE and LIGGGHTS.
    type: object
    additionalProperties: false
    required: [radius_min_m, radius_max_m, size_classes, density_kg_m3]
    properties:
      radius_min_m: {type: number, minimum: 1.0e-4, maximum: 0.5, description: Smallest sphere radius.}
      radius_max_m: {type: number, minimum: 1.0e-4, maximum: 0.5, description: Largest sphere radius.}
      size_classes:
        description: Number of discrete radii between min and max (equal mass fractions).
        type: integer
        minimum: 1
        maximum: 10
      density_kg_m3:
        description: Solid density of one sphere (not the bulk density of the bed).
        type: number
        minimum: 500
        maximum: 20000

  contact:
    description: >-
      Linear contact parameters in PFC3D terms (the paper's Table 3). The engines' inputs are
      derived from these by dempipe.contact.
    type: object
    additionalProperties: false
    required: [normal_stiffness_n_m, shear_stiffness_n_m, friction, local_damping,
               viscous_damping_normal, viscous_damping_shear, tool_friction]
    properties:
      normal_stiffness_n_m: {type: number, minimum: 1.0e+2, maximum: 1.0e+10, description: Kn.}
      shear_stiffness_n_m: {type: number, minimum: 1.0e+0, maximum: 1.0e+10, description: Ks.}
      friction: {type: number, minimum: 0, maximum: 2, description: Particle-particle friction coefficient mu.}
      local_damping:
        description: PFC3D local (Cundall) damping coefficient; YADE's NewtonIntegrator damping.
        type: number
        minimum: 0
        maximum: 0.9
      viscous_damping_normal: {type: number, minimum: 0, maximum: 0.99, description: Normal critical-damping ratio.}
      viscous_damping_shear: {type: number, minimum: 0, maximum: 0.99, description: Shear critical-damping ratio.}
      tool_friction: {type: number, minimum: 0, maximum: 2, description: Particle-tool friction coefficient.}

  soil:
    description: Target properties of the soil the packing represents.
    type: object
    additionalProperties: false
    required: [bulk_density_kg_m3]
    properties:
      bulk_density_kg_m3: {type: number, minimum: 500, maximum: 3000, description: Target bulk density of the settled bed.}

  bin:
    description: The soil bin; origin at a bottom corner, x along travel, z up.
    type: object
    additionalProperties: false
    required: [length_m, width_m, height_m, soil_depth_m]
    properties:
      length_m: {type: number, minimum: 0.05, maximum: 50}
      width_m: {type: number, minimum: 0.05, maximum: 20}
      height_m: {type: number, minimum: 0.05, maximum: 10, description: Height of the bin walls.}
      soil_depth_m: {type: number, minimum: 0.02, maximum: 10, description: Depth of soil to settle in the bin.}

  fill:
    description: Filling the bin by random insertion and settling under gravity (LIGGGHTS).
    type: object
    additionalProperties: false
    required: [timestep_s, insertion_volume_fraction, settle_kinetic_energy_j, max_settle_time_s,
               check_interval_s]
    properties:
      timestep_s: {type: number, minimum: 1.0e-8, maximum: 1.0e-2, description: Fixed time step (paper 4e-5 s).}
      insertion_volume_fraction:
        description: Solid fraction of the loose random cloud inserted before settling.
        type: number
        minimum: 0.05
        maximum: 0.45
      settle_kinetic_energy_j:
        description: Settling ends when the kinetic energy per particle falls below this.
        type: number
        exclusiveMinimum: 0
        maximum: 1.0
      max_settle_time_s: {type: number, minimum: 0.01, maximum: 100, description: Simulated time limit for settling.}
      check_interval_s: {type: number, minimum: 1.0e-4, maximum: 10, description: Simulated time between settling checks.}

  triaxial:
    description: Virtual triaxial compression in YADE.
    type: object
    additionalProperties: false
    required: [specimen_particles, confining_pressures_pa, strain_rate_1_s, max_axial_strain]
    properties:
      specimen_particles: {type: integer, minimum: 20, maximum: 200000}
      confining_pressures_pa:
        description: Confining pressures sigma3, one run each, strictly increasing.
        type: array
        minItems: 1
        maxItems: 20
        items: {type: number, minimum: 10, maximum: 1.0e+8}
      strain_rate_1_s: {type: number, minimum: 1.0e-6, maximum: 10, description: Axial strain rate.}
      max_axial_strain: {type: number, minimum: 0.001, maximum: 0.5, description: Loading ends at this axial strain.}
      max_inertial_number:
        description: Largest inertial number rate*d*sqrt(rho/sigma3) accepted as quasi-static.
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 1.0e-3

  engines:
    description: How the engines run.
    type: object
    additionalProperties: false
    required: [time_limit_s]
    properties:
      yade_threads: {type: integer, minimum: 1, maximum: 64, default: 1}
      liggghts_ranks: {type: integer, minimum: 1, maximum: 4096, default: 1}
      time_limit_s:
        description: Wall-clock limit for one engine run; a run over it is killed and fails.
        type: number
        minimum: 1
        maximum: 604800
