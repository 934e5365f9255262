"""The claims files ``claims/NNN.yaml``: one per paper, plain data, no results.

A claims file names the paper, the runs (scenarios by name) and campaigns the gallery
makes for it, the figures to show, and each claim of the paper in one line::

    paper: "000"
    title: "ABNC: adaptive backstepping with growing RBF networks"
    source: "Pashilkar, Sundararajan, Saratchandran, JGCD 2007"
    docs: [abnc.md]                     # docs/ pages (copied into the page's assets)
    families: [short_period_abnc]       # ablation campaigns on these families belong here
    runs:
      - {name: short-period}            # a shipped scenario, run as it is
      - {name: landing-calm, quick: false}        # not run by --quick
      - {name: crane, quick_set: [duration_s=12]}  # the --quick short form (stated on the page)
    campaigns:
      - {name: short-period-envelope, quick_samples: 6}   # 0: not run by --quick
      - {name: landing-wind-envelope, samples: 252}   # the full gallery: the first 252 samples
    claims:
      - where: "Fig. 3, 100-300 s"
        claim: "alpha tracks the pulse commands before the failure"
        paper: "tracks (no number printed)"          # the paper's number or statement
        ours: "short-period:alpha_nrmse_pre_failure"  # a number reference (verdict.py)
        baseline: "short-period-ndi:alpha_nrmse_pre_failure"
        values: {post: "short-period:alpha_nrmse_post_failure"}   # more names for the rule
        rule: {reproduced: "ours <= 0.3", partly: "ours <= 0.5"}  # else: not reproduced
        why: {reproduced: "...{ours}...", partly: "...", not_reproduced: "..."}
        docs: abnc.md
    figures:
      - !Overlay {title: ..., runs: [short-period, short-period-ndi], y: {logger: aircraft, signal: alpha}}
      - !Images {title: ..., runs: [short-period, short-period-ndi], file: fig3a_alpha_elevators.png}
    diagrams: [short-period]            # runs whose block diagram the section shows
    replays: [crane, crane-baseline]    # runs whose replay.html the section links

The thresholds in a rule are the reading of the paper's claim (stated in the why
line); the numbers themselves always come from the runs.
"""
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from pydrake.common.yaml import yaml_load_typed

from neuroadapt.scenarios.loading import ScenarioError, check_raw, read_yaml

CLAIMS_DIR = Path(__file__).resolve().parent / "claims"


@dataclass
class Run:
    """One scenario the gallery runs (with all its artifacts)."""

    name: str = ""                         # a shipped scenario name
    set: list[str] = field(default_factory=list)        # overrides (full and quick)
    quick: bool = True                     # run it in the --quick gallery
    quick_set: list[str] = field(default_factory=list)  # extra overrides in the quick form


@dataclass
class CampaignRef:
    """A shipped campaign the gallery runs (and shows: envelope maps, ECDFs)."""

    name: str = ""
    samples: int = 0                       # first N samples in the full gallery; 0: all
    quick_samples: int = 0                 # first N samples in --quick; 0: not run by --quick


@dataclass
class Rule:
    reproduced: str = ""                   # expressions over ours, baseline, paper and values
    partly: str = ""


@dataclass
class Why:
    reproduced: str = ""                   # one line each; {name} is replaced by the value
    partly: str = ""
    not_reproduced: str = ""


@dataclass
class Claim:
    where: str = ""                        # figure or section of the paper
    claim: str = ""
    paper: str = ""                        # the paper's number or statement, as printed
    ours: str = ""                         # number reference (verdict.py)
    baseline: str = ""                     # number reference of the baseline ("" if none)
    values: dict[str, str] = field(default_factory=dict)
    unit: str = ""
    rule: Rule = field(default_factory=Rule)
    why: Why = field(default_factory=Why)
    docs: str = ""                         # docs/ page (and #anchor) that explains it


@dataclass
class Signal:
    logger: str = ""
    signal: str = ""                       # label prefix (data.column)
    minus: str = ""                        # optional: subtract this signal (an error)
    minus_logger: str = ""                 # its logger (default: the same)
    scale: float = 1.0                     # e.g. 57.29578 for rad -> deg
    abs: bool = False


@dataclass
class Overlay:
    """One axes, the same signal of several runs drawn over each other."""

    title: str = ""
    runs: list[str] = field(default_factory=list)
    y: Signal = field(default_factory=Signal)
    x: Optional[Signal] = None             # default: time
    reference: Optional[Signal] = None     # drawn dashed from the first run (the command)
    ylabel: str = ""
    xlabel: str = ""
    xlim: list[float] = field(default_factory=list)
    ylim: list[float] = field(default_factory=list)
    logy: bool = False
    equal: bool = False
    note: str = ""                         # one line under the figure


@dataclass
class Images:
    """A PNG of each run (the same file name), side by side."""

    title: str = ""
    runs: list[str] = field(default_factory=list)
    file: str = ""
    note: str = ""


Figure = typing.Union[Overlay, Images]


@dataclass
class Paper:
    paper: str = ""
    title: str = ""
    source: str = ""
    summary: str = ""
    docs: list[str] = field(default_factory=list)
    families: list[str] = field(default_factory=list)
    runs: list[Run] = field(default_factory=list)
    campaigns: list[CampaignRef] = field(default_factory=list)
    claims: list[Claim] = field(default_factory=list)
    figures: list[Figure] = field(default_factory=list)
    diagrams: list[str] = field(default_factory=list)
    replays: list[str] = field(default_factory=list)


def _check(paper: Paper, where: str) -> None:
    names = [r.name for r in paper.runs]
    if len(set(names)) != len(names):
        raise ScenarioError(f"{where}: runs: a scenario is listed twice")
    for i, c in enumerate(paper.claims):
        if not (c.where and c.claim and c.ours):
            raise ScenarioError(f"{where}: claims[{i}]: needs where, claim and ours")
        if not c.rule.reproduced:
            raise ScenarioError(f"{where}: claims[{i}].rule.reproduced: missing")
    for i, f in enumerate(paper.figures):
        for r in f.runs:
            if r not in names:
                raise ScenarioError(f"{where}: figures[{i}].runs: {r!r} is not in runs")
    for key in ("diagrams", "replays"):
        for r in getattr(paper, key):
            if r not in names:
                raise ScenarioError(f"{where}: {key}: {r!r} is not in runs")


def load_paper(path: Path) -> Paper:
    raw = read_yaml(path)
    plain = {k: v for k, v in raw.items() if k != "figures"}
    check_raw(plain, Paper, "")
    try:
        paper = yaml_load_typed(schema=Paper, data=Path(path).read_text())
    except RuntimeError as exc:
        raise ScenarioError(f"{Path(path).name}: {str(exc).splitlines()[0]}") from None
    _check(paper, Path(path).name)
    return paper


def load_all(folder: Path = CLAIMS_DIR) -> list[Paper]:
    """Every claims file, in paper order."""
    return [load_paper(p) for p in sorted(Path(folder).glob("*.yaml"))]
