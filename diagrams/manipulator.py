"""Closed loops of paper 002: two-link arm with a nominal-model, adaptive-RBF or
Elman controller.  Signal flow:

    command -> reference_prefilter (optional) -> sliding_variable <- arm.state
    sliding_variable -> robust_sign_term -> controller.robust_torque
    arm.state, sliding_variable (, reference for Elman) -> controller (discrete, 2 ms)
    controller.torque -> torque_limit (optional) -> arm.torque
    command, arm.state -> disturbance -> disturbance_hold -> arm.disturbance

``build(config)`` -> ClosedLoop; ``config`` is a ``ManipulatorConfig`` (the YAML
``config:`` mapping).  Remedies (off by default = the laws as printed):
``prefilter_rate_per_s`` (reference starting at the initial state),
``torque_limit_Nm`` (actuator saturation), ``leakage``/``sigma`` (RBF) and
``elman_e_mod`` (Elman) (robust adaptive modification); ``elman_gamma`` is the
Elman adaptation gain (printed 20; ``manipulator-elman`` uses 1000).
"""

from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput, Saturation, ZeroOrderHold

from neuroadapt.diagrams.closed_loop import ClosedLoop
from neuroadapt.plants.manipulator import STATE_LABELS, ArmParams, ManipulatorPlant
from neuroadapt.systems.manipulator_control import (ELMAN_DIAG_LABELS, NOMINAL_DIAG_LABELS,
                                         RBF_DIAG_LABELS, AdaptiveRbfController,
                                         DisturbanceGenerator, DisturbanceParams,
                                         ElmanController, ElmanParams, CommandGenerator,
                                         ReferencePrefilter,
                                         NominalModelController, NominalParams,
                                         RbfParams, ReferenceParams, RobustSignTerm, RobustTermParams,
                                         SlidingParams, SlidingVariable)
from neuroadapt.systems.validation import check_choice, check_nonnegative, check_positive

CONTROLLERS = ("nominal", "rbf", "elman")
REF_LABELS = ([f"q{i}_ref [rad]" for i in (1, 2)] + [f"qd{i}_ref [rad/s]" for i in (1, 2)]
              + [f"qdd{i}_ref [rad/s^2]" for i in (1, 2)])
CMD_LABELS = [lab.replace("_ref", "_d") for lab in REF_LABELS]


# the controllers' parameter defaults are written once, in their frozen dataclasses
_RBF = RbfParams()
_ELMAN = ElmanParams()


