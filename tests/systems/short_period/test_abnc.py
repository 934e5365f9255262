"""AbncStage: eqs. (5)-(6), linear-inversion scaling, integral term."""
import numpy as np
import pytest

from neuroadapt.params import validated
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from neuroadapt.systems.short_period.abnc import AbncStage, AbncStageParams


def _stage(**kw):
    base = dict(n_tracked=1, n_feedback=2, Gamma=(4.0,), v_scale=(0.5,),
                feedback_scale=(2.0, -3.0), period_s=0.02)
    base.update(kw)
    return AbncStage(AbncStageParams(**base), name="stage")


def _wire(stage, x, xd, fb):
    b = DiagramBuilder()
    b.AddSystem(stage)
    for port, val in (("measured", x), ("desired", xd), ("feedback", fb)):
        b.Connect(b.AddSystem(ConstantVectorSource(np.atleast_1d(val))).get_output_port(),
                  stage.GetInputPort(port))
    return b.Build()


def test_ports_and_sizes():
    s = _stage()
    assert [s.GetInputPort(n).size() for n in ("measured", "desired", "feedback")] == [1, 1, 2]
    assert [s.GetOutputPort(n).size() for n in ("error", "pseudo_control", "network_input")] == [1, 1, 3]


def test_error_pseudo_control_and_scaled_inputs():
    s = _stage()
    d = _wire(s, 0.3, 0.1, [0.05, -0.2])
    ctx = s.GetMyContextFromRoot(d.CreateDefaultContext())
    e = 0.3 - 0.1
    assert s.GetOutputPort("error").Eval(ctx)[0] == pytest.approx(e)
    assert s.GetOutputPort("pseudo_control").Eval(ctx)[0] == pytest.approx(-4.0 * e)
    np.testing.assert_allclose(s.GetOutputPort("network_input").Eval(ctx),
                               [0.5 * -4.0 * e, 2.0 * 0.05, -3.0 * -0.2])


def test_integral_term_accumulates_e_dt():
    s = _stage(integral_gain=0.5)
    d = _wire(s, 0.3, 0.1, [0.0, 0.0])
    sim = Simulator(d)
    sim.AdvanceTo(0.1 - 1e-9)    # updates at 0, 0.02, ..., 0.08: five samples of e
    ctx = s.GetMyContextFromRoot(sim.get_context())
    e = 0.2
    assert s.GetOutputPort("error").Eval(ctx)[0] == pytest.approx(e + 0.5 * 5 * 0.02 * e)


@pytest.mark.parametrize("field,value", [("Gamma", (1.0, 2.0)), ("integral_gain", -1.0),
                                         ("period_s", -0.02), ("feedback_scale", (1.0,))])
def test_bad_parameters_name_the_field(field, value):
    kw = dict(n_tracked=1, n_feedback=2, Gamma=(1.0,), v_scale=(1.0,), feedback_scale=(1.0, 1.0))
    kw[field] = value
    with pytest.raises(ValueError, match=field):
        validated(AbncStageParams(**kw))
