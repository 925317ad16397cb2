"""Direct shear box runs in both engines: render, summarise, Coulomb fit.

The YADE box checks the calibrated bonded material; the LIGGGHTS box is the virtual test of
the LIGGGHTS soil calibration. Both use the box of ``shear_box_geometry``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from calibration.materials import read_micro, specimen, yade_material
from calibration.mohr import fit_coulomb
from calibration.peaks import fit_peaks
from dempipe import contact
from dempipe.atomic import read_json, read_print_table, read_table, write_csv, write_json
from dempipe.plan import CALIBRATION_TEMPLATES
from dempipe.soil_model import (liggghts_material, liggghts_seeds, settle_checks,
                                soil_model_context, timestep)
from dempipe.specimen_size import loading_rate, shear_box_geometry
from dempipe.stage import prepare_and_run, render_input
from dempipe.virtual_tests import YADE_STOP
from meshes.surface import grid_quad, write_stl

SHEAR_COLUMNS = ("shear_displacement_m", "tau_pa", "normal_stress_pa", "normal_displacement_m")
# edge_tau_pa: the part of tau the YADE frames' edges carry (templates/yade/shear_box.py.j2);
# travel_fraction: the displacement over the test's limit, which a box stopped past its peak
# ends short of
YADE_COLUMNS = SHEAR_COLUMNS + ("intact_bonds", "edge_tau_pa", "travel_fraction")
LIGGGHTS_COLUMNS = SHEAR_COLUMNS + ("contacts",)


def shear_velocity(shear_box: dict, normal_stress_pa: float) -> float:
    """The upper frame's speed at one normal stress, m/s (``speed_with_stress``)."""
    return loading_rate(shear_box["shear_velocity_m_s"], shear_box["speed_with_stress"],
                        normal_stress_pa, shear_box["normal_stresses_pa"])


def shear_box_context(seed: int, particles: dict, material: dict, shear_box: dict,
                      triaxial: dict, normal_stress_pa: float) -> dict:
    """Context of ``yade/shear_box.py.j2``; specimen preparation follows the triaxial test's."""
    return {
        **material,
        **specimen(seed, particles, shear_box["specimen_particles"]),
        **shear_box_geometry(particles, shear_box["specimen_particles"]),
        "normal_stress": normal_stress_pa,
        "shear_velocity": shear_velocity(shear_box, normal_stress_pa),
        "max_displacement_fraction": shear_box["max_shear_displacement"],
        "stop_drop": shear_box.get(YADE_STOP),
        "consolidation_friction": triaxial["consolidation_friction"],
        "timestep_safety": triaxial["timestep_safety"],
        "record_every": 200,
        "max_consolidation_steps": 400000,
        "curve_file": "shear.csv",
    }


def _servo_speed(normal_stress: float, particles: dict, stiffness: float) -> tuple[float, float]:
    """The servo's full speed in contact for a 0.002 s response, and the lid's compliance:
    its travel per unit relative force error (see liggghts_shear_box_context)."""
    # force / stiffness = sigma * side^2 / (k * side^2 / d_max^2), independent of the side
    compliance = normal_stress * (2 * particles["radius_max_m"]) ** 2 / stiffness
    # Not slower than 0.1 m/s: a lid set down from the compaction stress to 1 kPa crept at
    # under a mm/s onto the rebounded specimen and did not reach its stress in 2 s.
    return max(10.0 * compliance / 0.002, 0.1), compliance


def _servo_ratio(normal_stress: float, particles: dict, stiffness: float, dt: float) -> float:
    """LIGGGHTS's auto-mode servo ratio: its full speed in contact is ratio * r_min / dt."""
    return _servo_speed(normal_stress, particles, stiffness)[0] * dt / particles["radius_min_m"]


def _shear_servo_gains(normal_stress: float, particles: dict, stiffness: float,
                       max_speed: float) -> tuple[float, float]:
    """kp and ki of LIGGGHTS's PID servo (lid speed max_speed * (kp e + ki * integral of e),
    e the relative force error), critically damped on the lid's compliance."""
    speed, compliance = _servo_speed(normal_stress, particles, stiffness)
    # the auto servo's speed per unit error near its target, which consolidates the specimen
    gain = 0.1 * speed
    # e'' + e' / tau + (integral gain / compliance) e = 0 is critically damped at this
    # integral gain, tau = compliance / gain; a stiffer bed than estimated damps it more
    integral_gain = gain**2 / (4.0 * compliance)
    return gain / max_speed, integral_gain / max_speed


COLUMN_STAND_TIME_S = 0.5  # twice the free-fall time over a quick specimen's height


