"""Bad-input catalogue of the short-period family (issue 15 sec. 4): every case is exit 2
and one line naming the YAML path the user wrote (tests/scenarios/test_bad_input.py has
the header, file and CLI cases; these are the family's own keys)."""
import pytest

from neuroadapt import cli
from tests.scenarios.test_bad_input import _check_one_line

SP, NDI = "short-period", "short-period-ndi"

CASES = [
    (SP, "config.controller=!AbncParams {}",
     "config.controller: unknown type tag !AbncParams (did you mean !Abnc?); one of !Abnc, !Ndi"),
    (SP, "config.controller.nn1.Lambda=[1,2]", "config.controller.nn1.Lambda: must be a vector of length 1"),
    (SP, "config.controller.nn2.kappa_p=0", "config.controller.nn2.kappa_p: must be > 0 (got 0)"),
    (SP, "config.controller.nn2.novelty_distance=-1",
     "config.controller.nn2.novelty_distance: must be > 0 (got -1)"),
    (SP, "config.controller.nn1.freeze_at_s=-1", "config.controller.nn1.freeze_at_s: must be >= 0 (got -1)"),
    (SP, "config.controller.nn1.min_width=0", "config.controller.nn1.min_width: must be > 0 (got 0)"),
    (SP, "config.controller.nn1.eps_max=nan", "config.controller.nn1.eps_max: must be finite (got nan)"),
    (SP, "config.controller.nn1.period_s=0.01", "config.controller.nn1.period_s: unknown key"),
    (SP, "config.controller.nn1=null", "config.controller.nn1: expected a mapping (GrowingRbfParams), got null"),
    (NDI, "config.controller.nn1.r=0.5", "config.controller.nn1: unknown key"),
    (SP, "config.Gamma_alpha=0", "config.Gamma_alpha: must be > 0 (got 0)"),
    (SP, "config.period_s=0", "config.period_s: must be > 0 (got 0)"),
    (SP, "config.initial_q_deg_s=inf", "config.initial_q_deg_s: must be finite (got inf)"),
    (SP, "config.initial_alpha_deg=-95", "config.initial_alpha_deg: must be inside the +/-90 deg envelope (got -95)"),
    (SP, "config.windows.recovery_s=-2", "config.windows.recovery_s: must be >= 0 (got -2)"),
    (SP, "config.parameter_log_period_s=0", "config.parameter_log_period_s: must be > 0 (got 0)"),
    (SP, "config.command.filter_bandwidth_rad_s=0", "config.command.filter_bandwidth_rad_s: must be > 0 (got 0)"),
    (SP, "config.failures[0].effectiveness=2", "config.failures[0].effectiveness: must be in [0.0, 1.0] (got 2)"),
    (SP, "config.actuator.rate_limit_deg_s=0", "config.actuator.rate_limit_deg_s: must be > 0 (got 0)"),
    (SP, "config.actuator.position_min_deg=-2.5",
     "config.failures[0].position_deg: must be within the actuator's limits [-2.5, 25] deg (got -10)"),
    (SP, "config.plant.A=[[1,2],[3,nan]]", "config.plant.A: must be finite (got [[1, 2], [3, nan]])"),
]


@pytest.mark.parametrize("scenario,override,expected", CASES, ids=[c[1] for c in CASES])
def test_bad_short_period_input(scenario, override, expected, capsys, tmp_path):
    rc = cli.main(["run", scenario, "--quiet", "--out", str(tmp_path / "out"), "--set", override])
    _check_one_line(capsys, rc, expected)
    assert not (tmp_path / "out" / "metrics.json").exists()


def test_catalogue_is_large_enough():
    assert len(CASES) >= 12
