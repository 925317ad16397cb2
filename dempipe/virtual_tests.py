"""The virtual tests the calibrations and the size study run, by name: the one vocabulary
that the config's checks, the plan and the size study share."""

# virtual test -> (engine, config section, its stresses' key, the stress's run-name key)
TESTS = {
    "yade_triaxial": ("yade", "triaxial", "confining_pressures_pa", "sigma3_pa"),
    "yade_shear_box": ("yade", "shear_box", "normal_stresses_pa", "sigma_n_pa"),
    "liggghts_shear_box": ("liggghts", "shear_box", "normal_stresses_pa", "sigma_n_pa"),
    "liggghts_triaxial": ("liggghts", "triaxial", "confining_pressures_pa", "sigma3_pa"),
}
