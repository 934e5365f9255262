"""Campaign files: the YAML schema (loaded strictly with Drake's ``yaml_load_typed``).

A campaign file ``campaigns/<name>.yaml``::

    description: "one line"
    base: short-period                 # the scenario every sample starts from
    set: [duration_s=200]              # fixed overrides (the CLI's --set form), every sample
    controllers:                       # compared over the same draws (default: one, 'base')
      - {name: abnc}                               # the base scenario as it is
      - {name: ndi, scenario: short-period-ndi}    # another scenario of the same family
      - {name: integral, set: [config.integral_gain=0.5]}
    vary:                              # grid entries (values / choices) make a full product;
      - name: failure_time_s           #   distribution entries are drawn num_samples times
        keys: [config.failures[0].time_s, duration_s]
        offset: [0.0, 100.0]           # key_i = scale_i * value + offset_i (numbers only)
        values: [100, 200, 300, 400]
      - {name: mode, keys: [config.failures[0].mode], choices: [hardover, stuck]}
      - {name: wind_seed, keys: [config.wind.seed], distribution: !UniformDiscrete {values: [1, 2, 3]}}
      - {name: tau_s, keys: [config.actuator.tau_s], distribution: !Uniform {min: 0.03, max: 0.08}}
    num_samples: 1                     # draws per grid point (Monte Carlo)
    random_seed: 0                     # the campaign seed; sample seeds derive from it
    seed_samples: true                 # set each draw's scenario ``seed`` (same for every controller)
    metrics: [alpha_nrmse_post_failure]          # summarised, plotted (ECDFs)
    success: {metric: "", max: .inf}   # success = status ok (and metric <= max when a metric is named)
    envelope:                          # failure-envelope maps over two varied names
      - {x: failure_time_s, y: position_deg, metric: success, by: mode}   # a row per mode

Distributions are Drake's stochastic schema (``pydrake.common.schema``): ``!Uniform
{min, max}``, ``!Gaussian {mean, stddev}``, ``!UniformDiscrete {values}``,
``!Deterministic {value}``.
"""
import difflib
import math
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from pydrake.common.schema import Deterministic, Gaussian, Uniform, UniformDiscrete
from pydrake.common.yaml import yaml_load_typed

from neuroadapt.params import check_finite, check_int, fmt, validate
from neuroadapt.scenarios.loading import ScenarioError, find_yaml, read_yaml

CAMPAIGN_DIR = Path(__file__).resolve().parent

Distribution = typing.Union[Uniform, Gaussian, UniformDiscrete, Deterministic]


#: varied names that would collide with a column of the results table
RESERVED_NAMES = ("sample", "draw", "controller", "seed", "status", "reason", "success")


def _unknown_name(field_: str, name: str, known: list[str]) -> None:
    hint = difflib.get_close_matches(name, known, n=1)
    raise ValueError(f"{field_}: unknown varied name {name!r}"
                     + (f" (did you mean {hint[0]!r}?)" if hint else "")
                     + f"; varied: {', '.join(known) or 'nothing'}")


@dataclass
class Controller:
    """One named override set compared over the campaign's draws."""

    name: str = ""
    scenario: str = ""                    # default: the campaign's base
    set: list[str] = field(default_factory=list)

    def check(self) -> None:
        if not self.name:
            raise ValueError("name: missing (the controller's name in the results table)")


