"""RBV (paper 001): run every rbv scenario once, report real-time factors and the
NN-vs-baseline results table of docs/rbv.md; optionally draw Fig. 8-style overlays.

Run:  .venv/bin/python benchmarks/bench_rbv.py [--figures docs/rbv] [--seed N]
      [--only rbv-plus30,rbv-plus30-ndi]
Prints one line per scenario (wall time, real-time factor, the key metrics) and the
markdown table of NN against its baseline for each case.  Runs one scenario at a time.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

from neuroadapt.scenarios.loading import load_scenario
from neuroadapt.scenarios.simulation import simulate

SCENARIOS = ["rbv", "rbv-ndi", "rbv-plus30", "rbv-plus30-ndi", "rbv-minus30", "rbv-minus30-ndi",
             "rbv-onset", "rbv-onset-ndi", "rbv-unstable", "rbv-unstable-ndi", "rbv-no-robust"]
PAIRS = [("rbv", "rbv-ndi", "S1 nominal P0"), ("rbv-plus30", "rbv-plus30-ndi", "S1 +30 %"),
         ("rbv-minus30", "rbv-minus30-ndi", "S1 -30 %"), ("rbv-onset", "rbv-onset-ndi", "S2 +30 % at 20 s"),
         ("rbv-unstable", "rbv-unstable-ndi", "S3 unstable, +30 %"),
         ("rbv-no-robust", "rbv-plus30-ndi", "S1 +30 %, no robust term")]
RTF_MIN = 20.0


def run_one(name, seed=None):
    overrides = [f"seed={seed}"] if seed is not None else []
    sc = load_scenario(name, overrides)
    data = simulate(sc)
    m = sc.family.metrics(data, sc.config)
    rtf = data.sim_time_s / data.wall_time_s if data.wall_time_s > 0 else float("inf")
    return sc, data, m, rtf


def overlay(nn_run, base_run, title, path):
    """alpha, beta, mu of the NN run and the baseline on one figure (Fig. 8 layout)."""
    from neuroadapt.scenarios.families.rbv import attitude_axes, attitude_errors
    from neuroadapt.scenarios.plotting import figure, legend_outside, mark_times, save
    fig, axes = figure(5, title)
    attitude_axes(axes[:3], nn_run, "nn")
    attitude_axes(axes[:3], base_run, "NDI baseline", style="--", with_reference=False)
    for ax, yl in zip(axes, ("angle of attack [deg]", "sideslip [deg]", "bank angle [deg]")):
        ax.set_ylabel(yl)
    for run, lab, st in ((nn_run, "nn", "-"), (base_run, "NDI baseline", "--")):
        t, e = attitude_errors(run)
        axes[3].plot(t, e[:, 0], st, lw=0.9, label=rf"$e_\alpha$ {lab}")
        axes[4].plot(t, e[:, 1], st, lw=0.9, label=rf"$e_\beta$ {lab}")
    axes[3].set_ylabel(r"$\alpha_d - \alpha$ [deg]")
    axes[4].set_ylabel(r"$\beta_d - \beta$ [deg]")
    axes[4].set_xlabel("time [s]")
    for ax in axes:
        mark_times(ax, [e.time_s for e in nn_run.events], "command step / onset")
        legend_outside(ax)
    return save(fig, path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--figures", type=Path, default=None)
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--only", default=None)
    args = ap.parse_args(argv)
    names = args.only.split(",") if args.only else SCENARIOS
    runs = {}
    print(f"{'scenario':18s} {'status':8s} {'wall s':>7s} {'RTF':>6s} {'rms ea':>8s} {'max ea':>8s} "
          f"{'rms eb':>8s} {'rms emu':>8s} {'W max':>6s} {'psi max':>7s} grow")
    slow = []
    for name in names:
        sc, data, m, rtf = run_one(name, args.seed)
        runs[name] = (sc, data, m)
        if rtf < RTF_MIN:
            slow.append(name)
        f = lambda v, p=4: "-" if v is None else f"{v:.{p}f}"
        print(f"{name:18s} {data.status:8s} {data.wall_time_s:7.2f} {rtf:6.1f} "
              f"{f(m['alpha_error_rms_deg'])} {f(m['alpha_error_max_deg'])} {f(m['beta_error_rms_deg'])} "
              f"{f(m['bank_error_rms_deg'])} {f(m['W_norm_max'], 3):>6s} {f(m['psi_max'], 3):>7s} "
              f"{m['weights_growing_last_10s']}", flush=True)
    print()
    print("| case | rms e_alpha NN / NDI [deg] | ratio | max e_alpha NN / NDI | rms e_beta NN / NDI "
          "| rms e_mu NN / NDI | max e_beta NN / NDI | W max, psi max | weights growing (last 10 s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for nn, base, label in PAIRS:
        if nn not in runs or base not in runs:
            continue
        a, b = runs[nn][2], runs[base][2]
        ratio = a["alpha_error_rms_deg"] / b["alpha_error_rms_deg"]
        print(f"| {label} | {a['alpha_error_rms_deg']:.4f} / {b['alpha_error_rms_deg']:.4f} | {ratio:.3f} "
              f"| {a['alpha_error_max_deg']:.3f} / {b['alpha_error_max_deg']:.3f} "
              f"| {a['beta_error_rms_deg']:.4f} / {b['beta_error_rms_deg']:.4f} "
              f"| {a['bank_error_rms_deg']:.3f} / {b['bank_error_rms_deg']:.3f} "
              f"| {a['beta_error_max_deg']:.4f} / {b['beta_error_max_deg']:.4f} "
              f"| {a['W_norm_max']:.3f}, {a['psi_max'] if a['psi_max'] is not None else float('nan'):.3f} "
              f"| {a['weights_growing_last_10s']} |")
        if args.figures is not None:
            args.figures.mkdir(parents=True, exist_ok=True)
            p = overlay(runs[nn][1], runs[base][1], f"{label}: NN ({nn}) against NDI baseline ({base})",
                        args.figures / f"{nn}_vs_ndi.png")
            print(f"  figure: {p}")
    if slow:
        print(f"\nreal-time factor below {RTF_MIN:g}: {', '.join(slow)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
