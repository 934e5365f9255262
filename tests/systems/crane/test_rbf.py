"""rbf: the per-axis RBF networks and their adaptive law (Sec. 3.3-3.4)."""
import numpy as np
import pytest

from neuroadapt.systems.crane.rbf import AxisRbfNetwork, AxisRbfParams, RbfBank
from tests.systems.crane.helpers import RNG


def test_rbf_features_and_law_against_the_formulas():
    p = AxisRbfParams(input_scale=[0.5, 2.0], centres=[-1.0, 0.0, 1.0],
                      width=0.7, eta=3.0, sigma=0.1)
    bank = RbfBank(p, n_axes=3, n_inputs=2, period_s=0.01)
    assert bank.n_nodes == 9
    z = RNG.normal(size=6)
    h = bank.features(z)
    for i in range(3):
        zi = z[2 * i:2 * i + 2] / np.array([0.5, 2.0])
        for n, (c1, c2) in enumerate([(a, b) for a in (-1, 0, 1) for b in (-1, 0, 1)]):
            assert h[i, n] == pytest.approx(np.exp(-((zi[0] - c1) ** 2 + (zi[1] - c2) ** 2)
                                                   / (2 * 0.49)))
    w = RNG.normal(size=(3, 9))
    s = np.array([0.2, -0.1, 0.05])
    w1, est = bank.step(w, z, s)
    expect = w + 0.01 * (-3.0) * (h * s[:, None] + 0.1 * w)
    assert np.allclose(w1, expect)
    assert np.allclose(est, (expect * h).sum(axis=1))


def test_rbf_block_ports_and_integral_action():
    """With a constant s the estimate ramps like an integrator of -eta ||h||^2 s."""
    p = AxisRbfParams(input_scale=[1.0], centres=[0.0], width=1.0, eta=2.0)
    net = AxisRbfNetwork(p, n_axes=3, n_inputs=1, period_s=0.01)
    assert net.GetInputPort("features").size() == 3
    assert net.GetInputPort("sliding").size() == 3
    assert net.GetOutputPort("estimate").size() == 3
    assert net.GetOutputPort("weights").size() == 3
    assert net.GetOutputPort("weight_norm").size() == 1
    ctx = net.CreateDefaultContext()
    net.GetInputPort("features").FixValue(ctx, np.zeros(3))      # h = 1
    net.GetInputPort("sliding").FixValue(ctx, [0.5, -1.0, 0.0])
    from pydrake.systems.analysis import Simulator
    sim = Simulator(net, ctx)
    sim.AdvanceTo(1.0 + 1e-9)        # updates at 0, 0.01, ..., 1.0: 101 of them
    assert np.allclose(net.GetOutputPort("estimate").Eval(ctx), -2.0 * np.array([0.5, -1.0, 0.0]) * 1.01)
    with pytest.raises(ValueError, match="input_scale"):
        AxisRbfNetwork(AxisRbfParams(input_scale=[1.0]), n_inputs=2)
    with pytest.raises(ValueError, match="period_s"):
        AxisRbfNetwork(AxisRbfParams(input_scale=[1.0]), n_inputs=1, period_s=0.0)
