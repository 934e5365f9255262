"""manipulator_elman: the Elman compensator (14) with law (15)."""
import numpy as np
import pytest

from neuroadapt.systems.manipulator.elman import ElmanController, Elman
from neuroadapt.systems.networks.fixed_rbf import gaussian_features, rbf_centres
from neuroadapt.systems.manipulator.sliding_variable import sliding_variable
from neuroadapt.params import validated
from tests.systems.manipulator.helpers import REF, X, update


def test_elman_controller_oneupdate():
    p = Elman(period_s=1e-3)
    ctrl = ElmanController(p)
    s = sliding_variable(X, REF, (2.0, 2.0))
    _, (tau, learn, diag) = update(ctrl, {"state": X, "sliding": s, "robust_torque": np.zeros(2),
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
        validated(Elman(feedback=1.0), "")
