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
            raise ScenarioError(f"{campaign.name}: {field_ + ': ' if field_ else ''}sample {s.index} "
                                f"(controller {s.controller}, draw {s.drawn}): {msg}") from None
