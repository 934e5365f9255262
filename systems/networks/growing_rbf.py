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

    [m, k, W0 (p), neuron 1 .. neuron N, sigma (p)],  neuron k = [W_k (p), mu_k (n), s_k]

``m`` is the active neuron count, ``k`` the sample (iteration) count used by the
dead zone, ``sigma`` the output published for the current sample.  Neuron rows
>= m are unused (zeros) and never enter the arithmetic.  The slice from W0 to the
last active neuron is exactly the parameter vector w of (17), in its order
[W0, W_1, mu_1, s_1, ..., W_m, mu_m, s_m].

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

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from neuroadapt.params import (check_int, check_nonnegative, check_positive,
                                check_range, check_shape, check_size, fmt)


@dataclass
class GrowingRbfParams:
    """Parameters of one growing RBF network.

    Parameters (the scenario's keys)
    ----------
    n_max : capacity N_max (neurons).
    Lambda : p x p gain on the tracking error in (14) (flattened row-major, p*p).
    Omega : p leak gains in (14) [1/s].
    eps_max, eps_min, r : dead zone eps = max(eps_max r^k, eps_min), 0 < r < 1.
    kappa_p : overlap factor, new width = kappa_p * distance to nearest centre.
    novelty_distance : input-space distance a new neuron must be from every centre.
    min_width : widths are kept at |s| >= min_width so that (17) stays finite.
    freeze_at_s : learning switch: parameters stop changing from this time on.

    Set by the diagram that places the network, never by a scenario: the input size n,
    the output size p and the update period dt [s].  ``placed(n, p, dt)`` returns the
    copy a network is built from; they are plain attributes, not fields, so a scenario
    neither shows nor accepts them.
    """

    n_inputs = 0                       # set by placed(): not dataclass fields
    n_outputs = 1
    period_s = 0.02

    n_max: int = 20
    Lambda: list[float] = field(default_factory=lambda: [1.0])
    Omega: list[float] = field(default_factory=lambda: [1.0])
    eps_max: float = 0.002
    eps_min: float = 0.001
    r: float = 0.877
    kappa_p: float = 2.5
    novelty_distance: float = 0.01
    min_width: float = 1e-6
    freeze_at_s: float = float("inf")

    def placed(self, n_inputs: int, n_outputs: int, period_s: float) -> "GrowingRbfParams":
        """A copy with the sizes and the period of the place the network sits in."""
        check_int("n_inputs", n_inputs, lo=1)
        check_int("n_outputs", n_outputs, lo=1)
        check_positive("period_s", period_s)
        q = dataclasses.replace(self)
        q.n_inputs, q.n_outputs, q.period_s = int(n_inputs), int(n_outputs), float(period_s)
        return q

    def check(self) -> None:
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
        check_positive("min_width", self.min_width)
        if not self.freeze_at_s >= 0:
            raise ValueError(f"freeze_at_s: must be >= 0 (got {fmt(self.freeze_at_s)})")

    @property
    def Lambda_matrix(self) -> np.ndarray:
        return self._arrays[0]

    @property
    def Omega_array(self) -> np.ndarray:
        return self._arrays[1]

    @property
    def _single_output_gains(self):
        """(-Lambda, Omega, dt) as floats for the single-output path of ``step``."""
        try:
            return self.__dict__["_cached_p1"]
        except KeyError:
            g = (-float(np.ravel(self.Lambda)[0]), float(np.ravel(self.Omega)[0]),
                 float(self.period_s))
            object.__setattr__(self, "_cached_p1", g)
            return g

    @property
    def _arrays(self):
        try:
            return self.__dict__["_cached_arrays"]
        except KeyError:
            p = self.n_outputs
            arrs = (np.asarray(self.Lambda, dtype=float).reshape(p, p),
                    np.asarray(self.Omega, dtype=float))
            object.__setattr__(self, "_cached_arrays", arrs)
            return arrs


