"""Discrete joint-space torque controllers of paper 002: the common shell and the
nominal-model controller (6)-(7).

The controllers keep torque, learning state and diagnostics in discrete state
groups, update them in a periodic event (explicit Euler on the adaptive laws at
the controller period) and publish them with state output ports: the torque
computed from the sample at t_k (control law + the sampled robust term) is held
on [t_k, t_k+1).  A controller receives its model (an object with
``terms(q, qd) -> (M, C, G)``, built by the diagram from a MultibodyPlant); it
imports no plant.
"""
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from neuroadapt.systems.manipulator.joint_reference import N, REFERENCE_SIZE
from neuroadapt.systems.manipulator.sliding_variable import SLIDING_SIZE
from neuroadapt.params import check_nonnegative, check_positive, check_size, validated


class DiscreteJointController(LeafSystem):
    """Shell of the discrete joint-space controllers (subclasses define ``step``).

    Input ports: ``state`` (4) [rad, rad/s], ``sliding`` (10) [rad, rad/s, rad/s, rad/s, rad/s^2],
    ``robust_torque`` (2) [N m] and, for some, ``reference`` (6) [rad, rad/s, rad/s^2].
    Output ports: ``torque`` (2) [N m] = control law + the sampled robust term,
    ``learning_state`` (controller's size) [-], ``diagnostics`` (controller's size)
    [see its labels].
    """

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


@dataclass
class Nominal:
    """Nominal-model controller (6)-(7) with K_i = 0, robust term separate.

    K : diag gain [N m s/rad]; period_s : controller period [s].  The nominal
    model itself (paper: the arm with 40 % of its masses and inertias) is built by
    the diagram and handed to the controller.
    """

    K: list[float] = field(default_factory=lambda: [30.0, 30.0])
    period_s: float = 2e-3

    def check(self) -> None:
        check_size("K", self.K, N)
        for v in self.K:
            check_nonnegative("K", v)
        check_positive("period_s", self.period_s)


NOMINAL_DIAG_LABELS = ["f_hat1 [N m]", "f_hat2 [N m]", "norm_M_hat [kg m^2]",
                       "norm_C_hat [kg m^2/s]", "norm_G_hat [N m]"]


class NominalModelController(DiscreteJointController):
    """tau = M0(q) qr_ddot + C0(q, q') qr_dot + G0(q) + K r (eqs. 6-7).

    ``model`` is the controller's (wrong) model: any object with
    ``terms(q, qd) -> (M (2, 2), C (2, 2), G (2))`` in the Christoffel form, e.g.
    ``plants.manipulator.ArmModel`` built by the diagram from a MultibodyPlant.

    Input ports: ``state`` (4) [rad, rad/s], ``sliding`` (10) [rad, rad/s, rad/s, rad/s, rad/s^2], ``robust_torque`` (2)
    [N m].  Output ports: ``torque`` (2) [N m]; ``diagnostics`` (5): f_hat =
    M0 qr_ddot + C0 qr_dot + G0 (2) [N m], ||M0||_F [kg m^2], ||C0||_F [kg m^2/s],
    ||G0|| [N m]; ``learning_state`` (1) [-]: unused (zero), it does not learn.
    """

    def __init__(self, params: Nominal, model):
        super().__init__()
        self.params = params = validated(params)
        self.model = model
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


