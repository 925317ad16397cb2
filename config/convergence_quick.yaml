# What the coarse spheres and the time step cost, in the quick case's bin: its calibrated soil
# (shared with config/quick.yaml, made once) at three sphere sizes and two time steps.
seed: 1

particles:
  radius_min_m: 0.02344
  radius_max_m: 0.03907
  size_classes: 2
  density_kg_m3: 3080

contact:
  normal_stiffness_n_m: 1.0e+6
  shear_stiffness_n_m: 2.5e+5      # Ks/Kn = 0.25, see config/paper.yaml
  friction: 0.3
  local_damping: 0.3
  viscous_damping_normal: 0.2
  viscous_damping_shear: 0.2
  tool_friction: 0.6
  rolling_resistance: 0.3
  rolling_stiffness_ratio: 2.0

bond:                             # Table 3 parallel bond, "heavy soil"
  radius_multiplier: 1.0          # pb_rad
  normal_stiffness_pa_m: 3.0e+5   # pb_kn
  shear_stiffness_pa_m: 3.0e+2    # pb_ks
  normal_strength_pa: 1.0e+5      # pb_nstren
  shear_strength_pa: 1.0e+3       # pb_sstren

soil:
  bulk_density_kg_m3: 1850

bin:                              # long enough for a steady stretch of a pass
  length_m: 1.6                   # the calibrated soil fails up to 0.42 m ahead of the tool (measured)
  width_m: 0.45
  height_m: 0.4
  soil_depth_m: 0.32

fill:                             # automatic time step (timestep_safety 0.1 by default)
  insertion_volume_fraction: 0.3
  settle_kinetic_energy_j: 1.0e-4
  max_settle_time_s: 2.0
  check_interval_s: 0.05

triaxial:
  specimen_particles: 150
  confining_pressures_pa: [10000, 40000]
  strain_rate_1_s: 0.025
  max_axial_strain: 0.15
  # YADE's specimen stops once sigma1 has fallen 20 % below its peak, as ASTM D4767 allows
  # (the LIGGGHTS cell runs on to 15 %)
  yade_stop_after_drop: 0.2
  boundary: periodic              # as config/quick.yaml
  consolidation_friction: 0.1

shear_box:
  specimen_particles: 300       # fewer leave the LIGGGHTS shear box too noisy to calibrate on
  lid_servo: auto               # as config/quick.yaml
  # the bin's soil is calibrated at the stresses the passes work at (8-14 cm deep: about
  # 1.5-2.5 kPa vertical), as in config/paper.yaml (paper Table 2: 1 and 10 kPa)
  normal_stresses_pa: [1000, 4000, 10000]
  shear_velocity_m_s: 0.02
  max_shear_displacement: 0.1
  # YADE's box stops once tau has fallen 20 % below its peak (the LIGGGHTS box shears on)
  yade_stop_after_drop: 0.2
  max_inertial_number: 1.0e-2   # as config/quick.yaml

calibration:
  target:
    strength:
      cohesion_pa: 7065
      friction_angle_deg: 32
  friction_angle_tolerance_deg: 1.0
  cohesion_tolerance_fraction: 0.1
  max_iterations: 4
  # as config/quick.yaml (the two share their calibrations)
  start:
    friction: 0.25
    strength_scale: 32.0

liggghts_soil:                    # the bin's soil in LIGGGHTS: hooke/hysteresis + CDT rolling friction
  # The calibration starts here and scales the plasticity depth (and sets the friction)
  # until the LIGGGHTS shear box gives the target's c and phi; as config/quick.yaml (the two
  # share their calibrations)
  friction: 0.03
  # Plastic range of a contact as a fraction of 2 R*. A contact pressed past it holds a
  # pull-off of kc Kn / (kc + Kn) * plasticity_depth * 2 R*; one pressed less holds less.
  plasticity_depth: 0.02429
  adhesion_stiffness_ratio: 1.0   # kc / Kn
  # The bed (a plate on its surface), each shear-box specimen (its lid) and the triaxial
  # check's cells (cell_compaction: plate, as the plate presses the bed; loaded along x, as
  # the tool pushes it: the defaults) are pressed at this stress and unloaded before use.
  compaction_stress_pa: 20000
  max_iterations: 4

tool:
  geometry:
    rake_deg: 15
    wing_span_m: 0.20
    wing_angle_deg: 70
    wing_chord_m: 0.06
    thickness_m: 0.008
    shank_width_m: 0.04
    shank_thickness_m: 0.025
    shank_height_m: 0.40
    shank_rake_deg: 10

study:                            # one condition, the quick case's deeper pass
  rake_deg: [15]
  speed_m_s: [3.0]
  depth_m: [0.14]
  sweep:
    # the bin's spheres at 1, 0.75 and 0.5 times the paper's radii
    particles.radius_scale: [1.0, 0.75, 0.5]
    # the automatic step (timestep_safety 0.1 of the contact duration) and half of it; scaled
    # with the spheres (tests/test_config.py keeps the first the automatic one)
    fill.timestep_s: [9.055052e-05, 4.527526e-05]

passes:
  output_interval_s: 1.0e-3
  vtk_interval_s: 0

engines:
  time_limit_s: 3600               # the smallest spheres at the half step take longest
