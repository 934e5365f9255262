# Paper 000 (ABNC), Sec. II.E, Figs. 2-3: linear short-period model, alpha pulse
# commands, left elevator hardover to -10 deg at 300 s.  Gains: Table 2 pitch
# entries (docs/abnc.md, readings).  Proportional ABNC, as in the paper.
diagram: short_period_abnc
description: "ABNC, linear short-period model, left elevator hardover -10 deg at 300 s (paper 000 Fig. 3)"
duration_s: 500.0
seed: 0
integrator: {integration_scheme: runge_kutta3, max_step_size: 0.02, accuracy: 1.0e-4, use_error_control: true}
check_interval_s: 5.0
config:
  controller: !Abnc
    nn1: {Lambda: [-70.0], Omega: [37.8], eps_max: 0.002, eps_min: 0.001, r: 0.877, kappa_p: 2.5, novelty_distance: 0.01, n_max: 20}
    nn2: {Lambda: [25.0], Omega: [7.0], eps_max: 0.002, eps_min: 0.001, r: 0.877, kappa_p: 2.5, novelty_distance: 0.01, n_max: 20}
  period_s: 0.02
  Gamma_alpha: 4.0
  Gamma_q: 5.0
  integral_gain: 0.0
  command: {levels_deg: [2.0, 0.0, -2.0, 0.0], segment_s: 10.0, filter_bandwidth_rad_s: 2.5}
  actuator: {size: 2, tau_s: 0.05, rate_limit_deg_s: 60.0, position_min_deg: -25.0, position_max_deg: 25.0}
  failures:
    - {surface: 0, time_s: 300.0, mode: hardover, position_deg: -10.0}
  windows: {settle_s: 100.0, recovery_s: 20.0}
