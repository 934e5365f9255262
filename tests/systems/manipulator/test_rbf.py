"""manipulator_rbf: the adaptive RBF controller (28) with law (33), element by element."""
import numpy as np
import pytest

from neuroadapt.systems.manipulator.rbf import (AdaptiveRbfController, EModification, Rbf,
                                               SigmaModification)
from neuroadapt.systems.networks.fixed_rbf import gaussian_features, rbf_centres
from neuroadapt.systems.manipulator.sliding_variable import sliding_variable
from neuroadapt.params import validated
from tests.systems.manipulator.helpers import REF, X, update


def test_rbf_controller_one_update_from_zero_weights():
    p = Rbf(period_s=1e-3)
    ctrl = AdaptiveRbfController(p)
    assert (ctrl.n_q, ctrl.n_z) == (7, 7)
    s = sliding_variable(X, REF, (15.0, 15.0))
    ctx, (tau, learn, diag) = update(ctrl, {"state": X, "sliding": s, "robust_torque": np.zeros(2)})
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
    with pytest.raises(ValueError, match=r"^leakage\.sigma: must be >= 0"):
        validated(Rbf(leakage=SigmaModification(sigma=-1.0)), "")


@pytest.mark.parametrize("leak,factor", [(SigmaModification(sigma=0.1), 1.0),
                                         (EModification(sigma=0.1), None)])
def test_rbf_leakage_pulls_every_weight_towards_zero(leak, factor):
    """From weights 1 with r = 0 the law (33) adds nothing: the update is the leakage
    alone, W(k+1) = W - dt sigma gain W (sigma-mod.) or - dt sigma gain ||r|| W (e-mod.)."""
    x = X.copy()
    ref = np.concatenate([x[:2], x[2:], [0.0, 0.0]])      # q = q_ref, qd = qd_ref: r = 0
    s = sliding_variable(x, ref, (15.0, 15.0))
    assert np.allclose(s[4:6], 0.0)
    p = Rbf(period_s=1e-3, weight0=1.0, leakage=leak)
    _, (_, learn, _) = update(AdaptiveRbfController(p), {"state": x, "sliding": s,
                                                        "robust_torque": np.zeros(2)})
    ctrl = AdaptiveRbfController(p)
    w_q, w_z = ctrl.unpack(learn)
    if factor is None:                                   # e-modification: ||r|| = 0
        np.testing.assert_allclose(learn, 1.0)
        return
    np.testing.assert_allclose(w_q[:, :4], 1.0 - 1e-3 * 0.1 * 2.0)   # gain Gamma_k
    np.testing.assert_allclose(w_q[:, 4:], 1.0 - 1e-3 * 0.1 * 5.0)   # gain N_k
    np.testing.assert_allclose(w_z, 1.0 - 1e-3 * 0.1 * 0.1)          # gain Q_k
