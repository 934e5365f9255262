"""sliding: the crane's sliding variable (6), a StackedGain of [reference; state]."""
import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from neuroadapt.systems.crane.sliding import (CraneSlidingVariable, DisturbanceFeatures,
                                              SlidingParams, sliding_variable)
from tests.systems.crane.helpers import REF, X


def test_sliding_variable_block_matches_eq_6():
    sp = SlidingParams()
    b = DiagramBuilder()
    blk = b.AddSystem(CraneSlidingVariable(sp))
    assert blk.GetInputPort("state").size() == 10
    assert blk.GetInputPort("reference").size() == 9
    assert blk.GetOutputPort("sliding").size() == 3
    ctx = blk.CreateDefaultContext()
    blk.GetInputPort("state").FixValue(ctx, X)
    blk.GetInputPort("reference").FixValue(ctx, REF)
    ea = X[:3] - REF[:3]
    eda = X[5:8] - REF[3:6]
    expect = eda + np.array([0.9, 1.0, 1.1]) * ea + np.array([-2 * X[3], -4 * X[4], 0.0])
    assert np.allclose(blk.GetOutputPort("sliding").Eval(ctx), expect)
    assert np.allclose(sliding_variable(sp, X, REF), expect)
    with pytest.raises(ValueError, match="lambda_per_s"):
        CraneSlidingVariable(SlidingParams(lambda_per_s=[0.9, -1.0, 1.1]))


def test_disturbance_features_are_s_and_the_axis_velocity():
    sp = SlidingParams()
    blk = DisturbanceFeatures(sp)
    assert blk.GetInputPort("state").size() == 10 and blk.GetInputPort("reference").size() == 9
    ctx = blk.CreateDefaultContext()
    blk.GetInputPort("state").FixValue(ctx, X)
    blk.GetInputPort("reference").FixValue(ctx, REF)
    s = sliding_variable(sp, X, REF)
    expect = np.array([s[0], X[5], s[1], X[6], s[2], X[7]])
    np.testing.assert_allclose(blk.GetOutputPort("features").Eval(ctx), expect, atol=1e-14)
