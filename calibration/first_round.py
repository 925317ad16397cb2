"""What a calibration's key holds besides the config: the inputs its first round renders.

The config sections and the templates (``dempipe.plan.calibration_key``) do not cover the
Python that turns them into a deck's numbers (a servo's period, a time step, a specimen's
side). Hashing the contexts of iteration 0's specimens does: a change that alters what the
engine is given keys a new calibration, and one that alters nothing (a comment, a refactor)
keeps the old one.
"""

from __future__ import annotations

import dataclasses
import json

from calibration.liggghts_triaxial import liggghts_triaxial_input
from calibration.materials import start_micro
from calibration.shear_box import liggghts_shear_box_input
from calibration.triaxial import triaxial_input
from dempipe.plan import ENGINES, Plan
from dempipe.render import sha256_text

# each calibration test's context, from micro-parameters, a seed and the plan's setup
INPUT_CONTEXT = {"yade_triaxial": triaxial_input,
                 "liggghts_triaxial": liggghts_triaxial_input,
                 "liggghts_shear_box": liggghts_shear_box_input}


def first_round_sha256(plan: Plan, engine: str) -> str:
    """The sha256 of the contexts of every specimen in iteration 0 of ``engine``'s
    calibration, at the loop's starting micro-parameters."""
    context = INPUT_CONTEXT[plan.calibration_tests[engine]]
    micro = start_micro(plan.cfg, engine)
    contexts = {name: context(micro, seed=info["seed"], **plan.specimen_setup(engine, name))
                for name, info in plan.specimens[engine].items()}
    return sha256_text(json.dumps(contexts, sort_keys=True))


def keyed_plan(cfg: dict, *, out: str, target: dict | None = None) -> Plan:
    """The workflow's plan: ``Plan.from_config`` with every engine's first round hashed, so
    its calibrations are named by what they run."""
    plan = Plan.from_config(cfg, out=out, target=target)
    return dataclasses.replace(plan, first_round={engine: first_round_sha256(plan, engine)
                                                  for engine in ENGINES})
