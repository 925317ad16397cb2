# Tool passes through the settled bin (LIGGGHTS), one job per study condition and replicate,
# then the draft table, pooled over replicates. Every pass of a replicate reads its bed's
# restart: each bin is settled once (per swept soil value).
from analysis.draft import tabulate_drafts, write_pass_draft
from soil_bin.passes import run_pass


rule run_pass:
    input:
        mesh=tool_mesh,
        packing=lambda wildcards: f"{pass_bed(wildcards)}/packing.json",
        material=PLAN.material("liggghts"),
        restart=lambda wildcards: f"{pass_bed(wildcards)}/settled.restart",
    output:
        stl=f"{OUT}/passes/{{condition}}/{{replicate}}/tool.stl",
        placement=f"{OUT}/passes/{{condition}}/{{replicate}}/tool.json",
        deck=f"{OUT}/passes/{{condition}}/{{replicate}}/pass.in",
        context=f"{OUT}/passes/{{condition}}/{{replicate}}/pass.in.context.json",
        force=f"{OUT}/passes/{{condition}}/{{replicate}}/force.txt",
        # snapshots are large and only the pictures read them: kept until those are drawn
        snapshot=temp(f"{OUT}/passes/{{condition}}/{{replicate}}/snapshot.txt"),
        contacts=temp(f"{OUT}/passes/{{condition}}/{{replicate}}/contacts.txt"),
        provenance=f"{OUT}/passes/{{condition}}/{{replicate}}/provenance.json",
    params:
        setup=lambda wildcards: PLAN.pass_setup(wildcards.condition),
        seed=lambda wildcards: PLAN.seeds[wildcards.replicate],
    log:
        prepare=f"{OUT}/logs/run_pass/{{condition}}/{{replicate}}.prepare.log",
        engine=f"{OUT}/logs/run_pass/{{condition}}/{{replicate}}.log",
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
        run_pass({**input, **output}, {**log}, **params, time_limit_s=TIME_LIMIT_S, ranks=resources.tasks, launcher=resources.mpi_launcher)


rule pass_draft:
    input:
        force=rules.run_pass.output.force,
        tool=rules.run_pass.output.stl,
        snapshot=rules.run_pass.output.snapshot,
        context=rules.run_pass.output.context,
    output:
        summary=f"{OUT}/passes/{{condition}}/{{replicate}}/draft.json",
    params:
        condition=lambda wildcards: {**PLAN.conditions[wildcards.condition], "seed": PLAN.seeds[wildcards.replicate]},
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
            input.snapshot,
            input.context,
            output.summary,
            condition=params.condition,
            bin_length=params.bin_length,
            sphere_diameter=params.diameter,
        )


rule draft_table:
    input:
        [f"{OUT}/passes/{name}/{replicate}/draft.json" for name, replicate in PLAN.passes],
    output:
        table=f"{OUT}/passes/draft.csv",
        passes=f"{OUT}/passes/passes.csv",
    params:
        swept=PLAN.swept,
    log:
        f"{OUT}/logs/draft_table.log",
    run:
        logged(log[0], rule, tabulate_drafts, input, output.table, output.passes, swept=params.swept)
