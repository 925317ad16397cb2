"""The engine runner: every failure mode against stub engines (fast suite), success and an
engine's own error against the real YADE and LIGGGHTS (engine mark).

The stubs stand where the runner looks for the engines (first on PATH) and speak like them:
the YADE stub runs its script as plain Python after YADE's greeting; the LIGGGHTS stub prints
LIGGGHTS's banner and obeys a few words (print, write, sleep, lost). The physics of the
workflow's own templates is tested in test_engines.py.
"""

from __future__ import annotations

import io
import json
import os
import signal
import sys
import tempfile
import textwrap
import threading
import time

import pytest

from dempipe.atomic import write_json
from dempipe.runner import ENGINES, EngineError, _LogWatcher, run_engine
from dempipe.stage import context_path, prepare_and_run

engine = pytest.mark.engine

YADE_STUB = """#!{python}
import os, runpy, sys, tempfile
print("Welcome to Yade 0.0-stub", flush=True)
scratch = tempfile.mkdtemp(prefix="yade-")  # as YADE does, and leaves behind


class Omega:
    def tmpFilename(self):
        return os.path.join(scratch, "tmp-0")


runpy.run_path(sys.argv[-1], init_globals={{"O": Omega()}}, run_name="__main__")
"""
LIGGGHTS_STUB = """#!{python}
import sys, time
print("LIGGGHTS (Version LIGGGHTS-PUBLIC 0.0-stub, compiled by a test)", flush=True)
deck = open(sys.argv[sys.argv.index("-in") + 1]).read().splitlines()
for line in deck:
    word, _, rest = line.strip().partition(" ")
    if word == "print":
        print(rest, flush=True)
    elif word == "write":
        name, _, text = rest.partition(" ")
        open(name, "w").write(text + "\\n")
    elif word == "sleep":
        time.sleep(float(rest))
    elif word == "lost":
        print("ERROR: Lost atoms: original 1 current 0", flush=True)
        sys.exit(1)
"""


@pytest.fixture
def stubs(tmp_path, monkeypatch):
    """Stub yade and liggghts first on PATH."""
    folder = tmp_path / "stub-bin"
    folder.mkdir()
    for name, text in (("yade", YADE_STUB), ("liggghts", LIGGGHTS_STUB)):
        path = folder / name
        path.write_text(text.format(python=sys.executable))
        path.chmod(0o755)
    monkeypatch.setenv("PATH", f"{folder}{os.pathsep}{os.environ['PATH']}")
    # the stub yade's scratch folder: a run the tests kill leaves it here, not in /tmp
    (tmp_path / "tmp").mkdir()
    monkeypatch.setenv("TMPDIR", str(tmp_path / "tmp"))
    return folder


def yade_script(tmp_path, body: str):
    path = tmp_path / "script.py"
    path.write_text(textwrap.dedent(body))
    return path


def run_yade(tmp_path, body, outputs=("out.csv",), time_limit_s=120):
    out = tmp_path / "results"
    return run_engine(
        "yade", yade_script(tmp_path, body),
        outputs={name: out / name for name in outputs},
        log_path=out / "run.log", provenance_path=out / "provenance.json",
        parameters={"answer": 42}, seed=7, time_limit_s=time_limit_s,
    )


def leftovers(tmp_path):
    """Everything in the results folder but the log."""
    folder = tmp_path / "results"
    return sorted(p.name for p in folder.iterdir() if p.name != "run.log") if folder.exists() else []


FALLING_SPHERES = """
    O.bodies.append([sphere((0, 0, 1 + i), 0.1) for i in range(3)])
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                 [Law2_ScGeom_FrictPhys_CundallStrack()]),
                 NewtonIntegrator(gravity=(0, 0, -9.81), damping=0)]
    O.dt = 1e-4
    O.run(1000, True)
    with open("out.csv", "w") as fh:
        fh.write("z_m\\n%.6f\\n" % O.bodies[0].state.pos[2])
    print("DEMPIPE particles %d" % len(O.bodies))
    print("DEMPIPE steps %d" % O.iter)
    print("DEMPIPE drop_m %.6f" % (1 - O.bodies[0].state.pos[2]))
    print("DEMPIPE done")
"""


