"""Scenario f16-trim: loads, runs (short), writes its artifacts; family registered."""
import json
import math

import pytest

from neuroadapt.scenarios import runner
from neuroadapt.scenarios import families


def test_family_registered_and_systems_named():
    assert "f16_open_loop" in families.family_names()
    sc = runner.load_scenario("f16-trim")
    cl = sc.family.build(sc.config, seed=0)
    names = {s.get_name() for s in cl.diagram.GetSystems()}
    assert {"f16", "elevator_doublet", "wind", "log_state"} <= names
    for key, logger in cl.loggers.items():
        port = logger.get_input_port()
        assert port.size() == len(cl.signals[key])


def test_run_short_writes_artifacts(tmp_path):
    res = runner.run("f16-trim", ["duration_s=12.0"], tmp_path, progress=None)
    m = res.metrics
    assert m["status"] == "ok"
    assert "trims" not in m                          # one-off analysis, not a per-run metric
    assert 0.5 < m["alpha_excursion_deg"] < 2.0      # +-1 deg doublet on a stable c.g.
    for f in ("metrics.json", "timeseries.npz", "doublet_response.png", "analysis.md",
              "report.md", "diagram.dot"):
        assert (tmp_path / f).exists(), f
    json.loads((tmp_path / "metrics.json").read_text())


def test_bad_config_names_field():
    with pytest.raises(runner.ScenarioError, match="config.plant.xcg"):
        runner.load_scenario("f16-trim", ["config.plant.xcg=0.9"])
    with pytest.raises(runner.ScenarioError, match="speed_mpss"):
        runner.load_scenario("f16-trim", ["config.speed_mpss=80"])


def test_unstable_default_cg_leaves_the_trim():
    """At xcg 0.335 the (alpha, q) model has a root near +0.2 1/s: the same doublet
    does not die out but drives the aircraft far from the trim (here a large,
    slow nose-down excursion into the stable low-alpha region)."""
    res = runner.run("f16-trim", ["duration_s=30.0", "config.plant.xcg=0.335"], None,
                     progress=None)
    m = res.metrics
    assert m["alpha_excursion_deg"] > 3.0
    assert abs(m["altitude_change_final_m"]) > 50.0
    assert math.isfinite(m["sim_time_s"])


def test_cli_writes_the_trim_table(capsys, tmp_path):
    from neuroadapt import cli
    assert cli.main(["run", "f16-trim", "--quiet", "--set", "duration_s=1",
                     "--out", str(tmp_path)]) == 0
    text = (tmp_path / "analysis.md").read_text()
    assert "| level |" in text and "Short-period model" in text


def test_analysis_has_the_trims_and_the_short_period_model():
    from neuroadapt.scenarios.families import f16_open_loop as fam
    sc = runner.load_scenario("f16-trim")
    rows = fam._trim_rows(sc.config)
    assert len(rows) == 4
    assert all(r["max_residual"] < 1e-8 for r in rows)
    assert rows[1]["phi_deg"] == pytest.approx(40.0, abs=1e-6)
    ev = sorted(fam._linear(sc.config)["reference"]["eigenvalues_real"])
    assert ev[1] > 0.15 and ev[0] < -1.3            # pitch-unstable, like the paper
    assert "| level |" in fam.analysis(sc.config)
