# The paper's case calibrated to its own Table 2 peaks (iteration 3: sigma1 = 5832 and 34945 Pa
# at sigma3 = 1 and 10 kPa, which give c = 722 Pa, phi = 31.9 deg, not Fig. 8's 7065 Pa; see
# docs/physics.md, "Table 2 contradicts itself"), at Table 2's stresses. Otherwise
# config/paper.yaml. Results land in results/paper_table2/. Converged means c within +- 500 Pa
# (10 % of 722 Pa would be 72 Pa, finer than a fit through 18 specimens resolves: the
# calibration loop's floor) and phi within +- 1 deg. Run whole at 55aabc6 with this config and
# the LIGGGHTS calibration's 18 boxes made before (each input rendered again hashed as its
# provenance says): 59 min 49 s on 2 cores, measured; README, "Table 2's own peaks".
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

triaxial:
  specimen_particles: 600
  confining_pressures_pa: [1000, 4000, 10000]   # Table 2's 1 and 10 kPa and one between
  strain_rate_1_s: 0.009          # as config/paper.yaml
  rate_with_pressure: equal_inertial_number
  max_axial_strain: 0.15
  # YADE's specimen stops once sigma1 has fallen 20 % below its peak, as ASTM D4767 allows
  # (the LIGGGHTS cell runs on to 15 %)
  yade_stop_after_drop: 0.2
  boundary: periodic              # as config/paper.yaml: porosity 1 - 1850/3080, no wall layer
  consolidation_friction: 0.1

shear_box:
  specimen_particles: 1600        # as config/paper.yaml: 10 largest diameters wide (ASTM D3080)
  normal_stresses_pa: [1000, 4000, 10000]
  shear_velocity_m_s: 0.00426     # as config/paper.yaml: I = 1.0e-3 at 1 kPa
  speed_with_stress: equal_inertial_number
  max_shear_displacement: 0.12
  # YADE's box stops once tau has fallen 20 % below its peak (the LIGGGHTS box shears on)
  yade_stop_after_drop: 0.2
  # At 0.01 m/s at every stress (I = 2.3e-3 at 1 kPa) this calibration had converged from
  # friction 0.313, depth 0.00085 (c = 717 +- 159 Pa, phi = 32.82 +- 0.93 deg); at these
  # speeds, from there, it did not in four rounds (docs/physics.md, "The paper's case,
  # measured").
  max_inertial_number: 1.0e-3

calibration:
  target:
    lab_triaxial:                 # Table 2, iteration 3
      sigma3_pa: [1000, 10000]
      sigma1_pa: [5832, 34945]
  friction_angle_tolerance_deg: 1.0
  cohesion_tolerance_fraction: 0.1
  max_iterations: 4
  # Where the YADE loop starts. One specimen per stress from friction 0.42, bonds x 5.3 read
  # c = 934 Pa, phi = 42.4 deg (weaker bonds than config/paper.yaml's, and phi rose by 10 deg),
  # the loop's next point c = 942 Pa, phi = 32.15 deg. With six specimens per stress the loop
  # went from there (0.2878, x 4.253: c = 752 +- 213 Pa, phi = 33.60 +- 0.83 deg) to here in
  # one round: c = 713 +- 278 Pa, phi = 31.67 +- 1.15 deg (measured). From here round 1
  # repeated those numbers to the last digit (18 runs, 12 min 26 s on 2 cores, measured); with
  # 4 and 10 kPa loaded at equal inertial number it reads c = 693 +- 297 Pa, phi = 31.91 +-
  # 1.22 deg (18 runs, 8 min 41 s on 2 cores, measured).
  start:
    friction: 0.26596744384036963
    strength_scale: 4.113592376653294
  specimens_per_stress: 6         # as config/paper.yaml

liggghts_soil:                    # the bin's soil in LIGGGHTS: hooke/hysteresis + CDT rolling friction
  # The calibration starts here and scales the plasticity depth (and sets the friction)
  # until the LIGGGHTS shear box gives the target's c and phi. At these speeds, from friction
  # 0.313, depth 0.00085, four rounds of the loop read phi = 33.43, 33.21, 34.25 and 29.25 deg
  # (c 570-1087 Pa); a plane through their c and phi, each linear in friction and log depth,
  # places this start, where one round, six specimens per stress, read c = 652 +- 229 Pa,
  # phi = 32.79 +- 1.36 deg (measured: docs/physics.md, "The paper's case, measured").
  friction: 0.2716
  # Plastic range of a contact as a fraction of 2 R*. A contact pressed past it holds a
  # pull-off of kc Kn / (kc + Kn) * plasticity_depth * 2 R*; one pressed less holds less.
  plasticity_depth: 0.0010389
  adhesion_stiffness_ratio: 1.0   # kc / Kn
  # The bed (a plate on its surface), each shear-box specimen (its lid) and the triaxial
  # check's cells (cell_compaction: plate, as the plate presses the bed; loaded along x, as
  # the tool pushes it: the defaults) are pressed at this stress and unloaded before use.
  compaction_stress_pa: 20000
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
    # four beds, not the paper config's five: on four its interval was already 6.4 % of its
    # mean (1.87 +- 0.12 kN, measured at 16d789b)
    replicates: 4
  replicates: 3                   # as config/paper.yaml: packing seeds 1, 2, 3

passes:
  output_interval_s: 1.0e-3       # 1 kHz force record
  vtk_interval_s: 0

engines:
  yade_threads: 1
  liggghts_ranks: 1
  time_limit_s: 7200
