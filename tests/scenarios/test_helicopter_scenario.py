"""Paper 003 helicopter scenarios: the issue's acceptance checks.

The 10 s scenarios take well under a second of simulation each, so CI runs them whole;
this is the short CI form of ``helicopter-ppc`` (the full scenario, without artifacts).
The 30 s run is marked ``reproduction``. Thresholds come from the issue ("every error
inside its envelope at every logged instant at 50 Hz") and the envelope's rho_inf, not
from fitting these runs.
"""
import math

import pytest

from neuroadapt.scenarios import loading, simulation
from neuroadapt.scenarios.families import helicopter as fam

KEYS = {"tracking_error_max_rad", "tracking_error_rms_last5s_rad", "inside_envelope",
        "envelope_margin_min_rad", "v_c_max_abs", "nn_weight_norm_max", "dob_estimate_error_rms"}


def _run(name, overrides=()):
    sc = loading.load_scenario(name, list(overrides))
    data = simulation.simulate(sc)
    return data, fam.metrics(data, sc.config), sc


@pytest.fixture(scope="module")
def ppc():
    return _run("helicopter-ppc")


def test_full_design_stays_inside_the_envelope_at_the_plant_rate(ppc):
    data, m, sc = ppc
    assert data.status == "ok" and data.sim_time_s == pytest.approx(10.0)
    assert KEYS <= set(m)
    assert m["inside_envelope"] is True and m["envelope_margin_min_rad"] > 0.0
    # checked at the plant log rate (5 ms), four times per controller sample
    assert sc.config.plant_log_period_s < sc.config.period_s
    assert m["envelope_checked_samples"] >= 4 * round(10.0 / sc.config.period_s)
    assert all(e < sc.config.performance_bound.rho_inf_rad[0] for e in m["tracking_error_rms_last5s_rad"])
    assert all(math.isfinite(v) for v in m["v_c_max_abs"] + m["dob_estimate_error_rms"])


def test_baselines_run_and_the_dob_is_what_earns_its_place(ppc):
    _, m_full, _ = ppc
    _, m_no_dob, _ = _run("helicopter-no-dob")
    _, m_bs, _ = _run("helicopter-backstepping")
    _, m_no_rbf, _ = _run("helicopter-no-rbf")
    for m in (m_no_dob, m_bs, m_no_rbf):
        assert m["tracking_error_max_rad"] is not None
    assert m_bs["dob_estimate_error_rms"] is None and m_bs["nn_weight_norm_max"] is None
    # without the DOB the steady error is several times larger on every axis
    for a, b in zip(m_full["tracking_error_rms_last5s_rad"], m_no_dob["tracking_error_rms_last5s_rad"]):
        assert b > 2.0 * a
    assert m_no_dob["envelope_margin_min_rad"] < m_full["envelope_margin_min_rad"]


def test_printed_backward_difference_diverges_at_50_hz():
    """The reading that Omega*_dot is a plain difference quotient does not survive 50 Hz."""
    data, m, _ = _run("helicopter-ppc", ["config.virtual_rate.rate_derivative=!BackwardDifference {}",
                                         "duration_s=3.0"])
    assert data.status == "diverged" and m["inside_envelope"] is False
    # "the last 5 s" is the last 5 s of the scenario's duration: a run that stopped
    # early has none, and says why
    assert m["tracking_error_rms_last5s_rad"] is None
    assert "before the end of the window" in m["null_reasons"]["tracking_error_rms_last5s_rad"]


def test_consistent_reading_runs():
    data, m, _ = _run("helicopter-consistent")
    assert data.status == "ok" and math.isfinite(m["envelope_margin_min_rad"])


@pytest.mark.reproduction
def test_thirty_seconds_inside_the_envelope():
    data, m, _ = _run("helicopter-ppc-30s")
    assert data.status == "ok" and data.sim_time_s == pytest.approx(30.0)
    assert m["inside_envelope"] is True
