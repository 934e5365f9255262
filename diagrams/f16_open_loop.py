"""F-16 open loop: trimmed plant, elevator doublet, constant wind (scenario ``f16-trim``).

    [elevator_doublet: trim controls + doublet on both elevators] --controls--> [f16]
    [wind: constant NED wind] ---------------------------------------wind_ned--> [f16]

The plant starts at the level trim (``config.speed_mps``, ``config.altitude_m``) of
``config.plant``; the doublet adds +amplitude for ``half_period_s`` then -amplitude for
``half_period_s`` to both elevators from ``start_s``.  The trims of the approach
conditions (level, coordinated turn, glides) and the short-period models are computed
by ``trim_table`` / ``linear_models`` (used by the scenario family for its report).
"""

import math
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from neuroadapt.diagrams.closed_loop import ClosedLoop
from neuroadapt.plants.f16 import linearize as lin
from neuroadapt.plants.f16 import model as m
from neuroadapt.plants.f16 import trim as tr
from neuroadapt.plants.f16.plant import (FLIGHT_DATA_NAMES, FLIGHT_DATA_UNITS, WIND_AXES_NAMES,
                              WIND_AXES_UNITS, F16Plant)
from neuroadapt.scenarios.config import freeze, yaml_schema
from neuroadapt.systems.validation import check_positive, check_range, check_size


def _stable_plant():
    return yaml_schema(m.F16Params)(xcg=0.25)


@dataclass
class DoubletConfig:
    """Elevator doublet added to the trim elevators (both surfaces).

    amplitude_deg : doublet amplitude [deg]; start_s : start [s];
    half_period_s : duration of each half [s].
    """

    amplitude_deg: float = 1.0
    start_s: float = 5.0
    half_period_s: float = 1.0


@dataclass
class Config:
    """The F-16 open loop (YAML ``config:`` mapping).

    speed_mps, altitude_m : approach condition of the trims and the initial state.
    turn_bank_deg : bank angle of the coordinated-turn trim.
    glide_gammas_deg : flight-path angles of the descent trims.
    linear_model_xcg : c.g. of the reported short-period model (paper comparison;
        the default plant c.g. 0.335, pitch-unstable like the paper's model).
    plant : F16Params (default c.g. 0.25 here: statically stable, so the 60 s open
        loop stays near the trim; at 0.335 the doublet sends it far from the trim).
    wind_ned_mps : constant wind, north-east-down [m/s].
    """

    speed_mps: float = 83.0
    altitude_m: float = 600.0
    turn_bank_deg: float = 40.0
    glide_gammas_deg: list[float] = field(default_factory=lambda: [-3.0, -6.0])
    linear_model_xcg: float = 0.335
    plant: yaml_schema(m.F16Params) = field(default_factory=_stable_plant)
    doublet: DoubletConfig = field(default_factory=DoubletConfig)
    wind_ned_mps: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    log_period_s: float = 0.05


def _check(config: Config) -> m.F16Params:
    check_range("config.speed_mps", config.speed_mps, 30.0, 300.0)
    check_range("config.altitude_m", config.altitude_m, 0.0, 15000.0)
    check_range("config.turn_bank_deg", config.turn_bank_deg, -80.0, 80.0)
    for i, g in enumerate(config.glide_gammas_deg):
        check_range(f"config.glide_gammas_deg[{i}]", g, -30.0, 30.0)
    check_range("config.linear_model_xcg", config.linear_model_xcg, 0.05, 0.60)
    check_size("config.wind_ned_mps", config.wind_ned_mps, 3)
    check_positive("config.log_period_s", config.log_period_s)
    check_positive("config.doublet.half_period_s", config.doublet.half_period_s)
    check_range("config.doublet.amplitude_deg", config.doublet.amplitude_deg, -10.0, 10.0)
    check_range("config.doublet.start_s", config.doublet.start_s, 0.0, 1e6)
    return freeze(config.plant, m.F16Params, "config.plant")


def trim_table(config: Config, params: m.F16Params | None = None) -> list[tuple[str, tr.TrimResult]]:
    """Trims of the approach conditions: level, coordinated turn, the glides."""
    p = params or _check(config)
    v, h = config.speed_mps, config.altitude_m
    rows = [("level", tr.trim_level(v, h, p)),
            (f"turn {config.turn_bank_deg:g} deg bank",
             tr.trim_turn(v, h, math.radians(config.turn_bank_deg), p))]
    for g in config.glide_gammas_deg:
        rows.append((f"glide {g:g} deg", tr.trim_descent(v, h, math.radians(g), p)))
    return rows


