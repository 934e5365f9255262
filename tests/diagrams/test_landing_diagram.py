"""Landing loop: trim derivatives of NN1's inputs against the spec's check values, the
linear-inversion term reproduces q_dot through the plant, the loop builds, starts in
equilibrium and tracks for a few seconds (short CI form)."""
import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from neuroadapt.diagrams import landing as L
from neuroadapt.plants.f16 import model as m

SPEC = {"Clda": -0.1375, "Cmde": -0.5792, "Cndr": -0.0855, "Cma": 0.1479, "Cmq": -6.715,
        "Clp": -0.381, "Cnr": -0.397, "Clb": -0.201, "Cnb": 0.221}


def test_trim_derivatives_match_spec():
    cfg = L.Config()
    tr = L.start_trim(cfg)
    dv = L.trim_derivatives(tr, cfg.plant.f16())
    for k, v in SPEC.items():
        assert dv[k] == pytest.approx(v, rel=3e-3), k      # the spec prints 3-4 digits
    assert dv["qbar"] == pytest.approx(3983.0, rel=1e-3)
    assert math.degrees(tr.state[1]) == pytest.approx(11.314, abs=1e-3)
    assert tr.controls[0] == pytest.approx(0.1597, abs=1e-4)


def test_pitch_inversion_term_gives_the_pseudo_control():
    """I_yy v2/(qbar S cbar C_mde) of elevator (both surfaces) changes q_dot by v2."""
    cfg = L.Config()
    tr = L.start_trim(cfg)
    p = cfg.plant.f16()
    dv = L.trim_derivatives(tr, p)
    terms = L.nn1_terms(dv)
    v2 = 0.02
    de = terms[1] * v2 / dv["qbar"]
    u = np.array(tr.controls, float)
    u[1] += de
    u[2] += de
    qdot = m.derivatives(tr.state, u, [0, 0, 0], p)[7]
    assert qdot == pytest.approx(v2, rel=0.02)


def test_loop_builds_and_holds_the_start_for_a_few_seconds():
    cfg = L.Config()
    cfg.wind.turbulence.enabled = False
    cfg.wind.east_steps_mps = []
    cfg.wind.down_steps_mps = []
    cl = L.build(cfg, seed=0)
    sim = Simulator(cl.diagram)
    ctx = sim.get_mutable_context()
    cl.set_initial_conditions(ctx)
    sim.AdvanceTo(4.0)
    x = cl.systems["plant"].GetOutputPort("state").Eval(
        cl.systems["plant"].GetMyContextFromRoot(ctx))
    assert cl.monitor(ctx) is None and cl.stop_reason(ctx) is None
    assert abs(x[11] - 600.0) < 3.0            # altitude held
    assert abs(x[0] - 83.0) < 3.0
    assert abs(x[10] - (1667.29 - 4.0 * 83.0)) < 5.0    # flying west on segment 1
    assert abs(math.degrees(x[3])) < 1.0
    for key in ("state", "controls", "path", "nn1", "nn2", "nn3", "wind"):
        assert key in cl.loggers


def test_config_checks_name_the_field():
    cfg = L.Config(allocation="msrc")
    with pytest.raises(ValueError, match="nn1.Omega"):
        L.build(cfg)
    cfg = L.Config(controller="pid")
    with pytest.raises(ValueError, match="controller"):
        L.build(cfg)


def test_ndi_loop_holds_the_start():
    cfg = L.Config(controller="ndi")
    cfg.wind.turbulence.enabled = False
    cfg.wind.east_steps_mps = []
    cfg.wind.down_steps_mps = []
    cl = L.build(cfg, seed=0)
    sim = Simulator(cl.diagram)
    ctx = sim.get_mutable_context()
    cl.set_initial_conditions(ctx)
    sim.AdvanceTo(3.0)
    plant = cl.systems["plant"]
    x = plant.GetOutputPort("state").Eval(plant.GetMyContextFromRoot(ctx))
    assert abs(x[11] - 600.0) < 1.0 and abs(x[0] - 83.0) < 1.0 and abs(x[3]) < 0.01


def test_initial_offset_and_speed_signal():
    """The robustness variant moves the start (north = right of the westbound first
    segment, and up); the guidance sees the cross-track; bad values name the field."""
    cfg = L.Config(initial_offset_m=[30.0, -20.0], speed_signal="inertial")
    cl = L.build(cfg, seed=0)
    ctx = cl.diagram.CreateDefaultContext()
    cl.set_initial_conditions(ctx)
    plant = cl.systems["plant"]
    x = plant.GetOutputPort("state").Eval(plant.GetMyContextFromRoot(ctx))
    x_ref = L.build(L.Config(), seed=0)
    ctx0 = x_ref.diagram.CreateDefaultContext()
    x_ref.set_initial_conditions(ctx0)
    x0 = x_ref.systems["plant"].GetOutputPort("state").Eval(
        x_ref.systems["plant"].GetMyContextFromRoot(ctx0))
    assert x[9] - x0[9] == pytest.approx(30.0, abs=1e-9)     # north
    assert x[10] - x0[10] == pytest.approx(0.0, abs=1e-9)
    assert x[11] - x0[11] == pytest.approx(-20.0, abs=1e-9)
    g = cl.systems["guidance"]
    y = g.evaluate(list(map(float, x)), 1, -1.0, 0.0)[3][1]
    assert y == pytest.approx(30.0, abs=1e-6)                 # + right of the path
    assert cl.systems["nn3"].params.speed_signal == "inertial"
    with pytest.raises(ValueError, match="speed_signal"):
        L.build(L.Config(speed_signal="ground"))
    with pytest.raises(ValueError, match="initial_offset_m"):
        L.build(L.Config(initial_offset_m=[0.0]))
