"""The RBV's RCS moment generator (systems/rbv/rcs.py): saturation before a first-order lag."""
import math

import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from neuroadapt.systems.rbv.rcs import RcsActuator, RcsParams


def test_rcs_lag_and_saturation():
    rcs = RcsActuator(RcsParams())
    assert rcs.GetInputPort("command").size() == 3 and rcs.GetOutputPort("moment").size() == 3
    b = DiagramBuilder()
    r = b.AddSystem(rcs)
    c = b.AddSystem(ConstantVectorSource([1.0e6, 9.0e6, -9.0e6]))
    b.Connect(c.get_output_port(), r.GetInputPort("command"))
    sim = Simulator(b.Build())
    sim.get_mutable_integrator().set_target_accuracy(1e-9)
    sim.AdvanceTo(0.05)
    m = r.GetOutputPort("moment").Eval(r.GetMyContextFromRoot(sim.get_context()))
    f = 1 - math.exp(-1)                      # one time constant: 1 - e^-1 of the limited command
    assert m == pytest.approx([1.0e6 * f, 5.0e6 * f, -3.0e6 * f], rel=1e-4)


def test_bad_parameters_name_the_field():
    with pytest.raises(ValueError, match="max_moment_Nm"):
        RcsActuator(RcsParams(max_moment_Nm=[1.0, 2.0]))
