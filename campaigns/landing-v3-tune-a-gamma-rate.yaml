# Issue 21, tuning step (a) flight-path rate: step f plus the stage-3 rate feed-forward (E5 of
# systems/landing/energy.py: the aim-point profile's designed gamma rate over Z_alpha = 0.54 1/s
# added to NN3's alpha_d; the rate from the guidance's law, no difference of a signal).  ABNC+
# only: NDI+'s K3 feeds the command's rate forward itself (the step-f runs are its row).
# Tuning seeds 100-119 only (the report seeds 0-19 are never used to tune), the spec's
# winds (W20 = 30 kt, POE 1e-3, shear scale 1).  docs/landing.md, "Landing v3".
description: "Landing v3 tuning step a-gamma-rate: tuning seeds 100-119"
base: landing-plus-ssrc-nominal
controllers:
  - {name: abnc_plus_ssrc_nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}", config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30, config.feedforward.gamma_rate=true]}
  - {name: abnc_plus_ssrc_el_ail, scenario: landing-plus-ssrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}", config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30, config.feedforward.gamma_rate=true]}
  - {name: abnc_plus_msrc_nominal, scenario: landing-plus-msrc-nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}", config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30, config.feedforward.gamma_rate=true]}
  - {name: abnc_plus_msrc_el_ail, scenario: landing-plus-msrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}", config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30, config.feedforward.gamma_rate=true]}
  - {name: abnc_plus_msrc_ail_ail, scenario: landing-plus-msrc-ail-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}", config.feedforward.gust_lift=true, config.feedforward.turn=true, config.trajectory.turn_bank_deg=23.9, config.command_limits.mu_deg=30, config.feedforward.gamma_rate=true]}
vary:
  - {name: turbulence_seed, keys: [seed], values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
num_samples: 1
seed_samples: false
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.V_T.value, flare.trigger_x_m, flare.trigger_V_error_mps, flare.trigger_dh_m, throttle.saturated_s, envelope.phi_max_abs_deg]
success: {metric: pill_box.pass}
