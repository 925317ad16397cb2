# Representative specimens (config size_study): each virtual test on the starting soil at
# several particle counts, one pooled Coulomb fit per test and size, then c and phi against
# particle count. The specimens themselves are made by the calibration and shear-box rules.
from calibration.figures import plot_size_study
from calibration.size_study import write_size_fit, write_size_study


rule size_fit:
    input:
        runs=lambda wildcards: [path for *_, path in PLAN.size_runs(wildcards.size_test, wildcards.particles)],
        provenance=lambda wildcards: PLAN.size_run_provenance(wildcards.size_test, wildcards.particles),
    output:
        table=f"{OUT}/size_study/{{size_test}}/particles~{{particles}}/strength.csv",
        fit=f"{OUT}/size_study/{{size_test}}/particles~{{particles}}/fit.json",
    params:
        runs=lambda wildcards: PLAN.size_runs(wildcards.size_test, wildcards.particles),
        factor=lambda wildcards: PLAN.size_factor(wildcards.size_test, wildcards.particles),
        particle_count=lambda wildcards: int(wildcards.particles),
        particles=CFG["particles"],
    log:
        f"{OUT}/logs/size_fit/{{size_test}}/particles~{{particles}}.log",
    run:
        logged(log[0], rule, write_size_fit, wildcards.size_test, params.runs, input.provenance, output.table, output.fit, particles=params.particle_count, particle_factor=params.factor, particle_dict=params.particles)


rule size_study:
    input:
        PLAN.size_fits,
    output:
        table=f"{OUT}/size_study/size_study.csv",
        summary=f"{OUT}/size_study/size_study.json",
    params:
        target=TARGET,
        settings=SETTINGS["yade"],
        specimens_per_stress=CFG["calibration"]["specimens_per_stress"],
    log:
        f"{OUT}/logs/size_study.log",
    run:
        logged(log[0], rule, write_size_study, input, output.table, output.summary, target=params.target, settings=params.settings, specimens_per_stress=params.specimens_per_stress)


rule figure_size_study:
    input:
        table=rules.size_study.output.table,
    output:
        report(
            f"{OUT}/figures/size_study.png",
            caption="report/size_study.rst",
            category="Calibration",
        ),
    params:
        target=TARGET,
        settings=SETTINGS["yade"],
    log:
        f"{OUT}/logs/figure_size_study.log",
    run:
        logged(log[0], rule, plot_size_study, input.table, output[0], target=params.target, settings=params.settings)
