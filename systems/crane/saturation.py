"""Saturation of the total actuator force (paper 004, Sec. 3.3): u = sat(v),
|u_i| <= u_max (15 N).  A Drake ``Saturation`` primitive (C++; it sits between the
held controller command and the plant, so the integrator evaluates it at every
stage)."""

from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import Saturation

from neuroadapt.params import check_int, check_positive, validated


@dataclass
class SaturationParams:
    """u_max_N : limit on every |u_i| [N] (paper: 15)."""

    u_max_N: float = 15.0

    def check(self) -> None:
        check_positive("u_max_N", self.u_max_N)


def saturate(v, u_max: float) -> np.ndarray:
    """sat(v) element-wise."""
    return np.clip(np.asarray(v, dtype=float), -u_max, u_max)


class ForceSaturation(Diagram):
    """u = sat(v).

    Input ports: ``command`` (size) v [N].
    Output ports: ``force`` (size) u = clip(v, -u_max, u_max) [N].
    ``size`` : the number of forces (3 for the crane; set by the diagram).
    """

    def __init__(self, params: SaturationParams = SaturationParams(), size: int = 3):
        super().__init__()
        self.params = validated(params)
        check_int("size", size, lo=1)
        n = size
        lim = np.full(n, self.params.u_max_N)
        b = DiagramBuilder()
        sat = b.AddNamedSystem("sat", Saturation(-lim, lim))
        b.ExportInput(sat.get_input_port(), "command")
        b.ExportOutput(sat.get_output_port(), "force")
        b.BuildInto(self)