@dataclass(frozen=True)
class Layout:
    """Where things are in the flat state vector (see module docstring).

    Attributes (set from n, p, N): ``row`` = p + n + 1 (one neuron's parameters),
    ``size``, and the slices ``bias``, ``neurons``, ``output``.
    """

    n: int
    p: int
    N: int

    def __post_init__(self):
        row = self.p + self.n + 1
        a = 2 + self.p
        size = a + self.N * row + self.p
        for name, value in (("row", row), ("size", size), ("bias", slice(2, a)),
                            ("neurons", slice(a, a + self.N * row)),
                            ("output", slice(size - self.p, size))):
            object.__setattr__(self, name, value)


def layout_of(params: GrowingRbfParams) -> Layout:
    return Layout(params.n_inputs, params.n_outputs, params.n_max)


def neuron_block(state: np.ndarray, lay: Layout, m: int | None = None) -> np.ndarray:
    """View (m x (p+n+1)) of the active neuron rows [W_k, mu_k, s_k] of ``state``."""
    m = int(state[0]) if m is None else m
    a = lay.neurons.start
    return state[a:a + m * lay.row].reshape(m, lay.row)


def unpack(state: np.ndarray, lay: Layout):
    """Views (m, k, W0 (p), W (m x p), mu (m x n), s (m)) into ``state``."""
    m = int(state[0])
    P = neuron_block(state, lay, m)
    p, n = lay.p, lay.n
    return m, int(state[1]), state[lay.bias], P[:, :p], P[:, p:p + n], P[:, p + n]


def network_output(x, W0, W, mu, s) -> np.ndarray:
    """Eq. (8): y = W0 + W^T phi(x), phi_k = exp(-||x - mu_k||^2 / s_k^2)."""
    if W.shape[0] == 0:
        return np.array(W0, dtype=float, copy=True)
    D = x - mu
    return W0 + np.exp(-np.einsum("ij,ij->i", D, D) / (s * s)) @ W


