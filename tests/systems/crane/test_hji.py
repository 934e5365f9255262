"""hji: the HJI sliding-mode law (7), (12), (13) and its discrete controller block."""
import numpy as np
import pytest

from neuroadapt.plants.crane import CraneLagrangian
from neuroadapt.systems.crane.hji import HjiParams, HjiSlidingController, hji_command
from neuroadapt.systems.crane.reduced import reduce_model
from neuroadapt.systems.crane.sliding import sliding_variable
from tests.systems.crane.helpers import P, REF, X
from tests.systems.crane.helpers import terms as model_terms


def test_hji_law_gives_the_closed_loop_of_eq_9():
    """With v of (13) applied unsaturated and D = 0, Mbar sdot = -(1 + 1/gamma^2) s + delta_hat."""
    hp = HjiParams(gamma=0.4)
    model = CraneLagrangian(P)
    sp = hp.sliding
    s = sliding_variable(sp, X, REF)
    dh = np.array([0.3, -0.2, 0.1])
    v, terms = hji_command(model, hp, X, REF, s, dh)
    assert np.allclose(terms.reshape(3, 3).sum(axis=0) + dh, v)
    m, c, g = model_terms()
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
