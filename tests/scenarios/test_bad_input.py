"""The bad-input catalogue, generic part and campaigns: every case is exit code 2 and
one plain line naming the field (the YAML path the user wrote, or the option).

Each case runs the CLI in-process (``cli.main``) on a short run. It must fail before
simulating, with one line on stderr that names the YAML path (``config.rbf_width``,
not ``width``), shows plain numbers (no numpy reprs) and no traceback.  The helpers
are in tests/scenarios/bad_input.py; each family's own cases are in
tests/scenarios/test_bad_input_<family>.py.  The last tests check the other side of
the exit codes: a bug (an exception that is not an input error) is exit 1, says
"internal error" and keeps its traceback.
"""
import subprocess
import sys
from pathlib import Path

import pytest

from neuroadapt import cli
from neuroadapt.scenarios import runner
from tests.scenarios.bad_input import (assert_one_line_error, case_ids, run_bad, run_bad_file,
                                      write_yaml)

SP = "short-period"
MAN = "manipulator-rbf"
BASE_SP = "diagram: short_period_abnc\nbase: short-period\n"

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
    (SP, ["config.actuator.size=3"], "config.actuator.size: unknown key"),
    (SP, ["config.actuator.position_min_deg=30"], "config.actuator.position_max_deg: must be >"),
    (SP, ["config.Gamma_q=-5"], "config.Gamma_q: must be > 0 (got -5)"),
    (SP, ["config.integral_gain=-0.5"], "config.integral_gain: must be >= 0 (got -0.5)"),
    (SP, ["config.controller.nn1.r=2"], "config.controller.nn1.r: must be in (0.0, 1.0) (got 2)"),
    (SP, ["config.controller.nn1.Omega=[-1]"], "config.controller.nn1.Omega: must be >= 0"),
    (SP, ["config.controller.nn1.eps_min=0.01"], "config.controller.nn1.eps_min: must be <= eps_max"),
    (SP, ["config.controller.nn1.n_max=-1"], "config.controller.nn1.n_max: must be >= 0 (got -1)"),
    (SP, ["config.controller.nn1.n_inputs=5"], "config.controller.nn1.n_inputs: unknown key"),
    (SP, ["config.controller.nn1.n_mx=3"], "config.controller.nn1.n_mx: unknown key (did you mean 'n_max'?)"),
    (SP, ["config.controller=!Pid {}"], "config.controller: unknown type tag !Pid; one of !Abnc, !Ndi"),
    (SP, ["config.nn1.n_max=3"], "config.nn1: unknown key"),
    (SP, ["config.windows.settle_s=-1"], "config.windows.settle_s: must be >= 0 (got -1)"),
    (SP, ["duration_s"], "--set 'duration_s': expected KEY=VALUE"),
    (SP, ["=5"], "the key is empty"),
    (SP, ["diagram=manipulator"], "diagram: cannot be overridden"),
    (SP, ["base=short-period-ndi"], "base: cannot be overridden"),
    ("short-perod", [], "unknown scenario 'short-perod' (did you mean 'short-period'?)"),
    # the duration limit, and one wording for every non-finite number (scalar, list, 1e400)
    (SP, ["duration_s=1e12"], "duration_s: must be <= 100000 s (the longest run accepted"),
    (SP, ["duration_s=100001"], "duration_s: must be <= 100000 s"),
    (SP, ["duration_s=1e400"], "duration_s: must be > 0 and finite (got inf)"),
    (SP, ["check_interval_s=nan"], "check_interval_s: must be > 0 and finite (got nan)"),
    (SP, ["config.initial_alpha_deg=1e400"], "config.initial_alpha_deg: must be finite (got inf)"),
    (SP, ["config.initial_alpha_deg=-inf"], "config.initial_alpha_deg: must be finite (got -inf)"),
    (SP, ["config.controller.nn1.Omega=[inf]"], "config.controller.nn1.Omega: must be finite (got [inf])"),
    (SP, ["config.controller.nn1.Omega=[nan]"], "config.controller.nn1.Omega: must be finite (got [nan])"),
    (SP, ["config.controller.nn1.Omega=[1e400]"], "config.controller.nn1.Omega: must be finite (got [inf])"),
    (SP, ["config.plant.A=[[0.1, inf], [0.2, 0.3]]"], "config.plant.A: must be finite"),
    (SP, ["config.controller.nn1.n_max=1e400"], "config.controller.nn1.n_max: expected a whole number, got '1e400'"),
    (SP, ["integrator.start_time=1"], "integrator.start_time: must be 0 (runs start at t = 0) (got 1)"),
    (SP, ["integrator.target_realtime_rate=-1"], "integrator.target_realtime_rate: must be >= 0 and finite"),
    (SP, ["config.nn1=5"], "config.nn1: unknown key"),
    (SP, ["config.failures=5"], "config.failures: expected a list of"),
    (SP, ["config.failures[0]=5"], "config.failures[0]: expected a mapping"),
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


