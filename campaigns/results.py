"""The campaign's table and summary: results.csv, results.json, scenarios/, summary.md.

One row per sample: ``sample``, ``draw``, ``controller``, the drawn values (one
column per varied name), ``seed``, ``status``, ``reason``, ``success``, every scalar
metric (nested mappings flatten to ``a.b``, lists to ``key[i]``), and last the
timings ``wall_time_s`` (the simulation), ``sample_time_s`` (the whole sample:
load, build, simulate, metrics) and ``cpu_time_s`` (its CPU time), the only columns
that differ between two runs of the same campaign.  Rows are sorted by sample index, so the table
does not depend on the order in which the samples finished.
"""
import csv
import io
import json
import math
import os
from pathlib import Path
from typing import Optional

from neuroadapt.campaigns.expand import Sample
from neuroadapt.campaigns.spec import Campaign
from neuroadapt.scenarios.artifacts import json_safe
from neuroadapt.scenarios.metrics import percentiles, success_rate

TIMING_COLUMNS = ("wall_time_s", "sample_time_s", "cpu_time_s")


def flatten(obj, prefix: str = "") -> dict:
    """Scalars of a nested metrics dict: ``a.b`` for mappings, ``key[i]`` for lists."""
    out = {}
    if isinstance(obj, dict):
        for k, v in obj.items():
            out.update(flatten(v, f"{prefix}.{k}" if prefix else str(k)))
    elif isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj):
            out.update(flatten(v, f"{prefix}[{i}]"))
    else:
        out[prefix] = obj
    return out


def is_success(campaign: Campaign, rec: dict) -> bool:
    if rec.get("status") != "ok":
        return False
    s = campaign.spec.success
    if not s.metric:
        return True
    v = flatten(rec.get("metrics", {})).get(s.metric)
    if isinstance(v, bool):            # a pass/fail metric (pill_box.pass)
        return v
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v <= s.max


def rows(campaign: Campaign, samples: list[Sample], records: dict[int, dict]) -> list[dict]:
    """The table: one dict per sample that has a record, sorted by index."""
    out = []
    for s in sorted(samples, key=lambda s: s.index):
        rec = records.get(s.index)
        if rec is None:
            continue
        row = {"sample": s.index, "draw": s.draw, "controller": s.controller}
        row.update(s.drawn)
        row.update({"seed": s.seed, "status": rec.get("status"), "reason": rec.get("reason"),
                    "success": is_success(campaign, rec)})
        for k, v in flatten(rec.get("metrics", {})).items():
            if k not in row:
                row[k] = v
        for k in TIMING_COLUMNS:
            row[k] = rec.get(k)
        out.append(row)
    return out


def columns(table: list[dict]) -> list[str]:
    cols = []
    seen = set()
    for r in table:
        for k in r:
            if k not in seen and k not in TIMING_COLUMNS:
                seen.add(k)
                cols.append(k)
    return cols + list(TIMING_COLUMNS)


