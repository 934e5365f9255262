"""The helicopter closed loop (paper 003): wiring, names, configuration errors, a smoke run."""
import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from neuroadapt.diagrams import helicopter as dg


def test_every_system_has_a_readable_name_and_the_baselines_drop_their_blocks():
    cl = dg.build(dg.Config())
    names = {s.get_name() for s in cl.diagram.GetSystems()}
    assert not any(n.startswith("drake/") for n in names), names
    assert {"helicopter", "rate_history_delay", "prescribed_performance", "virtual_rate_stage",
            "rate_stage", "rbf_network", "dob"} <= names
    c = dg.Config(use_nn=False, use_dob=False)
    names = {s.get_name() for s in dg.build(c).diagram.GetSystems()}
    assert "rbf_network" not in names and "dob" not in names and "zero" in names


def test_smoke_run_follows_the_reference_and_the_delay_feeds_the_plant():
    cl = dg.build(dg.Config())
    sim = Simulator(cl.diagram)
    cl.set_initial_conditions(sim.get_mutable_context())
    sim.AdvanceTo(3.0)
    ctx = sim.get_context()
    log = cl.loggers["state"].FindLog(ctx)
    assert np.all(np.isfinite(log.data()))
    x = log.data()[:, -1]
    t = log.sample_times()[-1]
    ref = np.array([0.3 * math.sin(t), 0.3 * math.cos(t) - 0.3, 0.2 * math.sin(0.5 * t)])
    assert np.all(np.abs(x[:3] - ref) < 0.1)
    # the plant's delayed-rate input is the logged rate 0.1 s and 0.3 s earlier
    plant, delay = cl.systems["plant"], cl.systems["delay"]
    dr = delay.GetOutputPort("delayed").Eval(delay.GetMyContextFromRoot(ctx))
    ts = log.sample_times()
    for k, lag in ((0, 0.1), (1, 0.3)):
        i = int(np.argmin(np.abs(ts - (ts[-1] - 0.005 - lag))))   # last buffer sample was 5 ms ago
        assert np.allclose(dr[3 * k:3 * k + 3], log.data()[3:, i], atol=1e-9)


def test_bad_configuration_names_the_field():
    with pytest.raises(ValueError, match="config.law"):
        dg.build(dg.Config(law="other"))
    c = dg.Config()
    c.envelope.rho0_rad = [1.5, 1.5]
    with pytest.raises(ValueError, match="config.envelope"):
        dg.build(c)
    with pytest.raises(ValueError, match="config.plant.inertia_kg_m2"):
        dg.build(dg.Config(plant=dg.HelicopterParams(inertia_kg_m2=[0.1, 0.0, 0.1])))
