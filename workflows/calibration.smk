# The calibration loop, one for both engines (wildcard engine: yade or liggghts). Iteration n
# proposes micro-parameters, runs the engine's virtual test at each stress (parallel jobs),
# fits the Coulomb line and decides whether to go on. YADE: triaxial tests on the bonded
# packing; LIGGGHTS: the direct shear box or the triaxial cell on the bin's hysteresis soil. Each stress is tested on
# packings (seeds), all in one Coulomb fit: calibration.specimens_per_stress, or the engine's
# own counts (calibration.yade_specimens_per_stress, liggghts_specimens_per_stress).
# The loop's rounds follow one another, so its jobs go first (priority 1): a round left
# waiting behind the passes would leave its later rounds for the end of the run, on one core.
# Its bookkeeping goes before its engine runs (priority 2): a finished round's fit, seconds of
# Python, waited 11 min 23 s behind the other engine's next round for a free core (measured,
# config/paper_table2.yaml).
from calibration.iteration import fit_iteration, write_history, write_next_micro
from calibration.materials import start_micro
from calibration.liggghts_triaxial import run_liggghts_triaxial, tabulate_liggghts_cells
from calibration.shear_box import run_liggghts_shear_box, tabulate_shear
from calibration.triaxial import run_triaxial, tabulate_runs
from dempipe.atomic import write_json


rule calibration_start:
    output:
        micro=f"{CALIBRATION}/iter0/micro.json",
    params:
        micro=lambda wildcards: start_micro(CFG, wildcards.engine),
    priority: 2
    log:
        f"{OUT}/logs/calibration_start/{{engine}}/{{calibration_key}}.log",
    run:
        logged(log[0], rule, write_json, output.micro, params.micro)


rule calibration_propose:
    input:
        fits=previous_fits,
    output:
        micro=f"{CALIBRATION}/iter{{iteration}}/micro.json",
    wildcard_constraints:
        iteration=r"[1-9]\d*",
    params:
        target=TARGET,
        settings=lambda wildcards: SETTINGS[wildcards.engine],
    priority: 2
    log:
        f"{OUT}/logs/calibration_propose/{{engine}}/{{calibration_key}}/iter{{iteration}}.log",
    run:
        logged(log[0], rule, write_next_micro, input.fits, output.micro, target=params.target, settings=params.settings)


rule run_triaxial:
    input:
        micro=f"{PLAN.calibration_dir('yade')}/iter{{iteration}}/micro.json",
    output:
        script=f"{PLAN.calibration_dir('yade')}/iter{{iteration}}/{{specimen}}/triaxial.py",
        context=f"{PLAN.calibration_dir('yade')}/iter{{iteration}}/{{specimen}}/triaxial.py.context.json",
        curve=f"{PLAN.calibration_dir('yade')}/iter{{iteration}}/{{specimen}}/curve.csv",
        spheres=f"{PLAN.calibration_dir('yade')}/iter{{iteration}}/{{specimen}}/spheres.csv",
        bonds=f"{PLAN.calibration_dir('yade')}/iter{{iteration}}/{{specimen}}/bonds.csv",
        provenance=f"{PLAN.calibration_dir('yade')}/iter{{iteration}}/{{specimen}}/provenance.json",
        summary=f"{PLAN.calibration_dir('yade')}/iter{{iteration}}/{{specimen}}/summary.json",
    params:
        setup=lambda wildcards: PLAN.specimen_setup("yade", wildcards.specimen),
        seed=lambda wildcards: PLAN.specimen_info["yade"][wildcards.specimen]["seed"],
    priority: 1
    log:
        prepare=f"{OUT}/logs/run_triaxial/iter{{iteration}}/{{specimen}}.prepare.log",
        engine=f"{OUT}/logs/run_triaxial/iter{{iteration}}/{{specimen}}.log",
    benchmark:
        f"{OUT}/benchmarks/run_triaxial/iter{{iteration}}/{{specimen}}.tsv"
    threads: CFG["engines"]["yade_threads"]
    resources:
        runtime=RUNTIME_MIN,
        mem_mb=1000,
    run:
        run_triaxial({**input, **output}, {**log}, **params, time_limit_s=TIME_LIMIT_S, threads=threads)


rule triaxial_strength:
    input:
        iteration_summaries,
    output:
        table=f"{PLAN.calibration_dir('yade')}/iter{{iteration}}/strength.csv",
    priority: 2
    log:
        f"{OUT}/logs/triaxial_strength/iter{{iteration}}.log",
    run:
        logged(log[0], rule, tabulate_runs, input, output.table)