_yaml = write_yaml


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
    ("number.yaml", "5\n", "number.yaml: expected a mapping of scenario keys"),
    ("empty.yaml", "", "empty.yaml: the file is empty"),
    ("blank.yaml", "\n   \n\n", "blank.yaml: the file is empty"),
    ("comments.yaml", "# only a comment\n", "comments.yaml: the file holds no keys (only comments)"),
    ("latin1.yaml", "diagram: short_period_abnc\ndescription: café\n".encode("latin-1"),
     "latin1.yaml: not UTF-8 text (byte 0xe9 on line 2); save the file as UTF-8"),
    ("utf16.yaml", "diagram: short_period_abnc\n".encode("utf-16"), "utf16.yaml: not UTF-8 text (byte 0xff on line 1)"),
    ("big.yaml", f"{BASE_SP}duration_s: 1e400\n", "duration_s: must be > 0 and finite (got inf)"),
    ("long.yaml", f"{BASE_SP}duration_s: 1.0e12\n", "duration_s: must be <= 100000 s"),
    ("scalar_inf.yaml", f"{BASE_SP}config: {{initial_alpha_deg: inf}}\n",
     "config.initial_alpha_deg: must be finite (got inf)"),
    ("scalar_dotinf.yaml", f"{BASE_SP}config: {{initial_alpha_deg: .inf}}\n",
     "config.initial_alpha_deg: must be finite (got inf)"),
    ("list_inf.yaml", f"{BASE_SP}config: {{controller: {{nn1: {{Omega: [inf]}}}}}}\n",
     "config.controller.nn1.Omega: must be finite (got [inf])"),
    ("list_nan.yaml", f"{BASE_SP}config: {{controller: {{nn1: {{Omega: [.nan]}}}}}}\n",
     "config.controller.nn1.Omega: must be finite (got [nan])"),
    ("list_big.yaml", f"{BASE_SP}config: {{controller: {{nn1: {{Omega: [1e400]}}}}}}\n",
     "config.controller.nn1.Omega: must be finite (got [inf])"),
    ("base_unknown.yaml", "diagram: short_period_abnc\nbase: short-perod\n",
     "unknown scenario 'short-perod' (did you mean 'short-period'?)"),
    ("base_family.yaml", "diagram: manipulator\nbase: short-period\n",
     "base_family.yaml: base: 'short-period' is a 'short_period_abnc' scenario, this one is 'manipulator'"),
]


@pytest.mark.parametrize("name,text,expected", FILE_CASES, ids=[c[0] for c in FILE_CASES])
def test_bad_yaml_file(name, text, expected, capsys, tmp_path):
    run_bad_file(capsys, tmp_path, name, text, expected)
    assert not (tmp_path / "o" / "metrics.json").exists()


