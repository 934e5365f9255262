"""Load a scenario, simulate its closed loop, and write what an engineer looks at.

A scenario is a YAML file in this folder (``scenarios/<name>.yaml``):

    diagram: short_period_abnc      # family, see scenarios/families.py
    description: "one line"
    duration_s: 500.0
    seed: 0
    integrator: {scheme: runge_kutta3, max_step_s: 0.02, accuracy: 1.0e-4, fixed_step: false}
    check_interval_s: 1.0           # how often the divergence monitor looks
    config: {...}                   # the family's config dataclass

Unknown or mistyped keys are errors naming the key (``yaml_load_typed`` plus a
pre-check that names the full path and suggests the closest key).  Overrides
``key.sub=value`` are applied to the YAML before the typed load, so they are
checked the same way.

``run`` always writes, also when the run diverges: ``metrics.json``,
``timeseries.npz``, the family's plots, ``diagram.dot`` (+ ``diagram.svg`` when
graphviz's ``dot`` is installed) and ``report.md``.
"""

import dataclasses
import difflib
import gc
import importlib
import json
import math
import shutil
import subprocess
import sys
import time
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

import numpy as np
from pydrake.common.yaml import yaml_dump, yaml_load, yaml_load_typed
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator, SimulatorConfig

from neuroadapt.scenarios.families import FAMILY_MODULES
from neuroadapt.scenarios.family import Family, RunData

SCENARIO_DIR = Path(__file__).resolve().parent
INTEGRATION_SCHEMES = ("runge_kutta2", "runge_kutta3", "runge_kutta5", "radau3",
                       "implicit_euler", "explicit_euler", "semi_explicit_euler", "bogacki_shampine3")


class ScenarioError(ValueError):
    """A scenario that cannot be loaded: bad name, key or value (message names it)."""


@dataclass
class IntegratorConfig:
    """scheme : Drake integration scheme; max_step_s : largest step [s];
    accuracy : target accuracy with error control; fixed_step : no error control."""

    scheme: str = "runge_kutta3"
    max_step_s: float = 0.02
    accuracy: float = 1.0e-4
    fixed_step: bool = False


def _header_fields():
    return [
        ("diagram", str, ""),
        ("description", str, ""),
        ("duration_s", float, 10.0),
        ("seed", int, 0),
        ("integrator", IntegratorConfig, field(default_factory=IntegratorConfig)),
        ("check_interval_s", float, 1.0),
    ]


def scenario_schema(config_type: type) -> type:
    """The dataclass a scenario YAML of a family with ``config_type`` loads into."""
    return dataclasses.make_dataclass(
        "Scenario", _header_fields() + [("config", config_type, field(default_factory=config_type))])


@dataclass
class Scenario:
    name: str
    path: Path
    family_name: str
    family: Family
    spec: Any            # instance of scenario_schema(family.config_type)

    @property
    def config(self):
        return self.spec.config


def list_scenarios() -> list[tuple[str, str, str]]:
    """(name, family, description) of every scenario YAML in ``scenarios/``."""
    rows = []
    for p in sorted(SCENARIO_DIR.glob("*.yaml")):
        raw = yaml_load(filename=str(p))
        rows.append((p.stem, str(raw.get("diagram", "?")), str(raw.get("description", ""))))
    return rows


def load_family(name: str) -> Family:
    if name not in FAMILY_MODULES:
        raise ScenarioError(f"diagram: unknown family {name!r}; known: {sorted(FAMILY_MODULES)}")
    return importlib.import_module(FAMILY_MODULES[name]).FAMILY


def scenario_path(name_or_path: str) -> Path:
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") and p.exists():
        return p
    cand = SCENARIO_DIR / f"{name_or_path}.yaml"
    if cand.exists():
        return cand
    names = [r[0] for r in list_scenarios()]
    hint = difflib.get_close_matches(name_or_path, names, n=1)
    raise ScenarioError(f"unknown scenario {name_or_path!r}"
                        + (f" (did you mean {hint[0]!r}?)" if hint else "")
                        + f"; run 'neuroadapt list' to see: {', '.join(names)}")


# ---------------------------------------------------------------- schema checks
def _dataclass_hints(tp) -> dict:
    return typing.get_type_hints(tp)


