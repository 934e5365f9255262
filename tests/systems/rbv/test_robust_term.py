"""Robust term (43) and its psi law (44) (systems/rbv/robust_term.py)."""
import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from neuroadapt.systems.rbv.robust_term import RobustTerm, RobustTermParams, psi_rate, robust_term


def test_limits_of_the_tanh_term():
    psi, s = 0.3, 2.5
    big = robust_term(psi, s, [1.0, -1.0, 0.5], 0.01)
    assert np.allclose(big, [psi * s, -psi * s, psi * s])           # saturates at +-psi s*
    assert np.all(robust_term(psi, s, [0.0, 0.0, 0.0], 0.01) == 0)
    xi = np.array([1e-5, -2e-5, 3e-6])                              # linear region: psi s*^2 xi / Upsilon
    assert np.allclose(robust_term(psi, s, xi, 0.01), psi * s * s * xi / 0.01, rtol=1e-4)
    xs = np.linspace(-0.05, 0.05, 101)
    v = robust_term(psi, s, xs, 0.01)
    assert np.all(np.abs(v) < psi * s + 1e-15) and np.allclose(v, -v[::-1])


def test_psi_rate_hand_computed():
    xi = np.array([0.01, -0.02, 0.0])
    s, ups = 3.0, 0.01
    expect = 1.5 * (s * (0.01 * np.tanh(3.0) + 0.02 * np.tanh(6.0)) - 0.1 * (0.2 - 0.05))
    assert psi_rate(0.2, s, xi, ups, 1.5, 0.1, 0.05) == pytest.approx(expect, rel=1e-12)
    # the driving term is never negative: psi can only leak below psi0
    for seed in range(5):
        xi = np.random.default_rng(seed).normal(0, 0.1, 3)
        assert psi_rate(0.0, 2.0, xi, ups, 1.0, 0.1, 0.0) >= 0


def _run(params, xi, s, steps):
    b = DiagramBuilder()
    rt = b.AddSystem(RobustTerm(params))
    a = b.AddSystem(ConstantVectorSource(xi))
    c = b.AddSystem(ConstantVectorSource([s]))
    b.Connect(a.get_output_port(), rt.GetInputPort("xi"))
    b.Connect(c.get_output_port(), rt.GetInputPort("s_star"))
    sim = Simulator(b.Build())
    sim.AdvanceTo(0.01 * (steps - 0.5))      # the default period 0.01 s
    return rt, rt.GetMyContextFromRoot(sim.get_context())


def test_system_ports_and_euler_steps():
    p = RobustTermParams(psi0=0.1)
    rt = RobustTerm(p)
    assert rt.GetInputPort("xi").size() == 3 and rt.GetInputPort("s_star").size() == 1
    assert rt.GetOutputPort("v_rb").size() == 3 and rt.GetOutputPort("psi").size() == 1
    xi, s = np.array([0.004, -0.001, 0.0]), 2.2
    rt, ctx = _run(p, xi, s, 3)
    psi = 0.1
    for _ in range(3):
        v = robust_term(psi, s, xi, p.upsilon)
        psi += 0.01 * psi_rate(psi, s, xi, p.upsilon, p.gamma_psi, p.lambda_psi, p.psi0)
    assert rt.GetOutputPort("psi").Eval(ctx)[0] == pytest.approx(psi, rel=1e-12)
    assert np.allclose(rt.GetOutputPort("v_rb").Eval(ctx), v)


def test_psi_cap_and_bad_parameters():
    rt, ctx = _run(RobustTermParams(max_psi=0.02, gamma_psi=100.0), [0.1, 0.1, 0.1], 2.0, 10)
    assert rt.GetOutputPort("psi").Eval(ctx)[0] == pytest.approx(0.02)
    with pytest.raises(ValueError, match="upsilon"):
        RobustTerm(RobustTermParams(upsilon=0.0))
