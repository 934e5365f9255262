"""Bad-input catalogue of the crane family (paper 004): every case is exit code 2 and one
line naming the YAML path the user wrote, before anything is simulated."""
import pytest

from tests.scenarios.bad_input import case_ids, run_bad

C = "crane"

CASES = [
    (C, ["config.reference.target_m=[1, 0.5, -1]"],
     "config.reference.target_m: the rope length (third entry) must be > 0 (got -1)"),
    (C, ["config.initial_position_m=[0, 0, 0]"],
     "config.initial_position_m: the rope length (third entry) must be > 0 (got 0)"),
    (C, ["config.reference.target_m=[1, 0.5]"], "config.reference.target_m: must be a vector of length 3"),
    (C, ["config.reference.start_m=[0, 0, 1]"], "config.reference.start_m: unknown key"),
    (C, ["config.reference.profile=!Cubic {}"], "config.reference.profile: unknown type tag !Cubic; one of !Step, !MinJerk"),
    (C, ["config.reference.profile=min_jerk"], "config.reference.profile: expected !Step or !MinJerk"),
    (C, ["config.reference.profile=!MinJerk {max_accel_m_s2: [0.2, 0, 0.3]}"],
     "config.reference.profile.max_accel_m_s2: must be > 0 (got 0)"),
    (C, ["config.reference.max_accel_m_s2=[0.2, 0.2, 0.3]"], "config.reference.max_accel_m_s2: unknown key"),
    (C, ["config.saturation_network.period_s=0.01"], "config.saturation_network.period_s: unknown key"),
    (C, ["config.saturation_network.n_axes=2"], "config.saturation_network.n_axes: unknown key"),
    (C, ["config.use_saturation_network=false"], "config.use_saturation_network: unknown key"),
    (C, ["config.envelope.swing_max_deg=30"], "config.envelope: unknown key"),
    (C, ["config.monitor.swing_max_deg=95"], "config.monitor.swing_max_deg: must be in (0.0, 90.0]"),
    (C, ["config.monitor.rope_max_m=0.05"], "config.monitor.rope_max_m: must be > rope_min_m (0.1) (got 0.05)"),
    (C, ["config.saturation_network.input_scale=[15, 1]"],
     "config.saturation_network.input_scale: must have 1 entry (the network input: the command v_i)"),
    (C, ["config.disturbance_network.input_scale=[0.05]"],
     "config.disturbance_network.input_scale: must have 2 entries"),
    (C, ["config.disturbance_network.width=0"], "config.disturbance_network.width: must be > 0 (got 0)"),
    (C, ["config.disturbance_network.eta=-1"], "config.disturbance_network.eta: must be >= 0 (got -1)"),
    (C, ["config.saturation_network.centres=[]"], "config.saturation_network.centres: must be a non-empty list"),
    (C, ["config.saturation.u_max_N=0"], "config.saturation.u_max_N: must be > 0 (got 0)"),
    (C, ["config.controller.gamma=0"], "config.controller.gamma: must be > 0 (got 0)"),
    (C, ["config.controller.period_s=-0.002"], "config.controller.period_s: must be > 0 (got -0.002)"),
    (C, ["config.controller.sliding.lambda_per_s=[0.9, -1, 1.1]"], "config.controller.sliding.lambda_per_s: must be > 0"),
    (C, ["config.initial_swing_deg=[85, 0]"], "config.initial_swing_deg: must be in [-80"),
    (C, ["config.log_period_s=0"], "config.log_period_s: must be > 0 (got 0)"),
    (C, ["config.friction=!Viscous {}"], "config.friction: unknown type tag !Viscous; one of !Coulomb, !PositionSign"),
    (C, ["config.friction.force_N=-3"], "config.friction.force_N: must be >= 0 (got -3)"),
    (C, ["config.plant.friction_reading=position"], "config.plant.friction_reading: unknown key"),
    (C, ["config.replay=false"], "config.replay: expected"),
    (C, ["config.plant.m_c_kg=-0.8"], "config.plant.m_c_kg: must be > 0 (got -0.8)"),
    (C, ["config.saturation_network=5"], "config.saturation_network: expected"),
]


@pytest.mark.parametrize("scenario,overrides,expected", CASES, ids=case_ids(CASES))
def test_bad_override(scenario, overrides, expected, capsys, tmp_path):
    run_bad(capsys, tmp_path, scenario, overrides, expected)


def test_catalogue_is_large_enough():
    assert len(CASES) >= 12
