"""`make bench`: the toolkit's cost against hand-written engine inputs, as ratios in one run,
and a paper-scale pass's wall time, memory and MPI agreement.

The machine is shared and noisy, so each benchmark alternates the two variants (A B A B ...)
and reports the median of the per-pair ratios; absolute rates are given for orientation only.
"""

from __future__ import annotations

import argparse
import math
import platform
import random
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

from analysis.draft import read_force_series, summarise_draft
from analysis.rupture import pass_rupture_distance
from bench.dag_cost import dag_cost
from calibration.materials import initial_micro, yade_material
from calibration.triaxial import triaxial_context
from dempipe.atomic import read_json, write_json, write_text
from dempipe.config import load_config
from dempipe.geometry import SweepGeometry
from dempipe.render import render
from dempipe.runner import engine_environment
from dempipe.soil_model import SKIN_RADII, liggghts_material
from dempipe.stage import read_context, render_input, run_input
from dempipe.sweep import study_conditions
from meshes.tool import make_sweep, metadata_path
from soil_bin.bed import settle_bed, write_soil_material
from soil_bin.contexts import PASS_SKIN_RADII
from soil_bin.passes import place_for_pass, render_pass

ROOT = Path(__file__).resolve().parent.parent
HANDWRITTEN = re.compile(r"HANDWRITTEN particles (\d+) steps (\d+) consolidation (\d+) scratch (\S+)")


def cloud_csv(context: dict) -> tuple[float, str]:
    """The cube side and loose cloud (CSV) of this context, by the template's own generator."""
    radii, counts = context["class_radii"], context["class_counts"]
    solid = sum(n * 4.0 / 3.0 * math.pi * r**3 for r, n in zip(radii, counts))
    side = (solid / 0.25) ** (1.0 / 3.0)  # as templates/yade/triaxial.py.j2
    namespace = {"random": random, "Vector3": lambda *c: c}
    exec(render("yade/loose_cloud.py.j2", {}), namespace)  # our own template, no user input
    spheres = namespace["loose_cloud"]((side, side, side), radii, counts, context["seed"])
    rows = ["x,y,z,r"] + [f"{c[0]!r},{c[1]!r},{c[2]!r},{r!r}" for c, r in spheres]
    return side, "\n".join(rows) + "\n"


def triaxial_overhead(config_path: Path, out: Path, repeats: int, max_strain: float) -> dict:
    """Particle-steps/s of the rendered triaxial script vs a plain hand-written one."""
    config = load_config(config_path)
    config["triaxial"]["max_axial_strain"] = max_strain
    material = yade_material(config["particles"], config["contact"], config["bond"],
                             {**initial_micro(config["contact"]), "strength_scale": 40.0})
    pressure = config["triaxial"]["confining_pressures_pa"][0]
    context = triaxial_context(config["seed"], config["particles"], material, config["triaxial"],
                               pressure)
    script = out / "triaxial.py"
    render_input("yade/triaxial.py.j2", context, script)
    side, cloud_text = cloud_csv(context)
    params, cloud = out / "handwritten.json", out / "cloud.csv"
    write_json(params, {**context, "side": side})
    write_text(cloud, cloud_text)
    pairs = []
    for i in range(repeats):
        record = run_input("yade", script, outputs={"curve_file": out / f"curve{i}.csv"},
                           log_path=out / f"toolkit{i}.log",
                           provenance_path=out / f"toolkit{i}.provenance.json",
                           seed=config["seed"], time_limit_s=3600)
        toolkit = record["particle_steps_per_s"]
        start = time.monotonic()
        done = subprocess.run(["yade", "-j", "1", "-n", "-x",
                               str(ROOT / "bench" / "handwritten_triaxial.py"), str(params),
                               str(cloud)],
                              cwd=out, capture_output=True, text=True, env=engine_environment(),
                              check=False, timeout=3600)
        wall = time.monotonic() - start
        write_text(out / f"handwritten{i}.log", done.stdout + done.stderr)
        found = HANDWRITTEN.search(done.stdout)
        if found:  # YADE never removes its scratch folder; the toolkit's launcher does (runner)
            shutil.rmtree(found.group(4), ignore_errors=True)
        if done.returncode != 0 or not found:
            raise RuntimeError(f"hand-written triaxial failed:\n{done.stdout[-2000:]}{done.stderr[-2000:]}")
        handwritten = int(found.group(1)) * int(found.group(2)) / wall
        pairs.append({"toolkit_particle_steps_per_s": toolkit,
                      "handwritten_particle_steps_per_s": handwritten,
                      "toolkit_steps": record["steps"], "handwritten_steps": int(found.group(2)),
                      "cost_ratio": handwritten / toolkit})
        print(f"triaxial pair {i}: toolkit {toolkit:.3g}, hand-written {handwritten:.3g} "
              f"particle-steps/s", file=sys.stderr)
    ratio = statistics.median(p["cost_ratio"] for p in pairs)
    return {"particles": record["particles"], "max_axial_strain": max_strain, "pairs": pairs,
            "median_cost_ratio": ratio, "target_cost_ratio": 1.03, "met": ratio <= 1.03}


