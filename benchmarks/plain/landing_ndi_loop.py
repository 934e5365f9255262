"""Plain-loop reference of the scenario ``landing-ndi-nominal`` (a speed reference, not a test oracle).

The NDI baseline landing of the F-16 (docs/landing-spec.md section 7; the project's loop
is diagrams/landing.py with systems/landing/ndi.py) written as one Python loop without
Drake, so that ``benchmarks/side_by_side.py`` can time the Drake scenarios against it.
The issue's ratios for the ABNC landing scenarios are taken against this same script.

What comes from the project, and what is written here:

* the F-16 model equations are the project's: ``plants/f16/model.py`` ``evaluate`` (the
  state derivative and its air data) and ``thrust_command`` (static engine map), with
  numba switched off (``NEUROADAPT_NO_NUMBA=1``, set below before the
  import) so that the reference runs the plain-Python model.  The start trim
  (``plants/f16/trim.py``) is also the project's; it is computed before the timer starts.
  Caveat: if the project's plain-Python model itself gets faster or slower, so does this
  reference.  ``--f16-from REV`` pins it: the model files of ``plants/f16`` at git revision
  REV, exported to a temporary folder and imported from there (e.g. ``1b68048``, the
  revision at which issue 20 measured its ratios; from issue 20's readable rewrite on, the
  plain-Python evaluation costs several times the hand-inlined one).
* written here, plainly: the six-segment path, the command generator and the outer
  inverse K4 (guidance), the Dryden body-x turbulence and the shear steps (winds), the
  three NDI stages K3, K2, K1 (Newton with one central-difference Jacobian and chord
  steps, 3 iterations: 27 model evaluations per sample), the SSRC allocation, the five
  actuators and the fixed-step RK3 at the 20 ms controller period, with the one-sample
  delays of the Drake loop (each block reads the others' previous outputs).

Simplifications against the Drake scenario: none intended in the laws (the turbulence is
the same Gauss-Markov recursion on the same seeded noise stream); the run stops at the
first 0.5 s check after touchdown, like the scenario; only the headline metrics
(touchdown, segment start times, cross-track, turbulence rms) are computed.  The tests
never trust this script: the project's implementation is the one they check.

Output: one JSON line on stdout with the wall time of the loop (trim and set-up
excluded), the simulated time, the headline metrics and ``model_eval_us``, the cost of
one model evaluation timed after the loop (if the project's model code changes speed,
this number shows it).

    .venv/bin/python benchmarks/plain/landing_ndi_loop.py [--seed 0]
"""
import argparse
import json
import math
import os
import time

os.environ["NEUROADAPT_NO_NUMBA"] = "1"       # the plain-Python F-16 model (module docstring)

import importlib  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402


def f16_package(rev=None):
    """(data, model, trim) modules of the F-16: this tree's ``neuroadapt.plants.f16``, or with
    ``rev`` the files of ``plants/f16`` at that git revision, exported to a temporary folder
    and imported as the package ``f16_at_rev`` (nothing is copied into the repository).
    ``--f16-from REV`` pins the reference's model code, so that the reference does not
    change speed when this tree's model code does."""
    if rev is None:
        from neuroadapt.plants.f16 import data, model, trim
        return data, model, trim
    root = Path(__file__).resolve().parents[2]
    tmp = Path(tempfile.mkdtemp(prefix="f16_at_rev_"))
    files = subprocess.run(["git", "ls-tree", "--name-only", rev, "plants/f16/"], cwd=root,
                           capture_output=True, text=True, check=True).stdout.split()
    (tmp / "f16_at_rev").mkdir()
    for f in files:
        text = subprocess.run(["git", "show", f"{rev}:{f}"], cwd=root, capture_output=True,
                              text=True, check=True).stdout
        (tmp / "f16_at_rev" / Path(f).name).write_text(
            text.replace("neuroadapt.plants.f16", "f16_at_rev"))
    sys.path.insert(0, str(tmp))
    return tuple(importlib.import_module(f"f16_at_rev.{m}") for m in ("data", "model", "trim"))


