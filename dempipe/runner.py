"""Run YADE or LIGGGHTS on a rendered input as a subprocess, safely and observably.

One run happens in a private staging folder next to its outputs: the input and the files it
reads are linked in under fixed names, the engine writes there, and only when the run is
judged a success are its outputs renamed to their final paths. A failed run leaves its full
log and nothing else. Templates talk to the runner through marker lines in the log:

    DEMPIPE progress <fraction> <step> progress (0..1) and time step, for the status line
    DEMPIPE particles <n>              particle count for the provenance record
    DEMPIPE steps <n>                  time steps run
    DEMPIPE done                       the input ran to its end
    DEMPIPE <key> <number>             any other figure, kept under "reported"
"""

from __future__ import annotations

import hashlib
import math
import os
import platform
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import psutil

from dempipe.atomic import write_json

MARKER = re.compile(r"^DEMPIPE (\w+)(?: (\S+))?(?: (\S+))?\s*$")
NAN_WORD = re.compile(r"(?<![A-Za-z_])[-+]?(nan|inf)(?![A-Za-z_])", re.IGNORECASE)
TEXT_SUFFIXES = {".csv", ".txt", ".json", ".tsv"}
TAIL_LINES = 30


class EngineError(RuntimeError):
    """An engine run that failed; carries the end of its log."""

    def __init__(self, message: str, log_tail: list[str] | None = None, log_path=None):
        self.log_tail = list(log_tail or [])
        self.log_path = log_path
        text = message
        if log_path:
            text += f"\nfull log: {log_path}"
        if self.log_tail:
            text += "\nlast log lines:\n    " + "\n    ".join(self.log_tail)
        super().__init__(text)


@dataclass(frozen=True)
class Engine:
    name: str
    executable: str
    debian_package: str
    version_pattern: re.Pattern
    failure_patterns: tuple[re.Pattern, ...]

    def command(self, input_name: str, threads: int, ranks: int,
                launcher: str = "mpirun") -> list[str]:
        if self.name == "yade":
            return [self.executable, "-j", str(threads), "-n", "-x", YADE_LAUNCHER]
        cmd = [self.executable, "-in", input_name, "-log", "none", "-echo", "screen"]
        if ranks == 1 and launcher == "mpirun":
            return cmd
        return [*MPI_LAUNCHERS[launcher], str(ranks), *cmd]


# How N ranks are started: mpirun on a workstation; srun with PMIx inside a SLURM job, where
# mpirun fails (the job step's environment lacks the SLURM variables it looks for). Inside a
# SLURM job even one rank goes through srun: Open MPI started bare there takes itself for a
# direct launch without PMI and stops. --overlap: the job step Snakemake runs in holds the
# job's CPUs, and a new step without it waits for them forever.
MPI_LAUNCHERS = {
    "mpirun": ("mpirun", "-np"),
    "srun": ("srun", "--overlap", "--mpi=pmix", "--ntasks"),
}


# YADE (2023.02a) makes a scratch folder /tmp/yade-XXXXXX at start-up and never removes it:
# one empty folder a run, thousands on a node after a study. TMPDIR does not move it. So a run
# goes through this launcher, staged beside the rendered script, which executes the script
# in YADE's own namespace and removes the folder on the way out, failed runs included (one
# killed at its time limit still leaves its folder). The script, and so its hash, is left as
# rendered.
YADE_LAUNCHER = "_dempipe_yade.py"
YADE_LAUNCHER_TEXT = """import atexit, os, shutil
atexit.register(shutil.rmtree, os.path.dirname(O.tmpFilename()), True)
exec(compile(open({script!r}).read(), {script!r}, "exec"))
"""


ENGINES = {
    "yade": Engine(
        name="yade",
        executable="yade",
        debian_package="yade",
        version_pattern=re.compile(r"Welcome to Yade (\S+)"),
        failure_patterns=(re.compile(r"^Traceback \(most recent call last\)"),
                          re.compile(r"^\w*Error: ")),
    ),
    "liggghts": Engine(
        name="liggghts",
        executable="liggghts",
        debian_package="liggghts",
        version_pattern=re.compile(r"LIGGGHTS \(Version (LIGGGHTS-\S+ [\d.]+)"),
        failure_patterns=(re.compile(r"^ERROR"), re.compile(r"Lost atoms")),
    ),
}