def _bed(config: dict, out: Path) -> Path:
    """A settled, density-corrected bed of ``config`` with the LIGGGHTS soil the calibration
    starts from; returns its restart file."""
    write_soil_material(out / "material.json", liggghts_material(
        config["contact"], config["liggghts_soil"], initial_micro(config["liggghts_soil"])))
    steps = settle_bed(out / "bed", material_path=out / "material.json", seed=config["seed"],
                       particles=config["particles"], contact=config["contact"],
                       soil=config["soil"], bin_cfg=config["bin"], fill=config["fill"],
                       time_limit_s=3600)
    return steps["corrected"]["folder"] / "settled.restart"


def pass_overhead(config_path: Path, out: Path, repeats: int) -> dict:
    """A paper-scale validation pass with the automatic time step: wall time through the
    toolkit against the same rendered deck run by hand, peak memory, and 2 MPI ranks."""
    config = load_config(config_path)
    config["fill"].pop("timestep_s", None)  # the automatic time step
    condition = config["study"].get("validation", study_conditions(config["study"])[0])
    restart = _bed(config, out)
    geometry = SweepGeometry(**{**config["tool"]["geometry"], "rake_deg": condition["rake_deg"]})
    make_sweep(geometry, out / "sweep.stl", element_size=config["particles"]["radius_min_m"],
               depth=condition["depth_m"])
    place_for_pass(out / "sweep.stl", restart.with_name("packing.json"), out / "tool.stl", bin_cfg=config["bin"],
                   depth=condition["depth_m"], gap=config["particles"]["radius_max_m"])
    render_pass(out / "material.json", out / "tool.stl", out / "pass.in", particles=config["particles"],
                contact=config["contact"], bin_cfg=config["bin"], fill=config["fill"],
                passes=config["passes"], speed=condition["speed_m_s"],
                end_clearance=2 * config["particles"]["radius_max_m"])
    context = read_context(out / "pass.in")
    hand = out / "by_hand"
    hand.mkdir(exist_ok=True)
    for name, source in ((context["restart_file"], restart), (context["tool_file"], out / "tool.stl"),
                         ("pass.in", out / "pass.in")):
        (hand / name).unlink(missing_ok=True)
        (hand / name).symlink_to(source.resolve())

    def toolkit(i, ranks=1):
        return run_input("liggghts", out / "pass.in",
                         outputs={"force_file": out / f"force{i}_np{ranks}.txt",
                                  "snapshot_file": out / f"snapshot{i}_np{ranks}.txt"},
                         inputs={"restart_file": restart, "tool_file": out / "tool.stl"},
                         log_path=out / f"pass{i}_np{ranks}.log",
                         provenance_path=out / f"pass{i}_np{ranks}.provenance.json",
                         seed=config["seed"], time_limit_s=3600, ranks=ranks)

    pairs = []
    for i in range(repeats):
        record = toolkit(i)
        start = time.monotonic()
        with open(hand / f"run{i}.log", "w", encoding="utf-8") as log:
            done = subprocess.run(["liggghts", "-in", "pass.in", "-log", "none", "-echo", "screen"],
                                  cwd=hand, stdout=log, stderr=subprocess.STDOUT,
                                  env=engine_environment(), check=False, timeout=3600)
        by_hand = time.monotonic() - start
        if done.returncode != 0:
            raise RuntimeError(f"the pass run by hand failed, see {hand / f'run{i}.log'}")
        pairs.append({"toolkit_wall_s": record["wall_time_s"], "by_hand_wall_s": by_hand,
                      "wall_ratio": record["wall_time_s"] / by_hand,
                      "peak_memory_mb": record["peak_memory_mb"]})
        print(f"pass pair {i}: toolkit {record['wall_time_s']:.1f} s, by hand {by_hand:.1f} s",
              file=sys.stderr)
    skin = skin_comparison(out, context, restart, r_min=config["particles"]["radius_min_m"],
                           seed=config["seed"], repeats=repeats)
    placement = read_json(metadata_path(out / "tool.stl"))
    drafts = {}
    for ranks in (1, 2):
        if ranks == 2:
            toolkit(0, ranks=2)
        rupture = pass_rupture_distance(out / f"snapshot0_np{ranks}.txt", context=context,
                                        placement=placement)
        drafts[ranks] = summarise_draft(read_force_series(out / f"force0_np{ranks}.txt"),
                                        tool_length=placement["length_m"],
                                        rupture_distance=rupture,
                                        bin_length=config["bin"]["length_m"])
    difference = abs(drafts[2]["draft_mean_n"] - drafts[1]["draft_mean_n"])
    combined_ci = math.hypot(drafts[1]["draft_ci95_n"], drafts[2]["draft_ci95_n"])
    ratio = statistics.median(p["wall_ratio"] for p in pairs)
    wall = statistics.median(p["toolkit_wall_s"] for p in pairs)
    memory = max(p["peak_memory_mb"] for p in pairs)
    return {
        "condition": condition, "particles": record["particles"], "steps": record["steps"],
        "timestep_s": context["timestep"], "pairs": pairs,
        "median_toolkit_wall_s": wall, "target_wall_s": 60.0, "wall_met": wall <= 60.0,
        "median_wall_ratio": ratio, "target_wall_ratio": 1.03, "ratio_met": ratio <= 1.03,
        "peak_memory_mb": memory, "target_memory_mb": 500.0, "memory_met": memory < 500.0,
        "draft_one_rank": drafts[1], "draft_two_ranks": drafts[2],
        "mpi_difference_n": difference, "mpi_combined_ci95_n": combined_ci,
        "mpi_met": difference <= combined_ci,
        "skin": skin,
    }


