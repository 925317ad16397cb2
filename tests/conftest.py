"""Shared fixtures: configs as plain dicts, measured engine outputs (tests/data), and the
repository root."""

from __future__ import annotations

import copy
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from dempipe.config import load_config, read_yaml

ROOT = Path(__file__).resolve().parent.parent
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))


def snakemake(*args, cwd=ROOT, timeout=900):
    """The workflow of this repository, run as a user runs it (results where --directory says)."""
    return subprocess.run([SNAKEMAKE, "-s", str(ROOT / "Snakefile"), *args], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout, check=False)


@pytest.fixture(scope="session")
def quick_run(tmp_path_factory):
    """The quick DAG run locally on 2 cores, once per session: (results folder, config, result)."""
    folder = tmp_path_factory.mktemp("quick_local")
    config = folder / "quick.yaml"
    shutil.copy(ROOT / "config" / "quick.yaml", config)
    result = snakemake("--cores", "2", "--configfile", str(config), "--directory", str(folder))
    return folder / "results" / "quick", config, result


@pytest.fixture(scope="session")
def paper_raw() -> dict:
    return read_yaml(ROOT / "config" / "paper.yaml")


@pytest.fixture
def raw(paper_raw) -> dict:
    """A fresh, mutable copy of the paper's config as read from YAML."""
    return copy.deepcopy(paper_raw)


@pytest.fixture(scope="session")
def quick() -> dict:
    return load_config(ROOT / "config" / "quick.yaml")


@pytest.fixture(scope="session")
def paper_yade_rounds() -> dict[str, dict]:
    """The paper soil's three measured YADE rounds (tests/data/README.md) as the loop reads
    them: micro-parameters, the pooled fit and the peaks with their seeds."""
    import pandas as pd

    from calibration.peaks import fit_peaks

    table = pd.read_csv(ROOT / "tests" / "data" / "paper_yade_rounds.csv")
    return {name: {"test": "triaxial", "friction": float(peaks.friction.iloc[0]),
                   "strength_scale": float(peaks.strength_scale.iloc[0]),
                   **fit_peaks(peaks, "triaxial").as_dict(),
                   "peaks": peaks[["confining_pressure_pa", "seed", "peak_sigma1_pa"]]
                   .to_dict(orient="records")}
            for name, peaks in table.groupby("round", sort=False)}


# Where the quick soil meets the target in the triaxial cell (friction 0.45, plasticity depth
# 0.7 x the quick box's, EPSD rolling friction 0.8, pressed at 40 kPa from all sides, loaded
# along z): three seeds at each of 10 and 40 kPa read c = 6926 Pa, phi = 32.52 deg (measured).
QUICK_CELL_SOIL = {"calibration_test": "triaxial", "friction": 0.45,
                   "plasticity_depth": 0.017002999999999997, "rolling_model": "epsd",
                   "rolling_friction": 0.8, "compaction_stress_pa": 40000,
                   "cell_compaction": "isotropic", "cell_loading_axis": "z"}
