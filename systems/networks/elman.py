"""Elman network kernel (pure numpy) with Gaussian hidden units.

Paper 002, eqs. (12)-(15): the hidden layer sees the current input and the
context layer; the context units hold the previous hidden outputs with a fixed
feedback weight; only the output weights W are adapted (W' = Gamma h r^T).

Reading used here (the printed (12) is garbled): with Gaussian units
g_j(x) = exp(-||x - c_j||^2 / (2 b^2)) and context u(k) = h(k - 1),

    h(k) = (1 - rho) g(x(k)) + rho u(k),        0 <= rho < 1
    f_hat(k) = W^T h(k)

rho is the fixed context feedback weight (rho = 0 is a static RBF network); the
steady-state hidden output for a constant input is g(x), independent of rho.
"""
from __future__ import annotations

import numpy as np

from neuroadapt.systems.networks.fixed_rbf import gaussian_features


def elman_hidden(x, context: np.ndarray, centres: np.ndarray, width: float,
                 feedback: float) -> np.ndarray:
    """h(k) = (1 - rho) g(x(k)) + rho h(k - 1); ``context`` is h(k - 1), shape (m,)."""
    g = gaussian_features(x, centres, width)
    return (1.0 - feedback) * g + feedback * np.asarray(context, dtype=float)


def elman_output(weights: np.ndarray, hidden: np.ndarray) -> np.ndarray:
    """f_hat = W^T h, shape (n_outputs,)."""
    return hidden @ weights


def elman_law(weights: np.ndarray, hidden: np.ndarray, r, gamma: float,
              e_mod: float = 0.0) -> np.ndarray:
    """dW/dt = Gamma h r^T - e_mod Gamma ||r|| W  (eq. 15; e_mod = 0 as printed).

    The second term is the e-modification of Lewis' NN robot controller with the
    paper's printed k (= 0.001) as e_mod.
    """
    r = np.asarray(r, dtype=float)
    w_dot = gamma * np.outer(hidden, r)
    if e_mod:
        w_dot -= e_mod * gamma * np.linalg.norm(r) * weights
    return w_dot
