"""A calibration round's peaks: the columns its strength table gives them in, the Coulomb fit
through them, and how one round's fit differs from another's on the specimens both ran.

A specimen is a stress and a packing seed, and every round of a calibration runs the same
specimens with new micro-parameters. So a specimen's peak in one round predicts its peak in
the next: on the paper soil's 78 YADE specimens, two rounds' peaks correlated 0.83-0.97 at
each stress (measured, docs/physics.md), and the change of the fit is known about four times
better from the specimens' own changes than from the two fits' intervals.
"""

from __future__ import annotations

import pandas as pd

from calibration.mohr import FITS, Envelope, lack_of_fit, paired_change

# each kind of virtual test's columns of a peak: (the stress applied, the peak)
PEAK_COLUMNS = {
    "triaxial": ("confining_pressure_pa", "peak_sigma1_pa"),
    "shear_box": ("applied_normal_stress_pa", "peak_tau_pa"),
}
# what else a peak records: its packing's seed, and in the shear box the normal stress acting
# at the peak, which its fit uses
EXTRA_PEAK_COLUMNS = {"triaxial": ("seed",),
                      "shear_box": ("seed", "normal_stress_at_peak_pa", "peak_at_end")}
# what each test's Coulomb line is fitted through, (stress, peak), and how it reads
# (calibration.mohr.READINGS)
FIT_COLUMNS = {
    "triaxial": ("confining_pressure_pa", "peak_sigma1_pa", "triaxial"),
    "shear_box": ("normal_stress_at_peak_pa", "peak_tau_pa", "coulomb"),
}
# what calibration.mohr.paired_change says of a change
CHANGE_COLUMNS = ("friction_angle_change_deg", "friction_angle_change_ci95_deg",
                  "cohesion_change_pa", "cohesion_change_ci95_pa")


def fit_peaks(table: pd.DataFrame, test: str) -> Envelope:
    """Cohesion and friction angle from a table of peaks of ``test`` (triaxial or shear_box)."""
    stress, peak, kind = FIT_COLUMNS[test]
    return FITS[kind](table[stress], table[peak])


def straightness(table: pd.DataFrame, test: str, envelope: Envelope) -> dict | None:
    """The lack-of-fit test of ``envelope``, fitted through ``table``'s peaks, grouped by the
    stress each specimen was tested at (calibration.mohr.lack_of_fit)."""
    stress, peak, _ = FIT_COLUMNS[test]
    return lack_of_fit(table[PEAK_COLUMNS[test][0]], table[stress], table[peak], envelope)


def change_between(before: dict, after: dict) -> dict | None:
    """How the fit changes from round ``before`` to round ``after`` (fit.json records with
    their ``test`` and ``peaks``), judged on the specimens both ran (calibration.mohr.
    paired_change). A shear box's peaks come at normal stresses a little apart in the two
    runs; the line through the changes is taken at their mean. None when the rounds are of
    different tests, share fewer than three specimens (no interval) or specimens at one
    stress only (no line), or their peaks do not name their seeds."""
    test = after.get("test")
    if test not in FIT_COLUMNS or test != before.get("test"):
        return None
    stress_column, peak, kind = FIT_COLUMNS[test]
    key = [PEAK_COLUMNS[test][0], "seed"]
    tables = [pd.DataFrame(entry.get("peaks", [])) for entry in (before, after)]
    if not all(set(key) <= set(table.columns) for table in tables):
        return None
    shared = tables[0].merge(tables[1], on=key, suffixes=("_before", "_after"))
    if len(shared) < 3 or shared[key[0]].nunique() < 2:
        return None

    def column(name: str, side: str) -> pd.Series:
        return shared[name] if name in key else shared[f"{name}_{side}"]

    stress = (column(stress_column, "before") + column(stress_column, "after")) / 2.0
    return paired_change(kind, stress, column(peak, "before"), column(peak, "after"))
