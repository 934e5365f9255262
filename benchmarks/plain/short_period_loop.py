"""Plain-numpy reference loop of the scenario ``short-period`` (a speed reference, not a test oracle).

The ABNC of paper 000, Sec. II.E, Fig. 2 on the linear short-period model, written as one
Python loop without Drake, so that ``benchmarks/side_by_side.py`` can time the Drake
scenario against it.  It is deliberately self-contained: the growing RBF network
(eqs. 8, 14, 17, 18 and the growth rule of docs/abnc.md) is written here again in plain
vectorised numpy, and nothing is imported from the project, so this
script does not get faster when the project's kernel does.  The tests never trust it;
the project's implementation is the one in systems/ and diagrams/.

What it simulates (the code defaults of ``diagrams/short_period_abnc.Config``):

* plant  xdot = A x + B u, x = [alpha, q], u = [left, right] elevator (plants/short_period.py);
* command  pulse train [2, 0, -2, 0] deg, 10 s each, through c_dot = 2.5 (level - c);
* actuators  xdot = clip((clip(u, -25, 25 deg) - x) / 0.05, -60, 60 deg/s), both elevators;
* failure  left elevator held at -10 deg from t = 300 s;
* controller at 50 Hz: alpha stage e2 = alpha - alpha_d, v2 = -4 e2, NN2 input
  (v2, alpha, delta_e of the previous sample); q stage e1 = q - q_d (q_d: NN2's output of
  the previous sample), v1 = -5 e1, NN1 input (v1/M_de, -M_a/M_de alpha, -M_q/M_de q);
  NN1's output drives both elevators (SSRC);
* integration  fixed-step RK3 (Kutta's third-order rule, Drake's ``runge_kutta3``
  tableau) with one 20 ms step per controller sample.  The Drake scenario uses the same
  RK3 with error control (accuracy 1e-4, steps of at most 20 ms), so the two differ by the
  integration error only.

Output: one JSON line on stdout with the wall time of the loop (build excluded; there is
none to speak of), the simulated time and the headline metrics the scenario reports.

    .venv/bin/python benchmarks/plain/short_period_loop.py
"""
import argparse
import json
import math
import time

import numpy as np

D2R = math.pi / 180.0

# ----------------------------------------------------------------------------- the run
T_END = 500.0
DT = 0.02
A = np.array([[-0.6485, 0.8883], [0.8122, -0.6491]])
B = np.array([[-0.0470, -0.0470], [-1.7134, -1.7134]])
LEVELS = np.array([2.0, 0.0, -2.0, 0.0]) * D2R
SEGMENT_S, FILTER_W = 10.0, 2.5
TAU, RATE, POS = 0.05, 60.0 * D2R, 25.0 * D2R
FAIL_T, FAIL_POS = 300.0, -10.0 * D2R
GAMMA_ALPHA, GAMMA_Q = 4.0, 5.0
ZA, ZQ, ZDE = A[0, 0], A[0, 1], B[0].sum()
MA, MQ, MDE = A[1, 0], A[1, 1], B[1].sum()


# ------------------------------------------------------------- growing RBF (plain numpy)
class GrowingRbf:
    """One growing Gaussian RBF network, p outputs, n inputs (paper 000, Sec. II.C).

    y = W0 + sum_k W_k phi_k(x), phi_k = exp(-||x - mu_k||^2 / s_k^2)       (8)
    sigma_dot = -Lambda e - Omega sigma                                      (14)
    w_dot = pinv(G) sigma_dot, G = d y / d w                                 (17), (18)
    forward Euler at the period, inside a dead zone eps = max(eps_max r^k, eps_min);
    a zero-weight neuron at x when ||e|| > eps, m < N and the nearest centre is farther
    than the novelty distance (width kappa_p d; kappa_p d_nov for the first neuron).
    """

    def __init__(self, n, p, Lambda, Omega, dt, n_max=20, eps_max=0.002, eps_min=0.001,
                 r=0.877, kappa_p=2.5, novelty=0.01, min_width=1e-6):
        self.n, self.p, self.dt, self.N = n, p, dt, n_max
        self.Lam = np.asarray(Lambda, float).reshape(p, p)
        self.Om = np.asarray(Omega, float)
        self.eps_max, self.eps_min, self.r = eps_max, eps_min, r
        self.kappa, self.nov, self.min_w = kappa_p, novelty, min_width
        self.W0 = np.zeros(p)
        self.W = np.zeros((0, p))
        self.mu = np.zeros((0, n))
        self.s = np.zeros(0)
        self.k = 0
        self.y = np.zeros(p)

    def _phi(self, x):
        d = x - self.mu
        d2 = (d * d).sum(axis=1)
        return d, d2, np.exp(-d2 / self.s ** 2)

    def output(self, x):
        if len(self.s) == 0:
            return self.W0.copy()
        return self.W0 + self._phi(x)[2] @ self.W

    def step(self, x, e):
        eps = max(self.eps_max * self.r ** self.k, self.eps_min)
        self.k += 1
        if e @ e > eps * eps:
            m, p, n = len(self.s), self.p, self.n
            sigma_dot = -self.Lam @ e - self.Om * self.output(x)
            if m == 0:
                self.W0 = self.W0 + self.dt * sigma_dot
                self._add(x, self.kappa * self.nov)
            else:
                d, d2, phi = self._phi(x)
                c = 2.0 * phi / self.s ** 2
                # G (p x P): per neuron [phi I_p, W_k c_k d_k^T, W_k c_k d2_k / s_k]   (17)
                blocks = np.empty((p, m, p + n + 1))
                blocks[:, :, :p] = np.eye(p)[:, None, :] * phi[None, :, None]
                blocks[:, :, p:p + n] = self.W.T[:, :, None] * (c[:, None] * d)[None, :, :]
                blocks[:, :, p + n] = self.W.T * (c * d2 / self.s)[None, :]
                G = np.hstack([np.eye(p), blocks.reshape(p, -1)])
                w_dot = G.T @ np.linalg.solve(G @ G.T, sigma_dot)                  # (18)
                self.W0 = self.W0 + self.dt * w_dot[:p]
                rows = self.dt * w_dot[p:].reshape(m, p + n + 1)
                self.W = self.W + rows[:, :p]
                self.mu = self.mu + rows[:, p:p + n]
                s = self.s + rows[:, p + n]
                self.s = np.copysign(np.maximum(np.abs(s), self.min_w), s)
                if m < self.N:
                    dist = math.sqrt(((x - self.mu) ** 2).sum(axis=1).min())
                    if dist > self.nov:
                        self._add(x, self.kappa * dist)
        self.y = self.output(x)
        return self.y

    def _add(self, x, width):
        if len(self.s) < self.N:
            self.W = np.vstack([self.W, np.zeros((1, self.p))])
            self.mu = np.vstack([self.mu, x[None, :]])
            self.s = np.append(self.s, width)


