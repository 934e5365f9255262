"""Matplotlib helpers: off-screen figures with labelled, shared time axes.

``figure`` / ``save`` for hand-made figures; ``finish`` marks a run's events
("left elevator hardover -10 deg"), its divergence point and puts the legends
beside the data; ``time_history`` draws a whole figure from a panel spec.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

EVENT_COLOR = "tab:red"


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
        ax.axvline(t, color=EVENT_COLOR, ls=":", lw=1, label=label if i == 0 else None)


def mark_events(ax, events, label_first_axis: bool = True) -> None:
    """A dotted line per event, labelled with what happened."""
    for e in events:
        ax.axvline(e.time_s, color=EVENT_COLOR, ls=":", lw=1.2,
                   label=f"{e.label} ({e.time_s:g} s)" if label_first_axis else None)


def finish(fig, axes, data, legend: bool = True) -> None:
    """Events, divergence point and outside legends on a run's time-history figure."""
    for i, ax in enumerate(axes):
        mark_events(ax, [e for e in data.events if e.time_s <= data.sim_time_s])
        if data.status == "diverged":
            ax.axvline(data.sim_time_s, color="k", lw=1.5, ls="--",
                       label="diverged" if i == 0 else None)
        if legend and ax.get_legend_handles_labels()[0]:
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    if data.status != "ok":
        title = fig._suptitle.get_text() if fig._suptitle is not None else data.scenario
        fig.suptitle(f"{title}  -  {data.status.upper()} at t = {data.sim_time_s:.2f} s",
                     fontsize=10, color="darkred")


def save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return Path(path)


@dataclass
class Curve:
    """One curve of a panel: ``logger`` column ``signal`` (label prefix), scaled."""

    logger: str
    signal: str
    label: str
    scale: float = 1.0
    style: str = "-"


@dataclass
class Panel:
    ylabel: str
    curves: list[Curve] = field(default_factory=list)
    hlines: Sequence[float] = ()
    extra: Optional[Callable] = None     # f(ax, data) for anything else


def time_history(data, panels: list[Panel], title: str, path: Path) -> Path:
    """Stacked time histories from a panel spec, with events, legends and status."""
    fig, axes = figure(len(panels), title)
    for ax, panel in zip(axes, panels):
        for c in panel.curves:
            if data.values.get(c.logger) is None or data.values[c.logger].size == 0:
                continue
            ax.plot(data.times[c.logger], c.scale * data.column(c.logger, c.signal), c.style,
                    lw=1, label=c.label)
        for y in panel.hlines:
            ax.axhline(y, color="0.4", lw=0.8, ls="--")
        if panel.extra is not None:
            panel.extra(ax, data)
        ax.set_ylabel(panel.ylabel)
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    return save(fig, path)


def legend_outside(ax, **kw) -> None:
    """The axis legend to the right of the data, where it hides nothing."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False, **kw)
