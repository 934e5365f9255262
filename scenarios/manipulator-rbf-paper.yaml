# Paper 002, adaptive RBF controller (28) with law (33) exactly as printed, joint
# space: M, G networks on q, C network on (q, qdot), centres -1.5..1.5 (7), b = 10,
# W(0) = 0, K = 30 I, k_s = 0.5, Lambda = 15 I, Gamma_k = 2, Q_k = 0.1, N_k = 5.
# No remedies.  Reported whatever it shows (see docs/manipulator.md).
diagram: manipulator
description: "Two-link arm, adaptive RBF law (28)/(33) as printed, no remedies (paper 002)"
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
