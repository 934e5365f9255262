"""Linear short-period plant of paper 000, Sec. II.E."""
import numpy as np
import pytest

from neuroadapt.params import validated
from pydrake.systems.primitives import Linearize

from neuroadapt.plants.short_period import ShortPeriodParams, ShortPeriodPlant, derivatives


def test_ports_and_sizes():
    p = ShortPeriodPlant()
    assert p.GetInputPort("elevators").size() == 2
    assert p.GetOutputPort("state").size() == 2
    assert p.num_continuous_states() == 2


def test_drake_plant_matches_derivatives():
    plant = ShortPeriodPlant()
    ctx = plant.CreateDefaultContext()
    x, u = np.array([0.05, -0.02]), np.array([0.01, -0.03])
    plant.set_state(ctx, x)
    plant.GetInputPort("elevators").FixValue(ctx, u)
    xdot = plant.EvalTimeDerivatives(ctx).CopyToVector()
    A = np.array([[-0.6485, 0.8883], [0.8122, -0.6491]])
    B = np.array([[-0.0470, -0.0470], [-1.7134, -1.7134]])
    np.testing.assert_allclose(xdot, A @ x + B @ u, rtol=1e-14)
    np.testing.assert_allclose(derivatives(x, u), A @ x + B @ u, rtol=1e-14)


def test_pitch_unstable_as_the_paper_says():
    ev = np.sort(np.linalg.eigvals(ShortPeriodParams().A_matrix).real)
    assert ev[0] == pytest.approx(-1.50, abs=0.01)
    assert ev[1] == pytest.approx(0.20, abs=0.01)


def test_linearize_recovers_A_and_B():
    plant = ShortPeriodPlant()
    ctx = plant.CreateDefaultContext()
    plant.GetInputPort("elevators").FixValue(ctx, np.zeros(2))
    lin = Linearize(plant, ctx)
    np.testing.assert_allclose(lin.A(), ShortPeriodParams().A_matrix, atol=1e-12)
    np.testing.assert_allclose(lin.B(), ShortPeriodParams().B_matrix, atol=1e-12)


def test_bad_matrix_names_the_field():
    with pytest.raises(ValueError, match="A"):
        validated(ShortPeriodParams(A=((1.0, 2.0),)))
