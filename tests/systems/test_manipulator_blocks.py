"""Blocks of paper 002's manipulator controllers (joint_reference, sliding_variable,
sign_robust_term, joint_disturbance, joint_controller, manipulator_rbf,
manipulator_elman): ports, sizes, numbers."""
import numpy as np
import pytest

from neuroadapt.plants.manipulator import ArmModel, ArmParams
from neuroadapt.systems.joint_controller import NominalModelController, NominalParams
from neuroadapt.systems.joint_disturbance import DisturbanceGenerator, DisturbanceParams, disturbance
from neuroadapt.systems.joint_reference import (CommandGenerator, ReferenceParams, ReferencePrefilter,
                                                command, reference)
from neuroadapt.systems.manipulator_elman import ElmanController, ElmanParams
from neuroadapt.systems.manipulator_rbf import AdaptiveRbfController, RbfParams
from neuroadapt.systems.sign_robust_term import RobustSignTerm, RobustTermParams
from neuroadapt.systems.sliding_variable import SlidingParams, SlidingVariable, sliding_variable
from neuroadapt.systems.validation import validated
from neuroadapt.systems.networks.fixed_rbf import gaussian_features, rbf_centres

X = np.array([0.6, 0.3, 0.1, -0.2])
REF = np.array([1.0, 0.8, 0.3, 0.0, -0.1, 0.5])


def _out(system, port, inputs, t=0.0):
    ctx = system.CreateDefaultContext()
    ctx.SetTime(t)
    for name, value in inputs.items():
        system.GetInputPort(name).FixValue(ctx, value)
    return system.GetOutputPort(port).Eval(ctx)


def test_command_matches_paper_and_derivatives():
    p = ReferenceParams()
    for t in (0.0, 0.7, 3.3):
        c = command(p, t)
        w = 0.5 * np.pi
        np.testing.assert_allclose(c[:2], [1 + 0.2 * np.sin(w * t), 1 - 0.2 * np.cos(w * t)],
                                   atol=1e-12)
        h = 1e-5
        np.testing.assert_allclose(c[2:4], (command(p, t + h)[:2] - command(p, t - h)[:2]) / (2 * h),
                                   atol=1e-8)
        np.testing.assert_allclose(c[4:], (command(p, t + h)[2:4] - command(p, t - h)[2:4]) / (2 * h),
                                   atol=1e-8)
        np.testing.assert_allclose(_out(CommandGenerator(p), "command", {}, t), c, atol=1e-12)


