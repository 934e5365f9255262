"""Scenario files: find, read, check, resolve (base files and overrides).

A scenario is a YAML file in this folder (``scenarios/<name>.yaml``)::

    diagram: short_period_abnc      # the family (scenarios/families/<name>.py)
    description: "one line"
    base: short-period              # optional: another scenario whose values are the defaults
    duration_s: 500.0
    seed: 0
    integrator: {integration_scheme: runge_kutta3, max_step_size: 0.02, accuracy: 1.0e-4}
    check_interval_s: 1.0           # how often the divergence monitors look [s]
    config: {...}                   # the family's config dataclass

``integrator`` is Drake's own ``SimulatorConfig`` (every scheme Drake offers).

Loading is strict.  A key that the schema lacks, a value of the wrong kind, or a
value that its parameter class rejects is a ``ScenarioError`` whose one-line
message names the full YAML path (``config.nn1.n_mx: unknown key (did you mean
'n_max'?)``).  Overrides ``a.b[0].c=value`` are applied to the fully resolved
scenario and checked the same way.
"""
import dataclasses
import difflib
import math
import typing
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Optional, Sequence

from pydrake.common.yaml import yaml_dump, yaml_dump_typed, yaml_load, yaml_load_typed
from pydrake.systems.analysis import GetIntegrationSchemes, SimulatorConfig

from neuroadapt.scenarios import families
from neuroadapt.scenarios.family import Family
from neuroadapt.params import fmt, validate

SCENARIO_DIR = Path(__file__).resolve().parent


#: The longest ``duration_s`` accepted [s].  The longest shipped scenario is 500 s; 1e5 s
#: is 200 times that and, at the slowest measured real-time factor (about 5, the crane;
#: docs/benchmarks.md), some 5 hours of computing.  A longer value is a typo
#: (``duration_s=1e12`` would take centuries).
MAX_DURATION_S = 1.0e5


class ScenarioError(ValueError):
    """A scenario that cannot be loaded: bad name, key or value (the message names it)."""


def _header_fields():
    return [
        ("diagram", str, ""),
        ("description", str, ""),
        ("base", str, ""),
        ("duration_s", float, 10.0),
        ("seed", int, 0),
        ("integrator", SimulatorConfig, field(default_factory=SimulatorConfig)),
        ("check_interval_s", float, 1.0),
    ]


@lru_cache(maxsize=None)
def scenario_schema(config_type: type) -> type:
    """The dataclass a scenario YAML of a family with ``config_type`` loads into."""
    return dataclasses.make_dataclass(
        "Scenario", _header_fields() + [("config", config_type, field(default_factory=config_type))])


@dataclass
class Scenario:
    """A loaded, checked and resolved scenario."""

    name: str
    path: Path
    family_name: str
    family: Family
    spec: Any                  # instance of scenario_schema(family.config_type)
    overrides: tuple = ()

    @property
    def config(self):
        return self.spec.config

    def to_yaml(self) -> str:
        """The resolved scenario (base files and overrides applied), as YAML."""
        head = (f"# resolved scenario {self.name!r} (from {self.path.name}"
                + (f", overrides: {', '.join(self.overrides)}" if self.overrides else "") + ")\n")
        from neuroadapt.scenarios import tagged_yaml   # every alternative's tag written out
        return head + tagged_yaml.dump(self.spec)


# ------------------------------------------------------------------ finding and reading
def list_scenarios() -> list[tuple[str, str, str]]:
    """(name, family, description) of every scenario YAML in ``scenarios/``."""
    rows = []
    for p in sorted(SCENARIO_DIR.glob("*.yaml")):
        raw = read_yaml(p)
        rows.append((p.stem, str(raw.get("diagram", "?")), str(raw.get("description", ""))))
    return rows


