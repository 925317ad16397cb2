# The paper's case (Table 3 of shared/reference/paper.txt): results land in results/paper/.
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
  # The LIGGGHTS cell: on the soil 1200-sphere cells calibrated, doubling 1200 moved c by
  # -878 +- 1529 Pa and phi by +2.49 +- 4.28 deg, doubling 2400 by -417 +- 939 Pa and -0.44
  # +- 2.63 deg (six seeds a stress; tolerance 706 Pa and 1 deg; docs/physics.md): 2400 is the
  # smallest representative cell. It costs twice 1200's engine time (2915 s a round, 1466 s).
  liggghts_specimen_particles: 2400
  # The cell steps as the bin does. At 1.4 times the step (liggghts_timestep_safety: 0.14) the
  # 53 cells below read c -4.9 +- 7.8 %, phi +0.60 +- 1.42 deg from these in 0.685 of the
  # engine time, their peaks shown the same only to about 4 % at 1 kPa (measured,
  # docs/physics.md): not set, so the soil is calibrated at the passes' step.
  confining_pressures_pa: [1000, 4000, 10000]
  # the inertial number at 1 kPa stays under 1e-3 (0.02 1/s gives 2.2e-3); 4 and 10 kPa
  # load at 2 and 3.16 times the rate, the same inertial number, in 0.53 and 0.34 of the
  # steps: on the same specimens their peaks moved by -0.14 +- 1.42 % and -0.28 +- 2.35 %
  # (six seeds each, 95 %; measured, docs/physics.md)
  strain_rate_1_s: 0.009
  rate_with_pressure: equal_inertial_number
  # the starting soil peaked at 1.6-8 % strain at these stresses, and one specimen of 27 was
  # still hardening at 10 % (size study, measured): the test goes on to 15 %
  max_axial_strain: 0.15
  # YADE's specimen stops once sigma1 has fallen 20 % below its peak, as ASTM D4767 allows
  # (the LIGGGHTS cell runs on to 15 %)
  yade_stop_after_drop: 0.2
  # A periodic cell: no wall layer, so the specimen is the packing's interior. Consolidated
  # with friction 0.1 it holds 1 - 1850/3080 = 0.40, the paper's bulk density at this solid
  # density (measured 0.396 at 1 kPa, 0.405 at 10 kPa; frictionless it packs to 0.36, between
  # walls to 0.42). The LIGGGHTS bed packs looser (0.455 in its interior) and takes the
  # bulk density through its own solid density (soil_bin.packing).
  boundary: periodic
  consolidation_friction: 0.1

shear_box:
  # 10 largest diameters wide, ASTM D3080's proportions, the smallest box that keeps them.
  # Doubling it to 3200 spheres moved this config's soil by c -322 +- 614 Pa and phi +0.31
  # +- 3.59 deg (six specimens per stress; config/size_study.yaml, measured): inside the
  # tolerance in estimate; c's half-width is under the tolerance, phi's is not
  # (docs/physics.md).
  specimen_particles: 1600
  normal_stresses_pa: [1000, 4000, 10000]
  # Quasi-static at every stress: 0.00426 m/s over the 0.47 m specimen is I = 1.0e-3 at
  # 1 kPa, and 4 and 10 kPa shear at 0.0085 and 0.0135 m/s, the same inertial number. The
  # soil calibrated at 0.01 m/s for all three (I = 2.3e-3 at 1 kPa) read c = 6352 Pa, -10.1 %,
  # at these speeds: its six 1 kPa boxes 3.5 +- 2.5 % weaker, paired on their seeds (p =
  # 0.015; measured, docs/physics.md).
  shear_velocity_m_s: 0.00426
  speed_with_stress: equal_inertial_number
  max_shear_displacement: 0.12
  # YADE's box stops once tau has fallen 20 % below its peak (the LIGGGHTS box shears on)
  yade_stop_after_drop: 0.2
  # The check of the calibrated material, three seeds a stress: stopped past their peaks the
  # nine took 717 s of engine time, the three run to 12 % before 999 s (every peak kept;
  # measured, docs/physics.md)
  yade_check_specimens_per_stress: 3
  max_inertial_number: 1.0e-3

