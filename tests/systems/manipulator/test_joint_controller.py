"""joint_controller: the nominal-model controller (6)-(7) with its MultibodyPlant model."""
import numpy as np

from neuroadapt.plants.manipulator import ArmModel, ArmParams
from neuroadapt.systems.manipulator.joint_controller import NominalModelController, Nominal
from neuroadapt.systems.manipulator.sliding_variable import sliding_variable
from tests.systems.manipulator.helpers import REF, X, update


def test_nominal_controller_oneupdate():
    ctrl = NominalModelController(Nominal(), ArmModel(ArmParams(), 0.4))
    s = sliding_variable(X, REF, (15.0, 15.0))
    robust = np.array([0.5, -0.5])
    _, (tau, _, diag) = update(ctrl, {"state": X, "sliding": s, "robust_torque": robust})
    m, c, g = ArmModel(ArmParams()).terms(X[:2], X[2:])
    f0 = 0.4 * (m @ s[8:] + c @ s[6:8] + g)
    np.testing.assert_allclose(tau, f0 + 30 * s[4:6] + robust, atol=1e-10)
    np.testing.assert_allclose(diag[:2], f0, atol=1e-10)
    np.testing.assert_allclose(diag[2], 0.4 * np.linalg.norm(m), atol=1e-10)
    assert ctrl.GetOutputPort("torque").size() == 2
