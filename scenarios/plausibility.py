"""Plausibility limits: the values a sceptical reader would question, declared as data.

A family module may define ``PLAUSIBILITY = (Limit(...), ...)``: each limit names a metric
key of the run (a dotted path, ``a[i]`` into lists), the largest value a reader would
accept, the unit, and the source of that limit (the paper's plotted range, the spec, the
path's own command).  ``check(family, metrics)`` returns what ``metrics.json`` carries
under ``plausibility``: how many limits were checked and every violation with its value,
limit and source.  A limit is no verdict: the gallery shows the violations beside the
verdict of the claim whose run they come from.
"""
from __future__ import annotations

import importlib
import math
import re
from dataclasses import dataclass
from typing import Optional


@dataclass(frozen=True)
class Limit:
    """name : what is checked, in words; metric : the metrics key; max : the largest
    accepted value (of |value| with ``abs``); per_sim_time : the value is divided by the
    simulated time first (a share of the run); unit; source : where the limit comes from."""

    name: str
    metric: str
    max: float
    source: str
    unit: str = ""
    abs: bool = True
    per_sim_time: bool = False


def _lookup(metrics: dict, path: str):
    obj = metrics
    for part in re.findall(r"[^.\[\]]+|\[\d+\]", path):
        if part.startswith("["):
            i = int(part[1:-1])
            if not isinstance(obj, list) or i >= len(obj):
                return None
            obj = obj[i]
        elif isinstance(obj, dict):
            obj = obj.get(part)
        else:
            return None
    return obj


def limits(family: str) -> tuple:
    """The family's declared limits (an empty tuple when it declares none)."""
    try:
        mod = importlib.import_module(f"neuroadapt.scenarios.families.{family}")
    except ImportError:
        return ()
    return tuple(getattr(mod, "PLAUSIBILITY", ()))


def check(family: str, metrics: dict, declared: Optional[tuple] = None) -> dict:
    """``{"checked": n, "violations": [{name, metric, value, max, unit, source}]}``; a
    metric that is null (the run ended early) is not a violation."""
    found = []
    lims = limits(family) if declared is None else declared
    for lim in lims:
        v = _lookup(metrics, lim.metric)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            continue
        x = abs(v) if lim.abs else v
        if lim.per_sim_time:
            t = metrics.get("sim_time_s") or 0.0
            if t <= 0:
                continue
            x = x / t
        if x > lim.max:
            found.append({"name": lim.name, "metric": lim.metric, "value": round(float(x), 6),
                          "max": lim.max, "unit": lim.unit, "source": lim.source})
    return {"checked": len(lims), "violations": found}
