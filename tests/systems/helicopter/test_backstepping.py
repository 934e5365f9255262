"""Backstepping stages (64) and (68) of paper 003's helicopter controller."""
import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from neuroadapt.plants import helicopter as heli
from neuroadapt.systems.helicopter import backstepping as hb
from neuroadapt.systems.helicopter import prescribed_performance as ppc
from neuroadapt.systems.helicopter.laws import Consistent, Printed


def test_virtual_rate_gives_the_designed_error_dynamics():
    """With Omega = Omega*, z_dot = M (R Omega* - Theta_r_dot) - N = -K_Theta z (from (62)-(64))."""
    p = ppc.PerformanceBound()
    att, ref, ref_rate = np.array([0.4, -0.2, 0.3]), np.array([0.1, 0.05, -0.2]), np.array([0.3, -0.1, 0.2])
    z, M, N, _ = ppc.transformation_terms(att - ref, 0.5, p)
    K = np.array([5.0, 4.0, 3.0])
    w = hb.virtual_rate(att, ref_rate, z, M, N, K)
    zdot = M * (heli.euler_rate_matrix(att) @ w - ref_rate) - N
    assert np.allclose(zdot, -K * z, atol=1e-12)
    assert np.allclose(hb.euler_rate_matrix_inverse(att) @ hb.euler_rate_matrix(att), np.eye(3))


@pytest.mark.parametrize("law", [Printed(), Consistent()], ids=["printed", "consistent"])
def test_control_law_produces_the_commanded_rate_dynamics(law):
    hp = heli.HelicopterParams()
    A, B = heli.rotor_matrices(hp)
    I = np.asarray(hp.inertia_kg_m2)
    rng = np.random.default_rng(1)
    om, w, wd, zt, att, nn, chi = (rng.normal(size=3) * 0.3 for _ in range(7))
    K = np.array([10.0, 10.0, 10.0])
    v = hb.control_law(om, w, wd, zt, att, nn, chi, K, np.linalg.inv(A), B, I, law)
    torque = -np.cross(om, I * om) + A @ v + B        # I Omega_dot without h, d
    target = -K * (om - w) - heli.euler_rate_matrix(att).T @ zt + wd - nn - chi
    assert np.allclose(torque if isinstance(law, Printed) else torque / I, target, atol=1e-12)


def test_ports_and_sizes():
    s1 = hb.VirtualRateStage()
    for name in ("attitude", "reference_rate", "transformed_error", "gain", "drift"):
        assert s1.GetInputPort(name).size() == 3
    assert s1.GetOutputPort("virtual_rate").size() == 3
    assert s1.GetOutputPort("virtual_rate_derivative").size() == 3
    s2 = hb.RateStage()
    for name in ("rates", "attitude", "virtual_rate", "virtual_rate_derivative",
                 "transformed_error", "nn_output", "disturbance_estimate"):
        assert s2.GetInputPort(name).size() == 3
    assert s2.GetOutputPort("v_c").size() == 3 and s2.GetOutputPort("rate_error").size() == 3


def _stage1_derivative(mode, ramp=0.7, t_end=1.0):
    """Feed stage 1 an Omega* that ramps (z grows linearly); return the published Omega*_dot."""
    p = hb.VirtualRateParams(K_theta=[1.0, 1.0, 1.0], rate_derivative=mode)
    period_s = 0.02
    s1 = hb.VirtualRateStage(p, period_s)
    ctx = s1.CreateDefaultContext()
    for name, v in (("attitude", np.zeros(3)), ("reference_rate", np.zeros(3)),
                    ("gain", np.ones(3)), ("drift", np.zeros(3))):
        s1.GetInputPort(name).FixValue(ctx, v)
    sim = Simulator(s1, ctx)
    port = s1.GetInputPort("transformed_error")
    t = 0.0
    while t < t_end - 1e-9:
        port.FixValue(ctx, np.full(3, -ramp * t))      # Omega* = -K z = ramp * t
        t += period_s
        sim.AdvanceTo(t)
    return s1.GetOutputPort("virtual_rate_derivative").Eval(ctx)


def test_virtual_rate_derivative_modes_recover_a_ramp():
    assert np.allclose(_stage1_derivative(hb.BackwardDifference()), 0.7, atol=1e-9)
    # first-order filter: after 10 time constants the lag error is gone
    assert np.allclose(_stage1_derivative(hb.CommandFilter(0.1), t_end=1.2), 0.7, rtol=1e-3)
    # a slower filter has not caught up after 1.2 s (exp(-1.2) of the lag is left)
    assert not np.allclose(_stage1_derivative(hb.CommandFilter(1.0), t_end=1.2), 0.7, rtol=0.1)
    assert np.allclose(_stage1_derivative(None), 0.0)


def test_bad_parameters():
    with pytest.raises(ValueError, match="^A: must be invertible"):
        hb.RateStage(model=hb.RateModel(A=[[1, 0, 0], [0, 0, 0], [0, 0, 1]]))
    with pytest.raises(ValueError, match="time_constant_s: must be > 0"):
        hb.VirtualRateStage(hb.VirtualRateParams(rate_derivative=hb.CommandFilter(0.0)))
    with pytest.raises(ValueError, match=r"K_omega\[1\]: must be > 0"):
        hb.RateStage(hb.RateStageParams(K_omega=[1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match="period_s"):
        hb.VirtualRateStage(period_s=0.0)
