# Soil bin: render the LIGGGHTS fill deck, settle the bed, measure its packing.
from analysis.packing import tabulate_bed
from dempipe.contexts import fill_context
from dempipe.stage import render_input, run_input


rule render_fill:
    output:
        deck=f"{OUT}/soil_bin/fill.in",
        context=f"{OUT}/soil_bin/fill.in.context.json",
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
        particles=f"{OUT}/soil_bin/particles.txt",
        restart=f"{OUT}/soil_bin/settled.restart",
        provenance=f"{OUT}/soil_bin/fill.provenance.json",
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
        particles=rules.fill_bin.output.particles,
    output:
        summary=f"{OUT}/soil_bin/packing.json",
        profile=f"{OUT}/soil_bin/solid_fraction_profile.csv",
    params:
        length=CFG["bin"]["length_m"],
        width=CFG["bin"]["width_m"],
        target=CFG["soil"]["bulk_density_kg_m3"],
        slice_height=CFG["particles"]["radius_min_m"],
    log:
        f"{OUT}/logs/bin_packing.log",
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