def output_gradient(x, W0, W, mu, s) -> np.ndarray:
    """Eq. (17): the p x P Jacobian d y / d w in the order of (17).

    d y_j / d W0_j = 1;  d y_j / d W_kj = phi_k;
    d y / d mu_k = 2 phi_k / s_k^2 W_k (x - mu_k)^T;
    d y / d s_k  = 2 phi_k / s_k^3 W_k ||x - mu_k||^2.
    """
    p = W0.shape[0]
    m, n = mu.shape
    G = np.zeros((p, p + m * (p + n + 1)))
    G[:, :p] = np.eye(p)
    if m == 0:
        return G
    D = x - mu
    d2 = np.einsum("ij,ij->i", D, D)
    phi = np.exp(-d2 / (s * s))
    c = 2.0 * phi / (s * s)
    blocks = np.empty((p, m, p + n + 1))
    blocks[:, :, :p] = np.eye(p)[:, None, :] * phi[None, :, None]
    blocks[:, :, p:p + n] = W.T[:, :, None] * (c[:, None] * D)[None, :, :]
    blocks[:, :, p + n] = W.T * (c * d2 / s)[None, :]
    G[:, p:] = blocks.reshape(p, -1)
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
    The new state; its output slot holds g(x, w_new).  Same arithmetic as
    ``step_inplace`` on a copy.
    """
    new = state.copy()
    step_inplace(new, x, e, t, params, lay)
    return new


def step_inplace(z: np.ndarray, x: np.ndarray, e: np.ndarray, t: float,
                 params: GrowingRbfParams, lay: Layout | None = None,
                 work: "Workspace | None" = None) -> None:
    """``step`` done in place on the state vector ``z`` (e.g. a Drake discrete state).

    For a single output, pinv(G) sigma_dot = G^T sigma_dot / (G G^T) (18).  With
    phi_k, d_k = x - mu_k, d2_k = ||d_k||^2 and c_k = 2 phi_k W_k / s_k^2, the neuron
    rows of G^T are [phi_k, c_k d_k, c_k d2_k / s_k] (17), so

        G G^T = 1 + sum_k phi_k^2 + c_k^2 d2_k (1 + d2_k / s_k^2),

    and, with lam = dt sigma_dot / (G G^T) and g_k = lam c_k, the update is
    W0 += lam, W_k += lam phi_k, mu_k += g_k d_k, s_k += g_k d2_k / s_k.  The
    new centre gives x - mu_k' = (1 - g_k) d_k, so the new output (and the
    novelty distance) needs d2_k' = (1 - g_k)^2 d2_k and no second pass over
    the inputs.  The multi-output case goes through ``output_gradient`` and
    ``pinv_step``.  Vectorised over neurons throughout: about 40 numpy calls when
    learning and 14 inside the dead zone, most writing into the scratch arrays of
    ``work`` (a ``Workspace``; a module-level one by default).  Each call costs
    ~1 us (3-12 thousand instructions) whatever its size, which is the whole cost
    of the kernel; see benchmarks/bench_kernels.py.
    """
    lay = lay or layout_of(params)
    m, k, b0 = z[:3].tolist()       # one numpy call for the three leading scalars
    m, k = int(m), int(k)
    n, p = lay.n, lay.p
    z[1] = k + 1
    eps = max(params.eps_max * params.r ** k, params.eps_min)      # dead_zone(k, params)
    if p == 1:
        e0 = e.item(0)
        learn = t < params.freeze_at_s and e0 * e0 > eps * eps
    else:
        learn = t < params.freeze_at_s and float(e @ e) > eps * eps
    if m == 0:
        W0 = z[lay.bias]
        if learn:
            W0 += params.period_s * (-(params.Lambda_matrix @ e) - params.Omega_array * W0)
            if lay.N:
                add_neuron(z, x, params.kappa_p * params.novelty_distance, lay)
        z[lay.output] = W0
        return
    a = lay.neurons.start
    P = z[a:a + m * lay.row].reshape(m, lay.row)
    if p != 1:
        _step_general(z, P, x, e, learn, params, lay)
        return
    w = (work or _WORK).arrays(m, n)
    ones, d2, ss, q, v, h, g, g_col, R, phi, D, d2_s, U, U_w = w
    W, mu, s = P[:, 0], P[:, 1:1 + n], P[:, 1 + n]
    np.subtract(x, mu, out=D)
    np.vecdot(D, D, out=d2)
    np.multiply(s, s, out=ss)
    np.divide(d2, ss, out=q)                        # d2 / s^2
    if not learn:
        np.negative(q, out=q)
        z[-1] = b0 + float(np.exp(q, out=q).dot(W))
        return
    np.negative(q, out=phi)
    np.exp(phi, out=phi)
    lam_e, omega, dt = params._single_output_gains
    sigma_dot = lam_e * e0 - omega * (b0 + float(phi.dot(W)))
    np.multiply(phi, W, out=g)
    g /= ss                                         # c / 2
    np.multiply(g, d2, out=v)
    v *= g                                          # c^2 d2 / 4
    q += ones                                       # 1 + d2 / s^2
    lam = dt * sigma_dot / (1.0 + float(phi.dot(phi)) + 4.0 * float(v.dot(q)))
    b0 += lam
    z[2] = b0
    g *= 2.0 * lam                                  # g = lam c
    # lam * (neuron rows of G^T) = g * [phi, d, d2/s] with lam * phi in the weight
    # column: one broadcast product and one contiguous add update every parameter
    np.divide(d2, s, out=d2_s)
    np.multiply(R, g_col, out=U)
    np.multiply(phi, lam, out=U_w)
    P += U
    np.subtract(ones, g, out=h)
    h *= h
    h *= d2                                         # new squared distances ||x - mu'||^2
    np.multiply(s, s, out=ss)
    if min(ss.tolist()) <= params.min_width * params.min_width:
        np.copysign(np.maximum(np.abs(s), params.min_width), s, out=s)
        np.multiply(s, s, out=ss)
    if m < lay.N:
        d = math.sqrt(min(h.tolist()))
        if d > params.novelty_distance:
            # the new neuron has zero weight: it does not change the output
            add_neuron(z, x, params.kappa_p * d, lay)
    h /= ss
    np.negative(h, out=h)
    z[-1] = b0 + float(np.exp(h, out=h).dot(W))


class Workspace:
    """Scratch arrays of the single-output ``step_inplace``, one set per neuron count.

    Pure scratch: nothing in it survives from one call to the next, so one
    workspace may serve any number of networks called one after the other (not
    concurrently from several threads).  A LeafSystem keeps its own.
    """

    def __init__(self):
        self._sets = {}

    def arrays(self, m: int, n: int):
        try:
            return self._sets[m, n]
        except KeyError:
            pass
        d2, ss, q, v, h = (np.empty(m) for _ in range(5))
        g_col = np.empty((m, 1))
        R = np.empty((m, n + 2))                        # [phi, d (n), d2 / s]
        U = np.empty((m, n + 2))                        # lam * (rows of G^T)
        ones = np.ones(m)
        ones.flags.writeable = False
        w = (ones, d2, ss, q, v, h, g_col[:, 0], g_col, R, R[:, 0], R[:, 1:1 + n],
             R[:, 1 + n], U, U[:, 0])
        self._sets[m, n] = w
        return w


_WORK = Workspace()


def _step_general(z, P, x, e, learn, params, lay):
    """Multi-output update through ``output_gradient`` and ``pinv_step`` (in place)."""
    m, n, p = P.shape[0], lay.n, lay.p
    W0 = z[lay.bias]
    if learn:
        W, mu, s = P[:, :p], P[:, p:p + n], P[:, p + n]
        sigma = network_output(x, W0, W, mu, s)
        w_dot = pinv_step(output_gradient(x, W0, W, mu, s),
                          -(params.Lambda_matrix @ e) - params.Omega_array * sigma)
        W0 += params.period_s * w_dot[:p]
        P += params.period_s * w_dot[p:].reshape(m, lay.row)
        s = P[:, p + n]
        if np.abs(s).min() < params.min_width:
            np.copysign(np.maximum(np.abs(s), params.min_width), s, out=s)
        if m < lay.N:
            D = x - P[:, p:p + n]
            d = float(np.sqrt(np.einsum("ij,ij->i", D, D).min()))
            if d > params.novelty_distance:
                add_neuron(z, x, params.kappa_p * d, lay)
    z[lay.output] = network_output(x, W0, P[:, :p], P[:, p:p + n], P[:, p + n])


def add_neuron(state: np.ndarray, centre: np.ndarray, width: float, lay: Layout) -> None:
    """Append a neuron (zero weight) at ``centre`` with ``width``, in place."""
    m = int(state[0])
    if m >= lay.N:
        raise ValueError(f"network full: n_max = {lay.N}")
    a = lay.neurons.start + m * lay.row
    state[a:a + lay.p] = 0.0
    state[a + lay.p:a + lay.p + lay.n] = centre
    state[a + lay.p + lay.n] = width
    state[0] = m + 1


def evaluate_many(state: np.ndarray, X: np.ndarray, lay: Layout) -> np.ndarray:
    """Network output (k x p) at many inputs X (k x n) for a fixed state (Fig. 3c)."""
    m, _, W0, W, mu, s = unpack(state, lay)
    if m == 0:
        return np.tile(W0, (X.shape[0], 1))
    d2 = ((X[:, None, :] - mu[None, :, :]) ** 2).sum(-1)
    return W0[None, :] + np.exp(-d2 / (s * s)[None, :]) @ W


class StackedWorkspace:
    """Scratch arrays of ``step_stacked_full_inplace`` (K networks of N neurons, n inputs)."""

    def __init__(self):
        self._sets = {}

    def arrays(self, K: int, N: int, n: int):
        try:
            return self._sets[K, N, n]
        except KeyError:
            pass
        d2, ss, q, v, h = (np.empty((K, N)) for _ in range(5))
        g_col = np.empty((K, N, 1))
        R = np.empty((K, N, n + 2))                     # [phi, d (n), d2 / s]
        U = np.empty((K, N, n + 2))
        ones = np.ones((K, N))
        ones.flags.writeable = False
        k1 = [np.empty(K) for _ in range(4)]
        w = (ones, d2, ss, q, v, h, g_col[:, :, 0], g_col, R, R[:, :, 0], R[:, :, 1:1 + n],
             R[:, :, 1 + n], U, U[:, :, 0], np.empty((K, 1)), *k1)
        self._sets[K, N, n] = w
        return w

    @staticmethod
    def views(Z: np.ndarray, K: int, lay: Layout):
        """Views (Zr, P, W, mu, s, count, bias, output) into ``Z`` (plain slicing: a
        few hundred nanoseconds each, cheaper than any cache key)."""
        N, n, row = lay.N, lay.n, lay.row
        Zr = Z.reshape(K, lay.size)
        a = lay.neurons.start
        P = Zr[:, a:a + N * row].reshape(K, N, row)
        return (Zr, P, P[:, :, 0], P[:, :, 1:1 + n], P[:, :, 1 + n], Zr[:, 1], Zr[:, 2],
                Zr[:, -1])


def stacked_full(Z: np.ndarray, K: int, lay: Layout) -> bool:
    """True when the K single-output networks stacked in ``Z`` (each ``lay.size`` long)
    all hold ``lay.N`` neurons, the case ``step_stacked_full_inplace`` handles."""
    return lay.p == 1 and lay.N > 0 and bool(
        (Z.reshape(K, lay.size)[:, 0] == lay.N).all())


def step_stacked_full_inplace(Z: np.ndarray, K: int, x: np.ndarray, e: np.ndarray,
                              learn: bool, omega: np.ndarray, period_s: float,
                              min_width: float, lay: Layout,
                              work: "StackedWorkspace") -> None:
    """``step_inplace`` for K single-output networks at once, in place.

    ``Z`` holds K state vectors of layout ``lay`` (p = 1) one after the other, every
    network full (m = N, so no growth; check with ``stacked_full``), all with the
    same input ``x`` (n); ``e`` (K) their scalar errors with a unit Lambda (the
    caller forms Lambda_j . e; sigma_dot_j = -e_j - omega_j sigma_j, (14)),
    ``omega`` (K) their leaks, ``learn`` the dead-zone
    decision (made by the caller).  The arithmetic is that of ``step_inplace``
    operation by operation (row dots through ``np.vecdot``), so the result equals K
    separate calls; it costs about as many numpy calls as one.
    """
    (ones, d2, ss, q, v, h, g, g_col, R, phi, D, d2_s, U, U_w,
     t2c, t1, t2, lam, out) = work.arrays(K, lay.N, lay.n)
    Zr, P, W, mu, s, cnt, bias, outp = work.views(Z, K, lay)
    cnt += 1.0
    np.subtract(x, mu, out=D)
    np.vecdot(D, D, out=d2)
    np.multiply(s, s, out=ss)
    np.divide(d2, ss, out=q)
    if not learn:
        np.negative(q, out=q)
        np.exp(q, out=q)
        np.vecdot(q, W, out=out)
        np.add(out, bias, out=outp)                    # output = phi.W + b0
        return
    np.negative(q, out=phi)
    np.exp(phi, out=phi)
    np.vecdot(phi, W, out=t1)
    pw = t1.tolist()
    np.multiply(phi, W, out=g)
    g /= ss
    np.multiply(g, d2, out=v)
    v *= g
    q += ones
    np.vecdot(phi, phi, out=t1)
    np.vecdot(v, q, out=t2)
    # the K scalars in plain floats, operation by operation those of step_inplace:
    # sigma_dot = -e - omega (b0 + phi.W), lam = dt sigma_dot / (1 + phi.phi + 4 v.q)
    pp, vq, b0, ek, om = t1.tolist(), t2.tolist(), bias.tolist(), e.tolist(), omega.tolist()
    lam_l, b_l, two_l = [], [], []
    for k in range(K):
        lk = (-ek[k] - (pw[k] + b0[k]) * om[k]) * period_s / ((pp[k] + 1.0) + vq[k] * 4.0)
        lam_l.append(lk)
        b_l.append(b0[k] + lk)
        two_l.append(lk * 2.0)
    bias[:] = b_l
    lam[:] = lam_l
    t2c[:, 0] = two_l
    g *= t2c
    np.divide(d2, s, out=d2_s)
    np.multiply(R, g_col, out=U)
    np.multiply(phi, lam[:, None], out=U_w)
    P += U
    np.subtract(ones, g, out=h)
    h *= h
    h *= d2
    np.multiply(s, s, out=ss)
    if np.minimum.reduce(ss, axis=None) <= min_width * min_width:
        np.copysign(np.maximum(np.abs(s), min_width), s, out=s)
        np.multiply(s, s, out=ss)
    h /= ss
    np.negative(h, out=h)
    np.exp(h, out=h)
    np.vecdot(h, W, out=out)
    np.add(out, bias, out=outp)
