"""Pure functions: sphere-slab volumes, dump parsing, bed height, contact mapping, naming.

Inputs here are synthetic geometry built in the test (a lattice, single spheres), not engine
results.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from dempipe import contact
from dempipe.dumps import parse_dumps
from dempipe.naming import format_value, run_name
from soil_bin.packing import DumpError, bed_height, packing_summary, parse_dump, slab_volume


def test_slab_volume_exact_for_whole_half_and_outside():
    whole = 4 / 3 * math.pi * 0.5**3
    assert slab_volume([0.0], [0.5], -1, 1)[0] == pytest.approx(whole)
    assert slab_volume([0.0], [0.5], 0, 1)[0] == pytest.approx(whole / 2)
    assert slab_volume([0.0], [0.5], 2, 3)[0] == 0
    # a cap of height h: pi h^2 (3r - h) / 3
    h = 0.2
    assert slab_volume([0.0], [0.5], 0.5 - h, 5)[0] == pytest.approx(math.pi * h**2 * (1.5 - h) / 3)


def synthetic_lattice_dump(n=4, r=0.5):
    """Synthetic: a simple-cubic stack of n^3 touching spheres (solid fraction pi/6)."""
    rows = [f"{i} 1 {r + 2 * r * a} {r + 2 * r * b} {r + 2 * r * c} {r} {4 / 3 * math.pi * r**3}"
            for i, (a, b, c) in enumerate(np.ndindex(n, n, n), start=1)]
    header = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", str(len(rows)),
              "ITEM: BOX BOUNDS ff ff ff", "0 4", "0 4", "0 8", "ITEM: ATOMS id type x y z radius mass"]
    return "\n".join(header + rows) + "\n"


def test_lattice_packing_is_pi_over_six():
    frame = parse_dump(synthetic_lattice_dump())
    summary = packing_summary(frame, 4.0, 4.0, target_bulk_density=1.0)
    assert summary["bed_height_m"] == pytest.approx(4.0)
    assert summary["packing_fraction"] == pytest.approx(math.pi / 6)
    assert summary["bed_packing_fraction"] == pytest.approx(math.pi / 6)
    assert summary["porosity"] == pytest.approx(1 - math.pi / 6)
    assert summary["bulk_density_kg_m3"] == pytest.approx(math.pi / 6)


def test_the_interior_leaves_out_a_looser_layer_against_the_side_walls():
    # Synthetic: a 6 x 6 x 4 simple-cubic stack whose ring of columns against the walls lacks
    # its second layer, as spheres pack looser against a flat wall
    r, volume = 0.5, 4 / 3 * math.pi * 0.125
    sites = [(a, b, c) for a, b, c in np.ndindex(6, 6, 4)
             if not (c == 1 and (a in (0, 5) or b in (0, 5)))]
    frame = pd.DataFrame([(i, 1, r + a, r + b, r + c, r, volume) for i, (a, b, c) in
                          enumerate(sites, start=1)], columns=["id", "type", "x", "y", "z", "radius", "mass"])
    summary = packing_summary(frame, 6.0, 6.0, target_bulk_density=1.0)
    # the interior (one diameter clear of every wall) is the full lattice; the core across the
    # bin holds the ring's gap: 20 of 36 columns at half their solid between z = 1 and 3
    assert summary["packing_fraction"] == pytest.approx(math.pi / 6)
    assert summary["bulk_density_kg_m3"] == pytest.approx(math.pi / 6)
    assert summary["core_packing_fraction"] == pytest.approx(math.pi / 6 * (1 - 10 / 36))
    assert summary["core_bulk_density_kg_m3"] == pytest.approx(math.pi / 6 * (1 - 10 / 36))
    # a bin three diameters across has no interior left between its walls' layers
    with pytest.raises(DumpError, match=r"the bin \(6 x 3 m\) is under three largest diameters across"):
        packing_summary(frame, 6.0, 3.0, target_bulk_density=1.0)


def test_mass_equivalent_surface_of_a_lattice_and_of_a_half_filled_top_layer():
    frame = parse_dump(synthetic_lattice_dump())
    # four touching layers: their solid would end at z = 4 at the core's packing
    assert packing_summary(frame, 4.0, 4.0, 1.0)["surface_height_m"] == pytest.approx(4.0, abs=1e-3)
    # Synthetic: a fifth layer on every other site (checkerboard) adds half a layer's height.
    top = frame.iloc[:0].copy()
    sites = [(a, b) for a, b in np.ndindex(4, 4) if (a + b) % 2 == 0]
    for i, (a, b) in enumerate(sites):
        top.loc[i] = [1000 + i, 1, 0.5 + a, 0.5 + b, 4.5, 0.5, 4 / 3 * math.pi * 0.125]
    stacked = pd.concat([frame, top], ignore_index=True)
    assert packing_summary(stacked, 4.0, 4.0, 1.0)["surface_height_m"] == pytest.approx(4.5, abs=1e-3)


def test_bed_height_averages_column_tops():
    # two columns, tops at 1 and 3
    assert bed_height([0.5, 1.5], [0.5, 0.5], [1.0, 3.0], 2.0, 1.0, 1.0) == pytest.approx(2.0)


@pytest.mark.parametrize("text, message", [
    ("hello\n", "no ITEM: TIMESTEP"),
    ("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y z\n1 0 0 0\n",
     "missing from the dump"),
    ("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: ATOMS id type x y z radius mass\n"
     "1 1 0 0 0 1 1\n", "header says 2 rows at step 0, found 1"),
    ("ITEM: TIMESTEP\nten\n", "malformed"),
])
def test_bad_dumps(text, message):
    with pytest.raises(DumpError, match=message):
        parse_dump(text)


def test_yade_modulus_reproduces_pfc_stiffness_for_mean_pair():
    r = 0.031
    young = contact.yade_young_modulus(1e6, r)
    assert 2 * young * r * r / (r + r) == pytest.approx(1e6)
    assert contact.yade_poisson(1e6, 1e3) == pytest.approx(1e-3)


def test_liggghts_damping_gives_the_requested_damping_ratio():
    mass, kn, zeta = 0.4, 1e6, 0.2
    gamma = contact.liggghts_damping(zeta, kn, mass)
    effective = mass / 2
    assert gamma * effective / (2 * math.sqrt(kn * effective)) == pytest.approx(zeta)


def test_radius_classes_span_the_range():
    assert contact.radius_classes(0.02, 0.04, 3) == pytest.approx([0.02, 0.03, 0.04])
    assert contact.radius_classes(0.02, 0.04, 1) == pytest.approx([0.03])


def test_names_are_exact_and_nested():
    assert format_value(10000.0) == "10000" and format_value(0.025) == "0.025"
    assert format_value(3) == "3"
    assert run_name(rake_deg=15, speed_m_s=3.5) == "rake_deg~15/speed_m_s~3.5"
    with pytest.raises(TypeError):
        format_value(True)


def test_automatic_liggghts_timestep_is_a_tenth_of_the_shortest_contact_time():
    particles = {"radius_min_m": 0.02344, "radius_max_m": 0.03907, "size_classes": 2,
                 "density_kg_m3": 3080.0}
    contact_cfg = {"normal_stiffness_n_m": 1e6}
    mass = 3080.0 * 4 / 3 * math.pi * 0.02344**3
    contact_time = math.pi * math.sqrt(mass / 2 / 1e6)
    assert contact.liggghts_timestep(particles, contact_cfg, 0.1) == pytest.approx(0.1 * contact_time)
    # the Rayleigh time of these soft spheres is the longer of the two
    young = contact.yade_young_modulus(1e6, 0.031255)
    assert contact.rayleigh_time(0.02344, 3080.0, young, 0.3) > contact_time


def test_local_dump_with_several_snapshots():
    """Synthetic `dump local` text: two contact snapshots."""
    text = ("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
            "ITEM: ENTRIES c_f[1] c_f[2]\n1.5 2.5\n"
            "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
            "ITEM: ENTRIES c_f[1] c_f[2]\n1 2\n3 4\n")
    snapshots = parse_dumps(text, ("c_f[1]",))
    assert [step for step, _ in snapshots] == [0, 100]
    assert snapshots[1][1]["c_f[2]"].tolist() == [2, 4]


def test_calibration_cost_counts_each_engines_virtual_tests_only():
    from analysis.summary import calibration_cost
    # synthetic provenance records: two triaxials, one LIGGGHTS shear box, the YADE check, a pass
    records = {
        "yade triaxial iter0 sigma3_pa~10000/seed~1": {"wall_time_s": 8.0},
        "yade triaxial iter1 sigma3_pa~10000/seed~1": {"wall_time_s": 9.5},
        "liggghts shear box iter0 sigma_n_pa~10000/seed~2": {"wall_time_s": 11.0},
        "yade shear box sigma_n_pa~10000": {"wall_time_s": 30.0},
        "pass rake_deg~10/speed_m_s~3/depth_m~0.08 seed~1": {"wall_time_s": 3.0},
    }
    assert calibration_cost(records) == {"yade": {"runs": 2, "engine_time_s": 17.5},
                                         "liggghts": {"runs": 1, "engine_time_s": 11.0}}


def test_a_peak_at_the_end_of_loading_is_flagged():
    from calibration.triaxial import summarise_curve

    strain = np.linspace(0, 0.1, 101)
    base = {"sigma2_pa": 1000.0, "sigma3_pa": 1000.0, "deviator_pa": 0.0, "volumetric_strain": 0.0}
    softening = pd.DataFrame({**base, "axial_strain": strain,
                              "sigma1_pa": 1000 + 4000 * np.sin(np.pi * strain / 0.08)})  # synthetic
    hardening = pd.DataFrame({**base, "axial_strain": strain, "sigma1_pa": 1000 + 5e4 * strain})
    assert not summarise_curve(softening)["peak_at_end"]
    assert summarise_curve(softening)["peak_axial_strain"] == pytest.approx(0.04)
    assert summarise_curve(hardening)["peak_at_end"]
