"""Actuator lag / rate / position limits and failure injection."""
import math

import numpy as np
import pytest

from neuroadapt.params import validated
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput, Sine

from neuroadapt.systems.actuators import Actuator, ActuatorParams, FailureSpec, SurfaceFailure


def _run(params, command, T, failures=(), x0=None, source=None):
    size = len(np.atleast_1d(command))
    b = DiagramBuilder()
    act = b.AddSystem(Actuator(params, size))
    fail = b.AddSystem(SurfaceFailure(size, failures))
    src = source or ConstantVectorSource(np.atleast_1d(command))
    b.AddSystem(src)
    b.Connect(src.get_output_port(), act.GetInputPort("command"))
    b.Connect(act.GetOutputPort("position"), fail.GetInputPort("position"))
    log = LogVectorOutput(fail.GetOutputPort("effective_position"), b, 0.001)
    d = b.Build()
    sim = Simulator(d)
    sim.get_mutable_integrator().set_target_accuracy(1e-8)
    if x0 is not None:
        act.set_position(act.GetMyMutableContextFromRoot(sim.get_mutable_context()), x0)
    sim.AdvanceTo(T)
    lg = log.FindLog(sim.get_context())
    return lg.sample_times(), lg.data(), act, fail, sim


def test_ports_and_sizes():
    a = Actuator(ActuatorParams(), 3)
    assert a.GetInputPort("command").size() == 3
    assert a.GetOutputPort("position").size() == 3
    f = SurfaceFailure(3, ())
    assert f.GetInputPort("position").size() == 3
    assert f.GetOutputPort("effective_position").size() == 3


def test_step_reaches_63_percent_at_tau():
    p = ActuatorParams(tau_s=0.05, rate_limit_deg_s=1e6)
    step = math.radians(2.0)
    t, y, *_ = _run(p, [step], 0.2)
    i = np.argmin(np.abs(t - 0.05))
    assert y[0, i] / step == pytest.approx(1 - math.exp(-1), abs=2e-3)
    assert y[0, -1] / step == pytest.approx(1 - math.exp(-4), abs=2e-3)


def test_rate_limited_ramp_has_the_limit_slope():
    p = ActuatorParams(tau_s=0.05, rate_limit_deg_s=60.0)
    t, y, *_ = _run(p, [math.radians(20.0)], 0.2)     # (20 deg)/tau >> 60 deg/s
    m = (t > 0.02) & (t < 0.15)
    slope = np.polyfit(t[m], y[0, m], 1)[0]
    assert math.degrees(slope) == pytest.approx(60.0, rel=1e-3)


def test_position_limit_holds():
    p = ActuatorParams(tau_s=0.05, rate_limit_deg_s=1e6, position_max_deg=25.0)
    t, y, *_ = _run(p, [math.radians(40.0)], 1.0)
    assert math.degrees(y[0].max()) == pytest.approx(25.0, abs=1e-3)
    assert math.degrees(y[0].max()) <= 25.0 + 1e-9


@pytest.mark.parametrize("mode", ["hardover", "stuck", "loss"])
def test_failure_starts_exactly_at_tf(mode):
    p = ActuatorParams(tau_s=0.05, rate_limit_deg_s=1e6)
    t_f = 0.3
    f = FailureSpec(surface=0, time_s=t_f, mode=mode, position_deg=-10.0, effectiveness=0.4)
    src = Sine(np.full(2, 0.1), np.full(2, 3.0), np.zeros(2))
    b = DiagramBuilder()
    act = b.AddSystem(Actuator(p, 2))
    fail = b.AddSystem(SurfaceFailure(2, (f,)))
    b.AddSystem(src)
    b.Connect(src.get_output_port(0), act.GetInputPort("command"))
    b.Connect(act.GetOutputPort("position"), fail.GetInputPort("position"))
    d = b.Build()
    sim = Simulator(d)
    ctx = sim.get_mutable_context()
    fctx = fail.GetMyContextFromRoot(ctx)
    actx = act.GetMyContextFromRoot(ctx)
    sim.AdvanceTo(t_f - 1e-9)
    pos_before = act.GetOutputPort("position").Eval(actx).copy()
    np.testing.assert_allclose(fail.GetOutputPort("effective_position").Eval(fctx), pos_before)
    # Drake applies the updates of time t_f when it leaves t_f: look just after it.
    sim.AdvanceTo(t_f + 1e-9)
    y = fail.GetOutputPort("effective_position").Eval(fctx)
    pos = act.GetOutputPort("position").Eval(actx)
    expected = {"hardover": math.radians(-10.0), "stuck": pos_before[0], "loss": 0.4 * pos[0]}[mode]
    assert y[0] == pytest.approx(expected, abs=1e-8)
    assert y[1] == pytest.approx(pos[1])                  # the healthy surface is untouched
    held = y[0]
    sim.AdvanceTo(t_f + 0.2)
    y2 = fail.GetOutputPort("effective_position").Eval(fctx)
    pos2 = act.GetOutputPort("position").Eval(actx)
    if mode == "loss":
        assert y2[0] == pytest.approx(0.4 * pos2[0])
    else:
        assert y2[0] == held                               # held, while the actuator moves on
        assert abs(pos2[0] - pos[0]) > 1e-3


@pytest.mark.parametrize("kw,field", [(dict(tau_s=-0.05), "tau_s"),
                                      (dict(rate_limit_deg_s=0.0), "rate_limit_deg_s"),
                                      (dict(position_min_deg=30.0), "position_max_deg")])
def test_bad_actuator_parameters_name_the_field(kw, field):
    with pytest.raises(ValueError, match=field):
        validated(ActuatorParams(**kw))


def test_size_is_the_diagrams_and_checked():
    with pytest.raises(ValueError, match="size: must be >= 1"):
        Actuator(ActuatorParams(), 0)


@pytest.mark.parametrize("kw,field", [(dict(mode="broken"), "mode"),
                                      (dict(effectiveness=1.5), "effectiveness"),
                                      (dict(time_s=-1.0), "time_s")])
def test_bad_failure_spec_names_the_field(kw, field):
    with pytest.raises(ValueError, match=field):
        validated(FailureSpec(**kw))


def test_failure_on_a_missing_surface_is_an_error():
    with pytest.raises(ValueError, match="surface"):
        SurfaceFailure(2, (FailureSpec(surface=2),))
