"""F-16 landing with the full ABNC cascade (paper 000, Sec. III-IV, Figs. 4-8).

Loop (all controller blocks at ``period_s`` = 20 ms, state outputs, spec R7 with
the project convention: each stage reads its upstream command one sample old)::

    plant state --> [guidance: path, command generator, K4] --(chi_d, gamma_d, V_d)-->
    [NN3 stage] --(mu_d, alpha_d)--+ beta_d --> [NN2 stage] --(p_d, q_d, r_d)-->
    [NN1 stage] --delta--> [SSRC / MSRC allocation] --> [5 actuators] --> [failures]
        --> plant controls [throttle, el_l, el_r, ail_l, ail_r, rdr]
    NN3 delta_p --> plant throttle (engine lag in the plant)
    [wind: Dryden body-x + shear steps] --> plant wind_ned

Initial condition (R13): wings-level trim at the path start (83 m/s, 600 m,
heading -90 deg), actuators at the trim surfaces, networks with zero neurons and
their bias at the trim outputs, stage-3 integrators at z0 = -Omega_j sigma_j,trim /
(Lambda_jj k_I,j) so that sigma_dot = 0 at t = 0 (R4).  Touchdown (R11): the first
downward crossing of h_TD after the flare start ends the run with status ok
(``LoopBuilder.stop_when``).
"""

import math
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.primitives import Demultiplexer, Multiplexer

from neuroadapt.diagrams.loop import ClosedLoop, LoopBuilder
from neuroadapt.plants.f16 import model as f16m
from neuroadapt.plants.f16 import trim as f16trim
from neuroadapt.plants.f16.atmosphere import adc
from neuroadapt.plants.f16.plant import F16Plant
from neuroadapt.systems.actuators import Actuator, ActuatorParams, FailureSpec, SurfaceFailure
from neuroadapt.systems.landing.allocation import SURFACES, Allocation, output_names
from neuroadapt.systems.landing.guidance import (COMMAND_LABELS, PATH_LABELS, LandingGuidance,
                                         LandingPath, OuterLoopParams, TrajectoryParams)
from neuroadapt.systems.landing.abnc import LandingAbncStage, LandingStageParams
from neuroadapt.systems.landing.ndi import LandingNdiParams, LandingNdiStage
from neuroadapt.params import (check_choice, check_int, check_positive,
                                           check_range, check_size, validate)
from neuroadapt.systems.landing.winds import LandingWind, WindParams

D2R = math.pi / 180.0
SURFACE_LABELS = [f"{s} [rad]" for s in SURFACES]


@dataclass
class LandingPlantParams:
    """The F-16 of the landing (``plants/f16`` F16Params fields used here)."""

    xcg: float = 0.335
    ground_effect: bool = True
    ground_altitude_m: float = 0.0
    diff_elevator_roll_fraction: float = 0.36
    engine_tau_s: float = 5.0

    def check(self) -> None:
        check_range("xcg", self.xcg, 0.05, 0.60)
        if not isinstance(self.ground_effect, (bool, np.bool_)):
            raise ValueError(f"ground_effect: must be a bool (got {self.ground_effect!r})")
        check_range("ground_altitude_m", self.ground_altitude_m, -500.0, 5000.0)
        check_range("diff_elevator_roll_fraction", self.diff_elevator_roll_fraction, 0.0, 0.5)
        check_positive("engine_tau_s", self.engine_tau_s)

    def f16(self) -> f16m.F16Params:
        return f16m.F16Params(xcg=self.xcg, ground_effect=bool(self.ground_effect),
                              ground_altitude_m=self.ground_altitude_m,
                              diff_elevator_roll_fraction=self.diff_elevator_roll_fraction,
                              engine_tau_s=self.engine_tau_s)


@dataclass
class NetGains:
    """Table 2 / 3 row of one network: Lambda (n_out rows of 3), Omega (n_out),
    Gamma (3) [1/s], dead zone eps_min, eps_max."""

    Lambda: list[list[float]] = field(default_factory=lambda: [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])
    Omega: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0])
    Gamma: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0])
    eps_min: float = 0.001
    eps_max: float = 0.002

    def check(self) -> None:
        n = len(self.Omega)
        if n not in (3, 5) or len(self.Lambda) != n or any(len(r) != 3 for r in self.Lambda):
            raise ValueError(f"Lambda: must be len(Omega) (3 or 5) rows of 3 (got {self.Lambda!r})")
        check_size("Gamma", self.Gamma, 3)
        check_positive("eps_min", self.eps_min)
        check_positive("eps_max", self.eps_max)


