"""NDI baseline of the landing (spec section 7): the ABNC cascade with exact inversions
of the controller's copy of the healthy plant model in place of NN3, NN2 and NN1.

Same ports, timing, stage laws (error (6), pseudo-control (5), stage integral with
z0 = 0 and conditional integration), command limits, delays, actuators and
allocation as the ABNC stages (the ports of ``stage.LandingStage``).  The model is the
controller's copy, ``ControllerModel`` below:
healthy surfaces, zero wind, measured air-relative state (V_a, alpha_a, beta_a in
place of V, alpha, beta), the previous sample's commanded surfaces and throttle
(delta^Delta).  The diagram fills it with the plant's functions (``plants/f16/model``
``evaluate`` and ``thrust_command`` at the plant's F16Params), so that this block imports
no plant.

Each sample the inverse is solved by Newton's method from the previous solution
(warm start), with one central-difference Jacobian per sample and up to
``newton_iterations`` steps:

* K3 (``NdiK3Stage``): unknowns (mu, alpha, T) with [chi_dot, gamma_dot, V_dot] = V3 from the
  wind-axes force equations (thrust T along body x, forces F_w in wind axes,
  L = -F_zw, Y = F_yw):
      m V_dot            = F_xw - m g sin(gamma)
      m V gamma_dot      = L cos(mu) - Y sin(mu) - m g cos(gamma)
      m V cos(gamma) chi_dot = L sin(mu) + Y cos(mu)
  with the aerodynamic coefficients of the model at alpha and the measured
  (beta, V_a, h, q, delta^Delta); then delta_p inverts the static engine map
  T = THRUST(TGEAR(delta_p)) by bisection (the 5 s lag is not inverted).
* K2 (``NdiK2Stage``): unknowns (p, q, r) with d/dt(mu_a, alpha_a, beta_a) = V2; alpha_dot,
  beta_dot from ``evaluate``, mu_dot by a central directional difference of
  ``bank_angle`` along x_dot.
* K1 (``NdiK1Stage``): unknowns the surfaces (SSRC: delta_a, delta_e, delta_r; MSRC: the five
  surfaces, minimum norm delta = delta_k + J^+ (V1 - f(delta_k))) with
  (p_dot, q_dot, r_dot) = V1.

Pseudo-controls: V3 = ff - Gamma e_eff (ff the backward difference of the commands,
the path's turn rate, flare and speed references; gamma_dot limited to
``gamma_rate_limit``); V2 = -Gamma e_eff; V1 = -Gamma e_eff.
"""

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from pydrake.systems.framework import BasicVector

from neuroadapt.params import check_int, check_positive, check_range, check_size, validated
from neuroadapt.systems.landing.allocation import allocation_matrix
from neuroadapt.systems.landing.guidance import kinematics, wrap
from neuroadapt.systems.landing.stage import LandingStage


@dataclass(frozen=True)
class ControllerModel:
    """The NDI's copy of the healthy plant model: same airframe, zero wind.

    dynamics : (x, u, wind_ned) -> (xdot, extras), the plant model's ``evaluate``
        (extras[3] = qbar, extras[8] = body-axis force coefficients (CX, CY, CZ));
    thrust : (throttle, h, mach) -> thrust command [N] (static engine map);
    mass [kg], g [m/s^2], S [m^2] : the airframe constants of the force equations.
    """

    dynamics: Callable
    thrust: Callable
    mass: float
    g: float
    S: float

    def evaluate(self, x, u):
        """(xdot, extras) of the model at state ``x``, controls ``u`` and zero wind."""
        return self.dynamics(x, u, _ZERO_WIND)


_ZERO_WIND = (0.0, 0.0, 0.0)


