# Baseline for short-period: the same cascade, stages, delays and actuators with the
# networks replaced by the exact linear inverse of the nominal model (the NDI that
# ABNC improves on).  Gamma gains as in the ABNC; the nn* learning keys are unused.
diagram: short_period_abnc
description: "NDI baseline: exact linear inverse of the nominal model in place of NN1, NN2; same failure"
duration_s: 500.0
seed: 0
integrator: {scheme: runge_kutta3, max_step_s: 0.02, accuracy: 1.0e-4, fixed_step: false}
check_interval_s: 5.0
config:
  controller: ndi
  period_s: 0.02
  integral_gain: 0.0
  command: {levels_deg: [2.0, 0.0, -2.0, 0.0], segment_s: 10.0, filter_bandwidth_rad_s: 2.5}
  actuator: {size: 2, tau_s: 0.05, rate_limit_deg_s: 60.0, position_min_deg: -25.0, position_max_deg: 25.0}
  failures:
    - {surface: 0, time_s: 300.0, mode: hardover, position_deg: -10.0}
  nn1: {Lambda: -70.0, Omega: 37.8, Gamma: 5.0, eps_max: 0.002, eps_min: 0.001, r: 0.877, kappa_p: 2.5, novelty_distance: 0.01, n_max: 20}
  nn2: {Lambda: 25.0, Omega: 7.0, Gamma: 4.0, eps_max: 0.002, eps_min: 0.001, r: 0.877, kappa_p: 2.5, novelty_distance: 0.01, n_max: 20}
