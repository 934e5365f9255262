"""One stage of the full 6-DOF ABNC cascade of paper 000 (Sec. II.B-C, IV) for the
landing: tracking error, stage integral, pseudo-control, scaled network input and
the stage's MISO growing RBF networks (spec reading R1), in one LeafSystem.

For stage i with tracked 3-vector x_i and command x_i^d (eq. 6, 5):

    e      = x_i - x_i^d                      (angles in chi, mu wrapped to (-pi, pi])
    e_eff  = e + k_I z,  z_{k+1} = sat(z_k + dt e_k)   (R4: stage 3 only; |k_I z| <= limit;
             no integration of e_j while output j is beyond its command limit and the
             integral would drive it further: the spec's NDI anti-windup, used for both)
    v      = -Gamma e_eff                     (5)
    x_net  = (raw inputs - offset) / scale    (R2: the (9) argument lists, dimensionless)

and for every output j of the stage one growing RBF network (8) whose output
sigma_j follows the update rule (14) with the Lambda row of j:

    sigma_dot_j = -sum_k Lambda_jk e_eff,k - Omega_j sigma_j,   w_dot = pinv(grad g_j) sigma_dot_j  (16)-(18)

inside the dead zone ||e_eff|| > eps = max(eps_max r^n, eps_min) (one dead zone per
stage, on the norm of the stage's 3-vector of effective errors, R1), with growth at
the current input (R3).  The published command is clamp(sigma, command limits) (R6);
sigma itself is not clamped.

Inputs per stage (R2, R5), one class each on the shared ``stage.LandingStage``:

* ``Nn3Stage``: tracked (chi_k, gamma_k, V) (inertial course and flight path; V the airspeed
  V_a, or with ``speed_signal: inertial`` the inertial speed V_k of the same flight-path
  triple as F4, docs/landing.md reading I), network input [p, q, r, beta_a, v7, v8, v9,
  gamma_k, V, h, delta^Delta (3)], outputs (mu_d, alpha_d, delta_p).
* ``Nn2Stage``: tracked (mu_a, alpha_a, beta_a) (air-relative wind axes), network input
  [v4, v5, v6, mu_a, alpha_a, beta_a, gamma_k, V_a, h, delta^Delta (3), delta_p], outputs
  (p_d, q_d, r_d).
* ``Nn1Stage``: tracked (p, q, r), network input the nine linear-inversion terms of R2
  [I_xx v1/(qbar S b C_lda), I_yy v2/(qbar S cbar C_mde), I_zz v3/(qbar S b C_ndr),
  -C_ma alpha/C_mde, -C_mq cbar q/(2V C_mde), -C_lp b p/(2V C_lda), -C_nr b r/(2V C_ndr),
  -C_lb beta/C_lda, -C_nb beta/C_ndr] / 0.1 rad, with the derivatives fixed at the start
  trim (``plants/f16/linearize.nn1_terms``) and qbar, V measured; outputs (delta_a, delta_e, delta_r) for SSRC,
  the five surfaces [ail_l, ail_r, el_l, el_r, rdr] for MSRC.

delta^Delta = the equivalent commanded surfaces (delta_a, delta_e, delta_r) of the
previous sample (``surfaces_delayed`` is the allocation output fed by NN1's state
output).  The kernel is ``systems/networks/growing_rbf.step_inplace`` (single
output); the stage's error reaches it as the scalar Lambda_j . e_eff with a unit
Lambda, and the dead zone on ||e_eff|| is applied here (the kernel's own dead zone
is disabled), which is the vector-error / norm-dead-zone extension of R1 without
changing the shared kernel.
"""

from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import BasicVector

from neuroadapt.params import check_int, check_positive, check_range, check_size, validated
from neuroadapt.systems.landing.allocation import EQUIVALENT
from neuroadapt.systems.landing.guidance import kinematics, wrap
from neuroadapt.systems.landing.stage import LandingStage
from neuroadapt.systems.networks import growing_rbf as grbf

_TINY = 1e-300


