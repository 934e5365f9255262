# resolved scenario 'manipulator-rbf' (from manipulator-rbf.yaml, overrides: config.replay=null, config.q0_rad=[0.6, 0.3], config.model_scale=0.7379416186682208, config.disturbance.d1=2.2871688082881074, config.disturbance.d2=3.430753212432161, config.disturbance.d3=6.861506424864322, seed=1438855990)
diagram: "manipulator"
description: "Two-link arm, adaptive RBF law (28)/(33) + reference prefilter (paper 002)"
base: "manipulator-rbf-paper"
duration_s: 20.0
seed: 1438855990
integrator:
  integration_scheme: "runge_kutta3"
  max_step_size: 0.002
  accuracy: 0.0001
  use_error_control: false
  start_time: 0.0
  target_realtime_rate: 0.0
  publish_every_time_step: false
check_interval_s: 1.0
config:
  controller: !Rbf
    K: [30.0, 30.0]
    centres: [-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5]
    width: 10.0
    layout: "diagonal"
    gamma_m: 2.0
    q_c: 0.1
    n_g: 5.0
    leakage: null
    weight0: 0.0
    period_s: 0.002
  sliding:
    lam: [15.0, 15.0]
  robust:
    gain: [0.5, 0.5]
  reference:
    offset_rad: [1.0, 1.0]
    amplitude_rad: [0.2, 0.2]
    phase_rad: [0.0, -1.5707963267948966]
    omega_rad_s: 1.5707963267948966
    prefilter_rate_per_s: 2.0
  q0_rad: [0.6, 0.3]
  qd0_rad_s: [0.0, 0.0]
  disturbance:
    d1: 2.2871688082881074
    d2: 3.430753212432161
    d3: 6.861506424864322
  disturbance_hold_s: 0.002
  arm:
    m1: 2.6
    m2: 1.74
    l1: 1.0
    l2: 1.0
    lc1: 0.5
    lc2: 0.5
    I1: 0.51
    I2: 0.325
    g: 9.8
  model_scale: 0.7379416186682208
  torque_limit_Nm: 0.0
  log_period_s: 0.01
  replay: null
