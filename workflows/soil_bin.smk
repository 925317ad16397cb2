# Soil bin: fill and settle (LIGGGHTS) with the calibrated LIGGGHTS soil, measure the
# packing, correct the solid density so the bed has the target bulk density, measure again.
# One bed per replicate (packing seed) and swept soil value; every pass of that replicate and
# soil starts from it.
from dempipe.stage import run_input
from soil_bin.bed import render_densify, render_fill
from soil_bin.packing import tabulate_bed


rule render_fill:
    input:
        material=PLAN.material("liggghts"),
    output:
        deck=f"{OUT}/soil_bin/{{soil}}/fill/fill.in",
        context=f"{OUT}/soil_bin/{{soil}}/fill/fill.in.context.json",
        plate=f"{OUT}/soil_bin/{{soil}}/fill/plate.stl",
    params:
        seed=lambda wildcards: PLAN.beds[wildcards.soil]["seed"],
        particles=lambda wildcards: bed_config(wildcards)["particles"],
        contact=lambda wildcards: bed_config(wildcards)["contact"],
        soil=lambda wildcards: bed_config(wildcards)["soil"],
        bin=CFG["bin"],
        fill=lambda wildcards: bed_config(wildcards)["fill"],
    log:
        f"{OUT}/logs/render_fill/{{soil}}.log",
    run:
        logged(
            log[0],
            rule,
            render_fill,
            input.material,
            output.deck,
            seed=params.seed,
            particles=params.particles,
            contact=params.contact,
            soil=params.soil,
            bin_cfg=params.bin,
            fill=params.fill,
        )


rule fill_bin:
    input:
        deck=rules.render_fill.output.deck,
        context=rules.render_fill.output.context,
        plate=rules.render_fill.output.plate,
    output:
        particles=f"{OUT}/soil_bin/{{soil}}/fill/particles.txt",
        restart=f"{OUT}/soil_bin/{{soil}}/fill/settled.restart",
        provenance=f"{OUT}/soil_bin/{{soil}}/fill/provenance.json",
    params:
        seed=lambda wildcards: PLAN.beds[wildcards.soil]["seed"],
    log:
        f"{OUT}/logs/fill_bin/{{soil}}.log",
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
        run_input(
            "liggghts",
            input.deck,
            outputs={"particles_file": output.particles, "restart_file": output.restart},
            inputs={"plate_file": input.plate},
            log_path=log[0],
            provenance_path=output.provenance,
            seed=params.seed,
            time_limit_s=TIME_LIMIT_S,
            ranks=resources.tasks,
            launcher=resources.mpi_launcher,
        )


rule bin_packing:
    input:
        particles=f"{OUT}/soil_bin/{{soil}}/{{bed}}/particles.txt",
    output:
        summary=f"{OUT}/soil_bin/{{soil}}/{{bed}}/packing.json",
        profile=f"{OUT}/soil_bin/{{soil}}/{{bed}}/solid_fraction_profile.csv",
    params:
        length=CFG["bin"]["length_m"],
        width=CFG["bin"]["width_m"],
        target=lambda wildcards: bed_config(wildcards)["soil"]["bulk_density_kg_m3"],
        slice_height=lambda wildcards: bed_config(wildcards)["particles"]["radius_min_m"],
    log:
        f"{OUT}/logs/bin_packing/{{soil}}/{{bed}}.log",
    run:
        logged(
            log[0],
            rule,
            tabulate_bed,
            input.particles,
            output.summary,
            output.profile,
            length=params.length,
            width=params.width,
            target_bulk_density=params.target,
            slice_height=params.slice_height,
        )


rule render_densify:
    input:
        material=PLAN.material("liggghts"),
        packing=f"{OUT}/soil_bin/{{soil}}/fill/packing.json",
    output:
        deck=f"{OUT}/soil_bin/{{soil}}/corrected/densify.in",
        context=f"{OUT}/soil_bin/{{soil}}/corrected/densify.in.context.json",
    params:
        particles=lambda wildcards: bed_config(wildcards)["particles"],
        contact=lambda wildcards: bed_config(wildcards)["contact"],
        bin=CFG["bin"],
        fill=lambda wildcards: bed_config(wildcards)["fill"],
        target=lambda wildcards: bed_config(wildcards)["soil"]["bulk_density_kg_m3"],
    log:
        f"{OUT}/logs/render_densify/{{soil}}.log",
    run:
        logged(
            log[0],
            rule,
            render_densify,
            input.material,
            input.packing,
            output.deck,
            particles=params.particles,
            contact=params.contact,
            bin_cfg=params.bin,
            fill=params.fill,
            target_bulk_density=params.target,
        )


rule densify_bin:
    input:
        deck=rules.render_densify.output.deck,
        context=rules.render_densify.output.context,
        restart=rules.fill_bin.output.restart,
    output:
        particles=f"{OUT}/soil_bin/{{soil}}/corrected/particles.txt",
        restart=f"{OUT}/soil_bin/{{soil}}/corrected/settled.restart",
        provenance=f"{OUT}/soil_bin/{{soil}}/corrected/provenance.json",
    params:
        seed=lambda wildcards: PLAN.beds[wildcards.soil]["seed"],
    log:
        f"{OUT}/logs/densify_bin/{{soil}}.log",
    threads: CFG["engines"]["liggghts_ranks"]
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=2000,
        # MPI ranks and how to start them: the profile may set both (profiles/slurm)
        tasks=CFG["engines"]["liggghts_ranks"],
        mpi_launcher="mpirun",
    run:
        run_input(
            "liggghts",
            input.deck,
            outputs={"particles_file": output.particles, "restart_file": output.restart},
            inputs={"restart_in": input.restart},
            log_path=log[0],
            provenance_path=output.provenance,
            seed=params.seed,
            time_limit_s=TIME_LIMIT_S,
            ranks=resources.tasks,
            launcher=resources.mpi_launcher,
        )
