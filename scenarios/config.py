"""YAML-facing twins of the frozen block parameter dataclasses.

``yaml_load_typed`` fills dataclasses by attribute assignment, which frozen
dataclasses refuse.  ``yaml_schema(Params)`` makes a mutable dataclass with the
same fields and defaults (tuples become lists); ``freeze(cfg, Params, path)``
turns a loaded twin back into the validated frozen parameters, prefixing any
``ValueError`` with the YAML path of the field (``config.actuator.tau_s: ...``).
"""
from __future__ import annotations

import dataclasses
import typing
from functools import lru_cache


def _twin_type(tp):
    origin = typing.get_origin(tp)
    if tp is tuple:
        return list[float]
    if origin is tuple:
        args = typing.get_args(tp)
        return list[_twin_type(args[0])]
    if dataclasses.is_dataclass(tp) and tp.__dataclass_params__.frozen:
        return yaml_schema(tp)
    return tp


@lru_cache(maxsize=None)
def yaml_schema(cls):
    """Mutable dataclass twin of the frozen dataclass ``cls`` (cached, so stable)."""
    hints = typing.get_type_hints(cls)
    fields = []
    for f in dataclasses.fields(cls):
        if not f.init:
            continue
        tp = _twin_type(hints[f.name])
        if f.default is not dataclasses.MISSING:
            d = f.default
            if isinstance(d, tuple):
                fields.append((f.name, tp, dataclasses.field(
                    default_factory=lambda d=d: [_to_twin(v) for v in d])))
            elif dataclasses.is_dataclass(d):
                fields.append((f.name, tp, dataclasses.field(
                    default_factory=lambda d=d: _to_twin(d))))
            else:
                fields.append((f.name, tp, d))
        elif f.default_factory is not dataclasses.MISSING:
            fac = f.default_factory
            fields.append((f.name, tp, dataclasses.field(
                default_factory=lambda fac=fac: _to_twin(fac()))))
        else:
            fields.append((f.name, tp))
    twin = dataclasses.make_dataclass(cls.__name__ + "Config", fields)
    twin.__doc__ = f"YAML form of {cls.__module__}.{cls.__name__}.\n\n{cls.__doc__ or ''}"
    twin._frozen_type = cls
    return twin


def _to_twin(value):
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        twin = yaml_schema(type(value))
        return twin(**{f.name: _to_twin(getattr(value, f.name))
                       for f in dataclasses.fields(value) if f.init})
    if isinstance(value, tuple):
        return [_to_twin(v) for v in value]
    return value


def freeze(cfg, cls=None, path: str = "config"):
    """Validated frozen ``cls`` from the twin ``cfg``; errors name ``path.field``."""
    cls = cls or type(cfg)._frozen_type
    hints = typing.get_type_hints(cls)
    kwargs = {}
    for f in dataclasses.fields(cls):
        if not f.init:
            continue
        v = getattr(cfg, f.name)
        tp = hints[f.name]
        origin = typing.get_origin(tp)
        if origin is tuple and dataclasses.is_dataclass(typing.get_args(tp)[0]):
            sub = typing.get_args(tp)[0]
            v = tuple(freeze(x, sub, f"{path}.{f.name}[{i}]") for i, x in enumerate(v))
        elif dataclasses.is_dataclass(tp):
            v = freeze(v, tp, f"{path}.{f.name}")
        elif isinstance(v, list):
            v = _deep_tuple(v)
        kwargs[f.name] = v
    try:
        return cls(**kwargs)
    except ValueError as exc:
        raise ValueError(f"{path}.{exc}") from None


def _deep_tuple(v):
    return tuple(_deep_tuple(x) for x in v) if isinstance(v, (list, tuple)) else v
