"""Metric helpers shared by the scenario families (pure numpy)."""
from __future__ import annotations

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
