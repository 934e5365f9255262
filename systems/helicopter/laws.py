"""The two inertia readings of paper 003's (67)/(68), as the alternatives of a tagged union.

(67)/(68) print f = -Omega x I Omega + B and g = A without I^-1, although (59b) has
I Omega_dot on the left.  Both the rate stage (68) and the DOB (67) take one of:

* ``Printed`` (``!Printed {}``, the default): as printed, the rate model is divided by
  D = 1, so the disturbance estimate chi_hat is in N m;
* ``Consistent`` (``!Consistent {}``): the general laws (44)/(46) with f and g
  premultiplied by I^-1, D = I, chi_hat in rad/s^2.
"""
import typing
from dataclasses import dataclass

import numpy as np


@dataclass
class Printed:
    """(67)/(68) as printed (no I^-1): chi_hat and the network output in N m."""

    unit = "N m"
    lumped = "h + d"

    def divisor(self, inertia) -> np.ndarray:
        """D of the rate model m = (-Omega x I Omega + A v_c + B) / D."""
        return np.ones(len(inertia))


@dataclass
class Consistent:
    """(44)/(46) with f, g premultiplied by I^-1: chi_hat and the network output in rad/s^2."""

    unit = "rad/s^2"
    lumped = "I^-1 (h + d)"

    def divisor(self, inertia) -> np.ndarray:
        return np.asarray(inertia, dtype=float).copy()


Law = typing.Union[Printed, Consistent]
