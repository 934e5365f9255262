# Paper 002, adaptive RBF controller (28)/(33) with the one remedy it needs: a
# reference prefilter that starts at the initial state (critically damped, 1/a =
# 0.5 s) so that the 0.5 rad initial error does not drive M_hat through
# qr_ddot = q_d'' + Lambda e_dot.  Torque limit and sigma-modification are not
# needed (docs/manipulator.md, "Which remedies").
diagram: manipulator
description: "Two-link arm, adaptive RBF law (28)/(33) + reference prefilter (paper 002)"
duration_s: 20.0
seed: 0
# RK3 with a fixed 2 ms step = the controller period: the torque is constant on each
# step (zero-order hold), so error control would only add work.
integrator: {scheme: runge_kutta3, max_step_s: 0.002, accuracy: 1.0e-6, fixed_step: true}
check_interval_s: 1.0
config:
  controller: rbf
  controller_period_s: 0.002
  log_period_s: 0.01
  prefilter_rate_per_s: 2.0
