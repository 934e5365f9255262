"""Prescribed-performance backstepping attitude loop of the unmanned helicopter (paper 003).

    Theta_r (Sine + offset) --+
                              v
    helicopter --Theta--> [prescribed performance (63)] --z, M, N--> [stage 1 (64)] --Omega*-->
        ^   |                                                                              |
        |   +--Omega--> [RBF (66)] --eta^-1 W^T S--+                                       v
        |   +--Omega--> [DOB (67)] --chi_hat-------+----------------------------> [stage 2 (68)]
        |                                                                                  |
        +---------------------------------- v_c = [a, b, T_T] -----------------------------+
    helicopter --Omega--> [history delay tau, 3 tau] --Omega(t-tau), Omega(t-3tau)--> helicopter (h)

All controller blocks are discrete LeafSystems at ``period_s`` (50 Hz by default) with
state outputs. Stage 2, the network and the DOB read the measured rates of the current
sample; the stage-1 signals reach stage 2 one sample later (each block's output is its
state). The delay block samples the rates every ``delay_sample_period_s`` (5 ms).

Baselines (same scenario): ``use_nn: false`` feeds zeros to the network inputs of stage 2
and the DOB; ``use_dob: false`` feeds a zero disturbance estimate. ``law`` picks the
inertia reading of (67)/(68) for both stage 2 and the DOB ("printed" or "consistent").
"""
import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.primitives import Adder, ConstantVectorSource, Demultiplexer, Multiplexer, Sine

from neuroadapt.diagrams.loop import ClosedLoop, LoopBuilder
from neuroadapt.plants.helicopter import (CONTROL_LABELS, RATE_LABELS,
                                          STATE_LABELS, HelicopterParams, HelicopterPlant,
                                          rotor_matrices)
from neuroadapt.systems.helicopter.delay import HistoryDelay, HistoryDelayParams
from neuroadapt.systems.helicopter.disturbance_observer import DisturbanceObserver, DobParams
from neuroadapt.systems.helicopter.backstepping import (DERIVATIVES, LAWS, RateStage,
                                                        RateStageParams, VirtualRateParams,
                                                        VirtualRateStage)
from neuroadapt.systems.networks.adaptive_rbf import AdaptiveRbfNetwork, AdaptiveRbfParams
from neuroadapt.systems.helicopter.prescribed_performance import EnvelopeParams, PrescribedPerformance
from neuroadapt.params import (check_choice, check_positive, check_range,
                                           check_size, validate)


@dataclass
class ReferenceParams:
    """Theta_r,j(t) = amplitude_j sin(frequency_j t + phase_j) + offset_j [rad].

    The paper's reference is unreadable; default (readings page):
    [0.3 sin t, 0.3 cos t - 0.3, 0.2 sin 0.5 t]."""

    amplitudes_rad: list[float] = field(default_factory=lambda: [0.3, 0.3, 0.2])
    frequencies_rad_s: list[float] = field(default_factory=lambda: [1.0, 1.0, 0.5])
    phases_rad: list[float] = field(default_factory=lambda: [0.0, math.pi / 2, 0.0])
    offsets_rad: list[float] = field(default_factory=lambda: [0.0, -0.3, 0.0])

    def check(self) -> None:
        for name in ("amplitudes_rad", "frequencies_rad_s", "phases_rad", "offsets_rad"):
            check_size(name, getattr(self, name), 3)


def _rbf_default():
    return AdaptiveRbfParams()


