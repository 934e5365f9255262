# F-16 plant (Stevens & Lewis Appendix A model, docs/f16.md): trims of the approach
# conditions at 83 m/s, 600 m (level, coordinated turn at 40 deg bank, glides at -3 and
# -6 deg), the short-period (alpha, q) model next to the paper's Sec. II.E model, and a
# 60 s open-loop flight from level trim with a +-1 deg elevator doublet.  The flight
# uses a statically stable c.g. (0.25); the reference short-period model uses the
# plant's default c.g. 0.335 (pitch-unstable, eigenvalues about +0.20 and -1.45).
diagram: f16_open_loop
description: "F-16: approach trim table, short-period model vs paper, 60 s open-loop elevator doublet"
duration_s: 60.0
seed: 0
integrator: {integration_scheme: runge_kutta3, max_step_size: 0.1, accuracy: 1.0e-4, use_error_control: true}
check_interval_s: 1.0
config:
  speed_mps: 83.0
  altitude_m: 600.0
  turn_bank_deg: 40.0
  glide_gammas_deg: [-3.0, -6.0]
  linear_model_xcg: 0.335
  plant: {xcg: 0.25, ground_effect: true}
  doublet: {amplitude_deg: 1.0, start_s: 5.0, half_period_s: 1.0}
  wind_ned_mps: [0.0, 0.0, 0.0]
  log_period_s: 0.05
