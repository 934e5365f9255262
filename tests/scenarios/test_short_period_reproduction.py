"""Paper 000, Sec. II.E / Fig. 3: the three short-period scenarios at full length.

The full 500 s runs take a few seconds each, so CI runs them as they are (the
``reproduction`` marker lets them be selected or skipped: ``-m reproduction``).
The thresholds are the issue's acceptance numbers, not fitted to these runs.
"""
import math

import pytest

from neuroadapt.scenarios import runner

pytestmark = pytest.mark.reproduction


@pytest.fixture(scope="module")
def results():
    return {name: runner.run(name, progress=None).metrics
            for name in ("short-period", "short-period-integral", "short-period-ndi")}


def test_abnc_tracks_before_the_failure_and_stays_stable(results):
    m = results["short-period"]
    assert m["status"] == "ok" and m["sim_time_s"] == 500.0
    assert m["alpha_nrmse_pre_failure"] <= 0.30
    assert m["alpha_max_abs_deg"] < 10.0
    assert 1 <= m["neurons"]["NN1"] <= 20 and 1 <= m["neurons"]["NN2"] <= 20
    # the paper's bias after the hardover: tracking is clearly worse after 300 s
    assert m["alpha_nrmse_post_failure"] > 2 * m["alpha_nrmse_pre_failure"]


def test_integral_term_removes_the_post_failure_bias(results):
    m = results["short-period-integral"]
    assert m["status"] == "ok"
    assert m["alpha_nrmse_post_failure"] <= 0.30
    assert m["alpha_nrmse_post_failure"] < results["short-period"]["alpha_nrmse_post_failure"]


def test_ndi_baseline_runs(results):
    m = results["short-period-ndi"]
    assert m["status"] == "ok" and m["neurons"] == {}
    assert math.isfinite(m["alpha_nrmse_pre_failure"])
