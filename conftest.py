"""Root conftest: makes the repository importable when the package is not installed,
keeps matplotlib off-screen in tests, and gives the ``reproduction`` marker its one
meaning: a long run (a paper's case at full length), skipped unless NEUROADAPT_FULL=1.

    .venv/bin/python -m pytest -q                                   # the quick suite
    NEUROADAPT_FULL=1 .venv/bin/python -m pytest -q -m reproduction # only the long runs
"""
import os

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

FULL = os.environ.get("NEUROADAPT_FULL") == "1"


def pytest_collection_modifyitems(config, items):
    if FULL:
        return
    skip = pytest.mark.skip(reason="reproduction: a long run, skipped unless NEUROADAPT_FULL=1")
    for item in items:
        if item.get_closest_marker("reproduction") is not None:
            item.add_marker(skip)
