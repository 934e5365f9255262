"""Matplotlib helpers: off-screen figures with labelled, shared time axes."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def figure(rows: int, title: str, width: float = 9.0, row_height: float = 2.6):
    """A figure with ``rows`` stacked axes sharing x; returns (fig, list of axes)."""
    fig, axes = plt.subplots(rows, 1, figsize=(width, 1.0 + row_height * rows), sharex=True,
                             squeeze=False)
    fig.suptitle(title, fontsize=10)
    axes = list(axes[:, 0])
    for ax in axes:
        ax.grid(True, alpha=0.3)
    return fig, axes


def mark_times(ax, times, label: str) -> None:
    for i, t in enumerate(times):
        ax.axvline(t, color="r", ls=":", lw=1, label=label if i == 0 else None)


def save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)
