# Paper 002, Elman compensator (14)-(15) exactly as printed: alpha = Lambda = 2,
# Gamma = 20, centres -2..2 (5 hidden units), b = 3, W(0) = 0.1, no e-modification;
# K_v = 30 I (not printed: chosen = the RBF controller's K), eps_N + b_d = 0.3.
diagram: manipulator
description: "Two-link arm, Elman compensator (14)-(15) as printed (paper 002)"
duration_s: 20.0
seed: 0
# RK3 with a fixed 2 ms step = the controller period: the torque is constant on each
# step (zero-order hold), so error control would only add work.
integrator: {scheme: runge_kutta3, max_step_s: 0.002, accuracy: 1.0e-6, fixed_step: true}
check_interval_s: 1.0
config:
  controller: elman
  controller_period_s: 0.002
  log_period_s: 0.01
