"""Bad-input catalogue of the helicopter family (paper 003): every case is exit code 2 and
one line naming the YAML path the user wrote, before anything is simulated."""
import pytest

from tests.scenarios.bad_input import case_ids, run_bad

H = "helicopter-ppc"

CASES = [
    (H, ["config.period_s=0"], "config.period_s: must be > 0 (got 0)"),
    (H, ["config.eta=-1"], "config.eta: must be > 0 (got -1)"),
    (H, ["config.eta=150"], "config.eta: must be < 2 / period_s = 100 for a stable discrete observer"),
    (H, ["config.law=!Measured {}"], "config.law: unknown type tag !Measured; one of !Printed, !Consistent"),
    (H, ["config.law=consistent"], "config.law: expected !Printed or !Consistent"),
    (H, ["config.virtual_rate.K_theta=[5, -1, 5]"], "config.virtual_rate.K_theta[1]: must be > 0 (got -1)"),
    (H, ["config.virtual_rate.K_theta=[5, 5]"], "config.virtual_rate.K_theta: must be a vector of length 3"),
    (H, ["config.rate_stage.K_omega=[10, 10, 0]"], "config.rate_stage.K_omega[2]: must be > 0 (got 0)"),
    (H, ["config.virtual_rate.rate_derivative=!Central {}"],
     "config.virtual_rate.rate_derivative: unknown type tag !Central"),
    (H, ["config.virtual_rate.rate_derivative.time_constant_s=0"],
     "config.virtual_rate.rate_derivative.time_constant_s: must be > 0 (got 0)"),
    (H, ["config.use_nn=false"], "config.use_nn: unknown key"),
    (H, ["config.envelope.rho0_rad=[1, 1, 1]"], "config.envelope: unknown key"),
    (H, ["config.dob.include_error_term=maybe"], "config.dob.include_error_term: expected true or false"),
    (H, ["config.initial_attitude_rad=[1.6, 0, 0]"],
     "config.initial_attitude_rad[0]: the initial error 1.6 rad"),
    (H, ["config.performance_bound.rho0_rad=[0.9, 1.5, 1.5]"],
     "rho0_rad[0] = 0.9 rad, where the transformation (5) is undefined"),
    (H, ["config.initial_attitude_rad=[1, 1.6, 0]"], "config.initial_attitude_rad[1]: must be in [-1.5, 1.5]"),
    (H, ["config.performance_bound.rho_inf_rad=[2, 0.05, 0.05]"],
     "config.performance_bound.rho0_rad[0]: must be >= rho_inf_rad[0]"),
    (H, ["config.performance_bound.alpha_lower=[1, 0, 1]"],
     "config.performance_bound.alpha_lower[1]: must be > 0 (got 0)"),
    (H, ["config.performance_bound.rho0_rad=[1.5, 1.5]"],
     "config.performance_bound.rho_inf_rad: must be a vector of length 2"),
    (H, ["config.delay_tau_s=-0.1"], "config.delay_tau_s: must be > 0 (got -0.1)"),
    (H, ["config.delay_tau_s=0.111"],
     "config.delay_tau_s: must be a whole multiple of delay_sample_period_s = 0.005 s"),
    (H, ["config.delay_sample_period_s=0"], "config.delay_sample_period_s: must be > 0 (got 0)"),
    (H, ["config.plant.inertia_kg_m2=[0.18, 0, 0.28]"], "config.plant.inertia_kg_m2[1]: must be > 0 (got 0)"),
    (H, ["config.plant.x_T_m=0"], "config.plant.x_T_m: must be != 0"),
    (H, ["config.nn.widths=[1, 1]"], "config.nn.widths: must be a vector of length 7"),
    (H, ["config.nn.sigma=nan"], "config.nn.sigma: must be finite (got nan)"),
    (H, ["config.reference.amplitudes_rad=[0.3]"], "config.reference.amplitudes_rad: must be a vector of length 3"),
]


@pytest.mark.parametrize("scenario,overrides,expected", CASES, ids=case_ids(CASES))
def test_bad_override(scenario, overrides, expected, capsys, tmp_path):
    run_bad(capsys, tmp_path, scenario, overrides, expected)


def test_catalogue_is_large_enough():
    assert len(CASES) >= 12