def check_keys(raw: Any, tp: type, path: str) -> None:
    """Raise ScenarioError naming the first key of ``raw`` that ``tp`` lacks."""
    if dataclasses.is_dataclass(tp):
        if not isinstance(raw, dict):
            raise ScenarioError(f"{path}: expected a mapping, got {raw!r}")
        hints = _dataclass_hints(tp)
        for key, value in raw.items():
            if key not in hints:
                hint = difflib.get_close_matches(str(key), list(hints), n=1)
                raise ScenarioError(
                    f"{path + '.' if path else ''}{key}: unknown key"
                    + (f" (did you mean {hint[0]!r}?)" if hint else "")
                    + f"; valid keys here: {', '.join(hints)}")
            check_keys(value, hints[key], f"{path + '.' if path else ''}{key}")
    elif typing.get_origin(tp) is list and isinstance(raw, list):
        (item,) = typing.get_args(tp)
        for i, v in enumerate(raw):
            check_keys(v, item, f"{path}[{i}]")


def _parse_value(text: str, tp, key: str):
    try:
        if tp is bool:
            low = text.strip().lower()
            if low in ("true", "yes", "on", "1"):
                return True
            if low in ("false", "no", "off", "0"):
                return False
            raise ValueError(text)
        if tp is int:
            return int(text)
        if tp is float:
            return float(text)
        if tp is str:
            return text
        return yaml_load(data=f"v: {text}\n")["v"]
    except (ValueError, RuntimeError):
        name = getattr(tp, "__name__", str(tp))
        raise ScenarioError(f"{key}: expected {name}, got {text!r}") from None


def apply_override(raw: dict, schema: type, assignment: str) -> None:
    """Apply ``a.b.c=value`` to the raw YAML mapping, checking the key and type."""
    if "=" not in assignment:
        raise ScenarioError(f"--set {assignment!r}: expected key=value")
    key, text = assignment.split("=", 1)
    parts = key.strip().split(".")
    tp, node = schema, raw
    for i, part in enumerate(parts):
        sub = ".".join(parts[:i + 1])
        idx = None
        if part.endswith("]") and "[" in part:
            part, idx = part[:-1].split("[", 1)
            if not idx.isdigit():
                raise ScenarioError(f"{sub}: the index must be a whole number")
            idx = int(idx)
        hints = _dataclass_hints(tp) if dataclasses.is_dataclass(tp) else {}
        if part not in hints:
            hint = difflib.get_close_matches(part, list(hints), n=1)
            raise ScenarioError(f"{sub}: unknown key" + (f" (did you mean {hint[0]!r}?)" if hint else "")
                                + (f"; valid keys here: {', '.join(hints)}" if hints else ""))
        tp = hints[part]
        last = i == len(parts) - 1
        if idx is not None:
            if typing.get_origin(tp) is not list:
                raise ScenarioError(f"{sub}: {part} is not a list")
            (tp,) = typing.get_args(tp)
            lst = node.setdefault(part, [])
            if not isinstance(lst, list) or idx >= len(lst):
                raise ScenarioError(f"{sub}: no element {idx} (the YAML has {len(lst)})")
            if last:
                lst[idx] = _parse_value(text, tp, key)
            else:
                node = lst[idx]
            continue
        if last:
            node[part] = _parse_value(text, tp, key)
        else:
            child = node.get(part)
            if not isinstance(child, dict):
                child = {}
                node[part] = child
            node = child


def load_scenario(name_or_path: str, overrides: typing.Sequence[str] = ()) -> Scenario:
    """Load and check a scenario; errors are ScenarioError naming the key."""
    path = scenario_path(name_or_path)
    try:
        raw = yaml_load(filename=str(path))
    except RuntimeError as exc:
        raise ScenarioError(f"{path.name}: not valid YAML: {exc}") from None
    if not isinstance(raw, dict) or "diagram" not in raw:
        raise ScenarioError(f"{path.name}: missing key 'diagram' (the family of this scenario)")
    family = load_family(raw["diagram"])
    schema = scenario_schema(family.config_type)
    check_keys(raw, schema, "")
    for ov in overrides:
        apply_override(raw, schema, ov)
    try:
        spec = yaml_load_typed(schema=schema, data=yaml_dump(raw))
    except RuntimeError as exc:
        raise ScenarioError(f"{path.name}: {exc}") from None
    _check_header(spec)
    return Scenario(path.stem, path, raw["diagram"], family, spec)


