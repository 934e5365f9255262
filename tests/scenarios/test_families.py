"""The family contract (docs/architecture.md, "Writing a family"), for every family.

A family's metrics of an empty run (a run stopped at t = 0) give every metric key that a
real run gives, with nulls: that is how a campaign checks its metric names before
anything runs.  Real runs are short forms (a few seconds of the root scenario).
"""
import pytest

from neuroadapt.scenarios.artifacts import metric_keys, run_metrics
from neuroadapt.scenarios.loading import list_scenarios, load_scenario
from neuroadapt.scenarios.simulation import simulate

# one root scenario per family, and a short duration that still gives every key
SHORT = {}
for _name, _family, _ in list_scenarios():
    SHORT.setdefault(_family, _name)

VOLATILE = {"reason", "null_reasons", "windows_s"}


def _keys(m, prefix=""):
    out = set()
    for k, v in m.items():
        key = f"{prefix}.{k}" if prefix else str(k)
        if k in VOLATILE and not prefix:
            continue
        if isinstance(v, dict) and v:
            out |= _keys(v, key)
        else:
            out.add(key)
    return out


@pytest.mark.parametrize("family", sorted(SHORT))
def test_empty_run_gives_every_metric_key(family):
    scenario = load_scenario(SHORT[family], ["duration_s=2"])
    real = _keys(run_metrics(scenario, simulate(scenario)))
    empty = {k for k in metric_keys(scenario) if k.split(".")[0] not in VOLATILE}
    assert real - empty == set(), f"{family}: keys missing from an empty run's metrics"