def linear_models(config: Config, params: m.F16Params | None = None) -> dict:
    """Short-period (alpha, q) models at the level trim for the plant c.g. and
    ``linear_model_xcg``: {label: (xcg, A, B, eigenvalues)}."""
    p = params or _check(config)
    out = {}
    for label, xcg in (("plant", p.xcg), ("reference", config.linear_model_xcg)):
        pp = m.F16Params(**{**{f: getattr(p, f) for f in
                                ("ground_effect", "ground_altitude_m", "ground_effect_lift_gain",
                                 "oswald_efficiency", "diff_elevator_roll_fraction",
                                 "engine_tau_s", "engine_momentum")}, "xcg": xcg})
        r = tr.trim_level(config.speed_mps, config.altitude_m, pp)
        A, B = lin.linearize(r, pp).short_period()
        out[label] = (xcg, A, B, np.linalg.eigvals(A))
    return out


def _doublet(trim: tr.TrimResult, d: DoubletConfig) -> PiecewisePolynomial:
    amp = math.radians(d.amplitude_deg)
    t0, w = d.start_s, d.half_period_s
    times = [0.0, t0, t0 + w, t0 + 2 * w, t0 + 2 * w + 1e6]
    vals = []
    for k in (0.0, amp, -amp, 0.0, 0.0):
        u = trim.controls.copy()
        u[1] += k
        u[2] += k
        vals.append(u)
    return PiecewisePolynomial.ZeroOrderHold(times, np.array(vals).T)


def build(config: Config) -> ClosedLoop:
    p = _check(config)
    trim = tr.trim_level(config.speed_mps, config.altitude_m, p)

    b = DiagramBuilder()
    plant = b.AddNamedSystem("f16", F16Plant(p, trim.state))
    cmd = b.AddNamedSystem("elevator_doublet", TrajectorySource(_doublet(trim, config.doublet)))
    wind = b.AddNamedSystem("wind", ConstantVectorSource(np.asarray(config.wind_ned_mps, float)))
    b.Connect(cmd.get_output_port(), plant.GetInputPort("controls"))
    b.Connect(wind.get_output_port(), plant.GetInputPort("wind_ned"))

    lp = config.log_period_s
    loggers = {
        "state": LogVectorOutput(plant.GetOutputPort("state"), b, lp),
        "wind_axes": LogVectorOutput(plant.GetOutputPort("wind_axes"), b, lp),
        "flight_data": LogVectorOutput(plant.GetOutputPort("flight_data"), b, lp),
        "controls": LogVectorOutput(cmd.get_output_port(), b, lp),
    }
    signals = {
        "state": [f"{n} [{u}]" for n, u in zip(m.STATE_NAMES, m.STATE_UNITS)],
        "wind_axes": [f"{n} [{u}]" for n, u in zip(WIND_AXES_NAMES, WIND_AXES_UNITS)],
        "flight_data": [f"{n} [{u}]" for n, u in zip(FLIGHT_DATA_NAMES, FLIGHT_DATA_UNITS)],
        "controls": [f"{n} [{u}]" for n, u in zip(m.CONTROL_NAMES, m.CONTROL_UNITS)],
    }
    for name, lg in loggers.items():
        lg.set_name(f"log_{name}")
    diagram = b.Build()
    diagram.set_name("f16_open_loop")

    x0 = trim.state.copy()

    def set_initial_conditions(context):
        plant.set_state(plant.GetMyMutableContextFromRoot(context), x0)

    def monitor(context):
        x = plant.GetOutputPort("state").Eval(plant.GetMyContextFromRoot(context))
        a = math.degrees(x[1])
        if not -10.0 <= a <= 45.0:
            return f"angle of attack out of the table range: alpha = {a:.1f} deg"
        if x[11] < 0.0:
            return f"altitude below ground: h = {x[11]:.1f} m"
        if x[0] < 30.0:
            return f"speed below 30 m/s: V = {x[0]:.1f} m/s"
        return None

    return ClosedLoop(diagram=diagram, loggers=loggers, signals=signals,
                      systems={"plant": plant, "command": cmd, "wind": wind},
                      set_initial_conditions=set_initial_conditions, monitor=monitor)
