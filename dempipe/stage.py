"""A workflow stage: render an engine input with its context beside it, then run it.

The context file (``<input>.context.json``) is what the template received; the run reads it
back for its provenance record and for the names of the files the input writes, so the names
are stated once, in the context builder.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

from dempipe.atomic import read_json, write_json
from dempipe.joblog import job_log
from dempipe.render import render_to
from dempipe.runner import run_engine


def context_path(input_path: str | Path) -> Path:
    input_path = Path(input_path)
    return input_path.with_name(input_path.name + ".context.json")


def render_input(template: str, context: dict, out: str | Path) -> str:
    """Render ``template`` to ``out`` and store its context beside it; return the input's hash."""
    write_json(context_path(out), context)
    return render_to(template, context, out)


def read_context(input_path: str | Path) -> dict:
    return read_json(context_path(input_path))


def run_input(engine: str, input_path: str | Path, *, outputs: dict[str, str | Path],
              log_path, provenance_path, seed: int | None, time_limit_s: float,
              inputs: dict[str, str | Path] | None = None, threads: int = 1,
              ranks: int = 1, launcher: str = "mpirun") -> dict:
    """Run a rendered input; ``outputs`` and ``inputs`` are keyed by the context's file keys.

    For example ``outputs={"curve_file": "results/x/curve.csv"}`` collects the file the
    template wrote under the name ``context["curve_file"]``.
    """
    context = read_context(input_path)
    return run_engine(
        engine, input_path,
        outputs={context[key]: path for key, path in outputs.items()},
        inputs={context[key]: path for key, path in (inputs or {}).items()},
        log_path=log_path, provenance_path=provenance_path, parameters=context, seed=seed,
        time_limit_s=time_limit_s, threads=threads, ranks=ranks, launcher=launcher,
    )


def prepare_and_run(prepare_log, prepare: Callable[[], object], engine: str, input_path,
                    **run) -> dict:
    """``prepare()`` (render the input, place a tool: seconds of Python, logged to
    ``prepare_log``), then ``run_input(engine, input_path, **run)``: one job, not one for each,
    since a job's start costs more than the rendering."""
    with job_log(prepare_log, f"prepare {Path(input_path).name}"):
        prepare()
    return run_input(engine, input_path, **run)
