"""Parameter checks shared by every block's frozen parameter dataclass.

Each check raises ``ValueError`` whose message starts with the field name and
states the allowed range, e.g. ``"tau_s: must be > 0 (got -0.05)"``.  Call them
from ``__post_init__`` of a frozen parameter dataclass.
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np


def _fail(field: str, rule: str, value) -> None:
    raise ValueError(f"{field}: must be {rule} (got {value!r})")


def check_finite(field: str, value) -> None:
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        _fail(field, "finite", value)


def check_positive(field: str, value: float) -> None:
    """value > 0 and finite."""
    check_finite(field, value)
    if not value > 0:
        _fail(field, "> 0", value)


def check_nonnegative(field: str, value: float) -> None:
    """value >= 0 and finite."""
    check_finite(field, value)
    if not value >= 0:
        _fail(field, ">= 0", value)


def check_range(field: str, value: float, lo: float, hi: float,
                lo_open: bool = False, hi_open: bool = False) -> None:
    """lo <= value <= hi (open ends when the flags say so)."""
    check_finite(field, value)
    ok_lo = value > lo if lo_open else value >= lo
    ok_hi = value < hi if hi_open else value <= hi
    if not (ok_lo and ok_hi):
        rule = ("(" if lo_open else "[") + f"{lo}, {hi}" + (")" if hi_open else "]")
        _fail(field, f"in {rule}", value)


def check_int(field: str, value, lo: int | None = None, hi: int | None = None) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        _fail(field, "an integer", value)
    if lo is not None and value < lo:
        _fail(field, f">= {lo}", value)
    if hi is not None and value > hi:
        _fail(field, f"<= {hi}", value)


def check_size(field: str, value: Sequence[float], size: int) -> None:
    """A flat vector of exactly ``size`` finite entries."""
    arr = np.asarray(value, dtype=float)
    if arr.ndim != 1 or arr.shape[0] != size:
        _fail(field, f"a vector of length {size}", list(np.ravel(arr)))
    check_finite(field, arr)


def check_shape(field: str, value, shape: tuple[int, ...]) -> None:
    arr = np.asarray(value, dtype=float)
    if arr.shape != tuple(shape):
        _fail(field, f"an array of shape {tuple(shape)}", arr.tolist())
    check_finite(field, arr)


def check_choice(field: str, value, choices: Sequence) -> None:
    if value not in choices:
        _fail(field, f"one of {list(choices)}", value)


def check_input_size(system_name: str, port_name: str, got: int, expected: int) -> None:
    """Clear error for a port wired to a signal of the wrong size."""
    if got != expected:
        raise ValueError(
            f"{system_name}.{port_name}: expected a vector of size {expected}, got {got}")


def deg(x: float) -> float:
    return math.radians(x)