@dataclass
class NetworkGains:
    """Table 2 / 3 row of one stage's networks: Lambda (n_out rows of 3), Omega (n_out
    leaks) [1/s], Gamma (3) [1/s] of the pseudo-control (5), dead zone eps_min <= eps_max
    on the norm of the stage's effective error (R1)."""

    Lambda: list[list[float]] = field(default_factory=lambda: [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])
    Omega: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0])
    Gamma: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0])
    eps_min: float = 0.001
    eps_max: float = 0.002

    @property
    def n_outputs(self) -> int:
        return len(self.Omega)

    def check(self) -> None:
        n = len(self.Omega)
        if n not in (3, 5):
            raise ValueError(f"Omega: must have 3 or 5 entries (got {n})")
        if len(self.Lambda) != n or any(len(row) != 3 for row in self.Lambda):
            raise ValueError(f"Lambda: must be {n} rows of 3, one per entry of Omega "
                             f"(got {self.Lambda!r})")
        check_size("Lambda", np.ravel(np.asarray(self.Lambda, float)), 3 * n)
        for i, w in enumerate(self.Omega):
            check_range(f"Omega[{i}]", w, 0.0, 1e4)
        check_size("Gamma", self.Gamma, 3)
        check_positive("eps_min", self.eps_min)
        check_positive("eps_max", self.eps_max)
        if self.eps_min > self.eps_max:
            raise ValueError(f"eps_min: must be <= eps_max ({self.eps_max}) (got {self.eps_min})")


@dataclass
class NetworkGrowth:
    """Growth of every MISO network (R1, R3): at most ``n_max`` neurons per output,
    a neuron is added at the current input when its distance to the nearest centre
    exceeds ``novelty_distance`` (normalized input units); overlap ``kappa_p``;
    dead-zone decay ``r`` (eps = max(eps_max r^n, eps_min))."""

    n_max: int = 20
    novelty_distance: float = 0.1
    kappa_p: float = 2.5
    r: float = 0.877

    def check(self) -> None:
        check_int("n_max", self.n_max, lo=0)
        check_positive("novelty_distance", self.novelty_distance)
        check_positive("kappa_p", self.kappa_p)
        check_range("r", self.r, 0.0, 1.0, lo_open=True, hi_open=True)


@dataclass
class LandingStageParams:
    """Parameters of one landing ABNC stage (module docstring); SI, radians.

    gains : the stage's Table 2 / 3 row; growth : the growth rule (R3);
    integral_gain : k_I per error [1/s]; integral_limit : bound of |k_I z| (units of e);
    initial_integral : z0; output_bias : W0 of each net (trim outputs, R4);
    command_min, command_max : limits of the published command (R6);
    input_offset, input_scale : x_net = (raw - offset)/scale (R2);
    nn1_terms : 9 fixed linear-inversion factors (NN1 only, see ``nn1_features``).
    The diagram computes every field but ``gains`` and ``growth`` from the trim.
    """

    gains: NetworkGains = field(default_factory=NetworkGains)
    growth: NetworkGrowth = field(default_factory=NetworkGrowth)
    integral_gain: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    integral_limit: list[float] = field(default_factory=lambda: [1.0e9, 1.0e9, 1.0e9])
    initial_integral: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    output_bias: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    command_min: list[float] = field(default_factory=lambda: [-1e9, -1e9, -1e9])
    command_max: list[float] = field(default_factory=lambda: [1e9, 1e9, 1e9])
    input_offset: list[float] = field(default_factory=lambda: [0.0] * 13)
    input_scale: list[float] = field(default_factory=lambda: [1.0] * 13)
    nn1_terms: list[float] = field(default_factory=lambda: [1.0] * 9)

    @property
    def n_outputs(self) -> int:
        return self.gains.n_outputs

    def check(self) -> None:
        n = self.n_outputs
        check_size("integral_gain", self.integral_gain, 3)
        for i, k in enumerate(self.integral_gain):
            check_range(f"integral_gain[{i}]", k, 0.0, 100.0)
        check_size("integral_limit", self.integral_limit, 3)
        for i, k in enumerate(self.integral_limit):
            check_positive(f"integral_limit[{i}]", k)
        check_size("initial_integral", self.initial_integral, 3)
        check_size("output_bias", self.output_bias, n)
        check_size("command_min", self.command_min, n)
        check_size("command_max", self.command_max, n)
        for i in range(n):
            if not self.command_min[i] <= self.command_max[i]:
                raise ValueError(f"command_max[{i}]: must be >= command_min[{i}] "
                                 f"({self.command_min[i]}) (got {self.command_max[i]})")
        for i, s in enumerate(self.input_scale):
            check_positive(f"input_scale[{i}]", s)
        check_size("nn1_terms", self.nn1_terms, 9)


