# Tool passes through the settled bin (LIGGGHTS), one job per study condition and replicate,
# then the draft table, pooled over replicates. Every pass of a replicate reads its bed's
# restart: each bin is settled once (per swept soil value).
from analysis.draft import tabulate_drafts, write_pass_draft
from dempipe.stage import run_input
from soil_bin.passes import place_for_pass, render_pass


rule place_tool:
    input:
        mesh=tool_mesh,
        packing=lambda wildcards: f"{pass_bed(wildcards)}/packing.json",
    output:
        stl=f"{OUT}/passes/{{condition}}/{{replicate}}/tool.stl",
        placement=f"{OUT}/passes/{{condition}}/{{replicate}}/tool.json",
    params:
        bin=CFG["bin"],
        depth=lambda wildcards: PLAN.conditions[wildcards.condition]["depth_m"],
        gap=lambda wildcards: pass_config(wildcards)["particles"]["radius_max_m"],
    log:
        f"{OUT}/logs/place_tool/{{condition}}/{{replicate}}.log",
    run:
        logged(
            log[0],
            rule,
            place_for_pass,
            input.mesh, input.packing, output.stl, bin_cfg=params.bin, depth=params.depth, gap=params.gap
        )


rule render_pass:
    input:
        material=PLAN.material("liggghts"),
        stl=rules.place_tool.output.stl,
        placement=rules.place_tool.output.placement,
    output:
        deck=f"{OUT}/passes/{{condition}}/{{replicate}}/pass.in",
        context=f"{OUT}/passes/{{condition}}/{{replicate}}/pass.in.context.json",
    params:
        particles=lambda wildcards: pass_config(wildcards)["particles"],
        contact=lambda wildcards: pass_config(wildcards)["contact"],
        bin=CFG["bin"],
        fill=lambda wildcards: pass_config(wildcards)["fill"],
        passes=CFG["passes"],
        speed=lambda wildcards: PLAN.conditions[wildcards.condition]["speed_m_s"],
        end_clearance=lambda wildcards: 2 * pass_config(wildcards)["particles"]["radius_max_m"],
    log:
        f"{OUT}/logs/render_pass/{{condition}}/{{replicate}}.log",
    run:
        logged(
            log[0],
            rule,
            render_pass,
            input.material,
            input.stl,
            output.deck,
            particles=params.particles,
            contact=params.contact,
            bin_cfg=params.bin,
            fill=params.fill,
            passes=params.passes,
            speed=params.speed,
            end_clearance=params.end_clearance,
        )


rule run_pass:
    input:
        deck=rules.render_pass.output.deck,
        context=rules.render_pass.output.context,
        restart=lambda wildcards: f"{pass_bed(wildcards)}/settled.restart",
        tool=rules.place_tool.output.stl,
    output:
        force=f"{OUT}/passes/{{condition}}/{{replicate}}/force.txt",
        # snapshots are large and only the pictures read them: kept until those are drawn
        snapshot=temp(f"{OUT}/passes/{{condition}}/{{replicate}}/snapshot.txt"),
        contacts=temp(f"{OUT}/passes/{{condition}}/{{replicate}}/contacts.txt"),
        provenance=f"{OUT}/passes/{{condition}}/{{replicate}}/provenance.json",
    params:
        seed=lambda wildcards: PLAN.replicates[wildcards.replicate],
    log:
        f"{OUT}/logs/run_pass/{{condition}}/{{replicate}}.log",
    benchmark:
        f"{OUT}/benchmarks/run_pass/{{condition}}/{{replicate}}.tsv"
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
            outputs={
                "force_file": output.force,
                "snapshot_file": output.snapshot,
                "contacts_file": output.contacts,
            },
            inputs={"restart_file": input.restart, "tool_file": input.tool},
            log_path=log[0],
            provenance_path=output.provenance,
            seed=params.seed,
            time_limit_s=TIME_LIMIT_S,
            ranks=resources.tasks,
            launcher=resources.mpi_launcher,
        )


rule pass_draft:
    input:
        force=rules.run_pass.output.force,
        tool=rules.place_tool.output.stl,
    output:
        summary=f"{OUT}/passes/{{condition}}/{{replicate}}/draft.json",
    params:
        condition=lambda wildcards: {**PLAN.conditions[wildcards.condition], "seed": PLAN.replicates[wildcards.replicate]},
        bin_length=CFG["bin"]["length_m"],
        diameter=lambda wildcards: PLAN.mean_diameter_m(wildcards.condition),
    log:
        f"{OUT}/logs/pass_draft/{{condition}}/{{replicate}}.log",
    run:
        logged(
            log[0],
            rule,
            write_pass_draft,
            input.force,
            input.tool,
            output.summary,
            condition=params.condition,
            bin_length=params.bin_length,
            sphere_diameter=params.diameter,
        )


rule draft_table:
    input:
        [f"{OUT}/passes/{name}/{replicate}/draft.json" for name in PLAN.conditions for replicate in PLAN.replicates],
    output:
        table=f"{OUT}/passes/draft.csv",
        passes=f"{OUT}/passes/passes.csv",
    params:
        swept=PLAN.swept,
    log:
        f"{OUT}/logs/draft_table.log",
    run:
        logged(log[0], rule, tabulate_drafts, input, output.table, output.passes, swept=params.swept)
