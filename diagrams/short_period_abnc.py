"""ABNC on the linear short-period model (paper 000, Sec. II.E, Fig. 2).

Cascade (Fig. 2), all controller blocks at 50 Hz:

    alpha_d -> [alpha stage] -(v2, alpha, delta_e^Delta)-> [NN2] -q_d-> [q stage]
            -(scaled v1, alpha, q)-> [NN1] -delta_e-> [SSRC: both elevators]
            -> [actuators] -> [surface failures] -> [aircraft] -> (alpha, q)

* alpha stage: e2 = alpha - alpha_d (+ k_I integral, optional), v2 = -Gamma2 e2;
  NN2 inputs (v2, alpha, delta_e^Delta); NN2 update (14) with Lambda2, Omega2 on e2.
* q stage: e1 = q - q_d, v1 = -Gamma1 e1; NN1 inputs are the linear-inversion terms
  (v1/M_de, -M_a/M_de alpha, -M_q/M_de q) (Sec. II.C end), with the derivatives
  of the nominal model (M_de the SSRC total of both elevators).
* delta_e^Delta is NN1's held output read by NN2 one sample later (state output).
* ``controller: ndi`` replaces NN2 and NN1 by the exact linear inverses of the
  nominal model,  q* = (v2 - Z_a alpha - Z_de delta_e^Delta)/Z_q  and
  delta_e* = (v1 - M_a alpha - M_q q)/M_de  (the sum of NN1's scaled inputs),
  with the same stages, delays and actuators.
"""

import math
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import Demultiplexer, LogVectorOutput, MatrixGain, Multiplexer

from neuroadapt.diagrams.closed_loop import ClosedLoop
from neuroadapt.plants.short_period import ShortPeriodParams, ShortPeriodPlant, STATE_LABELS
from neuroadapt.scenarios.config import freeze, yaml_schema
from neuroadapt.systems.abnc import AbncStage, AbncStageParams
from neuroadapt.systems.actuators import Actuator, ActuatorParams, FailureSpec, SurfaceFailure
from neuroadapt.systems.commands import FilteredPulseCommand, PulseTrainParams
from neuroadapt.systems.networks import growing_rbf as grbf
from neuroadapt.systems.networks.rbf_system import GrowingRbfNetwork, LinearInverse
from neuroadapt.systems.validation import check_choice


@dataclass
class NetworkConfig:
    """One ABNC network and its stage (Table 2 pitch entries by default).

    Lambda, Omega : update-rule gains of (14); Gamma : backstepping gain of (5) [1/s];
    eps_max, eps_min, r : dead zone; kappa_p : overlap; novelty_distance : growth
    threshold in the network's input space; n_max : capacity; freeze_at_s : time
    from which learning stops.
    """

    Lambda: float = 1.0
    Omega: float = 1.0
    Gamma: float = 1.0
    eps_max: float = 0.002
    eps_min: float = 0.001
    r: float = 0.877
    kappa_p: float = 2.5
    novelty_distance: float = 0.01
    n_max: int = 20
    freeze_at_s: float = float("inf")


def _nn1_default():
    return NetworkConfig(Lambda=-70.0, Omega=37.8, Gamma=5.0)


def _nn2_default():
    return NetworkConfig(Lambda=25.0, Omega=7.0, Gamma=4.0)


def _failures_default():
    return [yaml_schema(FailureSpec)(surface=0, time_s=300.0, mode="hardover",
                                     position_deg=-10.0)]


@dataclass
class Config:
    """The short-period closed loop (YAML ``config:`` mapping)."""

    controller: str = "abnc"                      # "abnc" or "ndi"
    period_s: float = 0.02                        # controller period (50 Hz)
    integral_gain: float = 0.0                    # k_I of the alpha stage [1/s]
    initial_alpha_deg: float = 0.0
    initial_q_deg_s: float = 0.0
    plant: yaml_schema(ShortPeriodParams) = field(
        default_factory=lambda: yaml_schema(ShortPeriodParams)())
    command: yaml_schema(PulseTrainParams) = field(
        default_factory=lambda: yaml_schema(PulseTrainParams)())
    actuator: yaml_schema(ActuatorParams) = field(
        default_factory=lambda: yaml_schema(ActuatorParams)(size=2))
    failures: list[yaml_schema(FailureSpec)] = field(default_factory=_failures_default)
    nn1: NetworkConfig = field(default_factory=_nn1_default)
    nn2: NetworkConfig = field(default_factory=_nn2_default)
    log_period_s: float = 0.02
    parameter_log_period_s: float = 0.1