def test_prefilter_starts_at_initial_state_and_joins_command():
    p = ReferenceParams(prefilter_rate_per_s=2.0)
    q0, qd0 = (0.6, 0.3), (0.0, 0.0)
    r0 = reference(p, 0.0, q0, qd0)
    np.testing.assert_allclose(r0[:4], [0.6, 0.3, 0.0, 0.0], atol=1e-12)
    h = 1e-5
    for t in (0.0 + 2 * h, 0.4, 1.5):
        r = reference(p, t, q0, qd0)
        rp, rm = reference(p, t + h, q0, qd0), reference(p, t - h, q0, qd0)
        np.testing.assert_allclose(r[2:4], (rp[:2] - rm[:2]) / (2 * h), atol=1e-7)
        np.testing.assert_allclose(r[4:], (rp[2:4] - rm[2:4]) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(reference(p, 15.0, q0, qd0), command(p, 15.0), atol=1e-9)
    # the Drake block (LinearSystem) gives the same numbers once its state is set
    pre = ReferencePrefilter(p, q0, qd0)
    ctx = pre.CreateDefaultContext()
    pre.set_initial_state(ctx)
    pre.GetInputPort("command").FixValue(ctx, command(p, 0.0))
    np.testing.assert_allclose(pre.GetOutputPort("reference").Eval(ctx), r0, atol=1e-12)
    with pytest.raises(ValueError, match="^prefilter_rate_per_s:"):
        ReferencePrefilter(ReferenceParams(), q0, qd0)


def test_sliding_variable_numbers_and_block():
    lam = (15.0, 15.0)
    s = sliding_variable(X, REF, lam)
    e = REF[:2] - X[:2]
    ed = REF[2:4] - X[2:]
    np.testing.assert_allclose(s, np.r_[e, ed, ed + 15 * e, REF[2:4] + 15 * e, REF[4:] + 15 * ed])
    block = SlidingVariable(SlidingParams(lam))
    assert block.GetOutputPort("sliding").size() == 10
    np.testing.assert_allclose(_out(block, "sliding", {"state": X, "reference": REF}), s, atol=1e-14)
    with pytest.raises(ValueError, match="^lam:"):
        validated(SlidingParams([1.0, -1.0]), "")


def test_robust_term_and_disturbance():
    s = np.zeros(10)
    s[4:6] = [0.2, -0.0001]
    out = _out(RobustSignTerm(RobustTermParams([0.5, 0.3])), "torque", {"sliding": s})
    np.testing.assert_allclose(out, [0.5, -0.3])
    p = DisturbanceParams()
    d = disturbance(X, REF, p)
    np.testing.assert_allclose(d, 2 + 3 * (REF[:2] - X[:2]) + 6 * (REF[2:4] - X[2:]))
    np.testing.assert_allclose(
        _out(DisturbanceGenerator(p), "disturbance", {"state": X, "command": REF}), d, atol=1e-14)


def _update(ctrl, inputs, period=None):
    ctx = ctrl.CreateDefaultContext()
    for name, value in inputs.items():
        ctrl.GetInputPort(name).FixValue(ctx, value)
    new = ctrl.EvalUniquePeriodicDiscreteUpdate(ctx)
    return ctx, [new.get_vector(i).CopyToVector() for i in range(new.num_groups())]


def test_nominal_controller_one_update():
    ctrl = NominalModelController(NominalParams(), ArmModel(ArmParams(), 0.4))
    s = sliding_variable(X, REF, (15.0, 15.0))
    robust = np.array([0.5, -0.5])
    _, (tau, _, diag) = _update(ctrl, {"state": X, "sliding": s, "robust_torque": robust})
    m, c, g = ArmModel(ArmParams()).terms(X[:2], X[2:])
    f0 = 0.4 * (m @ s[8:] + c @ s[6:8] + g)
    np.testing.assert_allclose(tau, f0 + 30 * s[4:6] + robust, atol=1e-10)
    np.testing.assert_allclose(diag[:2], f0, atol=1e-10)
    np.testing.assert_allclose(diag[2], 0.4 * np.linalg.norm(m), atol=1e-10)
    assert ctrl.GetOutputPort("torque").size() == 2


def test_rbf_controller_one_update_from_zero_weights():
    p = RbfParams(period_s=1e-3)
    ctrl = AdaptiveRbfController(p)
    assert (ctrl.n_q, ctrl.n_z) == (7, 7)
    s = sliding_variable(X, REF, (15.0, 15.0))
    ctx, (tau, learn, diag) = _update(ctrl, {"state": X, "sliding": s, "robust_torque": np.zeros(2)})
    np.testing.assert_allclose(tau, 30 * s[4:6])              # W(0) = 0: only K r
    np.testing.assert_allclose(diag, 0.0)
    r, qr_d, qr_dd = s[4:6], s[6:8], s[8:]
    xi_q = gaussian_features(X[:2], rbf_centres(p.centres, 2), 10.0)
    xi_z = gaussian_features(X, rbf_centres(p.centres, 4), 10.0)
    w_q, w_z = ctrl.unpack(learn)
    for k in range(2):
        for j in range(2):
            np.testing.assert_allclose(w_q[:, 2 * k + j], 1e-3 * 2.0 * xi_q * qr_dd[j] * r[k])
            np.testing.assert_allclose(w_z[:, 2 * k + j], 1e-3 * 0.1 * xi_z * qr_d[j] * r[k])
        np.testing.assert_allclose(w_q[:, 4 + k], 1e-3 * 5.0 * xi_q * r[k])
    # the next sample uses the learned weights: M_hat qr_dd + C_hat qr_d + G_hat
    ctx.get_mutable_discrete_state(1).SetFromVector(learn)
    new = ctrl.EvalUniquePeriodicDiscreteUpdate(ctx)
    m_hat = (xi_q @ w_q[:, :4]).reshape(2, 2)
    c_hat = (xi_z @ w_z).reshape(2, 2)
    g_hat = xi_q @ w_q[:, 4:]
    np.testing.assert_allclose(new.get_vector(0).CopyToVector(),
                               m_hat @ qr_dd + c_hat @ qr_d + g_hat + 30 * r, rtol=1e-12)
    with pytest.raises(ValueError, match="^leakage:"):
        validated(RbfParams(leakage="x"), "")


def test_elman_controller_one_update():
    p = ElmanParams(period_s=1e-3)
    ctrl = ElmanController(p)
    s = sliding_variable(X, REF, (2.0, 2.0))
    _, (tau, learn, diag) = _update(ctrl, {"state": X, "sliding": s, "robust_torque": np.zeros(2),
                                           "reference": REF})
    x_in = np.r_[s[:4], REF]
    g = gaussian_features(x_in, rbf_centres(p.centres, 10), 3.0)
    h = 0.5 * g                                   # context starts at 0, rho = 0.5
    np.testing.assert_allclose(diag[:2], 0.1 * h.sum() * np.ones(2), rtol=1e-12)
    np.testing.assert_allclose(tau, 0.1 * h.sum() + 30 * s[4:6], rtol=1e-12)
    w, ctx_next = ctrl.unpack(learn)
    np.testing.assert_allclose(w, 0.1 + 1e-3 * 20 * np.outer(h, s[4:6]), rtol=1e-12)
    np.testing.assert_allclose(ctx_next, h)
    with pytest.raises(ValueError, match="^feedback:"):
        validated(ElmanParams(feedback=1.0), "")
