"""SHL network and the adaptive laws (44) of paper 001 (systems/networks/shl.py)."""
import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from neuroadapt.systems.networks import shl
from neuroadapt.systems.networks.shl import ShlNetwork, ShlParams


def _case(seed=3):
    rng = np.random.default_rng(seed)
    V = rng.uniform(-0.5, 0.5, (10, 10))
    W = rng.normal(0, 0.3, (11, 3))
    xbar = np.concatenate(([1.0], rng.normal(0, 1, 9)))
    xi = rng.normal(0, 0.02, 3)
    return V, W, xbar, xi


def test_forward_matches_explicit_layers():
    V, W, xbar, _ = _case()
    z, sb, ds, v = shl.forward(V, W, xbar)
    sig = 1 / (1 + np.exp(-(V.T @ xbar)))
    assert np.allclose(sb, np.r_[1.0, sig]) and np.allclose(v, W.T @ np.r_[1.0, sig])
    sp = shl.sigma_prime(ds)
    assert sp.shape == (11, 10) and np.all(sp[0] == 0)
    # sigma' is the Jacobian of sigma_bar w.r.t. z (29): central differences
    eps = 1e-6
    for j in range(10):
        dz = np.zeros(10)
        dz[j] = eps
        fd = (np.r_[1, 1 / (1 + np.exp(-(z + dz)))] - np.r_[1, 1 / (1 + np.exp(-(z - dz)))]) / (2 * eps)
        assert np.allclose(sp[:, j], fd, atol=1e-9)


def test_V_law_is_minus_gamma_times_gradient_of_xi_v_ad():
    """x̄ ξ Ŵᵀσ̂′ = d(ξ · v_ad)/dV̂ (the term that cancels Ṽ in (46)); finite differences."""
    V, W, xbar, xi = _case()
    z, sb, ds, v = shl.forward(V, W, xbar)
    Vd, Wd = shl.law_rates(V, W, V, W, xbar, xi, z, sb, ds, 10.0, 20.0, 0.0, 0.0)
    eps = 1e-6
    grad = np.zeros_like(V)
    for i in range(V.shape[0]):
        for j in range(V.shape[1]):
            Vp, Vm = V.copy(), V.copy()
            Vp[i, j] += eps
            Vm[i, j] -= eps
            grad[i, j] = (xi @ shl.forward(Vp, W, xbar)[3] - xi @ shl.forward(Vm, W, xbar)[3]) / (2 * eps)
    assert np.allclose(Vd, -10.0 * grad, rtol=1e-6, atol=1e-12)
    assert np.abs(Vd).max() > 1e-4


def test_W_law_is_the_linearised_regressor():
    """(σ̄ − σ̂′V̂ᵀx̄) ξ: σ̄ ξ is d(ξ·v_ad)/dŴ, σ̂′V̂ᵀx̄ = d σ̄((1+ε)V̂)/dε (the Taylor term of (28))."""
    V, W, xbar, xi = _case()
    z, sb, ds, v = shl.forward(V, W, xbar)
    _, Wd = shl.law_rates(V, W, V, W, xbar, xi, z, sb, ds, 10.0, 20.0, 0.0, 0.0)
    eps = 1e-6
    lin = (shl.forward(V * (1 + eps), W, xbar)[1] - shl.forward(V * (1 - eps), W, xbar)[1]) / (2 * eps)
    assert np.allclose(Wd, -20.0 * np.outer(sb - lin, xi), rtol=1e-6, atol=1e-12)


def test_leakage_pulls_towards_initial_weights():
    V, W, xbar, xi = _case()
    z, sb, ds, v = shl.forward(V, W, xbar)
    V0, W0 = V - 0.1, W + 0.2
    Vd, Wd = shl.law_rates(V, W, V0, W0, xbar, np.zeros(3), z, sb, ds, 10.0, 20.0, 1e-3, 2e-3)
    assert np.allclose(Vd, -10.0 * 1e-3 * 0.1) and np.allclose(Wd, 20.0 * 2e-3 * 0.2)


def test_s_w_is_34_as_printed():
    V, W, xbar, _ = _case()
    z, sb, ds, v = shl.forward(V, W, xbar)
    M = np.outer(xbar, np.ones(3)) @ W.T
    expect = np.linalg.norm(M, "fro") + np.linalg.norm(shl.sigma_prime(ds) @ V.T @ xbar) + 1
    assert shl.s_w(W, xbar, z, ds) == pytest.approx(expect, rel=1e-12)