@dataclass
class LandingNdiParams:
    """One NDI stage.  Gamma [1/s]; integral_gain, integral_limit as the ABNC stage;
    command_min/max per output; initial_solution : warm start of the first sample;
    gamma_rate_limit [rad/s] (K3); mu_rate_limit [rad/s]: rate limit of the published
    bank command (K3; spec section 10 item 1, the roll-in and roll-out of the turn);
    feedforward : K3 adds the backward difference of its commands;
    newton_iterations; jacobian_step (relative central-difference step)."""

    Gamma: list[float] = field(default_factory=lambda: [0.5, 0.8, 0.3])
    integral_gain: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    integral_limit: list[float] = field(default_factory=lambda: [1.0e9, 1.0e9, 1.0e9])
    command_min: list[float] = field(default_factory=lambda: [-1e9, -1e9, -1e9])
    command_max: list[float] = field(default_factory=lambda: [1e9, 1e9, 1e9])
    initial_solution: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    gamma_rate_limit: float = 0.06
    mu_rate_limit: float = 1.0e9
    feedforward: bool = True
    newton_iterations: int = 3
    jacobian_step: float = 1e-5

    def check(self) -> None:
        check_size("Gamma", self.Gamma, 3)
        for i, g in enumerate(self.Gamma):
            check_positive(f"Gamma[{i}]", g)
        check_size("integral_gain", self.integral_gain, 3)
        check_size("integral_limit", self.integral_limit, 3)
        n = len(self.initial_solution)
        if n not in (3, 5):
            raise ValueError(f"initial_solution: must have 3 or 5 entries (got {n})")
        check_size("command_min", self.command_min, n)
        check_size("command_max", self.command_max, n)
        check_positive("gamma_rate_limit", self.gamma_rate_limit)
        check_positive("mu_rate_limit", self.mu_rate_limit)
        check_int("newton_iterations", self.newton_iterations, lo=1, hi=50)
        check_range("jacobian_step", self.jacobian_step, 1e-9, 1e-2)


def bank_angle(alpha, beta, phi, theta) -> float:
    """Velocity-vector bank mu of the (air-relative) velocity with angles (alpha, beta)
    and Euler angles (phi, theta) (S&L wind-axes relations, as ``model.wind_axes``)."""
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    cph, sph, cth, sth = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
    return math.atan2(sth * ca * sb + sph * cth * cb - sa * sb * cph * cth,
                      sth * sa + ca * cph * cth)


def newton(f, z0, target, iterations, h, pinv=False):
    """z with f(z) = target: one central-difference Jacobian at z0, then chord steps."""
    z = np.array(z0, float)
    n = z.size
    f0 = np.asarray(f(z))
    J = np.empty((f0.size, n))
    for i in range(n):
        dz = h * max(1.0, abs(z[i]))
        zp = z.copy()
        zm = z.copy()
        zp[i] += dz
        zm[i] -= dz
        J[:, i] = (np.asarray(f(zp)) - np.asarray(f(zm))) / (2 * dz)
    Jinv = np.linalg.pinv(J) if pinv else np.linalg.inv(J)
    r = target - f0
    for k in range(iterations):
        z = z + Jinv @ r
        if k + 1 < iterations:
            r = target - np.asarray(f(z))
    return z


def air_state(x, wa) -> list:
    """The plant state with (V, alpha, beta) replaced by the measured air-relative
    (V_a, alpha_a, beta_a): what the controller's zero-wind model is evaluated at."""
    xa = list(x)
    xa[0], xa[1], xa[2] = wa[3], wa[4], wa[5]
    return xa


