"""The Snakemake workflow as a user runs it: lint, dry runs, bad configs, the quick DAG end to end."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from tests.conftest import ROOT

SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))


def snakemake(*args, cwd=ROOT, timeout=900):
    return subprocess.run([SNAKEMAKE, "-s", str(ROOT / "Snakefile"), *args], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout, check=False)


def test_lint_is_clean():
    result = snakemake("--lint", "--configfile", str(ROOT / "config" / "quick.yaml"))
    assert result.returncode == 0, result.stdout + result.stderr
    assert "Congratulations, your workflow is in a good condition!" in result.stdout + result.stderr


def test_paper_dry_run_is_the_default_and_plans_every_pressure_and_pass(tmp_path):
    result = snakemake("--dry-run", "--directory", str(tmp_path))
    assert result.returncode == 0, result.stderr
    text = result.stdout + result.stderr
    assert "results/paper/summary.json" in text
    paper = yaml.safe_load((ROOT / "config" / "paper.yaml").read_text())
    for pressure in paper["triaxial"]["confining_pressures_pa"]:
        assert f"results/paper/calibration/iter0/sigma3_pa~{pressure}/curve.csv" in text
    # Figs. 12-14's grid (6 rake angles x 5 speeds at 20 cm) and Fig. 11's validation pass
    assert re.search(r"^run_pass\s+31$", text, re.M)
    assert "results/paper/passes/rake_deg~15/speed_m_s~3.6/depth_m~0.12/force.txt" in text


@pytest.mark.parametrize("change, message", [
    (lambda c: c["contact"].update(friction="0.3\nrun 10"), "contact.friction: value"),
    (lambda c: c.update(colour="red"), "unknown key(s) 'colour'"),
    (lambda c: c["triaxial"].update(confining_pressures_pa=[]), "confining_pressures_pa: value []"),
])
def test_bad_config_fails_before_any_job(tmp_path, change, message):
    config = yaml.safe_load((ROOT / "config" / "quick.yaml").read_text())
    change(config)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(config))
    result = snakemake("--cores", "1", "--configfile", str(path), "--directory", str(tmp_path))
    assert result.returncode != 0
    assert message in result.stderr + result.stdout
    assert not (tmp_path / "results").exists()


@pytest.mark.engine
def test_quick_dag_end_to_end(tmp_path):
    config = tmp_path / "quick.yaml"
    shutil.copy(ROOT / "config" / "quick.yaml", config)
    result = snakemake("--cores", "2", "--configfile", str(config), "--directory", str(tmp_path))
    assert result.returncode == 0, result.stderr[-3000:]
    out = tmp_path / "results" / "quick"
    summary = json.loads((out / "summary.json").read_text())
    bed = summary["soil_bin"]
    assert 0.36 < bed["porosity"] < 0.5 and 100 < bed["particles"]
    # the density correction brings the bed to the target bulk density
    assert bed["bulk_density_kg_m3"] == pytest.approx(bed["target_bulk_density_kg_m3"], rel=0.03)
    # The calibration loop, run for real, reaches the paper's soil within its tolerance.
    cal = summary["calibration"]
    assert cal["converged"] and cal["iterations"] <= 6
    assert cal["yade_cohesion_pa"] == pytest.approx(7065, rel=0.10)
    assert cal["yade_friction_angle_deg"] == pytest.approx(32, abs=1.0)
    assert 0 < cal["shear_box_friction_angle_deg"] < 90
    history = pd.read_csv(out / "calibration" / "history.csv")
    assert len(history) == cal["iterations"] and history.converged.iloc[-1]
    assert "| iteration | friction |" in (out / "calibration" / "history.md").read_text()
    material = json.loads((out / "calibration" / "material.json").read_text())
    assert material["yade"]["normal_cohesion"] > 0 and material["micro"] == cal["micro"]
    # Tool passes: every condition, draft positive and deeper is harder at each rake angle.
    passes = pd.DataFrame(summary["passes"])
    assert len(passes) == 4 and (passes.draft_mean_n > 0).all()
    for _, by_rake in passes.groupby("rake_deg"):
        by_depth = by_rake.sort_values("depth_m")
        assert by_depth.draft_mean_n.iloc[-1] > by_depth.draft_mean_n.iloc[0]
    table = pd.read_csv(out / "passes" / "draft.csv")
    assert list(table.columns[:6]) == ["rake_deg", "speed_m_s", "depth_m", "draft_mean_n",
                                       "draft_std_n", "draft_ci95_n"]
    for mesh in ("rake_deg~10", "rake_deg~15", "rake_deg~25"):
        meta = json.loads((out / "meshes" / mesh / "sweep.json").read_text())
        assert abs(meta["rake_deg_measured"] - float(mesh.split("~")[1])) < 0.5
    assert {"fig02_tool_mesh", "fig05_shear_box", "fig06_stress_strain", "fig07_specimen_bonds",
            "fig08_mohr_circles", "fig11_draft_validation", "fig12_draft_speeds"} <= set(summary["figures"])
    for name, path in summary["figures"].items():
        png = out / path
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000, name
    assert summary["engines"] == {"liggghts": "LIGGGHTS-PUBLIC 3.8.0", "yade": "2023.02a"}
    for stage in summary["performance"].values():
        assert stage["particle_steps_per_s"] > 1e4 and stage["wall_time_s"] > 0
    for folder in (out / "soil_bin", out / "calibration", out / "shear_box", out / "passes"):
        assert not [p for p in folder.rglob(".*-run-*")], "staging folders left behind"
    # A second run has nothing to do.
    again = snakemake("--cores", "2", "--configfile", str(config), "--directory", str(tmp_path), "-n")
    assert "Nothing to be done" in again.stdout + again.stderr
