"""The virtual tests the calibrations and the size study run, by name: the one vocabulary
that the config's checks, the plan and the size study share."""

# virtual test -> (engine, config section, its stresses' key, the stress's run-name key)
TESTS = {
    "yade_triaxial": ("yade", "triaxial", "confining_pressures_pa", "sigma3_pa"),
    "yade_shear_box": ("yade", "shear_box", "normal_stresses_pa", "sigma_n_pa"),
    "liggghts_shear_box": ("liggghts", "shear_box", "normal_stresses_pa", "sigma_n_pa"),
    "liggghts_triaxial": ("liggghts", "triaxial", "confining_pressures_pa", "sigma3_pa"),
}


# the triaxial section's own count for the LIGGGHTS cell, when its soil needs a larger cell
# than YADE's bonded specimen
CELL_PARTICLES = "liggghts_specimen_particles"
# the triaxial section's own time step for the LIGGGHTS cell (a fraction of the contact time,
# as fill.timestep_safety), where it may run at another step than the bin
CELL_TIMESTEP = "liggghts_timestep_safety"
# the triaxial and shear_box sections' end of loading past the peak, which YADE's specimen
# and box alone apply
YADE_STOP = "yade_stop_after_drop"
# the shear_box section's count of YADE boxes at each normal stress in the check of the
# calibrated material
YADE_BOX_CHECKS = "yade_check_specimens_per_stress"
# the calibration section's own specimen counts of each engine's calibration, one per stress
# of its test, where it takes other counts than calibration.specimens_per_stress
ENGINE_SPECIMENS = {"yade": "yade_specimens_per_stress",
                    "liggghts": "liggghts_specimens_per_stress"}


def section_of(config: dict, test: str) -> dict:
    """A virtual test's config section, with ``specimen_particles`` that test's own: the
    LIGGGHTS cell's is ``triaxial.liggghts_specimen_particles`` where it is given."""
    section = config[TESTS[test][1]]
    if test == "liggghts_triaxial" and CELL_PARTICLES in section:
        return {**section, "specimen_particles": section[CELL_PARTICLES]}
    return section


def calibration_test(config: dict, engine: str) -> str:
    """The virtual test an engine calibrates with: YADE's bonded triaxial; the LIGGGHTS shear
    box or triaxial cell (``liggghts_soil.calibration_test``)."""
    if engine == "yade":
        return "yade_triaxial"
    return f"liggghts_{config['liggghts_soil']['calibration_test']}"


def size_study_tests(config: dict) -> list[str]:
    """The tests a size study runs: those it names, or else each engine's calibration test
    and the YADE box (the YADE soil's check); none without a size study."""
    if "size_study" not in config:
        return []
    return config["size_study"].get(
        "tests", ["yade_triaxial", "yade_shear_box", calibration_test(config, "liggghts")])
