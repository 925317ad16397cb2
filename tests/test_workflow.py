"""The Snakemake workflow as a user runs it: lint, dry runs, bad configs, the quick DAG end to end."""

from __future__ import annotations

import json
import re
import shutil

import pandas as pd
import pytest
import yaml

from analysis.study import NO_MEASUREMENT
from calibration.first_round import keyed_plan
from calibration.peaks import fit_peaks
from calibration.targets import resolve_target
from dempipe.config import load_config, validate_config
from dempipe.render import sha256_text
from tests.conftest import QUICK_CELL_SOIL, ROOT, snakemake

# a calibration's folder in the dry run's listing
CALIBRATION = "results/calibrations/{engine}/[0-9a-f]{{12}}"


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
    # the specimens (packing seeds) at 1, 4 and 10 kPa: YADE's 39, 6 and 33, LIGGGHTS's 20, 3
    # and 30, both in the triaxial cell, in the calibration store that every config on this
    # soil shares
    counts = {engine: paper["calibration"][f"{engine}_specimens_per_stress"]
              for engine in ("yade", "liggghts")}
    assert counts == {"yade": [39, 6, 33], "liggghts": [20, 3, 30]}
    assert paper["liggghts_soil"]["calibration_test"] == "triaxial"
    for engine, leaf in (("yade", "curve.csv"), ("liggghts", "curve.txt")):
        store = CALIBRATION.format(engine=engine)
        for pressure, count in zip(paper["triaxial"]["confining_pressures_pa"], counts[engine]):
            for seed in range(1, count + 1):
                assert re.search(f"{store}/iter0/sigma3_pa~{pressure}/seed~{seed}/{leaf}", text)
            assert f"{store}/iter0/sigma3_pa~{pressure}/seed~{count + 1}/" not in text
    assert re.search(rf"^run_triaxial\s+{sum(counts['yade'])}$", text, re.M)
    assert re.search(rf"^run_liggghts_cell\s+{sum(counts['liggghts'])}$", text, re.M)
    assert "run_liggghts_shear_box" not in text
    # the YADE box's check: three seeds at each normal stress
    boxes = paper["shear_box"]["yade_check_specimens_per_stress"]
    assert boxes == 3
    assert re.search(rf"^run_shear_box\s+{boxes * len(paper['shear_box']['normal_stresses_pa'])}$",
                     text, re.M)
    # Figs. 12-14's grid (6 rake angles x 5 speeds at 20 cm) on six beds and Fig. 11's
    # validation pass on eight
    assert re.search(r"^run_pass\s+188$", text, re.M) and re.search(r"^fill_bin\s+8$", text, re.M)
    for seed in range(1, 9):
        assert f"results/paper/passes/rake_deg~15/speed_m_s~3.6/depth_m~0.12/seed~{seed}/force.txt" in text
    assert "results/paper/passes/rake_deg~5/speed_m_s~2/depth_m~0.2/seed~6/force.txt" in text
    assert "results/paper/passes/rake_deg~5/speed_m_s~2/depth_m~0.2/seed~7" not in text
    assert "results/paper/report.html" in text
    # a finished round's bookkeeping goes before the next engine run: it unlocks a round
    priority = job_priorities(text)
    engine_runs = priority["run_triaxial"] | priority["run_liggghts_cell"]
    for rule in ("calibration_start", "triaxial_strength", "liggghts_strength",
                 "calibration_fit"):
        assert min(priority[rule]) > max(engine_runs), (rule, priority[rule], engine_runs)
    assert min(engine_runs) > max(priority["run_pass"] | priority["fill_bin"])


def job_priorities(dry_run_text: str) -> dict[str, set[int]]:
    """Rule name -> the priorities of its jobs in a dry run's listing (0 when not shown)."""
    priorities: dict[str, set[int]] = {}
    for block in re.split(r"^(?:local)?(?:rule|checkpoint) ", dry_run_text, flags=re.M)[1:]:
        name = block.split(":", 1)[0]
        shown = re.search(r"^\s+priority: (\d+)$", block.split("\n\n")[0], re.M)
        priorities.setdefault(name, set()).add(int(shown.group(1)) if shown else 0)
    return priorities


def test_table2_config_calibrates_to_table2_peaks_at_its_stresses(tmp_path):
    result = snakemake("--dry-run", "--configfile", str(ROOT / "config" / "paper_table2.yaml"),
                       "--directory", str(tmp_path))
    assert result.returncode == 0, result.stderr
    text = result.stdout + result.stderr
    for pressure in (1000, 4000, 10000):
        assert re.search(CALIBRATION.format(engine="yade") + f"/iter0/sigma3_pa~{pressure}/seed~1/curve.csv", text)


