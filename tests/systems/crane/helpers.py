"""Shared inputs of the crane block tests."""
import numpy as np

from neuroadapt.plants.crane import CraneParams, lagrangian_terms

P = CraneParams()
RNG = np.random.default_rng(5)
X = np.concatenate([[0.2, -0.1, 1.4, 0.15, -0.1], RNG.normal(size=5)])
REF = np.array([1.0, 0.5, 1.5, 0.1, -0.2, 0.05, 0.3, 0.0, -0.1])


def terms(x=X):
    """(M, C qd, G) of the plant's Lagrangian at x."""
    m, c, g = lagrangian_terms(P, x[:5], x[5:])
    return m, c @ x[5:], g
