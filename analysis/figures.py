"""Pass figures (the paper's Figs. 11 and 12), drawn from the force files on disk."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

from analysis.draft import read_force_series  # noqa: E402
from dempipe.atomic import write_with  # noqa: E402


def _smooth(values: np.ndarray, window: int) -> np.ndarray:
    """Centred moving average over ``window`` samples (edges shortened)."""
    if window <= 1 or values.size < window:
        return values
    kernel = np.ones(window) / window
    return np.convolve(values, kernel, mode="same") / np.convolve(np.ones_like(values), kernel, mode="same")


def plot_draft_series(series_paths: dict[str, str], out, *, title: str, smooth_s: float = 0.02,
                      note: str = "") -> None:
    """Draft against time for each labelled pass: raw samples faint, moving average bold."""
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for (label, path), colour in zip(series_paths.items(), plt.cm.viridis(
            np.linspace(0, 0.85, max(1, len(series_paths))))):
        series = read_force_series(path)
        step = float(np.median(np.diff(series.time_s))) if len(series) > 1 else 1.0
        ax.plot(series.time_s, series.draft_n, color=colour, alpha=0.2, lw=0.6)
        ax.plot(series.time_s, _smooth(series.draft_n.to_numpy(), round(smooth_s / step)),
                color=colour, lw=1.8, label=label)
    ax.set(xlabel="time (s)", ylabel="draft force (N)", title=title)
    ax.axhline(0, color="0.6", lw=0.6)
    ax.legend(fontsize=8)
    if note:
        ax.text(0.01, 0.98, note, transform=ax.transAxes, va="top", fontsize=8, color="0.3")
    write_with(out, lambda tmp: fig.savefig(tmp, dpi=130, bbox_inches="tight", format="png"))
    plt.close(fig)
