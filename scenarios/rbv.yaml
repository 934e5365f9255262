# Paper 001 (RBV attitude, Fig. 8), spec rbv.md Section 6, S1: nominal aerodynamics (P0).
# M 6 coast at 35 km, alpha steps 2 -> 10 -> 4 -> 8 deg, bank 0 -> 60 -> -60 -> 0 deg.
# Every gain is a [C] choice of the spec (Section 4.6) except Upsilon (docs/rbv.md, R3).
diagram: rbv
description: "RBV S1 nominal: NDI + SHL network + robust term, alpha/bank manoeuvre at M 6, 35 km (paper 001 Fig. 8)"
duration_s: 60.0
seed: 0
integrator: {integration_scheme: runge_kutta3, max_step_size: 0.01, use_error_control: false}
check_interval_s: 1.0
config:
  controller: !Nn
    shl: {n_hidden: 10, gamma_V: 10.0, gamma_W: 20.0, lambda_V: 1.0e-3, lambda_W: 1.0e-3, init_range: 0.5, seed: 1}
    robust_term: {gamma_psi: 1.0, lambda_psi: 0.1, upsilon: 0.05, psi0: 0.0}
    robust: true
  period_s: 0.01
  plant:
    moment_scale: [1.0, 1.0, 1.0]
    perturbation_onset_s: 0.0
    initial: {h_m: 35000.0, mach: 6.0, alpha_deg: 2.0, beta_deg: 0.0, bank_deg: 0.0}
  prefilter: {natural_frequency_rad_s: [1.0, 1.0, 0.8], damping: 1.0}
  slow_loop: {gain_rad_s: [2.0, 2.0, 2.0]}
  rate_filter: {tau_s: 0.05}
  fast_loop: {gain_rad_s: [10.0, 10.0, 10.0]}
  rcs: {tau_s: 0.05, max_moment_Nm: [1.5e+6, 5.0e+6, 3.0e+6]}
  log_period_s: 0.02
  settle_s: 8.0
