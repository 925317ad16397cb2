# Representative specimens: the paper's virtual tests and soils (config/paper.yaml) as it
# calibrates them, each test also at half and twice its particles (size_study), and one pass,
# the validation condition. Both engines start where config/paper.yaml converged in round 0,
# so the study measures the calibrated soils, at the paper config's rates.
# Measured at d5e0b73, when the paper config calibrated its LIGGGHTS soil in the shear box
# (docs/physics.md, "The calibrated soils at their rates"): doubling the paper's specimens
# moved c by -322 +- 614 Pa and phi by +0.31 +- 3.59 deg (LIGGGHTS box) and by -108 +- 888 Pa
# and -0.35 +- 2.49 deg (YADE triaxial); 108 runs, 17298 s of engine time. The LIGGGHTS cell
# at 1200, 2400 and 4800 spheres on the 1200-sphere cells' soil (one-off at 293ffe0, tests:
# [liggghts_triaxial]): 2400 -> 4800 moved c by -417 +- 939 Pa and phi by -0.44 +- 2.63 deg.
# On the soil calibrated on the bed's path (at 3c8391b, tests: [liggghts_triaxial], 54 cells,
# 12938 s of engine time): 1200 -> 2400 moved c by -937 +- 854 Pa and phi by +1.84 +- 2.33
# deg, 2400 -> 4800 by -283 +- 577 Pa and +0.47 +- 1.58 deg.
# Results land in results/size_study/; `make size-study` runs the size study alone.
# SI units; see config/schema.yaml for every key's meaning and bounds.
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
  boundary: periodic              # as config/paper.yaml: porosity 1 - 1850/3080, no wall layer
  consolidation_friction: 0.1

shear_box:
  # config/paper.yaml's box (10 largest diameters wide) and speeds, so the study runs 800,
  # 1600 and 3200 spheres, every stress at the same frame speed in each size
  specimen_particles: 1600
  normal_stresses_pa: [1000, 4000, 10000]
  shear_velocity_m_s: 0.00426
  speed_with_stress: equal_inertial_number
  max_shear_displacement: 0.12
  # YADE's box stops once tau has fallen 20 % below its peak (the LIGGGHTS box shears on)
  yade_stop_after_drop: 0.2
  # config/paper.yaml's limit is 1e-3; the half box, 0.79 times as high, shears at
  # I = 1.26e-3 at 1 kPa at the same speed, and the study keeps the speed
  max_inertial_number: 1.3e-3

calibration:
  target:
    strength:                     # Fig. 8: phi = 32 deg, c = 7064.88 Pa
      cohesion_pa: 7065
      friction_angle_deg: 32
  friction_angle_tolerance_deg: 1.0
  cohesion_tolerance_fraction: 0.1
  max_iterations: 4
  start:                          # where config/paper.yaml starts, and converges in round 0
    friction: 0.41975910772322444
    strength_scale: 21.853768191490232
  # as config/paper.yaml, so both engines' keys are its own and the study's 1x specimens are
  # its calibration's (at 4 kPa, where the LIGGGHTS calibration takes three cells, the study
  # runs seeds 4-6 itself)
  specimens_per_stress: 6
  yade_specimens_per_stress: [39, 6, 33]
  liggghts_specimens_per_stress: [20, 3, 30]

size_study:
  particle_factors: [0.5, 1, 2]
  # each engine's calibration test. The YADE box (a check of the YADE soil) was size-studied
  # on this soil with three specimens a stress (tests: [yade_shear_box], one-off at c7a6df8;
  # docs/physics.md): phi 54.13 -> 46.58 deg from 1600 to 3200 spheres, 18 runs beyond the
  # 1600-sphere ones, 8659 s of engine time; six specimens would take about 5.8 h of it
  tests: [yade_triaxial, liggghts_triaxial]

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

study:                            # the validation pass only (paper Fig. 11)
  rake_deg: [15]
  speed_m_s: [3.6]
  depth_m: [0.12]

passes:
  output_interval_s: 1.0e-3       # 1 kHz force record
  vtk_interval_s: 0

engines:
  yade_threads: 1
  liggghts_ranks: 1
  time_limit_s: 7200