_REV = next((sys.argv[i + 1] for i, a in enumerate(sys.argv[:-1]) if a == "--f16-from"), None)
f16d, f16m, f16trim = f16_package(_REV)

D2R = math.pi / 180.0
DT = 0.02
T_END = 215.0
CHECK_S = 0.5
PLANT = f16m.F16Params(diff_elevator_roll_fraction=0.36)       # landing-ssrc-nominal's plant
MASS, G, S_REF = f16d.MASS_KG, f16d.G_MPS2, f16d.S_M2


def wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def model(x, u, wind=(0.0, 0.0, 0.0)):
    """(xdot, extras) of the project's F-16 model (plain Python)."""
    return f16m.evaluate(list(map(float, x)), list(map(float, u)), list(map(float, wind)), PLANT)


def velocity_ned(x):
    """Inertial velocity (north, east, down) from V, alpha, beta and the Euler angles."""
    V, al, be, ph, th, ps = x[:6]
    uvw = V * np.array([math.cos(al) * math.cos(be), math.sin(be), math.sin(al) * math.cos(be)])
    cph, sph, cth, sth, cps, sps = (math.cos(ph), math.sin(ph), math.cos(th), math.sin(th),
                                    math.cos(ps), math.sin(ps))
    C = np.array([[cth * cps, sph * sth * cps - cph * sps, cph * sth * cps + sph * sps],
                  [cth * sps, sph * sth * sps + cph * cps, cph * sth * sps - sph * cps],
                  [-sth, sph * cth, cph * cth]])           # body -> NED
    return C @ uvw


def flight_path(x):
    """(ground speed, course chi_k, flight-path angle gamma_k, north_dot)."""
    n_d, e_d, d_d = velocity_ned(x)
    vg = math.sqrt(n_d * n_d + e_d * e_d + d_d * d_d)
    return vg, math.atan2(e_d, n_d), math.asin(max(-1.0, min(1.0, -d_d / vg))), n_d


