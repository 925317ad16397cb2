# Triaxial compression in YADE, one job per confining pressure, then a table over pressures.
from calibration.triaxial import tabulate_runs, write_run_summary
from dempipe.render import render_to
from dempipe.runner import run_engine


rule render_triaxial:
    output:
        script=f"{OUT}/triaxial/{{pressure}}/triaxial.py",
    params:
        context=triaxial_params,
    log:
        f"{OUT}/logs/render_triaxial/{{pressure}}.log",
    run:
        render_to("yade/triaxial.py.j2", params.context, output.script)


rule run_triaxial:
    input:
        script=rules.render_triaxial.output.script,
    output:
        curve=f"{OUT}/triaxial/{{pressure}}/curve.csv",
        provenance=f"{OUT}/triaxial/{{pressure}}/provenance.json",
    params:
        context=triaxial_params,
        seed=CFG["seed"],
        threads=CFG["engines"]["yade_threads"],
    log:
        f"{OUT}/logs/run_triaxial/{{pressure}}.log",
    benchmark:
        f"{OUT}/benchmarks/run_triaxial/{{pressure}}.tsv"
    threads: CFG["engines"]["yade_threads"]
    resources:
        runtime=max(1, int(TIME_LIMIT_S // 60)),
        mem_mb=1000,
    run:
        run_engine(
            "yade",
            input.script,
            outputs={params.context["curve_file"]: output.curve},
            log_path=log[0],
            provenance_path=output.provenance,
            parameters=params.context,
            seed=params.seed,
            time_limit_s=TIME_LIMIT_S,
            threads=params.threads,
        )


rule triaxial_run_summary:
    input:
        curve=rules.run_triaxial.output.curve,
        provenance=rules.run_triaxial.output.provenance,
    output:
        summary=f"{OUT}/triaxial/{{pressure}}/summary.json",
    log:
        f"{OUT}/logs/triaxial_run_summary/{{pressure}}.log",
    run:
        write_run_summary(input.curve, input.provenance, output.summary)


rule triaxial_table:
    input:
        triaxial_summaries,
    output:
        table=f"{OUT}/triaxial/strength.csv",
    log:
        f"{OUT}/logs/triaxial_table.log",
    run:
        tabulate_runs(input, output.table)
