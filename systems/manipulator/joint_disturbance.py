"""Paper 002's disturbance torque d = d1 + d2 e + d3 e_dot (section 4)."""
from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import AffineSystem, Multiplexer

from neuroadapt.systems.manipulator.joint_reference import N, REFERENCE_SIZE
from neuroadapt.params import check_finite, validated


@dataclass
class DisturbanceParams:
    """d = d1 + d2 e + d3 e_dot [N m], e = q_d - q (paper 002: 2, 3, 6).
    """

    d1: float = 2.0
    d2: float = 3.0
    d3: float = 6.0

    def check(self) -> None:
        for name in ("d1", "d2", "d3"):
            check_finite(name, getattr(self, name))


def disturbance(x, cmd, p: DisturbanceParams) -> np.ndarray:
    """d = d1 + d2 (q_d - q) + d3 (q_d' - q') per joint [N m]."""
    x = np.asarray(x, dtype=float)
    cmd = np.asarray(cmd, dtype=float)
    return p.d1 + p.d2 * (cmd[:N] - x[:N]) + p.d3 * (cmd[N:2 * N] - x[N:])


class DisturbanceGenerator(Diagram):
    """The disturbance torque, continuous in time.

    Input ports: ``state`` (4) [rad, rad/s], ``command`` (6) [rad, rad/s, rad/s^2]
    (the paper's q_d).  Output ports: ``disturbance`` (2) [N m] = d1 + d2 e + d3 e_dot.

    An affine map of [command, state], built as a Drake AffineSystem (no state)
    so that it runs in C++ inside every derivative evaluation.
    """

    def __init__(self, params: DisturbanceParams | None = None):
        super().__init__()
        self.params = params = validated(params or DisturbanceParams())
        eye = np.eye(N)
        zero = np.zeros((N, N))
        d = np.hstack([params.d2 * eye, params.d3 * eye, zero,       # command
                       -params.d2 * eye, -params.d3 * eye])          # state
        b = DiagramBuilder()
        mux = b.AddNamedSystem("stack", Multiplexer([REFERENCE_SIZE, 2 * N]))
        aff = b.AddNamedSystem("d1_d2e_d3edot", AffineSystem(
            np.zeros((0, 0)), np.zeros((0, REFERENCE_SIZE + 2 * N)), np.zeros(0),
            np.zeros((N, 0)), d, np.full(N, params.d1)))
        b.Connect(mux.get_output_port(), aff.get_input_port())
        b.ExportInput(mux.get_input_port(1), "state")
        b.ExportInput(mux.get_input_port(0), "command")
        b.ExportOutput(aff.get_output_port(), "disturbance")
        b.BuildInto(self)


