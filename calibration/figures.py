"""Calibration figures (the paper's Figs. 5-8), drawn from the tables on disk.

Each function reads CSV/JSON files and writes one PNG; nothing is plotted from memory.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from calibration.mohr import mohr_circle
from dempipe.atomic import pyplot, read_json, write_figure, write_screenshot


def _kpa(values):
    return np.asarray(values) / 1e3


def plot_stress_strain(triaxial_curves: dict[float, str], shear_curves: dict[float, str],
                       out) -> None:
    """Fig. 6: axial and confining stress and deviator vs axial strain; shear box beside it."""
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for (pressure, path), colour in zip(sorted(triaxial_curves.items()), plt.cm.viridis(
            np.linspace(0, 0.85, len(triaxial_curves)))):
        curve = pd.read_csv(path)
        label = f"$\\sigma_3$ = {pressure / 1e3:g} kPa"
        left.plot(100 * curve.axial_strain, _kpa(curve.sigma1_pa), color=colour, label=label + r", $\sigma_1$")
        left.plot(100 * curve.axial_strain, _kpa(curve.deviator_pa), color=colour, ls="--",
                  label=label + ", q")
        left.plot(100 * curve.axial_strain, _kpa(curve.sigma3_pa), color=colour, ls=":")
    left.set(xlabel="axial strain (%)", ylabel="stress (kPa)",
             title="Triaxial: $\\sigma_1$ (solid), q (dashed), $\\sigma_3$ (dotted)")
    left.legend(fontsize=7)
    for (stress, path), colour in zip(sorted(shear_curves.items()), plt.cm.plasma(
            np.linspace(0, 0.8, len(shear_curves)))):
        curve = pd.read_csv(path)
        right.plot(1e3 * curve.shear_displacement_m, _kpa(curve.tau_pa), color=colour,
                   label=f"$\\sigma_n$ = {stress / 1e3:g} kPa")
    right.set(xlabel="shear displacement (mm)", ylabel="shear stress $\\tau$ (kPa)",
              title="Direct shear box")
    right.legend(fontsize=7)
    write_figure(fig, out)


def plot_mohr(strength_path, fit_path, shear_fit_path, out) -> None:
    """Fig. 8: Mohr circles at failure with the fitted Coulomb line; shear-box line beside it."""
    plt = pyplot()
    strength, fit, shear = pd.read_csv(strength_path), read_json(fit_path), read_json(shear_fit_path)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for row in strength.itertuples():
        sigma, tau = mohr_circle(row.confining_pressure_pa, row.peak_sigma1_pa)
        ax.plot(_kpa(sigma), _kpa(tau), color="0.3", lw=1)
    top = strength.peak_sigma1_pa.max() * 1.05
    sigma = np.linspace(0, top, 50)
    for envelope, style, name in ((fit, "-", "triaxial"), (shear, "--", "shear box")):
        tau = envelope["cohesion_pa"] + sigma * math.tan(math.radians(envelope["friction_angle_deg"]))
        ax.plot(_kpa(sigma), _kpa(tau), style, label=(
            f"{name}: c = {envelope['cohesion_pa']:.0f} Pa, "
            f"$\\varphi$ = {envelope['friction_angle_deg']:.1f}°"))
    ax.set(xlabel="normal stress $\\sigma$ (kPa)", ylabel="shear stress $\\tau$ (kPa)",
           title=(f"Mohr circles at peak and Coulomb line (target c = "
                  f"{fit['target_cohesion_pa']:.0f} Pa, $\\varphi$ = {fit['target_friction_angle_deg']:g}°)"),
           xlim=(0, _kpa(top)), ylim=(0, None), aspect="equal")
    ax.legend(fontsize=8, loc="upper left")
    write_figure(fig, out)


def plot_shear_box(shear_curves: dict[float, str], table_path, fit_path, out) -> None:
    """Fig. 5: shear stress vs displacement per normal stress, and the tau-sigma line."""
    plt = pyplot()
    table, fit = pd.read_csv(table_path), read_json(fit_path)
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for stress, path in sorted(shear_curves.items()):
        curve = pd.read_csv(path)
        left.plot(1e3 * curve.shear_displacement_m, _kpa(curve.tau_pa), label=f"{stress / 1e3:g} kPa")
    left.set(xlabel="shear displacement (mm)", ylabel="$\\tau$ (kPa)", title="Shear stress")
    left.legend(title="$\\sigma_n$", fontsize=8)
    right.plot(_kpa(table.normal_stress_at_peak_pa), _kpa(table.peak_tau_pa), "o", label="peaks")
    sigma = np.linspace(0, table.normal_stress_at_peak_pa.max() * 1.1, 20)
    right.plot(_kpa(sigma), _kpa(fit["cohesion_pa"] + sigma * math.tan(math.radians(fit["friction_angle_deg"]))),
               label=f"c = {fit['cohesion_pa']:.0f} Pa, $\\varphi$ = {fit['friction_angle_deg']:.1f}°")
    right.set(xlabel="normal stress (kPa)", ylabel="peak $\\tau$ (kPa)", title="Coulomb line",
              xlim=(0, None), ylim=(0, None))
    right.legend(fontsize=8)
    write_figure(fig, out)


def render_specimen(spheres_path, bonds_path, out) -> None:
    """Fig. 7: the triaxial specimen after loading, bonds intact (green) and broken (red)."""
    import pyvista as pv  # loads VTK: only this figure needs it

    pv.OFF_SCREEN = True
    spheres, bonds = pd.read_csv(spheres_path), pd.read_csv(bonds_path)
    by_id = spheres.set_index("id")
    centres = by_id[["x_m", "y_m", "z_m"]]
    cloud = pv.PolyData(spheres[["x_m", "y_m", "z_m"]].to_numpy())
    cloud["radius"] = spheres.radius_m.to_numpy()
    balls = cloud.glyph(geom=pv.Sphere(radius=1.0, theta_resolution=12, phi_resolution=12),
                        scale="radius", orient=False)
    plotter = pv.Plotter(off_screen=True, window_size=(900, 800))
    plotter.add_mesh(balls, color="tan", opacity=0.25)
    known = bonds[bonds.id1.isin(centres.index) & bonds.id2.isin(centres.index)]
    # In a periodic cell a bond made across the boundary joins spheres a cell apart: drawn,
    # it would cross the whole specimen, so only bonds shorter than a sphere pair are shown.
    length = np.linalg.norm(centres.loc[known.id1].to_numpy() - centres.loc[known.id2].to_numpy(), axis=1)
    reach = 2 * (by_id.radius_m.loc[known.id1].to_numpy() + by_id.radius_m.loc[known.id2].to_numpy())
    drawn = known[length <= reach]
    # The key is text in pixels from the lower left corner: VTK's legend box scales its text
    # to the box and cut the labels off at the window's edge.
    for row, (intact, colour, name) in enumerate(((1, "green", "intact"), (0, "red", "broken"))):
        chosen = drawn[drawn.intact == intact]
        if chosen.empty:
            continue
        points = np.vstack([centres.loc[chosen.id1].to_numpy(), centres.loc[chosen.id2].to_numpy()])
        count = len(chosen)
        lines = np.column_stack([np.full(count, 2), np.arange(count), np.arange(count) + count]).ravel()
        plotter.add_mesh(pv.PolyData(points, lines=lines), color=colour, line_width=3)
        plotter.add_text(f"{name} bonds ({(known.intact == intact).sum()})",
                         position=(12, 40 - 28 * row), font_size=12, color=colour)
    plotter.add_text("Triaxial specimen after loading (axis y)", font_size=10)
    plotter.camera_position = "iso"
    write_screenshot(plotter, out)


SIZE_TEST_LABELS = {"yade_triaxial": "YADE triaxial", "yade_shear_box": "YADE shear box",
                    "liggghts_shear_box": "LIGGGHTS shear box",
                    "liggghts_triaxial": "LIGGGHTS triaxial cell"}


def plot_size_study(table_path, out, *, target: dict, settings) -> None:
    """c and phi of each virtual test against its specimen's particle count, with the 95 %
    intervals of the pooled fits and the target's tolerance band; the config's own size
    (factor 1) is drawn filled."""
    plt = pyplot()
    table = pd.read_csv(table_path)
    c_tol = settings.cohesion_tolerance_pa(target["cohesion_pa"])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    panels = ((axes[0], "cohesion_pa", "cohesion_ci95_pa", 1e-3, target["cohesion_pa"], c_tol,
               "cohesion c (kPa)"),
              (axes[1], "friction_angle_deg", "friction_angle_ci95_deg", 1.0,
               target["friction_angle_deg"], settings.friction_angle_tolerance_deg,
               "friction angle $\\varphi$ (deg)"))
    for ax, value, half, scale, goal, tolerance, label in panels:
        ax.axhspan(scale * (goal - tolerance), scale * (goal + tolerance), color="0.9",
                   label="target $\\pm$ tolerance")
        for (test, rows), marker in zip(table.groupby("test", sort=False), "osD^"):
            line = ax.errorbar(rows.particles, scale * rows[value], yerr=scale * rows[half],
                               marker=marker, mfc="white", capsize=3, label=SIZE_TEST_LABELS[test])
            own = rows[rows.particle_factor == 1]
            ax.plot(own.particles, scale * own[value], marker, color=line[0].get_color(), zorder=4)
        ax.set(xscale="log", xlabel="particles in the specimen", ylabel=label)
        ax.set_xticks(sorted(table.particles.unique()), [f"{n:d}" for n in sorted(table.particles.unique())])
        ax.minorticks_off()
        ax.legend(fontsize=8)
    fig.suptitle("Size study on the starting soil (filled: the config's specimens; bars: 95 % intervals)",
                 fontsize=10)
    write_figure(fig, out)
