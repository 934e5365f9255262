"""neuroadapt: run the scenarios of the neural-network adaptive controllers.

  neuroadapt list                        every scenario, one line each
  neuroadapt show NAME [--set K=V ...]   the resolved scenario (base files, overrides) as YAML
  neuroadapt run NAME [--out DIR] [--set K=V ...]
                                         simulate and write the artifacts (out/NAME by default)
  neuroadapt diagram NAME [--depth N]    the block diagram (.dot, and .svg with graphviz)
  neuroadapt campaign NAME [--workers N] sweeps and Monte Carlo over a scenario (docs/campaigns.md)

Exit codes: 0 ok, 2 bad input (scenario, key, value, output folder), 3 the run
diverged, 130 interrupted.
"""
import argparse
import json
import os
import sys
import time
import warnings
from pathlib import Path

import neuroadapt
from neuroadapt.scenarios import artifacts, runner, simulation
from neuroadapt.scenarios.loading import ScenarioError, list_scenarios, load_scenario


def _default_out(name: str) -> Path:
    return Path("out") / Path(name).stem if name.endswith((".yaml", ".yml")) else Path("out") / name


def _cmd_list(args) -> int:
    rows = list_scenarios()
    w = max((len(r[0]) for r in rows), default=10)
    wf = max((len(r[1]) for r in rows), default=10)
    print(f"{'scenario':<{w}}  {'diagram':<{wf}}  description")
    for name, fam, desc in rows:
        print(f"{name:<{w}}  {fam:<{wf}}  {desc}")
    return 0


def _cmd_show(args) -> int:
    print(load_scenario(args.name, args.set or []).to_yaml(), end="")
    return 0


class _Progress:
    """One stderr line every few seconds: simulated time, share done, wall time, ETA."""

    def __init__(self, name: str, every_s: float = 2.0):
        self.name, self.every_s, self.last = name, every_s, time.perf_counter()

    def __call__(self, t: float, T: float, wall: float) -> None:
        now = time.perf_counter()
        if now - self.last < self.every_s:
            return
        self.last = now
        eta = wall * (T - t) / t if t > 0 else float("nan")
        print(f"  {self.name}: t = {t:7.1f} / {T:g} s ({100 * t / T:3.0f} %), {wall:5.1f} s wall, "
              f"about {eta:4.0f} s left", file=sys.stderr, flush=True)


def _cmd_run(args) -> int:
    out = Path(args.out) if args.out else _default_out(args.name)
    progress = None if args.quiet else _Progress(Path(args.name).stem)
    def show(message, *args, **kwargs):     # at once, before the run's output
        print(f"neuroadapt: warning: {message}", file=sys.stderr, flush=True)

    with warnings.catch_warnings():
        warnings.simplefilter("always")
        warnings.showwarning = show
        result = runner.run(args.name, args.set or [], out, progress=progress)
    m = result.metrics
    if result.analysis:
        print(result.analysis)
    if not args.quiet:
        print(json.dumps(m, indent=2))
    print(f"{result.scenario.name}: {m['status']}" + (f" ({m['reason']})" if m.get("reason") else "")
          + f"; {m['sim_time_s']} s simulated in {m['wall_time_s']} s "
          f"(real-time factor {m['real_time_factor']})")
    print(f"report: {out / 'report.md'}")
    print(f"plots, metrics.json, timeseries.npz, scenario.yaml, diagram: {out}/")
    return {"ok": 0, "diverged": 3, "interrupted": 130}[m["status"]]


def _cmd_diagram(args) -> int:
    if args.depth < 0:
        raise ScenarioError(f"--depth: must be >= 0 (got {args.depth})")
    scenario = load_scenario(args.name, args.set or [])
    out = artifacts.prepare_out_dir(Path(args.out) if args.out else _default_out(args.name))
    closed_loop = simulation.build(scenario)
    files = artifacts.write_diagram(closed_loop, out, max_depth=args.depth)
    for f in files:
        print(f)
    if len(files) == 1:
        print("note: graphviz 'dot' not found; wrote the .dot file only", file=sys.stderr)
    return 0


def _overrides(p) -> None:
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key (repeatable), e.g. duration_s=60, "
                        "config.failures[0].time_s=200, config.controller.nn1.n_max=10")


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="neuroadapt", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"neuroadapt {neuroadapt.__version__}")
    sub = ap.add_subparsers(dest="cmd", required=True, metavar="COMMAND")
    sub.add_parser("list", help="list the scenarios").set_defaults(func=_cmd_list)
    s = sub.add_parser("show", help="print the resolved scenario as YAML")
    s.add_argument("name", help="scenario name (see 'list') or path to a YAML file")
    _overrides(s)
    s.set_defaults(func=_cmd_show)
    r = sub.add_parser("run", help="run a scenario and write its artifacts")
    r.add_argument("name", help="scenario name (see 'list') or path to a YAML file")
    r.add_argument("--out", metavar="DIR", help="output folder (default out/NAME); checked before the run")
    _overrides(r)
    r.add_argument("--quiet", action="store_true", help="no progress lines, no metrics dump")
    r.set_defaults(func=_cmd_run)
    d = sub.add_parser("diagram", help="write the block diagram (.dot, and .svg with graphviz)")
    d.add_argument("name", help="scenario name (see 'list') or path to a YAML file")
    d.add_argument("--out", metavar="DIR", help="output folder (default out/NAME)")
    d.add_argument("--depth", type=int, default=1, metavar="N",
                   help="how many levels of nested diagrams to draw (default 1)")
    _overrides(d)
    d.set_defaults(func=_cmd_diagram)
    try:                                   # campaigns sit on top of the scenarios
        from neuroadapt.campaigns.cli import add_parser as add_campaign
    except ImportError:
        add_campaign = None
    if add_campaign is not None:
        add_campaign(sub)
    return ap


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.func(args)
    except (ScenarioError, artifacts.OutputError) as exc:
        print(f"neuroadapt: error: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"neuroadapt: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # the reader of our output went away (``| head -1``): stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except KeyboardInterrupt:
        print("neuroadapt: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