# --------------------------------------------------------------------------- guidance
class Guidance:
    """Six-segment path (line, right arc, line, two glides, exponential time flare) and
    the outer inverse K4 (docs/landing-spec.md R9-R12), landing-ndi-nominal's values."""

    V, V_FLARE, H0, CHI0 = 83.0, 79.0, 600.0, -90.0 * D2R
    SEG1_S, BANK, SEG3_M = 10.0, 40.0 * D2R, 4900.0
    GLIDE1, H_BREAK, GLIDE2, H_FLARE, X_FLARE = 6.0 * D2R, 300.0, 3.0 * D2R, 12.0, -280.0
    H_TD, SINK = 1.5, 0.65
    GAMMA_Y, GAMMA_H = 0.08, 0.2
    SIN_CHI, SIN_GAMMA = math.sin(30.0 * D2R), math.sin(15.0 * D2R)
    G_PATH = 9.805416

    def __init__(self):
        self.R = self.V ** 2 / (self.G_PATH * math.tan(self.BANK))
        self.tan1, self.tan2 = math.tan(self.GLIDE1), math.tan(self.GLIDE2)
        self.x_300 = self.X_FLARE - (self.H_BREAK - self.H_FLARE) / self.tan2
        self.x_600 = self.x_300 - (self.H0 - self.H_BREAK) / self.tan1
        self.x_3 = self.x_600 - self.SEG3_M
        self.centre = np.array([self.x_3, self.R])
        self.theta0 = wrap(self.CHI0 - math.pi / 2.0)
        self.sweep = wrap(-math.pi / 2.0 - self.theta0) % (2.0 * math.pi)
        arc_start = self.centre + self.R * np.array([math.cos(self.theta0), math.sin(self.theta0)])
        self.dir1 = np.array([math.cos(self.CHI0), math.sin(self.CHI0)])
        self.start = arc_start - self.V * self.SEG1_S * self.dir1
        self.tau = (self.H_FLARE - self.H_TD) / (self.V * math.sin(self.GLIDE2) - self.SINK)
        self.h_c = self.SINK * self.tau
        self.flare_T = self.tau * math.log((self.H_FLARE - self.H_TD + self.h_c) / self.h_c)
        self.element, self.flare_t = 1, -1.0
        self.command = np.array([self.CHI0, 0.0, self.V, 0.0])            # chi_d, gamma_d, V_d, beta_d
        self.path = np.array([1, 0.0, self.H0, 0.0, self.CHI0, self.V, 0.0, -1.0])

    def update(self, x, t):
        pos, h = np.array([x[9], x[10]]), x[11]
        vg, _chi_k, gam_k, n_d = flight_path(x)
        if self.element == 1:
            rel = pos - self.start
            along = rel @ self.dir1
            y = -rel[0] * self.dir1[1] + rel[1] * self.dir1[0]
            chi_p = self.CHI0
            if along >= self.V * self.SEG1_S:
                self.element = 2
        if self.element == 2:
            rel = pos - self.centre
            theta = math.atan2(rel[1], rel[0])
            swept = wrap(theta - self.theta0)
            y, chi_p, along = self.R - np.hypot(*rel), wrap(theta + math.pi / 2.0), swept * self.R
            if swept >= self.sweep:
                self.element = 3
        V_ref = self.V
        if self.element == 3:
            y, chi_p, along = pos[1], 0.0, pos[0]
            if pos[0] < self.x_600:
                h_ref, slope, seg = self.H0, 0.0, 3
            elif pos[0] < self.x_300:
                h_ref, slope, seg = self.H0 - (pos[0] - self.x_600) * self.tan1, -self.tan1, 4
            else:
                h_ref, slope, seg = self.H_FLARE + (self.X_FLARE - pos[0]) * self.tan2, -self.tan2, 5
            if self.flare_t < 0.0 and seg == 5 and h <= self.H_FLARE:
                self.flare_t = t
            hdot_ref = slope * n_d
            if self.flare_t >= 0.0:
                seg, dt = 6, t - self.flare_t
                a = self.H_FLARE - self.H_TD + self.h_c
                ex = math.exp(-max(dt, 0.0) / self.tau)
                h_ref, hdot_ref = self.H_TD - self.h_c + a * ex, -a * ex / self.tau
                V_ref = self.V + min(max(dt / self.flare_T, 0.0), 1.0) * (self.V_FLARE - self.V)
        else:
            seg, h_ref, hdot_ref = self.element, self.H0, 0.0
        gamma_d = math.asin(np.clip((hdot_ref - self.GAMMA_H * (h - h_ref)) / vg,
                                    -self.SIN_GAMMA, self.SIN_GAMMA))
        chi_d = wrap(chi_p - math.asin(np.clip(self.GAMMA_Y * y / (vg * math.cos(gam_k)),
                                               -self.SIN_CHI, self.SIN_CHI)))
        self.command = np.array([chi_d, gamma_d, V_ref, 0.0])
        self.path = np.array([seg, y, h_ref, hdot_ref, chi_p, V_ref, along, self.flare_t])