class _NdiStage(LandingStage):
    """NDI inverse of one stage (module docstring); ports of ``stage.LandingStage``.

    ``diagnostics`` (6 + 2 n_out) = [e_eff (3), v (3), unclamped solution (n_out),
    zeros (n_out)].  A subclass per stage says what is tracked and solves its inverse.
    """

    wrap_first = True

    def __init__(self, params: LandingNdiParams, model: ControllerModel,
                 period_s: float = 0.02, name: str | None = None):
        self.params = P = validated(params)
        super().__init__(len(P.initial_solution), period_s, name or type(self).__name__)
        self.model = model
        self._Gam = np.asarray(P.Gamma, float)
        self._kI = np.asarray(P.integral_gain, float)
        self._zmax = np.array([(lim / k) if k > 0 else 0.0
                               for lim, k in zip(P.integral_limit, P.integral_gain)])
        self._lo = np.asarray(P.command_min, float)
        self._hi = np.asarray(P.command_max, float)
        n = self.n_out
        sol0 = np.asarray(P.initial_solution, float)
        # memory: [solution (n), previous desired (3), have-previous flag, integral (3)]
        self._mem = self.DeclareDiscreteState(BasicVector(
            np.concatenate([sol0, np.zeros(3), [0.0], np.zeros(3)])))
        self.declare_outputs(np.minimum(np.maximum(sol0, self._lo), self._hi),
                             np.concatenate([np.zeros(6), sol0, np.zeros(n)]))

    def air_state(self, x, wa):
        return air_state(x, wa)

    # -- per stage
    def tracked(self, x, wa) -> list:
        raise NotImplementedError

    def pseudo_control(self, v, des, des_prev, have):
        """V of the stage from v = -Gamma e_eff (K3 adds its feed-forward)."""
        return v

    def solve(self, x, wa, v, surf, thr, z0):
        """The stage's inverse for pseudo-control ``v`` from warm start ``z0``."""
        raise NotImplementedError

    def publish(self, context, x, sol):
        """(next warm start, unclamped output, published command) from the solution."""
        out = np.array(sol, float)
        cmd = np.minimum(np.maximum(out, self._lo), self._hi)
        return cmd.copy(), out, cmd

    def _update(self, context, ds):
        P = self.params
        n = self.n_out
        x = self._state.Eval(context).tolist()
        wa = self._wa.Eval(context).tolist()
        des = np.array(self._des.Eval(context))
        surf = self._surf.Eval(context).tolist()
        thr = float(self._thr.Eval(context)[0])
        mem = context.get_discrete_state(self._mem).get_value().copy()
        sol_prev, des_prev, have, z = mem[:n], mem[n:n + 3], mem[n + 3], mem[n + 4:n + 7]
        e = np.array(self.tracked(x, wa)) - des
        if self.wrap_first:
            e[0] = wrap(e[0])
        e_eff = e + self._kI * z
        v = self.pseudo_control(-self._Gam * e_eff, des, des_prev, have)
        try:
            sol = self.solve(x, wa, v, surf, thr, sol_prev.copy())
            if not np.all(np.isfinite(sol)):
                raise ValueError
        except (ValueError, ZeroDivisionError, np.linalg.LinAlgError):
            sol = np.array(sol_prev)
        sol, out, cmd = self.publish(context, x, sol)
        if self._kI.any():
            de = self.period_s * e
            if n == 3:
                hold = ((out > self._hi) & (-e > 0)) | ((out < self._lo) & (-e < 0))
                de = np.where(hold, 0.0, de)
            z = np.minimum(np.maximum(z + de, -self._zmax), self._zmax)
        ds.get_mutable_vector(self._mem).SetFromVector(
            np.concatenate([sol, des, [1.0], z]))
        ds.get_mutable_vector(self._cmd).SetFromVector(cmd)
        ds.get_mutable_vector(self._diag).SetFromVector(
            np.concatenate([e_eff, v, out, np.zeros(n)]))


class NdiK3Stage(_NdiStage):
    """K3: tracks (chi_k, gamma_k, V_a); unknowns (mu, alpha, T), then delta_p by the
    static engine inverse; V3 with the command feed-forward and the gamma_dot limit; the
    published bank command rate-limited (module docstring)."""

    stage = 3

    def __init__(self, params: LandingNdiParams, model: ControllerModel,
                 period_s: float = 0.02, name: str = "NDI_K3_stage"):
        super().__init__(params, model, period_s, name)

    def tracked(self, x, wa):
        g = kinematics(x)
        return [g[4], g[5], wa[3]]

    def pseudo_control(self, v, des, des_prev, have):
        P = self.params
        if P.feedforward and have > 0:
            dd = des - des_prev
            dd[0] = wrap(dd[0])
            v = v + dd / self.period_s
        v[1] = min(max(v[1], -P.gamma_rate_limit), P.gamma_rate_limit)
        return v

    def k3_forces(self, xa, u, al):
        """(qbar, CX, CY, CZ) of the model at the air state ``xa`` with alpha = ``al``."""
        x = list(xa)
        x[1] = al
        ex = self.model.evaluate(x, u)[1]
        return ex[3], ex[8][0], ex[8][1], ex[8][2]

    def k3_rates(self, xa, u, gamma, z, forces=None):
        """[chi_dot, gamma_dot, V_dot] of the wind-axes force equations at (mu, alpha, T) = z;
        ``forces`` (default ``k3_forces``) gives the model's (qbar, CX, CY, CZ) at alpha."""
        mu, al, T = z
        m, g, S = self.model.mass, self.model.g, self.model.S
        qbar, cx, cy, cz = (forces or self.k3_forces)(xa, u, al)
        V, be = xa[0], xa[2]
        fx, fy, fz = qbar * S * cx + T, qbar * S * cy, qbar * S * cz
        ca, sa, cb, sb = math.cos(al), math.sin(al), math.cos(be), math.sin(be)
        fxw = fx * ca * cb + fy * sb + fz * sa * cb
        fyw = -fx * ca * sb + fy * cb - fz * sa * sb
        fzw = -fx * sa + fz * ca
        L, Y = -fzw, fyw
        cg = math.cos(gamma)
        return [(L * math.sin(mu) + Y * math.cos(mu)) / (m * V * cg),
                (L * math.cos(mu) - Y * math.sin(mu)) / (m * V) - g * cg / V,
                fxw / m - g * math.sin(gamma)]

    def throttle_for(self, T, h, mach) -> float:
        """Static inverse of THRUST(TGEAR(throttle)) by bisection on [0, 1]."""
        th = self.model.thrust
        lo, hi = 0.0, 1.0
        if T <= th(lo, h, mach):
            return 0.0
        if T >= th(hi, h, mach):
            return 1.0
        for _ in range(30):
            mid = 0.5 * (lo + hi)
            if th(mid, h, mach) < T:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    def solve(self, x, wa, v, surf, thr, z0):
        P = self.params
        xa = air_state(x, wa)
        u = [thr] + list(surf)
        gamma = kinematics(x)[5]
        # the model depends on alpha alone among the unknowns: of the Jacobian's six
        # evaluations only the two alpha steps need the model, the mu and T steps reuse
        # the evaluation at the current alpha (same inputs, the same numbers)
        seen = {}

        def forces(xa_, u_, al):
            if al not in seen:
                seen[al] = self.k3_forces(xa_, u_, al)
            return seen[al]

        return newton(lambda z: self.k3_rates(xa, u, gamma, z, forces), z0, v,
                      P.newton_iterations, P.jacobian_step)

    def publish(self, context, x, sol):
        P = self.params
        out = np.array(sol, float)
        fd = self._fd.Eval(context)
        out[2] = self.throttle_for(sol[2], x[11], float(fd[1]))
        sol = np.array([sol[0], sol[1], sol[2]])
        cmd = np.minimum(np.maximum(out, self._lo), self._hi)
        mu_prev = float(context.get_discrete_state(self._cmd).get_value()[0])
        step = P.mu_rate_limit * self.period_s
        cmd[0] = min(max(cmd[0], mu_prev - step), mu_prev + step)
        # keep the thrust unknown inside what the throttle range can give
        sol[0], sol[1] = cmd[0], cmd[1]
        return sol, out, cmd


