"""Closed loops of paper 002: structure and a short simulation."""
import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from neuroadapt.diagrams.manipulator import ManipulatorConfig, build


def _names(diagram):
    return {s.get_name() for s in diagram.GetSystems()}


@pytest.mark.parametrize("controller,name", [("nominal", "nominal_model_controller"),
                                             ("rbf", "adaptive_rbf_controller"),
                                             ("elman", "elman_compensator")])
def test_structure(controller, name):
    cl = build(ManipulatorConfig(controller=controller))
    names = _names(cl.diagram)
    assert {"arm", "command", "disturbance", "disturbance_hold", "sliding_variable",
            "robust_sign_term", name} <= names
    assert "torque_limit" not in names and "reference_prefilter" not in names
    for key, logger in cl.loggers.items():
        assert len(cl.signals[key]) == logger.get_input_port().size()


def test_remedy_blocks_appear_when_configured():
    cl = build(ManipulatorConfig(controller="rbf", prefilter_rate_per_s=2.0, torque_limit_Nm=50.0))
    assert {"reference_prefilter", "torque_limit"} <= _names(cl.diagram)


def test_bad_config_names_field():
    with pytest.raises(ValueError, match="^controller:"):
        build(ManipulatorConfig(controller="pid"))
    with pytest.raises(ValueError, match="^log_period_s:"):
        build(ManipulatorConfig(log_period_s=0.003))


def _simulate(cfg, t_end):
    cl = build(cfg)
    sim = Simulator(cl.diagram)
    ctx = sim.get_mutable_context()
    cl.set_initial_conditions(ctx)
    sim.Initialize()
    sim.AdvanceTo(t_end)
    return cl, ctx


def test_initial_state_prefilter_and_torque_limit():
    cfg = ManipulatorConfig(controller="rbf", prefilter_rate_per_s=2.0, torque_limit_Nm=20.0)
    cl, ctx = _simulate(cfg, 0.5)
    st = cl.loggers["state"].FindLog(ctx)
    np.testing.assert_allclose(st.data()[:, 0], [0.6, 0.3, 0.0, 0.0], atol=1e-12)
    ref = cl.loggers["reference"].FindLog(ctx).data()
    np.testing.assert_allclose(ref[:4, 0], [0.6, 0.3, 0.0, 0.0], atol=1e-12)
    tau = cl.loggers["torque"].FindLog(ctx).data()
    assert np.max(np.abs(tau)) <= 20.0 + 1e-12
    assert cl.monitor(ctx) is None


def test_torque_is_held_between_samples():
    cfg = ManipulatorConfig(controller="nominal", controller_period_s=0.002, log_period_s=0.002)
    cl, ctx = _simulate(cfg, 0.1)
    log = cl.loggers["torque"].FindLog(ctx)
    assert np.all(np.isfinite(log.data()))
    np.testing.assert_allclose(np.diff(log.sample_times()), 0.002, atol=1e-12)
