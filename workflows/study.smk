# The study's tables and figures beyond the draft grid (quadratic fit, analytical and measured
# comparisons, Figs. 13-15) and the HTML report.
from analysis.figures import plot_draft_surface, plot_draft_sweep, plot_draft_vs_rake
from analysis.report import write_report
from analysis.study import write_study_tables


rule study_tables:
    input:
        drafts=rules.draft_table.output.table,
        passes=rules.draft_table.output.passes,
        bin_soil=PLAN.material("liggghts"),
        # the user's measured mean drafts (measurements.draft_means_file), when given
        measured=MEASURED.get("draft_means_file", []),
    output:
        fit=f"{OUT}/analysis/draft_fit.json",
        analytic=f"{OUT}/analysis/analytic_comparison.csv",
        measured=f"{OUT}/analysis/measured_comparison.csv",
        measured_summary=f"{OUT}/analysis/measured_comparison.json",
        effects=f"{OUT}/analysis/effects.json",
    params:
        depth=PLAN.speed_depth_m,
        reference=PLAN.reference,
        target=TARGET,
        tool_friction=CFG["contact"]["tool_friction"],
        bulk_density=CFG["soil"]["bulk_density_kg_m3"],
        d497_soil=CFG["comparison"]["d497_soil"],
        # the composite sweep model needs the parametric tool's parts
        sweep=None if "cad" in CFG["tool"] else {key: CFG["tool"]["geometry"][key] for key in ("wing_span_m", "shank_width_m", "shank_rake_deg")},
    log:
        f"{OUT}/logs/study_tables.log",
    run:
        logged(log[0], rule, write_study_tables, input.drafts, input.passes, input.bin_soil, f"{OUT}/analysis",
               measured_path=input.measured or None, **dict(params.items()))


rule figure_draft_rake:
    input:
        drafts=rules.draft_table.output.table,
        analytic=rules.study_tables.output.analytic,
    output:
        report(PLAN.figures["fig13_draft_rake"], caption="report/fig13_draft_rake.rst", category="Study"),
    params:
        depth=PLAN.speed_depth_m,
        reference=PLAN.reference,
    log:
        f"{OUT}/logs/figure_draft_rake.log",
    run:
        logged(log[0], rule, plot_draft_vs_rake, input.drafts, input.analytic, output[0], depth=params.depth, reference=params.reference)


rule figure_draft_surface:
    input:
        drafts=rules.draft_table.output.table,
        fit=rules.study_tables.output.fit,
    output:
        report(PLAN.figures["fig14_draft_surface"], caption="report/fig14_draft_surface.rst", category="Study"),
    params:
        depth=PLAN.speed_depth_m,
        reference=PLAN.reference,
    log:
        f"{OUT}/logs/figure_draft_surface.log",
    run:
        logged(log[0], rule, plot_draft_surface, input.drafts, input.fit, output[0], depth=params.depth, reference=params.reference)


if PLAN.swept:

    rule figure_draft_sweep:
        input:
            drafts=rules.draft_table.output.table,
        output:
            report(PLAN.figures["fig15_draft_sweep"], caption="report/fig15_draft_sweep.rst", category="Study"),
        params:
            reference=PLAN.reference,
            rake=PLAN.speed_rake_deg,
            speed=PLAN.sweep_speed_m_s,
        log:
            f"{OUT}/logs/figure_draft_sweep.log",
        run:
            plot_draft_sweep(
                input.drafts, output[0], reference=params.reference, rake=params.rake, speed=params.speed
            )


rule report:
    input:
        unpack(report_inputs),
        config_file=str(CONFIG_FILE),
    output:
        html=f"{OUT}/report.html",
    params:
        captions={name: caption_text(name) for name in PLAN.figures},
    log:
        f"{OUT}/logs/report.log",
    run:
        logged(log[0], rule, write_report, output.html, input, captions=params.captions)
