"""stacked_gain: y = D [u_1; u_2] as a Diagram, ports by name, one number by hand."""
import numpy as np
import pytest

from neuroadapt.systems.stacked_gain import StackedGain


def _eval(block, inputs):
    ctx = block.CreateDefaultContext()
    for name, value in inputs.items():
        block.GetInputPort(name).FixValue(ctx, value)
    return block.GetOutputPort("y").Eval(ctx)


def test_stacks_in_the_given_order_and_applies_the_matrix():
    d = np.array([[1.0, 2.0, 3.0], [0.0, -1.0, 4.0]])
    blk = StackedGain([("a", 1), ("b", 2)], d, "y", export_order=["b", "a"])
    assert blk.num_input_ports() == 2 and blk.num_output_ports() == 1
    assert blk.get_input_port(0).get_name() == "b"      # declared in export order
    assert blk.GetInputPort("a").size() == 1 and blk.GetInputPort("b").size() == 2
    assert blk.GetOutputPort("y").size() == 2
    # by hand: [1*5 + 2*(-1) + 3*2, 0*5 - 1*(-1) + 4*2] = [9, 9]
    np.testing.assert_allclose(_eval(blk, {"a": [5.0], "b": [-1.0, 2.0]}), [9.0, 9.0])
    assert blk.HasDirectFeedthrough(0, 0) and blk.HasDirectFeedthrough(1, 0)


def test_bad_shapes_are_refused():
    with pytest.raises(ValueError, match="matrix: must have 3 columns"):
        StackedGain([("a", 1), ("b", 2)], np.ones((2, 4)), "y")
    with pytest.raises(ValueError, match="distinct"):
        StackedGain([("a", 1), ("a", 2)], np.ones((2, 3)), "y")
    with pytest.raises(ValueError, match="export_order"):
        StackedGain([("a", 1), ("b", 2)], np.ones((2, 3)), "y", export_order=["a"])


def test_the_default_is_the_identity_on_one_signal():
    blk = StackedGain()
    ctx = blk.CreateDefaultContext()
    blk.GetInputPort("u").FixValue(ctx, [2.5])
    np.testing.assert_allclose(blk.GetOutputPort("y").Eval(ctx), [2.5])
