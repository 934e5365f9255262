"""The resolved scenario as YAML with every alternative's tag written out.

Drake's ``yaml_dump_typed`` writes the first alternative of a tagged union without its
tag (it reads an untagged mapping as the first alternative) and leaves out an
``Optional`` that is None.  A reader of ``neuroadapt show`` then cannot tell which
controller a landing flies or that a crane network is off.  ``dump`` writes the same
data with the tag of every alternative (``controller: !Abnc``) and ``null`` for an
absent optional part, in the fields' declared order; ``yaml_load_typed`` reads it back
to an equal object (tests/scenarios/test_tagged_yaml.py).
"""
import dataclasses
import math
import typing
from typing import Any


def _fields(obj) -> list[tuple[str, Any]]:
    """(name, declared type) of a dataclass or a pydrake ``__fields__`` class."""
    if dataclasses.is_dataclass(obj):
        hints = typing.get_type_hints(type(obj))
        return [(f.name, hints[f.name]) for f in dataclasses.fields(obj)]
    if hasattr(type(obj), "__fields__"):
        return [(f.name, f.type) for f in type(obj).__fields__]
    return []


def _is_record(obj) -> bool:
    return dataclasses.is_dataclass(obj) or hasattr(type(obj), "__fields__")


def _alternatives(tp) -> list:
    if typing.get_origin(tp) is typing.Union:
        return [a for a in typing.get_args(tp) if a is not type(None)]
    return []


def _scalar(v) -> str:
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return str(v)


def _innermost(tp):
    """The item type of a (nested) list type: list[list[float]] -> float."""
    while typing.get_origin(tp) in (list, tuple):
        args = typing.get_args(tp)
        tp = args[0] if args else None
    return tp


def _flow(v, item_type=None) -> str:
    """A list (of numbers or lists) on one line; whole numbers in a float list as floats."""
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_flow(x, item_type) for x in v) + "]"
    if item_type is float and isinstance(v, int) and not isinstance(v, bool):
        v = float(v)
    return _scalar(v)


def _tag(value, tp) -> str:
    """`` !Name`` for a value of a union of two or more classes (an Optional has none)."""
    alts = [a for a in _alternatives(tp) if dataclasses.is_dataclass(a)]
    return f" !{type(value).__name__}" if len(alts) >= 2 and _is_record(value) else ""


def _emit(obj, indent: int, out: list[str]) -> None:
    pad = "  " * indent
    for name, tp in _fields(obj):
        value = getattr(obj, name)
        tag = _tag(value, tp)
        if _is_record(value):
            if _fields(value):
                out.append(f"{pad}{name}:{tag}")
                _emit(value, indent + 1, out)
            else:
                out.append(f"{pad}{name}:{tag} {{}}")
        elif isinstance(value, (list, tuple)) and value and _is_record(value[0]):
            out.append(f"{pad}{name}:")
            item_tp = typing.get_args(tp)[0] if typing.get_args(tp) else None
            for item in value:
                sub: list[str] = []
                _emit(item, indent + 2, sub)
                tag = _tag(item, item_tp)
                if not sub:
                    out.append(f"{pad}  -{tag} {{}}")
                elif tag:                      # a tagged mapping starts on the next line
                    out.append(f"{pad}  -{tag}")
                    out.extend(sub)
                else:
                    out.append(f"{pad}  - {sub[0].lstrip()}")
                    out.extend(sub[1:])
        elif isinstance(value, (list, tuple)):
            out.append(f"{pad}{name}: {_flow(value, _innermost(tp))}")
        else:
            out.append(f"{pad}{name}: {_flow(value, tp)}")


def dump(obj) -> str:
    """``obj`` (a dataclass tree) as block-style YAML, tags written out, field order kept."""
    out: list[str] = []
    _emit(obj, 0, out)
    return "\n".join(out) + "\n"
