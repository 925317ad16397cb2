"""Python jobs write their logs: output, timing, and the traceback when they fail."""

from __future__ import annotations

import logging
import sys
import threading
import warnings

import pytest

from dempipe.joblog import job_log


def test_output_and_timing_go_to_the_log(tmp_path, capsys):
    path = tmp_path / "logs" / "job.log"
    with job_log(path, "render_fill"):
        print("rendered fill.in")
        warnings.warn("a soft problem")
    text = path.read_text()
    assert text.startswith("render_fill started 20")
    assert "rendered fill.in" in text and "UserWarning: a soft problem" in text
    assert text.rstrip().endswith("s") and "render_fill done in" in text
    assert "rendered fill.in" not in capsys.readouterr().out


def test_a_failure_is_logged_and_raised_unchanged(tmp_path):
    path = tmp_path / "job.log"
    with pytest.raises(KeyError, match="speed_m_s"):
        with job_log(path, "pass_draft"):
            raise KeyError("speed_m_s")
    text = path.read_text()
    assert "Traceback" in text and "KeyError: 'speed_m_s'" in text
    assert "pass_draft FAILED after" in text and "done in" not in text


def test_jobs_in_threads_leave_the_process_as_they_found_it(tmp_path):
    # Snakemake runs local jobs in threads of its main process (on SLURM, every localrule):
    # two overlapping job logs must not leave one's closed file behind as sys.stdout or as
    # the warnings hook, where the scheduler's next warning would crash the run.
    original_stdout, original_hook = sys.stdout, warnings.showwarning
    entered = {"a": threading.Event(), "b": threading.Event()}
    release = {"a": threading.Event(), "b": threading.Event()}

    def job(name):
        with job_log(tmp_path / f"{name}.log", name):
            entered[name].set()
            release[name].wait(10)

    first = threading.Thread(target=job, args=("a",))
    first.start()
    assert entered["a"].wait(10)
    second = threading.Thread(target=job, args=("b",))
    second.start()
    entered["b"].wait(0.5)  # b is inside too unless job logs take turns
    release["a"].set()
    first.join(10)
    release["b"].set()
    second.join(10)
    assert sys.stdout is original_stdout and warnings.showwarning is original_hook


def test_only_the_jobs_own_thread_writes_to_its_log(tmp_path, capsys):
    # An engine job's output reader (another thread) may hold sys.stderr from while a job log
    # was open and write through it after the log is closed: its lines, warnings and log
    # records must go where they went before, never into the job's (closed) log.
    path = tmp_path / "job.log"
    inside, done, errors = threading.Event(), threading.Event(), []

    def reader():
        inside.wait(10)
        stream = sys.stderr
        try:
            print("reader during the job", file=stream, flush=True)
            logging.getLogger("reader").warning("reader record")
            done.wait(10)
            print("reader after the job", file=stream, flush=True)
        except Exception as exc:  # noqa: BLE001 - the test reports any
            errors.append(exc)

    thread = threading.Thread(target=reader)
    thread.start()
    with job_log(path, "pass_draft"):
        print("the job's own line")
        logging.getLogger("job").warning("the job's own record")
        inside.set()
        thread.join(0.5)
    done.set()
    thread.join(10)
    text = path.read_text()
    assert errors == []
    assert "the job's own line" in text and "the job's own record" in text
    assert "reader" not in text
    err = capsys.readouterr().err
    assert "reader during the job" in err and "reader after the job" in err