# ------------------------------------------------------------------------------ winds
class Wind:
    """MIL-F-8785C Dryden gust along body x (W20 = 30 kt, POE 1e-3) as the exact
    Gauss-Markov recursion at 20 ms on the seeded stream default_rng([seed, chunk]), plus
    the latched shear steps (east +5 below 470 m, -5 below 190 m; down -3 below 150 m,
    +3 below 90 m)."""

    FT, KT, CHUNK = 0.3048, 0.514444, 4096
    W20_KT = 30.0
    CHART_H_FT, CHART_SIGMA_FT_S = (500.0, 1750.0, 3750.0), (8.6, 9.6, 10.6)
    STEPS = ([], [(470.0, 5.0), (190.0, -5.0)], [(150.0, -3.0), (90.0, 3.0)])

    def __init__(self, seed):
        self.seed = seed
        self.chunks = {}
        self.ned = np.zeros(3)
        self.u_g, self.k = 0.0, 0
        self.latched = [[False] * len(s) for s in self.STEPS]

    def noise(self, k):
        c, i = divmod(k, self.CHUNK)
        if c not in self.chunks:
            self.chunks = {c: np.random.default_rng([self.seed, c]).standard_normal(self.CHUNK)}
        return float(self.chunks[c][i])

    def scales(self, h_m):
        """(L_u m, sigma_u m/s): low-altitude law below 1000 ft, the chart (L = 1750 ft)
        above 2000 ft, linear in between."""
        h = max(h_m / self.FT, 10.0)
        sig_w = 0.1 * self.W20_KT * self.KT / self.FT

        def low(hh):
            c = 0.177 + 0.000823 * hh
            return hh / c ** 1.2, sig_w / c ** 0.4

        def high(hh):
            return 1750.0, float(np.interp(hh, self.CHART_H_FT, self.CHART_SIGMA_FT_S))

        if h <= 1000.0:
            L, s = low(h)
        elif h >= 2000.0:
            L, s = high(h)
        else:
            f = (h - 1000.0) / 1000.0
            (L0, s0), (L1, s1) = low(1000.0), high(2000.0)
            L, s = L0 + f * (L1 - L0), s0 + f * (s1 - s0)
        return L * self.FT, s * self.FT

    def update(self, x):
        h, th, ps = x[11], x[4], x[5]
        x_body = np.array([math.cos(th) * math.cos(ps), math.cos(th) * math.sin(ps), -math.sin(th)])
        v_air = velocity_ned(x) - self.ned            # with the wind published last sample
        L, sig = self.scales(h)
        a = math.exp(-max(float(np.linalg.norm(v_air)), 1.0) * DT / L)
        self.u_g = a * self.u_g + sig * math.sqrt(1.0 - a * a) * self.noise(self.k)
        self.k += 1
        step = np.zeros(3)
        for axis, steps in enumerate(self.STEPS):
            for j, (alt, value) in enumerate(steps):
                self.latched[axis][j] = self.latched[axis][j] or h < alt
                if self.latched[axis][j]:
                    step[axis] = value
        self.ned = step + self.u_g * x_body


# ------------------------------------------------------------------------- NDI stages
SSRC = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [1.0, 0.0, 0.0],
                 [0.0, 0.0, 1.0]])                  # (da, de, dr) -> el_l, el_r, ail_l, ail_r, rdr


def newton(f, z0, target, iterations=3, h=1e-5):
    """z with f(z) = target: one central-difference Jacobian at z0, then chord steps."""
    z = np.array(z0, float)
    f0 = np.asarray(f(z))
    J = np.empty((f0.size, z.size))
    for i in range(z.size):
        dz = h * max(1.0, abs(z[i]))
        e = np.zeros(z.size)
        e[i] = dz
        J[:, i] = (np.asarray(f(z + e)) - np.asarray(f(z - e))) / (2.0 * dz)
    J_inv = np.linalg.inv(J)
    r = target - f0
    for k in range(iterations):
        z = z + J_inv @ r
        if k + 1 < iterations:
            r = target - np.asarray(f(z))
    return z


def bank_angle(alpha, beta, phi, theta):
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    cph, sph, cth, sth = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
    return math.atan2(sth * ca * sb + sph * cth * cb - sa * sb * cph * cth, sth * sa + ca * cph * cth)


