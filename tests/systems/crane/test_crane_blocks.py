"""Crane controller blocks (paper 004): reduced model (5), sliding variable (6),
HJI law (13), per-axis RBF networks and their law, saturation, reference."""
import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from neuroadapt.plants.crane import CraneLagrangian, CraneParams, lagrangian_terms
from neuroadapt.systems.crane.hji import HjiParams, HjiSlidingController, hji_command
from neuroadapt.systems.crane.rbf import AxisRbfNetwork, AxisRbfParams, RbfBank
from neuroadapt.systems.crane.reduced import reduce_model, unactuated_acceleration
from neuroadapt.systems.crane.reference import (CraneReference, ReferenceParams, durations,
                                                reference)
from neuroadapt.systems.crane.saturation import ForceSaturation, SaturationParams
from neuroadapt.systems.crane.sliding import (CraneSlidingVariable, SlidingParams,
                                              sliding_variable)

P = CraneParams()
RNG = np.random.default_rng(5)
X = np.concatenate([[0.2, -0.1, 1.4, 0.15, -0.1], RNG.normal(size=5)])
REF = np.array([1.0, 0.5, 1.5, 0.1, -0.2, 0.05, 0.3, 0.0, -0.1])


def _terms(x=X):
    m, c, g = lagrangian_terms(P, x[:5], x[5:])
    return m, c @ x[5:], g


def test_reduced_model_reproduces_the_full_model_accelerations():
    m, c, g = _terms()
    u = np.array([3.0, -2.0, -6.0])
    full = np.linalg.solve(m, np.concatenate([u, [0, 0]]) - c - g)
    mbar, cbar, gbar = reduce_model(m, c, g, 3)
    qdd_a = np.linalg.solve(mbar, u - cbar - gbar)
    assert np.allclose(qdd_a, full[:3], atol=1e-12)
    assert np.allclose(unactuated_acceleration(m, c, g, qdd_a, 3), full[3:], atol=1e-12)
    # generic path (solve) agrees with the 2 x 2 closed form
    mb1, cb1, gb1 = reduce_model(m, c, g, 2)
    full2 = np.linalg.solve(m, np.concatenate([u[:2], [0, 0, 0]]) - c - g)
    assert np.allclose(np.linalg.solve(mb1, u[:2] - cb1 - gb1), full2[:2], atol=1e-12)
    # printed (5) at rest: Mbar = [[m_b + m_t + m_c s^2 phi s^2 th, ...]] (zero swing -> diag)
    q0 = np.array([0, 0, 1.5, 0, 0.0])
    m0, c0, g0 = lagrangian_terms(P, q0, np.zeros(5))
    mb0, _, gb0 = reduce_model(m0, c0 @ np.zeros(5), g0, 3)
    assert np.allclose(mb0, np.diag([P.m_b_kg + P.m_t_kg, P.m_t_kg, P.m_c_kg + P.m_l_kg]))
    assert np.allclose(gb0, [0, 0, -P.m_c_kg * P.g_m_s2])
    with pytest.raises(ValueError, match="n_a"):
        reduce_model(m, c, g, 5)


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


def test_hji_law_gives_the_closed_loop_of_eq_9():
    """With v of (13) applied unsaturated and D = 0, Mbar sdot = -(1 + 1/gamma^2) s + delta_hat."""
    hp = HjiParams(gamma=0.4)
    model = CraneLagrangian(P)
    sp = hp.sliding
    s = sliding_variable(sp, X, REF)
    dh = np.array([0.3, -0.2, 0.1])
    v, terms = hji_command(model, hp, X, REF, s, dh)
    assert np.allclose(terms.reshape(3, 3).sum(axis=0) + dh, v)
    m, c, g = _terms()
    qdd = np.linalg.solve(m, np.concatenate([v, [0, 0]]) - c - g)
    # sdot = edd_a + lambda ed_a + alpha ed_u
    sdot = (qdd[:3] - REF[6:]) + np.array(sp.lambda_per_s) * (X[5:8] - REF[3:6]) \
        + sp.alpha_matrix() @ X[8:10]
    mbar, _, _ = reduce_model(m, c, g, 3)
    assert np.allclose(mbar @ sdot, -(1 + 1 / 0.4 ** 2) * s + dh, atol=1e-10)


