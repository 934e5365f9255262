"""Root conftest: makes the repository importable when the package is not installed
and keeps matplotlib off-screen in tests."""
import os

os.environ.setdefault("MPLBACKEND", "Agg")
