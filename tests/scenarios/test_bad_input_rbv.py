"""Bad-input catalogue of the rbv family (issue 15 sec. 4): every case is exit 2 and one
line naming the YAML path the user wrote; keys the diagram sets (stage periods, network
sizes) and the old switches are unknown keys."""
import pytest

from neuroadapt import cli
from tests.scenarios.test_bad_input import _check_one_line

CASES = [
    ("config.controller=!Pid {}", "config.controller: unknown type tag !Pid; one of !Nn, !Ndi"),
    ("config.controller.robust=false", "config.controller.robust: unknown key (did you mean 'robust_term'?)"),
    ("config.controller.shl.n_inputs=3", "config.controller.shl.n_inputs: unknown key"),
    ("config.prefilter.period_s=0.01", "config.prefilter.period_s: unknown key"),
    ("config.controller.shl.input_scale=[1,2]",
     "config.controller.shl.input_scale: must have 9 entries, one per network input"),
    ("config.controller.shl.input_scale=[0.05,0.05,0.05,0.5,0.5,0.5,0.5,0.5,-1]",
     "config.controller.shl.input_scale[8]: must be > 0 (got -1)"),
    ("config.controller.shl.seed=-1", "config.controller.shl.seed: must be >= 0 (got -1)"),
    ("config.controller.shl.adapt=maybe", "config.controller.shl.adapt: expected true or false, got 'maybe'"),
    ("config.controller.robust_term.upsilon=0", "config.controller.robust_term.upsilon: must be > 0 (got 0)"),
    ("config.controller.robust_term.max_psi=0", "config.controller.robust_term.max_psi: must be > 0 (got 0)"),
    ("config.period_s=0.5", "config.rate_filter.tau_s: must be >= the controller period 0.5 s (got 0.05)"),
    ("config.rate_filter.tau_s=0.001", "config.rate_filter.tau_s: must be >= the controller period 0.01 s"),
    ("config.prefilter.natural_frequency_rad_s=[1,1]",
     "config.prefilter.natural_frequency_rad_s: must be a vector of length 3 (got [1, 1])"),
    ("config.prefilter.natural_frequency_rad_s=[1,1,80]",
     "config.prefilter.natural_frequency_rad_s: must be <= 0.5 / period_s (50 rad/s)"),
    ("config.slow_loop.gain_rad_s=[2,-2,2]", "config.slow_loop.gain_rad_s[1]: must be > 0 (got -2)"),
    ("config.command.times_s=[0,5,3,10,20,30,40]", "config.command.times_s: must be increasing"),
    ("config.command.bank_deg=[0]", "config.command.bank_deg: must be a vector of length 7 (got [0])"),
    ("config.rcs.tau_s=-1", "config.rcs.tau_s: must be > 0 (got -1)"),
    ("config.plant.perturbation.scale=[1,nan,1]", "config.plant.perturbation.scale: must be finite (got [1, nan, 1])"),
    ("config.plant.moment_scale=[1.3,1.3,1.3]", "config.plant.moment_scale: unknown key"),
    ("config.plant.perturbation.onset_s=-1", "config.plant.perturbation.onset_s: must be >= 0 (got -1)"),
    ("config.plant.initial.mach=-2", "config.plant.initial.mach: must be in [0.1, 30.0] (got -2)"),
    ("config.plant.mass_kg=0", "config.plant.mass_kg: must be > 0 (got 0)"),
    ("config.settle_s=-1", "config.settle_s: must be >= 0 (got -1)"),
]


@pytest.mark.parametrize("override,expected", CASES, ids=[c[0] for c in CASES])
def test_bad_rbv_input(override, expected, capsys, tmp_path):
    rc = cli.main(["run", "rbv", "--quiet", "--out", str(tmp_path / "out"), "--set", override])
    _check_one_line(capsys, rc, expected)
    assert not (tmp_path / "out" / "metrics.json").exists()


def test_ndi_baseline_has_no_network_keys(capsys, tmp_path):
    rc = cli.main(["run", "rbv-ndi", "--quiet", "--out", str(tmp_path / "out"),
                   "--set", "config.controller.shl.seed=2"])
    _check_one_line(capsys, rc, "config.controller.shl: unknown key")


def test_catalogue_is_large_enough():
    assert len(CASES) + 1 >= 12