def _run(params, x, xi, steps):
    b = DiagramBuilder()
    net = b.AddSystem(ShlNetwork(params))
    sx = b.AddSystem(ConstantVectorSource(x))
    se = b.AddSystem(ConstantVectorSource(xi))
    b.Connect(sx.get_output_port(), net.GetInputPort("input"))
    b.Connect(se.get_output_port(), net.GetInputPort("xi"))
    d = b.Build()
    sim = Simulator(d)
    sim.AdvanceTo(0.01 * (steps - 0.5))      # the default period 0.01 s
    return net, net.GetMyContextFromRoot(sim.get_context())


def test_system_ports_and_one_euler_step():
    p = ShlParams(seed=4)
    net = ShlNetwork(p)
    assert net.GetInputPort("input").size() == 9 and net.GetInputPort("xi").size() == 3
    assert net.GetOutputPort("output").size() == 3
    assert net.GetOutputPort("s_star").size() == 1
    assert net.GetOutputPort("weight_norms").size() == 3
    x = np.array([0.01, -0.02, 0.005, 0.1, 0.2, -0.1, 0.3, -0.2, 0.05])
    xi = np.array([0.01, -0.02, 0.005])
    net, ctx = _run(p, x, xi, 2)          # updates at t = 0 and t = h
    V, W = net.V0.copy(), net.W0.copy()
    xbar = np.r_[1.0, x / np.array(p.input_scale)]
    for _ in range(2):
        z, sb, ds, v = shl.forward(V, W, xbar)
        s = 1 + shl.s_w(W, xbar, z, ds)
        Vd, Wd = shl.law_rates(V, W, net.V0, net.W0, xbar, xi, z, sb, ds, p.gamma_V, p.gamma_W,
                               p.lambda_V, p.lambda_W)
        V, W = V + 0.01 * Vd, W + 0.01 * Wd
    Vs, Ws = net.weights(ctx)
    assert np.allclose(Vs, V) and np.allclose(Ws, W) and np.abs(W).max() > 0
    assert np.allclose(net.GetOutputPort("output").Eval(ctx), v)      # computed before the step
    assert net.GetOutputPort("s_star").Eval(ctx)[0] == pytest.approx(s)
    assert net.GetOutputPort("weight_norms").Eval(ctx) == pytest.approx(
        [np.linalg.norm(W), np.linalg.norm(V), np.linalg.norm(V - net.V0)])


def test_adaptation_learns_a_constant_disturbance():
    """A scalar error loop e' = -K e + v_ad - d with the W-law: v_ad converges to d."""
    p = ShlParams(n_hidden=4, input_scale=[1.0], gamma_W=20.0,
                  gamma_V=0.0, lambda_W=0.0, lambda_V=0.0, seed=2)
    V0, W = shl.initial_weights(1, 4, 1, p.init_range, p.seed)
    V = V0.copy()
    e, d, K, h = 0.0, 0.1, 10.0, 0.001
    for _ in range(20000):
        xbar = np.array([1.0, e])
        z, sb, ds, v = shl.forward(V, W, xbar)
        _, Wd = shl.law_rates(V, W, V0, W * 0, xbar, np.array([e]), z, sb, ds, 0.0, 20.0, 0.0, 0.0)
        e += h * (-K * e + v[0] - d)
        W = W + h * Wd
    assert v[0] == pytest.approx(d, rel=0.02) and abs(e) < 1e-3


def test_frozen_network_does_not_adapt_and_seed_sets_V0():
    p = ShlParams(adapt=False)
    net, ctx = _run(p, np.full(9, 0.1), np.full(3, 0.05), 5)
    V, W = net.weights(ctx)
    assert np.all(W == 0) and np.all(V == net.V0)
    assert not np.allclose(ShlNetwork(ShlParams(seed=1)).V0, ShlNetwork(ShlParams(seed=2)).V0)
    assert np.array_equal(ShlNetwork(ShlParams(seed=1)).V0, ShlNetwork(ShlParams(seed=1)).V0)


def test_bad_parameters_name_the_field():
    with pytest.raises(ValueError, match=r"input_scale: must have at least one entry"):
        ShlNetwork(ShlParams(input_scale=[]))
    with pytest.raises(ValueError, match=r"input_scale\[1\]: must be > 0"):
        ShlNetwork(ShlParams(input_scale=[1.0, -1.0]))
    with pytest.raises(ValueError, match="n_outputs: must be >= 1"):
        ShlNetwork(ShlParams(), n_outputs=0)
    with pytest.raises(ValueError, match="gamma_W"):
        ShlNetwork(ShlParams(gamma_W=-1.0))