@dataclass
class ManipulatorConfig:
    """YAML ``config:`` of the manipulator family (defaults = paper 002 + readings).

    controller : "nominal" (eqs. 6-7 with the wrong model), "rbf" (28)+(33),
        "elman" (14)+(15).
    Remedies: prefilter_rate_per_s (0 = off), torque_limit_Nm (0 = off),
        leakage ("none" | "sigma" | "e") with sigma (RBF), elman_e_mod (Elman).
    """

    controller: str = "rbf"
    q0_rad: list[float] = field(default_factory=lambda: [0.6, 0.3])
    qd0_rad_s: list[float] = field(default_factory=lambda: [0.0, 0.0])
    ref_offset_rad: list[float] = field(default_factory=lambda: [1.0, 1.0])
    ref_amplitude_rad: list[float] = field(default_factory=lambda: [0.2, 0.2])
    ref_phase_rad: list[float] = field(default_factory=lambda: [0.0, -0.5 * np.pi])
    ref_omega_rad_s: float = 0.5 * np.pi
    prefilter_rate_per_s: float = 0.0
    torque_limit_Nm: float = 0.0
    d1: float = 2.0
    d2: float = 3.0
    d3: float = 6.0
    disturbance_hold_s: float = 2e-3    # 0 = continuous; > 0 = sampled and held
    controller_period_s: float = 2e-3
    log_period_s: float = 0.01          # a multiple of controller_period_s
    # nominal and RBF controllers (paper: K = 30 I, Lambda = 15 I, k_s = 0.5)
    lam: list[float] = field(default_factory=lambda: [15.0, 15.0])
    K: list[float] = field(default_factory=lambda: list(_RBF.K))
    k_s: float = 0.5
    model_scale: float = 0.4
    rbf_centres: list[float] = field(default_factory=lambda: list(_RBF.centres))
    rbf_width: float = _RBF.width
    rbf_layout: str = _RBF.layout
    gamma_m: float = _RBF.gamma_m
    q_c: float = _RBF.q_c
    n_g: float = _RBF.n_g
    leakage: str = _RBF.leakage
    sigma: float = _RBF.sigma
    # Elman compensator (paper: alpha = 2, gamma = 20, c = -2..2, b = 3, W0 = 0.1)
    elman_lam: list[float] = field(default_factory=lambda: [2.0, 2.0])
    elman_K_v: list[float] = field(default_factory=lambda: list(_ELMAN.K_v))
    elman_robust_gain: float = 0.3      # eps_N + b_d
    elman_centres: list[float] = field(default_factory=lambda: list(_ELMAN.centres))
    elman_width: float = _ELMAN.width
    elman_feedback: float = _ELMAN.feedback
    elman_gamma: float = _ELMAN.gamma
    elman_e_mod: float = _ELMAN.e_mod
    elman_weight0: float = _ELMAN.weight0

    def validate(self) -> None:
        check_choice("controller", self.controller, CONTROLLERS)
        check_nonnegative("torque_limit_Nm", self.torque_limit_Nm)
        check_positive("controller_period_s", self.controller_period_s)
        ratio = self.log_period_s / self.controller_period_s
        if ratio < 1 or abs(ratio - round(ratio)) > 1e-9:
            raise ValueError("log_period_s: must be a positive multiple of controller_period_s "
                             f"(got {self.log_period_s!r})")


