"""The figures' layout: what a reader needs to see is not hidden. Synthetic tables."""

from __future__ import annotations

import numpy as np
import pandas as pd

import analysis.figures as figures


def test_fig13_legend_covers_no_curve(tmp_path, monkeypatch):
    # synthetic, shaped like the paper case: 6 rakes x 5 speeds at 20 cm, DEM drafts of 4.3-5.6
    # kN rising with both, the wedges below them and Godwin's model about twice above
    rakes, speeds = [5, 10, 15, 20, 25, 30], [2.0, 2.5, 3.0, 3.5, 4.0]
    drafts = pd.DataFrame([{"rake_deg": b, "speed_m_s": v, "depth_m": 0.2,
                            "draft_mean_n": 4300 + 12 * b + 460 * (v - 2), "draft_ci95_n": 150}
                           for b in rakes for v in speeds])
    models = {"reece": 1900, "mckyes_ali": 2200, "godwin_sweep": 9000}
    analytic = pd.DataFrame([{"rake_deg": b, "speed_m_s": 2.0, "depth_m": 0.2,
                              **{f"{model}_{soil}_n": level * (1 + 0.01 * b) * (1.1 if soil == "bin_soil" else 1)
                                 for model, level in models.items() for soil in ("target", "bin_soil")}}
                             for b in rakes])
    drafts.to_csv(tmp_path / "drafts.csv", index=False)
    analytic.to_csv(tmp_path / "analytic.csv", index=False)
    drawn = {}
    monkeypatch.setattr(figures, "write_figure", lambda fig, out: drawn.setdefault("fig", fig))
    figures.plot_draft_vs_rake(tmp_path / "drafts.csv", tmp_path / "analytic.csv", tmp_path / "f.png",
                               depth=0.2, reference={})
    fig = drawn["fig"]
    fig.canvas.draw()
    ax = fig.axes[0]
    legend = ax.get_legend().get_window_extent()
    covered = []
    for line in ax.get_lines():
        x, y = (np.asarray(v, float) for v in line.get_data())
        if len(x) < 2:
            continue
        # every line sampled along its length, the models' lines as well as the DEM's
        along = np.linspace(0, len(x) - 1, 40 * len(x))
        xy = np.column_stack([np.interp(along, np.arange(len(x)), x), np.interp(along, np.arange(len(y)), y)])
        pixels = ax.transData.transform(xy)
        hit = ((pixels[:, 0] >= legend.x0) & (pixels[:, 0] <= legend.x1)
               & (pixels[:, 1] >= legend.y0) & (pixels[:, 1] <= legend.y1))
        if hit.any():
            covered.append(line.get_label())
    assert not covered, f"the legend covers {covered}"
