# What the paper's coarse spheres and its time step cost: the validation pass on the paper's
# calibrated soil (shared with config/paper.yaml) at three sphere sizes and two time steps.
# The README's numbers for it were measured when that soil was calibrated in the shear box
# (CDT rolling friction); on the soil calibrated in the cell it has not been run.
seed: 1

particles:
  radius_min_m: 0.02344          # Table 3: 23.44-39.07 mm
  radius_max_m: 0.03907
  size_classes: 4
  # Solid density. The paper gives only the bulk density (1850 kg/m3) of the bed; a settled
  # random packing of these spheres holds about 0.6 solid, so the solid density is chosen as
  # bulk / 0.6. The soil-bin fill measures the real bulk density and reports it.
  density_kg_m3: 3080

contact:                          # Table 3, PFC3D linear contact
  normal_stiffness_n_m: 1.0e+6    # Kn
  # Table 3 gives Ks = 1.0e+3 N/m (Ks/Kn = 0.001). With it a contact reaches its friction
  # limit only after ~5 cm of slip, so friction never acts and the calibration cannot exceed
  # phi ~ 11 deg whatever mu is (measured; README "Deviations from the paper"). Ks/Kn = 0.25,
  # PFC3D's usual ratio, is used instead.
  shear_stiffness_n_m: 2.5e+5     # Ks
  friction: 0.3                   # between particles
  local_damping: 0.3              # "Coulomb damping" 0.3
  viscous_damping_normal: 0.2
  viscous_damping_shear: 0.2
  tool_friction: 0.6              # between particle and sweep
  rolling_resistance: 0.3         # not in the paper (see README, deviations)
  rolling_stiffness_ratio: 2.0

bond:                             # Table 3 parallel bond, "heavy soil"
  radius_multiplier: 1.0          # pb_rad
  normal_stiffness_pa_m: 3.0e+5   # pb_kn
  shear_stiffness_pa_m: 3.0e+2    # pb_ks
  normal_strength_pa: 1.0e+5      # pb_nstren
  shear_strength_pa: 1.0e+3       # pb_sstren

soil:
  bulk_density_kg_m3: 1850

bin:                              # 2 m x 1 m x 0.8 m soil bin
  length_m: 2.0
  width_m: 1.0
  height_m: 0.8
  soil_depth_m: 0.8

fill:
  # The automatic step (timestep_safety x the contact duration of the smallest spheres,
  # 9.06e-5 s here; 2.3 times fewer steps than Table 3's 4e-5 s, which timestep_s: 4.0e-5
  # restores): the validation pass agreed at it and at half of it, within the intervals, at
  # 1 and 0.75 x the radii (config/convergence.yaml, measured: README).
  insertion_volume_fraction: 0.3
  settle_kinetic_energy_j: 1.0e-4
  max_settle_time_s: 4.0
  check_interval_s: 0.05

triaxial:                         # Table 2's stresses: 1 and 10 kPa, and one between
  specimen_particles: 600
  liggghts_specimen_particles: 2400  # as config/paper.yaml
  confining_pressures_pa: [1000, 4000, 10000]
  strain_rate_1_s: 0.009          # as config/paper.yaml
  rate_with_pressure: equal_inertial_number
  # the starting soil peaked at 1.6-8 % strain at these stresses, and one specimen of 27 was
  # still hardening at 10 % (size study, measured): the test goes on to 15 %
  max_axial_strain: 0.15
  # YADE's specimen stops once sigma1 has fallen 20 % below its peak, as ASTM D4767 allows
  # (the LIGGGHTS cell runs on to 15 %)
  yade_stop_after_drop: 0.2
  boundary: periodic              # as config/paper.yaml
  consolidation_friction: 0.1

shear_box:                        # as config/paper.yaml
  specimen_particles: 1600
  normal_stresses_pa: [1000, 4000, 10000]
  shear_velocity_m_s: 0.00426     # as config/paper.yaml: I = 1.0e-3 at every stress
  speed_with_stress: equal_inertial_number
  max_shear_displacement: 0.12
  # YADE's box stops once tau has fallen 20 % below its peak (the LIGGGHTS box shears on)
  yade_stop_after_drop: 0.2

calibration:
  target:
    strength:                     # Fig. 8: phi = 32 deg, c = 7064.88 Pa
      cohesion_pa: 7065
      friction_angle_deg: 32
  friction_angle_tolerance_deg: 1.0
  cohesion_tolerance_fraction: 0.1
  max_iterations: 4
  start:                          # as config/paper.yaml (the two share both calibrations)
    friction: 0.41975910772322444
    strength_scale: 21.853768191490232
  specimens_per_stress: 6
  yade_specimens_per_stress: [39, 6, 33]
  liggghts_specimens_per_stress: [20, 3, 30]

liggghts_soil:                    # the bin's soil in LIGGGHTS: hooke/hysteresis + EPSD rolling springs
  # As config/paper.yaml: calibrated in the periodic triaxial cell on the bed's path, stepping
  # the sliding friction and the compaction stress.
  calibration_test: triaxial
  calibrate_phi_with: friction
  calibrate_c_with: compaction_stress_pa
  rolling_model: epsd
  rolling_friction: 0.4813674387249719
  friction: 0.36
  # Plastic range of a contact as a fraction of 2 R*. A contact pressed past it holds a
  # pull-off of kc Kn / (kc + Kn) * plasticity_depth * 2 R*; one pressed less holds less.
  plasticity_depth: 0.025837832895812467
  adhesion_stiffness_ratio: 1.0   # kc / Kn
  # The bed (a plate on its surface) and each cell specimen are pressed at this stress and
  # unloaded before use, the cells as the plate presses the bed (along z, sides held) and
  # loaded along x, as the tool pushes it: the soil is calibrated on the bed's own path.
  compaction_stress_pa: 62000
  cell_compaction: plate
  cell_loading_axis: x
  # the loop's c lever, x 0.5-2 of the compaction stress
  cohesion_scale_min: 0.5
  cohesion_scale_max: 2.0
  friction_min: 0.1
  friction_max: 0.8
  max_iterations: 4

tool:                             # parametric duck-foot sweep (meshes/sweep.py); or give cad: {file: ...}
  geometry:
    rake_deg: 15                  # the paper's validation tool (beta = 15 deg, Fig. 12)
    wing_span_m: 0.30
    wing_angle_deg: 70
    wing_chord_m: 0.08
    thickness_m: 0.008
    shank_width_m: 0.04
    shank_thickness_m: 0.025
    shank_height_m: 0.60
    shank_rake_deg: 10

study:                            # Fig. 11's validation pass only
  rake_deg: [15]
  speed_m_s: [3.6]
  depth_m: [0.12]
  sweep:
    # the bin's spheres at 1, 0.75 and 0.5 times the paper's radii; the smallest bin holds
    # about 75 000 spheres: a machine with more cores, or SLURM (docs/scaling.md)
    particles.radius_scale: [1.0, 0.75, 0.5]
    # the automatic step (timestep_safety 0.1 of the contact duration) and half of it, against
    # the paper's 4e-5 s; scaled with the spheres (tests/test_config.py keeps the first the
    # automatic one)
    fill.timestep_s: [9.055052e-05, 4.527526e-05]

passes:
  output_interval_s: 1.0e-3       # 1 kHz force record
  vtk_interval_s: 0

engines:
  yade_threads: 1
  liggghts_ranks: 1
  time_limit_s: 7200
