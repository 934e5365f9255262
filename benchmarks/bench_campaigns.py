"""Campaign throughput (samples per minute) with 1 and 2 workers, and the overhead per sample.

Run:  .venv/bin/python benchmarks/bench_campaigns.py [--campaign NAME] [--samples N]
      [--engines inprocess,pool1,pool2,dask2]

Runs the first N samples of a shipped campaign (default: manipulator-robustness,
24 samples = 8 draws x 3 controllers) once per engine, back to back, into
temporary folders, and prints for each:

- wall: the campaign's elapsed time (pool or cluster start-up included; the
  up-front loading of every sample's scenario excluded);
- samples/min = 60 N / wall, and the speed-up over the first engine;
- overhead per sample, two ways: *in the worker* = mean(sample time - simulation
  time) (loading the scenario, building the diagram, metrics, the resolved YAML);
  *total* = (workers x wall - sum of simulation times) / N (everything that is not
  integration, start-up and idle workers included).

- CPU/sample: the worker's CPU time per sample, and CPU share = CPU time / wall
  time of a sample (1.0: the worker had a core to itself; 0.5: it got half a core,
  i.e. the machine was shared); CPU-bound samples/min = 60 x workers / CPU per
  sample: the throughput if every worker had a core to itself (an estimate, not a
  measurement of wall time).

The machine is shared: measure the engines back to back and read the numbers as
noisy; the CPU share says how much of a core each worker actually got.  It also checks that every engine gave the same table (timings excluded).
"""
import argparse
import sys
import tempfile
import time
from pathlib import Path

from neuroadapt.campaigns import results
from neuroadapt.campaigns.cli import run_campaign

ENGINES = {"inprocess": dict(workers=1), "pool1": dict(workers=1, pool=True),
           "pool2": dict(workers=2), "dask2": dict(workers=2, scheduler="local")}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--campaign", default="manipulator-robustness")
    ap.add_argument("--samples", type=int, default=24)
    ap.add_argument("--engines", default="inprocess,pool2")
    args = ap.parse_args(argv)
    rows, tables = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.engines.split(","):
            kw = dict(ENGINES[name])
            t0 = time.perf_counter()
            run = run_campaign(args.campaign, Path(tmp) / name, samples=args.samples, quiet=True, **kw)
            total = time.perf_counter() - t0
            wall = run.info["elapsed_s"]
            sims = [r["wall_time_s"] for r in run.table if r["wall_time_s"] is not None]
            samp = [r["sample_time_s"] for r in run.table if r["sample_time_s"] is not None]
            cpu = [r["cpu_time_s"] for r in run.table if r["cpu_time_s"] is not None]
            n = len(run.table)
            in_worker = (sum(samp) - sum(sims)) / n
            overall = (kw["workers"] * wall - sum(sims)) / n
            rows.append((name, kw["workers"], n, wall, total, 60.0 * n / wall, sum(sims) / n, in_worker, overall,
                         sum(cpu) / n, sum(samp) / n))
            tables[name] = results.read_csv(run.out / "results.csv")
            print(f"  {name}: {n} samples in {wall:.1f} s", file=sys.stderr, flush=True)
    base = rows[0][5]
    print(f"campaign {args.campaign}, first {args.samples} samples")
    print(f"{'engine':10s} {'workers':>7s} {'samples':>7s} {'wall [s]':>8s} {'total [s]':>10s} "
          f"{'samples/min':>11s} {'speed-up':>8s} {'sim/sample [s]':>14s} {'overhead in worker [s]':>22s} "
          f"{'overhead total [s]':>18s} {'CPU/sample [s]':>14s} {'CPU share':>9s} {'CPU-bound samples/min':>21s}")
    for name, w, n, wall, total, spm, sim, ow, ot, cpu, samp in rows:
        print(f"{name:10s} {w:7d} {n:7d} {wall:8.1f} {total:10.1f} {spm:11.1f} {spm / base:8.2f} {sim:14.3f} "
              f"{ow:22.3f} {ot:18.3f} {cpu:14.3f} {cpu / samp:9.2f} {60.0 * w / cpu:21.1f}")
    names = list(tables)
    same = all(tables[k] == tables[names[0]] for k in names)
    print(f"identical tables (timings excluded) across {', '.join(names)}: {same}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
