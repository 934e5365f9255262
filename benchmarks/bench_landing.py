"""Wall time and real-time factor of the landing scenarios (issue 8, item 12).

Run:  .venv/bin/python benchmarks/bench_landing.py [names...] [--profile] [--seed S]
Default: the five paper cases.  Each scenario is simulated once through
``scenarios.simulation.simulate`` (no artifacts written); the table gives the
simulated time, the wall time of the simulation and the real-time factor.
``--profile`` prints the 20 most expensive functions of the first scenario
(cProfile, internal time).  The machine is shared: run nothing else meanwhile,
and quote ``uptime``'s load average with the numbers.

``--against-reference`` measures the F-16 plant's speed-only changes on a busy
machine: two simulators of each scenario live in one process, one built with the
reference plant and model that tests/plants/test_f16_speed.py keeps (the code before
the speed work), one with the current code; they advance alternately in 0.5 s
chunks, so a change of load hits both alike, and the table gives the thread CPU
time of each side, the ratio and whether the logged trajectories are identical.
"""
import argparse
import cProfile
import hashlib
import os
import pstats
import sys
import time
from pathlib import Path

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


def against_reference(name: str, seed: int, chunk_s: float = 0.5) -> dict:
    """Thread CPU of the reference plant/model and of the current code, interleaved."""
    from pydrake.systems.analysis import ApplySimulatorConfig, Simulator

    import neuroadapt.diagrams.landing as dl
    from neuroadapt.plants.f16 import model as m
    from neuroadapt.plants.f16 import plant as pl
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "plants"))
    import test_f16_speed as ref
    sides = {"reference": (ref.reference_evaluate, ref.ReferencePlant),
             "current": (m.evaluate, pl.F16Plant)}
    runs = {}
    try:
        for side, (evaluate, plant_cls) in sides.items():
            m.evaluate, dl.F16Plant = evaluate, plant_cls
            sc = load_scenario(name, [f"seed={seed}"])
            cl = simulation.build(sc)
            sim = Simulator(cl.diagram)
            ApplySimulatorConfig(sc.spec.integrator, sim)
            ctx = sim.get_mutable_context()
            if cl.set_initial_conditions is not None:
                cl.set_initial_conditions(ctx)
            sim.Initialize()
            runs[side] = (sim, cl, ctx)
        cpu = dict.fromkeys(sides, 0.0)
        t, k, T = 0.0, 0, sc.spec.duration_s
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            while t < T - 1e-9:
                t = min(T, t + chunk_s)
                for side in (list(sides) if k % 2 == 0 else list(sides)[::-1]):
                    m.evaluate = sides[side][0]        # the NDI's model copy calls it
                    c0 = time.thread_time()
                    runs[side][0].AdvanceTo(t)
                    cpu[side] += time.thread_time() - c0
                k += 1
                sim, cl, ctx = runs["current"]
                x = ctx.get_continuous_state_vector().CopyToVector()
                if not np.all(np.isfinite(x)) or cl.monitor(ctx) or cl.stop_reason(ctx):
                    break
    finally:
        m.evaluate, dl.F16Plant = sides["current"]
    digest = {}
    for side, (sim, cl, ctx) in runs.items():
        h = hashlib.sha256(ctx.get_continuous_state_vector().CopyToVector().tobytes())
        for _key, lg in sorted(cl.loggers.items()):
            h.update(np.asarray(lg.FindLog(ctx).data()).tobytes())
        digest[side] = h.hexdigest()
    ts = runs["current"][2].get_time()
    return {"name": name, "sim_s": ts, "ref_cpu_s": cpu["reference"], "cpu_s": cpu["current"],
            "identical": digest["reference"] == digest["current"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("names", nargs="*", default=PAPER)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--against-reference", action="store_true",
                    help="interleave the reference plant/model and the current code")
    a = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} (2 cores)")
    if a.against_reference:
        print(f"{'scenario':28s} {'sim [s]':>8s} {'CPU ref [s]':>11s} {'CPU [s]':>8s} "
              f"{'RTF ref':>7s} {'RTF':>6s} {'new/ref':>7s} identical")
        for n in a.names:
            r = against_reference(n, a.seed)
            print(f"{r['name']:28s} {r['sim_s']:8.1f} {r['ref_cpu_s']:11.2f} {r['cpu_s']:8.2f} "
                  f"{r['sim_s'] / r['ref_cpu_s']:7.1f} {r['sim_s'] / r['cpu_s']:6.1f} "
                  f"{r['cpu_s'] / r['ref_cpu_s']:7.3f} {r['identical']}", flush=True)
        print(f"load average {os.getloadavg()[0]:.2f}")
        return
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
