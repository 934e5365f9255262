"""Regenerate the ablation charts of docs/ablations.md from the campaigns' results.

    .venv/bin/python benchmarks/ablation_charts.py [--results DIR] [--out docs/ablations] [NAME ...]

For each ``campaigns/NAME.yaml`` (default: every ``*-ablation.yaml``) it reads the campaign's
output folder ``DIR/NAME`` (or ``DIR/NAME`` without the ``-ablation`` suffix; default DIR
``/tmp/abl``, the folders of ``neuroadapt campaign NAME --out DIR/NAME``) through
``campaigns.cli.run_campaign(..., resume=True)``, as the gallery does: the table comes back
from the journal, and a sample that is missing from it runs now (one worker).  It draws
``docs/ablations/NAME.png`` with the gallery's own ``figures.ablation_chart`` (so the docs and
the gallery show the same picture), for the landing also one chart per wind condition
(``NAME_w20_kt_LEVEL.png``), and prints, per controller and metric, the numbers of
``figures.ablation_stats`` (n ok / n, mean, std, min, max) and the success count as Markdown.
"""
import argparse
import sys
from pathlib import Path

from neuroadapt.campaigns.cli import run_campaign
from neuroadapt.campaigns.gallery import figures
from neuroadapt.campaigns.results import numeric
from neuroadapt.campaigns.spec import CAMPAIGN_DIR, load_campaign


# Campaigns whose variants are two different conditions: also one chart per level of this
# varied name (the pooled chart is the gallery's; the split shows each condition's own spread).
SPLIT = {"landing-ablation": "w20_kt"}


def results_dir(root: Path, name: str) -> Path:
    for cand in (root / name, root / name.removesuffix("-ablation")):
        if (cand / "journal.jsonl").exists():
            return cand
    return root / name


def g(v) -> str:
    return "-" if v is None else f"{v:.4g}"


def report(name: str, table: list[dict], metrics: list[str], varied: list[str]) -> str:
    lines = [f"### {name}", ""]
    ctrls = list(dict.fromkeys(r["controller"] for r in table))
    succ = {c: sum(bool(r.get("success")) for r in table if r["controller"] == c) for c in ctrls}
    lines += ["| metric | controller | ok / n | success | mean | std | min | max |",
              "|---|---|---|---|---|---|---|---|"]
    for m in metrics:
        for s in figures.ablation_stats(table, m):
            lines.append(f"| `{m}` | {s['controller']} | {s['n_ok']}/{s['n']} | {succ[s['controller']]} | "
                         f"{g(s['mean'])} | {g(s['std'])} | {g(s['min'])} | {g(s['max'])} |")
    # per draw (the controllers side by side: the paired comparison behind the means)
    for m in metrics[:3]:
        lines += ["", f"`{m}` per draw:", "",
                  "| draw | " + " | ".join(varied + ctrls) + " |", "|---" * (1 + len(varied) + len(ctrls)) + "|"]
        for d in dict.fromkeys(r["draw"] for r in table):
            rs = {r["controller"]: r for r in table if r["draw"] == d}
            first = next(iter(rs.values()))
            cells = [str(first.get(v)) for v in varied]
            cells += [g(numeric(rs[c].get(m))) if c in rs and rs[c].get("status") == "ok"
                      else (rs[c].get("status") if c in rs else "-") for c in ctrls]
            lines.append(f"| {d} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="*", help="campaign names (default: every *-ablation)")
    ap.add_argument("--results", type=Path, default=Path("/tmp/abl"))
    ap.add_argument("--out", type=Path, default=Path("docs/ablations"))
    args = ap.parse_args(argv)
    names = args.names or sorted(p.stem for p in CAMPAIGN_DIR.glob("*-ablation.yaml"))
    args.out.mkdir(parents=True, exist_ok=True)
    for name in names:
        spec = load_campaign(name).spec
        varied = [v.name or v.keys[0] for v in spec.vary]
        r = run_campaign(name, results_dir(args.results, name), workers=1, resume=True, quiet=True)
        path = figures.ablation_chart(name, r.table, list(spec.metrics), args.out / f"{name}.png",
                                      note=f"all {len(r.table)} samples")
        if name in SPLIT:
            key = SPLIT[name]
            for level in dict.fromkeys(row[key] for row in r.table):
                sub = [row for row in r.table if row[key] == level]
                p = figures.ablation_chart(f"{name}, {key} = {level}", sub, list(spec.metrics),
                                           args.out / f"{name}_{key}_{level}.png",
                                           note=f"the {len(sub)} samples with {key} = {level}")
                print(report(f"{name}, {key} = {level}", sub, list(spec.metrics), varied))
                print(f"chart: {p}\n", file=sys.stderr)
        print(report(name, r.table, list(spec.metrics), varied))
        print(f"chart: {path}\n", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
