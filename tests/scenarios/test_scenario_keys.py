"""Scenario keys: a root scenario states only what differs, and no shown key is ignored.

1. A root scenario (a YAML file without ``base:``) states only what differs from the code
   defaults: no leaf of it equals its default (the defaults are the paper's values; a
   YAML that repeats them hides what the scenario is about).
2. Every key that ``neuroadapt show`` prints changes the run.  Each numeric or boolean
   leaf of a root scenario's ``config`` is perturbed in turn (small, then large, until a
   valid value is found that the loader accepts); the run must then differ: first a
   short run (the logs and events of the first seconds), and only if those are equal
   the whole run.  A leaf that changes neither is ignored by the run, which is the bug
   this test exists for (the crane's ``saturation_network.period_s`` and ``n_axes``,
   ``reference.start_m`` and the short-period ``controller.nn1.period_s`` were such
   keys).  The whole sweep runs every root scenario's leaves and is slow: it is a
   ``reproduction`` test (NEUROADAPT_FULL=1); CI runs the short-period root.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os

import numpy as np
import pytest

from neuroadapt.scenarios.loading import (ScenarioError, list_scenarios, load_scenario, read_yaml,
                                          scenario_path)
from neuroadapt.scenarios.artifacts import run_metrics
from neuroadapt.scenarios.simulation import simulate

ROOTS = [n for n, _, _ in list_scenarios() if not read_yaml(scenario_path(n)).get("base")]
HEADER_SKIP = {"diagram", "description", "base", "config", "_tag"}

# A leaf that legitimately leaves the logged signals unchanged, with the reason.
ALLOWED_IDLE: dict[str, str] = {
    # helicopter-ppc: neuron 0 of (65) sits at mu = -3 on all six inputs; over the run
    # S_0 = exp(-||x + 3||^2) <= 3e-21 (measured), so its gain Gamma_0 (the paper's 0.1)
    # moves W^T S by less than a double resolves; the other six gammas act
    "config.nn.gamma[0]": "neuron 0 is never excited in helicopter-ppc (S_0 <= 3e-21)",
    # crane: divergence monitors act only on a run that leaves them; the paper's run stays
    # far inside (swing <= 5.3 deg of 60, travel <= 1 m of 20, rope <= 1.5 m of 20)
    "config.monitor.swing_max_deg": "a divergence monitor: idle while the crane run is healthy",
    "config.monitor.travel_max_m": "a divergence monitor: idle while the crane run is healthy",
    "config.monitor.rope_max_m": "a divergence monitor: idle while the crane run is healthy",
    # landing: an integrator's limit acts only where that stage integrates (Table 2: only NN3)
    "config.integral_limit.nn1": "limits an integral whose gain is 0 in the paper's design",
    "config.integral_limit.nn2": "limits an integral whose gain is 0 in the paper's design",
    # manipulator (measured by the sweep): the link length l2 draws the replay (the dynamics
    # use lc2, I2); psi <= 0.045 never reaches its cap; the beta command is 0 throughout
    "config.arm.l2": "shapes the 3-D replay only (the dynamics use lc2 and I2)",
    "config.robust_term.max_psi": "a cap the adaptive gain psi (<= 0.045) never reaches",
    "config.prefilter.natural_frequency_rad_s[1]": "filters a beta command that is 0 throughout",
    # manipulator: the controller model's error scale acts on !Nominal only (the RBF and Elman
    # laws use no model); it sits beside the controller so that one campaign varies the
    # model error over all three controllers (a known leftover, docs/manipulator.md)
    "config.model_scale": "acts on the !Nominal controller only",
}


# ------------------------------------------------------------------ 1. no default repeated
def _default_like(typed, default):
    """The default object to compare ``typed`` with: the parent's default when it is of
    the same class, else the class's own default (a tagged alternative)."""
    if default is not None and type(default) is type(typed):
        return default
    try:
        return type(typed)()
    except TypeError:
        return None


def _equal(a, b) -> bool:
    try:
        return bool(np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float)))
    except (TypeError, ValueError):
        return a == b


def repeated_defaults(raw, typed, default, path: str) -> list[str]:
    """Paths of the leaves of ``raw`` (a YAML mapping) equal to their code default."""
    out = []
    if isinstance(raw, dict):
        ref = _default_like(typed, default)
        for key, value in raw.items():
            if key == "_tag" or (not path and key in HEADER_SKIP):
                continue
            sub = f"{path}.{key}" if path else key
            child = getattr(typed, key)
            child_default = getattr(ref, key) if ref is not None else None
            out += repeated_defaults(value, child, child_default, sub)
        return out
    if isinstance(raw, list) and raw and isinstance(raw[0], dict):
        defaults = default if isinstance(default, list) and len(default) == len(raw) else [None] * len(raw)
        for i, (r, t, d) in enumerate(zip(raw, typed, defaults)):
            out += repeated_defaults(r, t, d, f"{path}[{i}]")
        return out
    if default is not None and _equal(typed, default):
        out.append(path)
    return out


