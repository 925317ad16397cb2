# Direct shear box in YADE with the calibrated material, one job per normal stress.
from calibration.shear_box import render_shear_box, tabulate_shear
from dempipe.stage import run_input


rule render_shear_box:
    input:
        material=MATERIALS["yade"],
    output:
        script=f"{OUT}/shear_box/{{stress}}/shear_box.py",
        context=f"{OUT}/shear_box/{{stress}}/shear_box.py.context.json",
    params:
        seed=CFG["seed"],
        particles=CFG["particles"],
        contact=CFG["contact"],
        bond=CFG["bond"],
        shear_box=CFG["shear_box"],
        triaxial=CFG["triaxial"],
        stress=lambda wildcards: NORMAL_STRESSES[wildcards.stress],
    log:
        f"{OUT}/logs/render_shear_box/{{stress}}.log",
    run:
        render_shear_box(
            input.material,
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
        curve=f"{OUT}/shear_box/{{stress}}/shear.csv",
        provenance=f"{OUT}/shear_box/{{stress}}/provenance.json",
    params:
        seed=CFG["seed"],
    log:
        f"{OUT}/logs/run_shear_box/{{stress}}.log",
    benchmark:
        f"{OUT}/benchmarks/run_shear_box/{{stress}}.tsv"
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
        tabulate_shear(
            [(NORMAL_STRESSES[name], input[name]) for name in NORMAL_STRESSES],
            output.table,
            output.fit,
        )
