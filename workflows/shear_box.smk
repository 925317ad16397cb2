# Direct shear box in YADE: with the calibrated material, one job per normal stress (the
# check), and on the starting soil at the size study's specimen sizes (shear_box/start/...).
from calibration.iteration import read_micro
from calibration.shear_box import render_shear_box, tabulate_shear
from dempipe.stage import run_input


rule render_shear_box:
    input:
        micro=box_micro,
    output:
        script=f"{OUT}/shear_box/{{box_run}}/shear_box.py",
        context=f"{OUT}/shear_box/{{box_run}}/shear_box.py.context.json",
    params:
        seed=lambda wildcards: PLAN.box_runs[wildcards.box_run]["seed"],
        particles=CFG["particles"],
        contact=CFG["contact"],
        bond=CFG["bond"],
        shear_box=lambda wildcards: sized(CFG["shear_box"], PLAN.box_runs[wildcards.box_run]),
        triaxial=CFG["triaxial"],
        stress=lambda wildcards: PLAN.box_runs[wildcards.box_run]["stress"],
    log:
        f"{OUT}/logs/render_shear_box/{{box_run}}.log",
    run:
        logged(
            log[0],
            rule,
            render_shear_box,
            read_micro(input.micro),
            output.script,
            seed=params.seed,
            particles=params.particles,
            contact=params.contact,
            bond=params.bond,
            shear_box=params.shear_box,
            triaxial=params.triaxial,
            normal_stress=params.stress,
        )


rule run_shear_box:
    input:
        script=rules.render_shear_box.output.script,
        context=rules.render_shear_box.output.context,
    output:
        curve=f"{OUT}/shear_box/{{box_run}}/shear.csv",
        provenance=f"{OUT}/shear_box/{{box_run}}/provenance.json",
    params:
        seed=lambda wildcards: PLAN.box_runs[wildcards.box_run]["seed"],
    log:
        f"{OUT}/logs/run_shear_box/{{box_run}}.log",
    benchmark:
        f"{OUT}/benchmarks/run_shear_box/{{box_run}}.tsv"
    threads: CFG["engines"]["yade_threads"]
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=1000,
    run:
        run_input(
            "yade",
            input.script,
            outputs={"curve_file": output.curve},
            log_path=log[0],
            provenance_path=output.provenance,
            seed=params.seed,
            time_limit_s=TIME_LIMIT_S,
            threads=threads,
        )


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
            [(PLAN.normal_stresses[name], input[name]) for name in PLAN.normal_stresses],
            output.table,
            output.fit,
        )