def _csv_cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def write_atomic(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` whole or not at all: into a temporary file beside it,
    fsynced, then renamed over it (``os.replace``), so a crash or a kill mid-way leaves
    the old file or the new one, never half of one."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "w", newline="") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            tmp.unlink()
        except OSError:
            pass
        raise
    return path


def write_csv(table: list[dict], path: Path) -> Path:
    cols = columns(table)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for r in table:
        w.writerow([_csv_cell(r.get(c)) for c in cols])
    return write_atomic(path, buf.getvalue())


def read_csv(path: Path, drop_timings: bool = True) -> list[dict]:
    """The table back as strings (for comparisons), without the timing columns."""
    with open(path, newline="") as f:
        rd = list(csv.DictReader(f))
    if drop_timings:
        for r in rd:
            for k in TIMING_COLUMNS:
                r.pop(k, None)
    return rd


def write_json(campaign: Campaign, samples: list[Sample], records: dict[int, dict], path: Path,
               info: dict) -> Path:
    items = []
    for s in sorted(samples, key=lambda s: s.index):
        rec = records.get(s.index)
        if rec is None:
            continue
        items.append({**s.to_dict(), "status": rec.get("status"), "reason": rec.get("reason"),
                      "success": is_success(campaign, rec), "metrics": rec.get("metrics", {}),
                      "wall_time_s": rec.get("wall_time_s"), "sample_time_s": rec.get("sample_time_s"),
                      "cpu_time_s": rec.get("cpu_time_s"),
                      "scenario_file": f"scenarios/sample-{s.index:05d}.yaml"})
    doc = {"campaign": campaign.name, "description": campaign.spec.description,
           "base": campaign.spec.base, **info, "samples": items}
    return write_atomic(path, json.dumps(json_safe(doc), indent=1) + "\n")


def write_scenarios(samples: list[Sample], records: dict[int, dict], folder: Path) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    for s in samples:
        rec = records.get(s.index)
        if rec is not None and rec.get("scenario_yaml"):
            write_atomic(folder / f"sample-{s.index:05d}.yaml", rec["scenario_yaml"])


def plural(n, word: str) -> str:
    """``1 worker``, ``2 workers``."""
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def draws_text(info: dict) -> str:
    """The campaign's shape in words: ``2 controllers on the same 4 draws``."""
    d, c = info.get("draws"), info.get("controllers")
    if c is None or d is None:
        return plural(d, "draw") if d is not None else ""
    if c == 1:
        return f"1 controller, {plural(d, 'draw')}"
    return f"{c} controllers on the same {plural(d, 'draw')}" if d != 1 else f"{c} controllers on 1 draw"


def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def summary(campaign: Campaign, samples: list[Sample], table: list[dict], info: dict,
            figures: list[Path], out_dir: Path) -> str:
    spec = campaign.spec
    ctrls = list(dict.fromkeys(s.controller for s in samples))
    lines = [f"# Campaign {campaign.name}", "", spec.description, "",
             f"- base scenario: `{spec.base}`; campaign file: `{campaign.path.name}`",
             f"- samples: {len(table)} of {info.get('samples_total')} "
             f"({draws_text({'controllers': len(ctrls), **info})}"
             + (f"; the first {info['samples_requested']} requested" if info.get("samples_requested") else "")
             + ")",
             f"- varied: " + (", ".join(f"`{v.name}`" for v in spec.vary) or "nothing"),
             f"- engine: {info.get('engine')}, {plural(info.get('workers'), 'worker')}; "
             f"{_fmt(info.get('elapsed_s'))} s wall"
             + (f" ({plural(info['resumed'], 'sample')} resumed from the journal)" if info.get("resumed") else ""),
             ] + ([f"- journal: {plural(info['journal_skipped'], 'line')} skipped (not UTF-8, not "
                   f"JSON or not a valid record); a sample without a valid line ran again"]
                  if info.get("journal_skipped") else []) + [
             "- success: status ok" + ((f" and `{spec.success.metric}` true" if is_categorical(table, spec.success.metric)
                                        else f" and `{spec.success.metric}` <= {spec.success.max:g}")
                                       if spec.success.metric else ""),
             ] + (["- **interrupted**"
                   + (f" ({info['interrupted']})" if isinstance(info.get("interrupted"), str) else "")
                   + f": {len(table)} samples finished; `--resume` runs the rest"]
                  if info.get("interrupted") else []) + [
             "", "## Outcomes per controller", "",
             "| controller | samples | ok | diverged | error | success rate |", "|---|---|---|---|---|---|"]
    for c in ctrls:
        rs = [r for r in table if r["controller"] == c]
        n = {st: sum(r["status"] == st for r in rs) for st in ("ok", "diverged", "error")}
        rate = success_rate([r["success"] for r in rs])
        lines.append(f"| {c} | {len(rs)} | {n['ok']} | {n['diverged']} | {n['error']} | "
                     f"{'-' if rate is None else f'{100 * rate:.1f} %'} |")
    if spec.metrics:
        lines += ["", "## Metrics per controller (percentiles over the samples with a finite value)", "",
                  "| metric | controller | n | p5 | p50 | p95 |", "|---|---|---|---|---|---|"]
        cats = [m for m in spec.metrics if is_categorical(table, m)]
        for m in spec.metrics:
            if m in cats:
                continue
            for c in ctrls:
                vals = [r.get(m) for r in table if r["controller"] == c]
                vals = [v for v in vals if isinstance(v, (int, float)) and not isinstance(v, bool)
                        and math.isfinite(v)]
                p = percentiles(vals)
                lines.append(f"| `{m}` | {c} | {len(vals)} | {_fmt(p['p5'])} | {_fmt(p['p50'])} | "
                             f"{_fmt(p['p95'])} |")
        for m in cats:
            levels = sorted({str(r.get(m)) for r in table if r.get(m) is not None})
            lines += ["", f"`{m}` (counts per controller; `-`: no value)", "",
                      "| controller | " + " | ".join(levels) + " | - |",
                      "|---|" + "---|" * (len(levels) + 1)]
            for c in ctrls:
                rs = [r for r in table if r["controller"] == c]
                cnt = [sum(str(r.get(m)) == lev for r in rs if r.get(m) is not None) for lev in levels]
                lines.append(f"| {c} | " + " | ".join(str(k) for k in cnt)
                             + f" | {sum(r.get(m) is None for r in rs)} |")
    bad = [r for r in table if r["status"] != "ok"]
    if bad:
        lines += ["", f"## Samples that did not finish ok ({len(bad)})", "",
                  "| sample | controller | drawn | status | reason |", "|---|---|---|---|---|"]
        for r in bad[:40]:
            drawn = ", ".join(f"{v.name}={_fmt(r.get(v.name))}" for v in spec.vary)
            lines.append(f"| {r['sample']} | {r['controller']} | {drawn} | {r['status']} | "
                         f"{(r.get('reason') or '').replace('|', '/')} |")
        if len(bad) > 40:
            lines.append(f"| ... | | | | {len(bad) - 40} more in results.csv |")
    if figures:
        lines += ["", "## Figures", ""]
        for f in figures:
            lines += [f"![{Path(f).stem}]({Path(f).relative_to(out_dir)})", ""]
    lines += ["", "Files: `results.csv`, `results.json`, `scenarios/sample-NNNNN.yaml` (the resolved "
              "scenario of each sample), `journal.jsonl` (for `--resume`).", ""]
    return "\n".join(lines)


def is_categorical(table: list[dict], metric: str) -> bool:
    """A metric whose values are strings or true/false (counted, not summarised by percentiles)."""
    vals = [r.get(metric) for r in table if r.get(metric) is not None]
    return bool(vals) and all(isinstance(v, (str, bool)) for v in vals)


def numeric(v) -> Optional[float]:
    if isinstance(v, bool) or v is None:
        return None
    if isinstance(v, (int, float)):
        return float(v) if math.isfinite(v) else None
    return None