def test_base_cycle_and_missing_file(capsys, tmp_path):
    a = _yaml(tmp_path, "a.yaml", "diagram: short_period_abnc\nbase: a\n")
    _check_one_line(capsys, cli.main(["show", a]), "a.yaml: base: 'a' makes a cycle (a.yaml -> a.yaml)")
    _check_one_line(capsys, cli.main(["run", str(tmp_path / "none.yaml")]), "none.yaml: no such scenario file")


def test_two_file_base_cycle_is_named(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _yaml(tmp_path, "a.yaml", "diagram: short_period_abnc\nbase: b.yaml\n")
    _yaml(tmp_path, "b.yaml", "diagram: short_period_abnc\nbase: a.yaml\n")
    _check_one_line(capsys, cli.main(["show", "a.yaml"]),
                    "b.yaml: base: 'a.yaml' makes a cycle (a.yaml -> b.yaml -> a.yaml)")
    _check_one_line(capsys, cli.main(["run", "b.yaml", "--out", "o"]),
                    "a.yaml: base: 'b.yaml' makes a cycle (b.yaml -> a.yaml -> b.yaml)")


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
    assert p.stdout.startswith("paper 000")          # the first line of the grouped list
    assert "Traceback" not in p.stderr and "BrokenPipe" not in p.stderr, p.stderr


# ---------------------------------------------------------------- options of run / diagram
OPTION_CASES = [
    (["run", SP, "--out", ""], "--out: the folder name is empty (leave --out out for out/short-period)"),
    (["run", SP, "--out", "  "], "--out: the folder name is empty"),
    (["diagram", SP, "--out", ""], "--out: the folder name is empty"),
    (["diagram", SP, "--depth", "0"], "--depth: must be >= 1 (got 0"),
    (["diagram", SP, "--depth", "-1"], "--depth: must be >= 1 (got -1"),
    (["show", "nowhere/none.yaml"], "nowhere/none.yaml: no such scenario file"),
    (["diagram", SP, "--set", "config.nn1.n_max=3"], "config.nn1: unknown key"),
]


@pytest.mark.parametrize("argv,expected", OPTION_CASES, ids=[" ".join(c[0]) for c in OPTION_CASES])
def test_bad_option(argv, expected, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _check_one_line(capsys, cli.main(argv), expected)
    assert not (tmp_path / "out").exists()              # nothing written in the default folder


# ---------------------------------------------------------------- exit codes: bugs are not input
def _internal(capsys, rc, text):
    err = capsys.readouterr().err
    assert rc == 1, err
    assert "Traceback (most recent call last)" in err, err
    last = err.strip().splitlines()[-1]
    assert last.startswith("neuroadapt: internal error: ") and text in last, err
    assert "neuroadapt: error:" not in err


def _family(name="short_period_abnc"):
    from neuroadapt.scenarios import families
    return families.load(name)


def test_a_bug_inside_the_build_is_an_internal_error(capsys, tmp_path, monkeypatch):
    def build(config, seed):
        raise ValueError("shapes (2,) and (3,) not aligned")   # numpy's words, a bug
    monkeypatch.setattr(_family(), "build", build)
    _internal(capsys, cli.main(["run", SP, "--quiet", "--out", str(tmp_path)]),
              "ValueError: shapes (2,) and (3,) not aligned")


def test_a_parameter_check_inside_the_build_is_bad_input(capsys, tmp_path, monkeypatch):
    from neuroadapt.params import check_positive

    def build(config, seed):
        check_positive("tau_s", -0.05)                 # a block's validated() copy refuses it
    monkeypatch.setattr(_family(), "build", build)
    _check_one_line(capsys, cli.main(["run", SP, "--quiet", "--out", str(tmp_path)]),
                    "config: tau_s: must be > 0 (got -0.05)")


def test_a_bug_after_the_simulation_is_an_internal_error(capsys, tmp_path, monkeypatch):
    from neuroadapt.scenarios import artifacts

    def metrics(scenario, data):
        raise ValueError("array of sample points is empty")
    monkeypatch.setattr(artifacts, "run_metrics", metrics)
    _internal(capsys, cli.main(["run", SP, "--quiet", "--set", "duration_s=1", "--out", str(tmp_path)]),
              "ValueError: array of sample points is empty")


def test_a_key_error_in_a_family_is_an_internal_error(capsys, tmp_path, monkeypatch):
    def build(config, seed):
        return {}["plant"]
    monkeypatch.setattr(_family(), "build", build)
    _internal(capsys, cli.main(["diagram", SP, "--out", str(tmp_path)]), "KeyError: 'plant'")


# ---------------------------------------------------------------- campaigns
CAMPAIGN = """\
description: "bad-input catalogue: a small valid campaign, edited by each case"
base: manipulator-nominal
set: [duration_s=0.3, check_interval_s=0.1]
controllers:
  - {name: nominal}
  - {name: rbf, scenario: manipulator-rbf}
vary:
  - {name: model_scale, keys: [config.model_scale], values: [0.4, 0.8]}
  - {name: d, keys: [config.disturbance.d1], distribution: !Uniform {min: 0.5, max: 3.0}}
  - {name: k, keys: [config.disturbance.d2], values: [1, 2]}
metrics: ["joint_rms_error_rad[0]", settle_time_s]
success: {metric: settle_time_s, max: 15.0}
envelope:
  - {x: model_scale, y: d, metric: success, by: k}
"""

# (replace this, by that, expected text after "c.yaml: ")
CAMPAIGN_CASES = [
    # names of metrics and varied quantities, checked before anything runs
    ("settle_time_s]", "settle_tim_s]",
     "metrics[1]: unknown metric 'settle_tim_s' (did you mean 'settle_time_s'?)"),
    ('"joint_rms_error_rad[0]"', '"joint_rms_eror_rad[0]"',
     "metrics[0]: unknown metric 'joint_rms_eror_rad[0]' (did you mean 'joint_rms_error_rad[0]'?)"),
    ('"joint_rms_error_rad[0]"', "settle_time", "metrics[0]: unknown metric 'settle_time'"),
    ("metric: settle_time_s,", "metric: settle_time,",
     "success.metric: unknown metric 'settle_time' (did you mean 'settle_time_s'?)"),
    ("metric: success, by", "metric: joint_rms, by",
     "envelope[0].metric: unknown metric 'joint_rms' (did you mean 'joint_rms_error_rad'?)"),
    ("{x: model_scale,", "{x: model_scal,", "envelope[0].x: unknown varied name 'model_scal' (did you mean 'model_scale'?)"),
    ("y: d,", "y: dd,", "envelope[0].y: unknown varied name 'dd'"),
    ("by: k}", "by: kk}", "envelope[0].by: unknown varied name 'kk'"),
    ("y: d, metric: success, by: k", "y: k, metric: success, by: d", "envelope[0].by: 'd' is drawn from a distribution"),
    ("y: d,", "y: model_scale,", "envelope[0].y: must differ from x ('model_scale'): a map needs two varied names"),
    # values of the campaign itself
    ("values: [0.4, 0.8]", "values: [0.4, inf]", "vary[0].values: must be finite (got [0.4, inf])"),
    ("values: [0.4, 0.8]", "values: [0.4, 1e400]", "vary[0].values: must be finite (got [0.4, inf])"),
    ("values: [0.4, 0.8]", "values: [0.4, .nan]", "vary[0].values: must be finite (got [0.4, nan])"),
    ("min: 0.5, max: 3.0", "min: 3.0, max: 0.5", "vary[1].distribution: must be !Uniform with min <= max (got min 3, max 0.5)"),
    ("min: 0.5, max: 3.0", "min: 0.5, max: .inf", "vary[1].distribution: must be finite min and max (got min 0.5, max inf)"),
    ("!Uniform", "!Unifrm", "vary[1].distribution: expected one of !Uniform, !Gaussian, !UniformDiscrete, !Deterministic, got tag !Unifrm (did you mean !Uniform?)"),
    ("keys: [config.model_scale]", "keys: []", "vary[0].keys: missing"),
    ("{name: k, keys: [config.disturbance.d2], values: [1, 2]}", "{name: k, keys: [config.disturbance.d2]}",
     "vary[2].values: needs exactly one of values, choices, distribution"),
    ("{name: k, keys: [config.disturbance.d2], values: [1, 2]}",
     "{name: k, keys: [config.disturbance.d2], offset: [1], choices: ['1', '2']}",
     "vary[2].offset: applies to numbers (values or a distribution), not to choices"),
    ("!Uniform {min: 0.5, max: 3.0}", "!Gaussian {mean: 1.0, stddev: -1}",
     "vary[1].distribution: must be !Gaussian with stddev >= 0 (got -1)"),
    ("!Uniform {min: 0.5, max: 3.0}", "!UniformDiscrete {values: []}",
     "vary[1].distribution: must be !UniformDiscrete with at least one value"),
    ("values: [0.4, 0.8]}", "values: [0.4, 0.8], choices: [a]}", "vary[0].choices: needs exactly one of values, choices, distribution (got values, choices)"),
    ("{name: k, keys: [config.disturbance.d2], values: [1, 2]}",
     "{name: k, keys: [config.disturbance.d2], scale: [1, 2], values: [1, 2]}", "vary[2].scale: must have one number per key (1), got 2"),
    ("{name: k,", "{name: status,", "vary[2].name: 'status' is a column of the results table"),
    ("{name: k,", "{name: d,", "vary[2].name: duplicate varied name 'd'"),
    ("{name: rbf, scenario", "{name: nominal, scenario", "controllers[1].name: duplicate controller 'nominal'"),
    ("{name: rbf, scenario", "{scenario", "controllers[1].name: missing"),
    ("metrics:", "num_samples: 0\nmetrics:", "num_samples: must be >= 1 (got 0)"),
    ("metrics:", "random_seed: -1\nmetrics:", "random_seed: must be >= 0 (got -1)"),
    ("metrics:", "num_samples: many\nmetrics:", "num_samples: expected a whole number, got 'many'"),
    ("success: {metric: settle_time_s, max: 15.0}", "success: {metric: settle_time_s, max: .nan}", "success.max: must be finite (got nan)"),
    ("success:", "sucess:", "sucess: unknown key (did you mean 'success'?)"),
    ("base: manipulator-nominal\n", "", "base: missing (the scenario every sample starts from)"),
    # what the samples set, named by the campaign field it came from
    ("base: manipulator-nominal", "base: manipulator-nominl", "base: sample 0"),
    ("scenario: manipulator-rbf", "scenario: manipulator-rbff", "controllers[1].scenario: sample 1"),
    ("keys: [config.model_scale]", "keys: [config.model_scal]", "vary[0].keys[0] (model_scale): sample 0"),
    ("set: [duration_s=0.3,", "set: [duration_s=1e12,", "set[0]: sample 0 (controller nominal"),
    ("set: [duration_s=0.3,", "set: [duration_s=0.3, duration=3,", "set[1]: sample 0"),
    ("{name: nominal}", "{name: nominal, set: [config.model_scal=1]}", "controllers[0].set[0]: sample 0"),
]


@pytest.mark.parametrize("old,new,expected", CAMPAIGN_CASES, ids=[c[2][:40] for c in CAMPAIGN_CASES])
def test_bad_campaign(old, new, expected, capsys, tmp_path):
    assert old in CAMPAIGN
    path = _yaml(tmp_path, "c.yaml", CAMPAIGN.replace(old, new, 1))
    _check_one_line(capsys, cli.main(["campaign", path, "--out", str(tmp_path / "o")]),
                    f"c.yaml: {expected}")
    assert not (tmp_path / "o").exists()                 # nothing ran, nothing was written


def test_the_catalogue_campaign_itself_is_valid(tmp_path):
    from neuroadapt.campaigns import expand as ex
    from neuroadapt.campaigns.spec import load_campaign

    c = load_campaign(_yaml(tmp_path, "c.yaml", CAMPAIGN))
    samples = ex.expand(c)
    assert len(samples) == 2 * 2 * 2
    ex.check_samples(c, samples)                         # the cases above fail by their edit only


CAMPAIGN_FILE_CASES = [
    ("empty.yaml", "", "empty.yaml: the file is empty"),
    ("latin1.yaml", "description: café\nbase: short-period\n".encode("latin-1"), "latin1.yaml: not UTF-8 text"),
    ("list.yaml", "- base\n", "list.yaml: expected a mapping"),
    ("syntax.yaml", "base: [short-period\n", "syntax.yaml: not valid YAML"),
    ("dup.yaml", "base: short-period\nbase: short-period-ndi\n", "dup.yaml: line 2: duplicate key 'base'"),
    ("vary.yaml", "base: short-period\nvary: 5\n", "vary.yaml: vary: expected a list of varied entries"),
]


@pytest.mark.parametrize("name,text,expected", CAMPAIGN_FILE_CASES, ids=[c[0] for c in CAMPAIGN_FILE_CASES])
def test_bad_campaign_file(name, text, expected, capsys, tmp_path):
    path = _yaml(tmp_path, name, text)
    _check_one_line(capsys, cli.main(["campaign", path, "--out", str(tmp_path / "o")]), expected)
    assert not (tmp_path / "o").exists()


CAMPAIGN_OPTION_CASES = [
    (["--workers", "0"], "--workers: must be >= 1 (got 0)"),
    (["--samples", "0"], "--samples: must be >= 1 (got 0)"),
    (["--out", ""], "--out: the folder name is empty"),
]


@pytest.mark.parametrize("options,expected", CAMPAIGN_OPTION_CASES, ids=[c[1][:20] for c in CAMPAIGN_OPTION_CASES])
def test_bad_campaign_option(options, expected, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    path = _yaml(tmp_path, "c.yaml", CAMPAIGN)
    _check_one_line(capsys, cli.main(["campaign", path] + options), expected)
    assert not (tmp_path / "out").exists()


def test_unknown_campaign_name(capsys):
    _check_one_line(capsys, cli.main(["campaign", "short-period-envelop"]),
                    "unknown campaign 'short-period-envelop' (did you mean 'short-period-envelope'?)")


def test_unreachable_scheduler_is_one_line_and_leaves_nothing(capsys, tmp_path, monkeypatch):
    pytest.importorskip("dask.distributed")
    from neuroadapt.campaigns import execute
    monkeypatch.setattr(execute, "CONNECT_TIMEOUT", "1s")
    path = _yaml(tmp_path, "c.yaml", CAMPAIGN)
    _check_one_line(capsys, cli.main(["campaign", path, "--out", str(tmp_path / "o"),
                                      "--scheduler", "tcp://127.0.0.1:9"]),
                    "--scheduler tcp://127.0.0.1:9: cannot connect to a Dask scheduler there")
    assert not (tmp_path / "o").exists()                 # no progress bar, no empty journal.jsonl


def test_scheduler_without_dask_names_the_extra(capsys, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "dask", None)        # import dask fails as if not installed
    monkeypatch.setitem(sys.modules, "dask.distributed", None)
    path = _yaml(tmp_path, "c.yaml", CAMPAIGN)
    _check_one_line(capsys, cli.main(["campaign", path, "--out", str(tmp_path / "o"),
                                      "--scheduler", "local"]),
                    "--scheduler local: needs the optional Dask extra, which is not installed: "
                    "pip install 'neuroadapt[campaigns]'")
    assert not (tmp_path / "o").exists()


def test_catalogue_is_large_enough():
    campaign = (len(CAMPAIGN_CASES) + len(CAMPAIGN_FILE_CASES) + len(CAMPAIGN_OPTION_CASES) + 3)
    assert campaign >= 12
    assert len(CASES) + len(FILE_CASES) + len(OPTION_CASES) + campaign >= 100
