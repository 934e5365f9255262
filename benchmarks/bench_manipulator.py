"""Wall time and real-time factor of the paper-002 manipulator scenarios.

Run:  .venv/bin/python benchmarks/bench_manipulator.py [--repeat N] [name ...]
Prints, per scenario, the best-of-N wall time of the simulation (runner.simulate:
build excluded, no artifacts written) and the real-time factor, then the cost of
one controller sample of each kernel (microseconds).
"""
from __future__ import annotations

import argparse
import sys
import time
import timeit
from pathlib import Path

import numpy as np


from neuroadapt.plants.manipulator import ArmModel
from neuroadapt.scenarios import loading, simulation
from neuroadapt.systems.manipulator.joint_controller import NominalModelController, Nominal
from neuroadapt.systems.manipulator.elman import ElmanController, Elman
from neuroadapt.systems.manipulator.rbf import AdaptiveRbfController, Rbf

SCENARIOS = ["manipulator-nominal", "manipulator-rbf-paper", "manipulator-rbf",
             "manipulator-elman-paper", "manipulator-elman"]


def bench_scenarios(names, repeat: int) -> None:
    print(f"{'scenario':28s} {'status':9s} {'sim [s]':>8s} {'wall [s]':>9s} {'RTF':>7s}")
    for name in names:
        best, data = None, None
        for _ in range(repeat):
            data = simulation.simulate(loading.load_scenario(name))
            best = data.wall_time_s if best is None else min(best, data.wall_time_s)
        rtf = data.sim_time_s / best if best > 0 else float("nan")
        print(f"{name:28s} {data.status:9s} {data.sim_time_s:8.3f} {best:9.3f} {rtf:7.1f}")


def bench_kernels(n: int = 20000) -> None:
    x = np.array([0.6, 0.3, 0.1, 0.2])
    s = np.linspace(-1, 1, 10)
    ref = np.linspace(0, 1, 6)
    rows = []
    nom = NominalModelController(Nominal(), ArmModel(scale=0.4))
    rows.append(("nominal step (MultibodyPlant M0, C0, G0)",
                 lambda: nom.step(x, s, None, np.zeros(1))))
    rbf = AdaptiveRbfController(Rbf())
    w = np.zeros(rbf.n_q * 6 + rbf.n_z * 4)
    rows.append((f"adaptive RBF step ({rbf.n_q}+{rbf.n_z} nodes)", lambda: rbf.step(x, s, None, w)))
    grid = AdaptiveRbfController(Rbf(layout="grid"))
    wg = np.zeros(grid.n_q * 6 + grid.n_z * 4)
    rows.append((f"adaptive RBF step, grid ({grid.n_q}+{grid.n_z} nodes)",
                 lambda: grid.step(x, s, None, wg)))
    el = ElmanController(Elman())
    we = np.zeros(el.m * 3)
    rows.append((f"Elman step ({el.m} hidden)", lambda: el.step(x, s, ref, we)))
    for label, fn in rows:
        us = timeit.timeit(fn, number=n) / n * 1e6
        print(f"{label:48s} {us:8.1f} us")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("names", nargs="*", default=SCENARIOS)
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args()
    t0 = time.perf_counter()
    bench_scenarios(args.names, args.repeat)
    print()
    bench_kernels()
    print(f"\ntotal {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