@dataclass
class Varied:
    """One varied quantity: a grid (``values`` or ``choices``) or a ``distribution``."""

    name: str = ""                        # column name (default: the first key)
    keys: list[str] = field(default_factory=list)
    scale: list[float] = field(default_factory=list)     # per key (default 1)
    offset: list[float] = field(default_factory=list)    # per key (default 0)
    values: list[float] = field(default_factory=list)    # numeric grid
    choices: list[str] = field(default_factory=list)     # grid of YAML texts: stuck, "[0.6, 0.3]"
    distribution: Optional[Distribution] = None

    @property
    def is_grid(self) -> bool:
        return bool(self.values or self.choices)

    def check(self) -> None:
        if not self.keys:
            raise ValueError("keys: missing (the scenario keys this entry sets, as in --set)")
        if self.name in RESERVED_NAMES:
            raise ValueError(f"name: {self.name!r} is a column of the results table; choose another")
        kinds = [k for k, on in (("values", bool(self.values)), ("choices", bool(self.choices)),
                                 ("distribution", self.distribution is not None)) if on]
        if len(kinds) != 1:
            raise ValueError(f"{kinds[-1] if kinds else 'values'}: needs exactly one of values, "
                             f"choices, distribution" + (f" (got {', '.join(kinds)})" if kinds else ""))
        for key in ("scale", "offset"):
            lst = getattr(self, key)
            if lst and len(lst) != len(self.keys):
                raise ValueError(f"{key}: must have one number per key ({len(self.keys)}), got {len(lst)}")
            if lst and self.choices:
                raise ValueError(f"{key}: applies to numbers (values or a distribution), not to choices")
            check_finite(key, lst)
        check_finite("values", self.values)
        if self.distribution is not None:
            _distribution_check(self.distribution, "distribution")


@dataclass
class Envelope:
    """A failure-envelope map: ``metric`` (``success`` or a metric column) over x and y."""

    x: str = ""
    y: str = ""
    metric: str = "success"
    by: str = ""          # optional third varied name (grid): one row of panels per level

    def check(self) -> None:
        if self.x and self.x == self.y:
            raise ValueError(f"y: must differ from x ({self.x!r}): a map needs two varied names")
        if self.by and self.by in (self.x, self.y):
            raise ValueError(f"by: must differ from x and y (got {self.by!r})")


@dataclass
class Success:
    """A sample succeeds when its status is ok and, if ``metric`` is named, metric <= max."""

    metric: str = ""
    max: float = math.inf


@dataclass
class CampaignSpec:
    """A campaign file.  ``check()`` holds the rules between fields; each entry's own
    class checks itself, and the generic checks (no NaN) run in ``neuroadapt.params.validate``
    as for a scenario.  The names of metrics are checked against the scenarios' metric
    keys when the samples are checked (``expand.check_metric_names``)."""

    description: str = ""
    base: str = ""
    set: list[str] = field(default_factory=list)
    controllers: list[Controller] = field(default_factory=list)
    vary: list[Varied] = field(default_factory=list)
    num_samples: int = 1
    random_seed: int = 0
    seed_samples: bool = True
    metrics: list[str] = field(default_factory=list)
    success: Success = field(default_factory=Success)
    envelope: list[Envelope] = field(default_factory=list)

    def check(self) -> None:
        if not self.base:
            raise ValueError("base: missing (the scenario every sample starts from)")
        check_int("num_samples", self.num_samples, lo=1)
        check_int("random_seed", self.random_seed, lo=0)
        names: set = set()
        for i, c in enumerate(self.controllers):
            if c.name in names:
                raise ValueError(f"controllers[{i}].name: duplicate controller {c.name!r}")
            names.add(c.name)
        varied: list = []
        for i, v in enumerate(self.vary):
            if v.name in varied:
                raise ValueError(f"vary[{i}].name: duplicate varied name {v.name!r}")
            varied.append(v.name)
        for i, e in enumerate(self.envelope):
            for ax in ("x", "y") + (("by",) if e.by else ()):
                if getattr(e, ax) not in varied:
                    _unknown_name(f"envelope[{i}].{ax}", getattr(e, ax), varied)
            if e.by and not next(v for v in self.vary if v.name == e.by).is_grid:
                raise ValueError(f"envelope[{i}].by: {e.by!r} is drawn from a distribution; by "
                                 f"needs a grid entry (values or choices)")


@dataclass
class Campaign:
    name: str
    path: Path
    spec: CampaignSpec


def list_campaigns() -> list[tuple[str, str]]:
    rows = []
    for p in sorted(CAMPAIGN_DIR.glob("*.yaml")):
        raw = read_yaml(p)
        rows.append((p.stem, str(raw.get("description", ""))))
    return rows