@dataclass
class NetworkGrowth:
    """Growth of every network (R3): MISO structure (R1), N_max per output net,
    novelty distance in normalized input units, overlap kappa_p, dead-zone decay r."""

    structure: str = "miso"
    n_max: int = 20
    novelty_distance: float = 0.1
    kappa_p: float = 2.5
    r: float = 0.877

    def check(self) -> None:
        check_choice("structure", self.structure, ("miso",))
        check_int("n_max", self.n_max, lo=0)
        check_positive("novelty_distance", self.novelty_distance)
        check_positive("kappa_p", self.kappa_p)
        check_range("r", self.r, 0.0, 1.0, lo_open=True, hi_open=True)


@dataclass
class StageVectors:
    """One 3-vector per stage (integral gains [1/s] or limits)."""

    nn1: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    nn2: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    nn3: list[float] = field(default_factory=lambda: [0.05, 0.10, 0.05])

    def check(self) -> None:
        for k in ("nn1", "nn2", "nn3"):
            check_size(k, getattr(self, k), 3)


def _limits_default():
    return StageVectors(nn1=[1.0, 1.0, 1.0], nn2=[1.0, 1.0, 1.0], nn3=[0.6, 0.6, 10.0])


@dataclass
class CommandLimits:
    """R6 (and spec section 10 item 1 for p): limits of the published commands."""

    mu_deg: float = 60.0
    alpha_deg: list[float] = field(default_factory=lambda: [-5.0, 20.0])
    p_rad_s: float = 1.5
    q_rad_s: float = 0.5
    r_rad_s: float = 0.5
    surface_deg: float = 25.0

    def check(self) -> None:
        check_range("mu_deg", self.mu_deg, 0.0, 89.0, lo_open=True)
        check_size("alpha_deg", self.alpha_deg, 2)
        if not self.alpha_deg[0] < self.alpha_deg[1]:
            raise ValueError(f"alpha_deg: must be [lo, hi] with lo < hi (got {self.alpha_deg})")
        for k in ("p_rad_s", "q_rad_s", "r_rad_s", "surface_deg"):
            check_positive(k, getattr(self, k))


def _nn1_default():
    return NetGains(Lambda=[[-60.0, 0, 0], [0, -70.0, 0], [0, 0, -5.0]], Omega=[60.0, 37.8, 5.0],
                    Gamma=[5.0, 5.0, 5.0], eps_min=0.001, eps_max=0.002)


def _nn2_default():
    return NetGains(Lambda=[[18.0, 0, 0], [0, 25.0, 0], [0, 0, -1.0]], Omega=[13.5, 7.0, 1.0],
                    Gamma=[5.0, 4.0, 5.0], eps_min=0.001, eps_max=0.002)


def _nn3_default():
    return NetGains(Lambda=[[12.0, 0, 0], [0, 15.0, 0], [0, 0, 1.0]], Omega=[7.5, 16.0, 5.0],
                    Gamma=[5.0, 0.5, 5.0], eps_min=0.002, eps_max=0.003)


@dataclass
class NdiGains:
    """NDI baseline (spec section 7, calibrated bandwidths) [1/s]; gamma_rate_limit
    [rad/s]; bank-command rate limit and p_d limit of spec section 10 item 1 (roll-in of
    the turn); Newton iterations per sample."""

    Gamma_nn1: list[float] = field(default_factory=lambda: [4.0, 4.0, 3.0])
    Gamma_nn2: list[float] = field(default_factory=lambda: [2.0, 2.0, 1.5])
    Gamma_nn3: list[float] = field(default_factory=lambda: [0.5, 0.8, 0.3])
    gamma_rate_limit: float = 0.06
    mu_rate_limit_deg_s: float = 1.0e6      # off; 10 deg/s (spec section 10 item 1) was worse
    p_limit_rad_s: float = 1.5              # R6; 0.6 (spec section 10 item 1) was worse
    newton_iterations: int = 3

    def check(self) -> None:
        for k in ("Gamma_nn1", "Gamma_nn2", "Gamma_nn3"):
            check_size(k, getattr(self, k), 3)
        check_positive("gamma_rate_limit", self.gamma_rate_limit)
        check_positive("mu_rate_limit_deg_s", self.mu_rate_limit_deg_s)
        check_positive("p_limit_rad_s", self.p_limit_rad_s)
        check_int("newton_iterations", self.newton_iterations, lo=1, hi=50)


