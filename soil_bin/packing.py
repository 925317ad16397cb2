"""Bulk density and porosity of a settled bed, from a LIGGGHTS particle dump.

The bed height is what a ruler laid on the surface would read: the bin floor is cut into
square columns one largest-particle diameter wide and the highest particle top in each column
is averaged. Working depths are measured from the mass-equivalent surface instead (the level
where the solid-fraction profile falls to half its core value), which lies below the ruler.

The bulk density, packing fraction, porosity and void ratio are those of the bed's interior,
where a core sampler would be pushed in a real bin: between one largest diameter above the
floor and one below that surface, and one largest diameter clear of each side wall. Against a
flat wall spheres this size pack a looser layer that a bin's fine soil does not have (in the
paper's 1 m wide bin it lowers the whole width's solid fraction by 0.018-0.020 over five beds,
measured), and with 62 mm spheres the rough surface alone would lower a 0.8 m bed's average by
several per cent. The core across the whole bin area (``core_*``) and the whole bed under the
ruler height (``bed_*``) are reported beside them. Volumes between the horizontal planes are
exact (each sphere counts with its volume between them); across the side planes a sphere
counts whole where its centre lies, an unbiased estimate for a uniform packing.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from dempipe.atomic import write_csv, write_json
from dempipe.dumps import DumpError, parse_dumps, read_dumps

DUMP_COLUMNS = ("id", "type", "x", "y", "z", "radius", "mass")


def read_dump(path: str | Path) -> pd.DataFrame:
    """The last snapshot of a particle dump."""
    return read_dumps(path, DUMP_COLUMNS)[-1][1][list(DUMP_COLUMNS)]


def parse_dump(text: str, *, source: str = "dump") -> pd.DataFrame:
    return parse_dumps(text, DUMP_COLUMNS, source=source)[-1][1][list(DUMP_COLUMNS)]


def bed_height(x, y, top, length: float, width: float, cell: float) -> float:
    """Mean over surface columns of the highest particle top (z + r) in each column."""
    nx, ny = max(1, int(length // cell)), max(1, int(width // cell))
    ix = np.clip((np.asarray(x) / length * nx).astype(int), 0, nx - 1)
    iy = np.clip((np.asarray(y) / width * ny).astype(int), 0, ny - 1)
    highest = np.full(nx * ny, np.nan)
    np.fmax.at(highest, ix * ny + iy, np.asarray(top))
    return float(np.nanmean(highest))


def slab_volume(z, radius, z0: float, z1: float) -> np.ndarray:
    """Volume of each sphere (centre height z) lying between the planes z0 < z1."""
    z, radius = np.asarray(z, float), np.asarray(radius, float)
    lo = np.clip(z0 - z, -radius, radius)
    hi = np.clip(z1 - z, -radius, radius)
    # integral of pi (r^2 - s^2) ds from lo to hi
    return math.pi * (radius**2 * (hi - lo) - (hi**3 - lo**3) / 3.0)


def solid_fraction_profile(frame: pd.DataFrame, length: float, width: float,
                           slice_height: float) -> pd.DataFrame:
    top = float((frame.z + frame.radius).max())
    edges = np.arange(0.0, top + slice_height, slice_height)
    fractions = [slab_volume(frame.z, frame.radius, a, b).sum() / (length * width * (b - a))
                 for a, b in zip(edges[:-1], edges[1:])]
    return pd.DataFrame({"z_m": 0.5 * (edges[:-1] + edges[1:]), "solid_fraction": fractions})


def mass_surface_height(frame: pd.DataFrame, length: float, width: float, core_fraction: float,
                        window: float, start: float) -> float:
    """The bed's mass-equivalent surface: going up from ``start``, the level at which the
    solid fraction of a horizontal slab ``window`` thick, centred there, falls to half the
    core's (linear between evaluation levels a fiftieth of the window apart). For layers of
    spheres one window apart this is where the solid they hold would end at the core's
    packing; a ruler laid on the bed reads higher, by about a particle radius."""
    top = float((frame.z + frame.radius).max())
    levels = np.arange(start, top + window, window / 50.0)
    fractions = np.array([
        slab_volume(frame.z, frame.radius, z - window / 2, z + window / 2).sum()
        / (length * width * window) for z in levels])
    below = np.nonzero(fractions < 0.5 * core_fraction)[0]
    if below.size == 0 or below[0] == 0:
        raise DumpError(f"no surface above z = {start:.3g} m: the solid fraction never falls "
                        "from above half the core's to below it")
    i = below[0]
    f0, f1 = fractions[i - 1], fractions[i]
    return float(levels[i - 1] + (f0 - 0.5 * core_fraction) / (f0 - f1) * (levels[i] - levels[i - 1]))


def packing_summary(frame: pd.DataFrame, length: float, width: float,
                    target_bulk_density: float) -> dict:
    """Particles, bed height, and the interior's bulk density, packing fraction, porosity and
    void ratio (with the core's across the whole bin and the whole bed's)."""
    if frame.empty:
        raise DumpError("the bed holds no particles")
    cell = 2.0 * float(frame.radius.max())
    if min(length, width) <= 3 * cell:
        raise DumpError(f"the bin ({length:.3g} x {width:.3g} m) is under three largest diameters "
                        "across: it has no interior clear of its walls to measure")
    height = bed_height(frame.x, frame.y, frame.z + frame.radius, length, width, cell)
    if height <= 3 * cell:
        raise DumpError(f"the bed ({height:.3g} m) is under three largest diameters deep: it has "
                        "no core to measure")
    volume = length * width * height
    sphere_volume = 4.0 / 3.0 * math.pi * frame.radius**3
    solid_density = frame.mass / sphere_volume
    core_solid = slab_volume(frame.z, frame.radius, cell, height - cell)
    core_volume = length * width * (height - 2 * cell)
    core_mass = core_solid * solid_density
    core_fraction = float(core_solid.sum() / core_volume)
    inside = ((frame.x >= cell) & (frame.x <= length - cell)
              & (frame.y >= cell) & (frame.y <= width - cell)).to_numpy()
    interior_volume = (length - 2 * cell) * (width - 2 * cell) * (height - 2 * cell)
    fraction = float(core_solid[inside].sum() / interior_volume)
    bulk = float(core_mass[inside].sum() / interior_volume)
    return {
        "particles": int(len(frame)),
        "bed_height_m": height,
        # where a working depth is measured from (the tool is placed below it)
        "surface_height_m": mass_surface_height(frame, length, width, core_fraction, cell,
                                                start=height - 2 * cell),
        "bulk_density_kg_m3": bulk,
        "target_bulk_density_kg_m3": target_bulk_density,
        "bulk_density_error": bulk / target_bulk_density - 1.0,
        "packing_fraction": fraction,
        "porosity": 1.0 - fraction,
        "void_ratio": (1.0 - fraction) / fraction,
        "core_bulk_density_kg_m3": float(core_mass.sum() / core_volume),
        "core_packing_fraction": core_fraction,
        "bed_bulk_density_kg_m3": float(frame.mass.sum()) / volume,
        "bed_packing_fraction": float(sphere_volume.sum()) / volume,
    }


def tabulate_bed(particles_path, summary_path, profile_path, *, length: float, width: float,
                 target_bulk_density: float, slice_height: float) -> dict:
    """Read a settled bed's dump; write its packing summary (JSON) and solid-fraction profile."""
    frame = read_dump(particles_path)
    summary = packing_summary(frame, length, width, target_bulk_density)
    write_csv(profile_path, solid_fraction_profile(frame, length, width, slice_height))
    write_json(summary_path, summary)
    return summary