@dataclass
class Config:
    """The helicopter closed loop (the scenario's ``config:`` mapping).

    period_s : controller period [s] (0.02 = 50 Hz).
    law : "printed" or "consistent" inertia reading of (67)/(68).
    use_nn, use_dob : the network (65)/(66) and the DOB (67) in the loop.
    K_theta, K_omega : diagonals of K_Theta, K_Omega [1/s].
    eta : DOB gain eta_Omega [1/s] (also the network's output scale eta^-1).
    dob_error_term : the + z_Omega term of (67).
    rate_derivative, filter_time_constant_s : how Omega*_dot is formed (stage 1).
    delay_tau_s, delay_sample_period_s : tau of h and the delay buffer's sampling [s].
    initial_attitude_rad, initial_rates_rad_s : initial state ([phi, theta, psi], [p, q, r]).
    plant, envelope, reference, nn : the blocks' parameters (nn.period_s and
        nn.output_gain are set from period_s and eta).
    plant_log_period_s : logging period of the plant and reference (faster than the
        controller, so the envelope is checked between samples) [s].
    controller_log_period_s : logging period of the controller signals [s].
    """

    period_s: float = 0.02
    law: str = "printed"
    use_nn: bool = True
    use_dob: bool = True
    K_theta: list[float] = field(default_factory=lambda: [5.0, 5.0, 5.0])
    K_omega: list[float] = field(default_factory=lambda: [10.0, 10.0, 10.0])
    eta: float = 6.0
    dob_error_term: bool = True
    rate_derivative: str = "filter"
    filter_time_constant_s: float = 0.1
    delay_tau_s: float = 0.1
    delay_sample_period_s: float = 0.005
    initial_attitude_rad: list[float] = field(default_factory=lambda: [1.0, 0.0, 0.0])
    initial_rates_rad_s: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    plant: HelicopterParams = field(default_factory=HelicopterParams)
    envelope: EnvelopeParams = field(default_factory=EnvelopeParams)
    reference: ReferenceParams = field(default_factory=ReferenceParams)
    nn: AdaptiveRbfParams = field(default_factory=_rbf_default)
    plant_log_period_s: float = 0.005
    controller_log_period_s: float = 0.02

    def check(self) -> None:
        check_positive("period_s", self.period_s)
        check_choice("law", self.law, LAWS)
        check_choice("rate_derivative", self.rate_derivative, DERIVATIVES)
        check_positive("filter_time_constant_s", self.filter_time_constant_s)
        check_positive("eta", self.eta)
        check_positive("delay_tau_s", self.delay_tau_s)
        check_positive("delay_sample_period_s", self.delay_sample_period_s)
        check_size("initial_attitude_rad", self.initial_attitude_rad, 3)
        check_range("initial_attitude_rad[1]", self.initial_attitude_rad[1], -1.5, 1.5)
        check_size("initial_rates_rad_s", self.initial_rates_rad_s, 3)
        check_positive("plant_log_period_s", self.plant_log_period_s)
        check_positive("controller_log_period_s", self.controller_log_period_s)
        if self.envelope.size != 3:
            raise ValueError(f"envelope.rho0_rad: must be a vector of length 3 (got "
                             f"{self.envelope.rho0_rad})")
        if self.nn.n_inputs != 6 or self.nn.n_outputs != 3:
            raise ValueError(f"nn.n_inputs: must be 6 (Theta, Omega) with n_outputs 3 (got "
                             f"{self.nn.n_inputs}, {self.nn.n_outputs})")


