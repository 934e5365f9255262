"""Metric helpers shared by the scenario families (pure numpy)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np


def window_mask(t: np.ndarray, t0: float, t1: float) -> Optional[np.ndarray]:
    """Samples with t0 <= t <= t1, or None when the log does not reach t1."""
    if t.size == 0 or t[-1] < t1 - 1e-9:
        return None
    return (t >= t0 - 1e-9) & (t <= t1 + 1e-9)


def rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def window_nrmse(t, y, y_ref, t0: float, t1: float) -> Optional[float]:
    """rms(y - y_ref) / rms(y_ref) over [t0, t1]; None if the run is shorter."""
    m = window_mask(t, t0, t1)
    if m is None or not m.any():
        return None
    den = rms(y_ref[m])
    return rms(y[m] - y_ref[m]) / den if den > 0 else None


def settle_time(t: np.ndarray, err: np.ndarray, tol: float) -> Optional[float]:
    """First time after which every column of ``err`` stays below ``tol`` (None if never).

    ``err`` has shape (n_samples,) or (n_samples, n).
    """
    e = np.abs(err).reshape(len(t), -1).max(axis=1)
    bad = np.nonzero(e >= tol)[0]
    if bad.size == 0:
        return float(t[0]) if t.size else None
    if bad[-1] == len(t) - 1:
        return None
    return float(t[bad[-1] + 1])


def total_variation_rate(t: np.ndarray, u: np.ndarray) -> list:
    """Total variation of each column of u divided by the duration [unit/s]."""
    if t.size < 2:
        return []
    u = u.reshape(len(t), -1)
    return (np.abs(np.diff(u, axis=0)).sum(axis=0) / (t[-1] - t[0])).tolist()


# ---------------------------------------------------------------- windows from the scenario
@dataclass(frozen=True)
class Window:
    """A named time window [t0, t1] of a run."""

    name: str
    t0: float
    t1: float


def failure_windows(event_times, duration_s: float, settle_s: float, recovery_s: float) -> list[Window]:
    """Windows before and after each failure.

    No event: one window ``all`` = [settle_s, duration].  Events t_1 < t_2 < ...:
    ``pre_failure`` = [settle_s, t_1], then ``post_failure`` = [t_1 + recovery_s, t_2]
    (``post_failure_2`` = [t_2 + recovery_s, t_3], ...), the last one ending at the
    run's duration.  Events after the end of the run are ignored.
    """
    times = sorted(t for t in event_times if t < duration_s)
    if not times:
        return [Window("all", settle_s, duration_s)]
    wins = [Window("pre_failure", settle_s, times[0])]
    for i, t in enumerate(times):
        end = times[i + 1] if i + 1 < len(times) else duration_s
        wins.append(Window("post_failure" if i == 0 else f"post_failure_{i + 1}", t + recovery_s, end))
    return wins


@dataclass(frozen=True)
class WindowSpec:
    """Where a family judges its runs, as data (declared once in the family module).

    settle_s : start of the first window [s] (the initial transient is not judged).
    recovery_s : time allowed after each failure event before its window starts [s].
    tail_s : if set, one more window ``last<tail_s>s`` = [duration - tail_s, duration]
        of the SCENARIO's duration (a run that stopped early gives null and the reason,
        never "the last 5 s before the stop").
    failures : whether the scenario's events split the run into pre/post-failure
        windows (``failure_windows``); if False, one window ``all`` = [settle_s, duration].
    """

    settle_s: float = 0.0
    recovery_s: float = 0.0
    tail_s: Optional[float] = None
    failures: bool = True


def run_windows(spec: WindowSpec, data) -> list[Window]:
    """The windows of one run (``data``: a RunData) from ``spec`` and the run's events."""
    events = data.event_times if spec.failures else ()
    wins = failure_windows(events, data.duration_s, spec.settle_s, spec.recovery_s)
    if spec.tail_s is not None:
        wins.append(Window(f"last{spec.tail_s:g}s", max(0.0, data.duration_s - spec.tail_s),
                           data.duration_s))
    return wins


