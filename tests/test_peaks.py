"""A round's fit against the previous round's, on the specimens both ran (calibration.peaks),
read on the paper soil's measured YADE rounds (tests/data/README.md)."""

from __future__ import annotations

import pytest

from calibration.peaks import change_between


def test_specimens_are_paired_on_their_stress_and_seed_not_on_their_order(paper_yade_rounds):
    start, proposal = paper_yade_rounds["start"], paper_yade_rounds["proposal"]
    # the proposal's peaks reversed, its seed-1 specimens left out
    kept = [peak for peak in reversed(proposal["peaks"]) if peak["seed"] != 1]
    change = change_between(start, {**proposal, "peaks": kept})
    expected = change_between(*({**entry, "peaks": [p for p in entry["peaks"] if p["seed"] != 1]}
                                for entry in (start, proposal)))
    assert change["points"] == 75 and change == pytest.approx(expected)


def test_rounds_without_seeds_or_of_another_test_are_not_paired(paper_yade_rounds):
    start, proposal = paper_yade_rounds["start"], paper_yade_rounds["proposal"]
    unnamed = [{key: value for key, value in peak.items() if key != "seed"}
               for peak in proposal["peaks"]]
    assert change_between(start, {**proposal, "peaks": unnamed}) is None
    assert change_between(start, {**proposal, "test": "shear_box"}) is None
    # three specimens at two stresses leave a change with an interval; two do not, nor do
    # three at one stress
    first, last = proposal["peaks"][:1], proposal["peaks"][-2:]
    assert change_between(start, {**proposal, "peaks": first + last}) is not None
    assert change_between(start, {**proposal, "peaks": first + last[1:]}) is None
    assert change_between(start, {**proposal, "peaks": proposal["peaks"][-3:]}) is None


def test_the_history_gives_each_rounds_change_with_its_interval(quick, paper_yade_rounds):
    from calibration.iteration import history_table

    fits = [{**paper_yade_rounds[name], "iteration": n}
            for n, name in enumerate(("start", "proposal"))]
    table = history_table(fits, "yade", "triaxial",
                          {key: quick[key] for key in ("particles", "contact", "bond")})
    assert table.friction_angle_change_deg.isna().tolist() == [True, False]
    change, half_width = table.iloc[1][["friction_angle_change_deg",
                                        "friction_angle_change_ci95_deg"]]
    assert change == pytest.approx(-0.56, abs=0.01) and half_width == pytest.approx(0.26, abs=0.01)
    assert table.cohesion_change_pa.iloc[1] == pytest.approx(272.0, abs=1.0)
