"""Figures the gallery draws itself: overlays of several runs, ablation bar charts.

Overlay: one signal (or an error: a signal minus another) of several runs, read from
each run's ``timeseries.npz`` by its label (the first run solid, the others in distinct
dash styles so that a line hidden under another still shows), the first run's
reference dashed in black.  A run or signal that is not there is left out and
named in the returned note.

Ablation chart: one panel per metric of the campaign (its ``metrics``, at most 3):
per controller, a bar at the mean over the samples with status ok and a finite value,
an error bar of one standard deviation, and every sample as a dot; the x label
says n ok / n samples.
"""
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from neuroadapt.campaigns.results import numeric  # noqa: E402

STYLES = [dict(ls="-", lw=1.6), dict(ls="--", lw=1.4), dict(ls="-.", lw=1.3), dict(ls=":", lw=1.8),
          dict(ls=(0, (5, 1, 1, 1, 1, 1)), lw=1.3), dict(ls=(0, (8, 3)), lw=1.1)]
COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:gray"]


def save(fig, path: Path) -> Path:
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return Path(path)


def _load(run_dir: Path) -> dict:
    path = Path(run_dir) / "timeseries.npz"
    if not path.exists():
        return {}
    z = np.load(path, allow_pickle=False)
    out = {}
    for k in z.files:
        if k.endswith("/labels"):
            name = k[:-len("/labels")]
            out[name] = (z[f"{name}/t"], z[f"{name}/values"], [str(x) for x in z[k]])
    return out


def _column(logs: dict, logger: str, label: str):
    """(t, column, unit) by label prefix, as RunData.column reads it; None if absent."""
    if logger not in logs:
        return None
    t, values, labels = logs[logger]
    for i, lab in enumerate(labels):
        if lab == label or lab.split(" [")[0] == label:
            unit = lab.split(" [", 1)[1].rstrip("]") if " [" in lab else ""
            return t, np.asarray(values)[:, i], unit
    return None


def _signal(logs: dict, sig):
    a = _column(logs, sig.logger, sig.signal)
    if a is None:
        return None
    t, y, unit = a
    if sig.minus:
        b = _column(logs, sig.minus_logger or sig.logger, sig.minus)
        if b is None:
            return None
        tb, yb, _ = b
        yb = np.interp(t, tb, yb) if (len(tb) != len(t) or not np.array_equal(tb, t)) else yb
        y = y - yb
    y = y * sig.scale
    if sig.abs:
        y = np.abs(y)
    return t, y, unit


def overlay(fig_spec, run_dirs: dict, path: Path):
    """Draw ``fig_spec`` (claims.Overlay); returns (path or None, note)."""
    missing = []
    fig, ax = plt.subplots(figsize=(8.2, 3.6), layout="constrained")
    drawn = 0
    for k, name in enumerate(fig_spec.runs):
        d = run_dirs.get(name)
        logs = _load(d) if d is not None else {}
        if not logs:
            missing.append(f"{name} (not made in this build)")
            continue
        y = _signal(logs, fig_spec.y)
        if y is None:
            missing.append(f"{name} (no signal {fig_spec.y.logger}/{fig_spec.y.signal})")
            continue
        if fig_spec.x is not None:
            x = _signal(logs, fig_spec.x)
            if x is None:
                missing.append(f"{name} (no signal {fig_spec.x.logger}/{fig_spec.x.signal})")
                continue
            xs = np.interp(y[0], x[0], x[1]) if len(x[0]) != len(y[0]) else x[1]
        else:
            xs = y[0]
        ax.plot(xs, y[1], color=COLORS[k % len(COLORS)], label=name, **STYLES[k % len(STYLES)])
        drawn += 1
        if k == 0 and fig_spec.reference is not None:
            r = _signal(logs, fig_spec.reference)
            if r is not None:
                rx = xs if fig_spec.x is not None else r[0]
                if fig_spec.x is not None and len(r[0]) != len(y[0]):
                    r = (y[0], np.interp(y[0], r[0], r[1]), r[2])
                ax.plot(rx, r[1], color="k", lw=0.9, ls=(0, (3, 2)), alpha=0.8,
                        label=f"reference ({fig_spec.reference.signal})", zorder=0)
    if not drawn:
        plt.close(fig)
        return None, "not drawn: " + "; ".join(missing)
    ax.set_title(fig_spec.title, fontsize=10)
    ax.set_xlabel(fig_spec.xlabel or ("t [s]" if fig_spec.x is None else fig_spec.x.signal))
    ax.set_ylabel(fig_spec.ylabel or fig_spec.y.signal)
    if fig_spec.xlim:
        ax.set_xlim(*fig_spec.xlim)
    if fig_spec.ylim:
        ax.set_ylim(*fig_spec.ylim)
    if fig_spec.logy:
        ax.set_yscale("log")
    if fig_spec.equal:
        ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    save(fig, path)
    return Path(path), ("left out: " + "; ".join(missing)) if missing else ""


def ablation_stats(table: list[dict], metric: str) -> list[dict]:
    """Per controller: n samples, n ok, mean, std, min, max of ``metric`` (status ok, finite)."""
    out = []
    for c in dict.fromkeys(r["controller"] for r in table):
        rs = [r for r in table if r["controller"] == c]
        vals = [numeric(r.get(metric)) for r in rs if r.get("status") == "ok"]
        vals = [v for v in vals if v is not None]
        a = np.asarray(vals, dtype=float)
        out.append({"controller": c, "n": len(rs), "n_ok": sum(r.get("status") == "ok" for r in rs),
                    "n_value": len(vals), "values": vals,
                    "mean": float(a.mean()) if vals else None,
                    "std": float(a.std()) if vals else None,
                    "min": float(a.min()) if vals else None, "max": float(a.max()) if vals else None})
    return out


def ablation_chart(name: str, table: list[dict], metrics: list[str], path: Path, note: str = ""):
    """The bar chart with error bars; returns the path or None when there is nothing numeric."""
    metrics = [m for m in metrics if any(numeric(r.get(m)) is not None for r in table)][:3]
    if not metrics:
        return None
    fig, axes = plt.subplots(1, len(metrics), figsize=(4.2 * len(metrics) + 0.6, 3.8),
                             squeeze=False, layout="constrained")
    for ax, m in zip(axes[0], metrics):
        st = ablation_stats(table, m)
        xs = np.arange(len(st))
        means = [s["mean"] if s["mean"] is not None else np.nan for s in st]
        stds = [s["std"] if s["std"] is not None else 0.0 for s in st]
        ax.bar(xs, means, 0.6, yerr=stds, capsize=5, color=[COLORS[i % len(COLORS)] for i in xs],
               alpha=0.55, edgecolor="k", lw=0.6, error_kw=dict(lw=1.2))
        rng = np.random.default_rng(0)            # a fixed jitter: the same picture every build
        for i, s in enumerate(st):
            if s["values"]:
                ax.plot(i + rng.uniform(-0.15, 0.15, len(s["values"])), s["values"], "k.", ms=4)
            if s["mean"] is None:
                ax.text(i, 0, "no value", ha="center", va="bottom", fontsize=7, rotation=90)
        ax.set_xticks(xs, [f"{s['controller']}\n{s['n_ok']}/{s['n']} ok" for s in st], fontsize=8)
        ax.set_title(m, fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
        finite = [v for s in st for v in s["values"]]
        if finite and min(finite) > 0 and max(finite) / min(finite) > 50:
            ax.set_yscale("log")
    fig.suptitle(f"ablation {name}: mean over the variants, error bar 1 std, dots = each variant"
                 + (f"\n{note}" if note else ""), fontsize=9)
    return save(fig, path)
