"""Blocks of paper 002's manipulator controllers (two joints, joint space).

Pure functions (the arithmetic) and thin LeafSystem adapters:

* ``CommandGenerator`` - the paper's joint command q_d(t) (Drake primitives);
* ``ReferencePrefilter`` - optional: a tracked reference that starts from the
  initial state and joins q_d;
* ``SlidingVariable`` - e, e_dot, r = e_dot + Lambda e, qr_dot, qr_ddot (eqs. 3-4, 27);
* ``RobustSignTerm`` - k sgn(r) (eq. 7 / 14 / 28), read by the controller at its samples;
* ``DisturbanceGenerator`` - d = d1 + d2 e + d3 e_dot (section 4; Drake primitives,
  continuous);
* ``NominalModelController`` - tau = M0 qr_ddot + C0 qr_dot + G0 + K r (eqs. 6-7, K_i = 0);
* ``AdaptiveRbfController`` - tau = M_hat qr_ddot + C_hat qr_dot + G_hat + K r
  (eq. 28 without its sign term) with the adaptive law (33);
* ``ElmanController`` - tau = f_hat + K_v r (eq. 14 without its sign term) with law (15).

The discrete controllers keep torque, learning state and diagnostics in discrete
state groups, update them in a periodic event (explicit Euler on the adaptive
laws at the controller period) and publish them with state output ports: the
torque computed from the sample at t_k (control law + the sampled robust term)
is held on [t_k, t_k+1).

Blocks that are linear or affine maps (command, prefilter, sliding variable,
disturbance) are small Diagrams of Drake primitives with named ports, beside a
pure function with the same numbers (``command``, ``reference``,
``sliding_variable``, ``disturbance``, used by the tests): they are evaluated in
C++ inside the integrator's steps, which keeps the 20 s runs above 10x real time.
The controllers' ``step`` methods are pure functions of (state, sliding, reference,
learning state); the RBF one is written out (fused law (33) for all elements) for
speed and tested element by element against the kernel formulas.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import BasicVector, Diagram, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import (Adder, AffineSystem, ConstantVectorSource,
                                        LinearSystem, MatrixGain, Multiplexer, Sine)

from neuroadapt.plants.manipulator import ArmModel, ArmParams
from neuroadapt.systems.networks.elman import elman_hidden, elman_law, elman_output
from neuroadapt.systems.networks.fixed_rbf import LAYOUTS, gaussian_features, leakage, rbf_centres
from neuroadapt.systems.validation import (check_choice, check_nonnegative, check_positive,
                                check_range, check_size)

N = 2  # joints
REFERENCE_SIZE = 3 * N   # [q_ref, q_ref_dot, q_ref_ddot]
SLIDING_SIZE = 5 * N     # [e, e_dot, r, qr_dot, qr_ddot]
SLIDING_LABELS = ([f"e{i} [rad]" for i in (1, 2)] + [f"edot{i} [rad/s]" for i in (1, 2)]
                  + [f"r{i} [rad/s]" for i in (1, 2)] + [f"qr_dot{i} [rad/s]" for i in (1, 2)]
                  + [f"qr_ddot{i} [rad/s^2]" for i in (1, 2)])
LEAKAGE_MODES = ("none", "sigma", "e")


def _vec(field_name: str, value, size: int = N) -> tuple:
    check_size(field_name, value, size)
    return tuple(float(v) for v in value)


# --------------------------------------------------------------------------- reference
@dataclass(frozen=True)
class ReferenceParams:
    """q_d,i(t) = offset_i + amplitude_i sin(omega t + phase_i) [rad].

    Paper 002: q1d = 1 + 0.2 sin(0.5 pi t), q2d = 1 - 0.2 cos(0.5 pi t).

    prefilter_rate_per_s : a >= 0.  0: the controller tracks q_d itself (as printed).
        a > 0: it tracks q_ref = q_d + delta, where delta is the free response of
        delta'' + 2 a delta' + a^2 delta = 0 with delta(0) = q0 - q_d(0),
        delta'(0) = qd0 - q_d'(0): a reference that starts at the initial state and
        joins q_d with the critically damped time constant 1/a (no lag on q_d).
    q0, qd0 : the arm's initial state [rad, rad/s] (used by the prefilter only).
    """

    offset_rad: tuple = (1.0, 1.0)
    amplitude_rad: tuple = (0.2, 0.2)
    phase_rad: tuple = (0.0, -0.5 * np.pi)
    omega_rad_s: float = 0.5 * np.pi
    prefilter_rate_per_s: float = 0.0
    q0_rad: tuple = (0.6, 0.3)
    qd0_rad_s: tuple = (0.0, 0.0)

    def __post_init__(self):
        for name in ("offset_rad", "amplitude_rad", "phase_rad", "q0_rad", "qd0_rad_s"):
            object.__setattr__(self, name, _vec(name, getattr(self, name)))
        check_nonnegative("omega_rad_s", self.omega_rad_s)
        check_nonnegative("prefilter_rate_per_s", self.prefilter_rate_per_s)


class _Signal:
    """Precomputed arrays of a ReferenceParams (keeps the per-sample cost small)."""

    def __init__(self, p: ReferenceParams):
        self.off = np.array(p.offset_rad)
        self.amp = np.array(p.amplitude_rad)
        self.ph = np.array(p.phase_rad)
        self.w = float(p.omega_rad_s)
        self.a = float(p.prefilter_rate_per_s)
        self.zeros = np.zeros(N)
        if self.a > 0.0:
            c0 = self.command(0.0)
            self.d0 = np.array(p.q0_rad) - c0[:N]
            self.k1 = self.a * self.d0 + (np.array(p.qd0_rad_s) - c0[N:2 * N])

    def command(self, t: float) -> np.ndarray:
        arg = self.w * t + self.ph
        s = self.amp * np.sin(arg)
        return np.concatenate([self.off + s, (self.amp * self.w) * np.cos(arg),
                               (-self.w * self.w) * s])

    def offset(self, t: float) -> np.ndarray:
        """[delta, delta', delta''] at t (zero without prefilter)."""
        if self.a == 0.0:
            return np.zeros(3 * N)
        a = self.a
        lin = self.d0 + self.k1 * t                # delta = (d0 + k1 t) exp(-a t)
        ex = np.exp(-a * t)
        return np.concatenate([lin, self.k1 - a * lin, a * a * lin - 2.0 * a * self.k1]) * ex

    def reference(self, t: float) -> np.ndarray:
        return self.command(t) + self.offset(t)


def command(p: ReferenceParams, t: float) -> np.ndarray:
    """[q_d, q_d', q_d''] at t, shape (6,) [rad, rad/s, rad/s^2]."""
    return _Signal(p).command(t)


def reference(p: ReferenceParams, t: float) -> np.ndarray:
    """The tracked reference [q_ref, q_ref', q_ref''] at t (prefiltered if a > 0)."""
    return _Signal(p).reference(t)


class CommandGenerator(Diagram):
    """The paper's command: output ``command`` (6) = [q_d, q_d', q_d''] [rad, rad/s,
    rad/s^2].  Built from Drake primitives (Sine, constant, adder) so that the
    continuous-time disturbance that depends on it adds no Python to the
    integrator's derivative evaluations."""

    def __init__(self, params: ReferenceParams = ReferenceParams()):
        super().__init__()
        self.params = params
        b = DiagramBuilder()
        w = np.full(N, params.omega_rad_s)
        sine = b.AddNamedSystem("sine", Sine(np.array(params.amplitude_rad), w,
                                             np.array(params.phase_rad)))
        mux = b.AddNamedSystem("stack", Multiplexer([N, N, N]))
        off = b.AddNamedSystem("offset", ConstantVectorSource(
            np.concatenate([params.offset_rad, np.zeros(2 * N)])))
        add = b.AddNamedSystem("plus_offset", Adder(2, REFERENCE_SIZE))
        for i in range(3):
            b.Connect(sine.get_output_port(i), mux.get_input_port(i))
        b.Connect(mux.get_output_port(), add.get_input_port(0))
        b.Connect(off.get_output_port(), add.get_input_port(1))
        b.ExportOutput(add.get_output_port(), "command")
        b.BuildInto(self)


def prefilter_matrices(a: float):
    """(A, B, C, D) of the prefilter offset: state [delta, delta'],
    delta'' = -a^2 delta - 2 a delta', output [delta, delta', delta'']."""
    i, z = np.eye(N), np.zeros((N, N))
    A = np.block([[z, i], [-a * a * i, -2.0 * a * i]])
    C = np.vstack([np.eye(2 * N), A[N:]])
    return A, np.zeros((2 * N, 1)), C, np.zeros((3 * N, 1))


class ReferencePrefilter(Diagram):
    """Input ``command`` (6); output ``reference`` (6) = command + [delta, delta',
    delta''], where delta is the free response of the critically damped filter
    delta'' + 2 a delta' + a^2 delta = 0 started at delta(0) = q0 - q_d(0),
    delta'(0) = qd0 - q_d'(0) (call ``set_initial_state``).  The tracked reference
    thus starts at the arm's initial state and joins q_d with time constant 1/a,
    without the phase lag a filter on q_d itself would add.  Drake primitives
    (LinearSystem, Adder): continuous, no Python in the loop.
    """

    def __init__(self, params: ReferenceParams):
        super().__init__()
        if params.prefilter_rate_per_s <= 0:
            raise ValueError("prefilter_rate_per_s: must be > 0 for a prefilter "
                             f"(got {params.prefilter_rate_per_s!r})")
        self.params = params
        sig = _Signal(params)
        self.x0 = np.concatenate([sig.d0, sig.k1 - sig.a * sig.d0])
        b = DiagramBuilder()
        A, B, C, D = prefilter_matrices(params.prefilter_rate_per_s)
        self._filter = b.AddNamedSystem("offset_filter", LinearSystem(A, B, C, D))
        zero = b.AddNamedSystem("no_input", ConstantVectorSource(np.zeros(1)))
        add = b.AddNamedSystem("plus_offset", Adder(2, REFERENCE_SIZE))
        b.Connect(zero.get_output_port(), self._filter.get_input_port())
        b.Connect(self._filter.get_output_port(), add.get_input_port(1))
        b.ExportInput(add.get_input_port(0), "command")
        b.ExportOutput(add.get_output_port(), "reference")
        b.BuildInto(self)

    def set_initial_state(self, root_context) -> None:
        """delta(0), delta'(0) into the filter's state inside ``root_context``."""
        ctx = self._filter.GetMyMutableContextFromRoot(root_context)
        ctx.SetContinuousState(self.x0)


# ------------------------------------------------------------------ sliding variable
@dataclass(frozen=True)
class SlidingParams:
    """Lambda = diag(lam) > 0 [1/s] of r = e_dot + Lambda e."""

    lam: tuple = (15.0, 15.0)

    def __post_init__(self):
        object.__setattr__(self, "lam", _vec("lam", self.lam))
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


class SlidingVariable(Diagram):
    """Inputs ``state`` (4), ``reference`` (6); output ``sliding`` (10):
    [e [rad], e_dot [rad/s], r [rad/s], qr_dot [rad/s], qr_ddot [rad/s^2]]
    (feedthrough).  A linear map (``sliding_matrix``), built as a Drake MatrixGain
    so that sampling it costs no Python."""

    def __init__(self, params: SlidingParams = SlidingParams()):
        super().__init__()
        self.params = params
        b = DiagramBuilder()
        mux = b.AddNamedSystem("stack", Multiplexer([REFERENCE_SIZE, 2 * N]))
        gain = b.AddNamedSystem("e_edot_r_qr", MatrixGain(sliding_matrix(params.lam)))
        b.Connect(mux.get_output_port(), gain.get_input_port())
        b.ExportInput(mux.get_input_port(1), "state")
        b.ExportInput(mux.get_input_port(0), "reference")
        b.ExportOutput(gain.get_output_port(), "sliding")
        b.BuildInto(self)


# ------------------------------------------------------------------ robust sign term
@dataclass(frozen=True)
class RobustTermParams:
    """tau_r = gain * sgn(r) [N m] per joint."""

    gain: tuple = (0.5, 0.5)

    def __post_init__(self):
        object.__setattr__(self, "gain", _vec("gain", self.gain))
        for v in self.gain:
            check_nonnegative("gain", v)


def robust_term(r, gain) -> np.ndarray:
    """gain * sgn(r) (sgn(0) = 0)."""
    return np.asarray(gain, dtype=float) * np.sign(np.asarray(r, dtype=float))


class RobustSignTerm(LeafSystem):
    """Input ``sliding`` (10, uses r); output ``torque`` (2) = gain sgn(r) [N m].

    Feedthrough without state: in the closed loops only the discrete controller
    reads it (input ``robust_torque``), so it is sampled and held at the
    controller rate together with the rest of the control law.
    """

    def __init__(self, params: RobustTermParams = RobustTermParams()):
        super().__init__()
        self.params = params
        gain = np.array(params.gain)
        port = self.DeclareVectorInputPort("sliding", SLIDING_SIZE)
        self.DeclareVectorOutputPort(
            "torque", N,
            lambda ctx, out: out.SetFromVector(robust_term(port.Eval(ctx)[2 * N:3 * N], gain)))


# ------------------------------------------------------------------ disturbance
@dataclass(frozen=True)
class DisturbanceParams:
    """d = d1 + d2 e + d3 e_dot [N m], e = q_d - q (paper 002: 2, 3, 6).
    """

    d1: float = 2.0
    d2: float = 3.0
    d3: float = 6.0

    def __post_init__(self):
        for name in ("d1", "d2", "d3"):
            value = getattr(self, name)
            if not np.isfinite(value):
                raise ValueError(f"{name}: must be finite (got {value!r})")


def disturbance(x, cmd, p: DisturbanceParams) -> np.ndarray:
    """d = d1 + d2 (q_d - q) + d3 (q_d' - q') per joint [N m]."""
    x = np.asarray(x, dtype=float)
    cmd = np.asarray(cmd, dtype=float)
    return p.d1 + p.d2 * (cmd[:N] - x[:N]) + p.d3 * (cmd[N:2 * N] - x[N:])


class DisturbanceGenerator(Diagram):
    """Inputs ``state`` (4), ``command`` (6, the paper's q_d); output ``disturbance``
    (2) [N m] = d1 + d2 e + d3 e_dot, continuous in time.

    An affine map of [command, state], built as a Drake AffineSystem (no state)
    so that it runs in C++ inside every derivative evaluation.
    """

    def __init__(self, params: DisturbanceParams = DisturbanceParams()):
        super().__init__()
        self.params = params
        eye = np.eye(N)
        zero = np.zeros((N, N))
        d = np.hstack([params.d2 * eye, params.d3 * eye, zero,       # command
                       -params.d2 * eye, -params.d3 * eye])          # state
        b = DiagramBuilder()
        mux = b.AddNamedSystem("stack", Multiplexer([REFERENCE_SIZE, 2 * N]))
        aff = b.AddNamedSystem("d1_d2e_d3edot", AffineSystem(
            np.zeros((0, 0)), np.zeros((0, REFERENCE_SIZE + 2 * N)), np.zeros(0),
            np.zeros((N, 0)), d, np.full(N, params.d1)))
        b.Connect(mux.get_output_port(), aff.get_input_port())
        b.ExportInput(mux.get_input_port(1), "state")
        b.ExportInput(mux.get_input_port(0), "command")
        b.ExportOutput(aff.get_output_port(), "disturbance")
        b.BuildInto(self)


# ------------------------------------------------------------------ controllers
class _DiscreteController(LeafSystem):
    """Common ports: inputs ``state`` (4), ``sliding`` (10), ``robust_torque`` (2)
    [, ``reference`` (6)]; outputs ``torque`` (2) [N m] = control law + the sampled
    robust term, ``learning_state``, ``diagnostics``."""

    def _declare(self, period_s, learning0, n_diag, with_reference=False):
        self._p_state = self.DeclareVectorInputPort("state", 2 * N)
        self._p_sliding = self.DeclareVectorInputPort("sliding", SLIDING_SIZE)
        self._p_robust = self.DeclareVectorInputPort("robust_torque", N)
        self._p_ref = (self.DeclareVectorInputPort("reference", REFERENCE_SIZE)
                       if with_reference else None)
        self._i_tau = self.DeclareDiscreteState(N)
        self._i_learn = self.DeclareDiscreteState(BasicVector(np.asarray(learning0, float)))
        self._i_diag = self.DeclareDiscreteState(n_diag)
        self.DeclarePeriodicDiscreteUpdateEvent(period_s, 0.0, self._update)
        self.DeclareStateOutputPort("torque", self._i_tau)
        self.DeclareStateOutputPort("learning_state", self._i_learn)
        self.DeclareStateOutputPort("diagnostics", self._i_diag)

    def _update(self, ctx, dstate):
        x = self._p_state.Eval(ctx)
        s = self._p_sliding.Eval(ctx)
        ref = self._p_ref.Eval(ctx) if self._p_ref is not None else None
        learn = ctx.get_discrete_state(self._i_learn).get_value()
        tau, learn_next, diag = self.step(x, s, ref, learn)
        dstate.get_mutable_vector(self._i_tau).SetFromVector(tau + self._p_robust.Eval(ctx))
        dstate.get_mutable_vector(self._i_learn).SetFromVector(learn_next)
        dstate.get_mutable_vector(self._i_diag).SetFromVector(diag)


@dataclass(frozen=True)
class NominalParams:
    """Nominal-model controller (6)-(7) with K_i = 0, robust term separate.

    K : diag gain [N m s/rad]; model_scale : the nominal model is the arm with
    masses and inertias times model_scale (paper: 0.4, i.e. M0 = M - 0.6 M);
    period_s : controller period [s].
    """

    K: tuple = (30.0, 30.0)
    model_scale: float = 0.4
    period_s: float = 1e-3
    arm: ArmParams = field(default_factory=ArmParams)

    def __post_init__(self):
        object.__setattr__(self, "K", _vec("K", self.K))
        for v in self.K:
            check_nonnegative("K", v)
        check_positive("model_scale", self.model_scale)
        check_positive("period_s", self.period_s)


NOMINAL_DIAG_LABELS = ["f_hat1 [N m]", "f_hat2 [N m]", "norm_M_hat [kg m^2]",
                       "norm_C_hat [kg m^2/s]", "norm_G_hat [N m]"]


class NominalModelController(_DiscreteController):
    """tau = M0(q) qr_ddot + C0(q, q') qr_dot + G0(q) + K r, M0, C0, G0 evaluated
    through a MultibodyPlant (``plants.manipulator.ArmModel``).

    ``diagnostics`` (5): f_hat = M0 qr_ddot + C0 qr_dot + G0 (2), ||M0||_F, ||C0||_F, ||G0||.
    ``learning_state`` (1): unused (zero): this controller does not learn.
    """

    def __init__(self, params: NominalParams = NominalParams()):
        super().__init__()
        self.params = params
        self.model = ArmModel(params.arm, params.model_scale)
        self._K = np.array(params.K)
        self._declare(params.period_s, np.zeros(1), 5)

    def step(self, x, s, ref, learn):
        q, qd = x[:N], x[N:]
        r, qr_d, qr_dd = s[2 * N:3 * N], s[3 * N:4 * N], s[4 * N:]
        m, c, g = self.model.terms(q, qd)
        f = m @ qr_dd + c @ qr_d + g
        diag = np.array([f[0], f[1], np.sqrt((m * m).sum()), np.sqrt((c * c).sum()),
                         np.sqrt(g @ g)])
        return f + self._K * r, learn, diag


@dataclass(frozen=True)
class RbfParams:
    """Adaptive RBF controller (28) with law (33), joint space (x = q).

    K : diag gain [N m s/rad].  centres : per-input centre values (paper:
    -1.5..1.5, 7); width : Gaussian width b (paper 10); layout : "diagonal" or
    "grid" (see ``systems.networks.fixed_rbf``).  gamma_m, q_c, n_g : Gamma_k, Q_k,
    N_k of (33) (paper 2.0, 0.1, 5.0).  leakage : "none" (as printed), "sigma"
    (sigma-modification W' = law - sigma gain W) or "e" (e-modification);
    sigma : its gain.  weight0 : initial weights (paper 0).  period_s [s].
    """

    K: tuple = (30.0, 30.0)
    centres: tuple = (-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5)
    width: float = 10.0
    layout: str = "diagonal"
    gamma_m: float = 2.0
    q_c: float = 0.1
    n_g: float = 5.0
    leakage: str = "none"
    sigma: float = 0.0
    weight0: float = 0.0
    period_s: float = 1e-3

    def __post_init__(self):
        object.__setattr__(self, "K", _vec("K", self.K))
        for v in self.K:
            check_nonnegative("K", v)
        c = tuple(float(v) for v in self.centres)
        check_size("centres", c, len(c))
        if len(c) < 1:
            raise ValueError("centres: must be a non-empty vector (got [])")
        object.__setattr__(self, "centres", c)
        check_positive("width", self.width)
        check_choice("layout", self.layout, LAYOUTS)
        for name in ("gamma_m", "q_c", "n_g", "sigma"):
            check_nonnegative(name, getattr(self, name))
        check_choice("leakage", self.leakage, LEAKAGE_MODES)
        check_range("weight0", self.weight0, -1e6, 1e6)
        check_positive("period_s", self.period_s)


RBF_DIAG_LABELS = NOMINAL_DIAG_LABELS


class AdaptiveRbfController(_DiscreteController):
    """tau = M_hat qr_ddot + C_hat qr_dot + G_hat + K r (eq. 28; k_s sgn(r) is the
    separate ``RobustSignTerm``), M_hat, G_hat networks on q, C_hat on z = [q, q'].

    Law (33), every element at once, explicit Euler at period_s:
      theta_kj' = Gamma_k xi(q) qr_ddot_j r_k,  alpha_kj' = Q_k xi(z) qr_dot_j r_k,
      beta_k' = N_k eta(q) r_k   (+ leakage if configured).
    ``learning_state``: [vec(W_q) (n_q x 6, W_q = [Theta | B]), vec(A) (n_z x 4)].
    ``diagnostics`` (5): f_hat = M_hat qr_ddot + C_hat qr_dot + G_hat (2),
    ||M_hat||_F, ||C_hat||_F, ||G_hat||.
    """

    def __init__(self, params: RbfParams = RbfParams()):
        super().__init__()
        self.params = params
        self.centres_q = rbf_centres(params.centres, N, params.layout)
        self.centres_z = rbf_centres(params.centres, 2 * N, params.layout)
        self.n_q, self.n_z = len(self.centres_q), len(self.centres_z)
        self._K = np.array(params.K)
        gain_q = np.array([params.gamma_m] * (N * N) + [params.n_g] * N)
        self._gain_q_dt = gain_q * params.period_s
        self._nq = self.n_q * (N * N + N)
        self._gain_all = np.concatenate([np.tile(gain_q, self.n_q),
                                         np.full(self.n_z * N * N, params.q_c)])
        n_learn = self.n_q * (N * N + N) + self.n_z * N * N
        self._declare(params.period_s, np.full(n_learn, params.weight0), 5)

    def unpack(self, learn):
        """(W_q (n_q, 6) = [Theta | B], A (n_z, 4)) as views of the learning state.

        Column k * 2 + j of Theta holds the weights of m_hat_kj, column k of B
        those of g_hat_k, column k * 2 + j of A those of c_hat_kj.
        """
        nq = self.n_q * (N * N + N)
        return learn[:nq].reshape(self.n_q, N * N + N), learn[nq:].reshape(self.n_z, N * N)

    def features(self, x):
        """(xi(q), xi(z)) for z = x = [q, q']."""
        p = self.params
        return (gaussian_features(x[:N], self.centres_q, p.width),
                gaussian_features(x, self.centres_z, p.width))

    def step(self, x, s, ref, learn):
        # Written for speed (runs every sample): 2-vectors as Python floats,
        # numpy only for the node-sized arrays.
        p = self.params
        _, _, _, _, r0, r1, v0, v1, a0, a1 = s.tolist()   # r, qr_dot, qr_ddot
        xi_q, xi_z = self.features(x)
        nq = self._nq
        w_q = learn[:nq].reshape(self.n_q, 6)
        w_z = learn[nq:].reshape(self.n_z, 4)
        m00, m01, m10, m11, g0, g1 = (xi_q @ w_q).tolist()    # [vec(M_hat), G_hat]
        c00, c01, c10, c11 = (xi_z @ w_z).tolist()            # vec(C_hat)
        f0 = m00 * a0 + m01 * a1 + c00 * v0 + c01 * v1 + g0
        f1 = m10 * a0 + m11 * a1 + c10 * v0 + c11 * v1 + g1
        k0, k1 = self._K
        # law (33): W' = gain * features (r (x) signal)^T, every element at once
        gm, qc, ng, dt = p.gamma_m, p.q_c, p.n_g, p.period_s
        u_q = np.array([r0 * a0, r0 * a1, r1 * a0, r1 * a1, r0, r1]) * self._gain_q_dt
        u_z = np.array([r0 * v0, r0 * v1, r1 * v0, r1 * v1]) * (qc * dt)
        learn_n = learn + np.concatenate([np.outer(xi_q, u_q).ravel(),
                                          np.outer(xi_z, u_z).ravel()])
        if p.leakage != "none" and p.sigma > 0:
            rn = float(np.hypot(r0, r1))
            learn_n += dt * leakage(learn, 1.0, p.leakage, p.sigma, rn) * self._gain_all
        diag = np.array([f0, f1, np.sqrt(m00 * m00 + m01 * m01 + m10 * m10 + m11 * m11),
                         np.sqrt(c00 * c00 + c01 * c01 + c10 * c10 + c11 * c11),
                         np.hypot(g0, g1)])
        return np.array([f0 + k0 * r0, f1 + k1 * r1]), learn_n, diag


@dataclass(frozen=True)
class ElmanParams:
    """Elman compensator (14)-(15): tau = f_hat + K_v r (+ robust term, separate).

    K_v : diag gain [N m s/rad] (not printed; chosen, see docs/manipulator.md).
    centres : Gaussian centre values, one hidden unit each, centre c_j (1, ..., 1)
    (paper: -2..2); width : b (paper 3); feedback : fixed context weight rho in
    [0, 1); gamma : Gamma = gamma I (paper 20); e_mod : e-modification gain
    (0 as printed; the paper's k = 0.001 when used); weight0 : initial weights
    (paper 0.1); period_s [s].  Network input x = [e, e_dot, q_d, q_d', q_d''] (10).
    """

    K_v: tuple = (30.0, 30.0)
    centres: tuple = (-2.0, -1.0, 0.0, 1.0, 2.0)
    width: float = 3.0
    feedback: float = 0.5
    gamma: float = 20.0
    e_mod: float = 0.0
    weight0: float = 0.1
    period_s: float = 1e-3

    def __post_init__(self):
        object.__setattr__(self, "K_v", _vec("K_v", self.K_v))
        for v in self.K_v:
            check_nonnegative("K_v", v)
        c = tuple(float(v) for v in self.centres)
        if len(c) < 1:
            raise ValueError("centres: must be a non-empty vector (got [])")
        check_size("centres", c, len(c))
        object.__setattr__(self, "centres", c)
        check_positive("width", self.width)
        check_range("feedback", self.feedback, 0.0, 1.0, hi_open=True)
        check_nonnegative("gamma", self.gamma)
        check_nonnegative("e_mod", self.e_mod)
        check_range("weight0", self.weight0, -1e6, 1e6)
        check_positive("period_s", self.period_s)


ELMAN_INPUT_SIZE = 5 * N
ELMAN_DIAG_LABELS = ["f_hat1 [N m]", "f_hat2 [N m]", "norm_W [-]"]


def elman_input(s, ref) -> np.ndarray:
    """x = [e, e_dot, q_d, q_d', q_d''] from the sliding output and the reference."""
    return np.concatenate([s[:2 * N], ref])


class ElmanController(_DiscreteController):
    """tau = W^T h(k) + K_v r (eq. 14; the robust term is the separate block), law (15)
    by explicit Euler at period_s.  Extra input ``reference`` (6).

    ``learning_state``: [vec(W) (m x 2), context h(k-1) (m)].
    ``diagnostics`` (3): f_hat (2), ||W||_F.
    """

    def __init__(self, params: ElmanParams = ElmanParams()):
        super().__init__()
        self.params = params
        self.centres = rbf_centres(params.centres, ELMAN_INPUT_SIZE, "diagonal")
        self.m = len(self.centres)
        learn0 = np.concatenate([np.full(self.m * N, params.weight0), np.zeros(self.m)])
        self._K = np.array(params.K_v)
        self._declare(params.period_s, learn0, 3, with_reference=True)

    def unpack(self, learn):
        return learn[:self.m * N].reshape(self.m, N), learn[self.m * N:]

    def step(self, x, s, ref, learn):
        p = self.params
        w, ctx = self.unpack(learn)
        r = s[2 * N:3 * N]
        h = elman_hidden(elman_input(s, ref), ctx, self.centres, p.width, p.feedback)
        f = elman_output(w, h)
        tau = f + self._K * r
        w_n = w + p.period_s * elman_law(w, h, r, p.gamma, p.e_mod)
        return tau, np.concatenate([w_n.ravel(), h]), np.concatenate(
            [f, [np.linalg.norm(w)]])
