"""Growing Gaussian RBF network of the ABNC (paper 000, Sec. II.C), pure numpy.

The network (eq. 8) is

    y = W0 + sum_k W_k phi_k(x),   phi_k = exp(-||x - mu_k||^2 / s_k^2)

with bias ``W0`` (p), weights ``W_k`` (p), centres ``mu_k`` (n) and widths ``s_k``.
Every parameter is adapted.  The update rule (14) prescribes the rate of the
network OUTPUT,

    sigma_dot = -Lambda e - Omega * sigma,                               (14)

and the parameters follow through the pseudoinverse of the output gradient,

    sigma_dot = grad_g . w_dot  (16),   w_dot = pinv(grad_g) sigma_dot  (18)

with grad_g the p x P Jacobian of (17).  Because the bias block of grad_g is the
identity, grad_g has full row rank and pinv(G) = G^T (G G^T)^-1 (a p x p solve).
With zero neurons only the bias moves, as the paper says.

Fixed-capacity state
--------------------
A network with n inputs, p outputs and capacity N (N_max) is one flat vector

    [m, k, W0 (p), W (N*p, row k = neuron k), mu (N*n), s (N), sigma (p)]

``m`` is the active neuron count, ``k`` the sample (iteration) count used by the
dead zone, ``sigma`` the output published for the current sample.  Rows >= m are
unused (zeros) and never enter the arithmetic.  The parameter vector w of (17) is
ordered here as [W0, W, mu, s] (blocks) instead of neuron by neuron; the
pseudoinverse solution is the same up to that permutation.

Discrete form (controller period dt): one step of the algorithm box of Sec. II.C:

    eps = max(eps_max r^k, eps_min)               dead zone
    if ||e|| > eps:
        w <- w + dt pinv(G(x)) sigma_dot          (14), (18), forward Euler
        if m < N_max and novel(x): add a neuron at x
    sigma <- g(x, w)

Growth reading (papers/README): add a neuron at the current input when the error
is outside the dead zone, m < N_max, and the distance d to the nearest centre
exceeds ``novelty_distance``; its width is kappa_p * d (for the first neuron
kappa_p * novelty_distance) and its weight is zero, so the output does not jump
(MRAN, ref. [12] of the paper).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from systems.validation import (check_int, check_nonnegative, check_positive,
                                check_range, check_shape, check_size)


@dataclass(frozen=True)
class GrowingRbfParams:
    """Parameters of one growing RBF network.

    Parameters
    ----------
    n_inputs, n_outputs : network input size n and output size p.
    n_max : capacity N_max (neurons).
    Lambda : p x p gain on the tracking error in (14) (flattened row-major, p*p).
    Omega : p leak gains in (14) [1/s].
    eps_max, eps_min, r : dead zone eps = max(eps_max r^k, eps_min), 0 < r < 1.
    kappa_p : overlap factor, new width = kappa_p * distance to nearest centre.
    novelty_distance : input-space distance a new neuron must be from every centre.
    period_s : update period dt [s].
    min_width : widths are kept at |s| >= min_width so that (17) stays finite.
    freeze_at_s : learning switch: parameters stop changing from this time on.
    """

    n_inputs: int
    n_outputs: int = 1
    n_max: int = 20
    Lambda: tuple = (1.0,)
    Omega: tuple = (1.0,)
    eps_max: float = 0.002
    eps_min: float = 0.001
    r: float = 0.877
    kappa_p: float = 2.5
    novelty_distance: float = 0.01
    period_s: float = 0.02
    min_width: float = 1e-6
    freeze_at_s: float = float("inf")

    def __post_init__(self):
        check_int("n_inputs", self.n_inputs, lo=1)
        check_int("n_outputs", self.n_outputs, lo=1)
        check_int("n_max", self.n_max, lo=0)
        p = self.n_outputs
        check_size("Lambda", np.ravel(self.Lambda), p * p)
        check_size("Omega", self.Omega, p)
        check_nonnegative("Omega", float(np.min(self.Omega)))
        check_positive("eps_max", self.eps_max)
        check_positive("eps_min", self.eps_min)
        if self.eps_min > self.eps_max:
            raise ValueError(f"eps_min: must be <= eps_max ({self.eps_max}) (got {self.eps_min})")
        check_range("r", self.r, 0.0, 1.0, lo_open=True, hi_open=True)
        check_positive("kappa_p", self.kappa_p)
        check_positive("novelty_distance", self.novelty_distance)
        check_positive("period_s", self.period_s)
        check_positive("min_width", self.min_width)
        if not self.freeze_at_s >= 0:
            raise ValueError(f"freeze_at_s: must be >= 0 (got {self.freeze_at_s})")

    @property
    def Lambda_matrix(self) -> np.ndarray:
        p = self.n_outputs
        return np.asarray(self.Lambda, dtype=float).reshape(p, p)


@dataclass(frozen=True)
class Layout:
    """Index slices of the flat state vector (see module docstring)."""

    n: int
    p: int
    N: int
    size: int = field(init=False)

    def __post_init__(self):
        object.__setattr__(self, "size", 2 + self.p + self.N * self.p + self.N * self.n
                           + self.N + self.p)

    @property
    def bias(self):
        return slice(2, 2 + self.p)

    @property
    def weights(self):
        a = 2 + self.p
        return slice(a, a + self.N * self.p)

    @property
    def centres(self):
        a = 2 + self.p + self.N * self.p
        return slice(a, a + self.N * self.n)

    @property
    def widths(self):
        a = 2 + self.p + self.N * self.p + self.N * self.n
        return slice(a, a + self.N)

    @property
    def output(self):
        return slice(self.size - self.p, self.size)


def layout_of(params: GrowingRbfParams) -> Layout:
    return Layout(params.n_inputs, params.n_outputs, params.n_max)


def unpack(state: np.ndarray, lay: Layout):
    """Views (m, k, W0, W[m x p], mu[m x n], s[m]) of the active part of ``state``."""
    m = int(round(state[0]))
    W = state[lay.weights].reshape(lay.N, lay.p)[:m]
    mu = state[lay.centres].reshape(lay.N, lay.n)[:m]
    s = state[lay.widths][:m]
    return m, int(round(state[1])), state[lay.bias], W, mu, s


def basis(x: np.ndarray, mu: np.ndarray, s: np.ndarray):
    """Gaussian basis phi (m) and the squared distances ||x - mu_k||^2 (m)."""
    diff = x[None, :] - mu
    d2 = np.einsum("ij,ij->i", diff, diff)
    return np.exp(-d2 / (s * s)), diff, d2


def network_output(x, W0, W, mu, s) -> np.ndarray:
    """Eq. (8): y = W0 + W^T phi(x)."""
    if W.shape[0] == 0:
        return np.array(W0, dtype=float, copy=True)
    phi, _, _ = basis(x, mu, s)
    return W0 + phi @ W


def output_gradient(x, W0, W, mu, s) -> np.ndarray:
    """Eq. (17): Jacobian d y / d w, shape (p, P), w ordered [W0, W, mu, s].

    d y_j / d W0_j = 1;  d y_j / d W_kj = phi_k;
    d y / d mu_k = 2 phi_k / s_k^2 W_k (x - mu_k)^T;
    d y / d s_k  = 2 phi_k / s_k^3 W_k ||x - mu_k||^2.
    """
    p = W0.shape[0]
    m, n = mu.shape
    phi, diff, d2 = basis(x, mu, s) if m else (np.zeros(0), np.zeros((0, n)), np.zeros(0))
    G = np.zeros((p, p + m * p + m * n + m))
    G[:, :p] = np.eye(p)
    # weights: W is (m, p) row-major -> column p + k*p + j holds phi_k in row j
    G[:, p:p + m * p] = phi[None, :] if p == 1 else np.kron(phi[None, :], np.eye(p))
    a = p + m * p
    coef = 2.0 * phi / (s * s)                                   # (m,)
    # centres: (p, m, n) = W[k, j] * coef_k * diff[k, :]
    G[:, a:a + m * n] = (W.T[:, :, None] * (coef[:, None] * diff)[None, :, :]).reshape(p, m * n)
    a += m * n
    G[:, a:a + m] = W.T * (coef * d2 / s)[None, :]
    return G


def pinv_step(G: np.ndarray, sigma_dot: np.ndarray) -> np.ndarray:
    """Eq. (18): w_dot = pinv(G) sigma_dot = G^T (G G^T)^-1 sigma_dot (G full row rank)."""
    if G.shape[0] == 1:
        return G[0] * (sigma_dot[0] / (G[0] @ G[0]))
    return G.T @ np.linalg.solve(G @ G.T, sigma_dot)


def dead_zone(k: int, params: GrowingRbfParams) -> float:
    """eps = max(eps_max r^k, eps_min), k the sample count."""
    return max(params.eps_max * params.r ** k, params.eps_min)


def initial_state(params: GrowingRbfParams, bias=None) -> np.ndarray:
    """Zero neurons, bias ``bias`` (default zero), output = bias."""
    lay = layout_of(params)
    z = np.zeros(lay.size)
    if bias is not None:
        z[lay.bias] = bias
        z[lay.output] = bias
    return z


def step(state: np.ndarray, x: np.ndarray, e: np.ndarray, t: float,
         params: GrowingRbfParams, lay: Layout | None = None) -> np.ndarray:
    """One controller sample: dead zone, update (14)+(18), growth, new output.

    Parameters
    ----------
    state : flat network state (layout in the module docstring); not modified.
    x : network input at this sample (n).
    e : tracking error of the stage this network serves (p).
    t : time [s] (for the learning switch ``freeze_at_s``).

    Returns
    -------
    The new state; its output slot holds g(x, w_new).
    """
    lay = lay or layout_of(params)
    new = state.copy()
    m, k, W0, W, mu, s = unpack(new, lay)
    learning = t < params.freeze_at_s
    if learning and np.linalg.norm(e) > dead_zone(k, params):
        sigma = network_output(x, W0, W, mu, s)
        sigma_dot = -params.Lambda_matrix @ e - np.asarray(params.Omega) * sigma
        G = output_gradient(x, W0, W, mu, s)
        w_dot = pinv_step(G, sigma_dot)
        dt = params.period_s
        p, n = lay.p, lay.n
        W0 += dt * w_dot[:p]
        a = p
        W += dt * w_dot[a:a + m * p].reshape(m, p)
        a += m * p
        mu += dt * w_dot[a:a + m * n].reshape(m, n)
        a += m * n
        s += dt * w_dot[a:a + m]
        np.copysign(np.maximum(np.abs(s), params.min_width), s, out=s)
        if m < lay.N:
            d = float(np.sqrt(np.min(basis(x, mu, s)[2]))) if m else np.inf
            if d > params.novelty_distance:
                width = params.kappa_p * (d if m else params.novelty_distance)
                add_neuron(new, x, width, lay)
    new[1] = k + 1
    m, _, W0, W, mu, s = unpack(new, lay)
    new[lay.output] = network_output(x, W0, W, mu, s)
    return new


def add_neuron(state: np.ndarray, centre: np.ndarray, width: float, lay: Layout) -> None:
    """Append a neuron (zero weight) at ``centre`` with ``width`` in place."""
    m = int(round(state[0]))
    if m >= lay.N:
        raise ValueError(f"network full: n_max = {lay.N}")
    state[lay.centres.start + m * lay.n: lay.centres.start + (m + 1) * lay.n] = centre
    state[lay.widths.start + m] = width
    state[lay.weights.start + m * lay.p: lay.weights.start + (m + 1) * lay.p] = 0.0
    state[0] = m + 1


def evaluate_many(state: np.ndarray, X: np.ndarray, lay: Layout) -> np.ndarray:
    """Network output at many inputs X (k x n) for a frozen state (plots, Fig. 3c)."""
    m, _, W0, W, mu, s = unpack(state, lay)
    if m == 0:
        return np.tile(W0, (X.shape[0], 1))
    d2 = ((X[:, None, :] - mu[None, :, :]) ** 2).sum(-1)
    return W0[None, :] + np.exp(-d2 / (s * s)[None, :]) @ W