def nn1_features(p, q, r, alpha, beta, qbar, V, v, terms) -> list:
    """The nine R2 inputs of NN1 (rad of surface) before the 0.1 rad scaling.

    ``terms`` = [I_xx/(S b C_lda), I_yy/(S cbar C_mde), I_zz/(S b C_ndr), -C_ma/C_mde,
    -C_mq cbar/(2 C_mde), -C_lp b/(2 C_lda), -C_nr b/(2 C_ndr), -C_lb/C_lda, -C_nb/C_ndr].
    Their sums are the linear inverses delta_e = I_yy v2/(qbar S cbar C_mde) - C_ma alpha/C_mde
    - C_mq cbar q/(2V C_mde) (and likewise roll/yaw without cross terms).
    """
    t = terms
    return [t[0] * v[0] / qbar, t[1] * v[1] / qbar, t[2] * v[2] / qbar,
            t[3] * alpha, t[4] * q / V, t[5] * p / V, t[6] * r / V,
            t[7] * beta, t[8] * beta]


class _AbncStage(LandingStage):
    """One ABNC stage with its MISO networks (module docstring), at ``period_s``.

    Ports: ``stage.LandingStage``.  ``diagnostics`` (6 + 2 n_out) = [e_eff (3), v (3),
    sigma (n_out) unclamped, neurons (n_out) -].  A subclass per stage says what is
    tracked and what the networks read (``measured``, ``network_input``).
    """

    n_inputs = 0
    wrap_first = True          # the first tracked variable is an angle (chi, mu)

    def __init__(self, params: LandingStageParams, period_s: float = 0.02,
                 name: str | None = None):
        self.params = P = validated(params)
        n_out = P.n_outputs
        super().__init__(n_out, period_s, name or type(self).__name__)
        if len(P.input_offset) != self.n_inputs or len(P.input_scale) != self.n_inputs:
            raise ValueError(f"input_offset, input_scale: must have {self.n_inputs} entries "
                             f"(got {len(P.input_offset)}, {len(P.input_scale)})")
        G, W = P.gains, P.growth
        self.net_params = [grbf.GrowingRbfParams(
            n_max=W.n_max, Lambda=(1.0,), Omega=(float(w),), eps_max=_TINY, eps_min=_TINY,
            r=W.r, kappa_p=W.kappa_p, novelty_distance=W.novelty_distance,
            freeze_at_s=0.0).placed(self.n_inputs, 1, self.period_s)
            for w in G.Omega]
        self.layout = grbf.layout_of(self.net_params[0])
        self._size = self.layout.size
        self._Lam = np.asarray(G.Lambda, float)
        self._Gam = np.asarray(G.Gamma, float)
        self._Lam_diag = (np.diag(self._Lam[:3, :3]).copy() if self._Lam.shape[0] == 3
                          else np.zeros(3))
        self._kI = np.asarray(P.integral_gain, float)
        self._zmax = np.array([(lim / k) if k > 0 else 0.0
                               for lim, k in zip(P.integral_limit, P.integral_gain)])
        self._off = np.asarray(P.input_offset, float)
        self._scale_inv = 1.0 / np.asarray(P.input_scale, float)
        self._lo = np.asarray(P.command_min, float)
        self._hi = np.asarray(P.command_max, float)
        self._lo_l, self._hi_l = self._lo.tolist(), self._hi.tolist()
        self._work = grbf.Workspace()
        self._swork = grbf.StackedWorkspace()
        self._omega = np.asarray(G.Omega, float)
        self._N = float(W.n_max)
        self._eps_max, self._eps_min, self._r = G.eps_max, G.eps_min, W.r
        self._zmax_l = self._zmax.tolist()
        self._kI_l = [float(k) for k in P.integral_gain]
        self._has_integral = any(k != 0.0 for k in self._kI_l)
        self._Gam_l = self._Gam.tolist()
        self._Lam_l = self._Lam.tolist()
        self._Lam_diag_l = self._Lam_diag.tolist()
        self._min_width = self.net_params[0].min_width
        self._ebuf = np.empty(1)
        nets0 = np.concatenate([grbf.initial_state(self.net_params[j], [P.output_bias[j]])
                                for j in range(n_out)])
        self._nets = self.DeclareDiscreteState(BasicVector(nets0))
        self._z = self.DeclareDiscreteState(BasicVector(np.asarray(P.initial_integral, float)))
        cmd0 = np.clip(np.asarray(P.output_bias, float), self._lo, self._hi)
        diag0 = np.concatenate([np.zeros(6), np.asarray(P.output_bias, float), np.zeros(n_out)])
        self.declare_outputs(cmd0, diag0)

    # -- what the stage tracks and what its networks read (one subclass per stage)
    def measured(self, context, x, wa):
        """(tracked 3-vector, raw network input with zeros where v goes, index of v)."""
        raise NotImplementedError

    def network_input(self, context, raw, iv, x, wa, v) -> list:
        """The raw network input with the pseudo-control ``v`` in place."""
        raw[iv:iv + 3] = v
        return raw

    def _update(self, context, ds):
        # plain float arithmetic on the 3-vectors (each numpy call on a tiny array
        # costs about a microsecond); operation by operation the arithmetic of the
        # numpy form, so the numbers are unchanged
        dt = self.period_s
        x = self._state.Eval(context).tolist()
        wa = self._wa.Eval(context).tolist()
        des = self._des.Eval(context).tolist()
        tracked, raw, iv = self.measured(context, x, wa)
        e = [tracked[0] - des[0], tracked[1] - des[1], tracked[2] - des[2]]
        if self.wrap_first:
            e[0] = wrap(e[0])
        kI = self._kI_l
        if self._has_integral:
            z = context.get_discrete_state(self._z).get_value().tolist()
            e_eff = [e[i] + kI[i] * z[i] for i in range(3)]
            # conditional integration (anti-windup): no integration of e_j while output j
            # is beyond its limit and the integral would push it further out
            zmax, hi, lo = self._zmax_l, self._hi_l, self._lo_l
            hold3 = self.n_out == 3
            if hold3:
                sig_old = context.get_discrete_state(self._diag).get_value()[6:9].tolist()
            z_new = []
            for i in range(3):
                de = dt * e[i]
                if hold3:
                    push = -self._Lam_diag_l[i] * e[i]
                    if (sig_old[i] > hi[i] and push > 0) or (sig_old[i] < lo[i] and push < 0):
                        de = 0.0
                z_new.append(min(max(z[i] + de, -zmax[i]), zmax[i]))
            ds.get_mutable_vector(self._z).SetFromVector(z_new)
        else:
            e_eff = [e[0] + 0.0, e[1] + 0.0, e[2] + 0.0]
        G = self._Gam_l
        v = [-G[0] * e_eff[0], -G[1] * e_eff[1], -G[2] * e_eff[2]]
        raw = self.network_input(context, raw, iv, x, wa, v)
        xn = (np.array(raw) - self._off) * self._scale_inv
        Z = ds.get_mutable_value(self._nets)
        S = self._size
        k = int(Z[1])
        eps = max(self._eps_max * self._r ** k, self._eps_min)
        ea = np.array(e_eff)
        # the two products through numpy (BLAS, possibly fused multiply-adds) as before
        learn = float(ea @ ea) > eps * eps
        lam_e = (self._Lam @ ea).tolist()
        n_out = self.n_out
        ebuf_l = [le if (le != 0.0 or not learn) else 1e-150 for le in lam_e]
        full = self._N > 0 and min(Z[0::S].tolist()) == self._N
        if full and (not learn or all(q * q > 0.0 for q in ebuf_l)):
            # every net full (no growth any more): one vectorised pass over the stage's
            # networks, operation by operation the same arithmetic as the loop below
            grbf.step_stacked_full_inplace(Z, n_out, xn, np.array(ebuf_l), learn,
                                           self._omega, dt, self._min_width,
                                           self.layout, self._swork)
        else:
            t_arg = -1.0 if learn else 1.0
            ebuf = self._ebuf
            for j in range(n_out):
                ebuf[0] = ebuf_l[j]
                grbf.step_inplace(Z[j * S:(j + 1) * S], xn, ebuf, t_arg, self.net_params[j],
                                  self.layout, self._work)
        sig = Z[S - 1::S].tolist()
        neu = Z[0::S].tolist()
        lo, hi = self._lo_l, self._hi_l
        ds.get_mutable_vector(self._cmd).SetFromVector(
            [min(max(sig[j], lo[j]), hi[j]) for j in range(n_out)])
        ds.get_mutable_vector(self._diag).SetFromVector(e_eff + v + sig + neu)


