"""neuroadapt: Drake block diagrams of neural-network adaptive controllers.

The distribution installs this one import root.  Its subpackages live in the
repository's top-level folders (docs/architecture.md, "Layout") and are mapped
here by setuptools' ``package-dir``:

- ``neuroadapt.systems``   blocks (controller stages, networks, actuators, ...)
- ``neuroadapt.plants``    plant LeafSystems and MultibodyPlant builders
- ``neuroadapt.diagrams``  closed loops, ``build(config) -> ClosedLoop``
- ``neuroadapt.scenarios`` scenario schemas, runner, metrics, plots, CLI
"""


def __getattr__(name):
    # ``__version__`` is looked up when asked for: importlib.metadata costs some 60 ms, and
    # every command imports this package first (a Ctrl-C in that time would be a traceback)
    if name == "__version__":
        from importlib.metadata import PackageNotFoundError, version
        try:
            return version("neuroadapt")
        except PackageNotFoundError:  # running from a source tree that is not installed
            return "0+unknown"
    raise AttributeError(f"module 'neuroadapt' has no attribute {name!r}")
