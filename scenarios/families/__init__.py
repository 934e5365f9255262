"""Scenario families, found by convention.

A family is a module ``neuroadapt.scenarios.families.<name>`` that defines
``FAMILY = Family(...)``; ``<name>`` is what a scenario YAML writes in its
``diagram:`` key.  Modules are imported only when a scenario of theirs is loaded,
so ``neuroadapt list`` stays fast.
"""
import importlib
import pkgutil


def family_names() -> list[str]:
    """Every family module in this package, sorted."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_"))


def load(name: str):
    """The ``FAMILY`` of family ``name`` (KeyError if there is no such module)."""
    if name not in family_names():
        raise KeyError(name)
    return importlib.import_module(f"{__name__}.{name}").FAMILY
