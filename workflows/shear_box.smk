# Direct shear box in YADE: with the calibrated material, one job per normal stress and seed
# (the check), and on the starting soil at the size study's specimen sizes (shear_box/start/...).
from calibration.shear_box import run_shear_box, tabulate_shear


rule run_shear_box:
    input:
        micro=box_micro,
    output:
        script=f"{OUT}/shear_box/{{box_run}}/shear_box.py",
        context=f"{OUT}/shear_box/{{box_run}}/shear_box.py.context.json",
        curve=f"{OUT}/shear_box/{{box_run}}/shear.csv",
        provenance=f"{OUT}/shear_box/{{box_run}}/provenance.json",
    params:
        setup=lambda wildcards: PLAN.box_setup(wildcards.box_run),
        seed=lambda wildcards: PLAN.box_runs[wildcards.box_run]["seed"],
    log:
        prepare=f"{OUT}/logs/run_shear_box/{{box_run}}.prepare.log",
        engine=f"{OUT}/logs/run_shear_box/{{box_run}}.log",
    benchmark:
        f"{OUT}/benchmarks/run_shear_box/{{box_run}}.tsv"
    threads: CFG["engines"]["yade_threads"]
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=1000,
    run:
        run_shear_box({**input, **output}, {**log}, **params, time_limit_s=TIME_LIMIT_S, threads=threads)


rule shear_box_fit:
    input:
        unpack(shear_curves),
    output:
        table=f"{OUT}/shear_box/strength.csv",
        fit=f"{OUT}/shear_box/fit.json",
    log:
        f"{OUT}/logs/shear_box_fit.log",
    run:
        logged(
            log[0],
            rule,
            tabulate_shear,
            [(info["stress"], info["seed"], input[name]) for name, info in PLAN.box_checks.items()],
            output.table,
            output.fit,
            engine="yade",
        )
