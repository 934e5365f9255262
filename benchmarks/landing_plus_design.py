"""ABNC+ design aid (docs/landing.md "ABNC+ design method"; issue 16): the linear
longitudinal loop of the landing cascade at a glide trim, with the stage laws in their
bias-only form, to read each loop's bandwidth, the closed-loop poles and the rms
height / airspeed error in the spec's low-altitude Dryden turbulence.

Model (continuous; the 20 ms stage-to-stage sample delays as first-order Pade
terms, the actuators as 50 ms lags):

* airframe: central-difference Jacobians (``plants/f16/linearize.jacobians``) of the
  F-16 at a wings-level trim on the -3 deg glide (83 m/s, 30 m, heading 0), states
  V, alpha, theta, q, h, thrust; inputs elevator (both) and throttle; the body-x gust
  through the wind Jacobian (wind_ned = u_g x_body);
* the gust u_g: Gauss-Markov, sigma_u, correlation time L_u / V (spec section 5 at
  30 m, moderate: 2.65 m/s, 154 m);
* stage j of each loop (eq. 14 with the bias as the only parameter):
  sigma_dot = -Lambda e_eff - Omega sigma, e_eff = e + k_I z, z_dot = e;
  NN1: e = q - q_d (delta_e = sigma), NN2: e = alpha_a - alpha_d (q_d = sigma),
  NN3: e_gamma = gamma_k - gamma_d (alpha_d = sigma), e_V = V_a - V_d (throttle);
* K4: gamma_d = gamma_ref - Gamma_h (h - h_ref) / V (h_ref on the glide);
* issue 21: ``inertial=1`` puts NN3's speed row on the inertial speed (no gust in e_V),
  ``kgl`` adds the linearised constant-lift feed-forward (E3) kgl (V_a - V_d) to alpha_d
  (kgl = -2 CL0 / (CL_alpha V) = -0.00528 rad per m/s at the start trim).

    .venv/bin/python benchmarks/landing_plus_design.py [--set nn3.Lambda_g=30 ...]

Prints the loop bandwidths (-3 dB of x/x_d with the inner loops closed), the
slowest closed-loop poles, and rms(h - h_ref), rms(gamma_k - gamma_ref),
rms(V_a - V_d) in the gust.
"""
import argparse
import math

import numpy as np
import scipy.linalg as sla

from neuroadapt.diagrams import landing as L
from neuroadapt.plants.f16 import linearize as lin

PUBLISHED = dict(
    L1=70.0, O1=37.8,            # NN1 q row: |Lambda|, Omega (delta_e = -(L1/O1) e_q)
    L2=25.0, O2=7.0, kI2=0.0,    # NN2 alpha row
    L3=15.0, O3=16.0, kI3=0.10,  # NN3 gamma row
    LV=1.0, OV=5.0, kIV=0.05,    # NN3 speed row
    Gh=0.2,                      # K4 Gamma_h
    Mde=1.0,                     # elevator effectiveness factor (0.5: one elevator failed)
    inertial=0.0,                # 1: NN3's speed row on the inertial V (issue 21 b)
    kgl=0.0,                     # issue 21 d: alpha_d += kgl (V_a - V_d) [rad per m/s]
)


def airframe(V=83.0, h=30.0, gamma_deg=-3.0):
    """(A, B, E_gust, x0) of [V, alpha, theta, q, h, T] with inputs [delta_e, throttle]
    at a trim on the glide (trim_level at V, h, then the Jacobians about a state with
    the same alpha, theta = alpha + gamma; thrust re-balanced by the V equation)."""
    c = L.Config()
    c.trajectory.speed_mps, c.trajectory.altitude_m = V, h
    c.trajectory.initial_heading_deg = -90.0
    tr = L.start_trim(c)
    p = c.plant
    x0 = np.array(tr.state, float)
    u0 = np.array(tr.controls, float)
    x0[5] = 0.0
    A, B, E = lin.jacobians(x0, u0, np.zeros(3), p)
    idx = [0, 1, 4, 7, 11, 12]
    A6 = A[np.ix_(idx, idx)]
    Be = B[idx, 1] + B[idx, 2]
    Bt = B[idx, 0]
    th = x0[4]
    xb = np.array([math.cos(th), 0.0, -math.sin(th)])
    Eg = E[idx, :] @ xb
    return A6, np.column_stack([Be, Bt]), Eg, x0


