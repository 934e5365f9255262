"""One backstepping stage of the ABNC cascade (paper 000, Sec. II.B-C).

A stage sits in front of a network.  From the state it tracks it forms the
tracking error (6) and the pseudo-control (5), and assembles the network input
with the linear-inversion scaling of Sec. II.C (end):

    e = x - x_d                                  (6)
    e_eff = e + k_I * integral(e) dt             integral reading (docs/abnc.md, "Integral term")
    v = -Gamma e_eff                             (5)
    network input = [v_scale * v, feedback_scale * feedback]

For NN1 of the short-period demo the scales are the linear-inversion terms
{I_y/(qbar S cbar Cm_de) v1, -Cm_a/Cm_de alpha, -Cm_q cbar/(2V Cm_de) q}; they sum
to the exact linear inverse, which is what the NDI baseline uses.

The error and the network input are direct-feedthrough outputs: the network that
samples them at t_k sees the plant state at t_k.  The integral is a discrete state
updated at the controller period (forward Euler); with k_I = 0 it has no effect.
"""
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import Demultiplexer, LinearSystem, Multiplexer

from neuroadapt.params import (check_int, check_nonnegative, check_positive, check_size,
                                           validated)


@dataclass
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
    Gamma: list[float] = field(default_factory=lambda: [1.0])
    v_scale: list[float] = field(default_factory=lambda: [1.0])
    feedback_scale: list[float] = field(default_factory=list)
    integral_gain: float = 0.0
    period_s: float = 0.02

    def check(self) -> None:
        check_int("n_tracked", self.n_tracked, lo=1)
        check_int("n_feedback", self.n_feedback, lo=0)
        check_size("Gamma", self.Gamma, self.n_tracked)
        check_size("v_scale", self.v_scale, self.n_tracked)
        check_size("feedback_scale", self.feedback_scale, self.n_feedback)
        check_nonnegative("integral_gain", self.integral_gain)
        check_positive("period_s", self.period_s)


class AbncStage(Diagram):
    """Tracking error, pseudo-control and network input of one ABNC stage.

    Input ports: ``measured`` (p) [unit of the tracked state x], ``desired`` (p) [as
    x], ``feedback`` (n_feedback, if > 0) [units of the plant states / controls fed
    to the network].  Output ports: ``error`` (p) [as x], ``pseudo_control`` (p)
    [unit of x per second], ``network_input`` (p + n_feedback) [scaled v, then the
    scaled feedback].

    The stage law is linear, so its one LeafSystem is a discrete-time Drake
    ``LinearSystem`` (period ``period_s``) with the integral as its state,

        z[k+1] = z[k] + dt (x - x_d)
        [e_eff; v; net_in] = C z + D [x; x_d; fb],

    with a multiplexer and demultiplexer around it for the named ports.  It runs
    in C++: evaluated every sample, a Python stage would cost more than the
    network update it feeds.
    """

    def __init__(self, params: AbncStageParams, name: str = "abnc_stage"):
        super().__init__()
        self.params = params = validated(params)
        p, k = params.n_tracked, params.n_feedback
        C, D = stage_matrices(params)
        I = np.eye(p)
        B = params.period_s * np.hstack([I, -I, np.zeros((p, k))])
        b = DiagramBuilder()
        law = b.AddNamedSystem("stage_law", LinearSystem(I, B, C, D, params.period_s))
        mux = b.AddNamedSystem("stage_inputs", Multiplexer([p, p, k] if k else [p, p]))
        demux = b.AddNamedSystem("stage_outputs", Demultiplexer([p, p, p + k]))
        b.Connect(mux.get_output_port(), law.get_input_port())
        b.Connect(law.get_output_port(), demux.get_input_port())
        b.ExportInput(mux.get_input_port(0), "measured")
        b.ExportInput(mux.get_input_port(1), "desired")
        if k:
            b.ExportInput(mux.get_input_port(2), "feedback")
        b.ExportOutput(demux.get_output_port(0), "error")
        b.ExportOutput(demux.get_output_port(1), "pseudo_control")
        b.ExportOutput(demux.get_output_port(2), "network_input")
        b.BuildInto(self)
        self.set_name(name)


def stage_matrices(params: AbncStageParams):
    """Output matrices (C, D) of the stage law: y = [e_eff; v; net_in] = C z + D u.

    u = [x (p), x_d (p), fb (k)], z the integral of (x - x_d); e_eff = e + k_I z,
    v = -Gamma e_eff, net_in = [v_scale * v, feedback_scale * fb].
    """
    p, k = params.n_tracked, params.n_feedback
    I = np.eye(p)
    G = np.diag(params.Gamma)
    E_u = np.hstack([I, -I, np.zeros((p, k))])        # e from u
    E_z = params.integral_gain * I                      # e_eff from z
    V_u, V_z = -G @ E_u, -G @ E_z
    N_u = np.vstack([np.diag(params.v_scale) @ V_u,
                     np.hstack([np.zeros((k, 2 * p)), np.diag(params.feedback_scale)])])
    N_z = np.vstack([np.diag(params.v_scale) @ V_z, np.zeros((k, p))])
    return np.vstack([E_z, V_z, N_z]), np.vstack([E_u, V_u, N_u])
