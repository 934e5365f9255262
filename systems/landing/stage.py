"""The common shape of a landing controller stage (paper 000, Sec. IV; spec R7).

The cascade has three stages, outer to inner: stage 3 (x3 = chi, gamma, V -> mu_d,
alpha_d, delta_p), stage 2 (x2 = mu_a, alpha_a, beta_a -> p_d, q_d, r_d) and stage 1
(x1 = p, q, r -> surfaces).  The ABNC (``abnc.py``: NN3, NN2, NN1) and the NDI baseline
(``ndi.py``: K3, K2, K1) fill each stage with a different law, but every stage reads the
same measurements and publishes the same two outputs, declared once here.

Every stage has the ports of ``LandingStage`` (its docstring lists them).
"""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from neuroadapt.params import check_positive

#: the tracked variables, network/inverse outputs and error names of each stage
STAGE_ERRORS = {3: ("e_chi", "e_gamma", "e_V"), 2: ("e_mu", "e_alpha", "e_beta"),
                1: ("e_p", "e_q", "e_r")}
STAGE_OUTPUTS = {3: ("mu_d", "alpha_d", "dp"), 2: ("p_d", "q_d", "r_d")}


class LandingStage(LeafSystem):
    """Ports and periodic update shared by every landing stage (module docstring).

    Input ports: ``state`` (13) plant state [S&L SI: V m/s, alpha, beta, phi, theta,
    psi rad, p, q, r rad/s, north, east, h m, thrust N]; ``wind_axes`` (6) [mu rad,
    gamma rad, chi rad, V_a m/s, alpha_a rad, beta_a rad]; ``flight_data`` (3) [qbar Pa,
    Mach -, n_z -]; ``desired`` (3) the stage's commands [stage 3: chi_d rad, gamma_d rad,
    V_d m/s; stage 2: mu_d, alpha_d, beta_d rad; stage 1: p_d, q_d, r_d rad/s];
    ``surfaces_delayed`` (5) commanded surfaces [el_l, el_r, ail_l, ail_r, rdr] rad of the
    previous sample; ``throttle_delayed`` (1) commanded throttle [-] of the previous
    sample.

    Output ports (state outputs, so each stage reads its upstream command one sample
    old), declared by ``declare_outputs``: ``command`` (n_out) [stage 3: mu_d rad,
    alpha_d rad, delta_p -; stage 2: p_d, q_d, r_d rad/s; stage 1: surfaces rad];
    ``diagnostics`` (6 + 2 n_out) [e_eff (3), v (3), n_out outputs, n_out counts] (the
    subclass says which).

    Subclasses set ``stage`` (3, 2 or 1), call ``declare_outputs`` with their initial
    command and diagnostics and implement ``_update(context, discrete_state)``.  The base
    alone has the six inputs only.
    """

    stage = 0

    def __init__(self, n_out: int = 3, period_s: float = 0.02, name: str = "LandingStage"):
        super().__init__()
        check_positive("period_s", period_s)
        self.set_name(name)
        self.n_out = n_out
        self.period_s = float(period_s)
        self._state = self.DeclareVectorInputPort("state", 13)
        self._wa = self.DeclareVectorInputPort("wind_axes", 6)
        self._fd = self.DeclareVectorInputPort("flight_data", 3)
        self._des = self.DeclareVectorInputPort("desired", 3)
        self._surf = self.DeclareVectorInputPort("surfaces_delayed", 5)
        self._thr = self.DeclareVectorInputPort("throttle_delayed", 1)

    def declare_outputs(self, command0, diagnostics0) -> None:
        """The two state outputs with their initial values, and the periodic update."""
        self._cmd = self.DeclareDiscreteState(BasicVector(np.asarray(command0, float)))
        self._diag = self.DeclareDiscreteState(BasicVector(np.asarray(diagnostics0, float)))
        self.DeclareStateOutputPort("command", self._cmd)
        self.DeclareStateOutputPort("diagnostics", self._diag)
        self.DeclarePeriodicDiscreteUpdateEvent(self.period_s, 0.0, self._update)

    def _update(self, context, discrete_state):
        """The stage law (each subclass); the base holds its state."""