@pytest.mark.parametrize("name", ROOTS)
def test_root_scenario_states_only_what_differs(name):
    raw = read_yaml(scenario_path(name))
    scenario = load_scenario(name)
    spec = scenario.spec
    defaults = type(spec)()
    found = repeated_defaults(raw, spec, defaults, "")
    if "config" in raw:
        found += repeated_defaults(raw["config"], spec.config, type(spec.config)(), "config")
    assert not found, (f"{name}.yaml repeats code defaults (state only what differs): "
                       + ", ".join(found))


# ------------------------------------------------------------------ 2. no ignored key
def numeric_leaves(obj, path: str):
    """(path, value) of every int, float, bool and numeric-list entry under ``obj``."""
    if dataclasses.is_dataclass(obj):
        for f in dataclasses.fields(obj):
            yield from numeric_leaves(getattr(obj, f.name), f"{path}.{f.name}")
    elif isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj):
            yield from numeric_leaves(v, f"{path}[{i}]")
    elif isinstance(obj, (bool, int, float)) and not isinstance(obj, str):
        yield path, obj


def candidates(value):
    """Perturbed values to try, small first."""
    if isinstance(value, bool):
        return [not value]
    if isinstance(value, int):
        return [value + 1, value - 1, value * 2 + 1]
    v = float(value)
    if not np.isfinite(v):
        return [1.0e3, 10.0, 1.0]
    return [v * 1.1 + 1e-3, v * 0.9 - 1e-3, v * 10 + 1.0, v * 0.1, -v, v + 1.0, 0.0]


def fingerprint(name: str, overrides: list[str]) -> str:
    """The run's logs, events and metrics (a key may act on the metrics only: a window)."""
    scenario = load_scenario(name, overrides)
    data = simulate(scenario)
    h = hashlib.sha256()
    h.update(f"{data.status}|{data.sim_time_s!r}|{[(e.time_s, e.label) for e in data.events]}".encode())
    for key in sorted(data.values):
        h.update(key.encode())
        h.update(np.ascontiguousarray(data.values[key]).tobytes())
    metrics = run_metrics(scenario, data)
    for k in ("wall_time_s", "real_time_factor", "overrides"):
        metrics.pop(k, None)
    h.update(json.dumps(metrics, sort_keys=True, default=str).encode())
    return h.hexdigest()


def short_horizon(name: str) -> float:
    duration = load_scenario(name).spec.duration_s
    return min(duration, 2.0)


def idle_keys(name: str, prefix: str = "config") -> list[str]:
    """The leaves under ``prefix`` of ``name`` whose perturbation changes nothing in the run."""
    base = load_scenario(name)
    h = short_horizon(name)
    short = [f"duration_s={h!r}"]
    ref_short = fingerprint(name, short)
    ref_full = None
    idle = []
    leaves = [(p, v) for p, v in numeric_leaves(base.spec.config, "config")
              if p == prefix or p.startswith(prefix + ".") or p.startswith(prefix + "[")]
    for path, value in leaves:
        if path in ALLOWED_IDLE:
            continue
        tried = False
        acted = False
        for cand in candidates(value):
            if cand == value:                 # -0.0, 0.0 * 0.1, ...: not a perturbation
                continue
            text = str(cand).lower() if isinstance(cand, bool) else repr(cand)
            try:
                load_scenario(name, [f"{path}={text}"])
            except ScenarioError:
                continue
            tried = True
            if fingerprint(name, short + [f"{path}={text}"]) != ref_short:
                acted = True
                break
            if ref_full is None:
                ref_full = fingerprint(name, [])
            if fingerprint(name, [f"{path}={text}"]) != ref_full:
                acted = True
                break
        if tried and not acted:
            idle.append(path)
    return idle


FULL = os.environ.get("NEUROADAPT_FULL") == "1"


def test_short_period_network_has_no_ignored_key():
    """CI's short form: the default scenario's NN1 network (where ``period_s`` was ignored)."""
    idle = idle_keys("short-period", "config.controller.nn1")
    assert not idle, f"short-period: these keys change nothing in the run: {idle}"


@pytest.mark.reproduction
@pytest.mark.parametrize("name", ROOTS)
def test_no_ignored_key(name):
    idle = idle_keys(name)
    assert not idle, f"{name}: these keys change nothing in the run: {idle}"
