"""Results table of the landing scenarios (docs/landing.md "Results"; issue 8).

Runs each scenario for each seed through the CLI's runner (metrics as in
``metrics.json``, no artifacts) and prints one markdown row per run: status, pill
box, worst variable, touchdown values and the surface maxima.

    .venv/bin/python benchmarks/landing_table.py [NAME ...] [--seeds 0 1 2]
        [--set KEY=VALUE ...] [--tag TEXT]

Default: every ``scenarios/landing-*.yaml``.  ``--set`` overrides are applied to
every run (robustness variants, e.g. ``--set config.failures.0.time_s=8``), and
``--tag`` labels them in the first column.  The runs are sequential (2 shared cores).
"""
import argparse
import os
import sys
from pathlib import Path

from neuroadapt.scenarios import runner

ROOT = Path(__file__).resolve().parents[1]
SURF = ("el_l", "el_r", "ail_l", "ail_r", "rdr")


def row(name: str, seed: int, sets, tag: str) -> str:
    res = runner.run(name, [f"seed={seed}", *sets], progress=None, with_analysis=False)
    m = res.metrics
    pb = m.get("pill_box", {})
    st = m["status"]
    if st != "ok":
        st = f"{st} at {m.get('sim_time_s', float('nan')):.0f} s"

    def v(k, fmt):
        x = pb.get(k, {}).get("value")
        return "—" if x is None else format(x, fmt)

    sm = m.get("surfaces_deg", {}).get("max_abs", {})
    surf = ", ".join(f"{sm.get(k, 0.0):.1f}" for k in SURF)
    ok = "**pass**" if pb.get("pass") else "fail"
    worst = pb.get("worst") or "—"
    label = f"{name}{(' ' + tag) if tag else ''}"
    return (f"| {label} | {seed} | {st} | {ok} | {worst} | {v('x', '.0f')} | {v('y', '.1f')} "
            f"| {v('V_T', '.1f')} | {v('sink_rate', '.2f')} | {v('bank', '.1f')} | {surf} "
            f"| {m.get('real_time_factor', float('nan')):.1f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("names", nargs="*")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--set", dest="sets", action="append", default=[])
    ap.add_argument("--tag", default="")
    a = ap.parse_args()
    names = a.names or sorted(p.stem for p in (ROOT / "scenarios").glob("landing-*.yaml"))
    print(f"load average {os.getloadavg()[0]:.2f} (2 cores); overrides {a.sets}", file=sys.stderr)
    print("| scenario | seed | status | pill box | worst | x | y | V_T | sink | bank "
          "| max abs surface (el_l, el_r, ail_l, ail_r, rdr) | RTF |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n in names:
        for s in a.seeds:
            print(row(n, s, a.sets, a.tag), flush=True)


if __name__ == "__main__":
    main()
