"""Every public System of the project documents each of its ports with size and unit.

The systems are the ones the scenarios really build (every scenario's closed loop,
top level) and every public System class that builds with its defaults.  For each
input and output port, the class docstring (or its ``__init__``'s, or a project base
class's, where the base declares the port) must name the
port as ````name```` followed, before the next port is named, by its size in
parentheses and its unit in brackets: ````alpha_d`` (1) [rad]``.
"""
import importlib
import inspect
import pkgutil
import re

import pytest
from pydrake.systems.framework import Diagram, System

import neuroadapt.plants
import neuroadapt.systems
from neuroadapt.scenarios import loading, simulation


def _project_classes():
    out = {}
    for pkg in (neuroadapt.systems, neuroadapt.plants):
        for info in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + "."):
            mod = importlib.import_module(info.name)
            for name, cls in vars(mod).items():
                if (inspect.isclass(cls) and issubclass(cls, System)
                        and cls.__module__ == mod.__name__ and not name.startswith("_")):
                    out[f"{cls.__module__}.{name}"] = cls
    return out


def _instances():
    """(class, system) pairs: from every scenario's loop and from default constructors."""
    found = {}
    for name, _, _ in loading.list_scenarios():
        cl = simulation.build(loading.load_scenario(name))
        stack = list(cl.diagram.GetSystems())
        while stack:                      # nested diagrams too (a block's inner systems)
            s = stack.pop()
            key = f"{type(s).__module__}.{type(s).__name__}"
            if type(s).__module__.startswith("neuroadapt.") and key not in found:
                found[key] = s
            if isinstance(s, Diagram):
                stack.extend(s.GetSystems())
    for key, cls in _project_classes().items():
        if key not in found:
            try:
                found[key] = cls()
            except TypeError:
                pass
    return found


INSTANCES = _instances()


def _doc(cls) -> str:
    """The class's docstring and its ``__init__``'s, and those of the project classes it
    inherits from (a port declared by a base class is documented there, once)."""
    parts = []
    for c in cls.__mro__:
        if c.__module__.startswith("neuroadapt."):
            init = vars(c).get("__init__")
            parts += [c.__doc__ or "", getattr(init, "__doc__", None) or ""]
    return "\n".join(parts)


def _documented(doc: str, port: str) -> bool:
    names = {port, re.sub(r"\d+$", "<i>", port)}      # ``selector_<i>`` covers selector_0, ...
    for m in re.finditer("|".join(f"``{re.escape(n)}``" for n in names), doc):
        tail = doc[m.end():]
        nxt = tail.find("``")
        seg = tail if nxt < 0 else tail[:nxt]
        if re.search(r"\(\s*[^()]+\)", seg) and re.search(r"\[[^\]]+\]", seg):
            return True
    return False


@pytest.mark.parametrize("key", sorted(INSTANCES))
def test_every_port_is_documented_with_size_and_unit(key):
    system = INSTANCES[key]
    doc = _doc(type(system))
    ports = ([system.get_input_port(i).get_name() for i in range(system.num_input_ports())]
             + [system.get_output_port(i).get_name() for i in range(system.num_output_ports())])
    missing = [p for p in ports if not _documented(doc, p)]
    assert not missing, (f"{key}: the docstring does not give size and unit of "
                         f"{', '.join(missing)} (write ``name`` (size) [unit])")


def test_every_public_system_class_is_checked():
    unchecked = sorted(set(_project_classes()) - set(INSTANCES))
    assert not unchecked, ("not built by any scenario and not constructible with defaults: "
                           + ", ".join(unchecked))
