"""History-buffer delay block: exactly the value tau ago at the buffer's sample instants."""
import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, Integrator, LogVectorOutput

from neuroadapt.systems.helicopter.delay import HistoryDelay, HistoryDelayParams


def test_ports_and_sizes():
    d = HistoryDelay(HistoryDelayParams(size=3, delays_s=[0.1, 0.3], sample_period_s=0.005))
    assert d.GetInputPort("signal").size() == 3
    assert d.GetOutputPort("delayed").size() == 6


def test_returns_the_value_tau_ago():
    b = DiagramBuilder()
    src = b.AddSystem(ConstantVectorSource([1.0, -2.0]))
    ramp = b.AddSystem(Integrator(2))            # signal(t) = [t, -2 t]
    b.Connect(src.get_output_port(), ramp.get_input_port())
    d = b.AddSystem(HistoryDelay(HistoryDelayParams(size=2, delays_s=[0.1, 0.3],
                                                    sample_period_s=0.005)))
    b.Connect(ramp.get_output_port(), d.GetInputPort("signal"))
    diagram = b.Build()
    sim = Simulator(diagram)
    ctx = sim.get_mutable_context()
    dctx = d.GetMyContextFromRoot(ctx)
    for t_end in (0.05, 0.2, 0.5, 0.755):
        sim.AdvanceTo(t_end)
        # the last buffer update happened at the last sample instant t_k < t_end
        t_k = round(t_end / 0.005) * 0.005 - 0.005
        out = d.GetOutputPort("delayed").Eval(dctx)
        exp1 = max(t_k - 0.1, 0.0)
        exp3 = max(t_k - 0.3, 0.0)
        assert np.allclose(out, [exp1, -2 * exp1, exp3, -2 * exp3], atol=1e-9), (t_end, out)


def test_bad_parameters():
    with pytest.raises(ValueError, match=r"delays_s\[1\]"):
        HistoryDelay(HistoryDelayParams(delays_s=[0.1, 0.1234], sample_period_s=0.005))
    with pytest.raises(ValueError, match="sample_period_s"):
        HistoryDelay(HistoryDelayParams(sample_period_s=0.0))
