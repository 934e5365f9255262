"""RCS moment generator with moment saturation (spec rbv.md 3.5, [C]):

    tau_a dM_act/dt = sat(M_c) - M_act,   |sat(M_c)_i| <= M_max,i

A Diagram of Drake C++ primitives (Saturation -> FirstOrderLowPassFilter), because it is
on the integrator's hot path (docs/architecture.md section 1).  ``systems.actuators.Actuator``
is not reused: its limits are surface angles in degrees and it has a rate limit the spec
does not give for the RCS; the structure (limit before the lag, so no wind-up) is the same.
"""
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import FirstOrderLowPassFilter, Saturation

from neuroadapt.params import check_positive, check_size, validated


@dataclass
class RcsParams:
    """tau_s: lag tau_a [s]; max_moment_Nm: M_max per body axis (roll, pitch, yaw) [N m]."""

    tau_s: float = 0.05
    max_moment_Nm: list[float] = field(default_factory=lambda: [1.5e6, 5.0e6, 3.0e6])

    def check(self) -> None:
        check_positive("tau_s", self.tau_s)
        check_size("max_moment_Nm", self.max_moment_Nm, 3)
        for i, v in enumerate(self.max_moment_Nm):
            check_positive(f"max_moment_Nm[{i}]", v)


class RcsActuator(Diagram):
    """Saturated first-order moment generator.

    Input ports: ``command`` (3) [N m] M_c.  Output ports: ``moment`` (3) [N m] M_act
    (continuous state, one per axis; starts at 0).
    """

    def __init__(self, params: RcsParams | None = None, name: str = "rcs"):
        super().__init__()
        self.params = p = validated(params if params is not None else RcsParams())
        m = np.asarray(p.max_moment_Nm, float)
        b = DiagramBuilder()
        sat = b.AddNamedSystem("moment_saturation", Saturation(-m, m))
        lag = b.AddNamedSystem("moment_lag", FirstOrderLowPassFilter(p.tau_s, 3))
        b.Connect(sat.get_output_port(), lag.get_input_port())
        b.ExportInput(sat.get_input_port(), "command")
        b.ExportOutput(lag.get_output_port(), "moment")
        b.BuildInto(self)
        self.set_name(name)
