"""The study's passes: the rake x speed x depth grid, the validation condition, and any other
swept parameter (``study.sweep``), each crossed with all of them.

A swept parameter is named in the config by its dotted key path (``tool.geometry.wing_span_m``)
and in output folders and table columns by the path's last part (``wing_span_m~0.25``). Where
its key path starts says which outputs it changes, so that only those are made once per value:
a tool-geometry key gives a mesh per value, a soil or particles key a settled bed per value,
any other key (the soil-tool friction, the time step) only the passes.
"""

from __future__ import annotations

import copy
import itertools

from dempipe.contact import scaled_spheres
from dempipe.naming import run_name

GRID = ("rake_deg", "speed_m_s", "depth_m")
TOOL_PREFIX = "tool.geometry."
# keys that change the settled bed: one bed per value
BED_PREFIXES = ("soil.", "particles.")


def label(path: str) -> str:
    """The column and folder name of a swept key path: its last part."""
    return path.rsplit(".", 1)[-1]


def with_values(config: dict, values: dict) -> dict:
    """A deep copy of ``config`` with each dotted key path of ``values`` set to its value."""
    config = copy.deepcopy(config)
    for path, value in values.items():
        *parents, key = path.split(".")
        node = config
        for part in parents:
            node = node[part]
        node[key] = value
    return config


def study_conditions(study: dict) -> list[dict]:
    """The passes: every grid combination and the validation condition if not among them,
    each at every combination of the swept values (columns named by ``label``)."""
    base = [dict(zip(GRID, values)) for values in
            itertools.product(study["rake_deg"], study["speed_m_s"], study["depth_m"])]
    if "validation" in study:
        validation = {key: study["validation"][key] for key in GRID}
        if validation not in base:
            base.append(validation)
    sweep = study.get("sweep", {})
    labels = [label(path) for path in sweep]
    return [{**condition, **dict(zip(labels, values))}
            for condition in base for values in itertools.product(*sweep.values())]


def reference(study: dict) -> dict:
    """The swept values the paper's figures (Figs. 11-14) are drawn at: each one's first."""
    return {label(path): values[0] for path, values in study.get("sweep", {}).items()}


def _in_bin(config: dict, condition: dict, prefixes: tuple[str, ...] = ("",)) -> dict:
    """A copy of ``config`` with the condition's values of the swept keys under ``prefixes``
    in place, and its spheres scaled as the bin's engines run them (contact.scaled_spheres)."""
    config = with_values(config, {path: condition[label(path)]
                                  for path in config["study"].get("sweep", {})
                                  if path.startswith(prefixes)})
    config["particles"], config["contact"], config["fill"] = scaled_spheres(
        config["particles"], config["contact"], config["fill"])
    return config


def condition_config(config: dict, condition: dict) -> dict:
    """The config a pass of ``condition`` runs with: its swept values in place."""
    return _in_bin(config, condition)


def bed_config(config: dict, condition: dict) -> dict:
    """The config the bed of a condition's pass is settled with: its swept soil and particle
    values in place, the others (which only the passes use) not."""
    return _in_bin(config, condition, BED_PREFIXES)


def _labels(study: dict, prefix) -> list[str]:
    return [label(path) for path in study.get("sweep", {}) if path.startswith(prefix)]


def tool_name(study: dict, condition: dict) -> str:
    """The mesh folder of a condition's tool: its rake angle and swept geometry values."""
    return run_name(rake_deg=condition["rake_deg"],
                    **{key: condition[key] for key in _labels(study, TOOL_PREFIX)})


def bed_name(study: dict, condition: dict, seed: int) -> str:
    """The settled bed a condition's pass of this packing seed starts from."""
    return run_name(**{key: condition[key] for key in _labels(study, BED_PREFIXES)}, seed=seed)
