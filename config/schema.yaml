# JSON schema (draft 2020-12, written as YAML) for every workflow config.
# SI units throughout; the unit is the key's suffix (_m, _pa, _kg_m3, _s, _n_m, _1_s, _j) and
# a key without a suffix is dimensionless. Every number has bounds, every object is closed
# (no unknown keys) and every key is required unless it has a default.
# Strings appear only as names from a fixed vocabulary (enum): no free text reaches a template.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: DEM tillage workflow configuration
type: object
additionalProperties: false
required: [seed, particles, contact, bond, soil, bin, fill, triaxial, shear_box, calibration,
           liggghts_soil, tool, study, passes, engines]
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
      radius_scale:
        description: >-
          Scales the soil bin's spheres (the bin and the tool stay): radii and both contact
          stiffnesses times this factor, a fixed time step too (dempipe.contact.scaled_spheres;
          docs/physics.md). The calibration's specimens keep the radii above. Swept
          (study.sweep) it measures what the spheres' coarseness costs.
        type: number
        minimum: 0.25
        maximum: 2
        default: 1.0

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
      rolling_resistance:
        description: >-
          Rolling-resistance coefficient (YADE etaRoll: the moment limit is this times the
          normal force times the smaller radius). Not in the paper, which used PFC3D without it.
        type: number
        minimum: 0
        maximum: 2
        default: 0.0
      rolling_stiffness_ratio:
        description: Rolling stiffness over ks * R1 * R2 (YADE alphaKr).
        type: number
        minimum: 0
        maximum: 100
        default: 2.0

  bond:
    description: >-
      PFC3D parallel bond (the paper's Table 3), created once between touching particles after
      consolidation. Mapped to YADE's CohFrictMat by dempipe.contact.yade_bond.
    type: object
    additionalProperties: false
    required: [radius_multiplier, normal_stiffness_pa_m, shear_stiffness_pa_m, normal_strength_pa,
               shear_strength_pa]
    properties:
      radius_multiplier: {type: number, minimum: 0.1, maximum: 2, description: pb_rad (bond radius over the smaller particle radius).}
      normal_stiffness_pa_m: {type: number, minimum: 0, maximum: 1.0e+13, description: pb_kn.}
      shear_stiffness_pa_m: {type: number, minimum: 0, maximum: 1.0e+13, description: pb_ks.}
      normal_strength_pa: {type: number, minimum: 0, maximum: 1.0e+10, description: pb_nstren (tensile).}
      shear_strength_pa: {type: number, minimum: 0, maximum: 1.0e+10, description: pb_sstren.}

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
    required: [insertion_volume_fraction, settle_kinetic_energy_j, max_settle_time_s,
               check_interval_s]
    properties:
      timestep_s:
        description: >-
          A fixed LIGGGHTS time step for the fill and the passes (the paper used 4e-5 s).
          Without it the step is timestep_safety times the shorter of the Rayleigh time and
          the linear contact duration of the smallest spheres (dempipe.contact.liggghts_timestep).
        type: number
        minimum: 1.0e-8
        maximum: 1.0e-2
      timestep_safety: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.1}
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
    description: >-
      Virtual triaxial compression: YADE's bonded specimen, and the LIGGGHTS periodic cell
      (calibration/liggghts_triaxial.py) at the same stresses and rates.
    type: object
    additionalProperties: false
    required: [specimen_particles, confining_pressures_pa, strain_rate_1_s, max_axial_strain]
    properties:
      specimen_particles: {type: integer, minimum: 20, maximum: 20000}
      liggghts_specimen_particles:
        description: >-
          The LIGGGHTS cell's spheres, where its soil needs a larger cell than YADE's specimen
          (the size study says); without it, specimen_particles. Part of the LIGGGHTS
          calibration's key, not of YADE's.
        type: integer
        minimum: 20
        maximum: 20000
      liggghts_timestep_safety:
        description: >-
          The LIGGGHTS cell's own time step, as fill.timestep_safety a fraction of the linear
          contact duration of the smallest spheres (or their Rayleigh time, if shorter); without
          it the bin's step (fill). The cell's servo acts at the same times whatever the step.
          At most 0.15: a paper cell at 0.2 (its servo then acting every 18 ms) kept about 4 J
          of kinetic energy while compacting, where cells at 0.1 settle below 0.02 J, and crept
          0.05 denser; and LIGGGHTS's check warns past 0.2 of the Rayleigh time, 0.147 of the
          contact duration on the paper's spheres (measured, docs/physics.md). At 0.14 the
          paper config's 53 cells read c -4.9 +- 7.8 % and phi +0.60 +- 1.42 deg from those
          at the bin's step, in 0.685 of the engine time (measured; no shipped config sets it).
          Part of the LIGGGHTS calibration's key, not of YADE's.
        type: number
        exclusiveMinimum: 0
        maximum: 0.15
      confining_pressures_pa:
        description: Confining pressures sigma3, one run each, strictly increasing.
        type: array
        minItems: 1
        maxItems: 20
        items: {type: number, minimum: 10, maximum: 1.0e+8}
      strain_rate_1_s: {type: number, minimum: 1.0e-6, maximum: 10, description: Axial strain rate (at the lowest confining pressure under rate_with_pressure equal_inertial_number).}
      rate_with_pressure:
        description: >-
          constant: every confining pressure loads at strain_rate_1_s. equal_inertial_number:
          the lowest pressure loads at strain_rate_1_s and each higher one at strain_rate_1_s
          x sqrt(sigma3 / lowest sigma3), so every test runs at the inertial number of the
          lowest (the one max_inertial_number checks), and the higher pressures, no further
          from quasi-static loading, finish sooner.
        enum: [constant, equal_inertial_number]
        default: constant
      max_axial_strain: {type: number, minimum: 0.001, maximum: 0.5, description: Loading ends at this axial strain.}
      yade_stop_after_drop:
        description: >-
          YADE's specimen stops loading before max_axial_strain once sigma1, read at every
          record, has fallen this fraction below its peak so far. ASTM D4767 allows a stop at
          a 0.2 fall of the deviator; a fall of sigma1 is a larger fall of the deviator, so
          this stops no sooner, and cannot fire at the start of loading, where sigma1 is
          sigma3.
          Without it, loading runs to max_axial_strain. The LIGGGHTS cell always does: its
          stress swings from record to record and its peak is read from a moving mean over
          a tenth of the records (a 20 % drop of the raw stress stopped it on a swing,
          measured), so the rule is no part of its calibration's key.
        type: number
        exclusiveMinimum: 0
        maximum: 0.9
      max_inertial_number:
        description: Largest inertial number rate*d*sqrt(rho/sigma3) accepted as quasi-static.
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 1.0e-3
      boundary:
        description: >-
          How the specimen is held: six servo-controlled frictionless walls, or a periodic
          cell (PeriTriaxController), which has no wall layer and so no boundary effects; in
          it the same spheres pack denser and scatter less from seed to seed (docs/physics.md).
        enum: [walls, periodic]
        default: walls
      loading:
        description: >-
          How the specimen is loaded: axisymmetric (triaxial compression, sigma3 held on x and
          z) or plane_strain (a biaxial test: sigma3 held on x, the z strain held at zero, so
          sigma2 is what the specimen carries; the strain state of a wide tine's cut and of
          the shear box). plane_strain needs the periodic boundary. The Coulomb fit takes
          sigma1 and sigma3 at the peak either way.
        enum: [axisymmetric, plane_strain]
        default: axisymmetric
      consolidation_friction:
        description: >-
          Inter-particle friction while the specimen is consolidated (the YADE shear box's
          too); lower gives a denser packing. The test itself runs with the calibrated
          friction.
        type: number
        minimum: 0
        maximum: 2
        default: 0.0
      timestep_safety:
        description: Time step as a fraction of YADE's P-wave critical step.
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.5

  shear_box:
    description: >-
      Virtual direct shear box (rigid frames, servo-held lid): LIGGGHTS's calibration test
      on the bin's soil, and YADE's check of its calibrated material.
    type: object
    additionalProperties: false
    required: [specimen_particles, normal_stresses_pa, shear_velocity_m_s, max_shear_displacement]
    properties:
      specimen_particles: {type: integer, minimum: 20, maximum: 20000}
      normal_stresses_pa:
        description: >-
          Normal stresses on the lid, strictly increasing: calibration.specimens_per_stress
          runs each in the LIGGGHTS calibration, yade_check_specimens_per_stress in the YADE
          check.
        type: array
        minItems: 1
        maxItems: 20
        items: {type: number, minimum: 10, maximum: 1.0e+8}
      shear_velocity_m_s: {type: number, minimum: 1.0e-6, maximum: 1, description: Speed of the upper frame (at the lowest normal stress under speed_with_stress equal_inertial_number).}
      speed_with_stress:
        description: >-
          constant: every normal stress shears at shear_velocity_m_s. equal_inertial_number:
          the lowest stress shears at shear_velocity_m_s and each higher one at
          shear_velocity_m_s x sqrt(sigma_n / lowest sigma_n), so every box shears at the
          inertial number of the lowest (the one max_inertial_number checks). Both engines'
          boxes.
        enum: [constant, equal_inertial_number]
        default: constant
      max_inertial_number:
        description: >-
          Largest inertial number rate*d*sqrt(rho/sigma_n) accepted at the lowest normal
          stress, the rate being the frame's speed over the specimen's height (0.6 box sides).
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 1.0e-3
      max_shear_displacement:
        description: Shearing ends at this displacement, as a fraction of the box side.
        type: number
        minimum: 0.01
        maximum: 0.3
      yade_check_specimens_per_stress:
        description: >-
          YADE boxes (packing seeds seed, seed + 1, ...) at each normal stress in the check of
          the calibrated material; no part of the LIGGGHTS key.
        type: integer
        minimum: 1
        maximum: 100
        default: 1
      yade_stop_after_drop:
        description: >-
          YADE's box stops shearing before max_shear_displacement once tau, read at every
          record, has fallen this fraction below its peak so far, a peak above a tenth of the
          normal stress (shear starts near zero, where a fall means nothing). Without it,
          shearing runs to max_shear_displacement. The LIGGGHTS box always does: its peak is
          read from a moving mean over a tenth of the records, which an early end would
          change, so the rule is no part of its calibration's key.
        type: number
        exclusiveMinimum: 0
        maximum: 0.9
      lid_servo:
        description: >-
          How the LIGGGHTS lid holds the normal force while the specimen shears: pi, a
          proportional-integral servo that holds it as the specimen dilates; auto, LIGGGHTS's
          proportional servo that consolidated the specimen, which lags a dilating specimen
          and lets the stress on the lid grow (to 1.5-2 times the target, measured).
        type: string
        enum: [pi, auto]
        default: pi

  calibration:
    description: >-
      The macroscopic strength the bonded packing is calibrated to, and the loop's limits.
      Give the target as exactly one of strength, soil_type or lab_triaxial.
    type: object
    additionalProperties: false
    required: [target, max_iterations]
    properties:
      target:
        type: object
        additionalProperties: false
        properties:
          strength:
            type: object
            additionalProperties: false
            required: [cohesion_pa, friction_angle_deg]
            properties:
              cohesion_pa: {type: number, minimum: 0, maximum: 1.0e+7}
              friction_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
          soil_type:
            description: A soil of the paper's Table 4 (calibration/data/soil_types.csv).
            type: string
            enum: [sandy_gravel, sand_slightly_silty, silty_sand, silty_fine_sand, sandy_silt,
                   clay_w50, moist_clay, clay_w50_70, clay_w70]
          lab_triaxial:
            description: Measured peak strengths, fitted with the same Mohr-Coulomb code.
            type: object
            additionalProperties: false
            required: [sigma3_pa, sigma1_pa]
            properties:
              sigma3_pa:
                type: array
                minItems: 2
                maxItems: 50
                items: {type: number, minimum: 0, maximum: 1.0e+9}
              sigma1_pa:
                type: array
                minItems: 2
                maxItems: 50
                items: {type: number, minimum: 0, maximum: 1.0e+9}
      friction_angle_tolerance_deg: {type: number, exclusiveMinimum: 0, maximum: 20, default: 1.0}
      cohesion_tolerance_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1}
      max_iterations:
        description: >-
          Rounds of the loop (each round runs every specimen of one set of micro-parameters
          side by side). At most 4: a calibration that needs more should start nearer (start).
        type: integer
        minimum: 1
        maximum: 4
      start:
        description: >-
          Micro-parameters the YADE loop starts from: the inter-particle friction and the
          factor on both bond strengths. Without it the loop starts at contact.friction and
          the bond section's strengths (factor 1). An earlier calibration's answer for a
          related soil is the usual start.
        type: object
        additionalProperties: false
        required: [friction, strength_scale]
        properties:
          friction: {type: number, minimum: 0, maximum: 2}
          strength_scale: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}
      specimens_per_stress:
        description: >-
          Virtual test specimens (packing seeds seed, seed + 1, ...) at each confining or
          normal stress, in both engines' calibrations. c and phi come from one Coulomb fit
          through every specimen's peak, so their 95 % intervals hold the specimen scatter;
          narrowing them to the tolerance takes dozens (calibration.loop.specimens_for_tolerance).
        type: integer
        minimum: 1
        maximum: 100
        default: 3
      yade_specimens_per_stress:
        description: >-
          The YADE calibration's own specimens (seeds seed, seed + 1, ...) at each of
          triaxial.confining_pressures_pa, one count per pressure, where it takes more than the
          LIGGGHTS one (specimens_per_stress at every pressure otherwise); no part of the
          LIGGGHTS key. The slope of the Coulomb line, so phi, is fixed best by specimens at
          the lowest and highest pressures, those between test that the envelope is straight.
          The size study and the checks keep specimens_per_stress.
        type: array
        minItems: 1
        items: {type: integer, minimum: 1, maximum: 100}
      liggghts_specimens_per_stress:
        description: >-
          The LIGGGHTS calibration's own specimens (seeds seed, seed + 1, ...), one count per
          stress of its test (triaxial.confining_pressures_pa in the cell,
          shear_box.normal_stresses_pa in the box), where it takes others than
          specimens_per_stress; no part of the YADE key. Its check (liggghts_triaxial) starts
          at the seed after the largest count. The size study keeps specimens_per_stress.
        type: array
        minItems: 1
        items: {type: integer, minimum: 1, maximum: 100}
      converged_when:
        description: >-
          When an iteration counts as converged and the loop stops. estimate: its c and phi
          lie within the tolerance of the target. interval: their 95 % intervals lie inside
          the tolerance, so the loop steps on from an estimate within it. That can only
          succeed once the intervals are narrower than the tolerance, so the loop stops at
          intervals wider than it; the history then says how many specimens would narrow
          them.
        type: string
        enum: [estimate, interval]
        default: estimate
      friction_min: {type: number, minimum: 0, maximum: 2, default: 0.05}
      friction_max: {type: number, minimum: 0, maximum: 2, default: 1.5}
      bond_strength_scale_min: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0e-4}
      bond_strength_scale_max: {type: number, minimum: 1, maximum: 1.0e+6, default: 1.0e+4}

  liggghts_soil:
    description: >-
      The soil of the LIGGGHTS bin. LIGGGHTS-PUBLIC 3.8 has no bonded-particle model; the
      bin's spheres use hooke/hysteresis (Walton-Braun / Luding: plastic loading at
      contact.shear_stiffness_n_m, elastic unloading at contact.normal_stiffness_n_m, an
      adhesive branch that holds tension) with rolling resistance (rolling_model,
      rolling_friction). A contact pressed past its plastic range holds a fixed
      pull-off force, proportional to the plasticity depth (dempipe/contact.py), so the bed
      and every specimen are compacted at compaction_stress_pa before use, as a soil bin is
      prepared. The calibration loop fits the friction and a factor on the plasticity depth
      to the same target, in the test calibration_test names.
    type: object
    additionalProperties: false
    required: [friction, plasticity_depth, adhesion_stiffness_ratio, compaction_stress_pa]
    properties:
      friction:
        description: >-
          Friction coefficient between soil spheres (the adhesion raises the soil's friction
          angle, so it lies below contact.friction): where the calibration starts when it
          steps friction (calibrate_phi_with), else the soil's friction throughout.
        type: number
        minimum: 0
        maximum: 2
      plasticity_depth:
        description: >-
          coefficientPlasticityDepth the calibration starts from: a contact's plastic range
          as a fraction of 2 R* (the pull-off force of a compacted contact grows with it).
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
      adhesion_stiffness_ratio:
        description: >-
          Adhesive stiffness kc over contact.normal_stiffness_n_m. At most 1: a steeper
          adhesive branch would set the time step.
        type: number
        exclusiveMinimum: 0
        maximum: 1
      calibration_test:
        description: >-
          The virtual test the LIGGGHTS loop calibrates with. shear_box: the direct shear box
          (the `shear_box` section's specimen, stresses and speed). triaxial: the periodic
          triaxial cell of calibration/liggghts_triaxial.py with the `triaxial` section's
          specimen, confining pressures, rates and end strain, the test the targets were
          measured with (the box reads the same soil 12-15 deg stronger, docs/physics.md);
          the check in the cell then runs on seeds the calibration did not use.
        enum: [shear_box, triaxial]
        default: shear_box
      rolling_model:
        description: >-
          Rolling resistance between soil spheres (LIGGGHTS rolling_friction). cdt: a torque
          of rolling_friction x R* x Fn against any relative rotation, with no spring, so a
          contact at rest holds no moment; in the triaxial cell it did not lift phi past
          25 deg at rolling frictions up to 1.0. epsd (Ai et al. 2011): a rolling spring of
          2.25 kn (rolling_friction R*)^2 whose moment is capped at rolling_friction R* Fn,
          damped at 0.3 of critical; it holds moments, and the cohesionless cell read phi
          33-37 deg at rolling frictions 0.6-1.0 (docs/physics.md).
        enum: [cdt, epsd]
        default: cdt
      rolling_friction:
        description: >-
          coefficientRollingFriction between soil spheres (default contact.rolling_resistance,
          the YADE material's rolling resistance): where the calibration starts when it steps
          rolling friction (calibrate_phi_with), else the soil's rolling friction throughout.
        type: number
        minimum: 0
        maximum: 2
      compaction_stress_pa:
        description: >-
          Stress at which the bed (vertically, a plate on its surface), every shear-box
          specimen (vertically, its lid) and every triaxial-cell specimen (on cell_compaction's
          path) are compacted, then unloaded, before use.
        type: number
        minimum: 100
        maximum: 1.0e+6
      cell_compaction:
        description: >-
          How the LIGGGHTS triaxial cells (the calibration's and its check's) are pressed at
          compaction_stress_pa. isotropic: from all sides. plate: from all sides to 4 kPa (at
          most half of it), then along z alone with x and y held, as the plate presses the bin's bed (the
          sides then carry K0 of the plate's stress, about 0.42 on the paper's soil). Either
          way then unloaded from all sides to the test's stress. This soil's strength follows
          the path: on the paper's soil, plate-pressed cells loaded along z read a third of the
          isotropic cells' cohesion (docs/physics.md).
        enum: [isotropic, plate]
        default: plate
      cell_loading_axis:
        description: >-
          The axis the LIGGGHTS triaxial cell is shortened along: z, the compaction's, or x,
          across it, as the tool pushes the bed it travels through.
        enum: [z, x]
        default: x
      max_iterations:
        description: Rounds of the LIGGGHTS calibration (default calibration.max_iterations).
        type: integer
        minimum: 1
        maximum: 4
      calibrate_phi_with:
        description: >-
          The coefficient the LIGGGHTS loop steps to set phi (calibrate_c_with's sets c).
          friction: the sliding friction, the shear box's lever (about 80 deg per unit there)
          and the cell's on the bed's path (cell_compaction plate, loaded along x: 24 deg per
          unit, where rolling friction 0.42 against 0.48 moved phi by +0.2 +- 1.6 deg).
          rolling_friction: the EPSD rolling friction, the lever in cells pressed from all
          sides (about 20-40 deg per unit of it there, against about 11 per unit of sliding
          friction; measured, docs/physics.md); it needs rolling_friction given, as the
          loop's start.
        enum: [friction, rolling_friction]
        default: friction
      calibrate_c_with:
        description: >-
          What the LIGGGHTS loop's cohesion factor (bounded by cohesion_scale_min/max)
          scales to set c. plasticity_depth: the contacts' plastic range, to which a
          saturated contact's pull-off is proportional; in cells pressed from all sides c
          follows it. compaction_stress_pa: the stress the bed and every specimen are pressed
          at before use, as a soil bin is prepared; in cells pressed as the plate presses
          the bed and loaded across it, c peaked near the paper soil's depth at about
          4.6 kPa, where pressing at 80 kPa instead of 40 raised it to 8.1 kPa (docs/physics.md).
        enum: [plasticity_depth, compaction_stress_pa]
        default: plasticity_depth
      friction_min: {type: number, minimum: 0, maximum: 2, default: 0.001}
      friction_max: {type: number, minimum: 0, maximum: 2, default: 1.5}
      rolling_friction_min: {type: number, minimum: 0, maximum: 2, default: 0.01}
      rolling_friction_max: {type: number, minimum: 0, maximum: 2, default: 1.5}
      cohesion_scale_min: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0e-3}
      cohesion_scale_max: {type: number, minimum: 1, maximum: 1.0e+3, default: 100}

  liggghts_triaxial:
    description: >-
      The bin's soil in a triaxial cell (calibration/liggghts_triaxial.py): the calibrated
      LIGGGHTS soil tested the way the target was measured, in a periodic cell with the
      YADE triaxial's specimen size, confining pressures, strain rates and end strain,
      compacted at liggghts_soil.compaction_stress_pa first (on its cell_compaction's path,
      loaded along its cell_loading_axis). A check, not part
      of the calibration: the report sets its c and phi beside the target's. On a soil its
      box calibrated, it says whether the box's c and phi hold in the target's test; on one
      the cell calibrated, it runs on seeds the calibration did not use.
    type: object
    additionalProperties: false
    default: {}
    properties:
      specimens_per_stress:
        description: Packing seeds at each confining pressure (from seed on), all in one Coulomb fit.
        type: integer
        minimum: 1
        maximum: 12
        default: 3

  size_study:
    description: >-
      Representative specimens (calibration/size_study.py): each of the virtual tests in
      tests on the calibrations' starting soil at these multiples of its specimen_particles,
      calibration.specimens_per_stress specimens per stress, c and phi against particle count
      in the report. 1 and 2 must be among them: the verdict is what doubling the config's
      specimen does. Without this section no size study runs.
    type: object
    additionalProperties: false
    required: [particle_factors]
    properties:
      particle_factors:
        description: Multiples of each test's specimen_particles, strictly increasing, with 1 and 2.
        type: array
        minItems: 2
        maxItems: 6
        items: {type: number, minimum: 0.1, maximum: 8}
      tests:
        description: >-
          The virtual tests the study runs: yade_triaxial (the YADE calibration's test),
          yade_shear_box (the YADE check) and the LIGGGHTS calibration's test
          (liggghts_shear_box or liggghts_triaxial, as liggghts_soil.calibration_test). All
          three unless given.
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [yade_triaxial, yade_shear_box, liggghts_shear_box, liggghts_triaxial]}

  measurements:
    description: >-
      Soil-bin measurements the user supplies (none ship with the toolkit). Paths relative to
      the repository. draft_series_file: CSV with time_s and draft_n, the measured series of
      the validation condition (Fig. 11). draft_means_file: CSV with rake_deg, speed_m_s,
      depth_m, draft_mean_n (optionally draft_std_n), compared per condition in the report.
    type: object
    additionalProperties: false
    properties:
      draft_series_file:
        type: string
        pattern: "^[A-Za-z0-9_][A-Za-z0-9_/-]*(\\.[A-Za-z0-9_-]+)*\\.(csv|CSV)$"
      draft_means_file:
        type: string
        pattern: "^[A-Za-z0-9_][A-Za-z0-9_/-]*(\\.[A-Za-z0-9_-]+)*\\.(csv|CSV)$"

  comparison:
    description: >-
      The analytical draft models beside the DEM (analysis/analytic.py): the Reece / McKyes
      wedge and McKyes-Ali with the calibration target's c and phi, the tool friction and the
      bin's bulk density, and ASABE D497's field-cultivator rows (one tool).
    type: object
    additionalProperties: false
    default: {}
    properties:
      d497_soil:
        description: ASABE D497 soil texture class.
        type: string
        enum: [fine, medium, coarse]
        default: medium

  tool:
    description: >-
      The tillage tool: the parametric duck-foot sweep of meshes/sweep.py (axes: travel +x,
      z up, origin at the tip), or a CAD file used instead of it.
    type: object
    additionalProperties: false
    required: [geometry]
    properties:
      geometry:
        type: object
        additionalProperties: false
        required: [rake_deg, wing_span_m, wing_angle_deg, wing_chord_m, thickness_m, shank_width_m,
                   shank_thickness_m, shank_height_m, shank_rake_deg]
        properties:
          rake_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: Lift (rake) angle beta in the x-z plane.}
          wing_span_m: {type: number, minimum: 0.02, maximum: 5, description: Tip-to-tip width.}
          wing_angle_deg: {type: number, minimum: 10, maximum: 170, description: Angle between the two leading edges.}
          wing_chord_m: {type: number, minimum: 0.005, maximum: 2, description: Wing width behind its leading edge.}
          thickness_m: {type: number, minimum: 0.001, maximum: 0.1}
          shank_width_m: {type: number, minimum: 0.005, maximum: 1}
          shank_thickness_m: {type: number, minimum: 0.002, maximum: 0.5}
          shank_height_m: {type: number, minimum: 0.05, maximum: 5, description: Shank top above the tip.}
          shank_rake_deg: {type: number, minimum: 0, exclusiveMaximum: 60, description: Shank lean back from vertical.}
      cad:
        description: A CAD or mesh file to use instead of the parametric sweep.
        type: object
        additionalProperties: false
        required: [file]
        properties:
          file:
            description: Path relative to the repository, a STEP, IGES, BREP, STL or OBJ file.
            type: string
            pattern: "^[A-Za-z0-9_][A-Za-z0-9_/-]*(\\.[A-Za-z0-9_-]+)*\\.(step|stp|iges|igs|brep|stl|obj|STEP|STP|IGES|IGS|BREP|STL|OBJ)$"
          scale: {type: number, exclusiveMinimum: 0, maximum: 1000, default: 1.0, description: 0.001 for a file in millimetres.}
          rotate_deg:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: number, minimum: -360, maximum: 360}
            default: [0, 0, 0]
          translate_m:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: number, minimum: -100, maximum: 100}
            default: [0, 0, 0]
          reorient: {type: boolean, default: false, description: Make inconsistent normals consistent instead of refusing.}
      element_size_m:
        description: Largest triangle edge; default the smallest particle radius.
        type: number
        minimum: 0.001
        maximum: 0.5

  study:
    description: >-
      The tool passes: every combination of rake angle, speed and depth, plus an optional
      single validation condition (the paper's 12 cm at 3.6 m/s).
    type: object
    additionalProperties: false
    required: [rake_deg, speed_m_s, depth_m]
    properties:
      rake_deg:
        type: array
        minItems: 1
        maxItems: 50
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
      speed_m_s:
        type: array
        minItems: 1
        maxItems: 50
        items: {type: number, minimum: 0.01, maximum: 20}
      depth_m:
        description: Working depths below the soil surface.
        type: array
        minItems: 1
        maxItems: 20
        items: {type: number, minimum: 0.01, maximum: 5}
      replicates:
        description: >-
          Settled beds per condition, each from its own packing seed (seed, seed + 1, ...);
          every pass runs on each and the draft table pools them.
        type: integer
        minimum: 1
        maximum: 20
        default: 1
      sweep:
        description: >-
          More swept parameters, each crossed with the grid and the validation condition: a
          key path of this config and its values, each held to that key's own bounds. Output
          folders and draft-table columns are named by the path's last part
          (wing_span_m~0.25). A tool-geometry key makes a mesh per value, a soil or particles
          key a settled bed per value, the tool friction and the time step only more passes. The soil's strength (c, phi) is
          calibrated, not swept: give one config per soil (calibration.target.soil_type).
        type: object
        additionalProperties: false
        maxProperties: 4
        properties:
          tool.geometry.wing_span_m: &swept
            type: array
            minItems: 1
            maxItems: 20
            uniqueItems: true
            # an outer fence: each value is held to its own key's bounds when the config loads
            items: {type: number, minimum: 0, maximum: 10000}
          tool.geometry.wing_angle_deg: *swept
          tool.geometry.wing_chord_m: *swept
          tool.geometry.thickness_m: *swept
          tool.geometry.shank_width_m: *swept
          tool.geometry.shank_thickness_m: *swept
          tool.geometry.shank_height_m: *swept
          tool.geometry.shank_rake_deg: *swept
          contact.tool_friction: *swept
          soil.bulk_density_kg_m3: *swept
          particles.radius_scale: *swept
          fill.timestep_s: *swept
      validation:
        type: object
        additionalProperties: false
        required: [rake_deg, speed_m_s, depth_m]
        properties:
          rake_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
          speed_m_s: {type: number, minimum: 0.01, maximum: 20}
          depth_m: {type: number, minimum: 0.01, maximum: 5}
          replicates:
            description: >-
              Settled beds for the validation condition's passes alone (seed, seed + 1,
              ...; default study.replicates): its interval comes from the spread of its
              beds' drafts, so more beds narrow it without running the grid on them.
            type: integer
            minimum: 1
            maximum: 20

  passes:
    description: How each tool pass (LIGGGHTS) is recorded.
    type: object
    additionalProperties: false
    properties:
      output_interval_s: {type: number, minimum: 1.0e-6, maximum: 1.0e-3, default: 1.0e-3, description: Force sampling interval (1 kHz or finer).}
      vtk_interval_s: {type: number, minimum: 0, maximum: 10, default: 0, description: VTK dump interval; 0 for none.}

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
