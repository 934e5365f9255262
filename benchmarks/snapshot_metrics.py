"""Every scenario's metrics in one JSON file, for comparing two revisions (issue 20, section 5).

    .venv/bin/python benchmarks/snapshot_metrics.py OUT.json [--workers 2] [NAME ...]

Each scenario runs once through ``runner.run`` (no artifacts), in a process pool; the file
maps each name to its metrics (timing keys removed), its CPU time and its simulation wall
time.  To snapshot another revision, check it out (``git worktree add``) and put a package
folder ``neuroadapt`` whose ``__path__`` points at the checkout first on PYTHONPATH, as
``compare_commits.py`` does.  ``compare_snapshots.py`` compares two files.
"""
import argparse
import json
import time
from multiprocessing import Pool
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def one(name: str):
    from neuroadapt.scenarios import runner
    t0 = time.process_time()
    r = runner.run(name, [], None, progress=None, with_analysis=False)
    m = {k: v for k, v in r.metrics.items() if k not in ("wall_time_s", "real_time_factor")}
    return name, {"cpu_s": time.process_time() - t0, "sim_wall_s": r.metrics.get("wall_time_s"),
                  "metrics": m}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("names", nargs="*")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_intermixed_args()
    names = a.names or sorted(p.stem for p in (ROOT / "scenarios").glob("*.yaml"))
    out = {}
    with Pool(a.workers) as pool:
        for name, d in pool.imap_unordered(one, names):
            out[name] = d
            print(name, round(d["cpu_s"], 1), flush=True)
    Path(a.out).write_text(json.dumps(out, indent=1, sort_keys=True, default=str))


if __name__ == "__main__":
    main()
