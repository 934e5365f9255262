"""Two-time-scale NDI stages of the RBV (systems/rbv/ndi.py):
the inverses reproduce their targets through the plant's forward model."""
import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from neuroadapt.plants.rbv import (RbvInitialState, RbvNominalModel, RbvParams, derivatives,
                                   slow_loop_terms)
from neuroadapt.systems.rbv import ndi as ndi

D2R = math.pi / 180


def _state():
    return RbvInitialState(h_m=33000.0, mach=5.8, gamma_deg=-4.0, alpha_deg=7.0, beta_deg=1.2,
                           bank_deg=45.0, rates_rad_s=[0.08, -0.03, 0.02]).state()


def test_solve_gs_inverts_gs():
    x = _state()
    _, gs = slow_loop_terms(x, 1e5, 2e3, 9.7, 63500.0)
    gs = np.asarray(gs)
    b = np.array([0.1, -0.05, 0.3])
    assert np.allclose(gs @ ndi.solve_gs(x[6], x[7], b), b, rtol=1e-12)


def test_rate_command_reproduces_the_target_through_the_plant():
    """With omega = omega_c the plant's Omega_dot equals Omega_d_dot + K_Omega e_Omega."""
    x = _state()
    model = RbvNominalModel(RbvParams())
    Od = np.array([8 * D2R, 0.5 * D2R, 50 * D2R])
    Odd = np.array([0.02, -0.01, 0.1])
    K = np.array([2.0, 2.0, 2.0])
    wc = ndi.rate_command(x, Od, Odd, K, model)
    xc = x.copy()
    xc[9:12] = wc
    xd = derivatives(xc, [0, 0, 0], RbvParams())
    target = Odd + K * (Od - x[6:9])
    assert np.allclose(xd[6:9], target, rtol=1e-10, atol=1e-12)


def test_bank_error_is_wrapped():
    x = _state()
    x[8] = -179 * D2R
    model = RbvNominalModel(RbvParams())
    K = np.array([2.0, 2.0, 2.0])
    a = ndi.rate_command(x, [x[6], x[7], 179 * D2R], [0, 0, 0], K, model)
    b = ndi.rate_command(x, [x[6], x[7], -181 * D2R], [0, 0, 0], K, model)
    assert np.allclose(a, b)
    assert ndi.wrap_angle(math.pi) == pytest.approx(math.pi)
    assert ndi.wrap_angle(-math.pi) == pytest.approx(math.pi)


@pytest.mark.parametrize("k", [(1.0, 1.0, 1.0), (1.3, 1.3, 1.3)])
def test_moment_command_reproduces_the_target_through_the_plant(k):
    """omega_dot = omega_d_dot + K e_omega + v_rb - v_ad for the nominal plant (k = 1);
    with k = 1.3 the residual is exactly the inversion error Delta of (16)."""
    x = _state()
    params = RbvParams()
    model = RbvNominalModel(params)
    wd = np.array([0.1, -0.02, 0.03])
    wdd = np.array([0.05, 0.01, -0.02])
    v_ad = np.array([0.01, -0.03, 0.002])
    v_rb = np.array([-0.004, 0.002, 0.001])
    K = np.array([10.0, 10.0, 10.0])
    Mc = ndi.moment_command(x, wd, wdd, v_ad, v_rb, K, model)
    xd = derivatives(x, Mc, params, k)
    target = wdd + K * (wd - x[9:12]) + v_rb - v_ad
    delta = (np.array(k) - 1) * np.array(model.moments(x)) / np.array(params.inertia_kg_m2)
    assert np.allclose(np.array(xd[9:12]) - target, delta, rtol=1e-9, atol=1e-12)


def _drive(system, inputs, steps, h=0.01):
    b = DiagramBuilder()
    s = b.AddSystem(system)
    for name, value in inputs.items():
        c = b.AddSystem(ConstantVectorSource(np.asarray(value, float)))
        b.Connect(c.get_output_port(), s.GetInputPort(name))
    sim = Simulator(b.Build())
    sim.AdvanceTo(h * (steps - 0.5))
    return s, s.GetMyContextFromRoot(sim.get_context())