BUILDS = re.compile(r"Neighbor list builds = (\d+)")


def skin_comparison(out: Path, context: dict, restart: Path, *, r_min: float, seed: int,
                    repeats: int) -> dict:
    """The pass deck at its own neighbour skin against the same deck at the other decks' (the
    tool's motion sets a pass's rebuilds; soil_bin.contexts.PASS_SKIN_RADII), alternated:
    wall times and neighbour-list builds."""
    decks = {"pass": out / "pass.in", "soil_model": out / "pass_soil_model_skin.in"}
    render_input("liggghts/pass.in.j2", {**context, "skin": SKIN_RADII * r_min},
                 decks["soil_model"])
    runs = {name: [] for name in decks}
    for i in range(repeats):
        for name, deck in decks.items():
            log = out / f"skin_{name}{i}.log"
            record = run_input(
                "liggghts", deck, outputs={"force_file": out / f"skin_{name}{i}.txt"},
                inputs={"restart_file": restart, "tool_file": out / "tool.stl"}, log_path=log,
                provenance_path=out / f"skin_{name}{i}.provenance.json", seed=seed,
                time_limit_s=3600)
            runs[name].append({"wall_s": record["wall_time_s"],
                               "builds": int(BUILDS.search(log.read_text()).group(1))})
    ratio = statistics.median(own["wall_s"] / other["wall_s"]
                              for own, other in zip(runs["pass"], runs["soil_model"]))
    return {"pass_skin_radii": PASS_SKIN_RADII, "soil_model_skin_radii": SKIN_RADII, "runs": runs,
            "median_wall_ratio": ratio, "met": ratio < 1.0}


