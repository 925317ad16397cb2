"""How far ahead of the tool the soil fails: the rupture distance, measured in the DEM.

The wedge models put the rupture distance at d (cot alpha + cot beta) ahead of a blade; for a
sweep's wings at low rake that is metres, while the soil in the bin moves over a few
decimetres. So each pass measures its own. In the pass's mid-pass snapshot, the spheres in the
tool's lateral band (its width, centred on the bin) and above its working depth are sorted
into slices one mean sphere diameter long ahead of the tool's front. A slice is disturbed when
at least half its spheres move faster than DISTURBED_SPEED_FRACTION of the tool's speed; the
rupture distance is the far edge of the last of the disturbed slices that follow each other
from the front. The undisturbed bed is not at rest: the quick passes' spheres far ahead moved
at 2-4 % of the tool's speed, so the threshold sits above that.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dempipe.dumps import middle_dump

DISTURBED_SPEED_FRACTION = 0.1
PARTICLE_COLUMNS = ("x", "y", "z", "vx", "vy", "vz", "radius")


def rupture_distance(particles: pd.DataFrame, *, front_x: float, tool_speed: float,
                     centre_y: float, half_width: float, lowest_z: float) -> float:
    """The rupture distance ahead of ``front_x`` (see the module docstring), in metres."""
    slice_length = 2.0 * float(particles.radius.mean())
    speed = np.linalg.norm(particles[["vx", "vy", "vz"]].to_numpy(), axis=1)
    near = ((np.abs(particles.y.to_numpy() - centre_y) <= half_width)
            & (particles.z.to_numpy() >= lowest_z))
    ahead = particles.x.to_numpy() - front_x
    in_path = near & (ahead >= 0)
    slices = np.floor(ahead[in_path] / slice_length).astype(int)
    moving = speed[in_path] > DISTURBED_SPEED_FRACTION * tool_speed
    disturbed = 0
    while True:
        members = slices == disturbed
        if not members.any() or moving[members].mean() < 0.5:
            return disturbed * slice_length
        disturbed += 1


def pass_rupture_distance(snapshot_path, *, context: dict, placement: dict) -> float:
    """A pass's rupture distance from its mid-pass snapshot; ``context``: the pass deck's
    (soil_bin.contexts.pass_context), ``placement``: its tool.json."""
    step, particles = middle_dump(snapshot_path, PARTICLE_COLUMNS)
    return rupture_distance(
        particles, front_x=placement["front_x_m"] + context["speed"] * step * context["timestep"],
        tool_speed=context["speed"], centre_y=context["width"] / 2,
        half_width=placement["width_m"] / 2,
        lowest_z=placement["soil_surface_m"] - placement["depth_m"])