def test_hji_controller_block_holds_its_command_one_period():
    hp = HjiParams(gamma=0.3, period_s=0.01)
    ctl = HjiSlidingController(hp, CraneLagrangian(P))
    for name, size in (("state", 10), ("reference", 9), ("sliding", 3), ("compensation", 3)):
        assert ctl.GetInputPort(name).size() == size
    assert ctl.GetOutputPort("command").size() == 3
    assert ctl.GetOutputPort("terms").size() == 9
    ctx = ctl.CreateDefaultContext()
    s = sliding_variable(hp.sliding, X, REF)
    for name, val in (("state", X), ("reference", REF), ("sliding", s), ("compensation", np.zeros(3))):
        ctl.GetInputPort(name).FixValue(ctx, val)
    assert np.allclose(ctl.GetOutputPort("command").Eval(ctx), 0.0)   # before the first sample
    upd = ctl.EvalUniquePeriodicDiscreteUpdate(ctx)
    v, _ = hji_command(CraneLagrangian(P), hp, X, REF, s, np.zeros(3))
    assert np.allclose(upd.get_vector(0).CopyToVector(), v)
    with pytest.raises(ValueError, match="model"):
        HjiSlidingController(hp, object())
    with pytest.raises(ValueError, match="gamma"):
        HjiSlidingController(HjiParams(gamma=0.0), CraneLagrangian(P))


def test_rbf_features_and_law_against_the_formulas():
    p = AxisRbfParams(n_axes=3, n_inputs=2, input_scale=[0.5, 2.0], centres=[-1.0, 0.0, 1.0],
                      width=0.7, eta=3.0, sigma=0.1, period_s=0.01)
    bank = RbfBank(p)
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
    p = AxisRbfParams(n_axes=3, n_inputs=1, input_scale=[1.0], centres=[0.0], width=1.0,
                      eta=2.0, period_s=0.01)
    net = AxisRbfNetwork(p)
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
        AxisRbfNetwork(AxisRbfParams(n_inputs=2, input_scale=[1.0]))


def test_saturation_and_reference():
    sat = ForceSaturation(SaturationParams(u_max_N=15.0))
    ctx = sat.CreateDefaultContext()
    sat.GetInputPort("command").FixValue(ctx, [20.0, -3.0, -40.0])
    assert np.allclose(sat.GetOutputPort("force").Eval(ctx), [15.0, -3.0, -15.0])
    with pytest.raises(ValueError, match="u_max_N"):
        ForceSaturation(SaturationParams(u_max_N=0.0))
    step = ReferenceParams(target_m=[1.0, 0.5, 1.5])
    assert np.allclose(reference(step, 0.0), [1.0, 0.5, 1.5, 0, 0, 0, 0, 0, 0])
    mj = ReferenceParams(target_m=[1.0, 0.5, 3.0], start_m=[0.0, 0.0, 1.0], profile="min_jerk",
                         max_accel_m_s2=[0.2, 0.2, 0.3])
    T = durations(mj)
    ts = np.linspace(0, T.max() + 1, 4001)
    r = np.array([reference(mj, t) for t in ts])
    assert np.allclose(r[0], [0, 0, 1, 0, 0, 0, 0, 0, 0])
    assert np.allclose(r[-1], [1.0, 0.5, 3.0, 0, 0, 0, 0, 0, 0])
    assert np.all(np.abs(r[:, 6:]).max(axis=0) <= np.array([0.2, 0.2, 0.3]) + 1e-9)
    assert np.abs(r[:, 6:]).max(axis=0) == pytest.approx([0.2, 0.2, 0.3], rel=1e-3)
    dt = ts[1] - ts[0]
    assert np.allclose(np.gradient(r[:, 0], dt), r[:, 3], atol=1e-3)    # velocity = d/dt pos
    assert np.allclose(np.gradient(r[:, 3], dt), r[:, 6], atol=1e-3)
    blk = CraneReference(mj)
    c = blk.CreateDefaultContext()
    c.SetTime(2.0)
    assert np.allclose(blk.GetOutputPort("reference").Eval(c), reference(mj, 2.0))
    with pytest.raises(ValueError, match="profile"):
        CraneReference(ReferenceParams(profile="cubic"))
