# Paper 004, Sec. 4, Figs. 3-6: 3-D overhead crane, adaptive HJI sliding mode (13) with the
# saturation-error and disturbance RBF networks, |u| <= 15 N, step targets as printed
# (results' targets x 1.0 m, y 0.5 m, l 1.5 m), Coulomb friction 3 sgn(velocity).
# Readings and choices (gamma, networks): docs/crane.md.
diagram: crane
description: "3-D crane, adaptive HJI sliding mode + 2 RBF nets, step targets (1, 0.5, 1.5) m, 15 N (paper 004 Figs. 3-6)"
duration_s: 20.0
seed: 0
# Fixed 2 ms RK3 step aligned with the 500 Hz controller holds; 1 kHz gives the same
# metrics to 1 mm and 0.1 deg (benchmarks/bench_crane.py --rates).
integrator: {integration_scheme: runge_kutta3, max_step_size: 0.002, use_error_control: false}
check_interval_s: 0.5
config:
  plant: {m_c_kg: 0.8, m_t_kg: 3.0, m_b_kg: 5.0, m_l_kg: 2.0, g_m_s2: 9.8065, friction_N: 3.0, friction_reading: velocity}
  model: {m_c_kg: 0.8, m_t_kg: 3.0, m_b_kg: 5.0, m_l_kg: 2.0, g_m_s2: 9.8065}
  reference: {target_m: [1.0, 0.5, 1.5], profile: step}
  initial_position_m: [0.0, 0.0, 1.0]
  initial_swing_deg: [0.0, 0.0]
  controller:
    gamma: 0.2
    period_s: 0.002
    sliding: {lambda_per_s: [0.9, 1.0, 1.1], alpha: [-2.0, 0.0, 0.0, -4.0, 0.0, 0.0]}
  saturation: {u_max_N: 15.0}
  use_saturation_network: true
  use_disturbance_network: true
  saturation_network: {input_scale: [15.0], centres: [-2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0], width: 0.5, eta: 1.0, sigma: 0.0}
  disturbance_network: {input_scale: [0.05, 0.2], centres: [-1.0, -0.5, 0.0, 0.5, 1.0], width: 0.5, eta: 10.0, sigma: 0.0}
  log_period_s: 0.01
  replay: true
