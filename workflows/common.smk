# The one parse of the workflow: the config, validated before any job starts, and its plan
# (dempipe/plan.py: every run, its name and its files). Below, the rules' input functions.
import json
from pathlib import Path

from calibration.first_round import keyed_plan
from calibration.iteration import chosen_iteration_dir
from calibration.loop import Settings, loop_ends
from calibration.targets import resolve_target
from dempipe.config import config_name, read_yaml, validate_config
from dempipe.joblog import logged
from dempipe.plan import CALIBRATIONS, ENGINES

# Each config file stands alone: without --configfile the paper's case is read, and a given
# file is not merged onto it, so a key missing from a user's file is an error, not a default.
if workflow.overwrite_configfiles:
    CONFIG_FILE = Path(workflow.overwrite_configfiles[-1])
else:
    CONFIG_FILE = Path(workflow.basedir) / "config" / "paper.yaml"
    config.update(read_yaml(CONFIG_FILE))
CFG = validate_config(dict(config), source=str(CONFIG_FILE))
OUT = f"results/{config_name(CONFIG_FILE)}"
TARGET = resolve_target(CFG["calibration"]["target"])
PLAN = keyed_plan(CFG, out=OUT, target=TARGET)
# a calibration's files live where every config that shares it finds them
CALIBRATION = f"{CALIBRATIONS}/{{engine}}/{{calibration_key}}"
TIME_LIMIT_S = CFG["engines"]["time_limit_s"]
RUNTIME_MIN = max(1, int(TIME_LIMIT_S // 60))
SETTINGS = {engine: Settings.from_config(CFG, engine) for engine in ENGINES}
# The user's soil-bin measurements (paths relative to the repository), if any.
MEASURED = {key: str(Path(workflow.basedir) / path) for key, path in CFG.get("measurements", {}).items()}


wildcard_constraints:
    **PLAN.wildcard_constraints(),


def tool_mesh(wildcards):
    return PLAN.pass_mesh(wildcards.condition)


def pass_bed(wildcards):
    return PLAN.pass_bed(wildcards.condition, wildcards.replicate)


def iteration_summaries(wildcards):
    return list(PLAN.specimen_files("yade", wildcards.iteration, "summary.json").values())


def liggghts_shear_curves(wildcards):
    return PLAN.specimen_files("liggghts", wildcards.iteration, "shear.txt")


def previous_fits(wildcards):
    return PLAN.previous_fits(wildcards.engine, wildcards.iteration)


def engine_fits(engine):
    """Fits of iterations 0, 1, ... up to the one the loop ends at (calibration.loop.loop_ends)
    or the iteration limit. Each fit is a checkpoint: the next iteration is planned only once
    this one is judged."""
    fits = []
    for n in range(PLAN.iteration_limit(engine)):
        fits.append(checkpoints.calibration_fit.get(engine=engine, calibration_key=PLAN.calibration_key(engine), iteration=str(n)).output.fit)
        if loop_ends(json.loads(Path(fits[-1]).read_text()), TARGET, SETTINGS[engine]):
            break
    return fits


def calibration_fits(wildcards):
    return engine_fits(wildcards.engine)


def box_micro(wildcards):
    return PLAN.box_micro(wildcards.box_run)


def shear_curves(wildcards):
    return PLAN.shear_curves()


def yade_iteration_files(*names):
    """An input function: ``names`` in every YADE iteration run. The job reads the chosen
    iteration's, named in material.json when it runs, so every candidate is declared."""
    return lambda wildcards: [f"{Path(fit).parent}/{name}" for fit in engine_fits("yade") for name in names]


def chosen_files(material_path, *names):
    """Files of the chosen YADE calibration iteration (read when the job runs)."""
    chosen = chosen_iteration_dir(material_path, PLAN.calibration_dir("yade"))
    return [chosen / name for name in names]


def chosen_curves(material_path):
    """Triaxial curves of the chosen calibration iteration, by confining pressure."""
    files = chosen_files(material_path, *PLAN.shown_curves)
    return dict(zip(PLAN.pressures.values(), files))


def summary_inputs(wildcards):
    return PLAN.summary_inputs({engine: engine_fits(engine) for engine in ENGINES})


def report_inputs(wildcards):
    return PLAN.report_inputs()


def caption_text(name):
    return (Path(workflow.basedir) / "workflows" / "report" / f"{name}.rst").read_text().strip()