class NdiK2Stage(_NdiStage):
    """K2: tracks (mu_a, alpha_a, beta_a); unknowns the body rates (p, q, r)."""

    stage = 2

    def __init__(self, params: LandingNdiParams, model: ControllerModel,
                 period_s: float = 0.02, name: str = "NDI_K2_stage"):
        super().__init__(params, model, period_s, name)

    def tracked(self, x, wa):
        return [wa[0], wa[4], wa[5]]

    def k2_rates(self, xa, u, pqr):
        """d/dt (mu_a, alpha_a, beta_a) of the model at body rates ``pqr``."""
        x = list(xa)
        x[6], x[7], x[8] = pqr
        xd = self.model.evaluate(x, u)[0]
        e = 1e-4
        mu_p = bank_angle(x[1] + e * xd[1], x[2] + e * xd[2], x[3] + e * xd[3], x[4] + e * xd[4])
        mu_m = bank_angle(x[1] - e * xd[1], x[2] - e * xd[2], x[3] - e * xd[3], x[4] - e * xd[4])
        return [wrap(mu_p - mu_m) / (2 * e), xd[1], xd[2]]

    def solve(self, x, wa, v, surf, thr, z0):
        P = self.params
        xa = air_state(x, wa)
        u = [thr] + list(surf)
        return newton(lambda w: self.k2_rates(xa, u, w), z0, v, P.newton_iterations,
                      P.jacobian_step)


class NdiK1Stage(_NdiStage):
    """K1: tracks (p, q, r); unknowns the allocation's inputs (``allocation`` ssrc: 3,
    msrc: 5 surfaces, minimum norm)."""

    stage = 1
    wrap_first = False

    def __init__(self, params: LandingNdiParams, model: ControllerModel,
                 allocation: str = "ssrc", period_s: float = 0.02, name: str = "NDI_K1_stage"):
        self._A = allocation_matrix(allocation)
        super().__init__(params, model, period_s, name)
        if self.n_out != self._A.shape[1]:
            raise ValueError(f"initial_solution: must have {self._A.shape[1]} entries for "
                             f"allocation {allocation} (got {self.n_out})")

    def tracked(self, x, wa):
        return [x[6], x[7], x[8]]

    def k1_rates(self, xa, thr, delta):
        """(p_dot, q_dot, r_dot) of the model with allocation input ``delta``."""
        u = [thr] + (self._A @ delta).tolist()
        return self.model.evaluate(xa, u)[0][6:9]

    def solve(self, x, wa, v, surf, thr, z0):
        P = self.params
        xa = air_state(x, wa)
        return newton(lambda d: self.k1_rates(xa, thr, d), z0, v, P.newton_iterations,
                      P.jacobian_step, pinv=self.n_out != 3)