def _check_header(spec) -> None:
    if not spec.duration_s > 0:
        raise ScenarioError(f"duration_s: must be > 0 (got {spec.duration_s})")
    if not spec.check_interval_s > 0:
        raise ScenarioError(f"check_interval_s: must be > 0 (got {spec.check_interval_s})")
    ic = spec.integrator
    if ic.scheme not in INTEGRATION_SCHEMES:
        raise ScenarioError(f"integrator.scheme: must be one of {list(INTEGRATION_SCHEMES)} "
                            f"(got {ic.scheme!r})")
    if not ic.max_step_s > 0:
        raise ScenarioError(f"integrator.max_step_s: must be > 0 (got {ic.max_step_s})")
    if not ic.accuracy > 0:
        raise ScenarioError(f"integrator.accuracy: must be > 0 (got {ic.accuracy})")


# ---------------------------------------------------------------- simulation
@dataclass
class RunResult:
    scenario: Scenario
    data: RunData
    metrics: dict
    out_dir: Optional[Path]
    files: list = field(default_factory=list)


def _collect(closed_loop, context, name: str, t_end: float, status: str, reason) -> RunData:
    times, values = {}, {}
    for key, logger in closed_loop.loggers.items():
        log = logger.FindLog(context)
        times[key] = np.array(log.sample_times())
        values[key] = np.array(log.data()).T
    return RunData(scenario=name, times=times, values=values,
                   signals={k: list(v) for k, v in closed_loop.signals.items()},
                   sim_time_s=t_end, status=status, reason=reason)


def _first_bad_time(data: RunData) -> Optional[float]:
    first = None
    for key, vals in data.values.items():
        if vals.size == 0:
            continue
        bad = ~np.all(np.isfinite(vals), axis=1)
        if bad.any():
            t = float(data.times[key][np.argmax(bad)])
            first = t if first is None else min(first, t)
    return first


def simulate(scenario: Scenario, progress: bool = True) -> tuple:
    """Build and simulate; returns (closed_loop, context, RunData, wall_time_s)."""
    spec = scenario.spec
    closed_loop = scenario.family.build(spec.config)
    sim = Simulator(closed_loop.diagram)
    ic = spec.integrator
    ApplySimulatorConfig(SimulatorConfig(
        integration_scheme=ic.scheme, max_step_size=ic.max_step_s, accuracy=ic.accuracy,
        use_error_control=not ic.fixed_step), sim)
    context = sim.get_mutable_context()
    if closed_loop.set_initial_conditions is not None:
        closed_loop.set_initial_conditions(context)
    status, reason = "ok", None
    wall0 = time.perf_counter()
    last_print = wall0
    T = spec.duration_s
    gc_was_enabled = gc.isenabled()
    gc.disable()   # the loop allocates many small arrays and no cycles; collect after
    # A diverging run overflows on its way to inf/NaN; the divergence report says so,
    # so numpy's floating-point warnings would only repeat it.
    err_state = np.seterr(over="ignore", invalid="ignore")
    try:
        sim.Initialize()
        t = 0.0
        while t < T - 1e-12:
            t = min(T, t + spec.check_interval_s)
            sim.AdvanceTo(t)
            x = context.get_continuous_state_vector().CopyToVector()
            if not np.all(np.isfinite(x)):
                status, reason = "diverged", "non-finite continuous state"
            elif closed_loop.monitor is not None:
                msg = closed_loop.monitor(context)
                if msg:
                    status, reason = "diverged", msg
            if status != "ok":
                break
            now = time.perf_counter()
            if progress and now - last_print > 2.0:
                print(f"  {scenario.name}: t = {t:7.1f} / {T:.1f} s ({100 * t / T:3.0f} %), "
                      f"{now - wall0:5.1f} s wall", file=sys.stderr, flush=True)
                last_print = now
    except RuntimeError as exc:   # integrator gave up, NaN in a block, ...
        status, reason = "diverged", f"simulator stopped: {str(exc).splitlines()[0]}"
    finally:
        np.seterr(**err_state)
        if gc_was_enabled:
            gc.enable()
    wall = time.perf_counter() - wall0
    t_end = context.get_time()
    data = _collect(closed_loop, context, scenario.name, t_end, status, reason)
    if status != "ok":
        bad = _first_bad_time(data)
        if bad is not None:
            data.reason = f"{reason} (first non-finite logged value at t = {bad:.3f} s)"
        elif reason.startswith("simulator stopped"):
            data.reason = f"{reason} (at t = {t_end:.3f} s)"
        else:
            data.reason = (f"{reason} (detected at t = {t_end:.3f} s; the monitor looks every "
                           f"{spec.check_interval_s:g} s)")
    if scenario.family.after_run is not None:
        scenario.family.after_run(closed_loop, context, data, spec.config)
    return closed_loop, context, data, wall