@engine
def test_successful_run_moves_outputs_and_records_provenance(tmp_path):
    record = run_yade(tmp_path, FALLING_SPHERES)
    assert leftovers(tmp_path) == ["out.csv", "provenance.json"]
    # 0.1 s of free fall: 0.049 m
    assert record["reported"]["drop_m"] == pytest.approx(0.5 * 9.81 * 0.1**2, rel=0.02)
    saved = json.loads((tmp_path / "results" / "provenance.json").read_text())
    assert saved == record
    assert record["engine"] == "yade" and record["engine_version"].startswith("20")
    assert record["particles"] == 3 and record["steps"] == 1000
    assert record["particle_steps_per_s"] == pytest.approx(3000 / record["wall_time_s"], rel=0.01)
    assert record["seed"] == 7 and record["parameters"] == {"answer": 42}
    # YADE's Python and libraries alone take some tens of MB
    assert 20 < record["peak_memory_mb"] < 2000
    assert len(record["input_sha256"]) == 64 and "out.csv" in record["outputs_sha256"]
    assert "DEMPIPE done" in (tmp_path / "results" / "run.log").read_text()


@engine
@pytest.mark.parametrize("ending", ["print('DEMPIPE done')", "raise ValueError('midway')"])
def test_a_yade_run_removes_the_scratch_folder_yade_makes(tmp_path, ending):
    body = f"""
        import os
        open("out.csv", "w").write("x\\n1\\n")
        print("DEMPIPE scratch " + os.path.dirname(O.tmpFilename()), flush=True)
        assert os.path.isdir(os.path.dirname(O.tmpFilename()))
        {ending}
    """
    try:
        record = run_yade(tmp_path, body)
    except EngineError:
        record = None
    log = (tmp_path / "results" / "run.log").read_text()
    scratch = log.split("DEMPIPE scratch ")[1].split()[0]
    assert scratch.startswith(tempfile.gettempdir()) and "yade-" in scratch
    assert not os.path.exists(scratch)
    assert (record is None) == ending.startswith("raise")


def test_python_exception_midway_fails_and_leaves_no_output(tmp_path, stubs):
    with pytest.raises(EngineError) as err:
        run_yade(tmp_path, """
            open("out.csv", "w").write("x\\n1\\n")
            raise ValueError("bond strength must be positive")
        """)
    assert "yade run failed: exit code 1: Traceback" in str(err.value)  # the stub's is Python's
    assert "ValueError: bond strength must be positive" in str(err.value)
    assert leftovers(tmp_path) == []
    assert (tmp_path / "results" / "run.log").exists()


def test_nan_in_output_fails(tmp_path, stubs):
    with pytest.raises(EngineError, match="NaN or infinity in output out.csv"):
        run_yade(tmp_path, """
            open("out.csv", "w").write("sigma1_pa\\nnan\\n")
            print("DEMPIPE done")
        """)
    assert leftovers(tmp_path) == []


def test_input_that_stops_early_fails(tmp_path, stubs):
    with pytest.raises(EngineError, match="did not run to its end"):
        run_yade(tmp_path, 'open("out.csv", "w").write("x\\n1\\n")\n')
    assert leftovers(tmp_path) == []


def test_missing_output_fails(tmp_path, stubs):
    with pytest.raises(EngineError, match="expected output.*out.csv"):
        run_yade(tmp_path, 'print("DEMPIPE done")\n')


def test_time_limit_kills_the_run(tmp_path, stubs):
    start = time.monotonic()
    with pytest.raises(EngineError, match="killed at the time limit of 4 s"):
        run_yade(tmp_path, """
            import time
            print("DEMPIPE progress 0.1")
            time.sleep(60)
            print("DEMPIPE done")
        """, time_limit_s=4)
    assert time.monotonic() - start < 20
    assert leftovers(tmp_path) == []