def _dag(config_path: Path, folder: Path, cores: int) -> float:
    """Wall time of one whole DAG from an empty results folder (its log: ``dag_log``)."""
    folder.mkdir(parents=True, exist_ok=True)
    shutil.rmtree(folder / "results", ignore_errors=True)
    shutil.rmtree(folder / ".snakemake", ignore_errors=True)
    config = folder / config_path.name
    shutil.copy(config_path, config)
    start = time.monotonic()
    done = subprocess.run([str(Path(sys.executable).with_name("snakemake")), "-s",
                           str(ROOT / "Snakefile"), "--cores", str(cores), "--configfile",
                           str(config), "--directory", str(folder)], cwd=ROOT,
                          capture_output=True, text=True, check=False)
    wall = time.monotonic() - start
    if done.returncode != 0:
        raise RuntimeError(f"the {config_path.stem} DAG failed:\n{done.stderr[-3000:]}")
    return wall


def dag_log(folder: Path) -> str:
    """Snakemake's log of the latest DAG run in ``folder``."""
    return max((folder / ".snakemake" / "log").glob("*.snakemake.log")).read_text()


def restart_reuse(results: Path) -> dict:
    """The grid's engine time with one settled bed for all passes against a fill (and density
    correction) per pass, from the stage wall times of one run."""
    summary = read_json(results / "summary.json")
    stages = summary["performance"]
    bed = sum(v["wall_time_s"] for k, v in stages.items() if k.startswith(("fill_bin", "densify_bin")))
    passes = [v["wall_time_s"] for k, v in stages.items() if k.startswith("pass ")]
    beds = sum(1 for k in stages if k.startswith("fill_bin"))
    shared = bed + sum(passes)
    per_pass = len(passes) * bed / beds + sum(passes)
    return {"bed_s": bed, "passes": len(passes), "passes_s": sum(passes),
            "one_bed_grid_s": shared, "bed_per_pass_grid_s": per_pass,
            "saving_fraction": 1.0 - shared / per_pass,
            # what each replicate bed adds: its fill, its correction and its pass of every condition
            "replicates": beds, "per_replicate_s": shared / beds}


def workflow_times(out: Path, with_paper: bool) -> dict:
    """Whole-DAG wall times: quick on 2 cores and on 1 (alternated), the paper case on 2."""
    quick = ROOT / "config" / "quick.yaml"
    two = _dag(quick, out / "quick_cores2", 2)
    one = _dag(quick, out / "quick_cores1", 1)
    quick_results = out / "quick_cores2" / "results" / "quick"
    result = {"quick_cores2_s": two, "quick_cores1_s": one, "speedup_cores2": one / two,
              "quick_target_s": QUICK_TARGET_S, "restart_reuse": restart_reuse(quick_results),
              "quick_dag_cost": dag_cost(dag_log(out / "quick_cores2")),
              "calibration_cost": read_json(quick_results / "summary.json")["calibration_cost"]}
    if with_paper:
        paper = _dag(ROOT / "config" / "paper.yaml", out / "paper_cores2", 2)
        paper_results = out / "paper_cores2" / "results" / "paper"
        result.update(paper_cores2_s=paper, paper_target_s=PAPER_TARGET_S,
                      paper_restart_reuse=restart_reuse(paper_results),
                      paper_dag_cost=dag_cost(dag_log(out / "paper_cores2")),
                      paper_calibration_cost=read_json(paper_results / "summary.json")["calibration_cost"])
    return result