def campaign_path(name_or_path: str) -> Path:
    names = [q.stem for q in sorted(CAMPAIGN_DIR.glob("*.yaml"))]
    return find_yaml(name_or_path, CAMPAIGN_DIR, "campaign", f"shipped: {', '.join(names)}")


def _distribution_check(d, where: str) -> None:
    def bad(rule, got):
        raise ValueError(f"{where}: must be {rule} (got {got})")

    if isinstance(d, Uniform):
        if not (math.isfinite(d.min) and math.isfinite(d.max)):
            bad("finite min and max", f"min {fmt(d.min)}, max {fmt(d.max)}")
        if d.min > d.max:
            bad("!Uniform with min <= max", f"min {fmt(d.min)}, max {fmt(d.max)}")
    elif isinstance(d, Gaussian):
        if not math.isfinite(d.mean):
            bad("a finite mean", fmt(d.mean))
        if not (math.isfinite(d.stddev) and d.stddev >= 0):
            bad("!Gaussian with stddev >= 0", fmt(d.stddev))
    elif isinstance(d, UniformDiscrete):
        if not d.values:
            bad("!UniformDiscrete with at least one value", "values: []")
        if not all(math.isfinite(v) for v in d.values):
            bad("finite values", fmt(list(d.values)))
    elif isinstance(d, Deterministic):
        if not math.isfinite(d.value):
            bad("a finite value", fmt(d.value))


def check_spec(spec: CampaignSpec) -> None:
    """Every rule of the campaign file, with the YAML path (``vary[1].scale: ...``): the
    classes' ``check()`` and the generic checks, through ``neuroadapt.params.validate``."""
    for v in spec.vary:
        v.name = v.name or (v.keys[0] if v.keys else "")
    try:
        validate(spec)
    except ValueError as exc:
        raise ScenarioError(str(exc)) from None


def load_campaign(name_or_path: str) -> Campaign:
    """Read and check a campaign file; errors are ScenarioError naming the file and the
    field (``tiny.yaml: vary[0].keys: missing ...``)."""
    path = campaign_path(name_or_path)
    try:
        return _load(path)
    except ScenarioError as exc:
        msg = str(exc)
        if msg.startswith(f"{path.name}:"):
            raise
        raise ScenarioError(f"{path.name}: {msg}") from None


def _load(path: Path) -> Campaign:
    from neuroadapt.scenarios.loading import check_raw, read_text, shown_path, yaml_mapping

    text = read_text(path)            # read once: what is checked is what is loaded
    raw = yaml_mapping(text, shown_path(path.name))

    # the distribution fields are pydrake classes: check the rest, leave tags to Drake
    plain = {k: v for k, v in raw.items() if k != "vary"}
    check_raw(plain, CampaignSpec, "")
    vary = raw.get("vary", [])
    if not isinstance(vary, list):
        raise ScenarioError(f"vary: expected a list of varied entries, got {vary!r}")
    for i, v in enumerate(vary):
        if not isinstance(v, dict):
            raise ScenarioError(f"vary[{i}]: expected a mapping (name, keys, values | choices | "
                                f"distribution), got {v!r}")
        check_raw({k: x for k, x in v.items() if k != "distribution"}, Varied, f"vary[{i}]")
        d = v.get("distribution")
        if d is not None:
            tag = d.get("_tag") if isinstance(d, dict) else None
            tags = ("!Uniform", "!Gaussian", "!UniformDiscrete", "!Deterministic")
            if tag not in tags:
                hint = difflib.get_close_matches(str(tag), tags, n=1)
                raise ScenarioError(f"vary[{i}].distribution: expected one of {', '.join(tags)}, got "
                                    + (f"tag {tag}" if tag else repr(d))
                                    + (f" (did you mean {hint[0]}?)" if hint and tag else ""))
    try:
        spec = yaml_load_typed(schema=CampaignSpec, data=text)
    except RuntimeError as exc:
        raise ScenarioError(f"{path.name}: {str(exc).splitlines()[0]}") from None
    check_spec(spec)
    return Campaign(path.stem, path, spec)