def liggghts_shear_box_context(seed: int, particles: dict, contact_cfg: dict, model: dict,
                               shear_box: dict, fill: dict, normal_stress_pa: float) -> dict:
    """Context of ``liggghts/shear_box.in.j2`` (box meshes: calibration.shear_box.box_meshes)."""
    dt = timestep(particles, contact_cfg, fill)
    box = shear_box_geometry(particles, shear_box["specimen_particles"])
    side, r_max = box["side"], particles["radius_max_m"]
    travel = shear_box["max_shear_displacement"] * side
    speed = shear_velocity(shear_box, normal_stress_pa)
    shear_steps = max(1, round(travel / speed / dt))
    radii = contact.radius_classes(particles["radius_min_m"], r_max, particles["size_classes"])
    lid_z = box["cloud_height"] + 1.01 * r_max
    return {
        **soil_model_context(particles, contact_cfg, model, dt, wall_friction=0.0),
        **box,
        "box_xlo": -0.1 * side, "box_xhi": (1.2 + shear_box["max_shear_displacement"]) * side,
        "box_ylo": -0.1 * side, "box_yhi": 1.1 * side,
        "box_zlo": -0.1 * side, "box_zhi": lid_z + 0.2 * side,
        "frame_top": lid_z + 0.1 * side,
        "lid_x": 0.5 * side, "lid_y": 0.5 * side, "lid_z": lid_z,
        "lid_x_span": (-0.05 * side, (1.05 + shear_box["max_shear_displacement"]) * side),
        "normal_force": normal_stress_pa * side**2,
        "lid_target": -normal_stress_pa * side**2,
        # a test above the compaction stress compacts the specimen itself
        "compact": int(model["compaction_stress_pa"] > normal_stress_pa),
        "compaction_force": model["compaction_stress_pa"] * side**2,
        "compaction_target": -model["compaction_stress_pa"] * side**2,
        # The servo: the lid may cross the box side in a second before it touches; in contact
        # its speed near the target, a tenth of ratio * r_min / dt per unit relative error,
        # closes the error in about 0.002 s on a bed as stiff as one contact per particle under
        # the lid (stiffness kn * (side / d_max)^2), many contact durations. While the specimen
        # shears, a PI servo with that proportional gain holds the force (shear_lid_*).
        "lid_max_speed": side,
        "lid_ratio": _servo_ratio(normal_stress_pa, particles, contact_cfg["normal_stiffness_n_m"], dt),
        "shear_lid_servo": shear_box["lid_servo"],
        **dict(zip(("shear_lid_kp", "shear_lid_ki"), _shear_servo_gains(
            normal_stress_pa, particles, contact_cfg["normal_stiffness_n_m"], side))),
        # compaction loads the contacts along their plastic (Ks) branch
        "compaction_ratio": _servo_ratio(model["compaction_stress_pa"], particles,
                                         contact_cfg["shear_stiffness_n_m"], dt),
        "class_radii": radii,
        "mass_fraction": 1.0 / len(radii),
        "density": particles["density_kg_m3"],
        "particles": shear_box["specimen_particles"],
        "seeds": liggghts_seeds(seed, len(radii) + 2),
        "cloud_lo": 1e-3 * side,
        "cloud_hi_xy": side * (1 - 1e-3),
        "cloud_hi_z": box["cloud_height"],
        "deposition_steps": round(2 * math.sqrt(2 * box["cloud_height"] / 9.81) / dt),
        **settle_checks(fill, dt),
        "shear_velocity": speed,
        "shear_steps": shear_steps,
        # the unconfined column (liggghts/column.in.j2) stands this long under gravity
        "stand_steps": round(COLUMN_STAND_TIME_S / dt),
        "record_every": max(1, shear_steps // 200),
        "mesh_size": 2 * particles["radius_min_m"],
        "lower_file": "lower.stl",
        "upper_file": "upper.stl",
        "lid_file": "lid.stl",
        "curve_file": "shear.txt",
    }


def render_shear_box(micro: dict, out, *, seed: int, particles: dict, contact: dict,
                     bond: dict, shear_box: dict, triaxial: dict, normal_stress: float) -> None:
    material = yade_material(particles, contact, bond, micro)
    render_input("yade/shear_box.py.j2", shear_box_context(seed, particles, material, shear_box,
                                                           triaxial, normal_stress), out)


def box_meshes(context: dict) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Triangles of the LIGGGHTS box: the lower frame with its floor, the upper frame (walls
    only, rising above the lid) and the lid, wider than the box and its shear travel."""
    side, plane, top, lid_z = context["side"], context["plane"], context["frame_top"], context["lid_z"]

    def walls(z0, z1):
        return [[(0, 0, z0), (0, side, z0), (0, side, z1), (0, 0, z1)],
                [(side, 0, z0), (side, side, z0), (side, side, z1), (side, 0, z1)],
                [(0, 0, z0), (side, 0, z0), (side, 0, z1), (0, 0, z1)],
                [(0, side, z0), (side, side, z0), (side, side, z1), (0, side, z1)]]

    x0, x1 = context["lid_x_span"]
    y0, y1 = -0.05 * side, 1.05 * side
    faces = {
        context["lower_file"]: walls(0.0, plane) + [[(0, 0, 0), (side, 0, 0), (side, side, 0), (0, side, 0)]],
        context["upper_file"]: walls(plane, top),
        context["lid_file"]: [[(x0, y0, lid_z), (x1, y0, lid_z), (x1, y1, lid_z), (x0, y1, lid_z)]],
    }
    meshes = {}
    for name, quads in faces.items():
        points, triangles, offset = [], [], 0
        for quad in quads:
            p, t = grid_quad(quad, context["mesh_size"])
            points.append(p)
            triangles.append(t + offset)
            offset += len(p)
        meshes[name] = (np.concatenate(points), np.concatenate(triangles))
    return meshes


# LIGGGHTS inputs built on the shear box's specimen; the box is the one the calibration's key
# hashes
LIGGGHTS_SPECIMEN_TEMPLATES = {"shear_box": CALIBRATION_TEMPLATES["liggghts_shear_box"],
                               "column": "liggghts/column.in.j2"}


def liggghts_shear_box_input(micro: dict, *, seed: int, particles: dict, contact: dict,
                             liggghts_soil: dict, shear_box: dict, fill: dict,
                             normal_stress: float) -> dict:
    """The context of one normal stress's LIGGGHTS shear-box deck for a soil's
    micro-parameters."""
    model = liggghts_material(contact, liggghts_soil, micro)
    return liggghts_shear_box_context(seed, particles, contact, model, shear_box, fill,
                                      normal_stress)


def render_liggghts_shear_box(micro_path, out, *, seed: int, test: str = "shear_box",
                              **setup) -> dict:
    """The LIGGGHTS shear-box deck for one normal stress, and its box meshes beside it
    (``test="column"``: the same specimen, freed of its box as an unconfined column)."""
    context = liggghts_shear_box_input(read_json(micro_path), seed=seed, **setup)
    if test == "column":
        # room for a slumping column to spread: a sphere leaving the box is a lost atom
        side = context["side"]
        context.update(box_xlo=-side, box_ylo=-side, box_xhi=2 * side, box_yhi=2 * side)
    for name, (points, triangles) in box_meshes(context).items():
        write_stl(Path(out).with_name(name), points, triangles)
    render_input(LIGGGHTS_SPECIMEN_TEMPLATES[test], context, out)
    return context


def run_liggghts_shear_box(files: dict, logs: dict, *, setup: dict, seed: int,
                           time_limit_s: float, launcher: str = "mpirun") -> dict:
    """One LIGGGHTS shear box in one job: deck and box meshes rendered (kept), then LIGGGHTS.
    ``files``: ``micro`` in; ``deck``, ``meshes`` (lower, upper, lid), ``curve``, ``provenance``
    out. ``setup``: ``particles``, ``contact``, ``liggghts_soil``, ``shear_box`` (at the
    specimen's size), ``fill``, ``normal_stress``."""
    return prepare_and_run(
        logs["prepare"],
        lambda: render_liggghts_shear_box(files["micro"], files["deck"], seed=seed, **setup),
        "liggghts", files["deck"], outputs={"curve_file": files["curve"]},
        inputs=dict(zip(("lower_file", "upper_file", "lid_file"), files["meshes"])),
        log_path=logs["engine"], provenance_path=files["provenance"], seed=seed,
        time_limit_s=time_limit_s, launcher=launcher)


def run_shear_box(files: dict, logs: dict, *, setup: dict, seed: int, time_limit_s: float,
                  threads: int = 1) -> dict:
    """One YADE shear box in one job: script rendered (kept), then YADE. ``files``: ``micro``
    (an iteration's micro.json or a calibration's material.json) in; ``script``, ``curve``,
    ``provenance`` out. ``setup``: ``particles``, ``contact``, ``bond``, ``shear_box``,
    ``triaxial``, ``normal_stress``."""
    return prepare_and_run(
        logs["prepare"],
        lambda: render_shear_box(read_micro(files["micro"]), files["script"], seed=seed, **setup),
        "yade", files["script"], outputs={"curve_file": files["curve"]},
        log_path=logs["engine"], provenance_path=files["provenance"], seed=seed,
        time_limit_s=time_limit_s, threads=threads)


def read_shear_curve(path) -> pd.DataFrame:
    """A shear curve of either engine: YADE's CSV or LIGGGHTS's print file."""
    if Path(path).suffix == ".csv":
        return read_table(path, YADE_COLUMNS, "shear-box curve")
    return read_print_table(path, LIGGGHTS_COLUMNS, "shear-box curve")


# The curve smoothed over this fraction of its samples has its maximum in the last this
# fraction of the shear displacement: no peak, the stress still rose when the test stopped.
NO_PEAK_SMOOTHING = 0.1
NO_PEAK_END = 0.1
# Each engine's box: the fraction of a curve's records its strength is read over (a centred
# moving mean; 0 reads the largest record). The LIGGGHTS soil's curve has no brittle peak: it
# rises with swings of several per cent from record to record, force chains forming and
# failing, and its largest record lies 9.0, 6.1 and 4.2 % above the 10 % mean at 800, 1600
# and 3200 spheres (27 curves, measured): noise, which shrinks as the box grows and made c
# fall with size. The YADE bonded specimen's peak is its bonds breaking within 3-5 mm of
# shear, about one such window, which would erase it: read as recorded. The LIGGGHTS window
# is the no-peak rule's, so a curve's peak and whether it has one come from the same curve.
STRENGTH_WINDOW = {"yade": 0.0, "liggghts": NO_PEAK_SMOOTHING}


def moving_mean(values, fraction: float):
    """A centred moving mean over ``fraction`` of the records (at least one)."""
    return values.rolling(max(1, round(fraction * len(values))), center=True,
                          min_periods=1).mean()


def summarise_shear(curve: pd.DataFrame, applied_normal_stress: float,
                    window_fraction: float) -> dict:
    """Peak shear stress of the curve averaged over ``window_fraction`` of its records
    (``STRENGTH_WINDOW``), the normal stress acting then, and where the peak came.
    ``peak_at_end``: the smoothed curve has no peak before the test's limit displacement,
    so the largest stress is the one at the limit: failure read at a stated displacement,
    the usual rule when a test shows no peak. The limit is the curve's last record, or where
    the curve gives its ``travel_fraction``, the travel that fraction is of (a YADE box
    stopped past its peak ends short of it)."""
    read = moving_mean(curve[[c for c in ("tau_pa", "normal_stress_pa", "edge_tau_pa")
                               if c in curve]], window_fraction)
    peak = read.tau_pa.idxmax()
    displacement = curve.shear_displacement_m
    travel = (curve.travel_fraction if "travel_fraction" in curve
              else displacement / float(displacement.max()))
    summary = {
        "applied_normal_stress_pa": applied_normal_stress,
        "peak_tau_pa": float(read.tau_pa[peak]),
        "normal_stress_at_peak_pa": float(read.normal_stress_pa[peak]),
        "shear_displacement_at_peak_m": float(displacement[peak]),
        "peak_at_end": bool(travel[moving_mean(curve.tau_pa, NO_PEAK_SMOOTHING).idxmax()]
                              >= 1.0 - NO_PEAK_END),
        "max_normal_displacement_m": float(curve.normal_displacement_m.max()),
    }
    if "intact_bonds" in curve:
        summary.update(bonds_initial=int(curve.intact_bonds.iloc[0]),
                       bonds_final=int(curve.intact_bonds.iloc[-1]))
    if "edge_tau_pa" in read:
        summary["edge_tau_at_peak_pa"] = float(read.edge_tau_pa[peak])
    return summary


def shear_strength_table(runs, engine: str) -> pd.DataFrame:
    """One row per run of ``engine``'s box, ``runs`` being (applied normal stress, packing
    seed, curve path) triples (several specimens may share a stress), sorted by the stress."""
    rows = [{**summarise_shear(read_shear_curve(path), stress, STRENGTH_WINDOW[engine]),
             "seed": seed} for stress, seed, path in runs]
    return pd.DataFrame(rows).sort_values("applied_normal_stress_pa", ignore_index=True,
                                          kind="stable")


def across_plane(table: pd.DataFrame) -> dict:
    """Where a table's peaks say what the frames' edges carried (YADE's box): the Coulomb
    line of the spheres' own shear across the plane, the edges' part taken out, and the
    edges' share of the peaks (smallest, largest)."""
    share = table.edge_tau_at_peak_pa / table.peak_tau_pa
    return {**fit_coulomb(table.normal_stress_at_peak_pa,
                          table.peak_tau_pa - table.edge_tau_at_peak_pa).as_dict(),
            "edge_share_at_peak": [float(share.min()), float(share.max())]}


def tabulate_shear(runs, table_path, fit_path=None, *, engine: str) -> dict:
    table = shear_strength_table(runs, engine)
    write_csv(table_path, table)
    fit = fit_peaks(table, "shear_box").as_dict()
    if "edge_tau_at_peak_pa" in table:
        fit["across_plane"] = across_plane(table)
    if fit_path is not None:
        write_json(fit_path, fit)
    return fit