# Targets with three specimens per stress in both calibrations (the soil issue's budget)
QUICK_TARGET_S, PAPER_TARGET_S, PAPER_CALIBRATION_TARGET_S = 360.0, 4500.0, 2400.0
# all jobs' wall time over the engine jobs' alone: bookkeeping at most a tenth of the engines
JOB_RATIO_TARGET = 1.10


def dag_cost_rows(case: str, cost: dict, target=None) -> list:
    ratio = cost["job_to_engine_ratio"]
    return [
        (f"{case} DAG: all {cost['jobs']} jobs' wall time / the {cost['engine_jobs']} engine "
         f"jobs' ({cost['job_s']:.0f} s / {cost['engine_job_s']:.0f} s; other jobs "
         f"{cost['bookkeeping_job_mean_s']:.1f} s each)", f"{ratio:.3f}",
         f"<= {target:.2f}" if target else "reported", ratio <= target if target else True),
        (f"{case} DAG: wall time / critical path ({cost['wall_s']:.0f} s / "
         f"{cost['critical_path_s']:.0f} s; cores busy {100 * cost['core_utilisation']:.0f} %)",
         f"{cost['wall_to_critical_path_ratio']:.2f}", "reported", True),
    ]


def calibration_rows(case: str, cost: dict, target_s=None) -> list:
    """Each calibration's virtual-test runs and their engine time; on 2 cores the two
    calibrations share the cores, so half their summed engine time bounds their wall time."""
    rows = [(f"{case} {engine} calibration: virtual-test runs, engine time on one core (s)",
             f"{entry['runs']} runs, {entry['engine_time_s']:.0f} s", "reported", True)
            for engine, entry in cost.items()]
    if target_s is not None:
        half = sum(entry["engine_time_s"] for entry in cost.values()) / 2
        rows.append((f"{case} calibrations on 2 cores: half their engine time (s)", f"{half:.0f}",
                     f"<= {target_s:.0f}", half <= target_s))
    return rows


def triaxial_rows(tri: dict) -> list:
    return [(f"YADE triaxial, {tri['particles']} spheres: hand-written / toolkit "
             f"particle-steps/s (median of {len(tri['pairs'])} pairs)",
             f"{tri['median_cost_ratio']:.3f}", "<= 1.03", tri["met"])]


def pass_rows(pas: dict) -> list:
    return [
        (f"LIGGGHTS pass, {pas['particles']} spheres, {pas['steps']} steps of "
         f"{pas['timestep_s']:.3g} s (automatic), one core: toolkit wall time (s)",
         f"{pas['median_toolkit_wall_s']:.1f}", "<= 60", pas["wall_met"]),
        ("pass: wall time toolkit / by hand (median)",
         f"{pas['median_wall_ratio']:.3f}", "<= 1.03", pas["ratio_met"]),
        ("pass: peak memory (MB)", f"{pas['peak_memory_mb']:.0f}", "< 500", pas["memory_met"]),
        ("pass: |draft(2 ranks) - draft(1 rank)| vs combined 95 % CI (N)",
         f"{pas['mpi_difference_n']:.0f} vs {pas['mpi_combined_ci95_n']:.0f}", "within",
         pas["mpi_met"]),
        (f"pass: wall time at its skin ({pas['skin']['pass_skin_radii']:g} r_min) / at the other "
         f"decks' ({pas['skin']['soil_model_skin_radii']:g} r_min) (median)",
         f"{pas['skin']['median_wall_ratio']:.3f}", "< 1", pas["skin"]["met"]),
    ]


