"""Reduced model (5) of an under-actuated mechanical system (paper 004, Sec. 3.1).

The full model M(q) qdd + c(q, qd) + G(q) + D = [u; 0] (eq. 1, c = C(q, qd) qd) is
partitioned into the first ``n_a`` actuated coordinates q_a and the rest q_u
(eq. 2).  Eliminating qdd_u with the unactuated rows (eq. 4),

    qdd_u = -M22^-1 (M21 qdd_a + c_u + G_u)                                   (4)

gives the actuated dynamics (5)

    Mbar qdd_a + cbar + Gbar + D = u,
    Mbar = M11 - M12 M22^-1 M21,  cbar = c_a - M12 M22^-1 c_u,  Gbar = G_a - M12 M22^-1 G_u.

Reading: the paper prints the velocity term as Cbar(q, qd) qd_u with
Cbar = C12 - M12 M22^-1 C22; that drops the C11 qd_a and C21 qd_a parts (non-zero for
a hoisting crane: they carry ld).  The exact reduction keeps the whole bias, cbar
above, which for qd_a = 0 equals the printed Cbar qd_u.  Pure numpy, no state.
"""
from __future__ import annotations

import numpy as np


def reduce_model(m, c, g, n_a: int):
    """(Mbar, cbar, Gbar) of eq. (5) from M (n, n), c = C qd (n,), G (n,).

    Mbar is (n_a, n_a) symmetric positive definite when M is; cbar, Gbar are (n_a,).
    """
    m = np.asarray(m, dtype=float)
    c = np.asarray(c, dtype=float)
    g = np.asarray(g, dtype=float)
    n = m.shape[0]
    if not 0 < n_a < n:
        raise ValueError(f"n_a: must be in [1, {n - 1}] (got {n_a})")
    m11, m12 = m[:n_a, :n_a], m[:n_a, n_a:]
    m21, m22 = m[n_a:, :n_a], m[n_a:, n_a:]
    k = np.linalg.solve(m22, np.column_stack([m21, c[n_a:], g[n_a:]])).T   # rows: M22^-1 (.)
    # k[:n_a] = (M22^-1 M21)^T, k[n_a] = M22^-1 c_u, k[n_a + 1] = M22^-1 G_u
    mbar = m11 - m12 @ k[:n_a].T
    cbar = c[:n_a] - m12 @ k[n_a]
    gbar = g[:n_a] - m12 @ k[n_a + 1]
    return mbar, cbar, gbar


def unactuated_acceleration(m, c, g, qdd_a, n_a: int) -> np.ndarray:
    """qdd_u of eq. (4) for a given qdd_a."""
    m = np.asarray(m, dtype=float)
    rhs = m[n_a:, :n_a] @ np.asarray(qdd_a, dtype=float) + np.asarray(c)[n_a:] + np.asarray(g)[n_a:]
    return -np.linalg.solve(m[n_a:, n_a:], rhs)
