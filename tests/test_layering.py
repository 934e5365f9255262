"""The layers import only downwards (docs/architecture.md, "Layers").

validation (0) < plants (1) < blocks (2) < diagrams (3) < scenarios (4) < campaigns (5).
Every import in every module is read, including those inside functions.
"""
import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = {"systems": "neuroadapt.systems", "plants": "neuroadapt.plants",
           "diagrams": "neuroadapt.diagrams", "scenarios": "neuroadapt.scenarios",
           "campaigns": "neuroadapt.campaigns"}


def layer(module: str) -> int:
    if module == "neuroadapt.systems.validation" or module.startswith("neuroadapt.systems.validation."):
        return 0
    for prefix, n in (("neuroadapt.plants", 1), ("neuroadapt.systems", 2),
                      ("neuroadapt.diagrams", 3), ("neuroadapt.scenarios", 4),
                      ("neuroadapt.campaigns", 5)):
        if module == prefix or module.startswith(prefix + "."):
            return n
    return -1 if module == "neuroadapt" else 99


def modules():
    for folder, pkg in FOLDERS.items():
        base = ROOT / folder
        if not base.is_dir():
            continue
        for path in sorted(base.rglob("*.py")):
            rel = path.relative_to(base).with_suffix("")
            parts = [p for p in rel.parts if p != "__init__"]
            yield ".".join([pkg] + parts), path


def imports_of(path: Path, module: str):
    tree = ast.parse(path.read_text())
    pkg = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".")
                base = base[:len(base) - node.level + 1]
                name = ".".join(base + ([node.module] if node.module else []))
            else:
                name = node.module or ""
            yield name, node.lineno
            for a in node.names:          # "from neuroadapt.plants import manipulator"
                yield f"{name}.{a.name}", node.lineno


ALL = list(modules())


@pytest.mark.parametrize("module,path", ALL, ids=[m for m, _ in ALL])
def test_imports_only_lower_layers(module, path):
    own = layer(module)
    bad = []
    for name, line in imports_of(path, module):
        if not name.startswith("neuroadapt"):
            continue
        other = layer(name)
        if other == 99:
            continue                      # "from neuroadapt.x import name" resolved above
        if own == 0 and other >= 0:
            bad.append(f"line {line}: {name} (the validation helpers import nothing of the project)")
        elif other > own:
            bad.append(f"line {line}: {name} (layer {other} above {own})")
    assert not bad, f"{module} imports upwards:\n  " + "\n  ".join(bad)


def test_there_are_modules_in_every_layer():
    layers = {layer(m) for m, _ in ALL}
    assert {0, 1, 2, 3, 4} <= layers
