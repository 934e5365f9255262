"""Landing v3 Monte Carlo table (issue 21, section 3) from a campaign journal: per controller
the pill-box success rate with its 95 % Wilson interval, over all draws and over the draws
inside the static trim-feasible set (``scenarios/families/landing.trim_feasibility`` of each
draw's failures, the analysis's trim with the hardovers fixed); the infeasible draws are
counted apart and blamed on no controller.

    .venv/bin/python benchmarks/landing_plus_v3_mc.py [CAMPAIGN[=OUTDIR]]

(default landing-plus-monte-carlo = out/campaigns/landing-plus-monte-carlo).  Prints markdown.
"""
import argparse
import json
import math
from collections import defaultdict
from pathlib import Path

from neuroadapt.campaigns import expand as ex
from neuroadapt.campaigns.spec import load_campaign
from neuroadapt.scenarios.families import landing as fam
from neuroadapt.scenarios.loading import load_scenario


def wilson(k: int, n: int, z: float = 1.96) -> tuple:
    """95 % Wilson score interval of k successes in n trials."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("campaign", nargs="?", default="landing-plus-monte-carlo")
    a = ap.parse_args()
    name, _, out = a.campaign.partition("=")
    c = load_campaign(name)
    out = Path(out or f"out/campaigns/{Path(name).stem}")
    samples = {s.index: s for s in ex.expand(c)}
    feas_cache = {}
    res = defaultdict(lambda: {"all": [0, 0], "feasible": [0, 0], "infeasible": [0, 0]})
    for line in (out / "journal.jsonl").read_text().splitlines():
        r = json.loads(line)
        s = samples.get(r["index"])
        if s is None or s.key != r.get("key"):
            continue
        if s.draw not in feas_cache:
            cfg = load_scenario(s.scenario, s.overrides).config
            feas_cache[s.draw] = bool(fam.trim_feasibility(cfg)["feasible"])
        ok = r["status"] == "ok" and bool((r["metrics"].get("pill_box") or {}).get("pass"))
        for part in ("all", "feasible" if feas_cache[s.draw] else "infeasible"):
            res[s.controller][part][0] += ok
            res[s.controller][part][1] += 1
    print("| controller | all draws | 95 % interval | trim-feasible draws | 95 % interval | "
          "trim-infeasible draws (apart) |\n|---|---|---|---|---|---|")
    for k in (x.name for x in ex.controllers(c)):
        if k not in res:
            continue
        (ka, na), (kf, nf), (ki, ni) = (res[k][p] for p in ("all", "feasible", "infeasible"))
        la, ha = wilson(ka, na)
        lf, hf = wilson(kf, nf)
        print(f"| {k} | {ka}/{na} ({ka / na:.0%}) | [{la:.0%}, {ha:.0%}] | "
              f"{kf}/{nf} ({(kf / nf if nf else float('nan')):.0%}) | [{lf:.0%}, {hf:.0%}] | "
              f"{ki}/{ni} |")


if __name__ == "__main__":
    main()
