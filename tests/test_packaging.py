"""Every package folder is installed by ``pyproject.toml``.

The package list there is explicit (the card's top-level folders map onto one import
root through ``package-dir``), so a folder left off it still imports in an editable
install and is missing from a normal one.  This test reads the list and the tree.
"""
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _config():
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]


def _folders_on_disk():
    found = {}
    for pkg, folder in _config()["package-dir"].items():
        base = ROOT / folder
        for init in base.rglob("__init__.py"):
            rel = init.parent.relative_to(base)
            found[".".join([pkg, *rel.parts])] = init.parent
    return found


def test_every_package_folder_is_listed():
    listed = set(_config()["packages"])
    missing = sorted(set(_folders_on_disk()) - listed)
    assert not missing, f"pyproject.toml [tool.setuptools] packages lacks: {missing}"


def _data_folders():
    """Data-only folders listed as packages for their package-data (the gallery's claims/):
    setuptools warns about an importable data folder that ``packages`` leaves out."""
    cfg, out = _config(), {}
    for pkg in tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"].get(
            "package-data", {}):
        for root, folder in cfg["package-dir"].items():
            if pkg.startswith(root + "."):
                path = ROOT / folder / Path(*pkg[len(root) + 1:].split("."))
                if path.is_dir() and not (path / "__init__.py").exists():
                    out[pkg] = path
    return out


def test_every_listed_package_exists():
    stale = sorted(set(_config()["packages"]) - set(_folders_on_disk()) - set(_data_folders()))
    assert not stale, f"pyproject.toml lists packages with no folder: {stale}"


def test_every_python_folder_is_a_package():
    """A folder of modules without ``__init__.py`` would be skipped by setuptools."""
    loose = []
    for folder in set(_config()["package-dir"].values()):
        for py in (ROOT / folder).rglob("*.py"):
            if not (py.parent / "__init__.py").is_file():
                loose.append(str(py.relative_to(ROOT)))
    assert not loose, f"modules outside any package: {loose}"
