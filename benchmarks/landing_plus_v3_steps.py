"""Landing v3 (issue 21) tables from campaign journals: one row per (campaign, controller)
with the pill-box count, the misses by worst variable, the touchdown x (median, standard
deviation, [min, max]), the sink rate (median, max), the airspeed error at the flare trigger
(median [min, max]), the time on a throttle limit (median) and the largest bank.

    .venv/bin/python benchmarks/landing_plus_v3_steps.py CAMPAIGN[=OUTDIR] [...] [--by-seed]

CAMPAIGN is campaigns/NAME.yaml's NAME (or a path); OUTDIR its --out folder (default
results/campaigns/NAME when it holds a journal, else out/campaigns/NAME).  Reads OUTDIR/journal.jsonl, so a campaign stopped early is tabled as
far as it ran (the counts say how many samples each row has).  Prints markdown.
"""
import argparse
import json
import statistics
from collections import Counter, defaultdict
from pathlib import Path

from neuroadapt.campaigns import expand as ex
from neuroadapt.campaigns.spec import load_campaign


def load(name_out: str):
    name, _, out = name_out.partition("=")
    path = name if name.endswith(".yaml") else f"campaigns/{name}.yaml"
    stem = Path(path).stem
    if not out:
        committed = Path(f"results/campaigns/{stem}")
        out = committed if (committed / "journal.jsonl").exists() else f"out/campaigns/{stem}"
    out = Path(out)
    c = load_campaign(path)
    samples = {s.index: s for s in ex.expand(c)}
    rows = defaultdict(list)
    jpath = out / "journal.jsonl"
    if jpath.exists():
        for line in jpath.read_text().splitlines():
            r = json.loads(line)
            s = samples.get(r["index"])
            if s is None or s.key != r.get("key"):
                continue
            rows[s.controller].append((s, r))
    return stem, [k.name for k in ex.controllers(c)], rows, len(samples) // max(
        len(ex.controllers(c)), 1)


def _get(m, dotted):
    for k in dotted.split("."):
        if not isinstance(m, dict) or m.get(k) is None:
            return None
        m = m[k]
    return m


def row(recs):
    n = len(recs)
    ok = [r for _s, r in recs if r["status"] == "ok" and _get(r["metrics"], "pill_box.pass")]
    worst = Counter(((_get(r["metrics"], "pill_box.worst") or "no touchdown")
                     if r["status"] == "ok" else r["status"]) for _s, r in recs if r not in ok)
    val = {k: [v for _s, r in recs if (v := _get(r["metrics"], k)) is not None]
           for k in ("pill_box.x.value", "pill_box.sink_rate.value", "flare.trigger_V_error_mps",
                     "throttle.saturated_s", "envelope.phi_max_abs_deg")}
    xs, sk = val["pill_box.x.value"], val["pill_box.sink_rate.value"]
    dv, ts, ph = (val["flare.trigger_V_error_mps"], val["throttle.saturated_s"],
                  val["envelope.phi_max_abs_deg"])
    med = statistics.median

    def rng(v, f=".0f"):
        return f"{med(v):{f}} [{min(v):{f}}, {max(v):{f}}]" if v else "-"
    misses = ", ".join(f"{k} {v}" for k, v in worst.most_common()) or "-"
    xsd = f"{statistics.pstdev(xs):.0f}" if len(xs) > 1 else "-"
    return (f"{len(ok)}/{n} | {misses} | {rng(xs)} | {xsd} | "
            f"{(f'{med(sk):.2f} [{max(sk):.2f}]' if sk else '-')} | {rng(dv, '+.1f')} | "
            f"{(f'{med(ts):.0f}' if ts else '-')} | {(f'{max(ph):.0f}' if ph else '-')}")


HEAD = ("| campaign | controller | in the box | misses (worst) | x median [min, max] m | x std m | "
        "sink median [max] m/s | V_a - V_ref at the flare trigger, median [min, max] m/s | "
        "time on a throttle limit, median s | largest bank deg |\n"
        "|---|---|---|---|---|---|---|---|---|---|")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("campaigns", nargs="+")
    a = ap.parse_args()
    print(HEAD)
    for cn in a.campaigns:
        stem, names, rows, per = load(cn)
        for name in names:
            if rows.get(name):
                print(f"| {stem} | {name} | {row(rows[name])} |")


if __name__ == "__main__":
    main()
