# Calibration figures (paper Figs. 5-8) and pass figures (Figs. 11, 12), drawn from files on disk.
from analysis.figures import plot_draft_series, plot_force_network, render_pass_snapshot
from analysis.study import NO_MEASUREMENT
from calibration.figures import plot_mohr, plot_shear_box, plot_stress_strain, render_specimen
from dempipe.atomic import read_json


rule figure_stress_strain:
    input:
        material=PLAN.material("yade"),
        curves=yade_iteration_files(*PLAN.shown_curves),
        shear=lambda wildcards: list(shear_curves(wildcards).values()),
    output:
        report(
            f"{OUT}/figures/fig06_stress_strain.png",
            caption="report/fig06_stress_strain.rst",
            category="Calibration",
        ),
    log:
        f"{OUT}/logs/figure_stress_strain.log",
    run:
        logged(log[0], rule, plot_stress_strain, chosen_curves(input.material), PLAN.shear_curves_by_stress(), output[0])


rule figure_mohr:
    input:
        material=PLAN.material("yade"),
        fits=yade_iteration_files("strength.csv", "fit.json"),
        shear_fit=rules.shear_box_fit.output.fit,
    output:
        report(
            f"{OUT}/figures/fig08_mohr_circles.png",
            caption="report/fig08_mohr_circles.rst",
            category="Calibration",
        ),
    log:
        f"{OUT}/logs/figure_mohr.log",
    run:
        logged(log[0], rule, plot_mohr, *chosen_files(input.material, "strength.csv", "fit.json"), input.shear_fit, output[0])


rule figure_shear_box:
    input:
        unpack(shear_curves),
        table=rules.shear_box_fit.output.table,
        fit=rules.shear_box_fit.output.fit,
    output:
        report(
            f"{OUT}/figures/fig05_shear_box.png",
            caption="report/fig05_shear_box.rst",
            category="Calibration",
        ),
    log:
        f"{OUT}/logs/figure_shear_box.log",
    run:
        logged(log[0], rule, plot_shear_box, PLAN.shear_curves_by_stress(), input.table, input.fit, output[0])


rule figure_specimen:
    input:
        material=PLAN.material("yade"),
        specimen=yade_iteration_files(*PLAN.shown_specimen_files),
    output:
        report(
            f"{OUT}/figures/fig07_specimen_bonds.png",
            caption="report/fig07_specimen_bonds.rst",
            category="Calibration",
        ),
    log:
        f"{OUT}/logs/figure_specimen.log",
    run:
        logged(log[0], rule, render_specimen, *chosen_files(input.material, *PLAN.shown_specimen_files), output[0])


rule figure_draft_validation:
    input:
        force=f"{OUT}/passes/{PLAN.validation}/{PLAN.first_replicate}/force.txt",
        # the user's measured series (measurements.draft_series_file), when given
        measured=MEASURED.get("draft_series_file", []),
    output:
        report(
            PLAN.figures["fig11_draft_validation"],
            caption="report/fig11_draft_validation.rst",
            category="Passes",
        ),
    params:
        title=f"Draft, {PLAN.condition_label(PLAN.validation)}",
        note="" if "draft_series_file" in MEASURED else NO_MEASUREMENT,
    log:
        f"{OUT}/logs/figure_draft_validation.log",
    run:
        logged(
            log[0],
            rule,
            plot_draft_series,
            {"DEM": input.force},
            output[0],
            title=params.title,
            measured_path=input.measured or None,
            note=params.note,
        )


rule figure_draft_speeds:
    input:
        [f"{OUT}/passes/{name}/{PLAN.first_replicate}/force.txt" for name in PLAN.speed_series.values()],
    output:
        report(
            PLAN.figures["fig12_draft_speeds"],
            caption="report/fig12_draft_speeds.rst",
            category="Passes",
        ),
    params:
        labels=[f"{speed:g} m/s" for speed in PLAN.speed_series],
        title=f"Draft at {PLAN.speed_depth_m:g} m depth, rake {PLAN.speed_rake_deg:g} deg",
    log:
        f"{OUT}/logs/figure_draft_speeds.log",
    run:
        logged(log[0], rule, plot_draft_series, dict(zip(params.labels, input)), output[0], title=params.title)


rule figure_pass_snapshot:
    input:
        snapshot=f"{OUT}/passes/{PLAN.validation}/{PLAN.first_replicate}/snapshot.txt",
        tool=f"{OUT}/passes/{PLAN.validation}/{PLAN.first_replicate}/tool.stl",
        context=f"{OUT}/passes/{PLAN.validation}/{PLAN.first_replicate}/pass.in.context.json",
    output:
        report(
            PLAN.figures["fig09_pass_3d"],
            caption="report/fig09_pass_3d.rst",
            category="Passes",
        ),
    params:
        bin=CFG["bin"],
        title=f"Mid-pass, {PLAN.condition_label(PLAN.validation)}",
    log:
        f"{OUT}/logs/figure_pass_snapshot.log",
    run:
        logged(
            log[0],
            rule,
            render_pass_snapshot,
            input.snapshot, input.tool, output[0], context=read_json(input.context), bin_cfg=params.bin, title=params.title
        )


rule figure_force_network:
    input:
        contacts=f"{OUT}/passes/{PLAN.validation}/{PLAN.first_replicate}/contacts.txt",
        tool=f"{OUT}/passes/{PLAN.validation}/{PLAN.first_replicate}/tool.stl",
        context=f"{OUT}/passes/{PLAN.validation}/{PLAN.first_replicate}/pass.in.context.json",
    output:
        report(
            PLAN.figures["fig10_force_network"],
            caption="report/fig10_force_network.rst",
            category="Passes",
        ),
    params:
        centre_y=CFG["bin"]["width_m"] / 2,
        half_width=CFG["particles"]["radius_max_m"] * 2,
        title=f"Contact forces mid-pass near the centre plane, {PLAN.condition_label(PLAN.validation)}",
    log:
        f"{OUT}/logs/figure_force_network.log",
    run:
        logged(
            log[0],
            rule,
            plot_force_network,
            input.contacts,
            input.tool,
            output[0],
            context=read_json(input.context),
            centre_y=params.centre_y,
            half_width=params.half_width,
            title=params.title,
        )