class ControllerModel:
    """The NDI's copy of the healthy plant model: zero wind, same F16Params."""

    def __init__(self, params: f16m.F16Params):
        from neuroadapt.plants.f16 import data as d
        self.params = params
        self.mass, self.g, self.S = d.MASS_KG, d.G_MPS2, d.S_M2

    def evaluate(self, x, u):
        return f16m.evaluate(list(map(float, x)), list(map(float, u)), [0.0, 0.0, 0.0],
                             self.params)

    def thrust(self, throttle, h, mach):
        return f16m.thrust_command(throttle, h, mach)


@dataclass
class Config:
    """The landing closed loop (YAML ``config:``; spec section 8 base file)."""

    controller: str = "abnc"
    allocation: str = "ssrc"
    period_s: float = 0.02
    plant: LandingPlantParams = field(default_factory=LandingPlantParams)
    actuator: ActuatorParams = field(default_factory=lambda: ActuatorParams(size=5))
    throttle_limits: list[float] = field(default_factory=lambda: [0.0, 1.0])
    trajectory: TrajectoryParams = field(default_factory=TrajectoryParams)
    outer: OuterLoopParams = field(default_factory=OuterLoopParams)
    integral_gain: StageVectors = field(default_factory=StageVectors)
    integral_limit: StageVectors = field(default_factory=_limits_default)
    command_limits: CommandLimits = field(default_factory=CommandLimits)
    networks: NetworkGrowth = field(default_factory=NetworkGrowth)
    nn1: NetGains = field(default_factory=_nn1_default)
    nn2: NetGains = field(default_factory=_nn2_default)
    nn3: NetGains = field(default_factory=_nn3_default)
    ndi: NdiGains = field(default_factory=NdiGains)
    wind: WindParams = field(default_factory=WindParams)
    failures: list[FailureSpec] = field(default_factory=list)
    log_period_s: float = 0.02
    parameter_log_period_s: float = 1.0
    # robustness variants: start displaced from the path start by (cross-track, + right
    # of the westbound first segment = north, and height) [m]; the trim is unchanged
    initial_offset_m: list[float] = field(default_factory=lambda: [0.0, 0.0])
    # the V of the ABNC's stage 3 (X3 = chi, gamma, V): airspeed (spec R5) or inertial
    # (docs/landing.md reading I)
    speed_signal: str = "airspeed"

    def check(self) -> None:
        check_choice("controller", self.controller, ("abnc", "ndi"))
        check_choice("allocation", self.allocation, ("ssrc", "msrc"))
        check_positive("period_s", self.period_s)
        if self.actuator.size != 5:
            raise ValueError(f"actuator.size: must be 5 ({', '.join(SURFACES)}) "
                             f"(got {self.actuator.size})")
        check_size("throttle_limits", self.throttle_limits, 2)
        n1 = len(self.nn1.Omega)
        want = 3 if self.allocation == "ssrc" else 5
        if n1 != want:
            raise ValueError(f"nn1.Omega: must have {want} entries for allocation "
                             f"{self.allocation} (got {n1})")
        if len(self.nn2.Omega) != 3 or len(self.nn3.Omega) != 3:
            raise ValueError("nn2.Omega, nn3.Omega: must have 3 entries")
        for i, f in enumerate(self.failures):
            if f.surface >= 5:
                raise ValueError(f"failures[{i}].surface: must be < 5 (got {f.surface})")
        check_positive("log_period_s", self.log_period_s)
        check_positive("parameter_log_period_s", self.parameter_log_period_s)
        check_choice("speed_signal", self.speed_signal, ("airspeed", "inertial"))
        check_size("initial_offset_m", self.initial_offset_m, 2)
        for i, d in enumerate(self.initial_offset_m):
            check_range(f"initial_offset_m[{i}]", d, -200.0, 200.0)