def window_values(out: dict, prefix: str, spec: WindowSpec, data, t, fn) -> dict:
    """Put ``{prefix}_{window}`` = fn(mask) for every window of ``spec`` into ``out``.

    ``fn`` takes the boolean sample mask of ``t`` in the window.  A window the run did
    not reach, or an empty one, gives None, and ``out["null_reasons"]`` says why (one
    place, every family).  ``out["windows_s"]`` records each window's [t0, t1].
    Returns ``out``.
    """
    wins = run_windows(spec, data)
    values, reasons = windowed(prefix, wins, t, fn, data.sim_time_s)
    out.update(values)
    out.setdefault("windows_s", {}).update({w.name: [w.t0, w.t1] for w in wins})
    if reasons:
        out.setdefault("null_reasons", {}).update(reasons)
    return out


def tail_value(out: dict, key: str, spec: WindowSpec, data, t, fn) -> dict:
    """``out[key]`` = fn(mask) over the tail window of ``spec`` (the last ``tail_s`` of the
    scenario's duration), for a metric whose key is not ``{prefix}_{window}`` (an existing
    name such as ``tracking_error_rms_last5s_rad``).  Null and ``out["null_reasons"][key]``
    when the run did not reach the window's end, as in ``window_values``.  Returns ``out``."""
    if spec.tail_s is None:
        raise ValueError("tail_value: the WindowSpec has no tail_s")
    window = run_windows(spec, data)[-1]
    values, reasons = windowed(key, [window], t, fn, data.sim_time_s)
    out[key] = next(iter(values.values()))
    if reasons:
        out.setdefault("null_reasons", {})[key] = next(iter(reasons.values()))
    out.setdefault("windows_s", {})[window.name] = [window.t0, window.t1]
    return out


def windowed(prefix: str, windows: list[Window], t, fn, sim_time_s: float):
    """{prefix_window: fn(mask)} with a null and a reason where a window cannot be judged.

    Returns (values, reasons): a window that is empty (its start after its end) or
    that the run did not reach (it stopped early) gives None, and ``reasons`` says why.
    """
    values, reasons = {}, {}
    for w in windows:
        key = f"{prefix}_{w.name}"
        if w.t1 <= w.t0:
            values[key] = None
            reasons[key] = f"window {w.t0:g}-{w.t1:g} s is empty"
            continue
        m = window_mask(t, w.t0, w.t1)
        if m is None or sim_time_s < w.t1 - 1e-9:
            values[key] = None
            reasons[key] = f"the run ended at {sim_time_s:g} s, before the end of the window {w.t0:g}-{w.t1:g} s"
            continue
        values[key] = fn(m)
    return values, reasons


def overshoot(y: np.ndarray, y0: float, y_final: float) -> Optional[float]:
    """Peak overshoot past ``y_final`` as a fraction of the step y_final - y0 (>= 0)."""
    step = y_final - y0
    if y.size == 0 or step == 0:
        return None
    peak = np.max((y - y_final) * np.sign(step))
    return float(max(peak, 0.0) / abs(step))


def fraction_at_limit(u: np.ndarray, lo, hi, tol: float = 1e-9) -> list:
    """Fraction of samples each column of u sits at (or beyond) its limit lo / hi."""
    u = u.reshape(u.shape[0], -1)
    if u.shape[0] == 0:
        return []
    at = (u <= np.asarray(lo) + tol) | (u >= np.asarray(hi) - tol)
    return at.mean(axis=0).tolist()


def total_variation(t: np.ndarray, u: np.ndarray) -> list:
    """Total variation sum |u[k+1] - u[k]| of each column of u."""
    u = u.reshape(len(t), -1)
    return np.abs(np.diff(u, axis=0)).sum(axis=0).tolist() if len(t) > 1 else []


def percentiles(values, qs=(5, 50, 95)) -> dict:
    """{"p5": ..., "p50": ..., "p95": ...} of the finite values (None if there are none)."""
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    return {f"p{q:g}": (float(np.percentile(v, q)) if v.size else None) for q in qs}


def success_rate(flags) -> Optional[float]:
    """Fraction of true flags (None for an empty ensemble)."""
    flags = list(flags)
    return float(np.mean([bool(f) for f in flags])) if flags else None
