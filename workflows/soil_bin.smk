# Soil bin: fill and settle (LIGGGHTS), measure the packing, correct the solid density so the
# bed has the target bulk density, measure again. Every pass starts from the corrected bed.
from analysis.packing import tabulate_bed
from dempipe.contexts import fill_context
from dempipe.soil_bin import render_densify
from dempipe.stage import render_input, run_input


rule render_fill:
    output:
        deck=f"{OUT}/soil_bin/fill/fill.in",
        context=f"{OUT}/soil_bin/fill/fill.in.context.json",
    params:
        context=fill_context(
            CFG["seed"], CFG["particles"], CFG["contact"], CFG["soil"], CFG["bin"], CFG["fill"]
        ),
    log:
        f"{OUT}/logs/render_fill.log",
    run:
        render_input("liggghts/fill.in.j2", params.context, output.deck)


rule fill_bin:
    input:
        deck=rules.render_fill.output.deck,
        context=rules.render_fill.output.context,
    output:
        particles=f"{OUT}/soil_bin/fill/particles.txt",
        restart=f"{OUT}/soil_bin/fill/settled.restart",
        provenance=f"{OUT}/soil_bin/fill/provenance.json",
    params:
        seed=CFG["seed"],
        ranks=CFG["engines"]["liggghts_ranks"],
    log:
        f"{OUT}/logs/fill_bin.log",
    benchmark:
        f"{OUT}/benchmarks/fill_bin.tsv"
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=2000,
        tasks=CFG["engines"]["liggghts_ranks"],
    run:
        run_input(
            "liggghts",
            input.deck,
            outputs={"particles_file": output.particles, "restart_file": output.restart},
            log_path=log[0],
            provenance_path=output.provenance,
            seed=params.seed,
            time_limit_s=TIME_LIMIT_S,
            ranks=params.ranks,
        )


rule bin_packing:
    input:
        particles=f"{OUT}/soil_bin/{{bed}}/particles.txt",
    output:
        summary=f"{OUT}/soil_bin/{{bed}}/packing.json",
        profile=f"{OUT}/soil_bin/{{bed}}/solid_fraction_profile.csv",
    params:
        length=CFG["bin"]["length_m"],
        width=CFG["bin"]["width_m"],
        target=CFG["soil"]["bulk_density_kg_m3"],
        slice_height=CFG["particles"]["radius_min_m"],
    log:
        f"{OUT}/logs/bin_packing/{{bed}}.log",
    run:
        tabulate_bed(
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
        packing=f"{OUT}/soil_bin/fill/packing.json",
    output:
        deck=f"{OUT}/soil_bin/corrected/densify.in",
        context=f"{OUT}/soil_bin/corrected/densify.in.context.json",
    params:
        particles=CFG["particles"],
        contact=CFG["contact"],
        bin=CFG["bin"],
        fill=CFG["fill"],
        target=CFG["soil"]["bulk_density_kg_m3"],
    log:
        f"{OUT}/logs/render_densify.log",
    run:
        render_densify(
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
        particles=f"{OUT}/soil_bin/corrected/particles.txt",
        restart=f"{OUT}/soil_bin/corrected/settled.restart",
        provenance=f"{OUT}/soil_bin/corrected/provenance.json",
    params:
        seed=CFG["seed"],
        ranks=CFG["engines"]["liggghts_ranks"],
    log:
        f"{OUT}/logs/densify_bin.log",
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=2000,
        tasks=CFG["engines"]["liggghts_ranks"],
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
            ranks=params.ranks,
        )