def find_yaml(name_or_path: str, folder: Path, what: str, listing: str) -> Path:
    """A YAML file given by path, or by name in ``folder``; an unknown name is a
    ScenarioError with the closest name and ``listing`` (where to see them all)."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml"):
        if p.is_file():
            return p
        raise ScenarioError(f"{name_or_path}: no such {what} file")
    cand = folder / f"{name_or_path}.yaml"
    if cand.is_file():
        return cand
    names = [q.stem for q in sorted(folder.glob("*.yaml"))]
    hint = difflib.get_close_matches(name_or_path, names, n=1)
    raise ScenarioError(f"unknown {what} {name_or_path!r}"
                        + (f" (did you mean {hint[0]!r}?)" if hint else "") + f"; {listing}")


def scenario_path(name_or_path: str) -> Path:
    return find_yaml(name_or_path, SCENARIO_DIR, "scenario", "'neuroadapt list' shows them all")


def _duplicate_keys(text: str, where: str) -> None:
    """Drake's loader keeps the last of two equal keys silently; refuse them."""
    import yaml  # PyYAML: Drake's own YAML dependency; only its node composer is used

    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError:
        return                      # the syntax error is reported by the loader below
    stack = [(root, "")]
    while stack:
        node, path = stack.pop()
        if isinstance(node, yaml.MappingNode):
            seen = {}
            for k, v in node.value:
                key = k.value
                if key in seen:
                    raise ScenarioError(
                        f"{where}: line {k.start_mark.line + 1}: duplicate key "
                        f"{(path + '.' if path else '') + str(key)!r} (first at line {seen[key]})")
                seen[key] = k.start_mark.line + 1
                stack.append((v, (path + "." if path else "") + str(key)))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((v, f"{path}[{i}]") for i, v in enumerate(node.value))


def read_yaml(path: Path) -> dict:
    """The raw mapping of a scenario (or campaign) file; an unreadable, empty or non-UTF-8
    file, a syntax error or a duplicate key is a ScenarioError naming the file."""
    name = Path(path).name
    try:
        text = Path(path).read_bytes().decode("utf-8")
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot read ({exc.strerror})") from None
    except UnicodeDecodeError as exc:
        line = Path(path).read_bytes()[:exc.start].count(b"\n") + 1
        raise ScenarioError(f"{name}: not UTF-8 text (byte 0x{exc.object[exc.start]:02x} on line "
                            f"{line}); save the file as UTF-8") from None
    if not text.strip():
        raise ScenarioError(f"{name}: the file is empty (expected a YAML mapping of keys)")
    _duplicate_keys(text, name)
    try:
        raw = yaml_load(data=text)
    except Exception as exc:       # PyYAML's ParserError / ScannerError
        lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
        where = next((ln for ln in lines if ln.startswith("in ")), "")
        raise ScenarioError(f"{Path(path).name}: not valid YAML: {lines[0] if lines else exc}"
                            + (f" ({where.split(',', 1)[-1].strip()})" if where else "")) from None
    if raw is None:
        raise ScenarioError(f"{name}: the file holds no keys (only comments)")
    if not isinstance(raw, dict):
        raise ScenarioError(f"{Path(path).name}: expected a mapping of scenario keys")
    return raw


# ------------------------------------------------------------------ type checks of raw values
def _fields_of(tp) -> Optional[dict]:
    """name -> type of a dataclass or a pydrake ``__fields__`` class, else None."""
    if dataclasses.is_dataclass(tp):
        return typing.get_type_hints(tp)
    if hasattr(tp, "__fields__") and isinstance(tp, type):
        return {f.name: f.type for f in tp.__fields__}
    return None


def _union_options(tp) -> Optional[list]:
    if typing.get_origin(tp) is typing.Union:
        return [a for a in typing.get_args(tp) if a is not type(None)]
    return None


def _kind(tp) -> str:
    if tp is float:
        return "a number"
    if tp is int:
        return "a whole number"
    if tp is bool:
        return "true or false"
    if tp is str:
        return "a string"
    if typing.get_origin(tp) is list:
        return f"a list of {_kind(typing.get_args(tp)[0]).replace('a ', '', 1)}s"
    if _fields_of(tp) is not None:
        return f"a mapping ({tp.__name__})"
    opts = _union_options(tp)
    if opts:
        return " or ".join(_kind(o) if _fields_of(o) is None else f"!{o.__name__}" for o in opts)
    return getattr(tp, "__name__", str(tp))


def _shown(raw) -> str:
    if raw is None:
        return "null"
    if isinstance(raw, dict):
        return "a mapping"
    return fmt(raw)


