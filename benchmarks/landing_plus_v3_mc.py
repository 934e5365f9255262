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
from collections import defaultdict
from pathlib import Path

from neuroadapt.campaigns import expand as ex
from neuroadapt.campaigns.gallery.verdict import wilson
from neuroadapt.campaigns.spec import load_campaign
from neuroadapt.scenarios.families import landing as fam
from neuroadapt.scenarios.loading import load_scenario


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
        print(f"| {k} | {ka}/{na} ({_pct(ka / na if na else None)}) | [{_pct(la)}, {_pct(ha)}] | "
              f"{kf}/{nf} ({_pct(kf / nf if nf else None)}) | [{_pct(lf)}, {_pct(hf)}] | "
              f"{ki}/{ni} |")


def _pct(v) -> str:
    return "-" if v is None else f"{v:.0%}"


if __name__ == "__main__":
    main()
