# resolved scenario 'manipulator-elman' (from manipulator-elman.yaml, overrides: config.replay=null, config.q0_rad=[0.6, 0.3], config.model_scale=0.4160394090390631, config.disturbance.d1=1.8858412087902692, config.disturbance.d2=2.8287618131854035, config.disturbance.d3=5.657523626370807, seed=2351327623)
diagram: "manipulator"
description: "Two-link arm, Elman compensator (14)-(15) with adaptation gain 1000 (paper 002)"
base: "manipulator-elman-paper"
duration_s: 20.0
seed: 2351327623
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
  controller: !Elman
    K_v: [30.0, 30.0]
    centres: [-2.0, -1.0, 0.0, 1.0, 2.0]
    width: 3.0
    feedback: 0.5
    gamma: 1000.0
    e_mod: 0.0
    weight0: 0.1
    period_s: 0.002
  sliding:
    lam: [2.0, 2.0]
  robust:
    gain: [0.3, 0.3]
  reference:
    offset_rad: [1.0, 1.0]
    amplitude_rad: [0.2, 0.2]
    phase_rad: [0.0, -1.5707963267948966]
    omega_rad_s: 1.5707963267948966
    prefilter_rate_per_s: 0.0
  q0_rad: [0.6, 0.3]
  qd0_rad_s: [0.0, 0.0]
  disturbance:
    d1: 1.8858412087902692
    d2: 2.8287618131854035
    d3: 5.657523626370807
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
  model_scale: 0.4160394090390631
  torque_limit_Nm: 0.0
  log_period_s: 0.01
  replay: null
