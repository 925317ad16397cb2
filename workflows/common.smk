# Config loading and validation (before any job starts), output naming, input functions.
import sys
from pathlib import Path

sys.path.insert(0, workflow.basedir)

from dempipe.config import config_name, read_yaml, validate_config
from dempipe.contexts import triaxial_context
from dempipe.naming import run_name

# Each config file stands alone: without --configfile the paper's case is read, and a given
# file is not merged onto it, so a key missing from a user's file is an error, not a default.
if workflow.overwrite_configfiles:
    CONFIG_FILE = Path(workflow.overwrite_configfiles[-1])
else:
    CONFIG_FILE = Path(workflow.basedir) / "config" / "paper.yaml"
    config.update(read_yaml(CONFIG_FILE))
CFG = validate_config(dict(config), source=str(CONFIG_FILE))
OUT = f"results/{config_name(CONFIG_FILE)}"
TIME_LIMIT_S = CFG["engines"]["time_limit_s"]

# Triaxial runs are named by their confining pressure; the name maps back to the number.
PRESSURES = {
    run_name(sigma3_pa=p): p for p in CFG["triaxial"]["confining_pressures_pa"]
}


wildcard_constraints:
    pressure="|".join(PRESSURES),


def final_outputs():
    return [f"{OUT}/summary.json"]


def triaxial_summaries(wildcards):
    return [f"{OUT}/triaxial/{name}/summary.json" for name in PRESSURES]


def triaxial_params(wildcards):
    return triaxial_context(
        CFG["seed"],
        CFG["particles"],
        CFG["contact"],
        CFG["triaxial"],
        PRESSURES[wildcards.pressure],
    )


def summary_provenance(wildcards):
    """Provenance records by stage name, for the performance part of the summary."""
    records = {"fill_bin": rules.fill_bin.output.provenance}
    records.update(
        {f"triaxial {name}": f"{OUT}/triaxial/{name}/provenance.json" for name in PRESSURES}
    )
    return records


def summary_inputs(wildcards):
    return {
        "packing": rules.bin_packing.output.summary,
        "strength": rules.triaxial_table.output.table,
        **summary_provenance(wildcards),
    }
