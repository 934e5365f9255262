"""One backstepping stage of the ABNC cascade (paper 000, Sec. II.B-C).

A stage sits in front of a network.  From the state it tracks it forms the
tracking error (6) and the pseudo-control (5), and assembles the network input
with the linear-inversion scaling of Sec. II.C (end):

    e = x - x_d                                  (6)
    e_eff = e + k_I * integral(e) dt             integral reading (papers/README)
    v = -Gamma e_eff                             (5)
    network input = [v_scale * v, feedback_scale * feedback]

For NN1 of the short-period demo the scales are the linear-inversion terms
{I_y/(qbar S cbar Cm_de) v1, -Cm_a/Cm_de alpha, -Cm_q cbar/(2V Cm_de) q}; they sum
to the exact linear inverse, which is what the NDI baseline uses.

The error and the network input are direct-feedthrough outputs: the network that
samples them at t_k sees the plant state at t_k.  The integral is a discrete state
updated at the controller period (forward Euler), declared only when k_I > 0.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import LeafSystem

from systems.validation import check_int, check_nonnegative, check_positive, check_size


@dataclass(frozen=True)
class AbncStageParams:
    """Parameters of one stage.

    n_tracked : size p of the tracked state (and of e, v).
    n_feedback : size of the extra network inputs (plant states, delayed controls).
    Gamma : p backstepping gains of (5) [1/s].
    v_scale : p scales applied to v in the network input.
    feedback_scale : n_feedback scales applied to the feedback signals.
    integral_gain : k_I [1/s] (0 = the paper's proportional ABNC).
    period_s : controller period [s].
    """

    n_tracked: int = 1
    n_feedback: int = 0
    Gamma: tuple = (1.0,)
    v_scale: tuple = (1.0,)
    feedback_scale: tuple = ()
    integral_gain: float = 0.0
    period_s: float = 0.02

    def __post_init__(self):
        check_int("n_tracked", self.n_tracked, lo=1)
        check_int("n_feedback", self.n_feedback, lo=0)
        check_size("Gamma", self.Gamma, self.n_tracked)
        check_size("v_scale", self.v_scale, self.n_tracked)
        check_size("feedback_scale", self.feedback_scale, self.n_feedback)
        check_nonnegative("integral_gain", self.integral_gain)
        check_positive("period_s", self.period_s)

    @property
    def n_network_inputs(self) -> int:
        return self.n_tracked + self.n_feedback


class AbncStage(LeafSystem):
    """Tracking error, pseudo-control and network input of one ABNC stage.

    Input ports: ``measured`` (p), ``desired`` (p), ``feedback`` (n_feedback, if > 0).
    Output ports: ``error`` (p), ``pseudo_control`` (p), ``network_input`` (p + n_feedback).
    """

    def __init__(self, params: AbncStageParams, name: str = "abnc_stage"):
        super().__init__()
        self.params = params
        self.set_name(name)
        p, k = params.n_tracked, params.n_feedback
        self._Gamma = np.asarray(params.Gamma, dtype=float)
        self._vs = np.asarray(params.v_scale, dtype=float)
        self._fs = np.asarray(params.feedback_scale, dtype=float)
        self._x = self.DeclareVectorInputPort("measured", p)
        self._xd = self.DeclareVectorInputPort("desired", p)
        self._fb = self.DeclareVectorInputPort("feedback", k) if k else None
        if params.integral_gain > 0:
            self._zi = self.DeclareDiscreteState(p)
            self.DeclarePeriodicDiscreteUpdateEvent(params.period_s, 0.0, self._integrate)
        else:
            self._zi = None
        self.DeclareVectorOutputPort("error", p, self._calc_error)
        self.DeclareVectorOutputPort("pseudo_control", p, self._calc_v)
        self.DeclareVectorOutputPort("network_input", p + k, self._calc_input)

    def _error(self, context) -> np.ndarray:
        e = self._x.Eval(context) - self._xd.Eval(context)
        if self._zi is not None:
            e = e + self.params.integral_gain * context.get_discrete_state(self._zi).get_value()
        return e

    def _integrate(self, context, discrete_state):
        e = self._x.Eval(context) - self._xd.Eval(context)
        z = context.get_discrete_state(self._zi).get_value()
        discrete_state.get_mutable_vector(self._zi).SetFromVector(z + self.params.period_s * e)

    def _calc_error(self, context, out):
        out.SetFromVector(self._error(context))

    def _calc_v(self, context, out):
        out.SetFromVector(-self._Gamma * self._error(context))

    def _calc_input(self, context, out):
        v = -self._Gamma * self._error(context)
        if self._fb is None:
            out.SetFromVector(self._vs * v)
        else:
            out.SetFromVector(np.concatenate([self._vs * v, self._fs * self._fb.Eval(context)]))
