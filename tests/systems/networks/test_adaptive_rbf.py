"""Adaptive RBF network of paper 003: basis, adaptive law (66) and its discretisation."""
import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from scipy.integrate import solve_ivp

from neuroadapt.systems.networks import adaptive_rbf as arbf


def _setup(seed=3):
    rng = np.random.default_rng(seed)
    p = arbf.AdaptiveRbfParams()
    W = rng.normal(size=(p.n_neurons, 3))
    x = rng.normal(scale=0.8, size=6)
    z = rng.normal(size=3)
    S = arbf.basis(x, arbf.centre_matrix(p, 6), np.asarray(p.widths))
    return p, W, S, z, x


def test_basis_values():
    p = arbf.AdaptiveRbfParams()
    C, c = arbf.centre_matrix(p, 6), np.asarray(p.widths)
    S = arbf.basis(np.full(6, 2.0), C, c)        # at the centre mu = 2 on every input
    assert S[5] == pytest.approx(1.0)
    assert S[4] == pytest.approx(np.exp(-6.0 / 1.0))  # ||(2..2) - (1..1)||^2 = 6, width 1


def test_law_is_the_negative_gamma_gradient_of_the_cost():
    p, W, S, z, _ = _setup()
    gamma = np.linspace(0.05, 0.4, p.n_neurons)
    grad = np.zeros_like(W)
    h = 1e-6
    for i in range(W.shape[0]):
        for j in range(W.shape[1]):
            Wp, Wm = W.copy(), W.copy()
            Wp[i, j] += h
            Wm[i, j] -= h
            grad[i, j] = (arbf.cost(Wp, S, z, gamma, p.sigma) - arbf.cost(Wm, S, z, gamma, p.sigma)) / (2 * h)
    assert np.allclose(arbf.weight_rate(W, S, z, gamma, p.sigma), -gamma[:, None] * grad, atol=1e-6)


def test_output_gradient_by_finite_differences():
    p, W, S, z, _ = _setup(5)
    h = 1e-6
    Wp = W.copy()
    Wp[3, 1] += h
    g = 1.0 / 6.0
    d = (arbf.output(Wp, S, g) - arbf.output(W, S, g)) / h
    assert d[1] == pytest.approx(g * S[3], rel=1e-5) and abs(d[0]) < 1e-9


def test_step_is_exact_for_held_inputs():
    p, W, S, z, _ = _setup(7)
    gamma = np.asarray(p.gamma)
    T = 0.02
    sol = solve_ivp(lambda t, w: arbf.weight_rate(w.reshape(W.shape), S, z, gamma, p.sigma).ravel(),
                    (0, T), W.ravel(), rtol=1e-11, atol=1e-13)
    assert np.allclose(arbf.step(W, S, z, gamma, p.sigma, T), sol.y[:, -1].reshape(W.shape),
                       atol=1e-9)


def test_leaf_system_ports_and_update():
    p, _, _, z, x = _setup(9)
    net = arbf.AdaptiveRbfNetwork(p, n_inputs=6, n_outputs=3, output_gain=0.25, period_s=0.02)
    assert net.GetInputPort("input").size() == 6 and net.GetInputPort("error").size() == 3
    assert net.GetOutputPort("output").size() == 3
    assert net.GetOutputPort("weights").size() == 21 and net.GetOutputPort("weight_norm").size() == 1
    ctx = net.CreateDefaultContext()
    net.GetInputPort("input").FixValue(ctx, x)
    net.GetInputPort("error").FixValue(ctx, z)
    Simulator(net, ctx).AdvanceTo(0.001)
    S = arbf.basis(x, arbf.centre_matrix(p, 6), np.asarray(p.widths))
    W = arbf.step(np.zeros((7, 3)), S, z, np.asarray(p.gamma), p.sigma, 0.02)
    assert np.allclose(net.GetOutputPort("output").Eval(ctx), 0.25 * W.T @ S)
    assert net.GetOutputPort("weight_norm").Eval(ctx)[0] == pytest.approx(np.linalg.norm(W))


def test_bad_parameters():
    with pytest.raises(ValueError, match="widths"):
        arbf.AdaptiveRbfNetwork(arbf.AdaptiveRbfParams(widths=[1.0, 2.0]))
    with pytest.raises(ValueError, match="sigma"):
        arbf.AdaptiveRbfNetwork(arbf.AdaptiveRbfParams(sigma=-1.0))
    with pytest.raises(ValueError, match="period_s"):
        arbf.AdaptiveRbfNetwork(period_s=0.0)
