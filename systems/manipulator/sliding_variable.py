"""Sliding variable of paper 002: e, e_dot, r = e_dot + Lambda e, qr_dot, qr_ddot
(eqs. 3-4, 27), as a linear map of [reference; state] (``systems.stacked_gain``) beside
the same map as a pure function."""
from dataclasses import dataclass, field

import numpy as np

from neuroadapt.params import check_positive, check_size, validated
from neuroadapt.systems.manipulator.joint_reference import N, REFERENCE_SIZE
from neuroadapt.systems.stacked_gain import StackedGain

SLIDING_SIZE = 5 * N     # [e, e_dot, r, qr_dot, qr_ddot]
SLIDING_LABELS = ([f"e{i} [rad]" for i in (1, 2)] + [f"edot{i} [rad/s]" for i in (1, 2)]
                  + [f"r{i} [rad/s]" for i in (1, 2)] + [f"qr_dot{i} [rad/s]" for i in (1, 2)]
                  + [f"qr_ddot{i} [rad/s^2]" for i in (1, 2)])


@dataclass
class SlidingParams:
    """Lambda = diag(lam) > 0 [1/s] of r = e_dot + Lambda e."""

    lam: list[float] = field(default_factory=lambda: [15.0, 15.0])

    def check(self) -> None:
        check_size("lam", self.lam, N)
        for v in self.lam:
            check_positive("lam", v)


def sliding_variable(x, ref, lam) -> np.ndarray:
    """[e, e_dot, r, qr_dot, qr_ddot] from state x = [q, q'] and ref = [q_d, q_d', q_d''].

    e = q_d - q, r = e_dot + Lambda e, qr_dot = q_d' + Lambda e,
    qr_ddot = q_d'' + Lambda e_dot (paper 002 eqs. 3, 4, 27).
    """
    x = np.asarray(x, dtype=float)
    ref = np.asarray(ref, dtype=float)
    lam = np.asarray(lam, dtype=float)
    e = ref[:N] - x[:N]
    ed = ref[N:2 * N] - x[N:]
    return np.concatenate([e, ed, ed + lam * e, ref[N:2 * N] + lam * e, ref[2 * N:] + lam * ed])


def sliding_matrix(lam) -> np.ndarray:
    """D with [e, e_dot, r, qr_dot, qr_ddot] = D [q_d, q_d', q_d'', q, q'], shape (10, 10)."""
    lam = np.diag(np.asarray(lam, dtype=float))
    i, z = np.eye(N), np.zeros((N, N))
    return np.block([
        [i, z, z, -i, z],                 # e = q_d - q
        [z, i, z, z, -i],                 # e_dot = q_d' - q'
        [lam, i, z, -lam, -i],            # r = e_dot + Lambda e
        [lam, i, z, -lam, z],             # qr_dot = q_d' + Lambda e
        [z, lam, i, z, -lam],             # qr_ddot = q_d'' + Lambda e_dot
    ])


class SlidingVariable(StackedGain):
    """The sliding variable and the reference terms of the control law.

    Input ports: ``state`` (4) [rad, rad/s], ``reference`` (6) [rad, rad/s, rad/s^2].
    Output ports: ``sliding`` (10):
    [e [rad], e_dot [rad/s], r [rad/s], qr_dot [rad/s], qr_ddot [rad/s^2]]
    (feedthrough).  A linear map (``sliding_matrix``) of [reference; state]."""

    def __init__(self, params: SlidingParams | None = None):
        params = validated(params or SlidingParams())
        super().__init__([("reference", REFERENCE_SIZE), ("state", 2 * N)],
                         sliding_matrix(params.lam), "sliding",
                         export_order=["state", "reference"], gain_name="e_edot_r_qr")
        self.params = params
