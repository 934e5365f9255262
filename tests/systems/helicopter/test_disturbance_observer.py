"""Disturbance observer (67) of paper 003."""
import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from neuroadapt.plants import helicopter as heli
from neuroadapt.systems.helicopter.backstepping import RateModel
from neuroadapt.systems.helicopter.disturbance_observer import DisturbanceObserver, DobParams
from neuroadapt.systems.helicopter.laws import Consistent, Printed


def _loop(law, d_const):
    """Open-loop helicopter at hover trim with a constant torque disturbance, DOB watching."""
    hp = heli.HelicopterParams(disturbance_amplitude_N_m=d_const, disturbance_frequency_rad_s=0.0,
                               disturbance_phase_rad=math.pi / 2, delay_term_gain=0.0)
    A, B = heli.rotor_matrices(hp)
    b = DiagramBuilder()
    plant = b.AddSystem(heli.HelicopterPlant(hp))
    u = b.AddSystem(ConstantVectorSource(heli.hover_trim(hp)))
    zero3 = b.AddSystem(ConstantVectorSource(np.zeros(3)))
    zero6 = b.AddSystem(ConstantVectorSource(np.zeros(6)))
    model = RateModel(inertia_kg_m2=hp.inertia_kg_m2, A=A.tolist(), B=B.tolist())
    dob = b.AddSystem(DisturbanceObserver(DobParams(), eta=6.0, model=model, law=law))
    b.Connect(u.get_output_port(), plant.GetInputPort("v_c"))
    b.Connect(zero6.get_output_port(), plant.GetInputPort("delayed_rates"))
    b.Connect(plant.GetOutputPort("rates"), dob.GetInputPort("rates"))
    b.Connect(u.get_output_port(), dob.GetInputPort("v_c"))
    b.Connect(zero3.get_output_port(), dob.GetInputPort("nn_output"))
    b.Connect(zero3.get_output_port(), dob.GetInputPort("rate_error"))
    diagram = b.Build()
    sim = Simulator(diagram)
    sim.AdvanceTo(0.8)          # short: the rates grow (no control) and the gyro term stays small
    return dob.GetOutputPort("estimate").Eval(dob.GetMyContextFromRoot(sim.get_context())), hp


def test_ports_and_sizes():
    dob = DisturbanceObserver()
    for name in ("rates", "v_c", "nn_output", "rate_error"):
        assert dob.GetInputPort(name).size() == 3
    assert dob.GetOutputPort("estimate").size() == 3


@pytest.mark.parametrize("law", [Consistent(), Printed()], ids=["consistent", "printed"])
def test_converges_on_a_constant_disturbance(law):
    est, hp = _loop(law, 0.02)
    I = np.asarray(hp.inertia_kg_m2)
    # consistent: chi = I^-1 d (rate units). printed: the model omits I^-1, so the DOB sees
    # Omega_dot - (A v + B - Omega x I Omega) = I^-1 d + (1 - I^-1)(Omega x I Omega); with a
    # small d the rates stay below 0.1 rad/s and the gyro part is < 1e-3 of the estimate.
    expected = 0.02 / I
    # eta T = 0.12 per sample, 40 samples: residual exp(-4.8) ~ 1 % of the step
    assert np.allclose(est, expected, rtol=0.03)


def test_bad_parameters():
    with pytest.raises(ValueError, match="^eta: must be < 2 / period_s = 100"):
        DisturbanceObserver(eta=200.0)
    with pytest.raises(ValueError, match="inertia_kg_m2"):
        DisturbanceObserver(model=RateModel(inertia_kg_m2=[0.1, 0.0, 0.1]))
