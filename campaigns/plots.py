"""Campaign figures: failure envelopes over two varied names, ECDFs of metrics.

Envelope.  One panel per controller.  When both axes are grid entries the panel is
a heat map over the grid cells: for ``metric: success`` the cell is the success
rate over the samples in it (the other varied names), otherwise the median of the
metric over its successful samples; a cell with no such sample is grey and marked
"x" (no successful sample).  When either axis is drawn from a distribution the
panel is a scatter: successful samples coloured by the metric (or green for
``success``), failed samples as black crosses.

ECDF.  One panel per metric in the campaign's ``metrics``: the empirical CDF of the
metric over the successful samples of each controller; the legend says how many
samples of that controller have no value (diverged, error, or a null metric).
"""
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from neuroadapt.campaigns.results import numeric  # noqa: E402
from neuroadapt.campaigns.spec import Campaign  # noqa: E402
from neuroadapt.scenarios.plotting import save  # noqa: E402


def _levels(campaign: Campaign, name: str):
    for v in campaign.spec.vary:
        if v.name == name:
            if v.values:
                return list(v.values)
            if v.choices:
                return list(v.choices)
            return None
    return None


def _cell(v):
    return f"{v:.3g}" if isinstance(v, float) else str(v)


def envelope(campaign: Campaign, table: list[dict], env, path: Path) -> Path:
    ctrls = list(dict.fromkeys(r["controller"] for r in table))
    n = max(1, len(ctrls))
    fig, axes = plt.subplots(1, n, figsize=(4.3 * n + 1.2, 4.2), squeeze=False, sharey=True)
    axes = axes[0]
    xs, ys = _levels(campaign, env.x), _levels(campaign, env.y)
    success = env.metric == "success"
    what = "success rate" if success else f"median {env.metric} (successful samples)"
    fig.suptitle(f"campaign {campaign.name}: {what} over {env.x} x {env.y}", fontsize=10)
    if xs is not None and ys is not None:
        grids = []
        for c in ctrls:
            Z = np.full((len(ys), len(xs)), np.nan)
            for iy, yv in enumerate(ys):
                for ix, xv in enumerate(xs):
                    rs = [r for r in table if r["controller"] == c and r.get(env.x) == xv
                          and r.get(env.y) == yv]
                    if not rs:
                        continue
                    if success:
                        Z[iy, ix] = np.mean([bool(r["success"]) for r in rs])
                    else:
                        vals = [numeric(r.get(env.metric)) for r in rs if r["success"]]
                        vals = [v for v in vals if v is not None]
                        if vals:
                            Z[iy, ix] = float(np.median(vals))
            grids.append(Z)
        finite = np.concatenate([g[np.isfinite(g)] for g in grids]) if grids else np.array([])
        vmin, vmax = (0.0, 1.0) if success or finite.size == 0 else (float(finite.min()), float(finite.max()))
        if vmax <= vmin:
            vmax = vmin + 1e-12
        cmap = plt.get_cmap("RdYlGn" if success else "viridis_r").copy()
        cmap.set_bad("0.75")
        im = None
        for ax, c, Z in zip(axes, ctrls, grids):
            im = ax.imshow(np.ma.masked_invalid(Z), origin="lower", aspect="auto", cmap=cmap,
                           vmin=vmin, vmax=vmax)
            for iy in range(len(ys)):
                for ix in range(len(xs)):
                    z = Z[iy, ix]
                    ax.text(ix, iy, "x" if not np.isfinite(z) else (f"{100 * z:.0f}%" if success else f"{z:.3g}"),
                            ha="center", va="center", fontsize=7, color="k")
            ax.set_xticks(range(len(xs)), [_cell(v) for v in xs], fontsize=8)
            ax.set_yticks(range(len(ys)), [_cell(v) for v in ys], fontsize=8)
            ax.set_title(c, fontsize=9)
            ax.set_xlabel(env.x)
        axes[0].set_ylabel(env.y)
        if im is not None:
            cb = fig.colorbar(im, ax=list(axes), fraction=0.03, pad=0.02)
            cb.set_label(what + ("" if success else "; grey/x: no successful sample"), fontsize=8)
    else:
        allv = [numeric(r.get(env.metric)) for r in table if r["success"]] if not success else []
        allv = [v for v in allv if v is not None]
        vmin, vmax = (min(allv), max(allv)) if allv else (0.0, 1.0)
        sc = None
        for ax, c in zip(axes, ctrls):
            rs = [r for r in table if r["controller"] == c]
            ok = [r for r in rs if r["success"]]
            bad = [r for r in rs if not r["success"]]
            xo = [numeric(r.get(env.x)) for r in ok]
            yo = [numeric(r.get(env.y)) for r in ok]
            if success:
                ax.scatter(xo, yo, s=14, c="tab:green", label=f"success ({len(ok)})")
            else:
                cv = [numeric(r.get(env.metric)) for r in ok]
                cv = [np.nan if v is None else v for v in cv]
                sc = ax.scatter(xo, yo, s=14, c=cv, cmap="viridis_r", vmin=vmin, vmax=vmax,
                                label=f"success ({len(ok)})")
            ax.scatter([numeric(r.get(env.x)) for r in bad], [numeric(r.get(env.y)) for r in bad],
                       s=22, marker="x", c="k", label=f"failed ({len(bad)})")
            ax.set_title(c, fontsize=9)
            ax.set_xlabel(env.x)
            ax.grid(True, alpha=0.3)
            ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=7, frameon=False)
        axes[0].set_ylabel(env.y)
        if sc is not None:
            cb = fig.colorbar(sc, ax=list(axes), fraction=0.03, pad=0.02)
            cb.set_label(env.metric, fontsize=8)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return Path(path)


def ecdfs(campaign: Campaign, table: list[dict], metrics: list[str], path: Path) -> Path:
    ctrls = list(dict.fromkeys(r["controller"] for r in table))
    n = max(1, len(metrics))
    fig, axes = plt.subplots(n, 1, figsize=(8.5, 1.0 + 2.8 * n), squeeze=False)
    fig.suptitle(f"campaign {campaign.name}: empirical CDFs over the successful samples", fontsize=10)
    for ax, m in zip(axes[:, 0], metrics):
        for c in ctrls:
            rs = [r for r in table if r["controller"] == c]
            vals = sorted(v for v in (numeric(r.get(m)) for r in rs if r["success"]) if v is not None)
            missing = len(rs) - len(vals)
            lab = f"{c} (n = {len(vals)}" + (f", {missing} without a value" if missing else "") + ")"
            if vals:
                y = np.arange(1, len(vals) + 1) / len(rs)
                ax.step(np.r_[vals[0], vals], np.r_[0.0, y], where="post", label=lab)
            else:
                ax.plot([], [], label=lab)
        ax.set_xlabel(m)
        ax.set_ylabel("fraction of samples")
        ax.set_ylim(0, 1.02)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    return save(fig, path)


def all_plots(campaign: Campaign, table: list[dict], out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    files = []
    if not table:
        return files
    for i, env in enumerate(campaign.spec.envelope):
        name = f"envelope_{env.metric.replace('.', '_').replace('[', '_').replace(']', '')}_{env.x}_{env.y}.png"
        files.append(envelope(campaign, table, env, out_dir / name))
    if campaign.spec.metrics:
        files.append(ecdfs(campaign, table, campaign.spec.metrics, out_dir / "ecdf.png"))
    return files
