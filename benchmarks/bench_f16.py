"""Micro-benchmark of the F-16 derivatives and a 60 s open-loop Simulator run.

Run:  .venv/bin/python benchmarks/bench_f16.py
Prints a table: derivatives() microseconds per call (numpy in / numpy out and the
list-based ``evaluate``), and wall time / real-time factor of a 60 s open-loop
run from the level approach trim (83 m/s, 600 m) with a +-1 deg elevator doublet,
for a few integrators and logger periods (each logger sample ends an integrator step).
"""
from __future__ import annotations

import math
import sys
import time
import timeit
from pathlib import Path

import numpy as np


from pydrake.systems.analysis import Simulator  # noqa: E402
from pydrake.systems.framework import DiagramBuilder  # noqa: E402
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput  # noqa: E402

from neuroadapt.plants.f16 import model as m  # noqa: E402
from neuroadapt.plants.f16 import trim as tr  # noqa: E402
from neuroadapt.plants.f16.plant import F16Plant  # noqa: E402


def bench_derivatives(n: int = 20000) -> dict:
    p = m.F16Params()
    r = tr.trim_level(83.0, 600.0, p)
    x, u = r.state, r.controls
    w = np.array([2.0, -1.0, 0.5])
    out = {}
    out["derivatives (numpy, wind)"] = timeit.timeit(
        lambda: m.derivatives(x, u, w, p), number=n) / n * 1e6
    out["derivatives (numpy, no wind)"] = timeit.timeit(
        lambda: m.derivatives(x, u, np.zeros(3), p), number=n) / n * 1e6
    xl, ul, wl = x.tolist(), u.tolist(), w.tolist()
    out["evaluate (lists, wind)"] = timeit.timeit(
        lambda: m.evaluate(xl, ul, wl, p), number=n) / n * 1e6
    return out


def _doublet_source(trim, amp, t0, width):
    from pydrake.trajectories import PiecewisePolynomial
    from pydrake.systems.primitives import TrajectorySource
    u0 = trim.controls
    times = [0.0, t0, t0 + width, t0 + 2 * width, 1e6]
    vals = []
    for k in (0.0, amp, -amp, 0.0, 0.0):
        v = u0.copy()
        v[1] += k
        v[2] += k
        vals.append(v)
    traj = PiecewisePolynomial.ZeroOrderHold(times, np.array(vals).T)
    return TrajectorySource(traj)


def bench_simulation(integrator: str, accuracy: float, max_step: float,
                     log_period: float = 0.1, duration: float = 60.0) -> dict:
    from pydrake.systems.analysis import ResetIntegratorFromFlags
    p = m.F16Params(xcg=0.25)       # statically stable c.g.: the open loop stays in the tables
    r = tr.trim_level(83.0, 600.0, p)
    b = DiagramBuilder()
    plant = b.AddNamedSystem("f16", F16Plant(p, r.state))
    src = b.AddNamedSystem("doublet", _doublet_source(r, math.radians(1.0), 5.0, 1.0))
    wind = b.AddNamedSystem("wind", ConstantVectorSource(np.zeros(3)))
    b.Connect(src.get_output_port(), plant.GetInputPort("controls"))
    b.Connect(wind.get_output_port(), plant.GetInputPort("wind_ned"))
    LogVectorOutput(plant.GetOutputPort("state"), b, log_period)
    diagram = b.Build()
    sim = Simulator(diagram)
    ResetIntegratorFromFlags(sim, integrator, max_step)
    integ = sim.get_mutable_integrator()
    if accuracy > 0:
        integ.set_target_accuracy(accuracy)
    sim.Initialize()
    t0 = time.perf_counter()
    sim.AdvanceTo(duration)
    wall = time.perf_counter() - t0
    return {"wall_s": wall, "rtf": duration / wall,
            "steps": integ.get_num_steps_taken(),
            "derivative_evals": integ.get_num_derivative_evaluations()}


def main() -> None:
    print("F-16 derivatives (mean over 20 000 calls)")
    print(f"{'case':34s} {'us/call':>8s}")
    for k, v in bench_derivatives().items():
        print(f"{k:34s} {v:8.1f}")
    print()
    print("60 s open loop from level approach trim (83 m/s, 600 m, xcg 0.25), +-1 deg elevator doublet")
    print(f"{'integrator':34s} {'log s':>6s} {'wall s':>7s} {'RTF':>6s} {'steps':>6s} "
          f"{'f evals':>8s}")
    for name, acc, hmax, log in (("runge_kutta3", 1e-4, 0.1, 0.1),
                                 ("runge_kutta3", 1e-6, 0.1, 0.1),
                                 ("runge_kutta3", 1e-4, 0.1, 0.02),
                                 ("runge_kutta2", 0.0, 0.01, 0.1),
                                 ("radau3", 1e-4, 0.1, 0.1)):
        res = bench_simulation(name, acc, hmax, log)
        label = f"{name} acc={acc:g} hmax={hmax:g}"
        print(f"{label:34s} {log:6.2f} {res['wall_s']:7.3f} {res['rtf']:6.0f} "
              f"{res['steps']:6d} {res['derivative_evals']:8d}")


if __name__ == "__main__":
    main()