class Nn3Stage(_AbncStage):
    """Stage 3, NN3: tracks (chi_k, gamma_k, V), outputs (mu_d, alpha_d, delta_p); 13
    network inputs [p, q, r, beta_a, v7, v8, v9, gamma_k, V, h, delta^Delta (3)].
    ``speed_signal``: the tracked V is the airspeed V_a (``airspeed``, R5) or the
    inertial speed (``inertial``, docs/landing.md reading I)."""

    stage = 3
    n_inputs = 13

    def __init__(self, params: LandingStageParams, period_s: float = 0.02,
                 speed_signal: str = "airspeed", name: str = "NN3_stage"):
        if speed_signal not in ("airspeed", "inertial"):
            raise ValueError(f"speed_signal: must be one of ['airspeed', 'inertial'] "
                             f"(got {speed_signal!r})")
        self.speed_signal = speed_signal
        super().__init__(params, period_s, name)

    def measured(self, context, x, wa):
        surf = self._surf.Eval(context)
        _nd, _ed, _hd, _vg, chi, gam = kinematics(x)
        dd = (EQUIVALENT @ surf).tolist()
        V = wa[3] if self.speed_signal == "airspeed" else x[0]
        raw = [x[6], x[7], x[8], wa[5], 0.0, 0.0, 0.0, gam, V, x[11]] + dd
        return [chi, gam, V], raw, 4


