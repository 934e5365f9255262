"""Two commits side by side in one run: CPU time of each scenario, old against new.

    .venv/bin/python benchmarks/compare_commits.py OLD_REV [--new NEW_REV] [--repeat 3] [NAME ...]

OLD_REV (and NEW_REV, default: this working tree) are checked out with
``git worktree`` into a temporary folder.  Each is imported through a small shim
package so that ``neuroadapt.<folder>`` resolves to that checkout's folders,
whatever its packaging.  The scenarios run alternately (old, new, old, new, ...) in
fresh subprocesses, so a change of machine load hits both sides alike; the table
shows, for each side, the best wall time of the simulation itself (the runner's
``wall_time_s``) and the best CPU time of the whole run (loading, imports of the
family, build, simulation, metrics; no artifacts), with the ratios new / old, and
whether the two sides' metrics are identical (timing keys aside); the metrics that
differ are listed under the table.  ``--repeat 1`` is the metrics check alone.
"""
import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_ONE = r'''
import json, sys, time
from neuroadapt.scenarios import runner
name = sys.argv[1]
t0 = time.process_time()
try:
    r = runner.run(name, [], None, progress=None, with_analysis=False)
except TypeError:                       # the runner before the spine's second pass
    r = runner.run(name, [], None, progress=False)
m = {k: v for k, v in r.metrics.items() if k not in ("wall_time_s", "real_time_factor")}
print(json.dumps({"cpu_s": time.process_time() - t0, "status": r.metrics["status"],
                  "sim_wall_s": r.metrics["wall_time_s"], "sim_time_s": r.metrics["sim_time_s"],
                  "metrics": m}))
'''


def _flat(d, prefix=""):
    out = {}
    for k, v in d.items():
        key = f"{prefix}.{k}" if prefix else str(k)
        if isinstance(v, dict):
            out.update(_flat(v, key))
        else:
            out[key] = v
    return out


def metric_differences(old: dict, new: dict) -> list[str]:
    """``key: old -> new`` for every flattened metric that differs (or is on one side only)."""
    a, b = _flat(old), _flat(new)
    return [f"{k}: {a.get(k, '<absent>')!r} -> {b.get(k, '<absent>')!r}"
            for k in sorted(set(a) | set(b)) if a.get(k, "<absent>") != b.get(k, "<absent>")]


def _shim(tree: Path, where: Path) -> Path:
    """A folder whose ``neuroadapt`` package maps onto the checkout ``tree``."""
    pkg = where / "neuroadapt"
    pkg.mkdir(parents=True)
    paths = [str(tree / "neuroadapt"), str(tree)] if (tree / "neuroadapt").is_dir() else [str(tree)]
    (pkg / "__init__.py").write_text(
        f'__version__ = "bench"\n__path__[:] = {paths!r}\n')
    return where


def _checkout(rev: str, where: Path) -> Path:
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(where), rev],
                   check=True)
    return where


def _run(shim: Path, name: str, cwd: Path) -> dict:
    env = {"PYTHONPATH": str(shim), "MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"}
    p = subprocess.run([sys.executable, "-c", _ONE, name], capture_output=True, text=True,
                       env=env, cwd=str(cwd), timeout=3600)
    if p.returncode != 0:
        raise RuntimeError(f"{name}: {p.stderr.strip().splitlines()[-1] if p.stderr else p.returncode}")
    return json.loads(p.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old", help="the old revision (a commit, tag or branch)")
    ap.add_argument("--new", default=None, help="the new revision (default: this working tree)")
    ap.add_argument("--repeat", type=int, default=3, help="runs per side and scenario (best is kept)")
    ap.add_argument("names", nargs="*", help="scenarios (default: those both sides have)")
    a = ap.parse_intermixed_args()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        trees = {"old": _checkout(a.old, tmp / "old")}
        trees["new"] = _checkout(a.new, tmp / "new") if a.new else ROOT
        shims = {k: _shim(t, tmp / f"shim_{k}") for k, t in trees.items()}
        try:
            names = a.names or sorted({p.stem for p in (trees["old"] / "scenarios").glob("*.yaml")}
                                      & {p.stem for p in (trees["new"] / "scenarios").glob("*.yaml")})
            print("| scenario | simulation old [s] | simulation new [s] | new / old "
                  "| whole run CPU old [s] | new [s] | new / old | metrics |")
            print("|---|---|---|---|---|---|---|---|")
            differing = {}
            for name in names:
                best = {(side, k): float("inf") for side in ("old", "new")
                        for k in ("cpu_s", "sim_wall_s")}
                metrics = {}
                for _ in range(a.repeat):
                    for side in ("old", "new"):
                        r = _run(shims[side], name, tmp)
                        metrics[side] = r["metrics"]
                        for k in ("cpu_s", "sim_wall_s"):
                            best[side, k] = min(best[side, k], r[k])
                diff = metric_differences(metrics["old"], metrics["new"])
                if diff:
                    differing[name] = diff
                so, sn = best["old", "sim_wall_s"], best["new", "sim_wall_s"]
                co, cn = best["old", "cpu_s"], best["new", "cpu_s"]
                print(f"| {name} | {so:.3f} | {sn:.3f} | {sn / so:.2f} | {co:.3f} | {cn:.3f} | "
                      f"{cn / co:.2f} | {f'{len(diff)} differ' if diff else 'identical'} |",
                      flush=True)
            for name, diff in differing.items():
                print(f"\n{name}: metrics that differ (old -> new)")
                for line in diff:
                    print(f"  {line}")
        finally:
            for side in ("old", "new"):
                if trees[side] != ROOT:
                    subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                                    str(trees[side])], check=False)


if __name__ == "__main__":
    main()