class NdiStage:
    """One stage: e = tracked - desired (first entry wrapped for K3, K2), e_eff = e + k_I z,
    v = -Gamma e_eff, the stage's inverse from the previous solution, clipped command,
    conditional integration (no integration into a clipped output)."""

    wrap_first = True

    def __init__(self, Gamma, k_I, z_lim, lo, hi, sol0):
        self.Gamma, self.k_I = np.array(Gamma), np.array(k_I)
        self.z_max = np.array([lim / k if k > 0 else 0.0 for lim, k in zip(z_lim, k_I)])
        self.lo, self.hi = np.array(lo), np.array(hi)
        self.sol = np.array(sol0, float)
        self.des_prev, self.have, self.z = np.zeros(3), False, np.zeros(3)
        self.command = np.clip(self.sol, self.lo, self.hi)

    def update(self, x, wa, fd, des, surf, thr):
        e = self.tracked(x, wa) - des
        if self.wrap_first:
            e[0] = wrap(e[0])
        v = self.pseudo_control(-self.Gamma * (e + self.k_I * self.z), des)
        try:
            sol = self.solve(x, wa, v, surf, thr, self.sol.copy())
            if not np.all(np.isfinite(sol)):
                raise ValueError
        except (ValueError, ZeroDivisionError, np.linalg.LinAlgError):
            sol = self.sol.copy()
        self.sol, out, self.command = self.publish(x, fd, sol)
        if self.k_I.any():
            hold = ((out > self.hi) & (e < 0)) | ((out < self.lo) & (e > 0))
            self.z = np.clip(self.z + np.where(hold, 0.0, DT * e), -self.z_max, self.z_max)
        self.des_prev, self.have = des.copy(), True

    def pseudo_control(self, v, des):
        return v

    def publish(self, x, fd, sol):
        cmd = np.clip(sol, self.lo, self.hi)
        return cmd.copy(), sol, cmd


def air_state(x, wa):
    """The state with (V, alpha, beta) replaced by the air-relative (V_a, alpha_a, beta_a)."""
    xa = np.array(x, float)
    xa[:3] = wa[1:4]
    return xa


class K3(NdiStage):
    """(chi_k, gamma_k, V_a) -> (mu, alpha, thrust) from the wind-axes force equations;
    the throttle by bisection on the static engine map."""

    def tracked(self, x, wa):
        _vg, chi_k, gam_k, _ = flight_path(x)
        return np.array([chi_k, gam_k, wa[1]])

    def pseudo_control(self, v, des):
        if self.have:
            dd = des - self.des_prev
            dd[0] = wrap(dd[0])
            v = v + dd / DT
        v[1] = min(max(v[1], -0.06), 0.06)
        return v

    def solve(self, x, wa, v, surf, thr, z0):
        xa = air_state(x, wa)
        u = np.concatenate([[thr], surf])
        gamma = flight_path(x)[2]

        def rates(z):
            mu, al, T = z
            xz = xa.copy()
            xz[1] = al
            ex = model(xz, u)[1]
            Vz, be, qbar = xz[0], xz[2], ex[3]
            f = qbar * S_REF * np.array(ex[8][:3]) + np.array([T, 0.0, 0.0])     # body forces
            ca, sa, cb, sb = math.cos(al), math.sin(al), math.cos(be), math.sin(be)
            fxw = f[0] * ca * cb + f[1] * sb + f[2] * sa * cb
            Y = -f[0] * ca * sb + f[1] * cb - f[2] * sa * sb
            L = f[0] * sa - f[2] * ca
            cg = math.cos(gamma)
            return [(L * math.sin(mu) + Y * math.cos(mu)) / (MASS * Vz * cg),
                    (L * math.cos(mu) - Y * math.sin(mu)) / (MASS * Vz) - G * cg / Vz,
                    fxw / MASS - G * math.sin(gamma)]

        return newton(rates, z0, v)

    def publish(self, x, fd, sol):
        out = sol.copy()
        out[2] = self.throttle_for(sol[2], x[11], fd[1])
        cmd = np.clip(out, self.lo, self.hi)
        sol = np.array([cmd[0], cmd[1], sol[2]])
        return sol, out, cmd

    @staticmethod
    def throttle_for(T, h, mach):
        lo, hi = 0.0, 1.0
        if T <= f16m.thrust_command(lo, h, mach):
            return 0.0
        if T >= f16m.thrust_command(hi, h, mach):
            return 1.0
        for _ in range(30):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if f16m.thrust_command(mid, h, mach) < T else (lo, mid)
        return 0.5 * (lo + hi)


