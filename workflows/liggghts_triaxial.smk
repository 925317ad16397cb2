# The bin's soil in a triaxial cell: the LIGGGHTS soil its shear box calibrated, tested the
# way the calibration target was measured (the check of calibration/liggghts_triaxial.py).
from calibration.liggghts_triaxial import run_liggghts_triaxial, tabulate_liggghts_triaxial


rule run_liggghts_triaxial:
    input:
        material=PLAN.material("liggghts"),
    output:
        deck=f"{OUT}/liggghts_triaxial/{{triaxial_run}}/triaxial.in",
        context=f"{OUT}/liggghts_triaxial/{{triaxial_run}}/triaxial.in.context.json",
        curve=f"{OUT}/liggghts_triaxial/{{triaxial_run}}/curve.txt",
        provenance=f"{OUT}/liggghts_triaxial/{{triaxial_run}}/provenance.json",
    params:
        setup=lambda wildcards: PLAN.liggghts_triaxial_setup(wildcards.triaxial_run),
        seed=lambda wildcards: PLAN.liggghts_triaxial_runs[wildcards.triaxial_run]["seed"],
    log:
        prepare=f"{OUT}/logs/run_liggghts_triaxial/{{triaxial_run}}.prepare.log",
        engine=f"{OUT}/logs/run_liggghts_triaxial/{{triaxial_run}}.log",
    benchmark:
        f"{OUT}/benchmarks/run_liggghts_triaxial/{{triaxial_run}}.tsv"
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=1000,
        mpi_launcher="mpirun",
    run:
        run_liggghts_triaxial({**input, **output}, {**log}, **params, time_limit_s=TIME_LIMIT_S, launcher=resources.mpi_launcher)


rule liggghts_triaxial_fit:
    input:
        curves=PLAN.liggghts_triaxial_files("curve.txt"),
        provenance=PLAN.liggghts_triaxial_files("provenance.json"),
    output:
        table=f"{OUT}/liggghts_triaxial/strength.csv",
        fit=f"{OUT}/liggghts_triaxial/fit.json",
    log:
        f"{OUT}/logs/liggghts_triaxial_fit.log",
    run:
        logged(log[0], rule, tabulate_liggghts_triaxial, list(zip(input.curves, input.provenance)), output.table, output.fit)
