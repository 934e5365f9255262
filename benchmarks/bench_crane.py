"""Wall time and real-time factor of the paper-004 crane scenarios, and the
controller-rate check.

Run:  .venv/bin/python benchmarks/bench_crane.py [--repeat N] [--rates] [name ...]

* Per scenario: best-of-N wall time of the simulation (``simulation.run_loop``: build
  excluded, no artifacts written, the Meshcat recording and replay.html included) and
  the real-time factor (the issue asks for >= 5); also the process CPU time and the
  RTF it gives (on a machine shared with other jobs the wall time is inflated, the
  CPU time much less).
* ``--rates``: every scenario again with the controller (and the fixed RK3 step) at
  1 kHz, and the largest differences of the metrics against the scenario's own rate
  (the issue allows a slower rate that gives the same metrics to 1 mm and 0.1 deg).
"""
import argparse
import time

import numpy as np

from neuroadapt.scenarios import loading, simulation
from neuroadapt.scenarios.families import crane as fam

SCENARIOS = ["crane", "crane-far", "crane-baseline", "crane-far-baseline", "crane-smooth",
             "crane-position-friction"]
LENGTH_KEYS = ("final_error_m",)
ANGLE_KEYS = ("swing_max_deg", "swing_residual_deg")


def _run(name, overrides=()):
    sc = loading.load_scenario(name, list(overrides))
    data = simulation.simulate(sc)
    return data, fam.metrics(data, sc.config), sc


def _timed(name):
    """(data, wall [s], cpu [s]) of one simulation: build excluded; cpu is this
    process's CPU time, which other jobs on a shared machine do not inflate."""
    sc = loading.load_scenario(name)
    loop = simulation.build(sc)
    c0 = time.process_time()
    data = simulation.run_loop(sc, loop)
    return data, data.wall_time_s, time.process_time() - c0


def bench_scenarios(names, repeat: int) -> None:
    print(f"{'scenario':26s} {'status':7s} {'sim [s]':>8s} {'wall [s]':>9s} {'RTF':>6s} "
          f"{'cpu [s]':>8s} {'RTF(cpu)':>9s}")
    for name in names:
        best, cpu, data = None, None, None
        for _ in range(repeat):
            data, wall, c = _timed(name)
            best = wall if best is None else min(best, wall)
            cpu = c if cpu is None else min(cpu, c)
        rtf = data.sim_time_s / best if best > 0 else float("nan")
        rtf_cpu = data.sim_time_s / cpu if cpu > 0 else float("nan")
        print(f"{name:26s} {data.status:7s} {data.sim_time_s:8.2f} {best:9.3f} {rtf:6.1f} "
              f"{cpu:8.3f} {rtf_cpu:9.1f}")


def _diff(a, b):
    return max(abs(x - y) for x, y in zip(a, b))


def bench_rates(names) -> None:
    print(f"\n{'scenario':26s} {'period':>7s} {'max |d final_error| [mm]':>25s} "
          f"{'max |d swing| [deg]':>20s} {'max |d settle| [s]':>19s}")
    for name in names:
        _, m0, sc = _run(name, ["config.replay=null"])
        _, m1, _ = _run(name, ["config.replay=null", "config.controller.period_s=0.001",
                               "integrator.max_step_size=0.001"])
        dl = 1e3 * max(_diff(m0[k], m1[k]) for k in LENGTH_KEYS)
        da = max(_diff(m0[k], m1[k]) for k in ANGLE_KEYS)
        st = [(a, b) for a, b in zip(m0["settle_time_s"], m1["settle_time_s"])]
        ds = max((abs(a - b) if a is not None and b is not None else
                  (0.0 if a is None and b is None else np.inf)) for a, b in st)
        ok = "same" if dl < 1.0 and da < 0.1 else "DIFFERENT"
        print(f"{name:26s} {sc.config.controller.period_s * 1e3:5.1f}ms {dl:25.3f} {da:20.3f} "
              f"{ds:19.2f}  {ok}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("names", nargs="*", default=SCENARIOS)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--rates", action="store_true", help="compare with 1 kHz")
    args = ap.parse_args()
    t0 = time.perf_counter()
    bench_scenarios(args.names, args.repeat)
    if args.rates:
        bench_rates(args.names)
    print(f"\ntotal {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
