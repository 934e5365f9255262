"""Pill-box counts of landing scenarios over turbulence seeds, for the ABNC+ design
steps of docs/landing.md (issue 16).  Each (scenario, seed) is one run through the
CLI's runner (no artifacts); a pool of ``--workers`` processes runs them.

    .venv/bin/python benchmarks/landing_plus_tune.py NAME [NAME ...] --seeds 100-119
        [--set KEY=VALUE ...] [--tag TEXT] [--workers 2] [--jsonl FILE] [--rows]
    .venv/bin/python benchmarks/landing_plus_tune.py --from-jsonl FILE   # the docs table

Prints per scenario: passes / runs, the worst variables (counts), touchdown x
(median, min, max), sink rate (median, max), the height error at the flare trigger
and the x of the trigger (median, min, max).  ``--jsonl`` appends one JSON line per
run (for the docs tables); ``--rows`` prints every run.

TUNING HONESTY (issue 16): the design was tuned on seeds 100-119 only; the reported
tables use seeds 0-19.
"""
import argparse
import json
import multiprocessing as mp
import os
import statistics
import sys
from collections import Counter


def seeds_arg(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out += list(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def one(job):
    name, seed, sets = job
    from neuroadapt.scenarios import runner
    try:
        res = runner.run(name, [f"seed={seed}", *sets], progress=None, with_analysis=False)
    except Exception as exc:                                  # noqa: BLE001 (a row, not a crash)
        return {"scenario": name, "seed": seed, "status": "error", "reason": str(exc)[:200]}
    m = res.metrics
    pb = m.get("pill_box", {})
    d = res.data
    rec = {"scenario": name, "seed": seed, "status": m["status"], "reason": m.get("reason"),
           "pass": bool(pb.get("pass")), "worst": pb.get("worst"),
           "cpu_s": m.get("wall_time_s")}
    for k in ("x", "y", "V_T", "sink_rate", "bank"):
        rec[k] = pb.get(k, {}).get("value")
    try:
        ft = d.column("path", "flare_time")
        h = d.column("state", "h")
        href = d.column("path", "h_ref")
        xs = d.column("path", "along_x")
        i = next((k for k in range(len(ft)) if ft[k] >= 0.0), None)
        if i is not None:
            # the sample before the trigger: height error to the glide path there
            rec["x_trigger"] = float(xs[i])
            rec["dh_before_trigger"] = float(h[max(i - 1, 0)] - href[max(i - 1, 0)])
    except KeyError:
        pass
    return rec


def summary(recs):
    n = len(recs)
    ok = sum(r.get("pass", False) for r in recs)
    worst = Counter(r.get("worst") or r["status"] for r in recs if not r.get("pass"))
    xs = [r["x"] for r in recs if r.get("x") is not None]
    sk = [r["sink_rate"] for r in recs if r.get("sink_rate") is not None]
    xt = [r["x_trigger"] for r in recs if r.get("x_trigger") is not None]

    def rng(v, f=".0f"):
        if not v:
            return "-"
        return f"{statistics.median(v):{f}} [{min(v):{f}}, {max(v):{f}}]"

    return (f"{ok}/{n} pass; fails {dict(worst)}; x {rng(xs)}; sink {rng(sk, '.2f')}; "
            f"x_trigger {rng(xt)}")


def table(path):
    """Markdown rows per (tag, scenario) of a --jsonl file: passes, worst variables of the
    failures, touchdown x median [min, max], sink median [max], seeds."""
    recs = [json.loads(ln) for ln in open(path) if ln.strip()]
    keys = []
    for r in recs:
        k = (r.get("tag", ""), r["scenario"])
        if k not in keys:
            keys.append(k)
    print("| tag | scenario | seeds | in the box | worst variable of the misses | x median [min, max] m "
          "| sink median [max] m/s |")
    print("|---|---|---|---|---|---|---|")
    for k in keys:
        rr = sorted((r for r in recs if (r.get("tag", ""), r["scenario"]) == k),
                    key=lambda r: r["seed"])
        seeds = sorted({r["seed"] for r in rr})
        ok = sum(bool(r.get("pass")) for r in rr)
        worst = Counter(r.get("worst") or r["status"] for r in rr if not r.get("pass"))
        xs = [r["x"] for r in rr if r.get("x") is not None]
        sk = [r["sink_rate"] for r in rr if r.get("sink_rate") is not None]
        srange = f"{seeds[0]}-{seeds[-1]}" if seeds == list(range(seeds[0], seeds[-1] + 1)) \
            else ",".join(map(str, seeds))
        w = ", ".join(f"{n} {c}" for n, c in worst.most_common()) or "-"
        xm = f"{statistics.median(xs):.0f} [{min(xs):.0f}, {max(xs):.0f}]" if xs else "-"
        sm = f"{statistics.median(sk):.2f} [{max(sk):.2f}]" if sk else "-"
        print(f"| {k[0]} | {k[1]} | {srange} | {ok}/{len(rr)} | {w} | {xm} | {sm} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("names", nargs="*")
    ap.add_argument("--from-jsonl", default="",
                    help="no runs: print the markdown table of the runs in this file")
    ap.add_argument("--seeds", type=seeds_arg, default=seeds_arg("100-104"))
    ap.add_argument("--set", dest="sets", action="append", default=[])
    ap.add_argument("--tag", default="")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--jsonl", default="")
    ap.add_argument("--rows", action="store_true")
    a = ap.parse_args()
    if a.from_jsonl:
        return table(a.from_jsonl)
    # seed-major: an interrupted sweep has every scenario at the same seeds
    jobs = [(n, s, a.sets) for s in a.seeds for n in a.names]
    print(f"# {a.tag} load {os.getloadavg()[0]:.1f} sets {a.sets}", flush=True)
    ctx = mp.get_context("fork")
    recs = []
    with ctx.Pool(a.workers) as pool:
        # each run is written as it finishes, so that an interrupted sweep keeps its rows
        for r in pool.imap_unordered(one, jobs, chunksize=1):
            r["tag"], r["sets"] = a.tag, a.sets
            recs.append(r)
            if a.jsonl:
                with open(a.jsonl, "a") as f:
                    f.write(json.dumps(r) + "\n")
    recs.sort(key=lambda r: (a.names.index(r["scenario"]), r["seed"]))
    for n in a.names:
        rr = [r for r in recs if r["scenario"] == n]
        if a.rows:
            for r in rr:
                print(f"  {n} s{r['seed']}: {r['status']} pass={r.get('pass')} "
                      f"worst={r.get('worst')} x={r.get('x')} sink={r.get('sink_rate')} "
                      f"VT={r.get('V_T')} y={r.get('y')} xtrig={r.get('x_trigger')} "
                      f"dh={r.get('dh_before_trigger')}", flush=True)
        print(f"{a.tag} | {n} | {summary(rr)}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
