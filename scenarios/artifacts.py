"""What a run leaves on disk: metrics.json, timeseries.npz, plots, scenario.yaml,
the block diagram (diagram.dot, diagram.svg), report.md and the family's extra files."""
import json
import math
import os
import shutil
import subprocess
from pathlib import Path
from typing import Optional

import numpy as np

from neuroadapt.scenarios.family import RunData
from neuroadapt.params import fmt


class OutputError(ValueError):
    """The output folder cannot be used (checked before a simulation starts)."""


def prepare_out_dir(out_dir) -> Path:
    """Create ``out_dir`` (or accept an existing folder) and check it is writable."""
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise OutputError(f"--out {out}: exists and is not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".neuroadapt-write-check"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise OutputError(f"--out {out}: cannot write there ({exc.strerror})") from None
    return out


def json_safe(obj):
    """JSON types only: numpy scalars and arrays become Python, non-finite floats null."""
    if isinstance(obj, dict):
        return {str(k): json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (np.floating, float)):
        v = float(obj)
        return v if math.isfinite(v) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.ndarray):
        return json_safe(obj.tolist())
    return obj


def base_metrics(scenario, data: RunData) -> dict:
    wall = data.wall_time_s
    return {
        "scenario": scenario.name,
        "status": data.status,
        "reason": data.reason,
        "seed": scenario.spec.seed,
        "overrides": list(scenario.overrides),
        "sim_time_s": round(float(data.sim_time_s), 6),
        "wall_time_s": round(float(wall), 4),
        "real_time_factor": round(float(data.sim_time_s) / wall, 2) if wall > 0 else None,
    }


def run_metrics(scenario, data: RunData) -> dict:
    """Base keys plus the family's metrics, JSON-safe."""
    m = base_metrics(scenario, data)
    m.update(scenario.family.metrics(data, scenario.config))
    return json_safe(m)


def metric_keys(scenario) -> list[str]:
    """Every metric key of ``scenario`` as a dotted path (``pill_box.x.margin``), found
    without simulating: the family's metrics of an empty run (``simulation.empty_run``)."""
    from neuroadapt.scenarios.simulation import empty_run

    def walk(prefix, value, out):
        if isinstance(value, dict) and value:
            for k, v in value.items():
                walk(f"{prefix}.{k}" if prefix else str(k), v, out)
        else:
            out.append(prefix)
        return out

    m = run_metrics(scenario, empty_run(scenario))
    return sorted(walk("", m, []))


def write_diagram(closed_loop, out_dir: Path, max_depth: int = 1) -> list[Path]:
    """diagram.dot always (byte-identical across runs); diagram.svg when ``dot`` is on PATH."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    dot = out_dir / "diagram.dot"
    dot.write_text(closed_loop.dot(max_depth=max_depth))
    files = [dot]
    exe = shutil.which("dot")
    if exe:
        svg = out_dir / "diagram.svg"
        subprocess.run([exe, "-Tsvg", str(dot), "-o", str(svg)], check=True,
                       capture_output=True, timeout=120)
        files.append(svg)
    return files


def write_timeseries(data: RunData, path: Path) -> Path:
    arrays = {}
    for key in data.values:
        arrays[f"{key}/t"] = data.times[key]
        arrays[f"{key}/values"] = data.values[key]
        arrays[f"{key}/labels"] = np.array(data.signals[key])
    np.savez_compressed(path, **arrays)
    return path


def _cell(v) -> str:
    """A metric value as a reader wants it: 4 significant digits, lists inline."""
    if isinstance(v, float):
        return fmt(float(f"{v:.4g}"))
    if isinstance(v, list):
        return "[" + ", ".join(_cell(x) for x in v) + "]"
    if isinstance(v, dict):
        return ", ".join(f"{k}: {_cell(x)}" for k, x in v.items()) or "-"
    if v is None:
        return "null"
    return str(v)


def write_report(scenario, metrics: dict, out: Path, files, analysis: Optional[str]) -> Path:
    spec = scenario.spec
    ic = spec.integrator
    m = metrics
    lines = [f"# {scenario.name}", "", spec.description, "",
             f"- family: `{scenario.family_name}`; scenario file: `scenarios/{scenario.path.name}`"
             + (f" (base `{spec.base}`)" if spec.base else "") + "; resolved: `scenario.yaml`",
             f"- overrides: {', '.join(f'`{o}`' for o in scenario.overrides) or 'none'}",
             f"- status: **{m['status']}**" + (f" ({m['reason']})" if m.get("reason") else ""),
             f"- simulated {_cell(m['sim_time_s'])} s in {_cell(m['wall_time_s'])} s "
             f"(real-time factor {_cell(m['real_time_factor'])})",
             f"- integrator: {ic.integration_scheme}, max step {fmt(ic.max_step_size)} s, "
             + (f"error control, accuracy {fmt(ic.accuracy)}" if ic.use_error_control else "fixed step"),
             "", "## Metrics", "", "| metric | value |", "|---|---|"]
    for k, v in m.items():
        if k in ("scenario", "status", "reason", "overrides"):
            continue
        lines.append(f"| `{k}` | {_cell(v)} |")
    if analysis:
        lines += ["", "## Analysis (one-off, see analysis.md)", "", analysis]
    lines += ["", "## Figures", ""]
    for f in files:
        if Path(f).suffix == ".png":
            lines += [f"![{Path(f).stem}]({Path(f).name})", ""]
    lines += ["## Block diagram", "",
              "![diagram](diagram.svg)" if (out / "diagram.svg").exists()
              else "`diagram.dot` (install graphviz to render it)", ""]
    path = out / "report.md"
    path.write_text("\n".join(lines))
    return path


def write_all(scenario, closed_loop, data: RunData, metrics: dict, out: Path,
              analysis: Optional[str] = None) -> list[Path]:
    """Every artifact of a run into ``out`` (already checked by prepare_out_dir)."""
    out = Path(out)
    files = []
    p = out / "metrics.json"
    p.write_text(json.dumps(metrics, indent=2) + "\n")
    files.append(p)
    p = out / "scenario.yaml"
    p.write_text(scenario.to_yaml())
    files.append(p)
    files.append(write_timeseries(data, out / "timeseries.npz"))
    files += [Path(f) for f in scenario.family.plots(data, scenario.config, out)]
    for name, content in sorted(data.files.items()):
        p = out / os.path.basename(name)
        if isinstance(content, bytes):
            p.write_bytes(content)
        else:
            p.write_text(content)
        files.append(p)
    if analysis:
        p = out / "analysis.md"
        p.write_text(analysis + "\n")
        files.append(p)
    files += write_diagram(closed_loop, out)
    files.append(write_report(scenario, metrics, out, files, analysis))
    return files
