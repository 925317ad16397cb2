# Soil bin: fill and settle (LIGGGHTS) with the calibrated LIGGGHTS soil and measure the
# packing (one job), correct the solid density so the bed has the target bulk density and
# measure again (another).
# One bed per replicate (packing seed) and swept soil value; every pass of that replicate and
# soil starts from it.
from soil_bin.bed import correct_bed, fill_bed


rule fill_bin:
    input:
        material=PLAN.material("liggghts"),
    output:
        deck=f"{OUT}/soil_bin/{{soil}}/fill/fill.in",
        context=f"{OUT}/soil_bin/{{soil}}/fill/fill.in.context.json",
        plate=f"{OUT}/soil_bin/{{soil}}/fill/plate.stl",
        particles=f"{OUT}/soil_bin/{{soil}}/fill/particles.txt",
        restart=f"{OUT}/soil_bin/{{soil}}/fill/settled.restart",
        provenance=f"{OUT}/soil_bin/{{soil}}/fill/provenance.json",
        packing=f"{OUT}/soil_bin/{{soil}}/fill/packing.json",
        profile=f"{OUT}/soil_bin/{{soil}}/fill/solid_fraction_profile.csv",
    params:
        setup=lambda wildcards: PLAN.bed_setup(wildcards.soil),
        seed=lambda wildcards: PLAN.beds[wildcards.soil]["seed"],
    log:
        prepare=f"{OUT}/logs/fill_bin/{{soil}}.prepare.log",
        engine=f"{OUT}/logs/fill_bin/{{soil}}.log",
    benchmark:
        f"{OUT}/benchmarks/fill_bin/{{soil}}.tsv"
    threads: CFG["engines"]["liggghts_ranks"]
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=2000,
        # MPI ranks and how to start them: the profile may set both (profiles/slurm)
        tasks=CFG["engines"]["liggghts_ranks"],
        mpi_launcher="mpirun",
    run:
        fill_bed({**input, **output}, {**log}, **params, time_limit_s=TIME_LIMIT_S, ranks=resources.tasks, launcher=resources.mpi_launcher)


rule densify_bin:
    input:
        material=PLAN.material("liggghts"),
        fill_packing=rules.fill_bin.output.packing,
        fill_restart=rules.fill_bin.output.restart,
    output:
        deck=f"{OUT}/soil_bin/{{soil}}/corrected/densify.in",
        context=f"{OUT}/soil_bin/{{soil}}/corrected/densify.in.context.json",
        particles=f"{OUT}/soil_bin/{{soil}}/corrected/particles.txt",
        restart=f"{OUT}/soil_bin/{{soil}}/corrected/settled.restart",
        provenance=f"{OUT}/soil_bin/{{soil}}/corrected/provenance.json",
        packing=f"{OUT}/soil_bin/{{soil}}/corrected/packing.json",
        profile=f"{OUT}/soil_bin/{{soil}}/corrected/solid_fraction_profile.csv",
    params:
        setup=lambda wildcards: PLAN.bed_setup(wildcards.soil),
        seed=lambda wildcards: PLAN.beds[wildcards.soil]["seed"],
    log:
        prepare=f"{OUT}/logs/densify_bin/{{soil}}.prepare.log",
        engine=f"{OUT}/logs/densify_bin/{{soil}}.log",
    benchmark:
        f"{OUT}/benchmarks/densify_bin/{{soil}}.tsv"
    threads: CFG["engines"]["liggghts_ranks"]
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=2000,
        tasks=CFG["engines"]["liggghts_ranks"],
        mpi_launcher="mpirun",
    run:
        correct_bed({**input, **output}, {**log}, **params, time_limit_s=TIME_LIMIT_S, ranks=resources.tasks, launcher=resources.mpi_launcher)