def _as_number(value, tp):
    """A number written as text where ``tp`` wants a float (YAML reads ``inf``, ``nan``
    and ``1e400`` as strings) becomes that float, so that ``inf`` says the same thing in a
    list, a scalar, a file and an override: the parameter checks then word it."""
    if tp is float and isinstance(value, str):
        try:
            return float(value.strip().replace(".inf", "inf").replace(".nan", "nan")
                         .replace(".Inf", "inf").replace(".NaN", "nan"))
        except ValueError:
            return value
    return value


def check_raw(raw: Any, tp, path: str) -> None:
    """Raise ScenarioError naming the first value of ``raw`` that does not fit ``tp``.

    Numbers written as text (``inf``, ``nan``, ``1e400``) in a float position are turned
    into floats in place (``_as_number``)."""
    where = path or "scenario"
    opts = _union_options(tp)
    if opts is not None:
        if raw is None and type(None) in typing.get_args(tp):
            return
        classes = [o for o in opts if _fields_of(o) is not None]
        if classes and isinstance(raw, dict):
            tag = raw.get("_tag")
            names = {f"!{c.__name__}": c for c in classes}
            # Drake's YAML reads an untagged mapping as the first alternative
            if tag is not None and tag not in names:
                hint = difflib.get_close_matches(tag, list(names), n=1)
                raise ScenarioError(f"{where}: unknown type tag {tag}"
                                    + (f" (did you mean {hint[0]}?)" if hint else "")
                                    + f"; one of {', '.join(names)}")
            check_raw({k: v for k, v in raw.items() if k != "_tag"},
                      names[tag] if tag else classes[0], path)
            return
        for o in opts:
            try:
                check_raw(raw, o, path)
                return
            except ScenarioError:
                pass
        raise ScenarioError(f"{where}: expected {_kind(tp)}, got {_shown(raw)}")
    hints = _fields_of(tp)
    if hints is not None:
        if not isinstance(raw, dict):
            raise ScenarioError(f"{where}: expected {_kind(tp)}, got {_shown(raw)}")
        for key, value in raw.items():
            if key == "_tag":
                continue
            sub = f"{path + '.' if path else ''}{key}"
            if key not in hints:
                hint = difflib.get_close_matches(str(key), list(hints), n=1)
                raise ScenarioError(f"{sub}: unknown key" + (f" (did you mean {hint[0]!r}?)" if hint else "")
                                    + f"; valid keys here: {', '.join(hints)}")
            raw[key] = value = _as_number(value, hints[key])
            check_raw(value, hints[key], sub)
        return
    if typing.get_origin(tp) is list:
        if not isinstance(raw, list):
            raise ScenarioError(f"{where}: expected {_kind(tp)}, got {_shown(raw)}")
        (item,) = typing.get_args(tp)
        for i, v in enumerate(raw):
            raw[i] = v = _as_number(v, item)
            check_raw(v, item, f"{path}[{i}]")
        return
    ok = {float: lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
          int: lambda v: isinstance(v, int) and not isinstance(v, bool),
          bool: lambda v: isinstance(v, bool),
          str: lambda v: isinstance(v, str)}.get(tp)
    if ok is not None and not ok(raw):
        raise ScenarioError(f"{where}: expected {_kind(tp)}, got {_shown(raw)}")


# ------------------------------------------------------------------ overrides
def _parse_value(text: str, tp, key: str):
    low = text.strip().lower()
    if tp is float:
        if low in ("inf", "+inf", ".inf", "-inf", "-.inf", "nan", ".nan"):
            return float(low.replace(".", ""))
        try:
            return float(text)
        except ValueError:
            raise ScenarioError(f"{key}: expected a number, got {text!r}") from None
    if tp is int:
        try:
            return int(text)
        except ValueError:
            raise ScenarioError(f"{key}: expected a whole number, got {text!r}") from None
    if tp is bool:
        if low in ("true", "yes", "on"):
            return True
        if low in ("false", "no", "off"):
            return False
        raise ScenarioError(f"{key}: expected true or false, got {text!r}")
    if tp is str:
        return text
    try:
        return yaml_load(data=f"v: {text}\n")["v"]
    except Exception:
        raise ScenarioError(f"{key}: not a valid YAML value: {text!r}") from None


