"""Plain-numpy reference loop of the scenario ``helicopter-ppc`` (a speed reference, not a test oracle).

Paper 003's prescribed-performance backstepping attitude loop of the unmanned helicopter
(eqs. (59)-(68), the project's readings in docs/helicopter.md), written as one Python
loop without Drake, so that ``benchmarks/side_by_side.py`` can time the Drake scenario
against it.  Self-contained: nothing is imported from the project, so the reference does
not speed up when the project does.  The tests never trust it; the project's
implementation is the one in plants/helicopter.py, systems/helicopter/ and
diagrams/helicopter.py.

What it simulates (the code defaults of ``diagrams/helicopter.Config``, printed law):

* plant (59)-(61): Theta_dot = R(Theta) Omega, I Omega_dot = -Omega x I Omega + A v_c + B
  + h + d, with h = Omega(t - 0.1)^2 + sin(0.1 Omega(t - 0.3)) from a history buffer
  sampled every 5 ms (zero history before the run), d = 2 sin(2 t + 0.6);
* reference [0.3 sin t, 0.3 cos t - 0.3, 0.2 sin 0.5 t];
* controller at 50 Hz, every block publishing its previous sample's result (state
  outputs, as in the Drake loop): the performance bound and transformation (5)-(8),
  stage 1 (64) with the first-order command filter for Omega*_dot (tau_f = 0.1 s),
  stage 2 (68), the fixed-centre RBF network with the sigma-modified law (66)
  (exact step for the held sample) and the DOB (67) (forward Euler);
* integration  fixed-step RK2 (explicit trapezoid, Drake's ``runge_kutta2``) at 5 ms,
  the scenario's integrator.

Output: one JSON line on stdout with the wall time of the loop, the simulated time and
the headline metrics the scenario reports.

    .venv/bin/python benchmarks/plain/helicopter_loop.py
"""
import argparse
import json
import math
import time

import numpy as np

T_END, DT, H = 10.0, 0.02, 0.005          # run, controller period, plant step and buffer period
SUB = int(round(DT / H))
# Table 1 and the readings of (61)
I = np.array([0.18, 0.34, 0.28])
T_R = 8.2 * 9.81
G_R = 0.004452 * T_R ** 1.5 + 0.6304
KP = 52.0 - (-0.235) * T_R
A = np.array([[-G_R, KP, -0.08], [KP, G_R, 0.0], [0.0, 0.0, 0.91]])
B = np.array([0.0, 0.0, -G_R])
A_INV = np.linalg.inv(A)
D_AMP, D_W, D_PH = 2.0, 2.0, 0.6
TAU_STEPS = (int(round(0.1 / H)), int(round(0.3 / H)))
# reference, bound, gains
REF_A, REF_W = np.array([0.3, 0.3, 0.2]), np.array([1.0, 1.0, 0.5])
REF_PH, REF_OFF = np.array([0.0, math.pi / 2, 0.0]), np.array([0.0, -0.3, 0.0])
RHO0, RHO_INF, L_DECAY = 1.5, 0.05, 1.0
CLIP = 1.0 - 1e-6
K_THETA, K_OMEGA, ETA = 5.0, 10.0, 6.0
TAU_F = 0.1
# network (66)
CENTRES = np.repeat(np.array([-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0])[:, None], 6, axis=1)
WIDTHS = np.array([1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 3.0])
GAMMA, SIGMA = np.full(7, 0.1), 10.0


def euler_rate_matrix(phi, th):
    """R(Theta) of (60)."""
    sp, cp, tt, ct = math.sin(phi), math.cos(phi), math.tan(th), math.cos(th)
    return np.array([[1.0, sp * tt, cp * tt], [0.0, cp, -sp], [0.0, sp / ct, cp / ct]])


def lumped(t, delayed):
    """h + d [N m]."""
    return delayed[0] ** 2 + np.sin(0.1 * delayed[1]) + D_AMP * math.sin(D_W * t + D_PH)


def derivatives(x, t, v_c, delayed):
    om = x[3:]
    xdot = np.empty(6)
    xdot[:3] = euler_rate_matrix(x[0], x[1]) @ om
    xdot[3:] = (-np.cross(om, I * om) + A @ v_c + B + lumped(t, delayed)) / I
    return xdot


def rk2(x, t, h, v_c, delayed):
    k1 = derivatives(x, t, v_c, delayed)
    k2 = derivatives(x + h * k1, t + h, v_c, delayed)
    return x + 0.5 * h * (k1 + k2)


def reference(t):
    arg = REF_W * t + REF_PH
    return REF_A * np.sin(arg) + REF_OFF, REF_A * REF_W * np.cos(arg)


def bound(t):
    ex = math.exp(-L_DECAY * t)
    return (RHO0 - RHO_INF) * ex + RHO_INF, -L_DECAY * (RHO0 - RHO_INF) * ex


def err_of(x, t):
    return x[:3] - reference(t)[0]


