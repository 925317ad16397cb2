"""Calibration targets and the paper's data tables."""

from __future__ import annotations

import math

import pytest

from calibration.targets import moisture_content, moisture_table, resolve_target, soil_types


def test_table4_is_shipped_in_pascals_with_consistent_tangents():
    table = soil_types()
    assert len(table) == 9
    assert table.loc["sand_slightly_silty"].cohesion_pa == 20000
    assert table.loc["clay_w70"].friction_angle_deg == 20
    # the printed tangents agree with the angles to 0.002 (clay, w=50 %: 0.508 for tan 27 = 0.5095)
    for row in table.itertuples():
        assert math.tan(math.radians(row.friction_angle_deg)) == pytest.approx(row.tan_phi, abs=2e-3)


def test_schema_names_every_table4_soil():
    from dempipe.config import load_schema

    names = load_schema()["properties"]["calibration"]["properties"]["target"]["properties"][
        "soil_type"]["enum"]
    assert sorted(names) == sorted(soil_types().index)


def test_targets_from_each_kind():
    assert resolve_target({"strength": {"cohesion_pa": 7065, "friction_angle_deg": 32}})[
        "cohesion_pa"] == 7065
    clay = resolve_target({"soil_type": "moist_clay"})
    assert (clay["cohesion_pa"], clay["friction_angle_deg"]) == (80000, 22)
    # synthetic lab data: three circles of c = 20 kPa, phi = 30 deg
    n = math.tan(math.radians(60)) ** 2
    sigma3 = [50e3, 100e3, 200e3]
    lab = resolve_target({"lab_triaxial": {"sigma3_pa": sigma3,
                                           "sigma1_pa": [n * s + 2 * 20e3 * math.sqrt(n) for s in sigma3]}})
    assert lab["cohesion_pa"] == pytest.approx(20e3) and lab["friction_angle_deg"] == pytest.approx(30)


def test_moisture_table_gives_the_papers_values_and_average():
    table = moisture_table()
    samples = table[table["sample"] != "average"]
    assert samples.moisture_pct.round(2).tolist() == samples.moisture_printed_pct.tolist()
    average = table[table["sample"] == "average"].iloc[0]
    assert round(average.moisture_pct, 2) == 6.33 == average.moisture_printed_pct
    assert moisture_content(149.0, 139.0) == pytest.approx(7.194, abs=1e-3)
