"""Bad-input catalogue of the manipulator family (issue 15 sec. 4): every case is exit 2
and one line naming the YAML path the user wrote; the old tags and switches
(``!RbfParams``, ``sigma``, ``replay_params``) are refused by name."""
import pytest

from neuroadapt import cli
from tests.scenarios.test_bad_input import _check_one_line

RBF, ELMAN = "manipulator-rbf", "manipulator-elman"

CASES = [
    (RBF, "config.controller=!RbfParams {}",
     "config.controller: unknown type tag !RbfParams; one of !Nominal, !Rbf, !Elman"),
    (RBF, "config.controller.period_s=0", "config.controller.period_s: must be > 0 (got 0)"),
    (RBF, "config.controller.K=[30,-1]", "config.controller.K: must be >= 0 (got -1)"),
    (RBF, "config.controller.width=0", "config.controller.width: must be > 0 (got 0)"),
    (RBF, "config.controller.layout=hex", "config.controller.layout: must be one of ['diagonal', 'grid'] (got 'hex')"),
    (RBF, "config.controller.centres=[]", "config.controller.centres: must be a non-empty vector (got [])"),
    (RBF, "config.controller.leakage=!SigmaModification {sigma: -1}",
     "config.controller.leakage.sigma: must be >= 0 (got -1)"),
    (RBF, "config.controller.sigma=0.1", "config.controller.sigma: unknown key"),
    (RBF, "config.replay.fps=0", "config.replay.fps: must be > 0 (got 0)"),
    (RBF, "config.replay_params.fps=25", "config.replay_params: unknown key (did you mean 'replay'?)"),
    (RBF, "config.sliding.lam=[15,0]", "config.sliding.lam: must be > 0 (got 0)"),
    (RBF, "config.robust.gain=[0.5,-0.5]", "config.robust.gain: must be >= 0 (got -0.5)"),
    (RBF, "config.model_scale=0", "config.model_scale: must be > 0 (got 0)"),
    (RBF, "config.torque_limit_Nm=-5", "config.torque_limit_Nm: must be >= 0 (got -5)"),
    (RBF, "config.disturbance_hold_s=-1", "config.disturbance_hold_s: must be >= 0 (got -1)"),
    (RBF, "config.disturbance.d1=inf", "config.disturbance.d1: must be finite (got inf)"),
    (RBF, "config.qd0_rad_s=[0,0,0]", "config.qd0_rad_s: must be a vector of length 2 (got [0, 0, 0])"),
    (RBF, "config.arm.m1=-1", "config.arm.m1: must be > 0 (got -1)"),
    (RBF, "config.reference.omega_rad_s=nan", "config.reference.omega_rad_s: must be finite (got nan)"),
    (RBF, "config.controller.gamma=5", "config.controller.gamma: unknown key (did you mean 'gamma_m'?)"),
    (ELMAN, "config.controller.feedback=1", "config.controller.feedback: must be in [0.0, 1.0) (got 1)"),
    (ELMAN, "config.controller.leakage=null", "config.controller.leakage: unknown key"),
]


@pytest.mark.parametrize("scenario,override,expected", CASES, ids=[f"{c[0]}:{c[1]}" for c in CASES])
def test_bad_manipulator_input(scenario, override, expected, capsys, tmp_path):
    rc = cli.main(["run", scenario, "--quiet", "--out", str(tmp_path / "out"), "--set", override])
    _check_one_line(capsys, rc, expected)
    assert not (tmp_path / "out" / "metrics.json").exists()


def test_catalogue_is_large_enough():
    assert len(CASES) >= 12
