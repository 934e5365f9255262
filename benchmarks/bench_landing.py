"""Wall time and real-time factor of the landing scenarios (issue 8, item 12).

Run:  .venv/bin/python benchmarks/bench_landing.py [names...] [--profile] [--seed S]
Default: the five paper cases.  Each scenario is simulated once through
``scenarios.simulation.simulate`` (no artifacts written); the table gives the
simulated time, the wall time of the simulation and the real-time factor.
``--profile`` prints the 20 most expensive functions of the first scenario
(cProfile, internal time).  The machine is shared: run nothing else meanwhile,
and quote ``uptime``'s load average with the numbers.

Old against new commits side by side: ``benchmarks/compare_commits.py OLD_REV``.
"""
import argparse
import cProfile
import os
import pstats
import sys
import time

import numpy as np

from neuroadapt.scenarios import simulation
from neuroadapt.scenarios.loading import load_scenario

PAPER = ["landing-ssrc-nominal", "landing-ssrc-el-ail", "landing-msrc-nominal",
         "landing-msrc-el-ail", "landing-msrc-ail-ail"]


def bench(name: str, seed: int) -> dict:
    sc = load_scenario(name, [f"seed={seed}"])
    t0, c0 = time.perf_counter(), time.process_time()
    data = simulation.simulate(sc)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return {"name": name, "status": data.status, "sim_s": data.sim_time_s, "wall_s": wall,
            "rtf": data.sim_time_s / wall if wall > 0 else float("nan"),
            "cpu_s": cpu, "rtf_cpu": data.sim_time_s / cpu if cpu > 0 else float("nan")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("names", nargs="*", default=PAPER)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--profile", action="store_true")
    a = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} (2 cores)")
    if a.profile:
        prof = cProfile.Profile()
        prof.enable()
        r = bench(a.names[0], a.seed)
        prof.disable()
        print(r)
        pstats.Stats(prof).sort_stats("tottime").print_stats(20)
        return
    print(f"{'scenario':28s} {'status':9s} {'sim [s]':>8s} {'wall [s]':>9s} {'RTF':>6s} "
          f"{'CPU [s]':>8s} {'RTF(CPU)':>8s}")
    for n in a.names:
        r = bench(n, a.seed)
        print(f"{r['name']:28s} {r['status']:9s} {r['sim_s']:8.1f} {r['wall_s']:9.2f} {r['rtf']:6.1f} "
              f"{r['cpu_s']:8.2f} {r['rtf_cpu']:8.1f}", flush=True)
    print(f"load average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
