"""sign_robust_term: k sgn(r) on the sliding output's r."""
import numpy as np

from neuroadapt.systems.manipulator.sign_robust_term import RobustSignTerm, RobustSignTermParams
from tests.systems.manipulator.helpers import port_value


def test_robust_sign_term():
    s = np.zeros(10)
    s[4:6] = [0.2, -0.0001]
    term = RobustSignTerm(RobustSignTermParams([0.5, 0.3]))
    assert term.GetInputPort("sliding").size() == 10 and term.GetOutputPort("torque").size() == 2
    np.testing.assert_allclose(port_value(term, "torque", {"sliding": s}), [0.5, -0.3])
    s[4:6] = 0.0                                         # sgn(0) = 0
    np.testing.assert_allclose(port_value(term, "torque", {"sliding": s}), [0.0, 0.0])
