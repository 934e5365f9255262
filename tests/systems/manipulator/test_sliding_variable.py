"""sliding_variable: e, e_dot, r, qr_dot, qr_ddot as a pure function and as a block."""
import numpy as np
import pytest

from neuroadapt.systems.manipulator.sliding_variable import SlidingParams, SlidingVariable, sliding_variable
from neuroadapt.params import validated
from tests.systems.manipulator.helpers import REF, X, port_value


def test_sliding_variable_numbers_and_block():
    lam = (15.0, 15.0)
    s = sliding_variable(X, REF, lam)
    e = REF[:2] - X[:2]
    ed = REF[2:4] - X[2:]
    np.testing.assert_allclose(s, np.r_[e, ed, ed + 15 * e, REF[2:4] + 15 * e, REF[4:] + 15 * ed])
    block = SlidingVariable(SlidingParams(lam))
    assert block.GetOutputPort("sliding").size() == 10
    np.testing.assert_allclose(port_value(block, "sliding", {"state": X, "reference": REF}), s, atol=1e-14)
    with pytest.raises(ValueError, match="^lam:"):
        validated(SlidingParams([1.0, -1.0]), "")