class K2(NdiStage):
    """(mu_a, alpha_a, beta_a) -> body rates (p, q, r)."""

    def tracked(self, x, wa):
        return np.array([wa[0], wa[2], wa[3]])

    def solve(self, x, wa, v, surf, thr, z0):
        xa = air_state(x, wa)
        u = np.concatenate([[thr], surf])

        def rates(pqr):
            xz = xa.copy()
            xz[6:9] = pqr
            xd = np.array(model(xz, u)[0])
            eps = 1e-4
            mu_p = bank_angle(*(xz[1:5] + eps * xd[1:5]))
            mu_m = bank_angle(*(xz[1:5] - eps * xd[1:5]))
            return [wrap(mu_p - mu_m) / (2 * eps), xd[1], xd[2]]

        return newton(rates, z0, v)


class K1(NdiStage):
    """(p, q, r) -> SSRC surfaces (delta_a, delta_e, delta_r)."""

    wrap_first = False

    def tracked(self, x, wa):
        return np.array(x[6:9])

    def solve(self, x, wa, v, surf, thr, z0):
        xa = air_state(x, wa)
        return newton(lambda d: model(xa, np.concatenate([[thr], SSRC @ d]))[0][6:9], z0, v)


# ------------------------------------------------------------------------------- loop
TAU_ACT, RATE_ACT, POS_ACT = 0.05, 60.0 * D2R, 25.0 * D2R


def plant_rates(s, thr, surf_cmd, wind):
    """d/dt of [F-16 state (13), actuator positions (5)]."""
    act = s[13:]
    xd = model(s[:13], np.concatenate([[thr], act]), wind)[0]
    act_dot = np.clip((np.clip(surf_cmd, -POS_ACT, POS_ACT) - act) / TAU_ACT, -RATE_ACT, RATE_ACT)
    return np.concatenate([xd, act_dot])


def rk3(s, h, *args):
    k1 = plant_rates(s, *args)
    k2 = plant_rates(s + 0.5 * h * k1, *args)
    k3 = plant_rates(s - h * k1 + 2.0 * h * k2, *args)
    return s + h / 6.0 * (k1 + 4.0 * k2 + k3)


def setup(seed):
    tr = f16trim.trim_level(Guidance.V, Guidance.H0, PLANT)
    guid = Guidance()
    x0 = np.array(tr.state, float)
    x0[5], x0[9], x0[10], x0[11] = guid.CHI0, guid.start[0], guid.start[1], guid.H0
    alpha0, el0 = float(tr.state[1]), float(tr.controls[1])
    k3 = K3([0.5, 0.8, 0.3], [0.05, 0.10, 0.05], [0.6, 0.6, 10.0], [-60 * D2R, -5 * D2R, 0.0],
            [60 * D2R, 20 * D2R, 1.0], [0.0, alpha0, float(tr.state[12])])
    k2 = K2([2.0, 2.0, 1.5], [0, 0, 0], [1, 1, 1], [-1.5, -0.5, -0.5], [1.5, 0.5, 0.5], [0, 0, 0])
    k1 = K1([4.0, 4.0, 3.0], [0, 0, 0], [1, 1, 1], [-POS_ACT] * 3, [POS_ACT] * 3, [0.0, el0, 0.0])
    # the NDI's published commands start at the clipped warm starts; K3's throttle output
    # starts at its initial solution entry clipped to [0, 1], as in the Drake loop
    s0 = np.concatenate([x0, np.array(tr.controls[1:6], float)])
    return s0, guid, Wind(seed), k3, k2, k1


def model_eval_us(s, n=2000):
    """Wall time of one F-16 model evaluation [us] at the start state: says whether the
    project's plain-Python model, which this reference calls, has changed speed."""
    x, u = list(map(float, s[:13])), [0.5] + list(map(float, s[13:]))
    t0 = time.perf_counter()
    for _ in range(n):
        f16m.evaluate(x, u, [0.0, 0.0, 0.0], PLANT)
    return (time.perf_counter() - t0) / n * 1e6