def build(g, V=83.0, sigma_u=2.65, L_u=154.0, dt=0.02, tau_act=0.05):
    """Closed-loop (F, G_ref, G_noise) and output rows; see the module docstring."""
    A, B, Eg, x0 = airframe(V)
    al0 = x0[1]
    names = ["V", "al", "th", "q", "h", "T", "de", "s1", "s2", "z2", "s3", "z3",
             "sV", "zV", "d1", "d2", "d3", "ug"]
    n = len(names)
    I = {k: i for i, k in enumerate(names)}
    F = np.zeros((n, n))
    Gr = np.zeros((n, 2))           # refs: gamma_ref-like command into K4 (gamma), V_d
    Gw = np.zeros(n)                # white noise into the gust state
    ap = [I[k] for k in ("V", "al", "th", "q", "h", "T")]
    F[np.ix_(ap, ap)] = A
    F[ap, I["de"]] = B[:, 0] * g.get("Mde", 1.0)
    F[ap, I["sV"]] += B[:, 1]       # throttle = sigma_V (published one sample late: small)
    F[ap, I["ug"]] = Eg
    # air-relative alpha_a, V_a with the body-x gust (tail wind positive)
    def alpha_a():
        r = np.zeros(n); r[I["al"]] = 1.0; r[I["ug"]] = math.sin(al0) / V; return r
    def V_a():
        r = np.zeros(n); r[I["V"]] = 1.0; r[I["ug"]] = -math.cos(al0); return r
    def gamma_k():
        r = np.zeros(n); r[I["th"]] = 1.0; r[I["al"]] = -1.0; return r
    # K4: gamma_d = -Gh h / V (+ command input 0)
    gd = np.zeros(n); gd[I["h"]] = -g["Gh"] / V
    # NN3 gamma row (reads gamma_d one sample old: Pade d3 on the guidance output)
    # d3: first-order Pade of gamma_d:  d3 = delayed gamma_d; implement as lag x_dot = (in - x)/dt
    F[I["d3"], :] += gd / dt
    F[I["d3"], I["d3"]] -= 1.0 / dt
    Gr[I["d3"], 0] = 1.0 / dt
    e3 = gamma_k(); e3[I["d3"]] -= 1.0
    if g["kI3"] > 0.0:
        F[I["z3"], :] += e3
    else:
        F[I["z3"], I["z3"]] = -1.0
    F[I["s3"], :] += -g["L3"] * (e3 + g["kI3"] * np.eye(n)[I["z3"]])
    F[I["s3"], I["s3"]] -= g["O3"]
    # speed row
    eV = V_a() if not g.get("inertial") else np.eye(n)[I["V"]]
    Gr[I["zV"], 1] = -1.0; Gr[I["sV"], 1] = g["LV"]
    if g["kIV"] > 0.0:
        F[I["zV"], :] += eV
    else:
        F[I["zV"], I["zV"]] = -1.0
    F[I["sV"], :] += -g["LV"] * (eV + g["kIV"] * np.eye(n)[I["zV"]])
    F[I["sV"], I["sV"]] -= g["OV"]
    # NN2 alpha row: alpha_d = sigma_3 one sample old (d2)
    F[I["d2"], I["s3"]] += 1.0 / dt
    F[I["d2"], :] += g.get("kgl", 0.0) * V_a() / dt     # constant-lift feed-forward (E3)
    F[I["d2"], I["d2"]] -= 1.0 / dt
    e2 = alpha_a(); e2[I["d2"]] -= 1.0; e2[I["al"]] += 0.0
    # sigma_3 is the deviation of alpha_d from the trim alpha: e2 relative to trim
    if g["kI2"] > 0.0:
        F[I["z2"], :] += e2
    else:
        F[I["z2"], I["z2"]] = -1.0          # no integral: a decoupled, unused state
    F[I["s2"], :] += -g["L2"] * (e2 + g["kI2"] * np.eye(n)[I["z2"]])
    F[I["s2"], I["s2"]] -= g["O2"]
    # NN1 q row: q_d = sigma_2 one sample old (d1); delta_e = sigma_1 -> actuator
    F[I["d1"], I["s2"]] += 1.0 / dt
    F[I["d1"], I["d1"]] -= 1.0 / dt
    e1 = np.zeros(n); e1[I["q"]] = 1.0; e1[I["d1"]] = -1.0
    F[I["s1"], :] += g["L1"] * e1          # Lambda_q = -L1 (Table 2 sign)
    F[I["s1"], I["s1"]] -= g["O1"]
    F[I["de"], I["s1"]] += 1.0 / (tau_act + dt)
    F[I["de"], I["de"]] -= 1.0 / (tau_act + dt)
    # gust: u_dot = -(V/L) u + sigma sqrt(2 V / L) w
    F[I["ug"], I["ug"]] = -V / L_u
    Gw[I["ug"]] = sigma_u * math.sqrt(2.0 * V / L_u)
    out = {"h": np.eye(n)[I["h"]], "gamma": gamma_k(), "V_a": V_a(), "alpha": alpha_a(),
           "q": np.eye(n)[I["q"]], "gamma_d_in": gd}
    return F, Gr, Gw, out, I


