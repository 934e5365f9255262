"""The crane closed loop (paper 004): names, the baselines drop their networks, sizes and
periods set by the diagram, the divergence monitors from ``config.monitor``."""
import numpy as np

from neuroadapt.diagrams import crane as dg
from neuroadapt.plants.crane import PositionSign
from neuroadapt.systems.crane.reference import MinJerk


def _names(cl):
    return {s.get_name() for s in cl.diagram.GetSystems()}


def test_names_and_the_networks_are_optional():
    cl = dg.build(dg.Config(replay=None))
    names = _names(cl)
    assert not any(n.startswith("drake/") for n in names), names
    assert {"crane", "reference", "sliding_variable", "hji_controller", "force_saturation",
            "saturation_network", "disturbance_network", "disturbance_features",
            "compensation_sum"} <= names
    base = dg.build(dg.Config(saturation_network=None, disturbance_network=None, replay=None))
    names = _names(base)
    assert "saturation_network" not in names and "disturbance_network" not in names
    assert "no_compensation" in names and "saturation_network" not in base.loggers
    one = dg.build(dg.Config(saturation_network=None, replay=None))
    assert "compensation_sum" not in _names(one) and "disturbance_network" in _names(one)


def test_the_diagram_sets_sizes_periods_and_the_reference_start():
    c = dg.Config(replay=None, initial_position_m=[0.5, 0.0, 2.0])
    c.controller.period_s = 0.004
    cl = dg.build(c)
    net1, net2 = cl.systems["saturation_network"], cl.systems["disturbance_network"]
    assert net1.GetInputPort("features").size() == 3          # v_i per axis
    assert net2.GetInputPort("features").size() == 6          # (s_i, qd_i) per axis
    assert net1.bank.period_s == net2.bank.period_s == 0.004
    # a step reference is the target from t = 0; the min-jerk path starts at the initial position
    c.reference.profile = MinJerk()
    ref = dg.build(c).diagram.GetSubsystemByName("reference")
    ctx = ref.CreateDefaultContext()
    np.testing.assert_allclose(ref.GetOutputPort("reference").Eval(ctx)[:3], [0.5, 0.0, 2.0])


def test_the_monitors_come_from_config_monitor_and_the_friction_from_config_friction():
    c = dg.Config(replay=None, friction=PositionSign(force_N=1.0))
    c.monitor.travel_max_m = 5.0
    cl = dg.build(c)
    assert cl.systems["plant"].friction == PositionSign(force_N=1.0)
    ctx = cl.diagram.CreateDefaultContext()
    cl.set_initial_conditions(ctx)
    assert cl.monitor(ctx) is None
    cl.systems["plant"].set_state(ctx, np.r_[6.0, 0.0, 1.0, 0.0, 0.0, np.zeros(5)])
    assert "bridge travel x" in cl.monitor(ctx)