def test_prefilter_step_response_is_critically_damped():
    f = ndi.CommandPrefilter(ndi.PrefilterParams())
    assert f.GetInputPort("command").size() == 3
    assert f.GetOutputPort("reference").size() == 3 and f.GetOutputPort("reference_rate").size() == 3
    f, ctx = _drive(f, {"command": [1.0, 1.0, 1.0]}, 301)      # 300 Euler steps = 3 s
    y = f.GetOutputPort("reference").Eval(ctx)
    t = 3.0
    for wn, yi in zip([1.0, 1.0, 0.8], y):
        assert yi == pytest.approx(1 - (1 + wn * t) * math.exp(-wn * t), abs=5e-3)
    r = f.GetOutputPort("reference_rate").Eval(ctx)
    assert r[0] == pytest.approx(t * math.exp(-t), abs=5e-3)


def test_rate_filter_is_the_discrete_first_order_lag():
    f = ndi.RateCommandFilter(ndi.RateFilterParams())
    f, ctx = _drive(f, {"rate_command": [0.1, -0.2, 0.3]}, 10)
    a = (1 - 0.01 / 0.05) ** 10
    assert np.allclose(f.GetOutputPort("rate_reference").Eval(ctx), np.array([0.1, -0.2, 0.3]) * (1 - a))
    assert np.allclose(f.GetOutputPort("rate_reference_rate").Eval(ctx),
                       np.array([0.1, -0.2, 0.3]) * (1 - 0.2) ** 9 / 0.05)


def test_loop_systems_ports_and_outputs_match_the_functions():
    x = _state()
    model = RbvNominalModel(RbvParams())
    s, ctx = _drive(ndi.SlowLoopNdi(ndi.SlowLoopParams(), model),
                    {"state": x, "reference": [0.1, 0.0, 0.5], "reference_rate": [0, 0, 0.1]}, 1)
    assert s.GetOutputPort("rate_command").size() == 3
    assert np.allclose(s.GetOutputPort("rate_command").Eval(ctx),
                       ndi.rate_command(x, [0.1, 0, 0.5], [0, 0, 0.1], np.full(3, 2.0), model))
    ins = {"state": x, "rate_reference": [0.1, 0, 0], "rate_reference_rate": [0, 0.1, 0],
           "v_ad": [0.01, 0.02, 0.0], "v_rb": [0, 0, 0.01]}
    f, ctx = _drive(ndi.FastLoopNdi(ndi.FastLoopParams(), model), ins, 1)
    assert f.GetOutputPort("moment_command").size() == 3
    assert np.allclose(f.GetOutputPort("moment_command").Eval(ctx),
                       ndi.moment_command(x, [0.1, 0, 0], [0, 0.1, 0], [0.01, 0.02, 0], [0, 0, 0.01],
                                          np.full(3, 10.0), model))


def test_the_period_is_a_constructor_argument():
    """The diagram sets every stage's period; the filters' Euler steps follow it."""
    f = ndi.RateCommandFilter(ndi.RateFilterParams(), period_s=0.005)
    f, ctx = _drive(f, {"rate_command": [0.1, -0.2, 0.3]}, 20, h=0.005)
    a = (1 - 0.005 / 0.05) ** 20
    assert np.allclose(f.GetOutputPort("rate_reference").Eval(ctx), np.array([0.1, -0.2, 0.3]) * (1 - a))
    with pytest.raises(ValueError, match=r"^tau_s: must be >= the controller period 0.1 s"):
        ndi.RateCommandFilter(ndi.RateFilterParams(), period_s=0.1)
    with pytest.raises(ValueError, match=r"^natural_frequency_rad_s: must be <= 0.5 / period_s"):
        ndi.CommandPrefilter(ndi.PrefilterParams(), period_s=1.0)
    with pytest.raises(ValueError, match=r"^period_s: must be > 0"):
        ndi.SlowLoopNdi(ndi.SlowLoopParams(), None, period_s=0.0)


def test_bad_parameters_name_the_field():
    with pytest.raises(ValueError, match="gain_rad_s"):
        ndi.FastLoopNdi(ndi.FastLoopParams(gain_rad_s=[10.0, -1.0, 10.0]), None)
    with pytest.raises(ValueError, match="tau_s"):
        ndi.RateCommandFilter(ndi.RateFilterParams(tau_s=0.0))
