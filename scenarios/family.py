"""What a scenario family (one closed-loop diagram) gives the runner.

A family module ``scenarios/<family>.py`` defines ``FAMILY = Family(...)`` and is
listed in ``scenarios/families.py``.  A scenario YAML names its family in the
``diagram:`` key; the YAML's ``config:`` mapping is loaded (strictly) into
``Family.config_type``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

import numpy as np

from neuroadapt.diagrams.closed_loop import ClosedLoop


@dataclass
class RunData:
    """Logged time series of one run, whatever its status.

    ``times[name]`` and ``values[name]`` come from logger ``name``;
    ``values[name]`` has shape (n_samples, n_signals) (time along axis 0),
    columns labelled by ``signals[name]``.
    """

    scenario: str
    times: dict[str, np.ndarray]
    values: dict[str, np.ndarray]
    signals: dict[str, list[str]]
    sim_time_s: float
    status: str = "ok"          # "ok" or "diverged"
    reason: Optional[str] = None
    # family-specific snapshots; extras["console"] (text) is printed by `neuroadapt run`
    extras: dict[str, Any] = field(default_factory=dict)

    def column(self, logger: str, label_prefix: str) -> np.ndarray:
        """One column by the start of its label (``"alpha"`` matches ``"alpha [rad]"``)."""
        labels = self.signals[logger]
        for i, lab in enumerate(labels):
            if lab == label_prefix or lab.split(" [")[0] == label_prefix:
                return self.values[logger][:, i]
        raise KeyError(f"{logger}: no signal {label_prefix!r}; have {labels}")


@dataclass
class Family:
    """A closed-loop diagram and how its runs are judged and drawn.

    config_type : dataclass type of the YAML ``config:`` mapping (mutable dataclass;
        yaml_load_typed cannot fill frozen ones).
    build : config -> ClosedLoop.
    metrics : (RunData, config) -> dict of extra metrics.json keys (JSON types only).
    plots : (RunData, config, out_dir) -> list of written PNG paths.
    after_run : optional (ClosedLoop, diagram_context, RunData, config) -> None, run
        after the simulation (also after a divergence) to put snapshots in RunData.extras.
    """

    config_type: type
    build: Callable[[Any], ClosedLoop]
    metrics: Callable[[RunData, Any], dict]
    plots: Callable[[RunData, Any, Path], list]
    after_run: Optional[Callable[[ClosedLoop, Any, RunData, Any], None]] = None
    description: str = ""
