"""Compile a hot law with numba where it is installed; run it as plain Python where not.

    from neuroadapt.compiled import njit

    @njit
    def law(x, y):          # plain numpy / float arithmetic, the paper's notation
        ...

``njit`` is ``numba.njit(cache=True)`` when numba is importable (the optional extra
``speed``, which ``make`` installs) and the identity otherwise: the same function,
the same arithmetic, slower.  ``NEUROADAPT_NO_NUMBA=1`` in the environment forces the
plain path (the tests use it to check that both give the same numbers).

Compiled functions are cached on disk beside their module (``__pycache__``), so only
the first run after an edit pays the compile cost (docs/benchmarks.md gives it).

This module imports nothing of the project (layer 0, beside ``neuroadapt.params``).
"""
from __future__ import annotations

import os

ENABLED = False
if os.environ.get("NEUROADAPT_NO_NUMBA", "") in ("", "0"):
    try:
        import numba as _numba
        ENABLED = True
    except ImportError:          # the optional extra is not installed: plain Python
        _numba = None


def njit(fn=None, **options):
    """``numba.njit(cache=True, **options)`` when numba is enabled, else ``fn`` itself."""
    def wrap(f):
        if not ENABLED:
            return f
        return _numba.njit(cache=True, **options)(f)
    return wrap(fn) if fn is not None else wrap
