"""The log of a job that runs Python, not an engine (the engine runner writes its own).

Snakemake's ``run:`` blocks print to the terminal of whoever started the workflow; a log
file that nothing writes tells a user on a cluster nothing. Inside ``job_log(path)`` the
job's printed output, warnings and log records go to its log, with when it started, how long
it took and, if it failed, the traceback, which is raised on unchanged.

The workflow runs its jobs in threads of Snakemake's main process (``profiles/default``: a
job spawned as its own Snakemake process spends about 2.5 s re-reading the workflow first).
So the redirection routes by thread: only the job's own thread writes to its log, and every
other thread (an engine job's output reader, the scheduler) keeps writing where it did, even
through a reference to ``sys.stderr`` taken while the job ran. Job logs still take turns
within a process, because gmsh, pyplot and VTK keep process-global state; an engine job holds
no turn while its engine runs (``dempipe.stage.prepare_and_run`` logs only its preparation),
so two engines run side by side.
"""

from __future__ import annotations

import contextlib
import logging
import sys
import threading
import time
import traceback
import warnings
from datetime import datetime, timezone
from pathlib import Path

_ONE_AT_A_TIME = threading.RLock()


class _Routed:
    """A stream that sends the owning thread's writes to ``log`` and every other thread's to
    ``base`` (``log`` once closed, too)."""

    def __init__(self, base, log, owner: int):
        self._base, self._log, self._owner = base, log, owner

    def _target(self):
        own = threading.get_ident() == self._owner and not self._log.closed
        return self._log if own else self._base

    def write(self, text: str) -> int:
        return self._target().write(text)

    def flush(self) -> None:
        self._target().flush()

    def __getattr__(self, name):
        return getattr(self._base, name)


@contextlib.contextmanager
def _routed_output(log):
    """This thread's stdout, stderr, warnings and log records to ``log``; the process's
    streams, warnings hook and filters as they were afterwards."""
    owner = threading.get_ident()
    saved = sys.stdout, sys.stderr
    handler = logging.StreamHandler(log)
    handler.addFilter(lambda record: record.thread == owner)
    root = logging.getLogger()
    root.addHandler(handler)
    sys.stdout, sys.stderr = _Routed(saved[0], log, owner), _Routed(saved[1], log, owner)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("default")
            others = warnings.showwarning

            def show(message, category, filename, lineno, *rest):
                if threading.get_ident() == owner and not log.closed:
                    log.write(f"{filename}:{lineno}: {category.__name__}: {message}\n")
                else:
                    others(message, category, filename, lineno, *rest)

            warnings.showwarning = show
            yield
    finally:
        sys.stdout, sys.stderr = saved
        root.removeHandler(handler)


@contextlib.contextmanager
def job_log(path, name: str = "job"):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with _ONE_AT_A_TIME, open(path, "w", encoding="utf-8") as log:
        started = time.monotonic()
        log.write(f"{name} started {datetime.now(timezone.utc).isoformat(timespec='seconds')}\n")
        log.flush()
        try:
            with _routed_output(log):
                yield log
        except BaseException:
            log.write(traceback.format_exc())
            log.write(f"{name} FAILED after {time.monotonic() - started:.2f} s\n")
            raise
        log.write(f"{name} done in {time.monotonic() - started:.2f} s\n")


def logged(path, name: str, function, *args, **kwargs):
    """``function(*args, **kwargs)`` inside ``job_log(path, name)``: a rule's one call."""
    with job_log(path, name):
        return function(*args, **kwargs)
