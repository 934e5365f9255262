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
