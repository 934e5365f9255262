"""Command line: ``neuroadapt list | run NAME | diagram NAME``."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from neuroadapt.scenarios import runner


def _cmd_list(args) -> int:
    rows = runner.list_scenarios()
    w = max(len(r[0]) for r in rows) if rows else 10
    wf = max(len(r[1]) for r in rows) if rows else 10
    print(f"{'scenario':<{w}}  {'diagram':<{wf}}  description")
    for name, fam, desc in rows:
        print(f"{name:<{w}}  {fam:<{wf}}  {desc}")
    return 0


def _cmd_run(args) -> int:
    out = Path(args.out) if args.out else Path("out") / args.name
    result = runner.run(args.name, args.set or [], out, progress=not args.quiet)
    m = result.metrics
    if result.data.extras.get("console"):
        print(result.data.extras["console"])
    if not args.quiet:
        print(json.dumps(m, indent=2))
    print(f"{args.name}: {m['status']}" + (f" ({m['reason']})" if m.get("reason") else "")
          + f"; {m['sim_time_s']} s simulated in {m['wall_time_s']} s "
          f"(real-time factor {m['real_time_factor']})")
    print(f"report: {out / 'report.md'}")
    print(f"plots, metrics.json, timeseries.npz, diagram: {out}/")
    return 0 if m["status"] == "ok" else 3


def _cmd_diagram(args) -> int:
    scenario = runner.load_scenario(args.name, args.set or [])
    cl = scenario.family.build(scenario.config)
    out = Path(args.out) if args.out else Path("out") / args.name
    files = runner.write_diagram(cl.diagram, out, max_depth=args.depth)
    for f in files:
        print(f)
    if len(files) == 1:
        print("note: graphviz 'dot' not found; wrote the .dot file only", file=sys.stderr)
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="neuroadapt", description=__doc__)
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("list", help="list the scenarios").set_defaults(func=_cmd_list)
    r = sub.add_parser("run", help="run a scenario and write its artifacts")
    r.add_argument("name", help="scenario name (see 'list') or path to a YAML file")
    r.add_argument("--out", help="output folder (default out/NAME)")
    r.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key, e.g. duration_s=60 or config.nn1.n_max=10")
    r.add_argument("--quiet", action="store_true", help="no progress, no metrics dump")
    r.set_defaults(func=_cmd_run)
    d = sub.add_parser("diagram", help="write the block diagram (.dot, and .svg with graphviz)")
    d.add_argument("name")
    d.add_argument("--out")
    d.add_argument("--depth", type=int, default=1, help="nesting depth to draw (default 1)")
    d.add_argument("--set", action="append", metavar="KEY=VALUE")
    d.set_defaults(func=_cmd_diagram)
    args = ap.parse_args(argv)
    try:
        return args.func(args)
    except runner.ScenarioError as exc:
        print(f"neuroadapt: error: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"neuroadapt: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