@dataclass
class _LogWatcher:
    """Copies engine output to the log, keeps its tail, reads markers, prints progress."""

    label: str
    log_file: object
    engine: Engine
    progress_every_s: float = 15.0
    tail: deque = field(default_factory=lambda: deque(maxlen=TAIL_LINES))
    markers: dict = field(default_factory=dict)
    failures: list = field(default_factory=list)
    nan_lines: list = field(default_factory=list)
    version: str | None = None
    started: float = field(default_factory=time.monotonic)
    last_print: float = field(default_factory=time.monotonic)

    def feed(self, line: str) -> None:
        self.log_file.write(line)
        self.log_file.flush()
        text = line.rstrip("\n")
        self.tail.append(text)
        if self.version is None and (m := self.engine.version_pattern.search(text)):
            self.version = m.group(1)
        if m := MARKER.match(text):
            self._marker(m.group(1), m.group(2), m.group(3))
            return
        if any(p.search(text) for p in self.engine.failure_patterns):
            self.failures.append(text)
        elif NAN_WORD.search(text) and not text.lstrip().startswith(("print", "fix", "variable")):
            self.nan_lines.append(text)

    def _marker(self, key: str, value: str | None, step: str | None) -> None:
        self.markers[key] = _number(value) if value is not None else True
        if key == "progress" and isinstance(self.markers[key], float):
            self._progress(self.markers[key], step)

    def _progress(self, fraction: float, step: str | None) -> None:
        now = time.monotonic()
        if now - self.last_print < self.progress_every_s or not 0 < fraction <= 1:
            return
        self.last_print = now
        elapsed = now - self.started
        eta = elapsed * (1 - fraction) / fraction
        at = f"step {step}  " if step else ""
        print(f"[{self.label}] {at}{100 * fraction:5.1f} %  elapsed {_clock(elapsed)}  "
              f"ETA {_clock(eta)}", file=sys.stderr, flush=True)


def _number(text: str):
    try:
        value = float(text)
    except ValueError:
        return text
    return int(value) if value.is_integer() and "." not in text and "e" not in text.lower() else value


def _clock(seconds: float) -> str:
    seconds = int(seconds)
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


def sha256_file(path: str | Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def engine_environment() -> dict:
    env = dict(os.environ)
    # OpenMPI refuses root unless told twice, and probes network interfaces unless limited
    # to shared memory; both are right for a single-node run.
    env.setdefault("OMPI_MCA_btl", "self,vader")
    if os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMP_NUM_THREADS", "1")
    return env


def run_engine(
    engine: str,
    input_path: str | Path,
    *,
    outputs: dict[str, str | Path],
    log_path: str | Path,
    provenance_path: str | Path,
    parameters: dict,
    seed: int | None,
    time_limit_s: float,
    inputs: dict[str, str | Path] | None = None,
    threads: int = 1,
    ranks: int = 1,
    launcher: str = "mpirun",
) -> dict:
    """Run ``engine`` on ``input_path``; on success move outputs into place, return provenance.

    ``outputs`` maps the file names the input writes (relative to its working folder) to their
    final paths; ``inputs`` maps the names the input reads to existing files. Raises
    EngineError, after removing everything but the log, when the run fails.
    """
    spec = ENGINES[engine]
    if launcher not in MPI_LAUNCHERS:
        raise EngineError(f"MPI launcher {launcher!r} is not allowed; allowed: "
                          f"{', '.join(MPI_LAUNCHERS)}")
    executable = shutil.which(spec.executable)
    mpi = MPI_LAUNCHERS[launcher][0]
    if executable is None or (ranks > 1 and shutil.which(mpi) is None):
        missing = spec.executable if executable is None else mpi
        raise EngineError(f"{missing} not found on PATH: install the Debian package "
                          f"{spec.debian_package} (make setup does this)")
    input_path = Path(input_path)
    outputs = {name: Path(dest) for name, dest in outputs.items()}
    log_path = Path(log_path)
    log_path.parent.mkdir(parents=True, exist_ok=True)
    stage_parent = Path(provenance_path).parent
    stage_parent.mkdir(parents=True, exist_ok=True)
    # A staging folder already here is a run that was killed (SIGKILL, a node lost): only one
    # job at a time writes these outputs, so nothing else can own it.
    for stale in stage_parent.glob(f".{engine}-run-*"):
        shutil.rmtree(stale, ignore_errors=True)
    stage = Path(tempfile.mkdtemp(dir=stage_parent, prefix=f".{engine}-run-"))
    try:
        shutil.copyfile(input_path, stage / input_path.name)
        if engine == "yade":
            (stage / YADE_LAUNCHER).write_text(YADE_LAUNCHER_TEXT.format(script=input_path.name))
        for name, src in (inputs or {}).items():
            os.symlink(Path(src).resolve(), stage / name)
        cmd = spec.command(input_path.name, threads, ranks, launcher)
        started_utc = datetime.now(timezone.utc).isoformat(timespec="seconds")
        with open(log_path, "w", encoding="utf-8") as log_file, _terminate_as_error():
            watcher = _LogWatcher(label=f"{engine} {input_path.stem}", log_file=log_file,
                                  engine=spec)
            returncode, wall, peak_mb = _execute(cmd, stage, watcher, time_limit_s)
        _judge(spec, returncode, watcher, stage, outputs, log_path, time_limit_s)
        record = _provenance(spec, cmd, input_path, inputs or {}, seed, parameters, watcher,
                             wall, peak_mb, started_utc, threads, ranks, stage, outputs, log_path)
        for name, dest in outputs.items():
            dest.parent.mkdir(parents=True, exist_ok=True)
            os.replace(stage / name, dest)
        write_json(provenance_path, record)
        return record
    finally:
        shutil.rmtree(stage, ignore_errors=True)


class _terminate_as_error:
    """SIGTERM (a scheduler's scancel or time limit) raises instead of ending the process at
    once, so the engine's process group is ended and the staging folder removed on the way
    out. Only the main thread can take signals; elsewhere this does nothing."""

    def __enter__(self):
        self.previous = None
        if threading.current_thread() is threading.main_thread():
            self.previous = signal.signal(signal.SIGTERM, self._raise)
        return self

    @staticmethod
    def _raise(signum, frame):
        raise EngineError("terminated by SIGTERM (scheduler time limit or scancel)")

    def __exit__(self, *exc):
        if self.previous is not None:
            signal.signal(signal.SIGTERM, self.previous)


def _resident_mb(pid: int) -> float:
    """Resident memory of a process and its descendants (mpirun's ranks), in MB."""
    try:
        root = psutil.Process(pid)
        tree = [root, *root.children(recursive=True)]
    except psutil.Error:
        return 0.0
    total = 0
    for member in tree:
        try:
            total += member.memory_info().rss
        except psutil.Error:  # ended between the listing and the reading
            continue
    return total / 2**20


def _execute(cmd, cwd, watcher, time_limit_s) -> tuple[int | None, float, float]:
    """Run ``cmd`` streaming its output to ``watcher``: (return code or None at the time
    limit, wall time, peak resident memory of the process tree in MB, sampled every 0.2 s)."""
    start = time.monotonic()
    proc = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, errors="replace", bufsize=1,
                            env=engine_environment(), start_new_session=True)
    reader = threading.Thread(target=lambda: [watcher.feed(line) for line in proc.stdout],
                              daemon=True)
    reader.start()
    peak = [0.0]

    def sample():
        while proc.poll() is None:
            peak[0] = max(peak[0], _resident_mb(proc.pid))
            time.sleep(0.2)

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    try:
        returncode = proc.wait(timeout=time_limit_s)
    except subprocess.TimeoutExpired:
        _kill(proc)
        returncode = None
    except BaseException:
        _kill(proc)
        raise
    reader.join(timeout=10)
    if not reader.is_alive():  # a grandchild may still hold the pipe open; then leave it be
        proc.stdout.close()
    sampler.join(timeout=1)
    return returncode, time.monotonic() - start, peak[0]


