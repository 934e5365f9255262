"""Sliding variable (6) of paper 004:

    s = ed_a + lambda e_a + alpha e_u,   e_a = q_a - q_ad,  e_u = q_u - q_ud = q_u,

q_a = [x, y, l], q_u = [phi, theta], lambda = diag(0.9, 1.0, 1.1) [1/s],
alpha = [[-2, 0], [0, -4], [0, 0]] [m/(s rad)].  With alpha < 0 the swing enters s
so that on s = 0 the trolley moves with the payload (swing damping; sign checked in
docs/crane.md).  A linear map of [reference; state] (``systems.stacked_gain``: a Drake
Multiplexer and MatrixGain, C++, sampled by the discrete controller and networks).
"""

from dataclasses import dataclass, field

import numpy as np

from neuroadapt.params import check_positive, check_size, validated
from neuroadapt.systems.stacked_gain import StackedGain

N_A, N_U = 3, 2
N_Q = N_A + N_U
SLIDING_LABELS = ["s_x [m/s]", "s_y [m/s]", "s_l [m/s]"]


@dataclass
class SlidingParams:
    """lambda_per_s : diag(lambda) [1/s] (0.9, 1.0, 1.1);
    alpha : alpha as a row-major 3 x 2 list [m/(s rad)] ([-2, 0, 0, -4, 0, 0])."""

    lambda_per_s: list[float] = field(default_factory=lambda: [0.9, 1.0, 1.1])
    alpha: list[float] = field(default_factory=lambda: [-2.0, 0.0, 0.0, -4.0, 0.0, 0.0])

    def check(self) -> None:
        check_size("lambda_per_s", self.lambda_per_s, N_A)
        for v in self.lambda_per_s:
            check_positive("lambda_per_s", v)
        check_size("alpha", self.alpha, N_A * N_U)

    def alpha_matrix(self) -> np.ndarray:
        return np.asarray(self.alpha, dtype=float).reshape(N_A, N_U)


def sliding_variable(p: SlidingParams, x, ref) -> np.ndarray:
    """s (3) from state x = [q; qd] (10) and reference [q_ad, qd_ad, qdd_ad] (9)."""
    x = np.asarray(x, dtype=float)
    ref = np.asarray(ref, dtype=float)
    ea = x[:N_A] - ref[:N_A]
    eda = x[N_Q:N_Q + N_A] - ref[N_A:2 * N_A]
    return eda + np.asarray(p.lambda_per_s) * ea + p.alpha_matrix() @ x[N_A:N_Q]


def sliding_matrix(p: SlidingParams) -> np.ndarray:
    """S with s = S [reference (9); state (10)], shape (3, 19)."""
    lam = np.diag(np.asarray(p.lambda_per_s, dtype=float))
    s = np.zeros((N_A, 3 * N_A + 2 * N_Q))
    s[:, 0:N_A] = -lam                      # -lambda q_ad
    s[:, N_A:2 * N_A] = -np.eye(N_A)        # -qd_ad
    o = 3 * N_A
    s[:, o:o + N_A] = lam                   # lambda q_a
    s[:, o + N_A:o + N_Q] = p.alpha_matrix()  # alpha q_u
    s[:, o + N_Q:o + N_Q + N_A] = np.eye(N_A)  # qd_a
    return s


class CraneSlidingVariable(StackedGain):
    """s = ed_a + lambda e_a + alpha e_u (eq. 6), feedthrough: s = S [reference; state].

    Input ports: ``state`` (10) [q (m, m, m, rad, rad); qd (m/s, m/s, m/s, rad/s,
    rad/s)]; ``reference`` (9) [q_ad (m); qd_ad (m/s); qdd_ad (m/s^2)].
    Output ports: ``sliding`` (3) s [m/s].
    """

    def __init__(self, params: SlidingParams = SlidingParams()):
        params = validated(params)
        super().__init__([("reference", 3 * N_A), ("state", 2 * N_Q)], sliding_matrix(params),
                         "sliding", export_order=["state", "reference"], gain_name="s")
        self.params = params


def disturbance_feature_matrix(p: SlidingParams) -> np.ndarray:
    """F with [s_1, xd_1, s_2, yd_2, s_3, ld_3] = F [reference (9); state (10)], shape (6, 19):
    per axis the sliding variable s_i and the axis velocity, the disturbance network's inputs."""
    s = sliding_matrix(p)
    f = np.zeros((2 * N_A, s.shape[1]))
    for i in range(N_A):
        f[2 * i] = s[i]
        f[2 * i + 1, 3 * N_A + N_Q + i] = 1.0
    return f


class DisturbanceFeatures(StackedGain):
    """The disturbance network's inputs per axis, (s_i, qd_i), feedthrough.

    Input ports: ``state`` (10) [q (m, m, m, rad, rad); qd (m/s, m/s, m/s, rad/s,
    rad/s)]; ``reference`` (9) [q_ad (m); qd_ad (m/s); qdd_ad (m/s^2)].
    Output ports: ``features`` (6) [s_x, xd, s_y, yd, s_l, ld] [m/s], axis-major.
    """

    def __init__(self, params: SlidingParams = SlidingParams()):
        params = validated(params)
        super().__init__([("reference", 3 * N_A), ("state", 2 * N_Q)],
                         disturbance_feature_matrix(params), "features",
                         export_order=["state", "reference"], gain_name="gain")
        self.params = params