def simulate(t_end=T_END):
    n_ctrl = int(round(t_end / DT))
    x = np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    history = []                                        # rates at every 5 ms sample
    a_f = math.exp(-DT / TAU_F)
    tau_eff = a_f * DT / (1.0 - a_f)
    # published (state-output) values, their initial values as in the Drake loop
    z, M, N = np.zeros(3), np.full(3, 1.0 / RHO0), np.zeros(3)
    w_star, w_star_dot, w_mem, started = np.zeros(3), np.zeros(3), np.zeros(3), False
    v_c, z_om = A_INV @ (-B), np.zeros(3)
    W, nn_out, w_norm = np.zeros((7, 3)), np.zeros(3), 0.0
    dob_w, om_prev, chi, dob_started = np.zeros(3), np.zeros(3), np.zeros(3), False
    decay = math.exp(-SIGMA * DT)
    kg = (1.0 - decay) / SIGMA * GAMMA
    ts, err_log, vc_log, wn_log, chi_log, true_log = [], [], [], [], [], []
    delayed = np.zeros((2, 3))
    status = "ok"
    for k in range(n_ctrl + 1):
        t = k * DT
        att, om = x[:3].copy(), x[3:].copy()
        ref, ref_rate = reference(t)
        # the logs at t_k, taken before the updates at t_k (Drake publishes first)
        vc_log.append(v_c)
        wn_log.append(w_norm)
        chi_log.append(chi)
        true_log.append(lumped(t, delayed))
        if k == n_ctrl:
            ts.append(t)
            err_log.append(err_of(x, t))
            break
        # performance bound and transformation (5)-(8)
        err = att - ref
        rho, rho_dot = bound(t)
        e = np.clip(err / rho, -CLIP, CLIP)
        z_new = 0.5 * np.log((1.0 + e) / (1.0 - e))
        M_new = 2.0 / (2.0 * rho * (1.0 + e) * (1.0 - e))
        N_new = M_new * e * rho_dot
        # stage 1 (64), from the previous sample's z, M, N
        u = (-K_THETA * z + N) / M + ref_rate
        sp, cp, st, ct = math.sin(att[0]), math.cos(att[0]), math.sin(att[1]), math.cos(att[1])
        R_inv = np.array([[1.0, 0.0, -st], [0.0, cp, sp * ct], [0.0, -sp, cp * ct]])
        w_new = R_inv @ u
        if not started:
            w_mem, wd_new, started = w_new.copy(), np.zeros(3), True
        else:
            w_mem = a_f * w_mem + (1.0 - a_f) * w_new
            wd_new = (w_new - w_mem) / tau_eff
        # stage 2 (68), printed law, from the previous sample's stage-1, PPC, NN, DOB values
        R = euler_rate_matrix(att[0], att[1])
        a = -K_OMEGA * (om - w_star) - R.T @ z + w_star_dot - nn_out - chi
        v_new = A_INV @ (a + np.cross(om, I * om) - B)
        z_om_new = om - w_star
        # RBF network (66), error = the previous sample's z_Omega
        d = CENTRES - np.concatenate([att, om])[None, :]
        S = np.exp(-(d * d).sum(axis=1) / WIDTHS)
        W = decay * W + np.outer(kg * S, z_om)
        nn_new = (S @ W) / ETA
        w_norm = float(np.linalg.norm(W))
        # DOB (67): advance w over the last sample with what was applied over it
        if not dob_started:
            dob_w, dob_started = -ETA * om, True
        else:
            m = -np.cross(om_prev, I * om_prev) + A @ v_c + B
            dob_w = (1.0 - ETA * DT) * dob_w - ETA * DT * (m + nn_out + ETA * om_prev) + DT * z_om
        om_prev = om
        chi_new = dob_w + ETA * om
        # publish
        z, M, N = z_new, M_new, N_new
        w_star, w_star_dot = w_new, wd_new
        v_c, z_om, nn_out, chi = v_new, z_om_new, nn_new, chi_new
        # plant over [t, t + DT] in 5 ms RK2 steps, the delay buffer sampled at each
        for j in range(SUB):
            tj = t + j * H
            history.append(x[3:].copy())
            i = len(history) - 1
            delayed = np.array([history[i - n] if i >= n else np.zeros(3) for n in TAU_STEPS])
            ts.append(tj)
            err_log.append(err_of(x, tj))
            x = rk2(x, tj, H, v_c, delayed)
        if not np.all(np.isfinite(x)) or np.any(np.abs(x[:3]) > 1.45) or np.any(np.abs(x[3:]) > 50):
            status = "diverged"
            break
    return (np.array(ts), np.array(err_log), np.array(vc_log), np.array(wn_log),
            np.array(chi_log), np.array(true_log), status)


def metrics(t, err, vc, wn, chi, true):
    rho = (RHO0 - RHO_INF) * np.exp(-L_DECAY * t) + RHO_INF
    margin = np.minimum(rho[:, None] - err, err + rho[:, None])
    tail = t >= T_END - 5.0
    n = min(len(chi), len(true))
    return {
        "tracking_error_max_rad": np.max(np.abs(err), axis=0).tolist(),
        "tracking_error_rms_last5s_rad": np.sqrt(np.mean(err[tail] ** 2, axis=0)).tolist(),
        "envelope_margin_min_rad": float(margin.min()),
        "v_c_max_abs": np.max(np.abs(vc), axis=0).tolist(),
        "nn_weight_norm_max": float(wn.max()),
        "dob_estimate_error_rms": np.sqrt(np.mean((chi[:n] - true[:n]) ** 2, axis=0)).tolist(),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=T_END, help="simulated time [s]")
    a = ap.parse_args()
    w0 = time.perf_counter()
    *logs, status = simulate(a.duration)
    wall = time.perf_counter() - w0
    sim_t = float(logs[0][-1])
    print(json.dumps({"script": "helicopter_loop", "scenario": "helicopter-ppc", "status": status,
                      "sim_time_s": sim_t, "wall_time_s": wall, "real_time_factor": sim_t / wall,
                      "metrics": metrics(*logs)}))


if __name__ == "__main__":
    main()
