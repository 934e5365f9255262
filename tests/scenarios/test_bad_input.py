"""The bad-input catalogue: every case is exit code 2 and one plain line naming the field.

Each case runs the CLI in-process (``cli.main``) on a short run. It must fail before
simulating, with one line on stderr that names the YAML path (``config.rbf_width``,
not ``width``), shows plain numbers (no numpy reprs) and no traceback.
"""
import subprocess
import sys
from pathlib import Path

import pytest

from neuroadapt import cli
from neuroadapt.scenarios import runner
from tests.scenarios.bad_input import assert_one_line_error, case_ids, run_bad

SP = "short-period"
MAN = "manipulator-rbf"

# (scenario, --set overrides, expected text in the error)
CASES = [
    (SP, ["config.controller.nn1=5"], "config.controller.nn1: expected a mapping (GrowingRbfParams), got 5"),
    (SP, ["config=null"], "config: expected a mapping (Config), got null"),
    (SP, ["config.plant.B=[1,2]"], "config.plant.B[0]: expected a list of numbers, got 1"),
    (SP, ["config.plant.A=[[1,2],[3]]"], "config.plant.A: must be an array of shape (2, 2)"),
    (SP, ["config.command.levels_deg=abc"], "config.command.levels_deg: expected a list of numbers, got 'abc'"),
    (SP, ["config.command.levels_deg=[]"], "config.command.levels_deg: must have at least one level"),
    (SP, ["config.command.segment_s=-10"], "config.command.segment_s: must be > 0 (got -10)"),
    (SP, ["duration_s=inf"], "duration_s: must be > 0 and finite (got inf)"),
    (SP, ["duration_s=abc"], "duration_s: expected a number, got 'abc'"),
    (SP, ["duration_s=-5"], "duration_s: must be > 0 and finite (got -5)"),
    (SP, ["integrator.accuracy=inf"], "integrator.accuracy: must be > 0 and finite (got inf)"),
    (SP, ["integrator.max_step_size=0"], "integrator.max_step_size: must be > 0 and finite (got 0)"),
    (SP, ["integrator.integration_scheme=rk4"], "integrator.integration_scheme: unknown scheme 'rk4'"),
    (SP, ["integrator.use_error_control=maybe"], "integrator.use_error_control: expected true or false"),
    (SP, ["check_interval_s=0"], "check_interval_s: must be > 0 and finite (got 0)"),
    (SP, ["seed=-1"], "seed: must be >= 0 (got -1)"),
    (SP, ["seed=1.5"], "seed: expected a whole number, got '1.5'"),
    (SP, ["config.initial_alpha_deg=nan"], "config.initial_alpha_deg: must be finite (got nan)"),
    (SP, ["config.initial_alpha_deg=120"], "config.initial_alpha_deg: must be inside the +/-90 deg envelope"),
    (SP, ["config.log_period_s=-1"], "config.log_period_s: must be > 0 (got -1)"),
    (SP, ["config.period_s=600"], "config.period_s: 600 s is longer than the run (duration_s = 500 s)"),
    (SP, ["config.failures[0].position_deg=-30"],
     "config.failures[0].position_deg: must be within the actuator's limits [-25, 25] deg (got -30)"),
    (SP, ["config.failures[0].mode=jammed"], "config.failures[0].mode: must be one of"),
    (SP, ["config.failures[0].surface=5"], "config.failures[0].surface: must be < 2 (got 5)"),
    (SP, ["config.failures[0].time_s=-1"], "config.failures[0].time_s: must be >= 0 (got -1)"),
    (SP, ["config.failures[3].time_s=1"], "config.failures[3]: no such element (the list has 1)"),
    (SP, ["config.failures[x].time_s=1"], "config.failures[x]: the index must be a whole number"),
    (SP, ["config.actuator.tau_s=-0.05"], "config.actuator.tau_s: must be > 0 (got -0.05)"),
    (SP, ["config.actuator.size=3"], "config.actuator.size: must be 2 (left, right elevator) (got 3)"),
    (SP, ["config.actuator.position_min_deg=30"], "config.actuator.position_max_deg: must be >"),
    (SP, ["config.Gamma_q=-5"], "config.Gamma_q: must be > 0 (got -5)"),
    (SP, ["config.integral_gain=-0.5"], "config.integral_gain: must be >= 0 (got -0.5)"),
    (SP, ["config.controller.nn1.r=2"], "config.controller.nn1.r: must be in (0.0, 1.0) (got 2)"),
    (SP, ["config.controller.nn1.Omega=[-1]"], "config.controller.nn1.Omega: must be >= 0"),
    (SP, ["config.controller.nn1.eps_min=0.01"], "config.controller.nn1.eps_min: must be <= eps_max"),
    (SP, ["config.controller.nn1.n_max=-1"], "config.controller.nn1.n_max: must be >= 0 (got -1)"),
    (SP, ["config.controller.nn1.n_inputs=5"], "config.controller.nn1.n_inputs: set by the diagram (3)"),
    (SP, ["config.controller.nn1.n_mx=3"], "config.controller.nn1.n_mx: unknown key (did you mean 'n_max'?)"),
    (SP, ["config.controller=!Pid {}"], "config.controller: unknown type tag !Pid; one of !Abnc, !Ndi"),
    (SP, ["config.nn1.n_max=3"], "config.nn1: unknown key"),
    (SP, ["config.windows.settle_s=-1"], "config.windows.settle_s: must be >= 0 (got -1)"),
    (SP, ["duration_s"], "--set 'duration_s': expected KEY=VALUE"),
    (SP, ["=5"], "the key is empty"),
    (SP, ["diagram=manipulator"], "diagram: cannot be overridden"),
    (SP, ["base=short-period-ndi"], "base: cannot be overridden"),
    ("short-perod", [], "unknown scenario 'short-perod' (did you mean 'short-period'?)"),
    (MAN, ["config.controller.K=[1]"], "config.controller.K: must be a vector of length 2 (got [1])"),
    (MAN, ["config.log_period_s=0.003"], "config.log_period_s: must be a positive multiple of the controller period"),
    (MAN, ["config.reference.prefilter_rate_per_s=-1"], "config.reference.prefilter_rate_per_s: must be >= 0"),
    (MAN, ["config.controller.leakage=x"], "config.controller.leakage: "),
    (MAN, ["config.q0_rad=[0.1]"], "config.q0_rad: must be a vector of length 2"),
    ("f16-trim", ["config.plant.xcg=0.9"], "config.plant.xcg: must be in [0.05, 0.6] (got 0.9)"),
    ("f16-trim", ["config.plant.ground_effect=maybe"], "config.plant.ground_effect: expected true or false"),
    ("f16-trim", ["config.speed_mpss=80"], "config.speed_mpss: unknown key (did you mean 'speed_mps'?)"),
]


