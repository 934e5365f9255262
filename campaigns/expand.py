"""From a campaign to its samples: grid product x Monte Carlo draws x controllers.

Draws.  The grid entries (``values`` / ``choices``) make a full product, in the
order of ``vary`` (the last entry varies fastest); each grid point is drawn
``num_samples`` times.  Draw ``d`` = grid_index * num_samples + mc_index.

Seeds.  Every random number of draw ``d`` comes from numpy's ``SeedSequence``
of (random_seed, d, ...): the value of distribution entry ``j`` is drawn with a
Drake ``RandomGenerator`` seeded by ``SeedSequence([random_seed, d, j + 1])``, and
the scenario's own ``seed`` (turbulence, initial weights) is
``SeedSequence([random_seed, d, 0])``.  So a draw does not depend on the number
of draws, on the worker that runs it, or on the other entries of ``vary``; every
controller sees the same draw.

Samples.  A sample = (draw, controller); sample index = d * n_controllers + c, so
``--samples N`` takes the first draws for all controllers.  Its overrides, in
order: the campaign's ``set``, the controller's ``set``, the varied keys, the seed.
"""
import difflib
import hashlib
import itertools
import json
import math
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np
from pydrake.common import RandomGenerator

from neuroadapt.campaigns.spec import Campaign, Controller, Varied
from neuroadapt.scenarios.loading import ScenarioError, load_scenario


@dataclass
class Sample:
    """One run of a campaign; plain data, sent to worker processes."""

    index: int
    draw: int
    controller: str
    scenario: str
    overrides: list[str]
    drawn: dict                 # varied name -> value (number or choice text)
    seed: Optional[int] = None  # the scenario seed set by the campaign (None: the scenario's)
    key: str = field(default="")

    def __post_init__(self):
        if not self.key:
            text = json.dumps([self.scenario, self.overrides], sort_keys=True)
            self.key = hashlib.sha1(text.encode()).hexdigest()[:16]

    def to_dict(self) -> dict:
        return {"index": self.index, "draw": self.draw, "controller": self.controller,
                "scenario": self.scenario, "overrides": list(self.overrides),
                "drawn": dict(self.drawn), "seed": self.seed, "key": self.key}


def derived_seed(*entropy: int) -> int:
    """A 32-bit seed from integers (numpy SeedSequence: stable across platforms)."""
    return int(np.random.SeedSequence([int(e) for e in entropy]).generate_state(1)[0])


def number_text(x: float) -> str:
    """A number as override text: integral values without a decimal point (int keys)."""
    x = float(x)
    if math.isfinite(x) and x == int(x) and abs(x) < 2 ** 53:
        return str(int(x))
    return repr(x)


def _assignments(v: Varied, value) -> list[str]:
    if isinstance(value, str):
        return [f"{k}={value}" for k in v.keys]
    out = []
    for i, k in enumerate(v.keys):
        s = v.scale[i] if v.scale else 1.0
        o = v.offset[i] if v.offset else 0.0
        out.append(f"{k}={number_text(s * float(value) + o)}")
    return out


def controllers(campaign: Campaign) -> list[Controller]:
    spec = campaign.spec
    return spec.controllers or [Controller(name="base")]


def draws(campaign: Campaign) -> list[dict]:
    """Every draw: {varied name: value}, in draw order."""
    spec = campaign.spec
    grid = [v for v in spec.vary if v.is_grid]
    levels = [list(v.values) if v.values else list(v.choices) for v in grid]
    out = []
    d = 0
    for point in itertools.product(*levels):
        for _ in range(spec.num_samples):
            drawn = {}
            gi = iter(point)
            for j, v in enumerate(spec.vary):
                if v.is_grid:
                    drawn[v.name] = next(gi)
                else:
                    gen = RandomGenerator(derived_seed(spec.random_seed, d, j + 1))
                    drawn[v.name] = float(v.distribution.Sample(gen))
            out.append(drawn)
            d += 1
    return out


def expand(campaign: Campaign, limit: Optional[int] = None) -> list[Sample]:
    """The campaign's samples (the first ``limit`` of them if given)."""
    spec = campaign.spec
    ctrls = controllers(campaign)
    samples = []
    for d, drawn in enumerate(draws(campaign)):
        seed = derived_seed(spec.random_seed, d, 0) if spec.seed_samples else None
        for c, ctrl in enumerate(ctrls):
            ov = list(spec.set) + list(ctrl.set)
            for v in spec.vary:
                ov += _assignments(v, drawn[v.name])
            if seed is not None:
                ov.append(f"seed={seed}")
            samples.append(Sample(index=d * len(ctrls) + c, draw=d, controller=ctrl.name,
                                  scenario=ctrl.scenario or spec.base, overrides=ov,
                                  drawn=dict(drawn), seed=seed))
            if limit is not None and len(samples) >= limit:
                return samples
    return samples