class Nn2Stage(_AbncStage):
    """Stage 2, NN2: tracks (mu_a, alpha_a, beta_a), outputs (p_d, q_d, r_d); 13 network
    inputs [v4, v5, v6, mu_a, alpha_a, beta_a, gamma_k, V_a, h, delta^Delta (3), delta_p]."""

    stage = 2
    n_inputs = 13

    def __init__(self, params: LandingStageParams, period_s: float = 0.02,
                 name: str = "NN2_stage"):
        super().__init__(params, period_s, name)

    def measured(self, context, x, wa):
        surf = self._surf.Eval(context)
        thr = self._thr.Eval(context).tolist()
        gam = kinematics(x)[5]
        dd = (EQUIVALENT @ surf).tolist()
        raw = [0.0, 0.0, 0.0, wa[0], wa[4], wa[5], gam, wa[3], x[11]] + dd + [thr[0]]
        return [wa[0], wa[4], wa[5]], raw, 0


class Nn1Stage(_AbncStage):
    """Stage 1, NN1: tracks (p, q, r), outputs the surfaces (3 for SSRC, 5 for MSRC); 9
    network inputs, the linear-inversion terms ``nn1_features`` / 0.1 rad (R2).  Reads
    neither delta^Delta nor the throttle."""

    stage = 1
    n_inputs = 9
    wrap_first = False

    def __init__(self, params: LandingStageParams, period_s: float = 0.02,
                 name: str = "NN1_stage"):
        super().__init__(params, period_s, name)

    def measured(self, context, x, wa):
        return [x[6], x[7], x[8]], None, 0

    def network_input(self, context, raw, iv, x, wa, v) -> list:
        fd = self._fd.Eval(context)
        return nn1_features(x[6], x[7], x[8], wa[4], wa[5], max(float(fd[0]), 1.0),
                            max(wa[3], 1.0), v, self.params.nn1_terms)
