# Soil bin: render the LIGGGHTS fill deck, settle the bed, measure its packing.
from analysis.packing import tabulate_bed
from dempipe.contexts import fill_context
from dempipe.render import render_to
from dempipe.runner import run_engine

FILL_CONTEXT = fill_context(
    CFG["seed"], CFG["particles"], CFG["contact"], CFG["soil"], CFG["bin"], CFG["fill"]
)


rule render_fill:
    output:
        deck=f"{OUT}/soil_bin/fill.in",
    params:
        context=FILL_CONTEXT,
    log:
        f"{OUT}/logs/render_fill.log",
    run:
        render_to("liggghts/fill.in.j2", params.context, output.deck)


rule fill_bin:
    input:
        deck=rules.render_fill.output.deck,
    output:
        particles=f"{OUT}/soil_bin/particles.txt",
        restart=f"{OUT}/soil_bin/settled.restart",
        provenance=f"{OUT}/soil_bin/fill.provenance.json",
    params:
        context=FILL_CONTEXT,
        seed=CFG["seed"],
        ranks=CFG["engines"]["liggghts_ranks"],
    log:
        f"{OUT}/logs/fill_bin.log",
    benchmark:
        f"{OUT}/benchmarks/fill_bin.tsv"
    resources:
        runtime=max(1, int(TIME_LIMIT_S // 60)),
        mem_mb=2000,
        tasks=CFG["engines"]["liggghts_ranks"],
    run:
        run_engine(
            "liggghts",
            input.deck,
            outputs={
                params.context["particles_file"]: output.particles,
                params.context["restart_file"]: output.restart,
            },
            log_path=log[0],
            provenance_path=output.provenance,
            parameters=params.context,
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
