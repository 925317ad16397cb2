"""The workflow's cost beyond its engines, read from a Snakemake log (a synthetic one here)."""

from __future__ import annotations

import pytest

from bench.dag_cost import critical_path_s, dag_cost, parse_jobs

# SYNTHETIC: a Snakemake 9 log of four jobs on 2 cores: render (2 s) -> run (10 s) -> read-back
# (3 s), and a figure (4 s) beside the run, reading the render's deck.
SYNTHETIC_LOG = """\
Provided cores: 2
[Tue Dec 15 01:00:00 2026]
localrule render_pass:
    output: r/deck.in
    jobid: 3
[Tue Dec 15 01:00:02 2026]
Finished jobid: 3 (Rule: render_pass)
[Tue Dec 15 01:00:02 2026]
rule run_pass:
    input: r/deck.in
    output: r/force.txt, r/provenance.json
    jobid: 2
[Tue Dec 15 01:00:02 2026]
localrule figure_deck:
    input: r/deck.in
    output: r/deck.png
    jobid: 4
[Tue Dec 15 01:00:06 2026]
Finished jobid: 4 (Rule: figure_deck)
[Tue Dec 15 01:00:12 2026]
Finished jobid: 2 (Rule: run_pass)
[Tue Dec 15 01:00:12 2026]
localrule pass_draft:
    input: r/force.txt, r/deck.in
    output: r/draft.json
    jobid: 1
[Tue Dec 15 01:00:15 2026]
Finished jobid: 1 (Rule: pass_draft)
"""


def test_jobs_and_their_times_are_read_back():
    jobs = parse_jobs(SYNTHETIC_LOG)
    assert [(j["rule"], (j["end"] - j["start"]).seconds) for j in jobs] == [
        ("render_pass", 2), ("figure_deck", 4), ("run_pass", 10), ("pass_draft", 3)]
    assert jobs[2]["outputs"] == ["r/force.txt", "r/provenance.json"]


def test_cost_ratios_and_critical_path():
    cost = dag_cost(SYNTHETIC_LOG)
    assert cost["jobs"] == 4 and cost["engine_jobs"] == 1
    assert cost["job_to_engine_ratio"] == pytest.approx(19 / 10)
    # render, run, read-back in a chain; the figure runs beside the engine
    assert critical_path_s(parse_jobs(SYNTHETIC_LOG)) == 15
    assert cost["wall_s"] == 15 and cost["wall_to_critical_path_ratio"] == 1
    assert cost["core_utilisation"] == pytest.approx(19 / 30)


def test_a_log_without_jobs_is_refused():
    with pytest.raises(ValueError, match="no finished job"):
        dag_cost("Provided cores: 2\n")
