"""Prescribed-performance bound and transformation (5)-(8) of paper 003."""
import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from neuroadapt.systems.helicopter import prescribed_performance as ppc


def _p(**kw):
    base = dict(rho0_rad=[1.5, 1.0, 0.8], rho_inf_rad=[0.05, 0.1, 0.02],
                decay_rate_per_s=[1.0, 2.0, 0.5], alpha_lower=[1.0, 0.5, 2.0],
                alpha_upper=[1.0, 1.5, 0.7])
    base.update(kw)
    return ppc.PerformanceBound(**base)


def test_envelope_exponent_and_derivative():
    p = _p()
    t = np.linspace(0.0, 6.0, 13)
    rho = np.array([ppc.performance_bound(ti, p)[0] for ti in t])
    frac = (rho - np.array(p.rho_inf_rad)) / (np.array(p.rho0_rad) - np.array(p.rho_inf_rad))
    for j in range(3):
        assert np.polyfit(t, np.log(frac[:, j]), 1)[0] == pytest.approx(-p.decay_rate_per_s[j],
                                                                       rel=1e-9)
    h = 1e-6
    fd = (ppc.performance_bound(1.0 + h, p)[0] - ppc.performance_bound(1.0 - h, p)[0]) / (2 * h)
    assert np.allclose(fd, ppc.performance_bound(1.0, p)[1], rtol=1e-6)


def test_inverse_transformation():
    p = _p()
    rho, _ = ppc.performance_bound(0.7, p)
    lo, up = np.array(p.alpha_lower), np.array(p.alpha_upper)
    err = np.array([0.3, -0.2, 0.25]) * rho
    z = ppc.transform(err, rho, lo, up)
    assert np.allclose(ppc.inverse_transform(z, rho, lo, up), err, atol=1e-12)
    # any finite z maps strictly inside the envelope
    for zz in (-8.0, -1.0, 0.0, 3.0, 8.0):
        e = ppc.inverse_transform(np.full(3, zz), rho, lo, up)
        assert np.all(e > -lo * rho) and np.all(e < up * rho)


def test_M_and_N_are_the_partial_derivatives_of_z():
    """z_dot = M z~_dot - N: M = dz/dz~ at fixed t, N = -dz/dt at fixed z~ (finite differences)."""
    p = _p()
    t, err = 0.9, np.array([0.2, -0.08, 0.1])
    z, M, N, rho = ppc.transformation_terms(err, t, p)
    h = 1e-6
    zp = ppc.transformation_terms(err + h, t, p)[0]
    zm = ppc.transformation_terms(err - h, t, p)[0]
    assert np.allclose((zp - zm) / (2 * h), M, rtol=1e-6)
    zp = ppc.transformation_terms(err, t + h, p)[0]
    zm = ppc.transformation_terms(err, t - h, p)[0]
    assert np.allclose(-(zp - zm) / (2 * h), N, rtol=1e-5, atol=1e-9)


def test_leaf_system_ports_and_one_sample():
    p = ppc.PerformanceBound()
    sys = ppc.PrescribedPerformance(p, period_s=0.02)
    assert sys.GetInputPort("output").size() == 3 and sys.GetInputPort("reference").size() == 3
    for name in ("transformed_error", "gain", "drift", "bound", "error"):
        assert sys.GetOutputPort(name).size() == 3
    ctx = sys.CreateDefaultContext()
    sys.GetInputPort("output").FixValue(ctx, [1.0, 0.1, -0.2])
    sys.GetInputPort("reference").FixValue(ctx, [0.0, 0.0, 0.0])
    Simulator(sys, ctx).AdvanceTo(0.001)          # the update at t = 0
    z = sys.GetOutputPort("transformed_error").Eval(ctx)
    assert np.allclose(z, np.arctanh(np.array([1.0, 0.1, -0.2]) / 1.5))   # both bounds 1: atanh
    _, M, N, rho = ppc.transformation_terms(np.array([1.0, 0.1, -0.2]), 0.0, p)
    assert np.allclose(sys.GetOutputPort("gain").Eval(ctx), M)
    assert np.allclose(sys.GetOutputPort("drift").Eval(ctx), N)
    assert np.allclose(sys.GetOutputPort("bound").Eval(ctx), rho)


def test_bad_parameters():
    with pytest.raises(ValueError, match=r"rho0_rad\[0\]"):
        ppc.PrescribedPerformance(_p(rho0_rad=[0.01, 1.0, 0.8]))
    with pytest.raises(ValueError, match="alpha_upper"):
        ppc.PrescribedPerformance(_p(alpha_upper=[1.0, 1.0]))
