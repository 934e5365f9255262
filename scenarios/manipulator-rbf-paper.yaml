diagram: manipulator
description: "Two-link arm, adaptive RBF law (28)/(33) as printed, no remedies (paper 002)"
duration_s: 20.0
seed: 0
integrator: {integration_scheme: runge_kutta3, max_step_size: 0.002, accuracy: 1.0e-6, use_error_control: false}
check_interval_s: 1.0
config:
  controller: !RbfParams {period_s: 0.002}
  sliding: {lam: [15.0, 15.0]}
  robust: {gain: [0.5, 0.5]}
  log_period_s: 0.01
