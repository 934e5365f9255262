# Issue 21, tuning step (f) lateral: step d (b + gust lift, no aim-point flare) plus the turn feed-forward (E4: the arc's coordinated-turn
# bank on NN3's mu_d), the path's turn flown at 23.9 deg (ICAO Doc 8168 PANS-OPS Vol. II, Part III,
# Sec. 2, Ch. 1, 1.2.4.1: approach turns at 25 deg bank or 3 deg/s, whichever is less; 3 deg/s at
# 83 m/s is 23.9 deg) and the bank command limited to 30 deg (R6: 60).  NDI+ v3 (NDI+ with the same
# path and bank limit) is not in this step for lack of compute: its first runs are the report's.
# Tuning seeds 100-119 only (the report seeds 0-19 are never used to tune), the spec's
# winds (W20 = 30 kt, POE 1e-3, shear scale 1).  docs/landing.md, "Landing v3".
description: "Landing v3 tuning step f-lateral: tuning seeds 100-119"
base: landing-plus-ssrc-nominal
controllers:
  - {name: abnc_plus_ssrc_nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30]}
  - {name: abnc_plus_ssrc_el_ail, scenario: landing-plus-ssrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30]}
  - {name: abnc_plus_msrc_nominal, scenario: landing-plus-msrc-nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30]}
  - {name: abnc_plus_msrc_el_ail, scenario: landing-plus-msrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30]}
  - {name: abnc_plus_msrc_ail_ail, scenario: landing-plus-msrc-ail-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30]}
vary:
  - {name: turbulence_seed, keys: [seed], values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
num_samples: 1
seed_samples: false
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.V_T.value, flare.trigger_x_m, flare.trigger_V_error_mps, flare.trigger_dh_m, throttle.saturated_s, envelope.phi_max_abs_deg]
success: {metric: pill_box.pass}
