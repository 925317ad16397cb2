"""`make bench`: the toolkit's cost against hand-written engine inputs, as ratios in one run.

The machine is shared and noisy, so each benchmark alternates the two variants (A B A B ...)
and reports the median of the per-pair ratios; absolute rates are given for orientation only.
"""

from __future__ import annotations

import argparse
import math
import platform
import random
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

from dempipe.atomic import write_json, write_text
from dempipe.config import load_config
from dempipe.contexts import initial_micro, triaxial_context, yade_material
from dempipe.render import render
from dempipe.runner import engine_environment
from dempipe.stage import render_input, run_input

ROOT = Path(__file__).resolve().parent.parent
HANDWRITTEN = re.compile(r"HANDWRITTEN particles (\d+) steps (\d+) consolidation (\d+)")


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
                             {**initial_micro(config["contact"]), "bond_strength_scale": 40.0})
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


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bench", description=__doc__)
    parser.add_argument("--config", default=str(ROOT / "config" / "paper.yaml"))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--triaxial-strain", type=float, default=0.05,
                        help="axial strain of the benchmark runs (shorter than a real test)")
    parser.add_argument("--out", default=str(ROOT / "results" / "bench"))
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results = {
        "machine": {"host": platform.node(), "python": platform.python_version()},
        "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "triaxial_overhead": triaxial_overhead(Path(args.config), out / "triaxial", args.repeats,
                                               args.triaxial_strain),
    }
    write_json(out / "bench.json", results)
    tri = results["triaxial_overhead"]
    write_text(out / "bench.md", "\n".join([
        "# Benchmarks", "",
        "| benchmark | measured | target | met |", "|---|---|---|---|",
        f"| YADE triaxial, {tri['particles']} spheres: hand-written / toolkit particle-steps/s "
        f"(median of {len(tri['pairs'])} pairs) | {tri['median_cost_ratio']:.3f} | <= 1.03 | "
        f"{'yes' if tri['met'] else 'no'} |", ""]))
    print((out / "bench.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
