"""The sliding-mode robust term k sgn(r) of paper 002 (eq. 7 / 14 / 28)."""
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import LeafSystem

from neuroadapt.systems.manipulator.joint_reference import N
from neuroadapt.systems.manipulator.sliding_variable import SLIDING_SIZE
from neuroadapt.params import check_nonnegative, check_size, validated


@dataclass
class RobustSignTermParams:
    """tau_r = gain * sgn(r) [N m] per joint."""

    gain: list[float] = field(default_factory=lambda: [0.5, 0.5])

    def check(self) -> None:
        check_size("gain", self.gain, N)
        for v in self.gain:
            check_nonnegative("gain", v)


def robust_term(r, gain) -> np.ndarray:
    """gain * sgn(r) (sgn(0) = 0)."""
    return np.asarray(gain, dtype=float) * np.sign(np.asarray(r, dtype=float))


class RobustSignTerm(LeafSystem):
    """k sgn(r), sampled by the controller.

    Input ports: ``sliding`` (10) [rad, rad/s, ...; uses r]. Output ports: ``torque``
    (2) = gain sgn(r) [N m].

    Feedthrough without state: in the closed loops only the discrete controller
    reads it (input ``robust_torque``), so it is sampled and held at the
    controller rate together with the rest of the control law.
    """

    def __init__(self, params: RobustSignTermParams | None = None):
        super().__init__()
        self.params = params = validated(params or RobustSignTermParams())
        gain = np.array(params.gain)
        port = self.DeclareVectorInputPort("sliding", SLIDING_SIZE)
        self.DeclareVectorOutputPort(
            "torque", N,
            lambda ctx, out: out.SetFromVector(robust_term(port.Eval(ctx)[2 * N:3 * N], gain)))


