"""Closed loops of paper 002: structure and a short simulation."""
import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from neuroadapt.diagrams.manipulator import Config, build
from neuroadapt.systems.manipulator.joint_controller import NominalParams
from neuroadapt.systems.manipulator.elman import ElmanParams
from neuroadapt.systems.manipulator.rbf import RbfParams

PARAMS = {"nominal": NominalParams, "rbf": RbfParams, "elman": ElmanParams}


def _config(controller="rbf", prefilter=0.0, period_s=0.002, **kw):
    cfg = Config(controller=PARAMS[controller](period_s=period_s), **kw)
    cfg.reference.prefilter_rate_per_s = prefilter
    return cfg


def _names(diagram):
    return {s.get_name() for s in diagram.GetSystems()}


@pytest.mark.parametrize("controller,name", [("nominal", "nominal_model_controller"),
                                             ("rbf", "adaptive_rbf_controller"),
                                             ("elman", "elman_compensator")])
def test_structure(controller, name):
    cl = build(_config(controller))
    names = _names(cl.diagram)
    assert {"arm", "command", "disturbance", "disturbance_hold", "sliding_variable",
            "robust_sign_term", name} <= names
    assert "torque_limit" not in names and "reference_prefilter" not in names
    for key, logger in cl.loggers.items():
        assert len(cl.signals[key]) == logger.get_input_port().size()


def test_remedy_blocks_appear_when_configured():
    cl = build(_config("rbf", prefilter=2.0, torque_limit_Nm=50.0))
    assert {"reference_prefilter", "torque_limit"} <= _names(cl.diagram)


def test_bad_config_names_field():
    with pytest.raises(ValueError, match=r"^config\.controller\.K: must be a vector of length 2"):
        build(Config(controller=RbfParams(K=[1.0])))
    with pytest.raises(ValueError, match="^config.log_period_s:"):
        build(_config(log_period_s=0.003))


def _simulate(cfg, t_end):
    cl = build(cfg)
    sim = Simulator(cl.diagram)
    ctx = sim.get_mutable_context()
    cl.set_initial_conditions(ctx)
    sim.Initialize()
    sim.AdvanceTo(t_end)
    return cl, ctx


def test_initial_state_prefilter_and_torque_limit():
    cfg = _config("rbf", prefilter=2.0, torque_limit_Nm=20.0)
    cl, ctx = _simulate(cfg, 0.5)
    st = cl.loggers["state"].FindLog(ctx)
    np.testing.assert_allclose(st.data()[:, 0], [0.6, 0.3, 0.0, 0.0], atol=1e-12)
    ref = cl.loggers["reference"].FindLog(ctx).data()
    np.testing.assert_allclose(ref[:4, 0], [0.6, 0.3, 0.0, 0.0], atol=1e-12)
    tau = cl.loggers["torque"].FindLog(ctx).data()
    assert np.max(np.abs(tau)) <= 20.0 + 1e-12
    assert cl.monitor(ctx) is None


def test_torque_is_held_between_samples():
    cfg = _config("nominal", log_period_s=0.002)
    cl, ctx = _simulate(cfg, 0.1)
    log = cl.loggers["torque"].FindLog(ctx)
    assert np.all(np.isfinite(log.data()))
    np.testing.assert_allclose(np.diff(log.sample_times()), 0.002, atol=1e-12)
