"""How large the virtual test specimens are: the solid volume of a count of the config's
spheres, the shear box both engines fill with them, and how fast a test loads them at each
stress. Shared by the test decks, the size study and the config's check of their rates."""

from __future__ import annotations

import math

from dempipe import contact

# the consolidated specimen: about 0.58 solid, 0.6 box sides high
SOLID_FRACTION = 0.58
HEIGHT_SIDES = 0.6


def solid_volume(particles: dict, count: int) -> float:
    """The volume of ``count`` spheres of the config's size classes."""
    radii = contact.radius_classes(particles["radius_min_m"], particles["radius_max_m"],
                                   particles["size_classes"])
    return sum(n * 4.0 / 3.0 * math.pi * r**3
               for r, n in zip(radii, contact.class_counts(radii, count)))


def shear_box_geometry(particles: dict, count: int) -> dict:
    """The shear box both engines use: its side holds the consolidated specimen
    ``HEIGHT_SIDES`` high; the shear plane is at half that height. The loose cloud it starts
    from fills a quarter of its column."""
    solid = solid_volume(particles, count)
    side = (solid / (SOLID_FRACTION * HEIGHT_SIDES)) ** (1.0 / 3.0)
    return {"side": side, "plane": 0.5 * HEIGHT_SIDES * side,
            "cloud_height": solid / (0.25 * side**2)}


def shear_box_rate(particles: dict, shear_box: dict) -> float:
    """The box's nominal shear rate, 1/s: the upper frame's speed over the specimen's height.
    The band the specimen shears in is thinner, so its own rate is higher."""
    side = shear_box_geometry(particles, shear_box["specimen_particles"])["side"]
    return shear_box["shear_velocity_m_s"] / (HEIGHT_SIDES * side)


def loading_rate(rate: float, mode: str, stress: float, stresses: list[float]) -> float:
    """A virtual test's loading rate (or speed) at one of its stresses. The inertial number,
    rate d sqrt(rho / stress), falls as the stress rises: ``constant`` lets it fall;
    ``equal_inertial_number`` raises the rate with sqrt(stress) to hold the lowest stress's."""
    if mode == "constant":
        return rate
    return rate * math.sqrt(stress / min(stresses))
