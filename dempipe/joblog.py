"""The log of a job that runs Python, not an engine (the engine runner writes its own).

Snakemake's ``run:`` blocks print to the terminal of whoever started the workflow; a log
file that nothing writes tells a user on a cluster nothing. Inside ``job_log(path)`` the
job's printed output and warnings go to its log, with when it started, how long it took
and, if it failed, the traceback, which is raised on unchanged.

Redirecting output and warnings changes the process's global state, and Snakemake runs local
jobs in threads of its main process (on SLURM, every localrule): job logs therefore take turns
within a process, or one job would restore another's closed log as sys.stdout and as the
warnings hook, and the scheduler's next warning would crash the run.
"""

from __future__ import annotations

import contextlib
import logging
import threading
import time
import traceback
import warnings
from datetime import datetime, timezone
from pathlib import Path

_ONE_AT_A_TIME = threading.RLock()


@contextlib.contextmanager
def job_log(path, name: str = "job"):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with _ONE_AT_A_TIME, open(path, "w", encoding="utf-8") as log:
        started = time.monotonic()
        log.write(f"{name} started {datetime.now(timezone.utc).isoformat(timespec='seconds')}\n")
        log.flush()
        handler = logging.StreamHandler(log)
        root = logging.getLogger()
        root.addHandler(handler)
        try:
            with contextlib.redirect_stdout(log), contextlib.redirect_stderr(log), \
                    warnings.catch_warnings():
                warnings.simplefilter("default")
                warnings.showwarning = lambda message, category, filename, lineno, *_: log.write(
                    f"{filename}:{lineno}: {category.__name__}: {message}\n")
                yield log
        except BaseException:
            log.write(traceback.format_exc())
            log.write(f"{name} FAILED after {time.monotonic() - started:.2f} s\n")
            raise
        finally:
            root.removeHandler(handler)
        log.write(f"{name} done in {time.monotonic() - started:.2f} s\n")


def logged(path, name: str, function, *args, **kwargs):
    """``function(*args, **kwargs)`` inside ``job_log(path, name)``: a rule's one call."""
    with job_log(path, name):
        return function(*args, **kwargs)
