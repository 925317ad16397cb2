"""The machine-readable summary of one workflow run: results/<config>/summary.json."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from dempipe.atomic import write_json


def _read_json(path) -> dict:
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)


def performance_entry(provenance: dict) -> dict:
    keys = ("engine", "engine_version", "particles", "steps", "wall_time_s",
            "particle_steps_per_s", "threads", "ranks")
    return {key: provenance[key] for key in keys}


def build_summary(*, config_name: str, packing_path, strength_path,
                  provenance_paths: dict[str, str]) -> dict:
    """Collect the tables of one run into one dict; paths in it are relative to the summary."""
    packing = _read_json(packing_path)
    strength = pd.read_csv(strength_path)
    provenance = {stage: _read_json(path) for stage, path in provenance_paths.items()}
    return {
        "config": config_name,
        "soil_bin": {key: packing[key] for key in (
            "particles", "bulk_density_kg_m3", "target_bulk_density_kg_m3", "porosity",
            "packing_fraction", "bed_height_m")},
        "triaxial": strength.to_dict(orient="records"),
        "engines": {p["engine"]: p["engine_version"] for p in provenance.values()},
        "performance": {stage: performance_entry(p) for stage, p in provenance.items()},
    }


def write_summary(summary_path, **kwargs) -> dict:
    summary = build_summary(**kwargs)
    write_json(summary_path, summary)
    return summary