def _where(campaign: Campaign, sample: Sample, override: str) -> str:
    """The campaign field an override came from, for error messages."""
    spec = campaign.spec
    key = override.split("=", 1)[0]
    for i, v in enumerate(spec.vary):
        for k, kk in enumerate(v.keys):
            if kk == key:
                return f"vary[{i}].keys[{k}] ({v.name})"
    for i, s in enumerate(spec.set):
        if s == override:
            return f"set[{i}]"
    for i, c in enumerate(controllers(campaign)):
        if c.name == sample.controller:
            for k, s in enumerate(c.set):
                if s == override:
                    return f"controllers[{i}].set[{k}]"
    return "seed" if key == "seed" else key


def check_samples(campaign: Campaign, samples: Sequence[Sample]) -> None:
    """Load every sample's scenario before anything runs; a bad one is a ScenarioError
    naming the campaign field and the sample."""
    ctrl_idx = {c.name: i for i, c in enumerate(controllers(campaign))}
    for s in samples:
        try:
            load_scenario(s.scenario, s.overrides)
        except ScenarioError as exc:
            msg = str(exc)
            field_ = None
            for ov in s.overrides:
                if msg.startswith(ov.split("=", 1)[0] + ":") or msg.startswith(f"--set {ov!r}"):
                    field_ = _where(campaign, s, ov)
                    break
            if field_ is None and "unknown scenario" in msg:
                c = ctrl_idx.get(s.controller, 0)
                field_ = (f"controllers[{c}].scenario" if campaign.spec.controllers
                          and campaign.spec.controllers[c].scenario else "base")
            raise ScenarioError(f"{campaign.path.name}: {field_ + ': ' if field_ else ''}sample {s.index} "
                                f"(controller {s.controller}, draw {s.drawn}): {msg}") from None
    check_metric_names(campaign, samples)


def metric_names(campaign: Campaign) -> list[tuple[str, str]]:
    """(campaign field, metric name) of every metric the campaign file names."""
    spec = campaign.spec
    out = [(f"metrics[{i}]", m) for i, m in enumerate(spec.metrics)]
    if spec.success.metric:
        out.append(("success.metric", spec.success.metric))
    out += [(f"envelope[{i}].metric", e.metric) for i, e in enumerate(spec.envelope)
            if e.metric != "success"]
    return out


def _known(name: str, keys) -> bool:
    """``name`` is a metric key, an element of a list metric (``joint_rms_error_rad[0]``,
    ``events[2].time_s``: the list's length is known only after a run), or a key inside
    a metric that an empty run leaves null (``neurons.NN1`` of ``neurons: null``)."""
    stem = name.split("[", 1)[0]
    parts = stem.split(".")
    return name in keys or stem in keys or any(".".join(parts[:i]) in keys
                                               for i in range(1, len(parts)))


def check_metric_names(campaign: Campaign, samples: Sequence[Sample]) -> None:
    """Every ``metrics:``, ``success.metric`` and ``envelope[].metric`` name must be a metric
    key of the campaign's scenarios (``artifacts.metric_keys``: the metrics of an empty
    run, nothing simulated).  A name that no controller's scenario gives is a
    ScenarioError naming the campaign file and the field, before anything runs."""
    names = metric_names(campaign)
    if not names:
        return
    from neuroadapt.scenarios.artifacts import metric_keys

    keys: dict[str, set] = {}          # controller -> its metric keys
    first = {}
    for s in samples:
        first.setdefault(s.controller, s)
    for c, s in first.items():
        keys[c] = set(metric_keys(load_scenario(s.scenario, s.overrides)))
    # the scenario's name, overrides and real-time factor are not columns of the table
    every = set().union(*keys.values()) - {"scenario", "overrides", "real_time_factor"}
    for field_, name in names:
        if _known(name, every):
            continue
        stem, idx = (name.split("[", 1)[0], "[" + name.split("[", 1)[1]) if "[" in name else (name, "")
        hint = difflib.get_close_matches(stem, sorted(every), n=1)
        hint = [hint[0] + idx] if hint else hint
        listing = sorted(k for k in every if k not in _BASE_KEYS
                         and not k.startswith(("null_reasons.", "windows_s.")))
        raise ScenarioError(
            f"{campaign.path.name}: {field_}: unknown metric {name!r}"
            + (f" (did you mean {hint[0]!r}?)" if hint else "")
            + (f"; the metrics of {campaign.spec.base}: {', '.join(listing)}" if len(listing) <= 20
               else f"; the metrics are the keys of a run's metrics.json, nested ones dotted "
                    f"({listing[0]}, ...)"))


#: metric keys of every run that are not results (a campaign names them in no list)
_BASE_KEYS = {"scenario", "status", "reason", "seed", "overrides", "wall_time_s",
              "real_time_factor", "sim_time_s"}
