"""Pass figures (the paper's Figs. 9-12), drawn from the force files and snapshots on disk."""

from __future__ import annotations

import numpy as np

import meshio

from analysis.draft import read_force_series
from dempipe.atomic import pyplot, read_table, write_figure, write_screenshot
from dempipe.dumps import middle_dump


MEASURED_SERIES_COLUMNS = ("time_s", "draft_n")


def plot_draft_series(series_paths: dict[str, str], out, *, title: str, smooth_s: float = 0.02,
                      measured_path=None, note: str = "") -> None:
    """Draft against time for each labelled pass: raw samples faint, moving average bold.

    ``measured_path``: a user's measured series (CSV: time_s, draft_n), drawn in black.
    ``note``: a line of text in the corner (for example that no measurement was supplied)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for (label, path), colour in zip(series_paths.items(), plt.cm.viridis(
            np.linspace(0, 0.85, max(1, len(series_paths))))):
        series = read_force_series(path)
        step = float(np.median(np.diff(series.time_s))) if len(series) > 1 else 1.0
        ax.plot(series.time_s, series.draft_n, color=colour, alpha=0.2, lw=0.6)
        ax.plot(series.time_s, series.draft_n.rolling(max(1, round(smooth_s / step)), center=True, min_periods=1).mean(),
                color=colour, lw=1.8, label=label)
    if measured_path is not None:
        measured = read_table(measured_path, MEASURED_SERIES_COLUMNS, "measured draft series")
        ax.plot(measured.time_s, measured.draft_n, color="black", lw=1.2,
                label="measured (user-supplied)")
    ax.set(xlabel="time (s)", ylabel="draft force (N)", title=title)
    ax.axhline(0, color="0.6", lw=0.6)
    ax.legend(fontsize=8)
    if note:
        ax.text(0.01, 0.98, note, transform=ax.transAxes, va="top", fontsize=8, color="0.3")
    write_figure(fig, out)


def render_pass_snapshot(snapshot_path, tool_stl, out, *, context: dict, bin_cfg: dict,
                         title: str) -> None:
    """Fig. 9: the bin and the tool mid-pass, particles coloured by their speed."""
    import pyvista as pv  # loads VTK: only the 3D pictures need it

    pv.OFF_SCREEN = True
    step, particles = middle_dump(snapshot_path, ("x", "y", "z", "vx", "vy", "vz", "radius"))
    cloud = pv.PolyData(particles[["x", "y", "z"]].to_numpy())
    cloud["radius"] = particles.radius.to_numpy()
    cloud["speed (m/s)"] = np.linalg.norm(particles[["vx", "vy", "vz"]].to_numpy(), axis=1)
    balls = cloud.glyph(geom=pv.Sphere(radius=1.0, theta_resolution=10, phi_resolution=10),
                        scale="radius", orient=False)
    tool = pv.read(str(tool_stl)).translate((context["speed"] * step * context["timestep"], 0, 0))
    plotter = pv.Plotter(off_screen=True, window_size=(1200, 700))
    plotter.add_mesh(balls, scalars="speed (m/s)", cmap="viridis", clim=(0, context["speed"]))
    plotter.add_mesh(tool, color="firebrick")
    plotter.add_mesh(pv.Box(bounds=(0, bin_cfg["length_m"], 0, bin_cfg["width_m"], 0,
                                    bin_cfg["height_m"])).outline(), color="black")
    plotter.add_text(title, font_size=10)
    plotter.view_vector((0.6, -1.0, 0.7))
    plotter.reset_camera()
    write_screenshot(plotter, out)


def plot_force_network(contacts_path, tool_stl, out, *, context: dict, centre_y: float,
                       half_width: float, title: str) -> None:
    """Fig. 10: contact forces mid-pass in the slice |y - centre| < half_width, side view.

    Each contact is a line between the two centres (x-z plane), its width and shade growing
    with the force; the tool's outline in the slice is drawn in red.
    """
    plt = pyplot()
    columns = [f"c_contact_forces[{i}]" for i in range(1, 10)]
    step, contacts = middle_dump(contacts_path, columns)
    p1 = contacts[columns[0:3]].to_numpy()
    p2 = contacts[columns[3:6]].to_numpy()
    force = np.linalg.norm(contacts[columns[6:9]].to_numpy(), axis=1)
    in_slice = np.abs(0.5 * (p1[:, 1] + p2[:, 1]) - centre_y) < half_width
    p1, p2, force = p1[in_slice], p2[in_slice], force[in_slice]
    order = np.argsort(force)
    scale = force.max() if force.size else 1.0
    fig, ax = plt.subplots(figsize=(11, 4.5))
    for i in order:
        share = force[i] / scale
        ax.plot([p1[i, 0], p2[i, 0]], [p1[i, 2], p2[i, 2]], color=plt.cm.inferno(0.9 - 0.8 * share),
                lw=0.3 + 3.0 * share)
    with np.errstate(over="ignore"):
        tool = meshio.read(tool_stl)
    shift = context["speed"] * step * context["timestep"]
    near = np.abs(tool.points[:, 1] - centre_y) < half_width
    ax.plot(tool.points[near, 0] + shift, tool.points[near, 2], ".", color="red", ms=2,
            label="tool")
    ax.set(xlabel="x along the bin (m)", ylabel="z (m)", aspect="equal",
           title=f"{title}; strongest contact {scale:.0f} N")
    ax.legend(fontsize=8, loc="upper left")
    write_figure(fig, out)


def _at(reference: dict) -> str:
    return "".join(f", {key} {value:g}" for key, value in reference.items())


def plot_draft_vs_rake(drafts_path, analytic_path, out, *, depth: float, reference: dict) -> None:
    """Fig. 13: DEM draft against rake angle for each speed at one depth (95 % intervals),
    with the analytical models for the target's and the bin soil's strength (the wedges have
    no speed term; Godwin's tine is drawn at the first row's speed); at the ``reference``
    value of every swept parameter."""
    plt = pyplot()
    import pandas as pd

    from analysis.study import reference_rows

    drafts = reference_rows(pd.read_csv(drafts_path), reference)
    analytic = reference_rows(pd.read_csv(analytic_path), reference)
    drafts = drafts[np.isclose(drafts.depth_m, depth)]
    analytic = analytic[np.isclose(analytic.depth_m, depth)].drop_duplicates("rake_deg").sort_values("rake_deg")
    fig, ax = plt.subplots(figsize=(11, 5))
    speeds = sorted(drafts.speed_m_s.unique())
    for speed, colour in zip(speeds, plt.cm.viridis(np.linspace(0, 0.85, max(1, len(speeds))))):
        rows = drafts[drafts.speed_m_s == speed].sort_values("rake_deg")
        ax.errorbar(rows.rake_deg, rows.draft_mean_n, yerr=rows.draft_ci95_n, color=colour,
                    marker="o", capsize=3, label=f"DEM {speed:g} m/s")
    for soil, colour, name in (("target", "k", "target soil"), ("bin_soil", "tab:red", "bin soil")):
        ax.plot(analytic.rake_deg, analytic[f"reece_{soil}_n"], "--", color=colour,
                label=f"Reece / McKyes wedge, {name}")
        ax.plot(analytic.rake_deg, analytic[f"mckyes_ali_{soil}_n"], ":", color=colour,
                label=f"McKyes-Ali (3D), {name}")
        if f"godwin_sweep_{soil}_n" in analytic:
            ax.plot(analytic.rake_deg, analytic[f"godwin_sweep_{soil}_n"], "-.", color=colour,
                    label=f"Godwin tine + wings, {name}")
    ax.set(xlabel="rake angle (deg)", ylabel="draft force (N)",
           title=f"Draft against rake angle at {depth:g} m depth{_at(reference)}")
    # eleven entries: inside the axes they covered the highest speed's curve (paper case)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    write_figure(fig, out)


def plot_draft_surface(drafts_path, fit_path, out, *, depth: float, reference: dict) -> None:
    """Fig. 14: draft over speed and rake at one depth: the quadratic fit as contours with
    the DEM conditions on it, or the conditions alone when they cannot fix a quadratic; at
    the ``reference`` value of every swept parameter."""
    plt = pyplot()
    import pandas as pd

    from analysis.study import evaluate_quadratic, reference_rows
    from dempipe.atomic import read_json

    drafts = reference_rows(pd.read_csv(drafts_path), reference)
    drafts = drafts[np.isclose(drafts.depth_m, depth)]
    fit = read_json(fit_path)
    fig, ax = plt.subplots(figsize=(8, 5.5))
    if fit["fitted"]:
        v = np.linspace(drafts.speed_m_s.min(), drafts.speed_m_s.max(), 60)
        beta = np.linspace(drafts.rake_deg.min(), drafts.rake_deg.max(), 60)
        vv, bb = np.meshgrid(v, beta)
        surface = ax.contourf(vv, bb, evaluate_quadratic(fit, vv, bb), levels=14, cmap="viridis")
        fig.colorbar(surface, ax=ax, label="fitted draft (N)")
        terms = " ".join(f"{c:+.4g}" + ("" if t == "1" else f" {t}")
                         for t, c in fit["coefficients"].items())
        ax.set_title(f"Draft at {depth:g} m{_at(reference)}: D = {terms}  "
                     f"(R² = {fit['r_squared']:.3f})", fontsize=8)
    else:
        ax.set_title(f"Draft at {depth:g} m{_at(reference)} (no quadratic fit: {fit['reason']})",
                     fontsize=8)
    points = ax.scatter(drafts.speed_m_s, drafts.rake_deg, c=drafts.draft_mean_n, cmap="viridis",
                        edgecolor="white", s=60, zorder=3)
    if not fit["fitted"]:
        fig.colorbar(points, ax=ax, label="DEM draft (N)")
    ax.set(xlabel="speed (m/s)", ylabel="rake angle (deg)")
    write_figure(fig, out)


def plot_draft_sweep(drafts_path, out, *, reference: dict, rake: float, speed: float) -> None:
    """Fig. 15: draft against each swept parameter (one panel each, 95 % intervals), one line
    per depth, at one rake angle and speed and the other swept parameters' reference values."""
    plt = pyplot()
    import pandas as pd

    from analysis.study import reference_rows

    drafts = pd.read_csv(drafts_path)
    drafts = drafts[np.isclose(drafts.rake_deg, rake) & np.isclose(drafts.speed_m_s, speed)]
    fig, axes = plt.subplots(1, len(reference), figsize=(5 * len(reference), 4.5), squeeze=False)
    for ax, key in zip(axes[0], reference):
        rows = reference_rows(drafts, {k: v for k, v in reference.items() if k != key})
        # the spheres' size reads as how many span the tool
        x = "spheres_per_tool_width" if key == "radius_scale" else key
        for depth, by_depth in rows.groupby("depth_m"):
            by_depth = by_depth.sort_values(x)
            ax.errorbar(by_depth[x], by_depth.draft_mean_n, yerr=by_depth.draft_ci95_n,
                        marker="o", capsize=3, label=f"{depth:g} m deep")
        ax.set(xlabel="mean sphere diameters across the tool" if x != key else key,
               ylabel="draft force (N)", title=f"rake {rake:g} deg, {speed:g} m/s")
        ax.legend(fontsize=8)
    write_figure(fig, out)