# ------------------------------------------------------------------------ the loop
def derivatives(x, level, cmd, failed):
    """x = [alpha, q, c, el_left, el_right]; cmd the elevator command held over the step."""
    u = np.clip(cmd, -POS, POS)
    act_dot = np.clip((u - x[3:5]) / TAU, -RATE, RATE)
    eff = x[3:5].copy()
    if failed:
        eff[0] = FAIL_POS
    xdot = np.empty(5)
    xdot[:2] = A @ x[:2] + B @ eff
    xdot[2] = FILTER_W * (level - x[2])
    xdot[3:5] = act_dot
    return xdot


def rk3(x, h, *args):
    """Kutta's third-order rule (Drake's RungeKutta3Integrator tableau)."""
    k1 = derivatives(x, *args)
    k2 = derivatives(x + 0.5 * h * k1, *args)
    k3 = derivatives(x - h * k1 + 2.0 * h * k2, *args)
    return x + h / 6.0 * (k1 + 4.0 * k2 + k3)


def simulate(t_end=T_END):
    nn2 = GrowingRbf(3, 1, [25.0], [7.0], DT)
    nn1 = GrowingRbf(3, 1, [-70.0], [37.8], DT)
    x = np.zeros(5)
    n_steps = int(round(t_end / DT))
    log = np.empty((n_steps + 1, 6))       # t, alpha, alpha_d, el_l, el_r, delta_e command
    delta_e = np.zeros(1)                  # NN1's held output (delta_e^Delta)
    q_d = np.zeros(1)                      # NN2's held output
    for k in range(n_steps + 1):
        t = k * DT
        level = LEVELS[int(math.floor(t / SEGMENT_S + 1e-9)) % len(LEVELS)]
        failed = t >= FAIL_T - 1e-9
        alpha, q, alpha_d = x[0], x[1], x[2]
        # alpha stage and NN2 (reads NN1's output of the previous sample)
        e2 = np.array([alpha - alpha_d])
        x2 = np.array([-GAMMA_ALPHA * e2[0], alpha, delta_e[0]])
        # q stage and NN1 (reads NN2's output of the previous sample)
        e1 = np.array([q - q_d[0]])
        x1 = np.array([-GAMMA_Q * e1[0] / MDE, -MA / MDE * alpha, -MQ / MDE * q])
        # the log at t_k, taken before the updates at t_k (Drake publishes first)
        log[k] = (t, alpha, alpha_d, FAIL_POS if failed else x[3], x[4], delta_e[0])
        q_d = nn2.step(x2, e2)
        delta_e = nn1.step(x1, e1)
        if abs(alpha) > 90 * D2R or not np.all(np.isfinite(x)):
            return log[:k + 1], nn1, nn2, "diverged"
        if k < n_steps:
            x = rk3(x, DT, level, np.array([delta_e[0], delta_e[0]]), failed)
    return log, nn1, nn2, "ok"


def metrics(log, nn1, nn2):
    t, alpha, alpha_d = log[:, 0], log[:, 1], log[:, 2]

    def nrmse(m):
        return float(np.sqrt(np.mean((alpha[m] - alpha_d[m]) ** 2)) / np.sqrt(np.mean(alpha_d[m] ** 2)))

    return {
        "alpha_nrmse_pre_failure": nrmse((t >= 100.0) & (t < FAIL_T)),
        "alpha_nrmse_post_failure": nrmse(t >= FAIL_T + 20.0),
        "alpha_max_abs_deg": float(np.max(np.abs(alpha)) / D2R),
        "elevator_max_abs_deg": float(np.max(np.abs(log[:, 3:5])) / D2R),
        "elevator_command_max_abs_deg": float(np.max(np.abs(log[:, 5])) / D2R),
        "neurons": {"NN1": len(nn1.s), "NN2": len(nn2.s)},
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=T_END, help="simulated time [s]")
    a = ap.parse_args()
    w0 = time.perf_counter()
    log, nn1, nn2, status = simulate(a.duration)
    wall = time.perf_counter() - w0
    sim_t = float(log[-1, 0])
    print(json.dumps({"script": "short_period_loop", "scenario": "short-period", "status": status,
                      "sim_time_s": sim_t, "wall_time_s": wall, "real_time_factor": sim_t / wall,
                      "metrics": metrics(log, nn1, nn2)}))


if __name__ == "__main__":
    main()
