"""Paper 004 crane: the short CI form of ``crane`` (4 s, the step response while the
actuators saturate, with the replay) and, marked ``reproduction``, the issue's
acceptance checks on the full 20 s scenarios (NEUROADAPT_FULL=1 or -m reproduction).
Thresholds are the issue's (1 cm, 15 N, 2 deg), not fitted to these runs.
"""
import os

import pytest

from neuroadapt.diagrams.replay import embedded_commands
from neuroadapt.scenarios import loading, runner, simulation
from neuroadapt.scenarios.families import crane as fam

KEYS = {"final_error_m", "settle_time_s", "swing_max_deg", "swing_residual_deg",
        "u_command_max_abs_N", "u_applied_max_abs_N", "saturation_time_fraction",
        "u_sign_changes_per_s", "network_weight_norm_final", "network_weight_norm_max"}
FULL = os.environ.get("NEUROADAPT_FULL") == "1"


def _run(name, overrides=()):
    sc = loading.load_scenario(name, list(overrides))
    data = simulation.simulate(sc)
    return data, fam.metrics(data, sc.config), sc


def test_short_crane_run_writes_artifacts_and_replay(tmp_path):
    res = runner.run("crane", ["duration_s=4.0"], out_dir=tmp_path / "crane")
    m = res.metrics
    assert KEYS <= set(m)
    assert m["status"] == "ok"
    assert len(m["final_error_m"]) == 3 and len(m["swing_max_deg"]) == 2
    assert max(m["u_applied_max_abs_N"]) <= 15.0 + 1e-9
    assert max(m["u_command_max_abs_N"]) > 15.0          # the step saturates x at t = 0
    assert m["saturation_time_fraction"][0] > 0
    html = (tmp_path / "crane" / "replay.html").read_text()
    anim = [c for c in embedded_commands(html) if b"set_animation" in c]
    assert len(anim) == 1 and b"rope/segment_00" in anim[0] and b"payload" in anim[0]
    for png in ("positions.png", "swing.png", "forces.png", "networks.png"):
        assert (tmp_path / "crane" / png).stat().st_size > 10_000


def test_baseline_has_no_networks_and_runs():
    data, m, _ = _run("crane-baseline", ["duration_s=2.0", "config.replay=null"])
    assert data.status == "ok"
    assert m["network_weight_norm_final"] == {}
    assert max(m["u_applied_max_abs_N"]) <= 15.0 + 1e-9


@pytest.mark.reproduction
@pytest.mark.skipif(not FULL, reason="full 20 s crane runs: NEUROADAPT_FULL=1")
@pytest.mark.parametrize("name", ["crane", "crane-far"])
def test_targets_within_1cm_and_force_within_15N(name):
    data, m, _ = _run(name, ["config.replay=null"])
    assert data.status == "ok"
    assert max(m["final_error_m"]) < 0.01
    assert max(m["u_applied_max_abs_N"]) <= 15.0 + 1e-9


@pytest.mark.reproduction
@pytest.mark.skipif(not FULL, reason="full 20 s crane runs: NEUROADAPT_FULL=1")
def test_smooth_reference_keeps_swing_below_2deg_and_networks_beat_baseline():
    _, smooth, _ = _run("crane-smooth", ["config.replay=null"])
    assert max(smooth["swing_max_deg"]) < 2.0
    assert max(smooth["final_error_m"]) < 0.01
    _, base, _ = _run("crane-baseline", ["config.replay=null"])
    _, nets, _ = _run("crane", ["config.replay=null"])
    assert max(nets["final_error_m"]) < max(base["final_error_m"])


@pytest.mark.parametrize("override, field", [
    ("config.initial_position_m=[0.0, 0.0, -1.0]", "initial_position_m"),
    ("config.controller.gamma=0.0", "gamma"),
    ("config.friction=!Viscous {}", "friction"),
    ("config.reference.profile=!Cubic {}", "profile"),
    ("config.disturbance_network.width=-1.0", "width"),
])
def test_bad_config_names_the_field(override, field):
    with pytest.raises(Exception, match=field):
        sc = loading.load_scenario("crane", [override, "config.replay=null"])
        simulation.build(sc)