def test_missing_engine_executable(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    with pytest.raises(EngineError, match="yade not found on PATH: install the Debian package yade"):
        run_yade(tmp_path, 'print("DEMPIPE done")\n')
    assert leftovers(tmp_path) == []


LIGGGHTS_HEAD = """
    atom_style granular
    atom_modify map array
    boundary f f f
    newton off
    communicate single vel yes
    units si
    region domain block 0 0.2 0 0.2 0 0.4 units box
    create_box 1 domain
    neighbor 0.002 bin
    fix m1 all property/global youngsModulus peratomtype 5e6
    fix m2 all property/global poissonsRatio peratomtype 0.3
    fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
    fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
    pair_style gran model hertz tangential history
    pair_coeff * *
    timestep 1e-5
    fix gravity all gravity 9.81 vector 0.0 0.0 -1.0
    create_atoms 1 single 0.1 0.1 0.3
    set atom 1 diameter 0.02 density 2500
    fix integrate all nve/sphere
    thermo_modify lost error
"""


def run_liggghts(tmp_path, tail: str):
    deck = tmp_path / "deck.in"
    deck.write_text(textwrap.dedent(LIGGGHTS_HEAD) + textwrap.dedent(tail))
    out = tmp_path / "results"
    return run_engine("liggghts", deck, outputs={"z.txt": out / "z.txt"},
                      log_path=out / "run.log", provenance_path=out / "provenance.json",
                      parameters={}, seed=None, time_limit_s=120)


@engine
def test_liggghts_success_reports_version_and_counts(tmp_path):
    record = run_liggghts(tmp_path, """
        run 10000
        variable z equal z[1]
        print "$z" file z.txt
        print "DEMPIPE particles $(atoms)"
        print "DEMPIPE steps $(step)"
        print "DEMPIPE z_m $z"
        print "DEMPIPE done"
    """)
    # the version the engine printed in its own banner
    assert record["engine_version"].startswith("LIGGGHTS")
    assert f"(Version {record['engine_version']}" in (tmp_path / "results" / "run.log").read_text()
    assert record["particles"] == 1 and record["steps"] == 10000
    # 0.1 s of free fall from 0.3 m
    assert record["reported"]["z_m"] == pytest.approx(0.3 - 0.5 * 9.81 * 0.01, abs=1e-3)


@engine
def test_liggghts_rejected_deck_fails_with_its_error(tmp_path):
    with pytest.raises(EngineError) as err:
        run_liggghts(tmp_path, """
            run 100
            fix broken all no_such_style 1
            print "DEMPIPE done"
        """)
    assert "liggghts run failed: exit code 1: ERROR: Invalid fix style" in str(err.value)
    assert any(line.startswith("ERROR") for line in err.value.log_tail)
    assert leftovers(tmp_path) == []


def test_liggghts_lost_particles_fail(tmp_path, stubs):
    deck = tmp_path / "deck.in"
    deck.write_text("write z.txt 0.1\nlost\nprint DEMPIPE done\n")
    out = tmp_path / "results"
    with pytest.raises(EngineError, match="Lost atoms"):
        run_engine("liggghts", deck, outputs={"z.txt": out / "z.txt"}, log_path=out / "run.log",
                   provenance_path=out / "provenance.json", parameters={}, seed=None,
                   time_limit_s=60)
    assert leftovers(tmp_path) == []


def test_stub_success_moves_outputs_and_reads_markers(tmp_path, stubs):
    deck = tmp_path / "deck.in"
    deck.write_text("write z.txt 0.25\nprint DEMPIPE particles 4\nprint DEMPIPE steps 10\n"
                    "print DEMPIPE done\n")
    out = tmp_path / "results"
    record = run_engine("liggghts", deck, outputs={"z.txt": out / "z.txt"},
                        log_path=out / "run.log", provenance_path=out / "provenance.json",
                        parameters={"k": 1}, seed=3, time_limit_s=60)
    assert record["engine_version"] == "LIGGGHTS-PUBLIC 0.0"  # read from the banner
    assert record["particles"] == 4 and record["steps"] == 10
    assert (out / "z.txt").read_text() == "0.25\n"
    assert leftovers(tmp_path) == ["provenance.json", "z.txt"]


def test_prepare_and_run_renders_then_runs_in_one_call(tmp_path, stubs):
    deck, out = tmp_path / "deck.in", tmp_path / "results"

    def prepare():
        # the rendered input and its context, as dempipe.stage.render_input leaves them
        write_json(context_path(deck), {"z_file": "z.txt", "k": 2})
        deck.write_text("write z.txt 0.5\nprint DEMPIPE particles 4\nprint DEMPIPE steps 10\n"
                        "print DEMPIPE done\n")

    record = prepare_and_run(out / "prepare.log", prepare, "liggghts", deck,
                             outputs={"z_file": out / "z.txt"}, log_path=out / "run.log",
                             provenance_path=out / "provenance.json", seed=3, time_limit_s=60)
    assert (out / "z.txt").read_text() == "0.5\n" and record["parameters"]["k"] == 2
    assert "prepare deck.in done in" in (out / "prepare.log").read_text()


def test_a_failed_prepare_starts_no_engine(tmp_path, stubs):
    out = tmp_path / "results"

    def prepare():
        raise ValueError("no such tool mesh")

    with pytest.raises(ValueError, match="no such tool mesh"):
        prepare_and_run(out / "prepare.log", prepare, "liggghts", tmp_path / "deck.in",
                        outputs={"z_file": out / "z.txt"}, log_path=out / "run.log",
                        provenance_path=out / "provenance.json", seed=3, time_limit_s=60)
    assert "ValueError: no such tool mesh" in (out / "prepare.log").read_text()
    assert leftovers(tmp_path) == ["prepare.log"]


def test_progress_line_shows_percent_and_eta(capsys):
    log = io.StringIO()
    watcher = _LogWatcher(label="yade triaxial", log_file=log, engine=ENGINES["yade"],
                          progress_every_s=0)
    watcher.started -= 10  # ten seconds in
    for line in ("Running script\n", "DEMPIPE progress 0.25 1200\n", "DEMPIPE particles 150\n"):
        watcher.feed(line)
    err = capsys.readouterr().err
    assert "[yade triaxial] step 1200   25.0 %  elapsed 0:00:10  ETA 0:00:30" in err
    assert watcher.markers == {"progress": 0.25, "particles": 150}
    assert log.getvalue().count("\n") == 3


def test_peak_memory_is_that_of_the_engine(tmp_path, stubs):
    # the stub holds 80 MB for a second: the 0.2 s sampler must see it
    record = run_yade(tmp_path, """
        import time
        block = bytearray(80 * 2**20)
        block[::4096] = b"x" * len(block[::4096])
        time.sleep(1.0)
        open("out.csv", "w").write("x\\n1\\n")
        print("DEMPIPE done")
    """)
    assert 80 < record["peak_memory_mb"] < 400


def test_a_killed_runs_staging_folder_goes_with_the_next_run(tmp_path, stubs):
    # what a SIGKILL (a scheduler's last word) leaves: a staging folder with partial output
    stale = tmp_path / "results" / ".yade-run-killed"
    stale.mkdir(parents=True)
    (stale / "out.csv").write_text("z_m\n0.5\n")
    run_yade(tmp_path, 'open("out.csv", "w").write("z_m\\n0.4\\n")\nprint("DEMPIPE done")\n')
    assert not stale.exists()
    assert leftovers(tmp_path) == ["out.csv", "provenance.json"]


def test_sigterm_ends_the_engine_and_leaves_nothing(tmp_path, stubs):
    timer = threading.Timer(3.0, os.kill, (os.getpid(), signal.SIGTERM))
    timer.start()
    try:
        with pytest.raises(EngineError, match="SIGTERM"):
            run_yade(tmp_path, "import time\ntime.sleep(60)\nprint('DEMPIPE done')")
    finally:
        timer.cancel()
    assert leftovers(tmp_path) == []
    assert not list((tmp_path / "results").glob(".yade-run-*"))
