# Paper 003, Sec. 5: unmanned-helicopter attitude, prescribed-performance backstepping
# (64)/(68) with the RBF network (66) and the DOB (67), time-delay term h and
# disturbance d = 2 sin(2 t + 0.6). Printed inertia reading, 50 Hz. Readings:
# docs/helicopter.md (readings).
diagram: helicopter
description: "Helicopter attitude, prescribed-performance backstepping + RBF + DOB, printed law, 50 Hz, 10 s (paper 003 Figs. 1-9)"
duration_s: 10.0
seed: 0
# RK2 with a fixed 5 ms step (the delay buffer and plant log run at 5 ms): metrics agree with RK3
# to 1e-5 rad and it is 25 % cheaper (benchmarks/bench_helicopter.py).
integrator: {integration_scheme: runge_kutta2, max_step_size: 0.005, use_error_control: false}
check_interval_s: 0.5
config:
  period_s: 0.02
  law: printed
  use_nn: true
  use_dob: true
  K_theta: [5.0, 5.0, 5.0]
  K_omega: [10.0, 10.0, 10.0]
  eta: 6.0
  dob_error_term: true
  rate_derivative: filter
  filter_time_constant_s: 0.1
  delay_tau_s: 0.1
  delay_sample_period_s: 0.005
  initial_attitude_rad: [1.0, 0.0, 0.0]
  initial_rates_rad_s: [0.0, 0.0, 0.0]
  envelope:
    rho0_rad: [1.5, 1.5, 1.5]
    rho_inf_rad: [0.05, 0.05, 0.05]
    decay_rate_per_s: [1.0, 1.0, 1.0]
    alpha_lower: [1.0, 1.0, 1.0]
    alpha_upper: [1.0, 1.0, 1.0]
  reference:
    amplitudes_rad: [0.3, 0.3, 0.2]
    frequencies_rad_s: [1.0, 1.0, 0.5]
    phases_rad: [0.0, 1.5707963267948966, 0.0]
    offsets_rad: [0.0, -0.3, 0.0]
  nn:
    centres: [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0]
    widths: [1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 3.0]
    gamma: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
    sigma: 10.0
    error_gain: 1.0
  plant_log_period_s: 0.005
  controller_log_period_s: 0.02