def bandwidth(F, b, c):
    """(-3 dB frequency [rad/s], resonance peak [dB]) of c (sI - F)^-1 b relative to
    its low-frequency gain (the last frequency where the gain is above -3 dB)."""
    w = np.logspace(-2, 2, 800)
    n = F.shape[0]
    H = np.abs([c @ np.linalg.solve(1j * wi * np.eye(n) - F, b) for wi in w])
    H = H / H[0]
    above = np.nonzero(H >= 1.0 / math.sqrt(2.0))[0]
    return float(w[above[-1]]), float(20.0 * math.log10(H.max()))


def report(g):
    F, Gr, Gw, out, I = build(g)
    ev = np.linalg.eigvals(F)
    stable = bool(np.all(ev.real < 0))
    P = sla.solve_continuous_lyapunov(F, -np.outer(Gw, Gw)) if stable else None
    rms = {k: (math.sqrt(out[k] @ P @ out[k]) if stable else float("inf"))
           for k in ("h", "gamma", "V_a")}
    # gamma loop: from the command input into d3 (K4 open: Gh = 0) to gamma
    g_open = dict(g, Gh=0.0)
    F0, Gr0, _, out0, _ = build(g_open)
    bw_g = bandwidth(F0, Gr0[:, 0], out0["gamma"])
    slow = sorted(ev, key=lambda z: z.real)[-6:]
    damp = min((-z.real / abs(z) for z in ev if abs(z.imag) > 1e-6), default=1.0)
    return stable, bw_g, rms, slow, damp


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    g = dict(PUBLISHED)
    for s in a.set:
        k, v = s.split("=")
        g[k] = float(v)
    st, (bw, peak), rms, slow, damp = report(g)
    print(f"gains {g}")
    print(f"stable {st}; min damping {damp:.2f}; gamma loop (K4 open) -3 dB {bw:.2f} rad/s, "
          f"peak {peak:.1f} dB; rms h {rms['h']:.2f} m, "
          f"gamma {math.degrees(rms['gamma']):.2f} deg, V_a {rms['V_a']:.2f} m/s")
    print("slowest poles", ", ".join(f"{z.real:.3f}{z.imag:+.3f}j" for z in slow))


if __name__ == "__main__":
    main()