_check_one_line = assert_one_line_error


@pytest.mark.parametrize("scenario,overrides,expected", CASES,
                         ids=case_ids(CASES))
def test_bad_override(scenario, overrides, expected, capsys, tmp_path):
    run_bad(capsys, tmp_path, scenario, overrides, expected)


def _yaml(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


FILE_CASES = [
    ("syntax.yaml", "diagram: short_period_abnc\nconfig: {period_s: [0.02\n", "syntax.yaml: not valid YAML"),
    ("dup.yaml", "diagram: short_period_abnc\nduration_s: 10\nduration_s: 20\n",
     "dup.yaml: line 3: duplicate key 'duration_s' (first at line 2)"),
    ("nested_dup.yaml", "diagram: short_period_abnc\nconfig:\n  period_s: 0.02\n  period_s: 0.01\n",
     "duplicate key 'config.period_s'"),
    ("nofamily.yaml", "duration_s: 10\n", "nofamily.yaml: missing key 'diagram'"),
    ("badfamily.yaml", "diagram: short_period\n", "diagram: unknown family 'short_period' (did you mean"),
    ("topkey.yaml", "diagram: short_period_abnc\nduraton_s: 10\n", "duraton_s: unknown key (did you mean 'duration_s'?)"),
    ("list.yaml", "- a\n- b\n", "list.yaml: expected a mapping of scenario keys"),
]


@pytest.mark.parametrize("name,text,expected", FILE_CASES, ids=[c[0] for c in FILE_CASES])
def test_bad_yaml_file(name, text, expected, capsys, tmp_path):
    path = _yaml(tmp_path, name, text)
    _check_one_line(capsys, cli.main(["run", path, "--quiet", "--out", str(tmp_path / "o")]), expected)


def test_base_cycle_and_missing_file(capsys, tmp_path):
    a = _yaml(tmp_path, "a.yaml", "diagram: short_period_abnc\nbase: a\n")
    _check_one_line(capsys, cli.main(["show", a]), "makes a cycle")
    _check_one_line(capsys, cli.main(["run", str(tmp_path / "none.yaml")]), "none.yaml: no such scenario file")


def test_output_folder_is_checked_before_the_run(capsys, tmp_path):
    f = tmp_path / "file.txt"
    f.write_text("x")
    _check_one_line(capsys, cli.main(["run", SP, "--quiet", "--out", str(f)]),
                    f"--out {f}: exists and is not a folder")
    _check_one_line(capsys, cli.main(["run", SP, "--quiet", "--out", "/proc/neuroadapt/x"]),
                    "--out /proc/neuroadapt/x: cannot write there")


@pytest.mark.parametrize("depth", ["0", "-1"])
def test_diagram_depth_must_be_at_least_one(depth, capsys, tmp_path):
    _check_one_line(capsys, cli.main(["diagram", SP, "--depth", depth, "--out", str(tmp_path / "d")]),
                    f"--depth: must be >= 1 (got {depth}")
    assert not (tmp_path / "d" / "diagram.dot").exists()


def test_show_checks_overrides_too(capsys):
    _check_one_line(capsys, cli.main(["show", SP, "--set", "config.controller.nn1=5"]),
                    "config.controller.nn1: expected a mapping")


def test_failure_after_the_run_is_a_warning(capsys, tmp_path):
    rc = cli.main(["run", SP, "--quiet", "--set", "duration_s=2", "--out", str(tmp_path)])
    assert rc == 0
    err = capsys.readouterr().err
    assert ("neuroadapt: warning: left elevator hardover -10 deg at t = 300 s is after the end of "
            "the run (duration_s = 2 s)") in err


def test_absolute_yaml_path_defaults_to_out_stem(tmp_path, monkeypatch):
    src = Path(runner.SCENARIO_DIR) / "short-period.yaml"
    path = tmp_path / "my-case.yaml"
    path.write_text(src.read_text())
    monkeypatch.chdir(tmp_path)
    assert cli.main(["run", str(path), "--quiet", "--set", "duration_s=1"]) == 0
    assert (tmp_path / "out" / "my-case" / "metrics.json").exists()


def test_output_into_a_closed_pipe_is_quiet():
    """``neuroadapt list | head -1``: no traceback when the reader goes away."""
    code = ("import sys; from neuroadapt import cli; sys.exit(cli.main(['list']))")
    p = subprocess.run(f"{sys.executable} -c \"{code}\" | head -1", shell=True,
                       capture_output=True, text=True, timeout=120)
    assert p.stdout.startswith("scenario")
    assert "Traceback" not in p.stderr and "BrokenPipe" not in p.stderr, p.stderr


def test_catalogue_is_large_enough():
    assert len(CASES) + len(FILE_CASES) + 6 >= 40