def workflow_rows(flow: dict) -> list:
    reuse = flow["restart_reuse"]
    rows = [
        ("quick DAG, 2 cores: wall time (s)", f"{flow['quick_cores2_s']:.0f}",
         f"<= {QUICK_TARGET_S:.0f}", flow["quick_cores2_s"] <= QUICK_TARGET_S),
        ("quick DAG: wall time 1 core / 2 cores", f"{flow['speedup_cores2']:.2f}", "> 1",
         flow["speedup_cores2"] > 1),
        (f"quick grid ({reuse['passes']} passes): engine time with one settled bed / a bed "
         "per pass", f"{reuse['one_bed_grid_s']:.0f} s / {reuse['bed_per_pass_grid_s']:.0f} s "
         f"(saves {100 * reuse['saving_fraction']:.0f} %)", "saves", reuse["saving_fraction"] > 0),
        *calibration_rows("quick", flow["calibration_cost"]),
        *dag_cost_rows("quick", flow["quick_dag_cost"]),
    ]
    if "paper_cores2_s" in flow:
        paper_reuse = flow["paper_restart_reuse"]
        rows += [
            ("paper DAG, 2 cores: wall time (s)", f"{flow['paper_cores2_s']:.0f}",
             f"<= {PAPER_TARGET_S:.0f}", flow["paper_cores2_s"] <= PAPER_TARGET_S),
            *calibration_rows("paper", flow["paper_calibration_cost"], PAPER_CALIBRATION_TARGET_S),
            (f"paper grid ({paper_reuse['passes']} passes): engine time one bed / a bed per pass",
             f"{paper_reuse['one_bed_grid_s']:.0f} s / {paper_reuse['bed_per_pass_grid_s']:.0f} s "
             f"(saves {100 * paper_reuse['saving_fraction']:.0f} %)", "saves",
             paper_reuse["saving_fraction"] > 0),
            (f"paper grid: engine time of each of its {paper_reuse['replicates']} replicate beds "
             "(fill, correction, its passes) (s)", f"{paper_reuse['per_replicate_s']:.0f}",
             "reported", True),
            *dag_cost_rows("paper", flow["paper_dag_cost"], JOB_RATIO_TARGET),
        ]
    return rows


# Each part: its key in bench.json, and its table rows from its results.
PARTS = {"triaxial": ("triaxial_overhead", triaxial_rows), "pass": ("pass", pass_rows),
         "workflow": ("workflow", workflow_rows)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bench", description=__doc__)
    parser.add_argument("--config", default=str(ROOT / "config" / "paper.yaml"))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--triaxial-strain", type=float, default=0.05,
                        help="axial strain of the benchmark runs (shorter than a real test)")
    parser.add_argument("--out", default=str(ROOT / "results" / "bench"))
    parser.add_argument("--only", choices=tuple(PARTS),
                        help="run one benchmark; the others' earlier results stay in the file")
    parser.add_argument("--no-paper", action="store_true",
                        help="leave the paper DAG (about 30 min) out of the workflow benchmark")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs = {
        "triaxial": lambda: triaxial_overhead(Path(args.config), out / "triaxial", args.repeats,
                                              args.triaxial_strain),
        "pass": lambda: pass_overhead(Path(args.config), out / "pass", args.repeats),
        "workflow": lambda: workflow_times(out / "workflow", not args.no_paper),
    }
    previous = out / "bench.json"
    results = read_json(previous) if args.only and previous.exists() else {}
    results["machine"] = {"host": platform.node(), "python": platform.python_version()}
    for part in [args.only] if args.only else PARTS:
        (out / part).mkdir(exist_ok=True)
        started = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
        results[PARTS[part][0]] = {**runs[part](), "started_utc": started}
    rows = [row for key, to_rows in PARTS.values() if key in results for row in to_rows(results[key])]
    write_json(out / "bench.json", results)
    write_text(out / "bench.md", "\n".join(
        ["# Benchmarks", "", "| benchmark | measured | target | met |", "|---|---|---|---|"]
        + [f"| {name} | {value} | {target} | {'yes' if met else 'no'} |"
           for name, value, target, met in rows] + [""]))
    print((out / "bench.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
