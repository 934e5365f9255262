"""Two ``snapshot_metrics.py`` files side by side: per scenario, identical or the number of
metrics that differ and the worst relative difference; a metric above ``--tol`` (default
1e-9 relative, issue 20 section 5) is listed.  Keys only the new side has (metrics added
since) are counted apart; keys the new side lost are named.

    .venv/bin/python benchmarks/compare_snapshots.py OLD.json NEW.json [--tol 1e-9]
"""
import argparse
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_commits import _flat  # noqa: E402


def rel(x, y) -> float:
    """Largest relative difference of two metric values (lists elementwise; inf if unlike)."""
    if isinstance(x, list) and isinstance(y, list) and len(x) == len(y):
        return max([rel(p, q) for p, q in zip(x, y)] or [0.0])
    if isinstance(x, (int, float)) and isinstance(y, (int, float)) and not isinstance(x, bool):
        if x == y or (isinstance(x, float) and isinstance(y, float)
                      and math.isnan(x) and math.isnan(y)):
            return 0.0
        return abs(x - y) / max(abs(x), abs(y), 1e-300)
    return 0.0 if x == y else math.inf


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--tol", type=float, default=1e-9)
    a = ap.parse_args()
    old, new = json.loads(Path(a.old).read_text()), json.loads(Path(a.new).read_text())
    for name in sorted(set(old) & set(new)):
        fa, fb = _flat(old[name]["metrics"]), _flat(new[name]["metrics"])
        worst = {k: rel(fa[k], fb[k]) for k in sorted(fa) if k in fb}
        added, gone = sorted(set(fb) - set(fa)), sorted(set(fa) - set(fb))
        n_diff = sum(1 for v in worst.values() if v > 0)
        big = [k for k, v in worst.items() if v > a.tol]
        line = "identical" if n_diff == 0 else (f"{n_diff} differ, worst rel "
                                               f"{max(worst.values()):.1e}")
        line += f" **ABOVE {a.tol:g}**" if big else ""
        line += f"  [{len(added)} new keys]" if added else ""
        line += f"  GONE {gone}" if gone else ""
        print(f"{name}: {line}")
        for k in big[:12]:
            print(f"    {k}: {fa.get(k)!r} -> {fb.get(k)!r}")


if __name__ == "__main__":
    main()