def _child_type(tp, node, part: str, sub: str):
    opts = _union_options(tp)
    if opts is not None:
        classes = {f"!{c.__name__}": c for c in opts if _fields_of(c) is not None}
        tag = node.get("_tag") if isinstance(node, dict) else None
        # untagged = the first alternative (Drake's YAML convention)
        tp = classes.get(tag) if tag else next(iter(classes.values()), None)
        if tp is None:
            raise ScenarioError(f"{sub}: unknown type tag {tag}; one of {', '.join(classes)}")
    hints = _fields_of(tp) or {}
    if part not in hints:
        hint = difflib.get_close_matches(part, list(hints), n=1)
        raise ScenarioError(f"{sub}: unknown key" + (f" (did you mean {hint[0]!r}?)" if hint else "")
                            + (f"; valid keys here: {', '.join(hints)}" if hints else ""))
    return hints[part]


def apply_override(raw: dict, schema: type, assignment: str) -> None:
    """Apply ``a.b[0].c=value`` to the raw mapping of a resolved scenario."""
    if "=" not in assignment:
        raise ScenarioError(f"--set {assignment!r}: expected KEY=VALUE")
    key, text = assignment.split("=", 1)
    key = key.strip()
    if not key:
        raise ScenarioError(f"--set {assignment!r}: the key is empty")
    parts = key.split(".")
    tp, node = schema, raw
    for i, part in enumerate(parts):
        idx = None
        if part.endswith("]") and "[" in part:
            part, idx = part[:-1].split("[", 1)
            if not idx.isdigit():
                raise ScenarioError(f"{'.'.join(parts[:i] + [part])}[{idx}]: the index must be a "
                                    "whole number >= 0")
            idx = int(idx)
        sub = ".".join(parts[:i] + [part])
        if not isinstance(node, dict):
            raise ScenarioError(f"{'.'.join(parts[:i])}: is {_shown(node)}, not a mapping")
        tp = _child_type(tp, node, part, sub)
        last = i == len(parts) - 1
        if idx is not None:
            if typing.get_origin(tp) is not list:
                raise ScenarioError(f"{sub}: is not a list (it is {_kind(tp)})")
            (tp,) = typing.get_args(tp)
            lst = node.get(part)
            n = len(lst) if isinstance(lst, list) else 0
            if idx >= n:
                raise ScenarioError(f"{sub}[{idx}]: no such element (the list has {n})")
            if last:
                lst[idx] = _parse_value(text, tp, key)
            else:
                node = lst[idx]
            continue
        if last:
            node[part] = _parse_value(text, tp, key)
        else:
            if not isinstance(node.get(part), dict):
                node[part] = {} if node.get(part) is None else node[part]
            node = node[part]


# ------------------------------------------------------------------ loading
def _typed(schema, raw: dict, defaults, where: str):
    data = yaml_dump(raw) if raw else "{}\n"
    try:
        return yaml_load_typed(schema=schema, data=data, defaults=defaults)
    except RuntimeError as exc:
        raise ScenarioError(f"{where}: {str(exc).splitlines()[0]}") from None


def _resolve(path: Path, chain: tuple) -> tuple[Family, str, Any]:
    """``chain``: the resolved paths of the files that named this one as their base."""
    raw = read_yaml(path)
    name = path.stem
    fam_name = raw.get("diagram")
    if not isinstance(fam_name, str) or not fam_name:
        raise ScenarioError(f"{path.name}: missing key 'diagram' (the family of this scenario; "
                            f"one of {', '.join(families.family_names())})")
    try:
        family = families.load(fam_name)
    except KeyError:
        hint = difflib.get_close_matches(fam_name, families.family_names(), n=1)
        raise ScenarioError(f"diagram: unknown family {fam_name!r}"
                            + (f" (did you mean {hint[0]!r}?)" if hint else "")
                            + f"; known: {', '.join(families.family_names())}") from None
    schema = scenario_schema(family.config_type)
    check_raw(raw, schema, "")
    defaults = schema()
    base = raw.get("base")
    if base:
        here = path.resolve()
        files = chain + (here,)
        bpath = path if base == name else scenario_path(base)
        if bpath.resolve() in files:
            cycle = [p.name for p in files[files.index(bpath.resolve()):]] + [bpath.name]
            raise ScenarioError(f"{path.name}: base: {base!r} makes a cycle ({' -> '.join(cycle)})")
        bfam, bname, bspec = _resolve(bpath, files)
        if bname != fam_name:
            raise ScenarioError(f"{path.name}: base: {base!r} is a {bname!r} scenario, this one is "
                                f"{fam_name!r}")
        defaults = bspec
    spec = _typed(schema, raw, defaults, path.name)
    spec.base = base or ""
    return family, fam_name, spec