# The LIGGGHTS loop runs one test, the box or the cell (liggghts_soil.calibration_test); its
# rules are defined for that one only, so a specimen folder has one maker.
if PLAN.calibration_tests["liggghts"] == "liggghts_shear_box":

    rule run_liggghts_shear_box:
        input:
            micro=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/micro.json",
        output:
            deck=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/{{specimen}}/shear_box.in",
            context=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/{{specimen}}/shear_box.in.context.json",
            meshes=multiext(f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/{{specimen}}/", "lower.stl", "upper.stl", "lid.stl"),
            curve=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/{{specimen}}/shear.txt",
            provenance=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/{{specimen}}/provenance.json",
        params:
            setup=lambda wildcards: PLAN.specimen_setup("liggghts", wildcards.specimen),
            seed=lambda wildcards: PLAN.specimen_info["liggghts"][wildcards.specimen]["seed"],
        priority: 1
        log:
            prepare=f"{OUT}/logs/run_liggghts_shear_box/iter{{iteration}}/{{specimen}}.prepare.log",
            engine=f"{OUT}/logs/run_liggghts_shear_box/iter{{iteration}}/{{specimen}}.log",
        benchmark:
            f"{OUT}/benchmarks/run_liggghts_shear_box/iter{{iteration}}/{{specimen}}.tsv"
        resources:
            runtime=RUNTIME_MIN,
            mem_mb=1000,
            mpi_launcher="mpirun",
        run:
            run_liggghts_shear_box({**input, **output}, {**log}, **params, time_limit_s=TIME_LIMIT_S, launcher=resources.mpi_launcher)


    rule liggghts_strength:
        input:
            unpack(liggghts_shear_curves),
        output:
            table=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/strength.csv",
        priority: 2
        log:
            f"{OUT}/logs/liggghts_strength/iter{{iteration}}.log",
        run:
            logged(log[0], rule, tabulate_shear, [(info["stress"], info["seed"], input[name]) for name, info in PLAN.specimens["liggghts"].items()], output.table, engine="liggghts")

else:

    rule run_liggghts_cell:
        input:
            micro=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/micro.json",
        output:
            deck=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/{{specimen}}/triaxial.in",
            context=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/{{specimen}}/triaxial.in.context.json",
            curve=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/{{specimen}}/curve.txt",
            provenance=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/{{specimen}}/provenance.json",
        params:
            setup=lambda wildcards: PLAN.specimen_setup("liggghts", wildcards.specimen),
            seed=lambda wildcards: PLAN.specimen_info["liggghts"][wildcards.specimen]["seed"],
        priority: 1
        log:
            prepare=f"{OUT}/logs/run_liggghts_cell/iter{{iteration}}/{{specimen}}.prepare.log",
            engine=f"{OUT}/logs/run_liggghts_cell/iter{{iteration}}/{{specimen}}.log",
        benchmark:
            f"{OUT}/benchmarks/run_liggghts_cell/iter{{iteration}}/{{specimen}}.tsv"
        resources:
            runtime=RUNTIME_MIN,
            mem_mb=1000,
            mpi_launcher="mpirun",
        run:
            run_liggghts_triaxial({"material": input.micro, **output}, {**log}, **params, time_limit_s=TIME_LIMIT_S, launcher=resources.mpi_launcher)

    rule liggghts_strength:
        input:
            curves=lambda wildcards: list(PLAN.specimen_files("liggghts", wildcards.iteration, "curve.txt").values()),
            provenance=lambda wildcards: list(PLAN.specimen_files("liggghts", wildcards.iteration, "provenance.json").values()),
        output:
            table=f"{PLAN.calibration_dir('liggghts')}/iter{{iteration}}/strength.csv",
        priority: 2
        log:
            f"{OUT}/logs/liggghts_strength/iter{{iteration}}.log",
        run:
            logged(log[0], rule, tabulate_liggghts_cells, list(zip(input.curves, input.provenance)), output.table)


checkpoint calibration_fit:
    input:
        strength=f"{CALIBRATION}/iter{{iteration}}/strength.csv",
        micro=f"{CALIBRATION}/iter{{iteration}}/micro.json",
    output:
        fit=f"{CALIBRATION}/iter{{iteration}}/fit.json",
    params:
        target=TARGET,
        settings=lambda wildcards: SETTINGS[wildcards.engine],
        test=lambda wildcards: PLAN.calibration_kind(wildcards.engine),
    priority: 2
    log:
        f"{OUT}/logs/calibration_fit/{{engine}}/{{calibration_key}}/iter{{iteration}}.log",
    run:
        logged(log[0], rule, fit_iteration, input.strength, input.micro, output.fit,
               engine=wildcards.engine, test=params.test, iteration=int(wildcards.iteration),
               target=params.target, settings=params.settings)


rule calibration_result:
    input:
        calibration_fits,
    output:
        history=f"{CALIBRATION}/history.csv",
        history_md=f"{CALIBRATION}/history.md",
        material=f"{CALIBRATION}/material.json",
    params:
        target=TARGET,
        settings=lambda wildcards: SETTINGS[wildcards.engine],
        sections=lambda wildcards: PLAN.model_sections(wildcards.engine),
        test=lambda wildcards: PLAN.calibration_kind(wildcards.engine),
    priority: 2
    log:
        f"{OUT}/logs/calibration_result/{{engine}}/{{calibration_key}}.log",
    run:
        logged(log[0], rule, write_history, input, output.history, output.history_md,
               output.material, engine=wildcards.engine, test=params.test, target=params.target,
               settings=params.settings, sections=params.sections)
