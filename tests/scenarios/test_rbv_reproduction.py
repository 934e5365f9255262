"""Paper 001 (RBV, Fig. 8) against the issue's "Done when" criteria.

CI runs the short form (rbv-plus30 and its NDI baseline cut to 30 s); with
NEUROADAPT_FULL=1 every rbv scenario runs at full length (``-m reproduction``).
The thresholds are the issue's / spec Section 8 acceptance numbers, not fitted to these runs.
"""
import os

import pytest

from neuroadapt.scenarios.loading import load_scenario
from neuroadapt.scenarios.simulation import simulate

FULL = os.environ.get("NEUROADAPT_FULL") == "1"


def _metrics(name, overrides=()):
    sc = load_scenario(name, list(overrides))
    data = simulate(sc)
    m = sc.family.metrics(data, sc.config)
    m["status"] = data.status
    return m


def _check_pair(nn, base, relative_beta=False):
    assert nn["status"] == "ok" and base["status"] == "ok"
    assert base["alpha_error_rms_deg"] >= 0.1                       # the perturbation shows
    assert nn["alpha_error_rms_deg"] <= 0.5 * base["alpha_error_rms_deg"]
    assert nn["alpha_error_max_deg"] <= 0.6 * base["alpha_error_max_deg"]
    for ax in ("beta", "bank"):
        for kind in ("rms", "max"):
            key = f"{ax}_error_{kind}_deg"
            assert nn[key] <= max(1.2 * base[key], base[key] + 0.05), key
    assert nn["bank_error_rms_deg"] <= 1.2 * base["bank_error_rms_deg"]
    for m in (nn, base):
        assert not (m["flag_nonfinite"] or m["flag_beta_over_5deg"] or m["flag_fit_range_exceeded"])
        assert max(m["moment_saturation_fraction"]) < 0.01
    assert nn["W_norm_max"] <= 1.0 and nn["V_drift_norm_max"] <= 1.0 and nn["psi_max"] <= 0.5


def test_short_form_plus30_network_halves_the_alpha_error():
    nn = _metrics("rbv-plus30", ["duration_s=30.0"])
    base = _metrics("rbv-plus30-ndi", ["duration_s=30.0"])
    _check_pair(nn, base)


pytestmark_full = pytest.mark.skipif(not FULL, reason="full RBV runs: set NEUROADAPT_FULL=1")


@pytest.mark.reproduction
@pytestmark_full
@pytest.mark.parametrize("case", ["rbv-plus30", "rbv-minus30", "rbv-unstable"])
def test_full_perturbed_cases(case):
    nn, base = _metrics(case), _metrics(f"{case}-ndi")
    _check_pair(nn, base)
    assert nn["weights_growing_last_10s"] is False


@pytest.mark.reproduction
@pytestmark_full
def test_full_nominal_not_worse():
    nn, base = _metrics("rbv"), _metrics("rbv-ndi")
    for ax in ("alpha", "beta", "bank"):
        key = f"{ax}_error_rms_deg"
        assert nn[key] <= max(1.2 * base[key], base[key] + 0.02), key
    assert base["alpha_error_max_deg"] <= 0.3 and base["beta_error_max_deg"] <= 0.1
    assert base["bank_error_max_deg"] <= 2.0


@pytest.mark.reproduction
@pytestmark_full
def test_full_onset():
    nn, base = _metrics("rbv-onset"), _metrics("rbv-onset-ndi")
    assert base["alpha_error_mean_abs_onset_5s_deg"] >= 0.1
    assert base["alpha_error_mean_abs_last_7s_deg"] >= 0.2
    assert nn["alpha_error_max_onset_5s_deg"] <= 0.1
    assert nn["alpha_error_mean_abs_last_7s_deg"] <= 0.05
