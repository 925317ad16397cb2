"""What a workflow run cost beyond its engines, read from Snakemake's own log of the run.

Each job's wall time runs from the time stamp above its ``rule NAME:`` block to the one
above its ``Finished jobid: N`` line (one-second resolution). Engine jobs are the rules that
run YADE or LIGGGHTS; the rest (render, place, read-back, fits, figures, summary) is the
bookkeeping. The critical path is the longest chain of jobs, each waiting for the jobs
that wrote its inputs: the wall time the DAG could take with unlimited cores.
"""

from __future__ import annotations

import re
from datetime import datetime

STAMP = re.compile(r"\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")
JOB = re.compile(r"(?:local)?(?:rule|checkpoint) (\w+):$")
FINISHED = re.compile(r"Finished jobid: (\d+) \(Rule: (\w+)\)")
CORES = re.compile(r"^Provided cores: (\d+)$", re.M)
ENGINE_RULES = ("fill_bin", "densify_bin")


def is_engine_rule(rule: str) -> bool:
    return rule.startswith("run_") or rule in ENGINE_RULES


def _files(value: str) -> list[str]:
    return [part.strip() for part in value.split(", ") if part.strip()]


def parse_jobs(log_text: str) -> list[dict]:
    """Every finished job of the log: rule, jobid, start and end (datetime), inputs, outputs."""
    stamp, open_jobs, current, jobs = None, {}, None, []
    for line in log_text.splitlines():
        if m := STAMP.match(line):
            stamp = datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y")
        elif m := JOB.match(line):
            current = {"rule": m.group(1), "start": stamp, "inputs": [], "outputs": []}
        elif current is not None and line.startswith("    input: "):
            current["inputs"] = _files(line[len("    input: "):])
        elif current is not None and line.startswith("    output: "):
            current["outputs"] = _files(line[len("    output: "):])
        elif current is not None and (m := re.match(r"    jobid: (\d+)$", line)):
            open_jobs[m.group(1)] = current
            current = None
        elif (m := FINISHED.match(line)) and m.group(1) in open_jobs:
            job = open_jobs.pop(m.group(1))
            jobs.append({**job, "jobid": int(m.group(1)), "end": stamp})
    return jobs


def critical_path_s(jobs: list[dict]) -> float:
    """The longest chain of job wall times through the jobs' file dependencies."""
    writer = {path: i for i, job in enumerate(jobs) for path in job["outputs"]}
    finish: dict[int, float] = {}

    def earliest_finish(i: int) -> float:
        if i not in finish:
            job = jobs[i]
            before = [earliest_finish(writer[p]) for p in job["inputs"] if p in writer and writer[p] != i]
            finish[i] = max(before, default=0.0) + (job["end"] - job["start"]).total_seconds()
        return finish[i]

    return max((earliest_finish(i) for i in range(len(jobs))), default=0.0)


def dag_cost(log_text: str) -> dict:
    """The run's job-seconds, all jobs against the engine jobs alone, and its wall time
    against its critical path."""
    jobs = parse_jobs(log_text)
    if not jobs:
        raise ValueError("the Snakemake log holds no finished job")
    seconds = [(job["rule"], (job["end"] - job["start"]).total_seconds()) for job in jobs]
    engine = [s for rule, s in seconds if is_engine_rule(rule)]
    total = sum(s for _, s in seconds)
    small = [s for rule, s in seconds if not is_engine_rule(rule) and rule != "all"]
    wall = (max(j["end"] for j in jobs) - min(j["start"] for j in jobs)).total_seconds()
    critical = critical_path_s(jobs)
    cores = int(m.group(1)) if (m := CORES.search(log_text)) else 1
    return {
        "jobs": len(jobs), "engine_jobs": len(engine),
        "job_s": total, "engine_job_s": sum(engine),
        "job_to_engine_ratio": total / sum(engine) if engine else float("inf"),
        "bookkeeping_job_mean_s": sum(small) / len(small) if small else 0.0,
        "wall_s": wall, "critical_path_s": critical,
        "wall_to_critical_path_ratio": wall / critical if critical else float("inf"),
        # the fraction of the cores' time that jobs used
        "cores": cores, "core_utilisation": total / (wall * cores) if wall else 0.0,
    }
