"""YAML twins of frozen parameters, and the shared metric helpers."""
import numpy as np
import pytest
from pydrake.common.yaml import yaml_load_typed

from neuroadapt.scenarios.config import freeze, yaml_schema
from neuroadapt.scenarios.metrics import settle_time, total_variation_rate, window_nrmse
from neuroadapt.systems.actuators import ActuatorParams, FailureSpec


def test_twin_loads_strictly_and_freezes_with_validation():
    T = yaml_schema(ActuatorParams)
    assert yaml_schema(ActuatorParams) is T                  # cached: one type per params class
    cfg = yaml_load_typed(schema=T, data="size: 2\ntau_s: 0.1\n")
    p = freeze(cfg)
    assert isinstance(p, ActuatorParams) and p.size == 2 and p.tau_s == 0.1
    with pytest.raises(RuntimeError, match="tau_ss"):
        yaml_load_typed(schema=T, data="tau_ss: 0.1\n")
    cfg.tau_s = 0.0
    with pytest.raises(ValueError, match=r"^config\.act\.tau_s: must be > 0"):
        freeze(cfg, path="config.act")


def test_twin_defaults_equal_the_frozen_defaults():
    assert freeze(yaml_schema(FailureSpec)()) == FailureSpec()
    assert freeze(yaml_schema(ActuatorParams)()) == ActuatorParams()


def test_window_nrmse():
    t = np.linspace(0, 10, 1001)
    ref = np.sin(t)
    y = ref + 0.1 * np.sin(t)
    assert window_nrmse(t, y, ref, 2.0, 8.0) == pytest.approx(0.1)
    assert window_nrmse(t, y, ref, 2.0, 12.0) is None           # run too short


def test_settle_time_and_total_variation():
    t = np.linspace(0, 10, 101)
    err = np.exp(-t)
    assert settle_time(t, err, 0.01) == pytest.approx(t[np.argmax(err < 0.01)])
    assert settle_time(t, np.ones_like(t), 0.01) is None
    two = np.column_stack([err, 0.5 * err])
    assert settle_time(t, two, 0.01) == settle_time(t, err, 0.01)
    u = np.column_stack([t, np.sin(2 * np.pi * t)])
    tv = total_variation_rate(t, u)
    assert tv[0] == pytest.approx(1.0)
