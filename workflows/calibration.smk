# YADE calibration loop: iteration n proposes micro-parameters, runs one triaxial test per
# confining pressure (parallel jobs), fits the Coulomb line and decides whether to go on.
from calibration.iteration import fit_iteration, write_history, write_next_micro
from calibration.triaxial import render_triaxial, tabulate_runs, write_run_summary
from dempipe.atomic import write_json
from dempipe.contexts import initial_micro
from dempipe.stage import run_input


rule calibration_start:
    output:
        micro=f"{OUT}/calibration/iter0/micro.json",
    params:
        micro=initial_micro(CFG["contact"]),
    log:
        f"{OUT}/logs/calibration_start.log",
    run:
        write_json(output.micro, params.micro)


rule calibration_propose:
    input:
        fits=previous_fits,
    output:
        micro=f"{OUT}/calibration/iter{{iteration}}/micro.json",
    wildcard_constraints:
        iteration=r"[1-9]\d*",
    params:
        target=TARGET,
        settings=SETTINGS,
    log:
        f"{OUT}/logs/calibration_propose/iter{{iteration}}.log",
    run:
        write_next_micro(input.fits, output.micro, target=params.target, settings=params.settings)


rule render_triaxial:
    input:
        micro=f"{OUT}/calibration/iter{{iteration}}/micro.json",
    output:
        script=f"{OUT}/calibration/iter{{iteration}}/{{pressure}}/triaxial.py",
        context=f"{OUT}/calibration/iter{{iteration}}/{{pressure}}/triaxial.py.context.json",
    params:
        seed=CFG["seed"],
        particles=CFG["particles"],
        contact=CFG["contact"],
        bond=CFG["bond"],
        triaxial=CFG["triaxial"],
        pressure=lambda wildcards: PRESSURES[wildcards.pressure],
    log:
        f"{OUT}/logs/render_triaxial/iter{{iteration}}/{{pressure}}.log",
    run:
        render_triaxial(
            input.micro,
            output.script,
            seed=params.seed,
            particles=params.particles,
            contact=params.contact,
            bond=params.bond,
            triaxial=params.triaxial,
            pressure=params.pressure,
        )


rule run_triaxial:
    input:
        script=rules.render_triaxial.output.script,
        context=rules.render_triaxial.output.context,
    output:
        curve=f"{OUT}/calibration/iter{{iteration}}/{{pressure}}/curve.csv",
        spheres=f"{OUT}/calibration/iter{{iteration}}/{{pressure}}/spheres.csv",
        bonds=f"{OUT}/calibration/iter{{iteration}}/{{pressure}}/bonds.csv",
        provenance=f"{OUT}/calibration/iter{{iteration}}/{{pressure}}/provenance.json",
    params:
        seed=CFG["seed"],
    log:
        f"{OUT}/logs/run_triaxial/iter{{iteration}}/{{pressure}}.log",
    benchmark:
        f"{OUT}/benchmarks/run_triaxial/iter{{iteration}}/{{pressure}}.tsv"
    threads: CFG["engines"]["yade_threads"]
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=1000,
    run:
        run_input(
            "yade",
            input.script,
            outputs={
                "curve_file": output.curve,
                "spheres_file": output.spheres,
                "bonds_file": output.bonds,
            },
            log_path=log[0],
            provenance_path=output.provenance,
            seed=params.seed,
            time_limit_s=TIME_LIMIT_S,
            threads=threads,
        )


rule triaxial_run_summary:
    input:
        curve=rules.run_triaxial.output.curve,
        provenance=rules.run_triaxial.output.provenance,
    output:
        summary=f"{OUT}/calibration/iter{{iteration}}/{{pressure}}/summary.json",
    log:
        f"{OUT}/logs/triaxial_run_summary/iter{{iteration}}/{{pressure}}.log",
    run:
        write_run_summary(input.curve, input.provenance, output.summary)


rule calibration_strength:
    input:
        iteration_summaries,
    output:
        table=f"{OUT}/calibration/iter{{iteration}}/strength.csv",
    log:
        f"{OUT}/logs/calibration_strength/iter{{iteration}}.log",
    run:
        tabulate_runs(input, output.table)


checkpoint calibration_fit:
    input:
        strength=rules.calibration_strength.output.table,
        micro=f"{OUT}/calibration/iter{{iteration}}/micro.json",
    output:
        fit=f"{OUT}/calibration/iter{{iteration}}/fit.json",
    params:
        target=TARGET,
        settings=SETTINGS,
    log:
        f"{OUT}/logs/calibration_fit/iter{{iteration}}.log",
    run:
        fit_iteration(
            input.strength,
            input.micro,
            output.fit,
            iteration=int(wildcards.iteration),
            target=params.target,
            settings=params.settings,
        )


rule calibration_result:
    input:
        calibration_fits,
    output:
        history=f"{OUT}/calibration/history.csv",
        history_md=f"{OUT}/calibration/history.md",
        material=f"{OUT}/calibration/material.json",
    params:
        target=TARGET,
        settings=SETTINGS,
        particles=CFG["particles"],
        contact=CFG["contact"],
        bond=CFG["bond"],
    log:
        f"{OUT}/logs/calibration_result.log",
    run:
        write_history(
            input,
            output.history,
            output.history_md,
            output.material,
            target=params.target,
            settings=params.settings,
            particles=params.particles,
            contact=params.contact,
            bond=params.bond,
        )