# ---------------------------------------------------------------------------
# Trim and the fixed derivatives of NN1's inputs
# ---------------------------------------------------------------------------
def start_trim(config: Config):
    """Wings-level trim at the path start speed and altitude (R13)."""
    tp = config.trajectory
    return f16trim.trim_level(tp.speed_mps, tp.altitude_m, config.plant.f16())


def trim_derivatives(tr, params: f16m.F16Params) -> dict:
    """Central differences of ``model.coefficients`` at the trim (per rad; rates
    non-dimensional, SSRC-equivalent surfaces) and the trim q-bar, V."""
    x0 = np.array(tr.state, float)
    u0 = np.array(tr.controls, float)
    w0 = [0.0, 0.0, 0.0]
    V = x0[0]
    h = 1e-5

    def coef(dx=None, du=None):
        x = x0.copy()
        u = u0.copy()
        if dx:
            for i, v in dx.items():
                x[i] += v
        if du:
            for i, v in du.items():
                u[i] += v
        return np.array(f16m.coefficients(x, u, w0, params))

    def dd(fx, idx):
        return (fx(h)[idx] - fx(-h)[idx]) / (2 * h)

    CL, CM, CN = 3, 4, 5
    out = {
        "Clda": dd(lambda s: coef(du={3: -s, 4: s}), CL),
        "Cmde": dd(lambda s: coef(du={1: s, 2: s}), CM),
        "Cndr": dd(lambda s: coef(du={5: s}), CN),
        "Cma": dd(lambda s: coef(dx={1: s}), CM),
        "Cmq": dd(lambda s: coef(dx={7: s}), CM) * 2 * V / f16m._CBAR,
        "Clp": dd(lambda s: coef(dx={6: s}), CL) * 2 * V / f16m._B,
        "Cnr": dd(lambda s: coef(dx={8: s}), CN) * 2 * V / f16m._B,
        "Clb": dd(lambda s: coef(dx={2: s}), CL),
        "Cnb": dd(lambda s: coef(dx={2: s}), CN),
    }
    out["qbar"] = adc(x0[11], V)[2]
    out["V"] = V
    return out


def nn1_terms(dv: dict) -> list:
    S, b, c = f16m._S, f16m._B, f16m._CBAR
    from neuroadapt.plants.f16 import data as d
    return [d.IXX / (S * b * dv["Clda"]), d.IYY / (S * c * dv["Cmde"]),
            d.IZZ / (S * b * dv["Cndr"]), -dv["Cma"] / dv["Cmde"],
            -dv["Cmq"] * c / (2 * dv["Cmde"]), -dv["Clp"] * b / (2 * dv["Clda"]),
            -dv["Cnr"] * b / (2 * dv["Cndr"]), -dv["Clb"] / dv["Clda"],
            -dv["Cnb"] / dv["Cndr"]]


