# A small case for tests and a first look: the whole chain in well under a minute on 2 cores.
# Same physics as config/paper.yaml, smaller bin and specimen, shorter loading.
seed: 1

particles:
  radius_min_m: 0.02344
  radius_max_m: 0.03907
  size_classes: 2
  density_kg_m3: 3080

contact:
  normal_stiffness_n_m: 1.0e+6
  shear_stiffness_n_m: 1.0e+3
  friction: 0.3
  local_damping: 0.3
  viscous_damping_normal: 0.2
  viscous_damping_shear: 0.2
  tool_friction: 0.6

soil:
  bulk_density_kg_m3: 1850

bin:
  length_m: 0.5
  width_m: 0.35
  height_m: 0.4
  soil_depth_m: 0.32

fill:
  timestep_s: 4.0e-5
  insertion_volume_fraction: 0.3
  settle_kinetic_energy_j: 1.0e-4
  max_settle_time_s: 2.0
  check_interval_s: 0.05

triaxial:
  specimen_particles: 150
  confining_pressures_pa: [10000, 40000]
  strain_rate_1_s: 0.025
  max_axial_strain: 0.04

engines:
  time_limit_s: 600