def _kill(proc: subprocess.Popen) -> None:
    """End the engine and everything it started (mpirun's ranks) as one process group."""
    for sig, grace in ((signal.SIGTERM, 5), (signal.SIGKILL, 5)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(timeout=grace)
            return
        except subprocess.TimeoutExpired:
            continue


def _judge(spec, returncode, watcher, stage, outputs, log_path, time_limit_s) -> None:
    def fail(reason):
        raise EngineError(f"{spec.name} run failed: {reason}", list(watcher.tail), log_path)

    if returncode is None:
        fail(f"killed at the time limit of {time_limit_s:g} s")
    if returncode != 0:
        fail(f"exit code {returncode}" + (f": {watcher.failures[0]}" if watcher.failures else ""))
    if watcher.failures:
        fail(f"error reported in the log: {watcher.failures[0]}")
    if watcher.nan_lines:
        fail(f"NaN or infinity in the log: {watcher.nan_lines[0]}")
    if "done" not in watcher.markers:
        fail("the input did not run to its end (no 'DEMPIPE done' line)")
    missing = [name for name in outputs if not (stage / name).is_file()]
    if missing:
        fail(f"expected output(s) not written: {', '.join(missing)}")
    for name in outputs:
        if (stage / name).suffix in TEXT_SUFFIXES:
            text = (stage / name).read_text(encoding="utf-8", errors="replace")
            if NAN_WORD.search(text):
                fail(f"NaN or infinity in output {name}")


def _provenance(spec, cmd, input_path, inputs, seed, parameters, watcher, wall, peak_mb,
                started_utc, threads, ranks, stage, outputs, log_path) -> dict:
    particles = watcher.markers.get("particles")
    steps = watcher.markers.get("steps")
    rate = particles * steps / wall if particles and steps and wall > 0 else None
    reported = {k: v for k, v in watcher.markers.items()
                if k not in ("progress", "particles", "steps", "done")}
    return {
        "engine": spec.name,
        "engine_version": watcher.version,
        "command": cmd,
        "input": input_path.name,
        "input_sha256": sha256_file(input_path),
        "inputs_sha256": {name: sha256_file(path) for name, path in inputs.items()},
        "outputs_sha256": {name: sha256_file(stage / name) for name in outputs},
        "seed": seed,
        "parameters": parameters,
        "particles": particles,
        "steps": steps,
        "wall_time_s": round(wall, 3),
        "particle_steps_per_s": round(rate, 1) if rate and math.isfinite(rate) else None,
        "peak_memory_mb": round(peak_mb, 1),
        "threads": threads,
        "ranks": ranks,
        # the scheduler's job this run belonged to, if any
        "slurm_job_id": os.environ.get("SLURM_JOB_ID"),
        "reported": reported,
        "started_utc": started_utc,
        "host": platform.node(),
        "log": str(log_path),
    }