def stage_params(config: Config, tr, dv=None) -> dict:
    """The three LandingStageParams (R1-R6) from the config and the start trim."""
    g = config.networks
    lim = config.command_limits
    dt = config.period_s
    x0, u0 = tr.state, tr.controls
    alpha0, thr0, el0 = float(x0[1]), float(u0[0]), float(u0[1])
    dd0 = [0.0, el0, 0.0]
    common = dict(r=g.r, kappa_p=g.kappa_p, novelty_distance=g.novelty_distance,
                  n_max=g.n_max, period_s=dt)
    out = {}
    # stage 3
    c3 = config.nn3
    bias3 = [0.0, alpha0, thr0]
    kI3 = list(config.integral_gain.nn3)
    z3 = [(-c3.Omega[j] * bias3[j] / (c3.Lambda[j][j] * kI3[j])) if kI3[j] > 0 else 0.0
          for j in range(3)]
    out["nn3"] = LandingStageParams(
        kind="nn3", Lambda=[list(r) for r in c3.Lambda], Omega=list(c3.Omega),
        Gamma=list(c3.Gamma), eps_min=c3.eps_min, eps_max=c3.eps_max,
        integral_gain=kI3, integral_limit=list(config.integral_limit.nn3),
        initial_integral=z3, output_bias=bias3,
        command_min=[-lim.mu_deg * D2R, lim.alpha_deg[0] * D2R, config.throttle_limits[0]],
        command_max=[lim.mu_deg * D2R, lim.alpha_deg[1] * D2R, config.throttle_limits[1]],
        input_offset=[0, 0, 0, 0, 0, 0, 0, 0, config.trajectory.speed_mps, 0] + dd0,
        input_scale=[0.1, 0.1, 0.1, 0.1, 0.05, 0.05, 1.0, 0.1, 10.0, 300.0, 0.1, 0.1, 0.1],
        speed_signal=config.speed_signal, **common)
    c2 = config.nn2
    kI2 = list(config.integral_gain.nn2)
    out["nn2"] = LandingStageParams(
        kind="nn2", Lambda=[list(r) for r in c2.Lambda], Omega=list(c2.Omega),
        Gamma=list(c2.Gamma), eps_min=c2.eps_min, eps_max=c2.eps_max,
        integral_gain=kI2, integral_limit=list(config.integral_limit.nn2),
        initial_integral=[0.0, 0.0, 0.0], output_bias=[0.0, 0.0, 0.0],
        command_min=[-lim.p_rad_s, -lim.q_rad_s, -lim.r_rad_s],
        command_max=[lim.p_rad_s, lim.q_rad_s, lim.r_rad_s],
        input_offset=[0, 0, 0, 0, alpha0, 0, 0, config.trajectory.speed_mps, 0] + dd0 + [thr0],
        input_scale=[0.1] * 6 + [0.1, 10.0, 300.0, 0.1, 0.1, 0.1, 0.1],
        **common)
    c1 = config.nn1
    n1 = len(c1.Omega)
    bias1 = [0.0, el0, 0.0] if n1 == 3 else [0.0, 0.0, el0, el0, 0.0]
    smax = lim.surface_deg * D2R
    dv = dv or trim_derivatives(tr, config.plant.f16())
    out["nn1"] = LandingStageParams(
        kind="nn1", Lambda=[list(r) for r in c1.Lambda], Omega=list(c1.Omega),
        Gamma=list(c1.Gamma), eps_min=c1.eps_min, eps_max=c1.eps_max,
        integral_gain=list(config.integral_gain.nn1),
        integral_limit=list(config.integral_limit.nn1),
        initial_integral=[0.0, 0.0, 0.0], output_bias=bias1,
        command_min=[-smax] * n1, command_max=[smax] * n1,
        input_offset=[0.0] * 9, input_scale=[0.1] * 9, nn1_terms=nn1_terms(dv),
        **common)
    return out


def ndi_params(config: Config, tr, sp: dict) -> dict:
    """The three LandingNdiParams (spec section 7): the ABNC stages' limits and
    integral gains (z0 = 0), the calibrated NDI bandwidths."""
    g = config.ndi
    out = {}
    T0 = float(tr.state[12])
    init = {"nn3": [0.0, float(tr.state[1]), T0], "nn2": [0.0, 0.0, 0.0],
            "nn1": list(sp["nn1"].output_bias)}
    gam = {"nn1": g.Gamma_nn1, "nn2": g.Gamma_nn2, "nn3": g.Gamma_nn3}
    for k in ("nn1", "nn2", "nn3"):
        s = sp[k]
        lo, hi = list(s.command_min), list(s.command_max)
        if k == "nn2":
            lo[0], hi[0] = max(lo[0], -g.p_limit_rad_s), min(hi[0], g.p_limit_rad_s)
        out[k] = LandingNdiParams(
            kind=k, allocation=config.allocation, Gamma=list(gam[k]),
            integral_gain=list(s.integral_gain), integral_limit=list(s.integral_limit),
            command_min=lo, command_max=hi,
            initial_solution=init[k], gamma_rate_limit=g.gamma_rate_limit,
            mu_rate_limit=math.radians(g.mu_rate_limit_deg_s),
            newton_iterations=g.newton_iterations, period_s=config.period_s)
    return out


