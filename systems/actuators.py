"""Control-surface actuators: first-order lag with rate and position limits, and
failure injection.

``Actuator`` is a Diagram of Drake's C++ primitives,

    command -> Saturation[pos_min, pos_max] -> (. - x)/tau -> Saturation[-R, R] -> Integrator -> x

i.e. xdot = clip((clip(u, pos_min, pos_max) - x) / tau, -R, R).  The command is limited
before the lag, so the position never leaves [pos_min, pos_max] and the lag cannot
wind up.  It is built from primitives rather than as a Python LeafSystem because it
is evaluated at every integrator stage: in C++ it costs about a microsecond, in
Python an order of magnitude more (see benchmarks/).

``SurfaceFailure`` sits between the actuators and the plant: per surface, from
time t_f it holds the surface where it was (``stuck``), at a given position
(``hardover``), or scales its effect (``loss``).  Each failure is a discrete event
at exactly t_f.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import Adder, Gain, Integrator, Saturation

from systems.validation import (check_choice, check_int, check_nonnegative, check_positive,
                                check_range)


@dataclass(frozen=True)
class ActuatorParams:
    """n identical surface actuators.

    size : number of surfaces.
    tau_s : lag time constant [s] (> 0).
    rate_limit_deg_s : rate limit [deg/s] (> 0; inf = none).
    position_min_deg, position_max_deg : position limits [deg].
    """

    size: int = 1
    tau_s: float = 0.05
    rate_limit_deg_s: float = 60.0
    position_min_deg: float = -25.0
    position_max_deg: float = 25.0

    def __post_init__(self):
        check_int("size", self.size, lo=1)
        check_positive("tau_s", self.tau_s)
        if not self.rate_limit_deg_s > 0:
            raise ValueError(f"rate_limit_deg_s: must be > 0 (got {self.rate_limit_deg_s!r})")
        if not self.position_max_deg > self.position_min_deg:
            raise ValueError(
                f"position_max_deg: must be > position_min_deg ({self.position_min_deg}) "
                f"(got {self.position_max_deg!r})")


class Actuator(Diagram):
    """First-order lag with rate and position limits (see module docstring).

    Input port ``command`` (size) [rad]; output port ``position`` (size) [rad].
    The continuous state (one per surface) is the surface position.
    """

    def __init__(self, params: ActuatorParams, name: str = "actuators"):
        super().__init__()
        self.params = params
        n = params.size
        b = DiagramBuilder()
        lo = np.full(n, math.radians(params.position_min_deg))
        hi = np.full(n, math.radians(params.position_max_deg))
        rate = math.radians(params.rate_limit_deg_s)
        limit = b.AddNamedSystem("position_limit", Saturation(lo, hi))
        diff = b.AddNamedSystem("command_minus_position", Adder(2, n))
        neg = b.AddNamedSystem("negate", Gain(-1.0, n))
        inv_tau = b.AddNamedSystem("one_over_tau", Gain(1.0 / params.tau_s, n))
        rl = b.AddNamedSystem("rate_limit", Saturation(np.full(n, -rate), np.full(n, rate)))
        integ = b.AddNamedSystem("surface_position", Integrator(n))
        b.Connect(limit.get_output_port(), diff.get_input_port(0))
        b.Connect(integ.get_output_port(), neg.get_input_port())
        b.Connect(neg.get_output_port(), diff.get_input_port(1))
        b.Connect(diff.get_output_port(), inv_tau.get_input_port())
        b.Connect(inv_tau.get_output_port(), rl.get_input_port())
        b.Connect(rl.get_output_port(), integ.get_input_port())
        b.ExportInput(limit.get_input_port(), "command")
        b.ExportOutput(integ.get_output_port(), "position")
        self._integrator = integ
        b.BuildInto(self)
        self.set_name(name)

    def set_position(self, context, position) -> None:
        """Set the surface positions [rad] in this diagram's ``context``."""
        self._integrator.set_integral_value(
            self.GetMutableSubsystemContext(self._integrator, context), np.asarray(position, float))


FAILURE_MODES = ("stuck", "hardover", "loss")


@dataclass(frozen=True)
class FailureSpec:
    """One surface failure.

    surface : index of the surface (0-based) in the actuator vector.
    time_s : failure time t_f [s].
    mode : ``stuck`` (held where it is at t_f), ``hardover`` (held at position_deg),
        ``loss`` (effect scaled by effectiveness from t_f).
    position_deg : hardover position [deg].
    effectiveness : remaining effectiveness for ``loss``, in [0, 1].
    """

    surface: int = 0
    time_s: float = 0.0
    mode: str = "hardover"
    position_deg: float = 0.0
    effectiveness: float = 1.0

    def __post_init__(self):
        check_int("surface", self.surface, lo=0)
        check_nonnegative("time_s", self.time_s)
        check_choice("mode", self.mode, FAILURE_MODES)
        check_range("position_deg", self.position_deg, -180.0, 180.0)
        check_range("effectiveness", self.effectiveness, 0.0, 1.0)


# A one-shot event is a periodic event whose period outlasts any run.
_ONE_SHOT_PERIOD_S = 1.0e9


class SurfaceFailure(LeafSystem):
    """Failure injection between actuators and plant.

    Input ``position`` (n) [rad]: actuator positions.  Output ``effective_position``
    (n) [rad]: what the plant sees, y = g * position + b per surface, where the
    discrete state (g, b) is (1, 0) while healthy and switches at exactly t_f to
    (0, held) for stuck/hardover or (effectiveness, 0) for loss.
    """

    def __init__(self, size: int, failures: tuple = (), name: str = "surface_failures"):
        super().__init__()
        check_int("size", size, lo=1)
        for i, f in enumerate(failures):
            if f.surface >= size:
                raise ValueError(f"failures[{i}].surface: must be < {size} (got {f.surface})")
        self.size = size
        self.failures = tuple(failures)
        self.set_name(name)
        self._u = self.DeclareVectorInputPort("position", size)
        self._gb = self.DeclareDiscreteState(np.concatenate([np.ones(size), np.zeros(size)]))
        self.DeclareVectorOutputPort("effective_position", size, self._calc,
                                     prerequisites_of_calc={self.all_sources_ticket()})
        for f in self.failures:
            self.DeclarePeriodicDiscreteUpdateEvent(
                _ONE_SHOT_PERIOD_S, f.time_s, lambda c, s, f=f: self._fail(c, s, f))

    def _fail(self, context, discrete_state, f: FailureSpec):
        gb = context.get_discrete_state(self._gb).get_value().copy()
        n, i = self.size, f.surface
        if f.mode == "loss":
            gb[i], gb[n + i] = f.effectiveness, 0.0
        else:
            held = (math.radians(f.position_deg) if f.mode == "hardover"
                    else float(self._u.Eval(context)[i]))
            gb[i], gb[n + i] = 0.0, held
        discrete_state.get_mutable_vector(self._gb).SetFromVector(gb)

    def _calc(self, context, out):
        gb = context.get_discrete_state(self._gb).get_value()
        out.SetFromVector(gb[:self.size] * self._u.Eval(context) + gb[self.size:])