def _network_params(c: NetworkConfig, n_inputs: int, period_s: float, path: str):
    try:
        return grbf.GrowingRbfParams(
            n_inputs=n_inputs, n_outputs=1, n_max=c.n_max, Lambda=(c.Lambda,),
            Omega=(c.Omega,), eps_max=c.eps_max, eps_min=c.eps_min, r=c.r,
            kappa_p=c.kappa_p, novelty_distance=c.novelty_distance, period_s=period_s,
            freeze_at_s=c.freeze_at_s)
    except ValueError as exc:
        raise ValueError(f"{path}.{exc}") from None


def inversion_terms(plant: ShortPeriodParams):
    """Nominal-model derivatives for the SSRC (one command, both elevators).

    Returns (Z_a, Z_q, Z_de, M_a, M_q, M_de) of alpha_dot = Z_a a + Z_q q + Z_de de,
    q_dot = M_a a + M_q q + M_de de.
    """
    A, B = plant.A_matrix, plant.B_matrix
    bs = B.sum(axis=1)
    return A[0, 0], A[0, 1], bs[0], A[1, 0], A[1, 1], bs[1]


def build(config: Config) -> ClosedLoop:
    check_choice("config.controller", config.controller, ("abnc", "ndi"))
    if not config.period_s > 0:
        raise ValueError(f"config.period_s: must be > 0 (got {config.period_s})")
    plant_p = freeze(config.plant, ShortPeriodParams, "config.plant")
    act_p = freeze(config.actuator, ActuatorParams, "config.actuator")
    if act_p.size != 2:
        raise ValueError(f"config.actuator.size: must be 2 (left, right elevator) (got {act_p.size})")
    cmd_p = freeze(config.command, PulseTrainParams, "config.command")
    failures = tuple(freeze(f, FailureSpec, f"config.failures[{i}]")
                     for i, f in enumerate(config.failures))
    Za, Zq, Zde, Ma, Mq, Mde = inversion_terms(plant_p)
    dt = config.period_s

    b = DiagramBuilder()
    cmd = b.AddSystem(FilteredPulseCommand(cmd_p, name="alpha_command"))
    aircraft = b.AddSystem(ShortPeriodPlant(plant_p, name="aircraft"))
    split = b.AddNamedSystem("aircraft_state_split", Demultiplexer(2, 1))
    b.Connect(aircraft.get_output_port(), split.get_input_port())
    alpha, q = split.get_output_port(0), split.get_output_port(1)

    alpha_stage = b.AddSystem(AbncStage(AbncStageParams(
        n_tracked=1, n_feedback=2, Gamma=(config.nn2.Gamma,), v_scale=(1.0,),
        feedback_scale=(1.0, 1.0), integral_gain=config.integral_gain, period_s=dt),
        name="alpha_stage"))
    q_stage = b.AddSystem(AbncStage(AbncStageParams(
        n_tracked=1, n_feedback=2, Gamma=(config.nn1.Gamma,), v_scale=(1.0 / Mde,),
        feedback_scale=(-Ma / Mde, -Mq / Mde), period_s=dt), name="q_stage"))

    systems = {"aircraft": aircraft, "alpha_stage": alpha_stage, "q_stage": q_stage}
    if config.controller == "abnc":
        nn2 = b.AddSystem(GrowingRbfNetwork(
            _network_params(config.nn2, 3, dt, "config.nn2"), name="NN2_alpha_to_q"))
        nn1 = b.AddSystem(GrowingRbfNetwork(
            _network_params(config.nn1, 3, dt, "config.nn1"), name="NN1_q_to_elevator"))
    else:
        nn2 = b.AddSystem(LinearInverse([[1.0 / Zq, -Za / Zq, -Zde / Zq]], dt,
                                        name="NDI_alpha_to_q"))
        nn1 = b.AddSystem(LinearInverse([[1.0, 1.0, 1.0]], dt, name="NDI_q_to_elevator"))
    systems.update(NN2=nn2, NN1=nn1)

    # alpha stage: measured alpha, desired alpha_d, feedback (alpha, delta_e^Delta)
    fb2 = b.AddNamedSystem("alpha_stage_feedback", Multiplexer([1, 1]))
    b.Connect(alpha, fb2.get_input_port(0))
    b.Connect(nn1.GetOutputPort("output"), fb2.get_input_port(1))
    b.Connect(alpha, alpha_stage.GetInputPort("measured"))
    b.Connect(cmd.GetOutputPort("command"), alpha_stage.GetInputPort("desired"))
    b.Connect(fb2.get_output_port(), alpha_stage.GetInputPort("feedback"))
    b.Connect(alpha_stage.GetOutputPort("network_input"), nn2.GetInputPort("input"))
    b.Connect(alpha_stage.GetOutputPort("error"), nn2.GetInputPort("error"))

    # q stage: measured q, desired q_d = NN2 output, feedback (alpha, q)
    b.Connect(q, q_stage.GetInputPort("measured"))
    b.Connect(nn2.GetOutputPort("output"), q_stage.GetInputPort("desired"))
    b.Connect(aircraft.GetOutputPort("state"), q_stage.GetInputPort("feedback"))
    b.Connect(q_stage.GetOutputPort("network_input"), nn1.GetInputPort("input"))
    b.Connect(q_stage.GetOutputPort("error"), nn1.GetInputPort("error"))

    # SSRC: the one elevator command drives both elevators (Sec. II.F)
    ssrc = b.AddNamedSystem("SSRC_elevator_split", MatrixGain(np.ones((2, 1))))
    act = b.AddSystem(Actuator(act_p, name="elevator_actuators"))
    fail = b.AddSystem(SurfaceFailure(2, failures, name="elevator_failures"))
    b.Connect(nn1.GetOutputPort("output"), ssrc.get_input_port())
    b.Connect(ssrc.get_output_port(), act.GetInputPort("command"))
    b.Connect(act.GetOutputPort("position"), fail.GetInputPort("position"))
    b.Connect(fail.GetOutputPort("effective_position"), aircraft.GetInputPort("elevators"))
    systems.update(actuators=act, failures=fail, command=cmd)

    lp = config.log_period_s
    loggers = {
        "aircraft": LogVectorOutput(aircraft.GetOutputPort("state"), b, lp),
        "alpha_command": LogVectorOutput(cmd.GetOutputPort("command"), b, lp),
        "elevators": LogVectorOutput(fail.GetOutputPort("effective_position"), b, lp),
        "elevator_command": LogVectorOutput(nn1.GetOutputPort("output"), b, lp),
        "q_desired": LogVectorOutput(nn2.GetOutputPort("output"), b, lp),
        "nn2_input": LogVectorOutput(alpha_stage.GetOutputPort("network_input"), b, lp),
    }
    signals = {
        "aircraft": list(STATE_LABELS),
        "alpha_command": ["alpha_d [rad]"],
        "elevators": ["elevator_left [rad]", "elevator_right [rad]"],
        "elevator_command": ["delta_e_command [rad]"],
        "q_desired": ["q_d [rad/s]"],
        "nn2_input": ["v2 [rad/s]", "alpha [rad]", "delta_e_delayed [rad]"],
    }
    if config.controller == "abnc":
        for key, net in (("nn1_parameters", nn1), ("nn2_parameters", nn2)):
            loggers[key] = LogVectorOutput(net.GetOutputPort("parameters"), b,
                                           config.parameter_log_period_s)
            signals[key] = [f"w{i} [-]" for i in range(net.layout.size)]
    for name, lg in loggers.items():
        lg.set_name(f"log_{name}")
    diagram = b.Build()
    diagram.set_name("short_period_abnc" if config.controller == "abnc" else "short_period_ndi")

    x0 = np.array([math.radians(config.initial_alpha_deg), math.radians(config.initial_q_deg_s)])

    def set_initial_conditions(context):
        aircraft.set_state(aircraft.GetMyMutableContextFromRoot(context), x0)

    def monitor(context):
        x = aircraft.GetOutputPort("state").Eval(aircraft.GetMyContextFromRoot(context))
        if abs(x[0]) > math.radians(90.0):
            return f"angle of attack out of envelope: |alpha| = {math.degrees(abs(x[0])):.1f} deg > 90 deg"
        return None

    return ClosedLoop(diagram=diagram, loggers=loggers, signals=signals, systems=systems,
                      set_initial_conditions=set_initial_conditions, monitor=monitor)
