"""Heat maps of the landing-wind-envelope campaign from its journal (issue 16): pill-box
successes / runs per (W20, shear scale) cell, one panel per (controller, case), each cell
labelled with the count and the most frequent worst variable.  Works on a partial journal
(a campaign stopped early): cells without runs are blank.

    .venv/bin/python benchmarks/landing_plus_envelope.py JOURNAL OUT.png [--table]

The cell of each record comes from the campaign's own expansion (sample index -> draw ->
grid values), so the file must be the journal of campaigns/landing-wind-envelope.yaml.
"""
import argparse
import json
from collections import Counter, defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from neuroadapt.campaigns import expand as ex  # noqa: E402
from neuroadapt.campaigns.spec import load_campaign  # noqa: E402


def cells(journal):
    c = load_campaign("landing-wind-envelope")
    samples = {s.index: s for s in ex.expand(c)}
    out = defaultdict(list)
    for ln in open(journal):
        if not ln.strip():
            continue
        r = json.loads(ln)
        s = samples[int(r["index"])]
        if r.get("key") != s.key:
            continue                      # a record of another definition
        pb = (r.get("metrics") or {}).get("pill_box") or {}
        case = "nominal" if s.drawn["case"] == "[]" else "Fig. 6 failures"
        key = (s.controller, case, float(s.drawn["w20_kt"]), float(s.drawn["shear_scale"]))
        ok = r.get("status") == "ok" and bool(pb.get("pass"))
        out[key].append((ok, pb.get("worst") or r.get("status"), int(s.drawn["turbulence_seed"])))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("journal")
    ap.add_argument("png")
    ap.add_argument("--table", action="store_true")
    a = ap.parse_args()
    data = cells(a.journal)
    ctrls = ["abnc", "ndi", "abnc_plus"]
    cases = ["nominal", "Fig. 6 failures"]
    w20s = [0.0, 5.0, 10.0, 15.0, 20.0, 30.0, 45.0]
    shears = [0.0, 0.5, 1.0]
    fig, axes = plt.subplots(len(cases), len(ctrls), figsize=(13, 6), squeeze=False)
    for i, case in enumerate(cases):
        for j, ctl in enumerate(ctrls):
            ax = axes[i][j]
            M = np.full((len(shears), len(w20s)), np.nan)
            for (c, k, w, sh), runs in data.items():
                if c != ctl or k != case:
                    continue
                yi, xi = shears.index(sh), w20s.index(w)
                M[yi, xi] = sum(ok for ok, _w, _s in runs) / len(runs)
                worst = Counter(wv for ok, wv, _s in runs if not ok).most_common(1)
                lab = f"{sum(ok for ok, _w, _s in runs)}/{len(runs)}"
                if worst:
                    lab += f"\n{worst[0][0]}"
                ax.text(xi, yi, lab, ha="center", va="center", fontsize=7)
            ax.imshow(M, origin="lower", cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
            ax.set_xticks(range(len(w20s)), [f"{w:g}" for w in w20s])
            ax.set_yticks(range(len(shears)), [f"{s:g}" for s in shears])
            ax.set_xlabel("W20 [kt]")
            ax.set_ylabel("shear scale")
            ax.set_title(f"{ctl}, {case}", fontsize=9)
    n = sum(len(v) for v in data.values())
    fig.suptitle(f"landing-wind-envelope: pill-box successes / runs (label: worst variable of "
                 f"the misses); {n} of 1008 samples finished", fontsize=9)
    fig.tight_layout()
    fig.savefig(a.png, dpi=80)
    if a.table:
        print("| controller | case | W20 kt | shear scale | in the box | seeds | worst of the misses |")
        print("|---|---|---|---|---|---|---|")
        for key in sorted(data, key=lambda k: (ctrls.index(k[0]), cases.index(k[1]), k[3], k[2])):
            runs = data[key]
            worst = Counter(wv for ok, wv, _s in runs if not ok)
            print(f"| {key[0]} | {key[1]} | {key[2]:g} | {key[3]:g} | "
                  f"{sum(ok for ok, _w, _s in runs)}/{len(runs)} | "
                  f"{','.join(str(s) for _o, _w, s in runs)} | "
                  f"{', '.join(f'{w} {c}' for w, c in worst.most_common()) or '-'} |")


if __name__ == "__main__":
    main()
