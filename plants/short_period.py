"""Linear short-period model of paper 000, Sec. II.E.

    [alpha_dot]   [-0.6485  0.8883] [alpha]   [-0.0470 -0.0470] [d_el]
    [  q_dot  ] = [ 0.8122 -0.6491] [  q  ] + [-1.7134 -1.7134] [d_er]

alpha [rad], q [rad/s], left/right elevator [rad].  Pitch-unstable: eigenvalues
about +0.20 and -1.50 rad/s.  ``ShortPeriodPlant`` wraps Drake's C++
``LinearSystem`` (scalar-convertible, so ``Linearize`` and autodiff work) with
named ports; ``derivatives`` is the same model as a pure function.
"""
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import LinearSystem

from neuroadapt.params import check_shape, validated

PAPER_A = [[-0.6485, 0.8883], [0.8122, -0.6491]]
PAPER_B = [[-0.0470, -0.0470], [-1.7134, -1.7134]]
STATE_LABELS = ["alpha [rad]", "q [rad/s]"]


@dataclass
class ShortPeriodParams:
    """A (2x2) and B (2x2: columns left, right elevator), SI units."""

    A: list[list[float]] = field(default_factory=lambda: [list(r) for r in PAPER_A])
    B: list[list[float]] = field(default_factory=lambda: [list(r) for r in PAPER_B])

    def check(self) -> None:
        check_shape("A", self.A, (2, 2))
        check_shape("B", self.B, (2, 2))

    @property
    def A_matrix(self) -> np.ndarray:
        return np.asarray(self.A, dtype=float)

    @property
    def B_matrix(self) -> np.ndarray:
        return np.asarray(self.B, dtype=float)


def derivatives(x, u, params: ShortPeriodParams | None = None) -> np.ndarray:
    """xdot = A x + B u with x = [alpha, q], u = [d_el, d_er]."""
    params = params or ShortPeriodParams()
    return params.A_matrix @ np.asarray(x, float) + params.B_matrix @ np.asarray(u, float)


class ShortPeriodPlant(Diagram):
    """The linear short-period model as a continuous-time system.

    Input ports: ``elevators`` (2: left, right) [rad].
    Output ports: ``state`` (2: alpha [rad], q [rad/s]).
    """

    def __init__(self, params: ShortPeriodParams | None = None, name: str = "aircraft"):
        super().__init__()
        self.params = params = validated(params or ShortPeriodParams())
        b = DiagramBuilder()
        lin = b.AddNamedSystem("short_period_dynamics", LinearSystem(
            params.A_matrix, params.B_matrix, np.eye(2), np.zeros((2, 2))))
        b.ExportInput(lin.get_input_port(), "elevators")
        b.ExportOutput(lin.get_output_port(), "state")
        self._lin = lin
        b.BuildInto(self)
        self.set_name(name)

    def set_state(self, context, x) -> None:
        """Set [alpha, q] in this diagram's ``context``."""
        self.GetMutableSubsystemContext(self._lin, context).SetContinuousState(
            np.asarray(x, dtype=float))
