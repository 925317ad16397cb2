# The run's machine-readable summary, gathered from the tables and provenance records.
from analysis.summary import write_summary
from dempipe.config import quasi_static


rule summary:
    input:
        unpack(summary_inputs),
    output:
        summary=f"{OUT}/summary.json",
    params:
        config_name=config_name(CONFIG_FILE),
        swept=PLAN.swept,
        triaxial_boundary=CFG["triaxial"]["boundary"],
        quasi_static=quasi_static(CFG["particles"], CFG["triaxial"], CFG["shear_box"]),
    log:
        f"{OUT}/logs/summary.log",
    run:
        logged(log[0], rule, write_summary, output.summary, input, config_name=params.config_name, swept_columns=params.swept, triaxial_boundary=params.triaxial_boundary, quasi_static=params.quasi_static)
