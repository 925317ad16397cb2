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
  shear_stiffness_n_m: 1.0e+3     # Ks
  friction: 0.3                   # between particles
  local_damping: 0.3              # "Coulomb damping" 0.3
  viscous_damping_normal: 0.2
  viscous_damping_shear: 0.2
  tool_friction: 0.6              # between particle and sweep

soil:
  bulk_density_kg_m3: 1850

bin:                              # 2 m x 1 m x 0.8 m soil bin
  length_m: 2.0
  width_m: 1.0
  height_m: 0.8
  soil_depth_m: 0.8

fill:
  timestep_s: 4.0e-5              # Table 3
  insertion_volume_fraction: 0.3
  settle_kinetic_energy_j: 1.0e-4
  max_settle_time_s: 4.0
  check_interval_s: 0.05

triaxial:
  specimen_particles: 600
  confining_pressures_pa: [10000, 20000, 40000]
  strain_rate_1_s: 0.02
  max_axial_strain: 0.15

engines:
  yade_threads: 1
  liggghts_ranks: 1
  time_limit_s: 7200
