"""saturation: u = sat(v), the 15 N actuator limit."""
import numpy as np
import pytest

from neuroadapt.systems.crane.saturation import ForceSaturation, SaturationParams


def test_saturation_clips_each_force():
    sat = ForceSaturation(SaturationParams(u_max_N=15.0))
    ctx = sat.CreateDefaultContext()
    sat.GetInputPort("command").FixValue(ctx, [20.0, -3.0, -40.0])
    assert np.allclose(sat.GetOutputPort("force").Eval(ctx), [15.0, -3.0, -15.0])
    with pytest.raises(ValueError, match="u_max_N"):
        ForceSaturation(SaturationParams(u_max_N=0.0))


def test_the_size_is_the_diagrams():
    sat = ForceSaturation(SaturationParams(u_max_N=2.0), size=2)
    assert sat.GetInputPort("command").size() == 2 and sat.GetOutputPort("force").size() == 2
    ctx = sat.CreateDefaultContext()
    sat.GetInputPort("command").FixValue(ctx, [-3.0, 1.0])
    np.testing.assert_allclose(sat.GetOutputPort("force").Eval(ctx), [-2.0, 1.0])
