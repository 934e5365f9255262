"""joint_disturbance: d = d1 + d2 e + d3 e_dot (paper 002, section 4)."""
import numpy as np

from neuroadapt.systems.manipulator.joint_disturbance import DisturbanceGenerator, DisturbanceParams, disturbance
from tests.systems.manipulator.helpers import REF, X, port_value


def test_disturbance():
    p = DisturbanceParams()
    d = disturbance(X, REF, p)
    np.testing.assert_allclose(d, 2 + 3 * (REF[:2] - X[:2]) + 6 * (REF[2:4] - X[2:]))
    np.testing.assert_allclose(
        port_value(DisturbanceGenerator(p), "disturbance", {"state": X, "command": REF}), d, atol=1e-14)
