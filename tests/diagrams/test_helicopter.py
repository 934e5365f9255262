"""The helicopter closed loop (paper 003): wiring, names, configuration errors, a smoke run."""
import math

import numpy as np
import pytest

from neuroadapt.diagrams import helicopter as dg
from neuroadapt.params import validate
from neuroadapt.scenarios import loading, simulation
from neuroadapt.systems.helicopter.laws import Consistent


def test_every_system_has_a_readable_name_and_the_baselines_drop_their_blocks():
    cl = dg.build(dg.Config())
    names = {s.get_name() for s in cl.diagram.GetSystems()}
    assert not any(n.startswith("drake/") for n in names), names
    assert {"helicopter", "rate_history_delay", "prescribed_performance", "virtual_rate_stage",
            "rate_stage", "rbf_network", "dob"} <= names
    c = dg.Config(nn=None, dob=None)
    names = {s.get_name() for s in dg.build(c).diagram.GetSystems()}
    assert "rbf_network" not in names and "dob" not in names and "zero" in names
    assert dg.build(c).diagram.get_name() == "helicopter_backstepping"


def test_the_law_and_the_network_size_come_from_the_config():
    cl = dg.build(dg.Config(law=Consistent()))
    assert isinstance(cl.systems["rate_stage"].law, Consistent)
    assert isinstance(cl.systems["dob"].law, Consistent)
    assert cl.signals["dob_estimate"][0] == "chi_p [rad/s^2]"
    nn = cl.systems["rbf_network"]
    assert (nn.period_s, nn.output_gain) == (0.02, pytest.approx(1.0 / 6.0))
    assert nn.GetInputPort("input").size() == 6


def test_smoke_run_follows_the_reference_and_the_delay_feeds_the_plant():
    sc = loading.load_scenario("helicopter-ppc", ["duration_s=3"])
    data = simulation.simulate(sc)
    assert data.status == "ok"
    x = data.values["state"][-1]
    t = data.times["state"][-1]
    ref = np.array([0.3 * math.sin(t), 0.3 * math.cos(t) - 0.3, 0.2 * math.sin(0.5 * t)])
    assert np.all(np.abs(x[:3] - ref) < 0.1)
    # the plant's delayed-rate input is wired to the delay buffer's output
    cl = dg.build(sc.config)
    plant, delay = cl.systems["plant"], cl.systems["delay"]
    conn = cl.diagram.connection_map()
    src = conn[(plant, plant.GetInputPort("delayed_rates").get_index())]
    assert src == (delay, delay.GetOutputPort("delayed").get_index())


def test_bad_configuration_names_the_field():
    c = dg.Config()
    c.performance_bound.rho0_rad = [1.5, 1.5]
    with pytest.raises(ValueError, match="config.performance_bound"):
        validate(c, "config")
    with pytest.raises(ValueError, match="config.plant.inertia_kg_m2"):
        validate(dg.Config(plant=dg.HelicopterParams(inertia_kg_m2=[0.1, 0.0, 0.1])), "config")


def test_a_start_outside_the_performance_bound_is_refused():
    c = dg.Config(initial_attitude_rad=[1.6, 0.0, 0.0])        # rho0 = 1.5 rad on roll
    with pytest.raises(ValueError, match=r"config.initial_attitude_rad\[0\]: the initial error "
                                         r"1.6 rad .* rho0_rad\[0\] = 1.5 rad"):
        validate(c, "config")
    validate(dg.Config(initial_attitude_rad=[1.4, 0.0, 0.0]), "config")   # inside: accepted