# ---------------------------------------------------------------------------
def build(config: Config, seed: int = 0) -> ClosedLoop:
    validate(config, "config")
    tr = start_trim(config)
    f16p = config.plant.f16()
    path = LandingPath(config.trajectory)
    n0, e0, h0, chi0 = path.initial_position()
    x0 = np.array(tr.state, float)
    x0[5], x0[9], x0[10], x0[11] = chi0, n0, e0, h0
    # the first segment heads west (-90 deg): right of the path is north
    x0[9] += math.cos(chi0 + math.pi / 2) * config.initial_offset_m[0]
    x0[10] += math.sin(chi0 + math.pi / 2) * config.initial_offset_m[0]
    x0[11] += config.initial_offset_m[1]
    u0 = np.array(tr.controls, float)
    dt = config.period_s

    lb = LoopBuilder(f"landing_{config.controller}_{config.allocation}")
    plant = lb.add(F16Plant(f16p, x0=x0), "F16")
    wind = lb.add(LandingWind(config.wind, seed=seed, period_s=dt,
                              ground_altitude_m=config.plant.ground_altitude_m), "wind")
    guid = lb.add(LandingGuidance(config.trajectory, config.outer, dt), "guidance")
    sp = stage_params(config, tr)
    if config.controller == "abnc":
        nn3 = lb.add(LandingAbncStage(sp["nn3"]), "NN3_stage")
        nn2 = lb.add(LandingAbncStage(sp["nn2"]), "NN2_stage")
        nn1 = lb.add(LandingAbncStage(sp["nn1"]), "NN1_stage")
    else:
        np_ = ndi_params(config, tr, sp)
        cm = ControllerModel(f16p)
        nn3 = lb.add(LandingNdiStage(np_["nn3"], cm), "NDI_K3_stage")
        nn2 = lb.add(LandingNdiStage(np_["nn2"], cm), "NDI_K2_stage")
        nn1 = lb.add(LandingNdiStage(np_["nn1"], cm), "NDI_K1_stage")
    alloc = lb.add(Allocation(config.allocation), f"{config.allocation.upper()}_allocation",
                   inputs=["NN1 command"], outputs=["surface commands"])
    act = lb.add(Actuator(config.actuator, name="actuators"), "actuators")
    fail = lb.add(SurfaceFailure(5, list(config.failures), name="surface_failures"),
                  "surface_failures")
    g_split = lb.add(Demultiplexer([3, 1]), "guidance_command_split", inputs=["command"],
                     outputs=["chi_d, gamma_d, V_d", "beta_d"])
    s3_split = lb.add(Demultiplexer([2, 1]), "nn3_command_split", inputs=["command"],
                      outputs=["mu_d, alpha_d", "throttle"])
    d2 = lb.add(Multiplexer([2, 1]), "nn2_desired", inputs=["mu_d, alpha_d", "beta_d"],
                outputs=["desired"])
    controls = lb.add(Multiplexer([1, 5]), "plant_controls", inputs=["throttle", "surfaces"],
                      outputs=["controls"])

    st = plant.GetOutputPort("state")
    wa = plant.GetOutputPort("wind_axes")
    fd = plant.GetOutputPort("flight_data")
    lb.connect(st, wind.GetInputPort("state"))
    lb.connect(wind.GetOutputPort("wind_ned"), plant.GetInputPort("wind_ned"))
    lb.connect(st, guid.GetInputPort("state"))
    lb.connect(guid.GetOutputPort("command"), g_split.get_input_port())
    surf_cmd = alloc.get_output_port()
    thr = s3_split.get_output_port(1)
    for stage in (nn3, nn2, nn1):
        lb.connect(st, stage.GetInputPort("state"))
        lb.connect(wa, stage.GetInputPort("wind_axes"))
        lb.connect(fd, stage.GetInputPort("flight_data"))
        lb.connect(surf_cmd, stage.GetInputPort("surfaces_delayed"))
        lb.connect(thr, stage.GetInputPort("throttle_delayed"))
    lb.connect(g_split.get_output_port(0), nn3.GetInputPort("desired"))
    lb.connect(nn3.GetOutputPort("command"), s3_split.get_input_port())
    lb.connect(s3_split.get_output_port(0), d2.get_input_port(0))
    lb.connect(g_split.get_output_port(1), d2.get_input_port(1))
    lb.connect(d2.get_output_port(), nn2.GetInputPort("desired"))
    lb.connect(nn2.GetOutputPort("command"), nn1.GetInputPort("desired"))
    lb.connect(nn1.GetOutputPort("command"), alloc.get_input_port())
    lb.connect(surf_cmd, act.GetInputPort("command"))
    lb.connect(act.GetOutputPort("position"), fail.GetInputPort("position"))
    lb.connect(thr, controls.get_input_port(0))
    lb.connect(fail.GetOutputPort("effective_position"), controls.get_input_port(1))
    lb.connect(controls.get_output_port(), plant.GetInputPort("controls"))

    # logs
    lp = config.log_period_s
    lb.log("state", st, [f"{n} [{u}]" for n, u in zip(f16m.STATE_NAMES, f16m.STATE_UNITS)], lp)
    lb.log("wind_axes", wa, ["mu_a [rad]", "gamma_a [rad]", "chi_a [rad]", "V_a [m/s]",
                             "alpha_a [rad]", "beta_a [rad]"], lp)
    lb.log("flight_data", fd, ["qbar [Pa]", "mach [-]", "nz [-]"], lp)
    lb.log("controls", controls.get_output_port(),
           ["throttle [-]"] + SURFACE_LABELS, lp)
    lb.log("surface_commands", surf_cmd, [f"{s}_cmd [rad]" for s in SURFACES], lp)
    lb.log("command", guid.GetOutputPort("command"), COMMAND_LABELS, lp)
    lb.log("path", guid.GetOutputPort("path"), PATH_LABELS, lp)
    lb.log("wind", wind.GetOutputPort("wind_ned"),
           ["wind_north [m/s]", "wind_east [m/s]", "wind_down [m/s]"], lp)
    lb.log("wind_components", wind.GetOutputPort("components"),
           ["u_g [m/s]", "sigma_u [m/s]", "L_u [m]", "sample [-]"], lp)
    nsteps = max(wind.n_steps, 1)
    lb.log("wind_steps", wind.GetOutputPort("step_times"),
           [f"step{i} [s]" for i in range(nsteps)], config.parameter_log_period_s)
    out_names = {"nn3": ["mu_d", "alpha_d", "dp"], "nn2": ["p_d", "q_d", "r_d"],
                 "nn1": list(output_names(config.allocation))}
    err_names = {"nn3": ["e_chi", "e_gamma", "e_V"], "nn2": ["e_mu", "e_alpha", "e_beta"],
                 "nn1": ["e_p", "e_q", "e_r"]}
    for key, stage in (("nn3", nn3), ("nn2", nn2), ("nn1", nn1)):
        labels = ([f"{n} [-]" for n in err_names[key]] + [f"v{i} [-]" for i in range(3)]
                  + [f"sigma_{n} [-]" for n in out_names[key]]
                  + [f"neurons_{n} [-]" for n in out_names[key]])
        lb.log(key, stage.GetOutputPort("diagnostics"), labels, lp)

    # divergence monitors and the touchdown stop
    lb.monitor(st, 0, 30.0, 250.0, "speed V [m/s]")
    lb.monitor(st, 1, -20 * D2R, 40 * D2R, "angle of attack alpha [rad]")
    lb.monitor(st, 3, -85 * D2R, 85 * D2R, "bank phi [rad]")
    lb.monitor(st, 11, -5.0, 3000.0, "altitude h [m]")
    h_td = config.trajectory.touchdown_cg_height_m + config.plant.ground_altitude_m
    guid_path = guid.GetOutputPort("path")

    def touchdown(root_context):
        pc = guid.GetMyContextFromRoot(root_context)
        p = guid_path.Eval(pc)
        if p[7] < 0.0:
            return None
        x = st.Eval(plant.GetMyContextFromRoot(root_context))
        if x[11] <= h_td:
            return f"touchdown: h <= {h_td:g} m after the flare"
        return None

    lb.stop_when(touchdown)
    for f in config.failures:
        lb.event(f.time_s, f"{SURFACES[f.surface]} {f.mode} {f.position_deg:+g} deg")

    def set_initial_conditions(root_context):
        plant.set_state(plant.GetMyMutableContextFromRoot(root_context), x0)
        act.set_position(act.GetMyMutableContextFromRoot(root_context),
                         u0[1:6])

    return lb.build(systems={"plant": plant, "guidance": guid, "wind": wind, "nn3": nn3,
                             "nn2": nn2, "nn1": nn1, "actuators": act, "allocation": alloc},
                    set_initial_conditions=set_initial_conditions)