def _collect_periods(obj, path: str, out: list) -> None:
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        for f in dataclasses.fields(obj):
            v = getattr(obj, f.name)
            p = f"{path}.{f.name}"
            if f.name.endswith("period_s") and isinstance(v, (int, float)):
                out.append((p, float(v)))
            else:
                _collect_periods(v, p, out)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            _collect_periods(v, f"{path}[{i}]", out)


def check_spec(spec) -> None:
    """Header rules, then every parameter class's ``check`` with its YAML path."""
    def bad(key, rule, value):
        raise ScenarioError(f"{key}: must be {rule} (got {fmt(value)})")

    if not (math.isfinite(spec.duration_s) and spec.duration_s > 0):
        bad("duration_s", "> 0 and finite", spec.duration_s)
    if spec.duration_s > MAX_DURATION_S:
        bad("duration_s", f"<= {fmt(MAX_DURATION_S)} s (the longest run accepted: some hours of "
                          f"computing)", spec.duration_s)
    if not (math.isfinite(spec.check_interval_s) and spec.check_interval_s > 0):
        bad("check_interval_s", "> 0 and finite", spec.check_interval_s)
    if spec.seed < 0:
        bad("seed", ">= 0", spec.seed)
    ic = spec.integrator
    schemes = GetIntegrationSchemes()
    if ic.integration_scheme not in schemes:
        hint = difflib.get_close_matches(ic.integration_scheme, schemes, n=1)
        raise ScenarioError(f"integrator.integration_scheme: unknown scheme {ic.integration_scheme!r}"
                            + (f" (did you mean {hint[0]!r}?)" if hint else "")
                            + f"; one of {', '.join(schemes)}")
    if not (math.isfinite(ic.max_step_size) and ic.max_step_size > 0):
        bad("integrator.max_step_size", "> 0 and finite", ic.max_step_size)
    if not (math.isfinite(ic.accuracy) and ic.accuracy > 0):
        bad("integrator.accuracy", "> 0 and finite", ic.accuracy)
    if ic.start_time != 0.0:
        bad("integrator.start_time", "0 (runs start at t = 0)", ic.start_time)
    if not (math.isfinite(ic.target_realtime_rate) and ic.target_realtime_rate >= 0):
        bad("integrator.target_realtime_rate", ">= 0 and finite", ic.target_realtime_rate)
    try:
        validate(spec.config, "config")
    except ValueError as exc:
        raise ScenarioError(str(exc)) from None
    periods = []
    _collect_periods(spec.config, "config", periods)
    for key, period in periods:
        if period > spec.duration_s:
            raise ScenarioError(f"{key}: {fmt(period)} s is longer than the run "
                                f"(duration_s = {fmt(spec.duration_s)} s)")


def load_scenario(name_or_path: str, overrides: Sequence[str] = ()) -> Scenario:
    """Load, resolve and check a scenario; errors are ScenarioError naming the key."""
    path = scenario_path(name_or_path)
    family, fam_name, spec = _resolve(path, ())
    schema = type(spec)
    overrides = tuple(overrides)
    if overrides:
        # tagged_yaml keeps every tag and an absent optional part as null (Drake's
        # yaml_dump_typed drops None, so the override would bring a null network back)
        from neuroadapt.scenarios import tagged_yaml
        raw = yaml_load(data=tagged_yaml.dump(spec))
        for ov in overrides:
            key = ov.split("=", 1)[0].strip()
            if key in ("diagram", "base"):
                raise ScenarioError(f"{key}: cannot be overridden (this scenario's config is for "
                                    f"family {fam_name!r}); run a scenario of the family you want")
            apply_override(raw, schema, ov)
        check_raw(raw, schema, "")
        spec = _typed(schema, raw, None, "--set")
    check_spec(spec)
    return Scenario(path.stem, path, fam_name, family, spec, overrides)
