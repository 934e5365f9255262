"""Start-up cost of a CLI run: numba's cold and warm cache, and the uncompiled path.

    .venv/bin/python benchmarks/bench_startup.py [--old REV] [--repeat 3] [NAME ...]

For each scenario (default: short-period, landing-ssrc-nominal, helicopter-ppc) the
command ``neuroadapt run NAME --set duration_s=2 --out TMP`` runs in fresh
processes, alternately:

* ``warm``: numba's cache already filled (the usual case after the first run);
* ``cold``: an empty cache (``NUMBA_CACHE_DIR`` pointing at a new folder), so every
  compiled law is compiled: the one-off cost after an install or an edit;
* ``plain``: ``NEUROADAPT_NO_NUMBA=1``, the same functions uncompiled (no numba import);
* ``old``: the revision ``--old`` (checked out with ``git worktree``), when given.

A 2 s run is mostly start-up: imports, loading and building the scenario, the
artifacts.  The table gives the best wall time of each, and warm - old.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ["short-period", "landing-ssrc-nominal", "helicopter-ppc"]


def _shim(tree: Path, where: Path) -> Path:
    pkg = where / "neuroadapt"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text(
        f'__version__ = "bench"\n__path__[:] = {[str(tree / "neuroadapt"), str(tree)]!r}\n')
    return where


def _time(cmd, env, cwd) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, env=env, cwd=cwd, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("names", nargs="*", default=DEFAULT)
    ap.add_argument("--old", default=None, help="a revision to compare against")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    base_env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "NEUROADAPT_"))}
    base_env["MPLBACKEND"] = "Agg"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        warm_cache = tmp / "warm-cache"
        sides = {"warm": dict(base_env, NUMBA_CACHE_DIR=str(warm_cache)),
                 "plain": dict(base_env, NEUROADAPT_NO_NUMBA="1")}
        if a.old:
            old = tmp / "old"
            subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q",
                            str(old), a.old], check=True)
            sides["old"] = dict(base_env, PYTHONPATH=str(_shim(old, tmp / "shim")))
        try:
            print("| scenario | old [s] | warm cache [s] | cold cache [s] | uncompiled [s] "
                  "| warm - old [s] |")
            print("|---|---|---|---|---|---|")
            for name in a.names:
                cmd = [sys.executable, "-m", "neuroadapt.cli", "run", name, "--set",
                       "duration_s=2", "--out", str(tmp / "out"), "--quiet"]
                _time(cmd, sides["warm"], tmp)            # fills the warm cache
                best = {k: float("inf") for k in ("old", "warm", "cold", "plain")}
                for i in range(a.repeat):
                    cold = dict(base_env, NUMBA_CACHE_DIR=str(tmp / f"cold-{name}-{i}"))
                    for side, env in list(sides.items()) + [("cold", cold)]:
                        best[side] = min(best[side], _time(cmd, env, tmp))
                old = best["old"] if a.old else float("nan")
                print(f"| {name} | {old:.2f} | {best['warm']:.2f} | {best['cold']:.2f} | "
                      f"{best['plain']:.2f} | {best['warm'] - old:+.2f} |", flush=True)
        finally:
            if a.old:
                subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                                str(tmp / "old")], check=False)


if __name__ == "__main__":
    main()