def simulate(seed=0, t_end=T_END):
    s, guid, wind, k3, k2, k1 = setup(seed)
    w0 = time.perf_counter()
    n = int(round(t_end / DT))
    per_check = int(round(CHECK_S / DT))
    log = []
    status, stop = "ok", None
    h_td = Guidance.H_TD
    for k in range(n + 1):
        t = k * DT
        x = s[:13]
        thr, surf = k3.command[2], SSRC @ k1.command      # what was applied over the last step
        ex = model(x, np.concatenate([[thr], s[13:]]), wind.ned)[1]
        # air data: [mu_a, V_a, alpha_a, beta_a] (the bank of the air-relative velocity)
        wa = np.array([bank_angle(ex[1], ex[2], x[3], x[4]), ex[0], ex[1], ex[2]])
        fd = np.array([ex[3], ex[4], ex[5]])
        # the log at t_k, before the updates (Drake publishes first)
        log.append(np.concatenate([[t], x, guid.path, [wind.u_g]]))
        if k % per_check == 0 and k > 0:
            if not (np.all(np.isfinite(s)) and 30 <= x[0] <= 250 and -20 * D2R <= x[1] <= 40 * D2R
                    and abs(x[3]) <= 85 * D2R and -5 <= x[11] <= 3000):
                status = "diverged"
                break
            if guid.path[7] >= 0.0 and x[11] <= h_td:
                stop = "touchdown"
                break
        if k == n:
            break
        # every block reads the others' previous outputs (state outputs)
        cmd3, cmd2 = k3.command.copy(), k2.command.copy()
        des3 = guid.command[:3].copy()
        des2 = np.array([cmd3[0], cmd3[1], guid.command[3]])
        guid.update(x, t)
        wind.update(x)
        k3.update(x, wa, fd, des3, surf, thr)
        k2.update(x, wa, fd, des2, surf, thr)
        k1.update(x, wa, fd, cmd2, surf, thr)
        s = rk3(s, DT, k3.command[2], SSRC @ k1.command, wind.ned)
    wall = time.perf_counter() - w0
    return np.array(log), status, stop, wall


def metrics(log):
    t, x, path, ug = log[:, 0], log[:, 1:14], log[:, 14:22], log[:, 22]
    h, flare_t, seg = x[:, 11], path[:, 7], np.round(path[:, 0]).astype(int)
    out = {"segment_start_s": {str(k): (float(t[np.argmax(seg == k)]) if np.any(seg == k) else None)
                               for k in range(2, 7)},
           "max_abs_cross_track_m": float(np.max(np.abs(path[:, 1]))),
           "u_turbulence_rms_mps": float(np.sqrt(np.mean(ug ** 2)))}
    idx = np.nonzero((flare_t[1:] >= 0) & (h[:-1] > Guidance.H_TD) & (h[1:] <= Guidance.H_TD))[0]
    if idx.size:
        i = int(idx[0])
        f = (h[i] - Guidance.H_TD) / (h[i] - h[i + 1])

        def lerp(a):
            return float(a[i] + f * (a[i + 1] - a[i]))

        down0, down1 = (velocity_ned(x[j])[2] for j in (i, i + 1))
        out["touchdown"] = {"t_s": lerp(t), "x_m": lerp(x[:, 9]), "y_m": lerp(x[:, 10]),
                            "V_ground_mps": lerp(x[:, 0]),
                            "sink_rate_mps": float(down0 + f * (down1 - down0)),
                            "phi_deg": lerp(x[:, 3]) / D2R}
    else:
        out["touchdown"] = None
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=0, help="turbulence seed (the scenario's 0)")
    ap.add_argument("--duration", type=float, default=T_END, help="longest simulated time [s]")
    ap.add_argument("--f16-from", metavar="REV", help="the F-16 model code of this git "
                    "revision (default: this tree's); see f16_package")
    a = ap.parse_args()
    log, status, stop, wall = simulate(a.seed, a.duration)
    sim_t = float(log[-1, 0])
    print(json.dumps({"script": "landing_ndi_loop", "scenario": "landing-ndi-nominal",
                      "status": status, "stop": stop, "sim_time_s": sim_t, "wall_time_s": wall,
                      "real_time_factor": sim_t / wall, "f16_from": a.f16_from or "this tree",
                      "model_eval_us": model_eval_us(setup(a.seed)[0]),
                      "metrics": metrics(log)}))


if __name__ == "__main__":
    main()
