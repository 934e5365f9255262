"""Scenario family ``manipulator``: YAMLs load, metrics, and the acceptance runs."""
import json

import numpy as np
import pytest

from neuroadapt.scenarios import runner
from neuroadapt.scenarios.family import RunData
from neuroadapt.diagrams.manipulator import CMD_LABELS, REF_LABELS, Config
from neuroadapt.plants.manipulator import STATE_LABELS
from neuroadapt.scenarios.families.manipulator import metrics
from neuroadapt.systems.manipulator.joint_controller import NOMINAL_DIAG_LABELS, Nominal

NAMES = ["manipulator-nominal", "manipulator-rbf-paper", "manipulator-rbf",
         "manipulator-elman-paper", "manipulator-elman"]


@pytest.mark.parametrize("name", NAMES)
def test_yaml_loads(name):
    sc = runner.load_scenario(name)
    assert sc.family_name == "manipulator"


def test_unknown_key_is_named():
    with pytest.raises(runner.ScenarioError, match="config.gama"):
        runner.load_scenario("manipulator-rbf", ["config.gama=1"])


def _synthetic(e_final=0.001):
    t = np.arange(0, 20.0001, 0.01)
    e = np.where(t[:, None] < 3.0, 0.5, e_final) * np.ones((len(t), 2))
    cmd = np.zeros((len(t), 6))
    state = np.zeros((len(t), 4))
    state[:, :2] = -e
    tau = np.c_[np.sin(t), np.zeros(len(t))]
    return RunData("x", times={"state": t, "command": t, "torque": t, "reference": t,
                               "network": t, "disturbance": t},
                   values={"state": state, "command": cmd, "torque": tau, "reference": cmd,
                           "network": np.zeros((len(t), 5)), "disturbance": np.zeros((len(t), 2))},
                   signals={"state": STATE_LABELS, "command": CMD_LABELS, "reference": REF_LABELS,
                            "torque": ["tau1 [N m]", "tau2 [N m]"], "network": NOMINAL_DIAG_LABELS,
                            "disturbance": ["d1 [N m]", "d2 [N m]"]},
                   sim_time_s=20.0, duration_s=20.0)


def test_metrics_on_synthetic_run():
    m = metrics(_synthetic(), Config(controller=Nominal()))
    np.testing.assert_allclose(m["joint_rms_error_rad"], [0.001, 0.001])
    np.testing.assert_allclose(m["joint_max_abs_error_rad"], [0.001, 0.001])
    assert m["settle_time_s"] == pytest.approx(3.0)
    np.testing.assert_allclose(m["torque_max_abs_Nm"], [1.0, 0.0], atol=1e-4)
    # total variation of sin over 20 s = sum of |swings| / 20
    t = np.arange(0, 20.0001, 0.01)
    np.testing.assert_allclose(m["torque_variation_per_s"][0],   # first sample skipped
                               np.abs(np.diff(np.sin(t[1:]))).sum() / (20.0 - 0.01))
    assert metrics(_synthetic(0.02), Config(controller=Nominal()))["settle_time_s"] is None


def test_cli_run_writes_artifacts(tmp_path):
    res = runner.run("manipulator-rbf", ["duration_s=2.0"], out_dir=tmp_path, progress=None)
    assert res.metrics["status"] == "ok"
    for f in ("metrics.json", "timeseries.npz", "positions.png", "velocities.png",
              "model_norms.png", "disturbance_compensation.png", "diagram.dot", "report.md"):
        assert (tmp_path / f).exists(), f
    m = json.loads((tmp_path / "metrics.json").read_text())
    assert len(m["joint_rms_error_rad"]) == 2
    # the Meshcat replay: a self-contained page whose animation moves both links
    from neuroadapt.diagrams.replay import embedded_commands
    html = (tmp_path / "replay.html").read_text()
    animation = [c for c in embedded_commands(html) if b"set_animation" in c]
    assert len(animation) == 1 and b"link1" in animation[0] and b"link2" in animation[0]


def test_replay_does_not_change_the_run():
    on = runner.run("manipulator-rbf", ["duration_s=1.0"], progress=None)
    off = runner.run("manipulator-rbf", ["duration_s=1.0", "config.replay=null"], progress=None)
    np.testing.assert_array_equal(on.data.values["state"], off.data.values["state"])
    assert "replay.html" in on.data.files and "replay.html" not in off.data.files


def test_acceptance_adaptive_controllers_settle_and_beat_baseline():
    """Issue 4, done-when: rbf and elman settle before 15 s and end below the baseline."""
    out = {n: runner.run(n, progress=None).metrics
           for n in ("manipulator-nominal", "manipulator-rbf", "manipulator-elman")}
    base = np.array(out["manipulator-nominal"]["joint_rms_error_rad"])
    for n in ("manipulator-rbf", "manipulator-elman"):
        m = out[n]
        assert m["status"] == "ok"
        assert m["settle_time_s"] is not None and m["settle_time_s"] < 15.0, n
        assert np.all(np.array(m["joint_rms_error_rad"]) < base), n