def test_replicates_multiply_the_beds_and_passes(tmp_path):
    config = yaml.safe_load((ROOT / "config" / "quick.yaml").read_text())
    config["study"]["replicates"] = 3
    path = tmp_path / "quick.yaml"
    path.write_text(yaml.safe_dump(config))
    result = snakemake("--dry-run", "--configfile", str(path), "--directory", str(tmp_path))
    assert result.returncode == 0, result.stderr
    text = result.stdout + result.stderr
    assert re.search(r"^fill_bin\s+3$", text, re.M) and re.search(r"^run_pass\s+12$", text, re.M)
    for seed in (1, 2, 3):
        assert f"results/quick/soil_bin/seed~{seed}/corrected/settled.restart" in text


def test_a_sweep_names_its_outputs_and_multiplies_only_what_it_changes(tmp_path):
    config = yaml.safe_load((ROOT / "config" / "quick.yaml").read_text())
    config["study"]["sweep"] = {"tool.geometry.wing_span_m": [0.2, 0.3],
                                "contact.tool_friction": [0.3, 0.6],
                                "soil.bulk_density_kg_m3": [1800, 1850]}
    path = tmp_path / "quick.yaml"
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    result = snakemake("--dry-run", "--configfile", str(path), "--directory", str(tmp_path))
    assert result.returncode == 0, result.stderr
    text = result.stdout + result.stderr
    # 4 grid conditions x 8 swept combinations; a mesh per rake and span (and the config's own
    # tool), a bed per bulk density, one calibration
    assert re.search(r"^run_pass\s+32$", text, re.M) and re.search(r"^sweep_mesh\s+5$", text, re.M)
    assert re.search(r"^fill_bin\s+2$", text, re.M) and re.search(r"^calibration_start\s+2$", text, re.M)
    assert re.search(r"^figure_draft_sweep\s+1$", text, re.M)
    assert ("results/quick/passes/rake_deg~25/speed_m_s~3/depth_m~0.14/wing_span_m~0.3/"
            "tool_friction~0.6/bulk_density_kg_m3~1800/seed~1/force.txt") in text
    assert "results/quick/meshes/rake_deg~25/wing_span_m~0.3/sweep.stl" in text
    assert "results/quick/soil_bin/bulk_density_kg_m3~1800/seed~1/corrected/settled.restart" in text