def build(config: Config, seed: int = 0) -> ClosedLoop:
    """The closed loop above (``seed`` is unused: the loop is deterministic)."""
    validate(config, "config")
    dt = config.period_s
    A, B = rotor_matrices(config.plant)
    I = list(config.plant.inertia_kg_m2)
    name = {(True, True): "helicopter_ppc", (True, False): "helicopter_ppc_no_dob",
            (False, True): "helicopter_ppc_no_rbf",
            (False, False): "helicopter_backstepping"}[(config.use_nn, config.use_dob)]
    lb = LoopBuilder(name)

    plant = lb.add(HelicopterPlant(config.plant), "helicopter")
    tau = config.delay_tau_s
    delay = lb.add(HistoryDelay(HistoryDelayParams(
        size=3, delays_s=[tau, 3.0 * tau], sample_period_s=config.delay_sample_period_s)),
        "rate_history_delay")
    # the buffer samples at 5 ms: feed it from the C++ state port through a C++ demux
    # rather than the Python ``rates`` output (a Python call per buffer sample)
    split = lb.add(Demultiplexer([3, 3]), "state_split", inputs=["state"],
                   outputs=["attitude", "rates"])
    lb.connect(plant.GetOutputPort("state"), split.get_input_port())
    lb.connect(split.get_output_port(1), delay.GetInputPort("signal"))
    lb.connect(delay.GetOutputPort("delayed"), plant.GetInputPort("delayed_rates"))

    r = config.reference
    sine = lb.add(Sine(np.asarray(r.amplitudes_rad), np.asarray(r.frequencies_rad_s),
                       np.asarray(r.phases_rad)), "reference_sine",
                 outputs=["value", "rate", "acceleration"])
    offset = lb.add(ConstantVectorSource(np.asarray(r.offsets_rad, dtype=float)),
                    "reference_offset")
    ref = lb.add(Adder(2, 3), "reference", inputs=["sine", "offset"], outputs=["Theta_r"])
    lb.connect(sine.get_output_port(0), ref.get_input_port(0))
    lb.connect(offset.get_output_port(), ref.get_input_port(1))
    ref_rate = sine.get_output_port(1)

    att, rates = plant.GetOutputPort("attitude"), plant.GetOutputPort("rates")
    ppc = lb.add(PrescribedPerformance(config.envelope, dt), "prescribed_performance")
    lb.connect(att, ppc.GetInputPort("output"))
    lb.connect(ref.get_output_port(), ppc.GetInputPort("reference"))

    s1 = lb.add(VirtualRateStage(VirtualRateParams(
        K_theta=list(config.K_theta), period_s=dt, rate_derivative=config.rate_derivative,
        filter_time_constant_s=config.filter_time_constant_s)), "virtual_rate_stage")
    lb.connect(att, s1.GetInputPort("attitude"))
    lb.connect(ref_rate, s1.GetInputPort("reference_rate"))
    for port in ("transformed_error", "gain", "drift"):
        lb.connect(ppc.GetOutputPort(port), s1.GetInputPort(port))

    s2 = lb.add(RateStage(RateStageParams(
        K_omega=list(config.K_omega), inertia_kg_m2=I, A=A.tolist(), B=B.tolist(),
        law=config.law, period_s=dt)), "rate_stage")
    lb.connect(rates, s2.GetInputPort("rates"))
    lb.connect(att, s2.GetInputPort("attitude"))
    lb.connect(s1.GetOutputPort("virtual_rate"), s2.GetInputPort("virtual_rate"))
    lb.connect(s1.GetOutputPort("virtual_rate_derivative"),
               s2.GetInputPort("virtual_rate_derivative"))
    lb.connect(ppc.GetOutputPort("transformed_error"), s2.GetInputPort("transformed_error"))
    lb.connect(s2.GetOutputPort("v_c"), plant.GetInputPort("v_c"))
    systems = {"plant": plant, "delay": delay, "prescribed_performance": ppc,
               "virtual_rate_stage": s1, "rate_stage": s2}

    zero = None

    def zeros():
        nonlocal zero
        if zero is None:
            zero = lb.add(ConstantVectorSource(np.zeros(3)), "zero")
        return zero.get_output_port()

    cl = config.controller_log_period_s
    if config.use_nn:
        nn_p = dataclasses.replace(config.nn, period_s=dt, output_gain=1.0 / config.eta)
        nn = lb.add(AdaptiveRbfNetwork(nn_p), "rbf_network")
        mux = lb.add(Multiplexer([3, 3]), "rbf_input", inputs=["attitude", "rates"],
                     outputs=["input"])
        lb.connect(att, mux.get_input_port(0))
        lb.connect(rates, mux.get_input_port(1))
        lb.connect(mux.get_output_port(), nn.GetInputPort("input"))
        lb.connect(s2.GetOutputPort("rate_error"), nn.GetInputPort("error"))
        nn_out = nn.GetOutputPort("output")
        lb.log("nn_output", nn_out, ["nn_p [-]", "nn_q [-]", "nn_r [-]"], cl)
        lb.log("nn_weight_norm", nn.GetOutputPort("weight_norm"), ["weight_norm [-]"], cl)
        systems["rbf_network"] = nn
    else:
        nn_out = zeros()
    lb.connect(nn_out, s2.GetInputPort("nn_output"))

    unit = "N m" if config.law == "printed" else "rad/s^2"
    if config.use_dob:
        dob = lb.add(DisturbanceObserver(DobParams(
            eta=config.eta, inertia_kg_m2=I, A=A.tolist(), B=B.tolist(), law=config.law,
            include_error_term=config.dob_error_term, period_s=dt)), "dob")
        lb.connect(rates, dob.GetInputPort("rates"))
        lb.connect(s2.GetOutputPort("v_c"), dob.GetInputPort("v_c"))
        lb.connect(nn_out, dob.GetInputPort("nn_output"))
        lb.connect(s2.GetOutputPort("rate_error"), dob.GetInputPort("rate_error"))
        lb.connect(dob.GetOutputPort("estimate"), s2.GetInputPort("disturbance_estimate"))
        lb.log("dob_estimate", dob.GetOutputPort("estimate"),
               [f"chi_p [{unit}]", f"chi_q [{unit}]", f"chi_r [{unit}]"], cl)
        systems["dob"] = dob
    else:
        lb.connect(zeros(), s2.GetInputPort("disturbance_estimate"))

    pl = config.plant_log_period_s
    lb.log("state", plant.GetOutputPort("state"), STATE_LABELS, pl)
    lb.log("reference", ref.get_output_port(), ["phi_r [rad]", "theta_r [rad]", "psi_r [rad]"], pl)
    # h + d is a Python output: logged at the controller rate, where the DOB estimate is
    lb.log("lumped_disturbance", plant.GetOutputPort("lumped_disturbance"),
           ["hd_p [N m]", "hd_q [N m]", "hd_r [N m]"], cl)
    lb.log("v_c", s2.GetOutputPort("v_c"), CONTROL_LABELS, cl)
    lb.log("virtual_rate", s1.GetOutputPort("virtual_rate"),
           ["p_star [rad/s]", "q_star [rad/s]", "r_star [rad/s]"], cl)
    lb.log("transformed_error", ppc.GetOutputPort("transformed_error"),
           ["z_phi [-]", "z_theta [-]", "z_psi [-]"], cl)

    for i, what in enumerate(("roll angle phi [rad]", "pitch angle theta [rad]",
                              "yaw angle psi [rad]")):
        lb.monitor(att, i, -1.45, 1.45, what)
    for i, lab in enumerate(RATE_LABELS):
        lb.monitor(rates, i, -50.0, 50.0, f"body rate {lab}")

    x0 = np.concatenate([np.asarray(config.initial_attitude_rad, dtype=float),
                         np.asarray(config.initial_rates_rad_s, dtype=float)])

    def set_initial_conditions(root_context):
        plant.set_state(plant.GetMyMutableContextFromRoot(root_context), x0)

    return lb.build(systems=systems, set_initial_conditions=set_initial_conditions)
