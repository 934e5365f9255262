"""RBV closed loop (diagrams/rbv.py): wiring, initial conditions, baseline, determinism."""
import math

import numpy as np
import pytest
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator

from neuroadapt.diagrams import rbv as dg
from neuroadapt.plants.rbv import MomentPerturbation
from neuroadapt.params import validate
from neuroadapt.scenarios.loading import load_scenario
from neuroadapt.systems.rbv.robust_term import RobustTermParams


def _run(config, T, seed=0):
    """The loop of ``config`` with the rbv scenario's own integrator (fixed 10 ms RK3)."""
    cl = dg.build(config, seed)
    sim = Simulator(cl.diagram)
    ApplySimulatorConfig(load_scenario("rbv").spec.integrator, sim)
    ctx = sim.get_mutable_context()
    cl.set_initial_conditions(ctx)
    sim.AdvanceTo(T)
    return cl, {k: l.FindLog(ctx).data().T for k, l in cl.loggers.items()}


def test_nn_input_gain_forms_errors_and_xi():
    G = dg.nn_input_gain()
    wd, wdd = np.array([0.1, 0.2, 0.3]), np.array([1.0, 2.0, 3.0])
    x = np.arange(12) * 0.01
    y = G @ np.concatenate([wd, wdd, x])
    assert np.allclose(y[0:3], wd - x[9:12]) and np.allclose(y[3:6], wd)
    assert np.allclose(y[6:9], wdd) and np.allclose(y[9:12], wd - x[9:12])


def test_loops_build_and_log_what_the_family_needs():
    nn = dg.build(dg.Config(controller=dg.Nn(robust_term=RobustTermParams(upsilon=0.05))))
    assert {"weight_norms", "psi", "v_ad", "v_rb", "vehicle", "reference", "command",
            "moment_command", "moment", "air_data", "rate_reference"} <= set(nn.loggers)
    base = dg.build(dg.Config(controller=dg.Ndi()))
    assert "weight_norms" not in base.loggers and "psi" not in base.loggers
    ablation = dg.build(dg.Config(controller=dg.Nn(robust_term=None)))
    assert "weight_norms" in ablation.loggers and "psi" not in ablation.loggers
    assert [e.time_s for e in nn.events] == [2.0, 10.0, 25.0, 30.0, 45.0, 50.0]


def test_initial_conditions_start_in_the_reference():
    cfg = dg.Config(controller=dg.Ndi())
    cfg.command.times_s = [0.0]
    cfg.command.alpha_deg, cfg.command.beta_deg, cfg.command.bank_deg = [2.0], [0.0], [0.0]
    cl, logs = _run(cfg, 2.0)
    x = logs["vehicle"]
    # holding the initial attitude: the vehicle stays at alpha = 2 deg, bank 0
    assert np.degrees(np.abs(x[:, 6] - math.radians(2.0))).max() < 0.05
    assert np.degrees(np.abs(x[:, 8])).max() < 1e-6
    assert np.allclose(logs["reference"][0], [math.radians(2.0), 0.0, 0.0])


def test_same_seed_is_bit_identical_and_seed_changes_V0():
    cfg = dg.Config()
    cfg.plant.perturbation = MomentPerturbation(scale=[1.3, 1.3, 1.3])
    _, a = _run(cfg, 3.0)
    _, b = _run(cfg, 3.0)
    _, c = _run(cfg, 3.0, seed=1)
    assert np.array_equal(a["vehicle"], b["vehicle"])
    assert not np.array_equal(a["weight_norms"], c["weight_norms"])


def test_bad_config_names_the_field():
    cfg = dg.Config()
    cfg.command.alpha_deg = [2.0]
    with pytest.raises(ValueError, match=r"^config\.command\.alpha_deg: must be a vector of length 7"):
        validate(cfg, "config")
    cfg = dg.Config()
    cfg.controller.shl.input_scale = [1.0] * 4
    with pytest.raises(ValueError, match=r"^config\.controller\.shl\.input_scale: must have 9 entries"):
        validate(cfg, "config")
    cfg = dg.Config(period_s=0.1)
    with pytest.raises(ValueError, match=r"^config\.rate_filter\.tau_s: must be >= the controller period"):
        validate(cfg, "config")
