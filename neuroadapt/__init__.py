"""neuroadapt: Drake block diagrams of neural-network adaptive controllers.

The distribution installs this one import root.  Its subpackages live in the
repository's top-level folders (docs/architecture.md, "Layout") and are mapped
here by setuptools' ``package-dir``:

- ``neuroadapt.systems``   blocks (controller stages, networks, actuators, ...)
- ``neuroadapt.plants``    plant LeafSystems and MultibodyPlant builders
- ``neuroadapt.diagrams``  closed loops, ``build(config) -> ClosedLoop``
- ``neuroadapt.scenarios`` scenario schemas, runner, metrics, plots, CLI
"""
from importlib.metadata import PackageNotFoundError, version as _version

try:
    __version__ = _version("neuroadapt")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"
