"""laws: the two inertia readings of (67)/(68) as tagged-union alternatives."""
import numpy as np

from neuroadapt.systems.helicopter.laws import Consistent, Printed


def test_divisor_and_units_of_each_reading():
    inertia = [0.18, 0.34, 0.28]
    np.testing.assert_array_equal(Printed().divisor(inertia), [1.0, 1.0, 1.0])
    np.testing.assert_array_equal(Consistent().divisor(inertia), inertia)
    assert (Printed.unit, Consistent.unit) == ("N m", "rad/s^2")
    assert Printed() != Consistent()