@pytest.mark.parametrize("change, message", [
    (lambda c: c["contact"].update(friction="0.3\nrun 10"), "contact.friction: value"),
    (lambda c: c.update(colour="red"), "unknown key(s) 'colour'"),
    (lambda c: c["triaxial"].update(confining_pressures_pa=[]), "confining_pressures_pa: value []"),
    (lambda c: c["calibration"].update(target={"soil_type": "peat"}), "soil_type: value 'peat'"),
    (lambda c: c["study"].update(rake_deg=[95]), "study.rake_deg"),
    (lambda c: c["study"].update(speed_m_s=[]), "study.speed_m_s: value []"),
    (lambda c: c["study"].update(sweep={"contact.tool_friction": [0.5, 7]}),
     "study.sweep.contact.tool_friction[1] = 7: contact.tool_friction: value 7 is not allowed"),
    (lambda c: c.update(measurements={"draft_series_file": "data/none.csv"}),
     "measurements.draft_series_file: value 'data/none.csv' is not a file"),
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


def calibration_folder(out, engine):
    """The one calibration of ``engine`` in a results folder's shared store."""
    (folder,) = (out.parent / "calibrations" / engine).iterdir()
    return folder


@pytest.mark.engine
def test_quick_dag_end_to_end(quick_run):
    out, config, result = quick_run
    assert result.returncode == 0, result.stderr[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    bed = summary["soil_bin"]
    assert 0.36 < bed["porosity"] < 0.5 and 100 < bed["particles"]
    # the density correction brings the bed to the target bulk density
    assert bed["bulk_density_kg_m3"] == pytest.approx(bed["target_bulk_density_kg_m3"], rel=0.03)
    # The YADE calibration loop, run for real, reaches the paper's soil within its tolerance.
    cal = summary["calibration"]
    assert cal["converged"] and cal["iterations"] <= 4
    assert cal["yade_cohesion_pa"] == pytest.approx(7065, rel=0.10)
    assert cal["yade_friction_angle_deg"] == pytest.approx(32, abs=1.0)
    assert 0 < cal["shear_box_friction_angle_deg"] < 90
    yade_dir, liggghts_dir = (calibration_folder(out, e) for e in ("yade", "liggghts"))
    # each calibration is named by the inputs its first round ran, as they were rendered
    cfg = load_config(config)
    plan = keyed_plan(cfg, out="results/quick", target=resolve_target(cfg["calibration"]["target"]))
    for engine, folder in (("yade", yade_dir), ("liggghts", liggghts_dir)):
        assert folder.name == plan.calibration_key(engine)
        ran = {}
        for name in plan.specimens[engine]:
            (context,) = (folder / "iter0" / name).glob("*.context.json")
            ran[name] = json.loads(context.read_text())
        assert sha256_text(json.dumps(ran, sort_keys=True)) == plan.first_round[engine]
    history = pd.read_csv(yade_dir / "history.csv")
    assert len(history) == cal["iterations"] and history.converged.iloc[-1]
    assert re.search(r"\|\s*iteration\s*\|\s*friction\s*\|", (yade_dir / "history.md").read_text())
    material = json.loads((yade_dir / "material.json").read_text())
    assert material["yade"]["normal_cohesion"] > 0 and material["micro"] == cal["micro"]
    # The LIGGGHTS loop, its shear box on the bin's soil, reaches the target too.
    liggghts = json.loads((liggghts_dir / "material.json").read_text())
    assert 1 <= liggghts["iterations"] <= 4 and liggghts["test"] == "shear_box"
    assert cal["liggghts_converged"] and liggghts["converged"]
    assert cal["liggghts_cohesion_pa"] == pytest.approx(7065, rel=0.10)
    assert cal["liggghts_friction_angle_deg"] == pytest.approx(32, abs=1.0)
    # the fits pool three specimens at each stress (triaxial: 2, shear box: 3), with intervals
    assert cal["specimens_per_fit"] == {"yade": 6, "liggghts": 9}
    for engine in ("yade", "liggghts"):
        assert 0 < cal[f"{engine}_cohesion_ci95_pa"] < 1e5
        assert 0 < cal[f"{engine}_friction_angle_ci95_deg"] < 45
        # wider intervals than the tolerance ask for more specimens than the fit has
        if not cal[f"{engine}_interval_within_tolerance"]:
            assert cal[f"{engine}_specimens_for_tolerance"] > cal["specimens_per_fit"][engine]
    # the YADE line through two stresses cannot be tested for straightness; the LIGGGHTS
    # boxes' line through three, with three boxes each, is
    assert cal["yade_lack_of_fit"] is None
    offsets = cal["liggghts_lack_of_fit"]["offsets"]
    assert [o["stress_pa"] for o in offsets] == [1000, 4000, 10000]
    assert all(o["specimens"] == 3 and o["offset_ci95_pa"] > 0 for o in offsets)
    # the check reads its cells as the calibrations read theirs: at the nominal pressures
    check = json.loads((out / "liggghts_triaxial" / "fit.json").read_text())
    cells = pd.read_csv(out / "liggghts_triaxial" / "strength.csv")
    assert check["friction_angle_deg"] == pytest.approx(fit_peaks(cells, "triaxial").friction_angle, rel=1e-9)
    # the bin's soil in the cell beside the YADE material at each of YADE's pressures
    assert [row["confining_pressure_pa"] for row in cal["peak_agreement"]] == [10000, 40000]
    assert all(row["yade_specimens"] == 3 and row["liggghts_specimens"] == 3
               and row["liggghts_mean_peak_sigma1_pa"] > row["confining_pressure_pa"]
               for row in cal["peak_agreement"])
    # the passes run the calibrated soil: its plasticity depth is in every pass deck
    depth = liggghts["liggghts"]["plasticity_depth"]
    for deck in (out / "passes").rglob("pass.in"):
        assert f"coefficientPlasticityDepth peratomtypepair 2 {depth!r}" in deck.read_text()
    # Tool passes: every condition, draft positive and deeper is harder at each rake angle.
    passes = pd.DataFrame(summary["passes"])
    assert len(passes) == 4 and (passes.draft_mean_n > 0).all() and (passes.replicates == 1).all()
    for _, by_rake in passes.groupby("rake_deg"):
        by_depth = by_rake.sort_values("depth_m")
        assert by_depth.draft_mean_n.iloc[-1] > by_depth.draft_mean_n.iloc[0]
    table = pd.read_csv(out / "passes" / "draft.csv")
    assert list(table.columns[:6]) == ["rake_deg", "speed_m_s", "depth_m", "draft_mean_n",
                                       "draft_std_n", "draft_ci95_n"]
    # the analytical models beside the DEM: positive, deeper is harder
    analytic = pd.read_csv(out / "analysis" / "analytic_comparison.csv")
    for soil in ("target", "bin_soil"):
        reece, mckyes = analytic[f"reece_{soil}_n"], analytic[f"mckyes_ali_{soil}_n"]
        assert (reece > 0).all() and (mckyes > reece).all()
        assert (analytic[f"godwin_sweep_{soil}_n"] > analytic[f"godwin_shank_{soil}_n"]).all()
        for _, by_rake in analytic.groupby("rake_deg"):
            assert by_rake.sort_values("depth_m")[f"reece_{soil}_n"].is_monotonic_increasing
    # one speed in the quick grid: no quadratic surface, and the reason is given
    fit = summary["draft_fit"]
    assert not fit["fitted"] and "cannot fix a quadratic" in fit["reason"]
    assert summary["measurements"] == {"supplied": False, "note": NO_MEASUREMENT}
    for mesh in ("rake_deg~10", "rake_deg~15", "rake_deg~25"):
        meta = json.loads((out / "meshes" / mesh / "sweep.json").read_text())
        assert abs(meta["rake_deg_measured"] - float(mesh.split("~")[1])) < 0.5
    assert {"fig02_tool_mesh", "fig05_shear_box", "fig06_stress_strain", "fig07_specimen_bonds",
            "fig08_mohr_circles", "fig09_pass_3d", "fig10_force_network", "fig11_draft_validation",
            "fig12_draft_speeds", "fig13_draft_rake", "fig14_draft_surface"} <= set(summary["figures"])
    for name, path in summary["figures"].items():
        png = out / path
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000, name
    report = (out / "report.html").read_text()
    assert report.count("data:image/png;base64,") == len(summary["figures"])
    assert "Table 2: calibration history, liggghts" in report and NO_MEASUREMENT in report
    assert set(summary["engines"]) == {"liggghts", "yade"} and all(summary["engines"].values())
    for stage in summary["performance"].values():
        assert stage["particle_steps_per_s"] > 1e4 and stage["wall_time_s"] > 0
    for folder in (out / "soil_bin", out.parent / "calibrations", out / "shear_box", out / "passes"):
        assert not [p for p in folder.rglob(".*-run-*")], "staging folders left behind"
    # A second run has nothing to do.
    again = snakemake("--cores", "2", "--configfile", str(config), "--directory", str(out.parent.parent), "-n")
    assert "Nothing to be done" in again.stdout + again.stderr


@pytest.mark.engine
def test_sweeping_the_tool_friction_reruns_only_the_passes_and_changes_the_draft(quick_run, tmp_path):
    out, config, result = quick_run
    assert result.returncode == 0, result.stderr[-3000:]
    # a copy of the finished quick run (the other tests read the original), with its metadata
    work = tmp_path / "work"
    shutil.copytree(out.parent.parent, work, symlinks=True,
                    ignore=shutil.ignore_patterns("locks", "incomplete"))
    swept = yaml.safe_load(config.read_text())
    swept["study"]["sweep"] = {"contact.tool_friction": [0.6, 0.05]}
    path = tmp_path / "quick.yaml"  # the same name: the same results folder
    path.write_text(yaml.safe_dump(swept, sort_keys=False))
    plan = snakemake("--dry-run", "--configfile", str(path), "--directory", str(work))
    text = plan.stdout + plan.stderr
    assert plan.returncode == 0, text[-3000:]
    assert re.search(r"^run_pass\s+8$", text, re.M)
    for rule in ("run_triaxial", "run_liggghts_shear_box", "run_shear_box",
                 "run_liggghts_triaxial", "fill_bin", "densify_bin", "sweep_mesh"):
        assert not re.search(rf"^{rule}\s+\d+$", text, re.M), f"{rule} would rerun"
    # a study under another name on the same soil reuses the calibrations and starts at the bin
    other = tmp_path / "other_study.yaml"
    other.write_text(path.read_text())
    fresh = snakemake("--dry-run", "--configfile", str(other), "--directory", str(work))
    listing = fresh.stdout + fresh.stderr
    assert fresh.returncode == 0, listing[-3000:]
    assert re.search(r"^fill_bin\s+1$", listing, re.M), listing[-3000:]
    for rule in ("calibration_start", "run_triaxial", "run_liggghts_shear_box"):
        assert not re.search(rf"^{rule}\s+\d+$", listing, re.M), f"{rule} would rerun"
    run = snakemake("--cores", "2", "--configfile", str(path), "--directory", str(work))
    assert run.returncode == 0, run.stderr[-3000:]
    results = work / "results" / "quick"
    decks = list((results / "passes").rglob("tool_friction~0.05/seed~1/pass.in"))
    assert len(decks) == 4
    for deck in decks:
        assert re.search(r"coefficientFriction peratomtypepair 2 \S+ 0\.05 0\.05 0\.05", deck.read_text())
    table = pd.read_csv(results / "passes" / "draft.csv")
    assert len(table) == 8 and set(table.tool_friction) == {0.6, 0.05}
    grid = ["rake_deg", "speed_m_s", "depth_m"]
    rough = table[table.tool_friction == 0.6].set_index(grid).sort_index()
    smooth = table[table.tool_friction == 0.05].set_index(grid).sort_index()
    # friction on the blade adds to the draft (Reece: F sin(alpha + delta)); over the four
    # conditions the difference stands well outside the passes' combined intervals
    gain = float((rough.draft_mean_n - smooth.draft_mean_n).mean())
    noise = float(((rough.draft_ci95_n**2 + smooth.draft_ci95_n**2) ** 0.5).mean()) / 2
    assert gain > noise, (rough.draft_mean_n.tolist(), smooth.draft_mean_n.tolist())
    summary = json.loads((results / "summary.json").read_text())
    assert {p["tool_friction"] for p in summary["passes"]} == {0.6, 0.05}
    assert (results / summary["figures"]["fig15_draft_sweep"]).stat().st_size > 10_000


@pytest.mark.engine
def test_the_liggghts_loop_calibrates_the_bins_soil_in_the_triaxial_cell(tmp_path):
    raw = yaml.safe_load((ROOT / "config" / "quick.yaml").read_text())
    raw["liggghts_soil"].update(QUICK_CELL_SOIL)
    # and the cell's size study: its own cells and cells of twice the spheres
    raw["size_study"] = {"particle_factors": [1, 2], "tests": ["liggghts_triaxial"]}
    config = tmp_path / "quick_cell.yaml"
    config.write_text(yaml.safe_dump(raw, sort_keys=False))
    cfg = validate_config(raw)
    plan = keyed_plan(cfg, out="results/quick_cell",
                      target=resolve_target(cfg["calibration"]["target"]))
    result = snakemake("--cores", "2", "--configfile", str(config), "--directory", str(tmp_path),
                       plan.material("liggghts"), plan.size_study_outputs["size_study_table"])
    assert result.returncode == 0, result.stderr[-3000:]
    assert (tmp_path / "results" / "quick_cell" / "logs" / "run_liggghts_cell").is_dir()
    material = json.loads((tmp_path / plan.material("liggghts")).read_text())
    # the cell's peaks, Mohr circles and their envelope meet the target within its tolerance
    assert material["test"] == "triaxial" and material["converged"]
    assert material["specimens"] == 3 * len(cfg["triaxial"]["confining_pressures_pa"])
    assert material["cohesion_pa"] == pytest.approx(7065, rel=0.10)
    assert material["friction_angle_deg"] == pytest.approx(32, abs=1.0)
    assert material["liggghts"]["rolling_model"] == "epsd"
    decks = list((tmp_path / plan.iteration_dir("liggghts", 0)).rglob("triaxial.in"))
    assert len([deck for deck in decks if "particles~" not in str(deck)]) == material["specimens"]
    assert all("rolling_friction epsd\n" in deck.read_text() for deck in decks)
    # the size study reads the calibration's own cells at 1x and cells of twice the spheres,
    # which are still the cohesive, frictional soil (their side grows by 2^(1/3) in diameters)
    sizes = pd.read_csv(tmp_path / plan.size_study_outputs["size_study_table"]).set_index("particle_factor")
    assert list(sizes.test) == ["liggghts_triaxial"] * 2
    own, doubled = sizes.loc[1.0], sizes.loc[2.0]
    assert own.cohesion_pa == pytest.approx(material["cohesion_pa"], rel=1e-9)
    assert doubled.particles == 2 * cfg["triaxial"]["specimen_particles"]
    assert doubled.specimen_side_largest_diameters / own.specimen_side_largest_diameters == pytest.approx(2 ** (1 / 3), rel=0.05)
    assert doubled.cohesion_pa > 0.5 * 7065 and 25 < doubled.friction_angle_deg < 40, doubled.to_dict()
