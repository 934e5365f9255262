# Paper 002, baseline: nominal-model controller (6)-(7) with the 60 %-wrong model
# (M0 = 0.4 M, C0 = 0.4 C, G0 = 0.4 G through MultibodyPlant), K = 30 I,
# Lambda = 15 I, k_s = 0.5, no integral term: the RBF controller with its networks
# replaced by the wrong model.  Paper reference, initial state and disturbance.
diagram: manipulator
description: "Two-link arm, nominal-model controller with the 60 % wrong model (paper 002 baseline)"
duration_s: 20.0
seed: 0
# RK3 with a fixed 2 ms step = the controller period: the torque is constant on each
# step (zero-order hold), so error control would only add work.
integrator: {scheme: runge_kutta3, max_step_s: 0.002, accuracy: 1.0e-6, fixed_step: true}
check_interval_s: 1.0
config:
  controller: nominal
  controller_period_s: 0.002
  log_period_s: 0.01
