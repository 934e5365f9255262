"""sign_robust_term (k sgn r) and joint_disturbance (d = d1 + d2 e + d3 e_dot)."""
import numpy as np

from neuroadapt.systems.manipulator.joint_disturbance import DisturbanceGenerator, DisturbanceParams, disturbance
from neuroadapt.systems.manipulator.sign_robust_term import RobustSignTerm, RobustTermParams
from tests.systems.manipulator.helpers import REF, X, port_value


def test_robust_term_and_disturbance():
    s = np.zeros(10)
    s[4:6] = [0.2, -0.0001]
    out = port_value(RobustSignTerm(RobustTermParams([0.5, 0.3])), "torque", {"sliding": s})
    np.testing.assert_allclose(out, [0.5, -0.3])
    p = DisturbanceParams()
    d = disturbance(X, REF, p)
    np.testing.assert_allclose(d, 2 + 3 * (REF[:2] - X[:2]) + 6 * (REF[2:4] - X[2:]))
    np.testing.assert_allclose(
        port_value(DisturbanceGenerator(p), "disturbance", {"state": X, "command": REF}), d, atol=1e-14)
