# resolved scenario 'manipulator-nominal' (from manipulator-nominal.yaml, overrides: config.replay=null, config.q0_rad=[0.0, 0.0], config.model_scale=0.7141502571369147, config.disturbance.d1=3.833670653430559, config.disturbance.d2=5.750505980145839, config.disturbance.d3=11.501011960291677, seed=2661902253)
diagram: "manipulator"
description: "Two-link arm, nominal-model controller with the 60 % wrong model (paper 002 baseline)"
base: "manipulator-rbf-paper"
duration_s: 20.0
seed: 2661902253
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
  controller: !Nominal
    K: [30.0, 30.0]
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
    prefilter_rate_per_s: 0.0
  q0_rad: [0.0, 0.0]
  qd0_rad_s: [0.0, 0.0]
  disturbance:
    d1: 3.833670653430559
    d2: 5.750505980145839
    d3: 11.501011960291677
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
  model_scale: 0.7141502571369147
  torque_limit_Nm: 0.0
  log_period_s: 0.01
  replay: null
