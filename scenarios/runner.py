"""``run``: load a scenario, check its output folder, simulate, judge and write.

The pieces, one concept per module: ``loading`` (scenario files, schema, overrides),
``simulation`` (the pure ``simulate``), ``artifacts`` (what lands on disk).
"""
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Sequence

from neuroadapt.scenarios import artifacts, simulation
from neuroadapt.scenarios.folder_lock import FolderLock
from neuroadapt.scenarios.family import RunData
from neuroadapt.scenarios.loading import (SCENARIO_DIR, Scenario, ScenarioError,  # noqa: F401
                                          list_scenarios, load_scenario)
from neuroadapt.params import fmt


@dataclass
class RunResult:
    scenario: Scenario
    data: RunData
    metrics: dict
    out_dir: Optional[Path]
    analysis: Optional[str] = None
    files: list = field(default_factory=list)
    warnings: list = field(default_factory=list)


def event_warnings(scenario: Scenario, closed_loop) -> list[str]:
    """Events the run will not reach (a failure after the end of the run)."""
    T = scenario.spec.duration_s
    return [f"{e.label} at t = {fmt(e.time_s)} s is after the end of the run "
            f"(duration_s = {fmt(T)} s): it will not happen"
            for e in closed_loop.events if e.time_s > T]


def run(name_or_path: str, overrides: Sequence[str] = (), out_dir=None,
        progress: Optional[simulation.Progress] = None, with_analysis: bool = True) -> RunResult:
    """Load, simulate, compute metrics and (if ``out_dir``) write every artifact.

    The output folder is checked before the simulation starts, and locked while the
    run writes it (``folder_lock``: a second writer of the same folder is refused).
    """
    scenario = load_scenario(name_or_path, overrides)
    out = artifacts.prepare_out_dir(out_dir, scenario.name) if out_dir is not None else None
    lock = FolderLock(out, f"run {scenario.name}").acquire() if out is not None else None
    try:
        return _run(scenario, out, progress, with_analysis)
    finally:
        if lock is not None:
            lock.release()


def _run(scenario: Scenario, out: Optional[Path], progress, with_analysis: bool) -> RunResult:
    closed_loop = simulation.build(scenario)
    notes = event_warnings(scenario, closed_loop)
    if len(notes) == 1:
        warnings.warn(notes[0], stacklevel=3)
    elif notes:                      # one line for all of them
        late = [e for e in closed_loop.events if e.time_s > scenario.spec.duration_s]
        warnings.warn(f"{len(late)} events are after the end of the run (duration_s = "
                      f"{fmt(scenario.spec.duration_s)} s): they will not happen: "
                      + "; ".join(f"{e.label} at t = {fmt(e.time_s)} s" for e in late), stacklevel=3)
    data = simulation.run_loop(scenario, closed_loop, progress)
    metrics = artifacts.run_metrics(scenario, data)
    analysis = (scenario.family.analysis(scenario.config)
                if with_analysis and scenario.family.analysis is not None else None)
    result = RunResult(scenario, data, metrics, out, analysis, warnings=notes)
    if out is not None:
        result.files = artifacts.write_all(scenario, closed_loop, data, metrics, out, analysis)
    return result
