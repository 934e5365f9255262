"""The shared metric helpers, against hand-computed answers."""
import numpy as np
import pytest

from neuroadapt.scenarios.metrics import (failure_windows, fraction_at_limit, overshoot,
                                          percentiles, settle_time, success_rate, total_variation,
                                          total_variation_rate, window_nrmse, windowed)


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
    assert total_variation(t, u)[0] == pytest.approx(10.0)


def test_failure_windows_follow_the_events():
    w = failure_windows([300.0], 500.0, 100.0, 20.0)
    assert [(x.name, x.t0, x.t1) for x in w] == [("pre_failure", 100.0, 300.0),
                                                 ("post_failure", 320.0, 500.0)]
    w = failure_windows([200.0], 500.0, 100.0, 20.0)
    assert (w[0].t0, w[0].t1) == (100.0, 200.0)
    w = failure_windows([], 500.0, 100.0, 20.0)
    assert [(x.name, x.t0, x.t1) for x in w] == [("all", 100.0, 500.0)]
    w = failure_windows([300.0, 400.0], 500.0, 100.0, 20.0)
    assert [x.name for x in w] == ["pre_failure", "post_failure", "post_failure_2"]
    assert (w[1].t1, w[2].t0) == (400.0, 420.0)
    assert len(failure_windows([600.0], 500.0, 100.0, 20.0)) == 1   # after the run: ignored


def test_windowed_gives_a_null_and_its_reason():
    t = np.linspace(0, 250, 2501)
    wins = failure_windows([300.0], 500.0, 100.0, 20.0)
    vals, why = windowed("e", wins, t, lambda m: float(m.sum()), 250.0)
    assert vals["e_pre_failure"] is None and vals["e_post_failure"] is None
    assert "ended at 250 s" in why["e_pre_failure"]
    vals, why = windowed("e", failure_windows([50.0], 500.0, 100.0, 20.0), t,
                         lambda m: 1.0, 250.0)
    assert "empty" in why["e_pre_failure"]


def test_overshoot_limits_and_ensembles():
    y = np.array([0.0, 0.5, 1.2, 1.0, 1.0])
    assert overshoot(y, 0.0, 1.0) == pytest.approx(0.2)
    assert overshoot(-y, 0.0, -1.0) == pytest.approx(0.2)
    assert overshoot(np.array([0.0, 0.5, 1.0]), 0.0, 1.0) == 0.0
    u = np.array([[-1.0, 0.0], [0.5, 1.0], [1.0, 1.0], [0.0, 0.2]])
    assert fraction_at_limit(u, -1.0, 1.0) == [0.5, 0.5]
    p = percentiles([1.0, 2.0, 3.0, None, float("nan")], qs=(50,))
    assert p == {"p50": 2.0}
    assert percentiles([], qs=(50,)) == {"p50": None}
    assert success_rate([True, False, True, True]) == 0.75
    assert success_rate([]) is None


def test_tail_value_is_the_last_seconds_of_the_duration_or_null():
    from types import SimpleNamespace

    from neuroadapt.scenarios.metrics import WindowSpec, tail_value
    spec = WindowSpec(tail_s=2.0, failures=False)
    t = np.linspace(0.0, 10.0, 101)
    full = SimpleNamespace(event_times=[], duration_s=10.0, sim_time_s=10.0)
    out = tail_value({}, "y_last2s", spec, full, t, lambda m: float(t[m].min()))
    assert out["y_last2s"] == pytest.approx(8.0) and out["windows_s"]["last2s"] == [8.0, 10.0]
    short = SimpleNamespace(event_times=[], duration_s=10.0, sim_time_s=6.0)
    out = tail_value({}, "y_last2s", spec, short, t[t <= 6.0], lambda m: 1.0)
    assert out["y_last2s"] is None and "ended at 6 s" in out["null_reasons"]["y_last2s"]
