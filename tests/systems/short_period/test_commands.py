"""Pulse train and its first-order filter."""
import math

import numpy as np
import pytest

from neuroadapt.params import validated
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput

from neuroadapt.systems.short_period.commands import FilteredPulseCommand, PulseTrain, PulseTrainParams


def test_pulse_levels_switch_at_segment_boundaries():
    p = PulseTrainParams(levels_deg=(2.0, 0.0, -2.0, 0.0), segment_s=10.0)
    pt = PulseTrain(p)
    assert pt.GetOutputPort("level").size() == 1
    sim = Simulator(pt)
    ctx = sim.get_mutable_context()
    for t, lev in ((5.0, 2.0), (15.0, 0.0), (25.0, -2.0), (35.0, 0.0), (45.0, 2.0)):
        sim.AdvanceTo(t)
        assert math.degrees(pt.GetOutputPort("level").Eval(ctx)[0]) == pytest.approx(lev)
    assert pt.level_at(20.0) == pytest.approx(math.radians(-2.0))


def test_filtered_command_is_the_analytic_first_order_response():
    p = PulseTrainParams(levels_deg=(2.0, 0.0), segment_s=10.0, filter_bandwidth_rad_s=2.5)
    b = DiagramBuilder()
    cmd = b.AddSystem(FilteredPulseCommand(p))
    log = LogVectorOutput(cmd.GetOutputPort("command"), b, 0.01)
    sim = Simulator(b.Build())
    sim.get_mutable_integrator().set_target_accuracy(1e-9)
    sim.AdvanceTo(12.0)
    lg = log.FindLog(sim.get_context())
    t, y = lg.sample_times(), lg.data()[0]
    a = math.radians(2.0)
    ref = np.where(t < 10.0, a * (1 - np.exp(-2.5 * t)),
                   a * (1 - math.exp(-25.0)) * np.exp(-2.5 * (t - 10.0)))
    np.testing.assert_allclose(y, ref, atol=1e-7)


@pytest.mark.parametrize("kw,field", [(dict(segment_s=0.0), "segment_s"),
                                      (dict(filter_bandwidth_rad_s=-2.5), "filter_bandwidth_rad_s"),
                                      (dict(levels_deg=()), "levels_deg")])
def test_bad_parameters_name_the_field(kw, field):
    with pytest.raises(ValueError, match=field):
        validated(PulseTrainParams(**kw))
