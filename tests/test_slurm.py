"""The SLURM path against a real scheduler: a single-node cluster started by
scripts/slurm/start.sh (stopped again whatever happens), the quick DAG through
``--executor slurm`` with its passes on 2 MPI ranks (profiles/slurm), every job accounted
COMPLETED by sacct, the same drafts as the local run within their confidence intervals, and a
pass killed by the scheduler: detected, nothing partial kept, a rerun resumes.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import time

import pandas as pd
import pytest

from tests.conftest import ROOT, SNAKEMAKE

pytestmark = [pytest.mark.slurm, pytest.mark.engine]

STATE = os.environ.get("DEMPIPE_SLURM_DIR", "/tmp/dempipe-slurm")
PROFILE = ROOT / "profiles" / "slurm"


def slurm_env() -> dict:
    return {**os.environ, "SLURM_CONF": f"{STATE}/etc/slurm.conf"}


@pytest.fixture(scope="module")
def cluster():
    if os.geteuid() != 0:
        pytest.skip("the test cluster's daemons run as root")
    start = subprocess.run(["bash", str(ROOT / "scripts" / "slurm" / "start.sh")],
                           capture_output=True, text=True, timeout=900, check=False)
    try:
        assert start.returncode == 0, start.stdout + start.stderr
        yield slurm_env()
    finally:
        subprocess.run(["bash", str(ROOT / "scripts" / "slurm" / "stop.sh")],
                       capture_output=True, text=True, timeout=120, check=False)


def slurm_snakemake(folder, *args, env, background=False):
    cmd = [SNAKEMAKE, "-s", str(ROOT / "Snakefile"), "--profile", str(PROFILE),
           "--configfile", str(folder / "quick.yaml"), "--directory", str(folder), *args]
    if background:
        # to a file: a pipe nobody reads fills up and stops Snakemake mid-run
        log = open(folder / "background.log", "w", encoding="utf-8")
        return subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT)
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=1800,
                          check=False)


def submitted_jobs(text: str) -> list[str]:
    """SLURM job ids the executor reported submitting."""
    return re.findall(r"SLURM jobid (\d+)", text)


def sacct_states(job_ids, env) -> dict[str, str]:
    out = subprocess.run(["sacct", "-n", "-P", "-X", "-o", "JobID,State", "-j", ",".join(job_ids)],
                         capture_output=True, text=True, env=env, timeout=60, check=True).stdout
    return dict(line.split("|")[:2] for line in out.splitlines() if line)


@pytest.fixture(scope="module")
def slurm_run(cluster, tmp_path_factory):
    folder = tmp_path_factory.mktemp("quick_slurm")
    shutil.copy(ROOT / "config" / "quick.yaml", folder / "quick.yaml")
    result = slurm_snakemake(folder, env=cluster)
    return folder, result


def test_quick_dag_runs_through_the_scheduler(slurm_run, cluster):
    folder, result = slurm_run
    log = result.stdout + result.stderr
    assert result.returncode == 0, log[-4000:]
    jobs = submitted_jobs(log)
    assert len(jobs) >= 10
    states = sacct_states(jobs, cluster)
    assert set(states) == set(jobs) and set(states.values()) == {"COMPLETED"}, states
    out = folder / "results" / "quick"
    assert (out / "report.html").is_file() and (out / "summary.json").is_file()
    # every engine run happened inside one of those SLURM jobs (the bookkeeping rules are
    # localrules), LIGGGHTS through srun with PMIx, every pass on 2 ranks; the calibrations'
    # runs are in the shared store beside the config's folder
    records = [json.loads(p.read_text()) for p in out.parent.rglob("provenance.json")]
    assert len(records) >= 10
    for record in records:
        assert record["slurm_job_id"] in jobs, record["log"]
        if record["engine"] == "liggghts":
            assert record["command"][:4] == ["srun", "--overlap", "--mpi=pmix", "--ntasks"]
    passes = [json.loads(p.read_text()) for p in (out / "passes").rglob("provenance.json")]
    assert len(passes) == 4 and {r["ranks"] for r in passes} == {2}


def test_slurm_drafts_equal_the_local_run_within_confidence(slurm_run, quick_run):
    folder, result = slurm_run
    assert result.returncode == 0
    local_out, _, local = quick_run
    assert local.returncode == 0
    keys = ["rake_deg", "speed_m_s", "depth_m"]
    both = pd.merge(pd.read_csv(local_out / "passes" / "draft.csv"),
                    pd.read_csv(folder / "results" / "quick" / "passes" / "draft.csv"),
                    on=keys, suffixes=("_local", "_slurm"))
    assert len(both) == 4
    for row in both.itertuples():
        allowed = math.hypot(row.draft_ci95_n_local, row.draft_ci95_n_slurm)
        assert abs(row.draft_mean_n_local - row.draft_mean_n_slurm) <= allowed, row


def test_a_pass_killed_by_the_scheduler_is_redone_and_nothing_else(slurm_run, cluster):
    folder, result = slurm_run
    assert result.returncode == 0
    passes = folder / "results" / "quick" / "passes"
    forces = sorted(passes.rglob("force.txt"))
    victim, kept = forces[0], forces[1:]
    kept_mtimes = {p: p.stat().st_mtime_ns for p in kept}
    # this pass and the table over all of them must be made again
    for name in ("force.txt", "draft.json", "provenance.json"):
        (victim.parent / name).unlink()
    (passes / "draft.csv").unlink()
    run = slurm_snakemake(folder, "--restart-times", "0", env=cluster, background=True)
    try:
        job = None
        for _ in range(3000):  # cancel the pass as soon as the scheduler starts it
            queue = subprocess.run(["squeue", "-h", "-t", "RUNNING", "-o", "%i %k"],
                                   capture_output=True, text=True, env=cluster, timeout=30).stdout
            job = next((line.split()[0] for line in queue.splitlines()
                        if line.split()[-1].startswith("rule_pass")), None)
            if job:
                break
            time.sleep(0.1)
        assert job, "the pass never started under SLURM"
        subprocess.run(["scancel", job], env=cluster, timeout=30, check=True)
        run.wait(timeout=600)
    finally:
        if run.poll() is None:
            run.kill()
            run.wait()
    log = (folder / "background.log").read_text()
    assert run.returncode != 0, log[-3000:]
    assert not victim.exists(), "a killed pass left its force file"
    states = sacct_states([job], cluster)
    assert states[job] in {"CANCELLED", "CANCELLED+", "FAILED"} or states[job].startswith("CANCELLED")
    # The rerun redoes the killed pass only: the other passes' force files are untouched.
    again = slurm_snakemake(folder, env=cluster)
    assert again.returncode == 0, (again.stdout + again.stderr)[-3000:]
    assert victim.exists()
    assert not list(victim.parent.glob(".liggghts-run-*")), "the killed run's staging folder stayed"
    assert {p: p.stat().st_mtime_ns for p in kept} == kept_mtimes