calibration:
  target:
    strength:                     # Fig. 8: phi = 32 deg, c = 7064.88 Pa
      cohesion_pa: 7065
      friction_angle_deg: 32
  friction_angle_tolerance_deg: 1.0
  cohesion_tolerance_fraction: 0.1
  max_iterations: 4
  # Where the YADE loop starts. From Table 3's own values (friction 0.3, factor 1: c ~ 0,
  # phi 43.5 deg between walls) it needs more than 4 rounds. In the periodic cell the loop
  # went from friction 0.40, bonds x 19.0 to 0.4224, x 20.31 in 3 rounds with 3 specimens per
  # stress, and from there to friction 0.4218, bonds x 21.64 in 3 rounds with 6 (c = 6928 +-
  # 741 Pa, phi = 32.20 +- 2.07 deg). Through the 78 specimens below that soil read c = 6931
  # +- 271 Pa, phi = 32.31 +- 0.73 deg (phi's interval 0.04 deg past 33), the loop's next
  # round c = 7203 +- 285 Pa, phi = 31.75 +- 0.77 deg (0.02 deg past 31); here, the secant
  # between the two, they read c = 7047 +- 285 Pa, phi = 32.13 +- 0.77 deg, both intervals
  # inside the tolerance (measured, docs/physics.md). The engine is deterministic, so round
  # 0 repeats those runs.
  start:
    friction: 0.41975910772322444
    strength_scale: 21.853768191490232
  # Six packings per stress: the size study's count (each engine's calibration takes its own
  # counts below). With three, the 95 % intervals were YADE
  # c +- 764 Pa, phi +- 2.13 deg and LIGGGHTS (400-sphere box) +- 1505 Pa, +- 7.37 deg
  # (tolerance 706 Pa, 1 deg); with six, +- 741 Pa, +- 2.07 deg and +- 1071 Pa, +- 5.45 deg:
  # seeds 4-6 scatter more than 1-3 did, so three understated the scatter. The 1600-sphere
  # box with six: +- 452 Pa, +- 2.63 deg.
  specimens_per_stress: 6
  # YADE's calibration: 39, 6 and 33 specimens at 1, 4 and 10 kPa. The Coulomb line's slope,
  # so phi, is fixed by the ends of the stress range; six at 4 kPa test that the envelope is
  # straight (too few to resolve its bend: eighteen put their mean 1312 +- 812 Pa under the
  # line, lack of fit p = 0.002; measured, docs/physics.md). Sixteen at each (48) read phi +- 1.07 deg; from their scatter (sigma1's standard
  # deviation 1391, 1652, 2099 Pa) and engine time (13.9, 11.2, 30.5 s a specimen) this design
  # was put at +- 0.70-0.73 deg for 1615 s (20 at each: +- 0.94 for 1112 s); the 78 read phi
  # +- 0.73 deg in 1508 s of engine time (measured, docs/physics.md)
  yade_specimens_per_stress: [39, 6, 33]
  # The LIGGGHTS calibration's: 20, 3 and 30 cells at 1, 4 and 10 kPa. Six at each (18 cells,
  # 3147 s of engine time) read phi +- 1.81 deg. From each stress's scatter of sigma1 (sd
  # 1644, 2190, 2023 Pa over 27 cells) and cost (280, 150, 97 s a cell: the 1 kPa cells load
  # slowest) this design was put at +- 0.91 deg for 8960 s; the 53 read c = 7392 +- 397 Pa,
  # phi = 31.35 +- 0.97 deg in 8792 s, both half-widths under the tolerance (measured,
  # docs/physics.md). Those were cells pressed from all sides; on the bed's path 18 cells
  # scattered as much or more (sd 1380-2010 Pa at 1 kPa, 2300-2860 at 10, at 60-65 kPa)
  # and cost 184 s a cell; there the 53 read c = 7093 +- 287 Pa, phi = 32.86 +- 0.68 deg in
  # 8265 s (measured, docs/physics.md, "The loop on the bed's path")
  liggghts_specimens_per_stress: [20, 3, 30]

liggghts_soil:                    # the bin's soil in LIGGGHTS: hooke/hysteresis + EPSD rolling springs
  # Calibrated in the target's own test, the periodic triaxial cell of the `triaxial` section,
  # on the bed's path. This soil's strength follows how it was pressed: cells pressed from
  # all sides at 40 kPa and loaded along z, where this config calibrated it before (c = 7392
  # +- 397 Pa, phi = 31.35 +- 0.97 deg through 53 cells), read c = 4555 +- 308 Pa, phi =
  # 34.53 +- 0.92 deg pressed as the plate presses the bed and loaded along x, so the bed did
  # not hold the calibrated soil. On that path the plasticity depth and the rolling friction
  # do not reach the target (x 0.7-1.5 of this depth read c = 3353-4555 Pa; rolling friction
  # 0.42 moved phi by +0.2 +- 1.6 deg), while the compaction stress sets c and the sliding
  # friction phi: 80 kPa read c = 8113 +- 559 Pa at friction 0.45 (phi 34.03 +- 1.41 deg) and
  # phi = 30.39 +- 1.95 deg at 0.30 (nine cells each); 18 cells at 65 kPa, friction 0.345 read
  # c = 7786 +- 695 Pa, phi = 31.35 +- 1.89 deg, and at 60 kPa, 0.38 c = 6573 +- 744 Pa, phi
  # = 33.71 +- 2.04 deg; here, 62 kPa and 0.36, where a plane through those points put the
  # target, c = 7217 +- 379 Pa, phi = 32.14 +- 1.04 deg: the loop starts there, and its 53
  # cells converged in round 0 on c = 7093 +- 287 Pa, phi = 32.86 +- 0.68 deg (measured,
  # docs/physics.md, "The compaction as the lever", "The loop on the bed's path").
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

study:                            # Figs. 12-14: rake x speed at 20 cm; Fig. 11: 12 cm, 3.6 m/s
  rake_deg: [5, 10, 15, 20, 25, 30]
  speed_m_s: [2.0, 2.5, 3.0, 3.5, 4.0]
  depth_m: [0.20]
  validation:
    rake_deg: 15
    speed_m_s: 3.6
    depth_m: 0.12
    # eight beds, two more than the grid's six, for this pass alone: with the beds' density
    # read in their interior (9b33add) its 95 % interval was 12.3 % of its mean on five beds
    # (9.03 +- 1.11 kN) and 8.1 % on eight (9.47 +- 0.77 kN); each bed and its pass take
    # about 105 s of engine time (measured)
    replicates: 8
  # six settled beds (packing seeds 1-6): every pass runs on each; rake angles are compared
  # on the same bed (paired differences, and the beds as blocks). Beds answer the rake
  # differently: on the soil calibrated on the bed's path, beds 1-3 read +29.0 +- 17.2 N per
  # deg as blocks but +29.0 +- 40.4 (p = 0.09) taken as a sample of the soil's beds (2 dof);
  # beds 1-6 read +21.6 +- 16.5 that way (p = 0.02, 5 dof; measured, README). Each bed adds
  # 30 passes, about 1300 s of engine time.
  replicates: 6

passes:
  output_interval_s: 1.0e-3       # 1 kHz force record
  vtk_interval_s: 0

engines:
  yade_threads: 1
  liggghts_ranks: 1
  time_limit_s: 7200