def base_metrics(scenario: Scenario, data: RunData, wall: float) -> dict:
    return {
        "scenario": scenario.name,
        "status": data.status,
        "reason": data.reason,
        "sim_time_s": round(float(data.sim_time_s), 6),
        "wall_time_s": round(float(wall), 4),
        "real_time_factor": round(float(data.sim_time_s) / wall, 2) if wall > 0 else None,
    }


def _json_safe(obj):
    if isinstance(obj, dict):
        return {str(k): _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_safe(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        v = float(obj)
        return v if math.isfinite(v) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.ndarray):
        return _json_safe(obj.tolist())
    return obj


def write_diagram(diagram, out_dir: Path, max_depth: int = 1) -> list[Path]:
    """diagram.dot always; diagram.svg when graphviz's ``dot`` is on PATH."""
    out_dir.mkdir(parents=True, exist_ok=True)
    dot = out_dir / "diagram.dot"
    dot.write_text(diagram.GetGraphvizString(max_depth=max_depth))
    files = [dot]
    exe = shutil.which("dot")
    if exe:
        svg = out_dir / "diagram.svg"
        subprocess.run([exe, "-Tsvg", str(dot), "-o", str(svg)], check=True,
                       capture_output=True, timeout=60)
        files.append(svg)
    return files


def run(name_or_path: str, overrides: typing.Sequence[str] = (), out_dir=None,
        progress: bool = True) -> RunResult:
    """Load, simulate, compute metrics and (if ``out_dir``) write every artifact."""
    scenario = load_scenario(name_or_path, overrides)
    closed_loop, context, data, wall = simulate(scenario, progress)
    metrics = base_metrics(scenario, data, wall)
    metrics.update(scenario.family.metrics(data, scenario.config))
    metrics = _json_safe(metrics)
    result = RunResult(scenario, data, metrics, Path(out_dir) if out_dir else None)
    if out_dir is None:
        return result
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
    arrays = {}
    for key in data.values:
        arrays[f"{key}/t"] = data.times[key]
        arrays[f"{key}/values"] = data.values[key]
        arrays[f"{key}/labels"] = np.array(data.signals[key])
    np.savez_compressed(out / "timeseries.npz", **arrays)
    files = [out / "metrics.json", out / "timeseries.npz"]
    files += [Path(p) for p in scenario.family.plots(data, scenario.config, out)]
    files += write_diagram(closed_loop.diagram, out)
    files.append(write_report(result, out, files, overrides))
    result.files = files
    return result


def write_report(result: RunResult, out: Path, files, overrides) -> Path:
    sc, m = result.scenario, result.metrics
    lines = [f"# {sc.name}", "", sc.spec.description, "",
             f"- family: `{sc.family_name}`; scenario file: `scenarios/{sc.path.name}`",
             f"- overrides: {', '.join(f'`{o}`' for o in overrides) or 'none'}",
             f"- status: **{m['status']}**" + (f" ({m['reason']})" if m.get("reason") else ""),
             f"- simulated {m['sim_time_s']} s in {m['wall_time_s']} s "
             f"(real-time factor {m['real_time_factor']})",
             f"- integrator: {sc.spec.integrator.scheme}, max step {sc.spec.integrator.max_step_s} s, "
             + ("fixed step" if sc.spec.integrator.fixed_step
                else f"error control, accuracy {sc.spec.integrator.accuracy}"),
             "", "## Metrics", "", "| metric | value |", "|---|---|"]
    for k, v in m.items():
        if k in ("scenario", "status", "reason"):
            continue
        lines.append(f"| `{k}` | {json.dumps(v)} |")
    lines += ["", "## Figures", ""]
    for f in files:
        if f.suffix == ".png":
            lines += [f"![{f.stem}]({f.name})", ""]
    lines += ["## Block diagram", "",
              "![diagram](diagram.svg)" if (out / "diagram.svg").exists()
              else "`diagram.dot` (install graphviz to render it)", ""]
    path = out / "report.md"
    path.write_text("\n".join(lines))
    return path
