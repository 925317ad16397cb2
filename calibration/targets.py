"""What the calibration aims at: c and phi given directly, a Table 4 soil, or lab triaxials."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from calibration.mohr import fit_envelope

DATA = Path(__file__).resolve().parent / "data"


def soil_types() -> pd.DataFrame:
    """The paper's Table 4, c in Pa, indexed by the key a config uses."""
    return pd.read_csv(DATA / "soil_types.csv").set_index("key")


def resolve_target(target: dict) -> dict:
    """``{cohesion_pa, friction_angle_deg, source}`` from a validated ``calibration.target``."""
    if "strength" in target:
        return {**target["strength"], "source": "given cohesion and friction angle"}
    if "soil_type" in target:
        row = soil_types().loc[target["soil_type"]]
        return {"cohesion_pa": float(row.cohesion_pa),
                "friction_angle_deg": float(row.friction_angle_deg),
                "source": f"Table 4: {row.soil}"}
    lab = target["lab_triaxial"]
    envelope = fit_envelope(lab["sigma3_pa"], lab["sigma1_pa"])
    return {"cohesion_pa": envelope.cohesion, "friction_angle_deg": envelope.friction_angle,
            "source": f"Mohr-Coulomb fit of {envelope.points} lab triaxial tests"}


def moisture_content(mass_wet, mass_dry):
    """Gravimetric moisture content in percent of the dry mass."""
    return (mass_wet - mass_dry) / mass_dry * 100.0


def moisture_table() -> pd.DataFrame:
    """Table 1 with the moisture recomputed, and its average row (from the mean masses)."""
    table = pd.read_csv(DATA / "moisture_table1.csv")
    table["moisture_pct"] = moisture_content(table.mass_wet_g, table.mass_dry_g)
    mean = {"sample": "average", "mass_wet_g": table.mass_wet_g.mean(),
            "mass_dry_g": table.mass_dry_g.mean(), "moisture_printed_pct": 6.33}
    mean["moisture_pct"] = moisture_content(mean["mass_wet_g"], mean["mass_dry_g"])
    return pd.concat([table.astype({"sample": str}), pd.DataFrame([mean])], ignore_index=True)
