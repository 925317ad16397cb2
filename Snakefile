# DEM soil-tillage workflow: config -> rendered engine inputs -> engine runs -> tables -> figures -> report.
# Run: .venv/bin/snakemake --cores all --configfile config/quick.yaml   (default: config/paper.yaml)
from snakemake.utils import min_version

min_version("9.0")


include: "workflows/common.smk"
include: "workflows/meshes.smk"
include: "workflows/soil_bin.smk"
include: "workflows/passes.smk"
include: "workflows/calibration.smk"
include: "workflows/shear_box.smk"
include: "workflows/liggghts_triaxial.smk"
include: "workflows/size_study.smk"
include: "workflows/figures.smk"
include: "workflows/summary.smk"
include: "workflows/study.smk"


# Bookkeeping and pictures: seconds of Python each. On a cluster they run where Snakemake runs
# instead of waiting in the queue between the engine jobs they sit between.
localrules:
    all,
    calibration_start,
    calibration_propose,
    triaxial_strength,
    liggghts_strength,
    calibration_fit,
    calibration_result,
    shear_box_fit,
    liggghts_triaxial_fit,
    size_fit,
    size_study,
    draft_table,
    study_tables,
    summary,
    report,


rule all:
    input:
        PLAN.final_outputs(),
    default_target: True