def build(config: ManipulatorConfig) -> ClosedLoop:
    """The closed loop of ``config.controller``; see the module docstring."""
    config.validate()
    c = config
    arm = ArmParams()
    period = c.controller_period_s
    b = DiagramBuilder()
    plant = b.AddNamedSystem("arm", ManipulatorPlant(arm))
    ref_params = ReferenceParams(
        offset_rad=tuple(c.ref_offset_rad), amplitude_rad=tuple(c.ref_amplitude_rad),
        phase_rad=tuple(c.ref_phase_rad), omega_rad_s=c.ref_omega_rad_s,
        prefilter_rate_per_s=c.prefilter_rate_per_s, q0_rad=tuple(c.q0_rad),
        qd0_rad_s=tuple(c.qd0_rad_s))
    cmd = b.AddNamedSystem("command", CommandGenerator(ref_params))
    cmd_port = cmd.GetOutputPort("command")
    prefilter = None
    if c.prefilter_rate_per_s > 0:
        pre = prefilter = b.AddNamedSystem("reference_prefilter", ReferencePrefilter(ref_params))
        b.Connect(cmd_port, pre.GetInputPort("command"))
        ref_port = pre.GetOutputPort("reference")
    else:
        ref_port = cmd_port
    dist = b.AddNamedSystem("disturbance", DisturbanceGenerator(
        DisturbanceParams(c.d1, c.d2, c.d3)))
    if c.controller == "elman":
        lam, robust_gain = c.elman_lam, c.elman_robust_gain
        ctrl = ElmanController(ElmanParams(
            K_v=tuple(c.elman_K_v), centres=tuple(c.elman_centres), width=c.elman_width,
            feedback=c.elman_feedback, gamma=c.elman_gamma, e_mod=c.elman_e_mod,
            weight0=c.elman_weight0, period_s=period))
        diag_labels, name = ELMAN_DIAG_LABELS, "elman_compensator"
    elif c.controller == "rbf":
        lam, robust_gain = c.lam, c.k_s
        ctrl = AdaptiveRbfController(rbf_params(c))
        diag_labels, name = RBF_DIAG_LABELS, "adaptive_rbf_controller"
    else:
        lam, robust_gain = c.lam, c.k_s
        ctrl = NominalModelController(NominalParams(
            K=tuple(c.K), model_scale=c.model_scale, period_s=period, arm=arm))
        diag_labels, name = NOMINAL_DIAG_LABELS, "nominal_model_controller"
    ctrl = b.AddNamedSystem(name, ctrl)
    sliding = b.AddNamedSystem("sliding_variable", SlidingVariable(SlidingParams(tuple(lam))))
    robust = b.AddNamedSystem("robust_sign_term", RobustSignTerm(
        RobustTermParams((robust_gain, robust_gain))))

    state = plant.GetOutputPort("state")
    b.Connect(ref_port, sliding.GetInputPort("reference"))
    b.Connect(state, sliding.GetInputPort("state"))
    b.Connect(state, dist.GetInputPort("state"))
    b.Connect(cmd_port, dist.GetInputPort("command"))
    d_port = dist.GetOutputPort("disturbance")
    if c.disturbance_hold_s > 0:
        hold = b.AddNamedSystem("disturbance_hold", ZeroOrderHold(c.disturbance_hold_s, 2))
        b.Connect(d_port, hold.get_input_port())
        d_port = hold.get_output_port()
    b.Connect(d_port, plant.GetInputPort("disturbance"))
    b.Connect(state, ctrl.GetInputPort("state"))
    b.Connect(sliding.GetOutputPort("sliding"), ctrl.GetInputPort("sliding"))
    if c.controller == "elman":
        b.Connect(ref_port, ctrl.GetInputPort("reference"))
    b.Connect(sliding.GetOutputPort("sliding"), robust.GetInputPort("sliding"))
    b.Connect(robust.GetOutputPort("torque"), ctrl.GetInputPort("robust_torque"))
    applied = ctrl.GetOutputPort("torque")
    if c.torque_limit_Nm > 0:
        lim = np.full(2, c.torque_limit_Nm)
        sat = b.AddNamedSystem("torque_limit", Saturation(-lim, lim))
        b.Connect(applied, sat.get_input_port())
        applied = sat.get_output_port()
    b.Connect(applied, plant.GetInputPort("torque"))

    loggers = {}
    signals = {}

    def log(key, port, labels, period=c.log_period_s):
        lg = LogVectorOutput(port, b, period)
        lg.set_name(f"log_{key}")
        loggers[key] = lg
        signals[key] = list(labels)

    log("state", state, STATE_LABELS)
    log("command", cmd_port, CMD_LABELS)
    log("reference", ref_port, REF_LABELS)
    log("torque", applied, ["tau1 [N m]", "tau2 [N m]"], period)  # every sample
    log("disturbance", d_port, ["d1 [N m]", "d2 [N m]"])
    log("network", ctrl.GetOutputPort("diagnostics"), diag_labels)
    diagram = b.Build()
    diagram.set_name(f"manipulator_{c.controller}")
    x0 = np.concatenate([np.asarray(c.q0_rad, float), np.asarray(c.qd0_rad_s, float)])

    def set_ic(ctx):
        plant.set_state(ctx, x0)
        if prefilter is not None:
            prefilter.set_initial_state(ctx)

    def monitor(ctx):
        x = plant.plant().GetPositionsAndVelocities(plant.plant().GetMyContextFromRoot(ctx))
        if not np.all(np.isfinite(x)):
            return "non-finite arm state"
        if np.max(np.abs(x[2:])) > 1e3:
            return f"joint speed {np.max(np.abs(x[2:])):.3g} rad/s > 1e3 rad/s"
        return None

    return ClosedLoop(diagram=diagram, loggers=loggers, signals=signals,
                      systems={"arm": plant, "controller": ctrl, "command": cmd,
                               "disturbance": dist, "sliding_variable": sliding,
                               "robust_sign_term": robust},
                      set_initial_conditions=set_ic, monitor=monitor)


def rbf_params(c: ManipulatorConfig) -> RbfParams:
    """The frozen RBF controller parameters of a config."""
    return RbfParams(K=tuple(c.K), centres=tuple(c.rbf_centres), width=c.rbf_width,
                     layout=c.rbf_layout, gamma_m=c.gamma_m, q_c=c.q_c, n_g=c.n_g,
                     leakage=c.leakage, sigma=c.sigma, period_s=c.controller_period_s)
